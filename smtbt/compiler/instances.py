"""The static half of the BT.CPP compiler: a tree's node instances and their variables.

Each node of the tree becomes an :class:`Inst`: its node type from the library, its parsed
ports, its children, and the finite-domain variables its rule keeps (an action instance's
progress, a Sequence's index, ...). Checks that need only the tree (unknown nodes, children
counts, port values, pre/post-condition attributes, what the library's ``check`` refuses)
fail here, located at the node.
"""

from __future__ import annotations

from ..errors import CompileError
from ..mission import Mission
from ..nodes.custom import is_custom
from ..nodes import LIBRARY, lookup, parse_port
from ..nodes.attributes import btcpp_ignores, is_port_name
from ..nodes.old_names import old_name_hint, unknown_kind
from ..nodes.base import NodeType
from ..system import ACTION, CONDITION, HOLE, StateVar
from ..tree import Hole, Leaf, Node, Tree, located
from .halts import HaltPlan, HaltPlans
from .inst import Inst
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


class Builder(HaltPlans):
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
