"""The static half of the BT.CPP compiler: a tree's node instances and their variables.

Each node of the tree becomes an :class:`Inst`: its node type from the library, its parsed
ports, its children, and the finite-domain variables its rule keeps (an action instance's
progress, a Sequence's index, ...). Checks that need only the tree (unknown nodes, children
counts, port values, pre/post-condition attributes, what the library's ``check`` refuses)
fail here, located at the node.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

from ..errors import CompileError
from ..mission import Action, Mission
from ..nodes.custom import is_custom
from ..nodes import LIBRARY, lookup, parse_port
from ..nodes.attributes import btcpp_ignores, is_port_name
from ..nodes.old_names import old_name_hint, unknown_kind
from ..nodes.base import NodeType
from ..system import ACTION, CONDITION, HOLE, StateVar
from ..tree import Hole, Leaf, Node, Tree, located
from .entries import UPDATED_NODES, loop_steps, updated_step
from .paper import unknown_leaf
from .inference import set_blackboard
from .port_values import action_leaf, condition_leaf
from .scopes import ROOT, Scope, Scopes, resolve
from .scripts import (ATTRS, KINDS, POST, count_steps, prepare, prepare_post,
                      prepare_pre, switch_cases)

SWITCHES = {f"Switch{n}": n for n in range(2, 7)}
LOOPS = ("LoopInt", "LoopBool", "LoopDouble", "LoopString")

# attributes that change what a node does and are not modelled: refused, never ignored
PRE_POST = ("_skipIf", "_successIf", "_failureIf", "_while", "_onSuccess", "_onFailure",
            "_onHalted", "_post")
LABELS = ("name", "_description", "_uid", "_fullpath", "_autoremap")
# the attributes BT.CPP 3.8.7 does not read as ports (IsReservedPortname, basic_types.h)
V3_RESERVED = ("ID", "name", "_description")


@dataclass
class Inst:
    """One node instance of the tree."""

    id: int
    tree: Tree
    parent: int | None
    index: int                               # among the parent's children
    leaf_no: int = -1                        # leaf occurrence, left to right
    children: list[int] = field(default_factory=list)
    type: NodeType | None = None             # library node (None: a mission leaf)
    kind: str = ""                           # ACTION | CONDITION for mission leaves
    action: Action | None = None
    bound: int = 0
    keeps_status: bool = False               # an action whose parent re-ticks it when done
    params: dict = field(default_factory=dict)
    vars: dict[str, int] = field(default_factory=dict)   # local name -> variable index
    can_skip: bool = False
    child_can_skip: bool = False             # can any child return SKIPPED
    name: str | None = None                  # the XML instance name
    goal: str | None = None                  # a condition reading the mission's [goal]

    @property
    def label(self) -> str:
        head = self.tree.kind if isinstance(self.tree, Node) else self.tree.name
        return f"{head}@{self.id}" if self.name is None else f"{head}[{self.name}]@{self.id}"


def _ports(t: Leaf, scope: Scope | None) -> dict[str, str]:
    """A leaf's port attributes as BT.CPP reads them: ``{entry}`` the variable it reaches
    (:mod:`.scopes`, without ``@``; ``{=}`` and ``=`` are ``{port}``, as
    ``TreeNode::getRemappedKey``, ``src/tree_node.cpp`` 405-418, reads them), a literal as
    written."""
    out = {}
    for key, value in t.attrs:
        if is_port_name(key):
            if value in ("{=}", "="):       # getRemappedKey: the entry named as the port
                value = "{" + key + "}"
            if len(value) >= 3 and value.startswith("{") and value.endswith("}"):
                value = "{" + resolve(scope, value[1:-1]) + "}"
            out[key] = value
    return out


def where(t: Tree, source: str | None) -> dict:
    return located(getattr(t, "pos", None), source)


class HaltPlan(NamedTuple):
    """What halting an instance touches (:meth:`Builder.halt_plan`): the actions below and
    the (variable, initial value, gate) resets; ``gates``, the gate variables in the order
    the halt tests them; ``plain_actions`` and ``plain_resets`` (variable -> its value after
    the halt, as :attr:`.paths.Path.now` keeps it), the same without gates (what the halt
    does when no node below detaches)."""
    actions: list[tuple[Inst, tuple[int, ...]]]
    resets: list[tuple[int, int, tuple[int, ...]]]
    gates: tuple[int, ...]
    plain_actions: list[Inst]
    plain_resets: dict[int, tuple[str, int]]


class Builder:
    """Instances and variables of a tree (the static part of the compilation), and what
    halting an instance touches (:meth:`halt_plan`, which a :class:`~.flow.Run` asks)."""

    def __init__(self, mission: Mission, tree: Tree, source: str | None) -> None:
        self.mission = mission
        self.source = source
        facts = mission.rules.node_facts
        # the release reads version-3 XML (3.8's attributes and scripting)
        self.v3 = facts is not None and facts.xml_format == 3
        self.release = mission.rules.runs_release
        self.insts: list[Inst] = []
        self.vars: list[StateVar] = []
        self.kept: list[bool] = []          # per variable: kept by halt()
        self.status: list[bool] = []        # per variable: cleared by resetStatus()
        self.goal: list[int] = []           # variables set to 1 when the goal changes
        self.path: list[int] = []           # variables set to 1 when a path writer succeeds
        self.unmodelled: list[str] = []
        self.modelled_ports: set[str] = set()     # leaf ports that chose an [instances] model
        self._plans: dict[int, HaltPlan] = {}
        self.blackboard: dict[str, int] = {}  # declared variable -> variable index
        self._scripts: dict[int, list | None] = {}
        self.synthetic: dict = {}            # the compiler's own script variables (counts)
        self.watch: dict[str, list[str]] = {}  # entry -> the "updated" bits watching it
        self.set_keys = frozenset(set_blackboard(tree))   # the keys SetBlackboard writes
        self._walk(tree)
        self._declare()
        for d in mission.blackboard or ():
            self.blackboard[d.name] = self._var(d.name, d.size, d.init or 0, kept=True)
        for name, d in self.synthetic.items():
            self.blackboard[name] = self._var(name, d.size, d.init or 0, kept=True)

    def halt_plan(self, k: int) -> HaltPlan:
        """What halting instance ``k`` touches, worked out once: the action instances below it
        (depth first, left to right: BT.CPP's halting order) and the (variable, initial value)
        pairs its halt() resets (all but the members BT.CPP keeps). Each comes with its gate:
        the ``running`` variables of the nodes above it (``k`` included) that
        :attr:`~smtbt.nodes.base.NodeType.detaches`; the halt reaches it only if all are 1."""
        plan = self._plans.get(k)
        if plan is None:
            actions: list[tuple[Inst, tuple[int, ...]]] = []
            resets: list[tuple[int, int, tuple[int, ...]]] = []
            stack: list[tuple[int, tuple[int, ...]]] = [(k, ())]
            while stack:
                i, gate = stack.pop()
                inst = self.insts[i]
                if inst.kind == ACTION:
                    actions.append((inst, gate))
                    continue
                resets += [(var, self.vars[var].init, gate) for var in inst.vars.values()
                           if not self.kept[var]]
                detaches = _detaches(inst)
                below = gate + (inst.vars["running"],) if detaches else gate
                if inst.type is None or inst.type.halts_child:
                    stack.extend((c, below) for c in reversed(inst.children))
            gates = tuple(dict.fromkeys([g for _, _, gate in resets for g in gate]
                                        + [g for _, gate in actions for g in gate]))
            plan = self._plans[k] = HaltPlan(actions, resets, gates,
                                             [inst for inst, _ in actions],
                                             {var: ("=", init) for var, init, _ in resets})
        return plan

    def ticking_facts(self, inst: Inst) -> tuple:
        """Tests that hold whenever leaf ``inst`` is ticked: each ancestor's
        :attr:`~smtbt.nodes.base.NodeType.ticking` facts for the child the leaf is under (a
        Parallel ticks only a child that is not done). Assumed at the start of the leaf's
        control paths, they drop the paths of configurations no run reaches."""
        out: list = []
        child = inst
        while child.parent is not None:
            parent = self.insts[child.parent]
            for name, op, k in parent.type.ticking(len(parent.children), child.index):
                out.append((parent.vars[name], op, k))
            child = parent
        return tuple(out)

    def halt_scripts(self, k: int) -> list[tuple[Inst, tuple[int, ...]]] | None:
        """Where the subtree of ``k`` has ``_onHalted`` scripts (or a count read from the
        blackboard, whose halt() resets it): its action instances and the other nodes with
        them, in the order BT.CPP's halt reaches them (post-order:
        ``haltNode`` halts the children before it runs the node's script), with their gates
        (as :meth:`halt_plan`'s); None where it has none."""
        got = self._scripts.get(k, 0)
        if got == 0:
            out: list[tuple[Inst, tuple[int, ...]]] = []
            any_script = False

            def walk(i: int, gate: tuple[int, ...]) -> None:
                nonlocal any_script
                inst = self.insts[i]
                halted = "_onHalted" in inst.params.get("post", {}) or \
                    "count_steps" in inst.params      # halt() resets a count read
                any_script = any_script or halted
                if inst.kind == ACTION:
                    out.append((inst, gate))
                    return
                detaches = _detaches(inst)
                below = gate + (inst.vars["running"],) if detaches else gate
                for c in inst.children if inst.type is None or inst.type.halts_child else ():
                    walk(c, below)
                if halted:
                    out.append((inst, gate))
            walk(k, ())
            got = self._scripts[k] = out if any_script else None
        return got

    def fail(self, message: str, t: Tree) -> CompileError:
        return CompileError(message, **where(t, self.source))

    def _walk(self, tree: Tree) -> None:
        stack: list[tuple[Tree, int | None, int, Scope | None]] = [(tree, None, 0, ROOT)]
        scopes = Scopes(self.source)
        leaf_no = 0
        while stack:
            t, parent, index, scope = stack.pop()
            inst = Inst(len(self.insts), t, parent, index)
            self.insts.append(inst)
            if parent is not None:
                self.insts[parent].children.append(inst.id)
            if isinstance(t, Hole):     # a search-grammar hole: emits unknown, runs forever
                inst.leaf_no = leaf_no
                leaf_no += 1
                inst.kind = HOLE
                continue
            attrs = t.attrs
            inst.name = dict(attrs).get("name")
            for key, value in attrs:
                if key in PRE_POST and self.v3:
                    raise self.fail(f"attribute {key}={value!r}: BT.CPP 3.8 has no scripting "
                                    f"(pre- and post-condition scripts are 4.x's, from "
                                    f"4.0.1); {self.release} reads {key} as a port the node "
                                    f"does not declare and refuses the tree", t)
                if key in PRE_POST and self.mission.blackboard is None:
                    raise self.fail(f"attribute {key}={value!r}: pre- and post-condition scripts "
                                    f"are modelled only with a [blackboard] in the mission "
                                    f"(declare the variables they use, or remove it)", t)
            if isinstance(t, Leaf):
                inst.leaf_no = leaf_no
                leaf_no += 1
                self._leaf(inst, t, scope)
                self._post(inst, t, scope)
            else:
                ntype = lookup(t.kind)
                if ntype is None or ntype.category == "leaf":
                    raise self.fail(self._unknown(t.kind), t)
                if ntype.refused:
                    raise self.fail(ntype.refused, t)
                if self.mission.goal is not None and ntype.name == "GoalUpdatedController":
                    from ..nodes.nav2_readers import GOAL_UPDATED_CONTROLLER_READING
                    ntype = GOAL_UPDATED_CONTROLLER_READING    # reads the mission's goal
                if self.mission.path_writers is not None and ntype.name == "PathLongerOnApproach":
                    from ..nodes.nav2_readers import PATH_LONGER_ON_APPROACH_READING
                    ntype = PATH_LONGER_ON_APPROACH_READING    # reads the mission's path
                inst.type = ntype
                inst.params = self._params(ntype, t)
                if self.mission.blackboard is not None and ntype.name in KINDS:
                    inst.params["step"] = prepare(self.mission, t, self.source, scope)
                self._updated(inst, t, scope)
                for port in ntype.ports:
                    v = inst.params.get(port.name)
                    if port.type == "count" and isinstance(v, str):
                        decls, steps = count_steps(self.mission, t, port.name, v, inst.id,
                                                   self.source, scope)
                        self.synthetic.update(decls)
                        inst.params["count_steps"] = steps
                if ntype.name in LOOPS:
                    inst.params["loop_steps"] = loop_steps(self.mission, t, inst.params,
                                                           self.source, self.set_keys, scope)
                if ntype.name in SWITCHES:
                    inst.params["cases"] = switch_cases(self.mission, t, inst.params,
                                                        SWITCHES[ntype.name], self.source,
                                                        scope)
                self._post(inst, t, scope)
                inner = scope
                if ntype.blackboard:
                    inner = scopes.enter(scope, t)     # the subtree's own blackboard
                n = len(t.children)
                if n < ntype.min_children or (ntype.max_children is not None
                                              and n > ntype.max_children):
                    want = (f"exactly {ntype.min_children}" if ntype.min_children ==
                            ntype.max_children else f"at least {ntype.min_children}")
                    mine = (f" (a custom {ntype.category} of the mission: [nodes.{t.kind}])"
                            if is_custom(t.kind) else "")
                    raise self.fail(f"{t.kind} needs {want} child(ren), not {n}{mine}", t)
                for i in reversed(range(n)):
                    stack.append((t.children[i], inst.id, i, inner))
        # children were appended in reverse order of the stack pops: restore the order
        for inst in self.insts:
            inst.children.sort(key=lambda c: self.insts[c].index)

    def _updated(self, inst: Inst, t: Tree, scope: Scope | None = ROOT) -> None:
        """A WasEntryUpdated-like node's bit and step (:mod:`.entries`; its entry resolved
        through the ``<SubTree>`` blackboard it sits in), with a [blackboard]; without one its
        answer is the environment's choice."""
        if self.mission.blackboard is None or inst.type.name not in UPDATED_NODES:
            return
        decls, bit, key, step = updated_step(self.mission, t, inst.id, self.source, scope)
        self.synthetic.update(decls)
        self.watch.setdefault(key, []).append(bit)
        inst.params["step"] = step

    def _post(self, inst: Inst, t: Tree, scope: Scope | None = ROOT) -> None:
        """A node's pre- and post-condition steps (with a [blackboard]); they are not
        unmodelled. A ``<SubTree>``'s own run in its caller's blackboard (BT.CPP creates the
        node with the caller's, before the subtree's)."""
        if self.mission.blackboard is None:
            return
        post = prepare_post(self.mission, t, self.source, scope)
        pre = prepare_pre(self.mission, t, self.source, scope)
        if post:
            inst.params["post"] = {**inst.params.get("post", {}), **post}
        if pre:
            inst.params["pre"] = pre
        if post or pre:
            label = t.kind if isinstance(t, Node) else t.name
            drop = {f"{label}.{k}={v}" for k, v in t.attrs if k in PRE_POST}
            self.unmodelled[:] = [u for u in self.unmodelled if u not in drop]

    def _unknown(self, kind: str) -> str:
        """An older BT.CPP's name gets the BT.CPP 4 node; a slip the closest library kinds
        (:mod:`smtbt.nodes.old_names`), not the whole library."""
        return unknown_kind(kind, [n for n, t in LIBRARY.items() if t.category != "leaf"])

    def _params(self, ntype: NodeType, t: Tree) -> dict:
        given = dict(t.attrs)
        out: dict = {}
        known = {p.name for p in ntype.ports}
        other = dict(ntype.other_ports)
        for key in given:
            if key in other and key not in known:     # the other BT.CPP version's port
                raise self.fail(f"{ntype.name}: {key} is {other[key]}", t)
        for port in ntype.ports:
            if port.name in given:
                try:
                    out[port.name] = parse_port(port, given[port.name])
                except ValueError as e:
                    raise self.fail(f"{ntype.name}: {e}", t) from None
            elif port.default is None:
                raise self.fail(f"{ntype.name} needs the attribute {port.name!r}", t)
            else:
                out[port.name] = port.default
        label = t.kind if isinstance(t, Node) else t.name
        modelled = PRE_POST if self.mission.blackboard is not None else ()
        for key, value in t.attrs:
            if ntype.blackboard:
                continue          # its remappings: the scope of the names inside (scopes.py)
            if self.v3 and key.startswith("_") and key not in V3_RESERVED and \
                    not ntype.open_ports:
                raise self.fail(f"{ntype.name}: attribute {key!r}: {self.release} refuses it "
                                f"(BT.CPP 3.8 reserves only {', '.join(V3_RESERVED)}; any "
                                f"other attribute is a port, and {ntype.name} has no port "
                                f"{key})", t)
            if (key not in known and key not in LABELS and key not in modelled
                    and not btcpp_ignores(key)):      # an editor's _collapsed, _uid, ...
                if ntype.category == "leaf" or isinstance(t, Leaf) or ntype.open_ports:
                    self.unmodelled.append(f"{label}.{key}={value}")
                else:
                    raise self.fail(f"{ntype.name}: unknown attribute {key!r} (its ports: "
                                    f"{', '.join(sorted(known)) or 'none'})", t)
        return out

    def _leaf(self, inst: Inst, t: Leaf, scope: Scope | None = ROOT) -> None:
        m = self.mission
        if m.is_condition(t.name):
            inst.kind = CONDITION
            inst.goal = m.goal_reader(t.name)
            inst.params, keys = condition_leaf(m, t, inst.name, _ports(t, scope), self.source)
            self.modelled_ports |= keys
        elif m.is_action(t.name):
            inst.kind = ACTION
            inst.action, inst.params, keys = action_leaf(m, t, inst.name, _ports(t, scope),
                                                         self.source, scope)
            inst.bound = m.bound_of(inst.action)
            self.modelled_ports |= keys
        elif t.name in LIBRARY and LIBRARY[t.name].category == "leaf":
            inst.type = LIBRARY[t.name]
            if inst.type.refused:
                raise self.fail(inst.type.refused, t)
            if self.v3 and m.blackboard is not None and t.name == "SetBlackboard":
                raise self.fail("SetBlackboard with a [blackboard] is not modelled under BT.CPP "
                                "3.8 (3.8.6 writes through its output_key port, 3.8.7 into "
                                "the entry that port's value names); check without "
                                "[blackboard]", t)
            modelled = m.blackboard is not None and t.name in KINDS
            before = len(self.unmodelled)
            inst.params = self._params(inst.type, t)
            self._updated(inst, t, scope)
            if modelled:
                inst.params["step"] = prepare(m, t, self.source, scope)
                read = {f"{t.name}.{k}={v}" for k, v in t.attrs if k in ATTRS[t.name]}
                self.unmodelled[before:] = [u for u in self.unmodelled[before:]
                                            if u not in read]
            return
        elif is_custom(t.name):
            kind = LIBRARY[t.name].category
            raise self.fail(f"{t.name} is a custom {kind} of the mission ([nodes.{t.name}]) "
                            f"and needs {'one child' if kind == 'decorator' else 'children'}, "
                            f"not none", t)
        elif t.name in LIBRARY and LIBRARY[t.name].category in ("control", "decorator"):
            # (a childless <ManualSelector/>: its selectStatus() is never reached from XML)
            one = LIBRARY[t.name].category == "decorator"
            raise self.fail(f"{t.name} is a {LIBRARY[t.name].category} node and needs "
                            f"{'one child' if one else 'at least one child'}, not none (BT.CPP "
                            f"refuses it when it loads the XML: \"The node '{t.name}' must "
                            f"have {'exactly 1 child' if one else '1 or more children'}\", "
                            f"src/xml_parsing.cpp 497-511)", t)
        elif old_name_hint(t.name):     # <SequenceStar/> without children
            raise self.fail(unknown_kind(t.name, ()), t)
        else:
            raise unknown_leaf(m, t, self.source)
        for key, value in t.attrs:
            if key not in LABELS and not btcpp_ignores(key) and \
                    f"{t.name}.{key}={value}" not in self.modelled_ports:
                self.unmodelled.append(f"{t.name}.{key}={value}")

    def _declare(self) -> None:
        """Variables, bottom-up (``can_skip`` needs the children's)."""
        for inst in reversed(self.insts):
            kids = [self.insts[c].can_skip for c in inst.children]
            if inst.type is not None:
                problem = inst.type.check(len(inst.children), inst.params, kids)
                if problem:
                    raise self.fail(problem, inst.tree)
                inst.can_skip = inst.type.can_skip(inst.params, kids)
            inst.can_skip = inst.can_skip or pre_skips(inst)
            inst.child_can_skip = any(kids)
        for inst in self.insts:
            parent = self.insts[inst.parent] if inst.parent is not None else None
            ptype = parent.type if parent else None
            if "pre" in inst.params and ptype is not None and ptype.keeps_child_status(
                    len(parent.children), inst.index):
                raise self.fail(f"{', '.join(inst.params['pre'])} on a child that "
                                f"{ptype.name} ticks again before resetting it: BT.CPP skips "
                                f"the pre-condition of a completed node, and smtbt does not "
                                f"model that status yet (move the attribute to the "
                                f"{ptype.name})", inst.tree)
            if inst.type is not None and inst.type.name in LOOPS and ptype is not None and \
                    ptype.keeps_child_status(len(parent.children), inst.index):
                raise self.fail(f"{inst.type.name} as a child that {ptype.name} ticks again "
                                f"before resetting it: BT.CPP's LoopNode then goes on from "
                                f"its completed status (no new copy of the queue), which "
                                f"smtbt does not model yet", inst.tree)
            if inst.kind == ACTION:
                # only an asynchronous action (BT.CPP's StatefulActionNode, nav2's
                # BtActionNode) keeps a completed status when ticked again; a synchronous one
                # (running_bound 0: a SyncActionNode) runs again
                inst.keeps_status = inst.bound > 0 and bool(ptype and ptype.keeps_child_status(
                    len(parent.children), inst.index))
                if inst.keeps_status and any(
                        out != (inst.params.get("post", {}).get("_output"),
                                inst.params.get("post", {}).get("_free", ()))
                        for _, out in inst.params.get("by_value", ())):
                    raise self.fail(f"{inst.tree.name}: outputs that depend on a value it reads, "
                                    f"on an asynchronous action its parent ticks again when "
                                    f"done, are not modelled yet", inst.tree)
                extra = 2 if inst.keeps_status else 0
                inst.vars["progress"] = self._var(f"{inst.label}", inst.bound + 1 + extra)
            elif inst.goal is not None:
                from ..nodes.nav2_readers import goal_reader_vars
                for v in goal_reader_vars(inst.goal):
                    inst.vars[v.name] = self._var(f"{inst.label}.{v.name}", v.size, v.init,
                                                  v.kept_on_halt, v.status, v.goal, v.path)
            elif inst.type is not None:
                kids = [self.insts[c].can_skip for c in inst.children]
                for v in inst.type.variables(len(inst.children), inst.params, kids):
                    inst.vars[v.name] = self._var(f"{inst.label}.{v.name}", v.size, v.init,
                                                  v.kept_on_halt, v.status, v.goal, v.path)
                scripted = "pre" in inst.params or "_onHalted" in inst.params.get("post", {})
                if inst.type.category != "leaf" and (
                        ptype is not None and ptype.uses_prev_status
                        or scripted and "running" not in inst.vars):
                    # its status (RUNNING or not): a parent's "was idle", a pre-condition's
                    # "only when IDLE", _onHalted's "only when halted while RUNNING"
                    # (where a rule has a member of its own named "running", the status's
                    # variable has a name of its own: engines that name variables, Z3, must
                    # not make the two one; Precondition's _children_running is not its
                    # status and has its own key, "children_running")
                    own = "running" in inst.vars
                    inst.vars["running"] = self._var(
                        f"{inst.label}.{'status' if own else 'running'}", 2, status=True)
                if inst.type.uses_prev_status and any(
                        self.insts[c].type is not None and self.insts[c].type.category != "leaf"
                        for c in inst.children):
                    inst.vars["was_idle"] = self._var(f"{inst.label}.was_idle", 2)

    def _var(self, name: str, size: int, init: int = 0, kept: bool = False,
             status: bool = False, goal: bool = False, path: bool = False) -> int:
        self.vars.append(StateVar(name, size, init))
        self.kept.append(kept)
        self.status.append(status)
        if goal:
            self.goal.append(len(self.vars) - 1)
        if path:
            self.path.append(len(self.vars) - 1)
        return len(self.vars) - 1


def pre_skips(inst: Inst) -> bool:
    """May the node's pre-conditions make it return SKIPPED (``_skipIf``, ``_while``)?"""
    pre = inst.params.get("pre", {})
    return "_skipIf" in pre or "_while" in pre


def _detaches(inst: Inst) -> bool:
    """Does the instance detach (``NodeType.detaches``, for its parameters), with the status
    variable that gates the halts below it?"""
    d = inst.type.detaches if inst.type is not None else False
    return bool(d(inst.params) if callable(d) else d) and "running" in inst.vars
