"""BehaviorTree.CPP 4.8.2's semantics: a tree of library nodes compiled into a system.

The compiler walks the tree once, asks the node library (:mod:`smtbt.nodes`) what each node
keeps and how it ticks, and turns the rules into guarded transitions:

* a *location* is where the next event happens: a mission leaf about to be ticked, a running
  action about to be halted (event ``Name_h``), or a tick in which nothing was ticked or
  halted (event ``idle``);
* a transition is one event followed by the control flow up to the next event, run on every
  path the node rules allow (:mod:`.paths`); where the flow halts several actions, one
  location per halt follows, in BehaviorTree.CPP's halting order (depth first, left to right);
* state belongs to node instances: each action instance counts its own RUNNING ticks and loses
  them when halted; each control or decorator keeps the members its BT.CPP class keeps.

``docs/semantics.md`` states the rules and cites the source file each follows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from ..errors import CompileError
from ..mission import IDLE, UNKNOWN, Action, Lit, Mission
from ..nodes import LIBRARY, lookup, parse_port
from ..nodes.base import COMPLETED, FAILURE, RUNNING, SKIPPED, SUCCESS, NodeType, Return, Tick
from ..system import (ACTION, CONDITION, HALT, HALTED, HOLE, IDLE_TICK, Guard, Location,
                      StateVar, System, Transition)
from ..tree import Hole, Leaf, Node, Tree
from .paper import unknown_leaf
from .paths import Infeasible, Path, TooManyPaths, Value, all_paths

MAX_TRANSITIONS = 200_000     # beyond this the tree is refused (docs/semantics.md)

_SUFFIX = {SUCCESS: "_s", FAILURE: "_f", RUNNING: "_r"}
# attributes that change what a node does and are not modelled: refused, never ignored
PRE_POST = ("_skipIf", "_successIf", "_failureIf", "_while", "_onSuccess", "_onFailure",
            "_onHalted", "_post")
LABELS = ("name", "_description", "_uid", "_fullpath", "_autoremap")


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
    name: str | None = None                  # the XML instance name

    @property
    def label(self) -> str:
        head = self.tree.kind if isinstance(self.tree, Node) else self.tree.name
        return f"{head}@{self.id}" if self.name is None else f"{head}[{self.name}]@{self.id}"


def _where(t: Tree, source: str | None) -> dict:
    pos = getattr(t, "pos", None)
    return {"source": source, "line": pos.line if pos else None,
            "column": pos.column if pos else None}


class _Builder:
    """Instances and variables of a tree (the static part of the compilation)."""

    def __init__(self, mission: Mission, tree: Tree, source: str | None) -> None:
        self.mission = mission
        self.source = source
        self.insts: list[Inst] = []
        self.vars: list[StateVar] = []
        self.kept: list[bool] = []          # per variable: kept by halt()
        self.status: list[bool] = []        # per variable: cleared by resetStatus()
        self.unmodelled: list[str] = []
        self._walk(tree)
        self._declare()

    def fail(self, message: str, t: Tree) -> CompileError:
        return CompileError(message, **_where(t, self.source))

    def _walk(self, tree: Tree) -> None:
        stack: list[tuple[Tree, int | None, int]] = [(tree, None, 0)]
        leaf_no = 0
        while stack:
            t, parent, index = stack.pop()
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
                if key in PRE_POST:
                    raise self.fail(f"attribute {key}={value!r}: pre- and post-condition scripts "
                                    f"are not modelled (remove it, or model its effect in the "
                                    f"tree)", t)
            if isinstance(t, Leaf):
                inst.leaf_no = leaf_no
                leaf_no += 1
                self._leaf(inst, t)
            else:
                ntype = lookup(t.kind)
                if ntype is None or ntype.category == "leaf":
                    raise self.fail(self._unknown(t.kind), t)
                inst.type = ntype
                inst.params = self._params(ntype, t)
                n = len(t.children)
                if n < ntype.min_children or (ntype.max_children is not None
                                              and n > ntype.max_children):
                    want = (f"exactly {ntype.min_children}" if ntype.min_children ==
                            ntype.max_children else f"at least {ntype.min_children}")
                    raise self.fail(f"{t.kind} needs {want} child(ren), not {n}", t)
                for i in reversed(range(n)):
                    stack.append((t.children[i], inst.id, i))
        # children were appended in reverse order of the stack pops: restore the order
        for inst in self.insts:
            inst.children.sort(key=lambda c: self.insts[c].index)

    def _unknown(self, kind: str) -> str:
        inner = sorted(n for n, t in LIBRARY.items() if t.category != "leaf")
        return (f"unknown node {kind!r} (supported: ->, ?, {', '.join(inner)}; leaves: the "
                f"mission's actions and conditions and "
                f"{', '.join(sorted(n for n, t in LIBRARY.items() if t.category == 'leaf'))})")

    def _params(self, ntype: NodeType, t: Tree) -> dict:
        given = dict(t.attrs)
        out: dict = {}
        known = {p.name for p in ntype.ports}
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
        for key, value in t.attrs:
            if key not in known and key not in LABELS:
                if ntype.category == "leaf" or isinstance(t, Leaf) or ntype.open_ports:
                    self.unmodelled.append(f"{label}.{key}={value}")
                else:
                    raise self.fail(f"{ntype.name}: unknown attribute {key!r} (its ports: "
                                    f"{', '.join(sorted(known)) or 'none'})", t)
        return out

    def _leaf(self, inst: Inst, t: Leaf) -> None:
        m = self.mission
        if m.is_condition(t.name):
            inst.kind = CONDITION
        elif m.is_action(t.name):
            inst.kind = ACTION
            inst.action = m.instance_action(t.name, inst.name)
            assert inst.action is not None
            inst.bound = m.bound_of(inst.action)
        elif t.name in LIBRARY and LIBRARY[t.name].category == "leaf":
            inst.type = LIBRARY[t.name]
            inst.params = self._params(inst.type, t)
            return
        else:
            raise unknown_leaf(m, t, self.source)
        for key, value in t.attrs:
            if key not in LABELS:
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
        for inst in self.insts:
            parent = self.insts[inst.parent] if inst.parent is not None else None
            ptype = parent.type if parent else None
            if inst.kind == ACTION:
                inst.keeps_status = bool(ptype and ptype.keeps_child_status(
                    len(parent.children), inst.index))
                extra = 2 if inst.keeps_status else 0
                inst.vars["progress"] = self._var(f"{inst.label}", inst.bound + 1 + extra)
            elif inst.type is not None:
                kids = [self.insts[c].can_skip for c in inst.children]
                for v in inst.type.variables(len(inst.children), inst.params, kids):
                    inst.vars[v.name] = self._var(f"{inst.label}.{v.name}", v.size, v.init,
                                                  v.kept_on_halt, v.status)
                if ptype is not None and ptype.uses_prev_status and inst.type.category != "leaf":
                    inst.vars["running"] = self._var(f"{inst.label}.running", 2, status=True)
                if inst.type.uses_prev_status and any(
                        self.insts[c].type is not None and self.insts[c].type.category != "leaf"
                        for c in inst.children):
                    inst.vars["was_idle"] = self._var(f"{inst.label}.was_idle", 2)

    def _var(self, name: str, size: int, init: int = 0, kept: bool = False,
             status: bool = False) -> int:
        self.vars.append(StateVar(name, size, init))
        self.kept.append(kept)
        self.status.append(status)
        return len(self.vars) - 1


@dataclass(frozen=True)
class _Halt:
    """An action instance halted by the control flow, if it is running then."""

    inst: int
    value: Value                  # its progress value at the halt
    count: int                    # how many times the root returned before the halt
    keep_done: bool = False       # a completed status survives (its parent was not running)


@dataclass(frozen=True)
class _End:
    """Where a path ends: the next leaf tick, or an idle tick."""

    leaf: int | None              # instance id; None: an idle tick
    count: int                    # how many times the root returned before it


class _Run:
    """One path of control flow between two events; implements the node rules' ``Ctx``."""

    def __init__(self, c: "_Compiler", path: Path) -> None:
        self.c = c
        self.path = path
        self.halts: list[_Halt] = []
        self.halted: set[int] = set()
        self.held: dict[int, Value] = {}          # halted progress vars: value at the halt
        self.count = 0                            # times the root returned on this path
        self.emitted_in_tick = True               # the starting event belongs to this tick
        self.leaf_was_idle: dict[int, bool] = {}
        self.node: Inst | None = None

    # -- Ctx: the primitives rules are written in -----------------------------------------
    @property
    def children(self) -> int:
        return len(self.node.children)

    @property
    def child_can_skip_any(self) -> bool:
        return any(self.c.insts[k].can_skip for k in self.node.children)

    def param(self, name: str) -> object:
        return self.node.params[name]

    def _v(self, name: str) -> int:
        return self.node.vars[name]

    def test(self, var: str, op: str, value: int) -> bool:
        return self.path.test(self._v(var), op, value)

    def get(self, var: str) -> int:
        return self.path.get(self._v(var))

    def set(self, var: str, value: int) -> None:
        self.path.set(self._v(var), value)

    def add(self, var: str, delta: int) -> None:
        self.path.add(self._v(var), delta)

    def choose(self, what: str) -> bool:
        return self.path.fork(2) == 0

    def halt_child(self, i: int) -> None:
        self._halt(self.node.children[i])

    def reset_children(self) -> None:
        for k in self.node.children:
            self._halt(k)

    def child_was_idle(self, i: int) -> bool:
        k = self.node.children[i]
        if k in self.leaf_was_idle:
            return self.leaf_was_idle[k]
        child = self.c.insts[k]
        if child.kind:             # a mission leaf: conditions are IDLE before each tick
            return True
        return self.path.test(self.node.vars["was_idle"], "==", 1)

    def child_can_skip(self, i: int) -> bool:
        return self.c.insts[self.node.children[i]].can_skip

    # -- halting --------------------------------------------------------------------------
    def _halt(self, k: int) -> None:
        """BT.CPP's haltChild: running actions below get onHalted; members are reset.

        What a halted action keeps is decided on the state before the halt (its parent's
        members are reset by the same halt), then everything is reset in one pass.
        """
        order: list[Inst] = []
        stack = [k]
        while stack:
            inst = self.c.insts[stack.pop()]
            stack.extend(reversed(inst.children))
            order.append(inst)
        keep = {inst.id: inst.keeps_status and self._parent_idle(inst)
                for inst in order if inst.kind == ACTION}
        for inst in order:
            if inst.kind == ACTION:
                var = inst.vars["progress"]
                if inst.id not in self.halted:
                    self.halted.add(inst.id)
                    value = self.path.now.get(var, ("+", 0))
                    self.held[var] = value
                    self.halts.append(_Halt(inst.id, value, self.count, keep[inst.id]))
                if not keep[inst.id]:
                    self.path.set(var, 0)
                continue
            for name, var in inst.vars.items():
                if not self.c.kept[var]:
                    self.path.set(var, self.c.vars[var].init)

    def _parent_idle(self, leaf: Inst) -> bool:
        """Is the parent that keeps ``leaf``'s status not RUNNING (so not halted, only reset)?

        IfThenElse returns FAILURE after its condition failed without resetting it; a later
        resetChildren() of its parent resets only the IfThenElse's own status.
        """
        parent = self.c.insts[leaf.parent]
        if "branch" in parent.vars:
            return self.path.test(parent.vars["branch"], "==", 0) and not (
                self.path.test(leaf.vars["progress"], ">=", 1)
                and self.path.test(leaf.vars["progress"], "<=", leaf.bound))
        return False

    def _enter(self, inst: Inst):
        self.node = inst
        return inst.type.enter(self)

    def _running(self, h: _Halt) -> bool:
        """Is the halted action ``h`` running at its halt (a test on the start state)?"""
        inst = self.c.insts[h.inst]
        var = inst.vars["progress"]
        return (self.path.test(var, ">=", 1, h.value)
                and self.path.test(var, "<=", inst.bound, h.value))

    def _resume(self, inst: Inst, i: int, status: str):
        self.node = inst
        return inst.type.resume(self, i, status)

    def _returned(self, inst: Inst, status: str) -> None:
        """Bookkeeping of a node's own status after it returned (TreeNode::executeTick)."""
        if status == SKIPPED and not inst.can_skip:
            raise Infeasible     # only from a start state no run reaches
        if "running" in inst.vars and status != SKIPPED:
            self.path.set(inst.vars["running"], 1 if status == RUNNING else 0)

    def _tick(self, parent: Inst, k: int):
        """Tick child instance ``k`` of ``parent``: ("emit", k) or ("status", s) or ("enter", act)."""
        child = self.c.insts[k]
        if parent.type.uses_prev_status and "was_idle" in parent.vars and child.kind == "" \
                and child.type.category != "leaf":
            idle = self.path.test(child.vars["running"], "==", 0)
            self.path.set(parent.vars["was_idle"], 1 if idle else 0)
        if child.kind in (CONDITION, HOLE):
            return "emit", k
        if child.kind == ACTION:
            if child.keeps_status:
                var = child.vars["progress"]
                if self.path.test(var, ">", child.bound):
                    done = self.path.test(var, "==", child.bound + 1)
                    self.leaf_was_idle[k] = False
                    return "status", SUCCESS if done else FAILURE
            return "emit", k
        if child.type.category == "leaf":
            self.node = child
            was_idle = "running" not in child.vars or self.path.test(child.vars["running"],
                                                                     "==", 0)
            self.leaf_was_idle[k] = was_idle
            return "status", child.type.leaf(self)
        return "enter", self._enter(child)

    def run(self, start: Inst | None, status: str | None) -> _End:
        """Control flow from an event (leaf ``start`` returned ``status``) to the next one.

        ``start`` None: a tick begins (the first tick, or the tick after an idle one).
        """
        insts = self.c.insts
        root = insts[0]
        node: Inst | None = start
        act = None
        if start is None:
            self.emitted_in_tick = False
        while True:
            if act is None and node is None:      # a tick begins at the root
                if root.kind:
                    return _End(root.id, self.count)
                if root.type.category == "leaf":
                    self.node = root
                    node, act = root, Return(root.type.leaf(self))
                    continue
                node, act = root, self._enter(root)
                continue
            if act is None:                        # node returned `status` to its parent
                if node.parent is None:
                    return_end = self._root_returned(node, status)
                    if return_end is not None:
                        return return_end
                    node, act = None, None
                    continue
                parent = insts[node.parent]
                act = self._resume(parent, node.index, status)
                node = parent
                continue
            if isinstance(act, Return):
                self._returned(node, act.status)
                status, act = act.status, None
                continue
            assert isinstance(act, Tick)
            k = node.children[act.child]
            what, x = self._tick(node, k)
            if what == "emit":
                return _End(k, self.count)
            if what == "status":
                node, status, act = insts[k], x, None
                self._returned(node, x)
                continue
            node, act = insts[k], x

    def _root_returned(self, root: Inst, status: str) -> _End | None:
        """The tick ends (Tree::tickRoot resets a root that completed); an idle tick ends the path."""
        if status in COMPLETED or status == SKIPPED:
            for var in root.vars.values():
                if self.c.status[var]:
                    self.path.set(var, 0)
        if not self.emitted_in_tick:
            # the tick ticked no leaf: it is idle unless one of its halts finds a running action
            if not any(self._running(h) for h in self.halts if h.count == self.count):
                return _End(None, self.count + 1)
        self.count += 1
        self.emitted_in_tick = False
        return None


class _Compiler:
    def __init__(self, mission: Mission, tree: Tree, source: str | None) -> None:
        b = _Builder(mission, tree, source)
        self.mission = mission
        self.insts = b.insts
        self.vars = b.vars
        self.kept = b.kept
        self.status = b.status
        self.unmodelled = b.unmodelled
        self.sizes = [v.size for v in self.vars]
        self.locations: list[Location] = []
        self.loc_index: dict[tuple, int] = {}
        self.transitions: list[Transition] = []
        self.todo: list[tuple] = []

    # -- locations ------------------------------------------------------------------------
    def location(self, key: tuple) -> int:
        got = self.loc_index.get(key)
        if got is not None:
            return got
        n = len(self.locations)
        kind, tick_start = key[0], key[-1]
        if kind == "leaf":
            inst = self.insts[key[1]]
            name = inst.tree.symbol if isinstance(inst.tree, Hole) else inst.tree.name
            loc = Location(n, name, inst.kind, inst.leaf_no, tick_start, inst.name)
        elif kind == "halt":
            halts, j = key[1], key[2]
            inst = self.insts[halts[j][0]]
            loc = Location(n, inst.tree.name, HALT, inst.leaf_no, tick_start, inst.name)
        else:
            loc = Location(n, IDLE, IDLE_TICK, -1, True)
        self.locations.append(loc)
        self.loc_index[key] = n
        self.todo.append(key)
        return n

    # -- the events of a location ---------------------------------------------------------
    def leaf_outcomes(self, inst: Inst) -> list[tuple[str, str, Guard, tuple[Lit, ...],
                                                      Value | None, bool | None, tuple]]:
        """(event, status, condition guard, sets, progress value after, was idle, tests)."""
        if inst.kind == HOLE:
            return [(UNKNOWN, RUNNING, Guard(), (), None, False, ())]
        if inst.kind == CONDITION:
            lit = ((inst.tree.name, True),)
            return [(inst.tree.name + "_s", SUCCESS, Guard(lit), (), None, True, ()),
                    (inst.tree.name + "_f", FAILURE, Guard(lit, holds=False), (), None, True,
                     ())]
        a = inst.action
        var, n = inst.vars["progress"], inst.bound
        done_s = ("=", n + 1) if inst.keeps_status else ("=", 0)
        done_f = ("=", n + 2) if inst.keeps_status else ("=", 0)
        parent = self.insts[inst.parent] if inst.parent is not None else None
        split = bool(parent and parent.type.uses_prev_status)
        out = []
        starts = [(True, ((var, "==", 0),)), (False, ((var, ">=", 1), (var, "<=", n)))] \
            if split and n > 0 else [(None, ((var, "<=", n),) if inst.keeps_status else ())]
        name = inst.tree.name
        for idle, tests in starts:
            if split and n == 0:
                idle = True
            if a.requires:
                out.append((name + "_f", FAILURE, Guard(a.requires, holds=False), a.on_failure,
                            done_f, idle, tests))
            if n > 0:
                out.append((name + "_r", RUNNING, Guard(a.requires), a.on_running, ("+", 1),
                            idle, tests + ((var, "<", n),)))
            out.append((name + "_s", SUCCESS, Guard(a.requires), a.results, done_s, idle, tests))
            if a.may_fail:
                out.append((name + "_f", FAILURE, Guard(a.requires), a.on_failure, done_f,
                            idle, tests))
        return out

    def build(self) -> System:
        initial: list[tuple[int, tuple[int, ...]]] = []
        init_vals = [v.init for v in self.vars]
        pinned = tuple((k, "==", v) for k, v in enumerate(init_vals))
        for end, path, run in self.paths(None, None, pinned):
            # halts before the first event find nothing running (every action starts idle)
            vals = list(init_vals)
            for var, op, k in path.updates():
                vals[var] = k if op == "=" else vals[var] + k
            ok = all(_holds(t, init_vals) for t in path.guard())
            if not ok:
                continue
            key = ("leaf", end.leaf, True) if end.leaf is not None else ("idle", True)
            entry = (self.location(key), tuple(vals))
            if entry not in initial:
                initial.append(entry)
        while self.todo:
            key = self.todo.pop()
            self.events_of(key)
        return initial

    def paths(self, start: Inst | None, status: str | None, prior: tuple,
              after: Value | None = None, var: int | None = None, was_idle: bool | None = None,
              count: int = 0):
        """Every control path after an event: (end, path, run)."""
        def go(path: Path):
            for v, op, k in prior:
                if not path.test(v, op, k):
                    raise Infeasible
            if var is not None and after is not None:
                kind, k = after
                path.set(var, k) if kind == "=" else path.add(var, k)
            run = _Run(self, path)
            if start is not None and was_idle is not None:
                run.leaf_was_idle[start.id] = was_idle
            run.count = count
            end = run.run(start, status)
            return end, path, run
        return list(all_paths(self.sizes, go))

    def events_of(self, key: tuple) -> None:
        src = self.loc_index[key]
        if key[0] == "leaf":
            inst = self.insts[key[1]]
            for event, status, guard, sets, after, idle, tests in self.leaf_outcomes(inst):
                var = inst.vars.get("progress")
                for end, path, run in self.paths(inst, status, tests, after, var, idle):
                    self.emit(src, event, status, guard, sets, path, run, end)
        elif key[0] == "idle":
            for end, path, run in self.paths(None, None, (), count=1):
                self.emit(src, IDLE, RUNNING, Guard(), (), path, run, end)
        else:
            self.halt_events(src, key)

    def _target(self, end: _End, prev_count: int) -> int:
        if end.leaf is None:
            return self.location(("idle", True))
        return self.location(("leaf", end.leaf, end.count > prev_count))

    def emit(self, src: int, event: str, status: str, guard: Guard, sets: tuple[Lit, ...],
             path: Path, run: _Run, end: _End) -> None:
        """Transitions for one control path: straight to the next event, or into halts."""
        halts = tuple((h.inst, h.count, h.keep_done) for h in run.halts)
        base_tests = path.guard()
        now = dict(path.now)
        for var, value in run.held.items():   # a halted action's progress: the halt resets it
            now[var] = value
        updates = path.updates(now)
        # which halted action is the first that is running (linear: first-running order)
        for j, h in enumerate(run.halts):
            inst = self.insts[h.inst]
            var = inst.vars["progress"]
            tests = []
            for earlier in run.halts[:j]:
                e = self.insts[earlier.inst]
                tests.append(("idle", e.vars["progress"], earlier.value, e.bound,
                              earlier.keep_done))
            tests.append(("running", var, h.value, inst.bound, False))
            extra = _chain_tests(path, tests)
            if extra is None:
                continue
            ts = h.count > 0
            target = self.location(("halt", halts, j, end.leaf, end.count, ts))
            self._add(src, event, status, guard, sets, base_tests + extra[0],
                      _merge(updates, extra[1]), target, ts)
        tests = []
        for h in run.halts:
            e = self.insts[h.inst]
            tests.append(("idle", e.vars["progress"], h.value, e.bound, h.keep_done))
        extra = _chain_tests(path, tests)
        if extra is not None:
            target = self._target(end, 0)
            self._add(src, event, status, guard, sets, base_tests + extra[0],
                      _merge(updates, extra[1]), target, self.locations[target].tick_start)

    def halt_events(self, src: int, key: tuple) -> None:
        _, halts, j, leaf, end_count, _ts = key
        inst = self.insts[halts[j][0]]
        var = inst.vars["progress"]
        base = ((var, "=", 0),)
        event = inst.tree.name + "_h"
        for k in range(j + 1, len(halts) + 1):
            tests: list = []
            resets: list = []
            for m in range(j + 1, min(k, len(halts))):
                e = self.insts[halts[m][0]]
                tests += _not_running(e)
                if e.keeps_status and not halts[m][2]:
                    resets.append((e.vars["progress"], "=", 0))
            if k < len(halts):
                e = self.insts[halts[k][0]]
                tests += [(e.vars["progress"], ">=", 1), (e.vars["progress"], "<=", e.bound)]
                ts = halts[k][1] > halts[j][1]
                target = self.location(("halt", halts, k, leaf, end_count, ts))
            else:
                # none after j is running: on to the next leaf (or idle)
                for m in range(j + 1, len(halts)):
                    e = self.insts[halts[m][0]]
                    tests += _not_running(e)
                    if e.keeps_status and not halts[m][2]:
                        resets.append((e.vars["progress"], "=", 0))
                target = self._target(_End(leaf, end_count), halts[j][1])
            tests = _simplify(tests, self.sizes)
            if tests is None:
                continue
            self._add(src, event, HALTED, Guard(tests=tuple(tests)), (),
                      (), base + tuple(resets), target, self.locations[target].tick_start)

    def _add(self, src: int, event: str, status: str, guard: Guard, sets: tuple[Lit, ...],
             tests: tuple, updates: tuple, target: int, ends: bool) -> None:
        tests = _simplify(list(guard.tests) + list(tests), self.sizes)
        if tests is None:
            return
        g = Guard(guard.literals, guard.holds, tuple(tests))
        if len(self.transitions) >= MAX_TRANSITIONS:
            raise TooManyPaths(f"more than {MAX_TRANSITIONS} transitions")
        self.transitions.append(Transition(src, event, status, g, sets, tuple(updates), target,
                                           ends))


def _not_running(e: Inst) -> list:
    var = e.vars["progress"]
    if not e.keeps_status:
        return [(var, "==", 0)]
    return [(var, "!=", v) for v in range(1, e.bound + 1)]


def _holds(test: tuple, vals: list[int]) -> bool:
    from ..system import TEST_OPS
    var, op, k = test
    return TEST_OPS[op](vals[var], k)


def _merge(updates: tuple, extra: tuple) -> tuple:
    out = dict((u[0], u) for u in updates)
    for u in extra:
        out[u[0]] = u
    return tuple(out[k] for k in sorted(out))


def _chain_tests(path: Path, wanted: list) -> tuple[tuple, tuple] | None:
    """Tests on the start state for "these halted actions are idle, the last one running".

    Each item: (kind, var, value at the halt, bound). A halted action's value at the halt is
    its start value or what the event made it; non-running ones that keep a done status are
    reset by the transition. None: contradicts what the path knows.
    """
    tests: list = []
    resets: list = []
    for kind, var, value, bound, keep in wanted:
        starts = path.start_values(var)
        vals = {s: path.value_of(var, s, value) for s in starts}
        want = [s for s, v in vals.items() if (1 <= v <= bound) == (kind == "running")]
        if not want:
            return None
        if len(want) < len(starts):
            lo, hi = min(want), max(want)
            if len(want) == hi - lo + 1:
                tests += [(var, ">=", lo), (var, "<=", hi)]
            else:
                tests += [(var, "!=", s) for s in starts if s not in want]
        if kind == "idle" and not keep and any(v > bound for s, v in vals.items() if s in want):
            resets.append((var, "=", 0))
    return tuple(tests), tuple(resets)


def _simplify(tests: list, sizes: list[int]) -> list | None:
    """Drop tests every value passes; None if some variable has no value left."""
    from ..system import TEST_OPS
    allowed: dict[int, set[int]] = {}
    for var, op, k in tests:
        cur = allowed.setdefault(var, set(range(sizes[var])))
        cur &= {v for v in range(sizes[var]) if TEST_OPS[op](v, k)}
    out = []
    for var in sorted(allowed):
        vals = allowed[var]
        if not vals:
            return None
        if len(vals) == sizes[var]:
            continue
        lo, hi = min(vals), max(vals)
        if lo == hi:
            out.append((var, "==", lo))
        elif len(vals) == hi - lo + 1:
            if lo > 0:
                out.append((var, ">=", lo))
            if hi < sizes[var] - 1:
                out.append((var, "<=", hi))
        else:
            out += [(var, "!=", v) for v in range(sizes[var]) if v not in vals]
    return out


def compile_btcpp(mission: Mission, tree: Tree, source: str | None = None) -> System:
    c = _Compiler(mission, tree, source)
    try:
        initial = c.build()
    except TooManyPaths as e:
        # nested Parallel nodes multiply the control paths of one step: not yet scalable
        raise CompileError(f"the tree is too large for the btcpp compiler ({e}; nested "
                           f"Parallel nodes multiply them)", **_where(tree, source)) from None
    init = tuple(mission.initial_value(x) for x in mission.conditions)
    return System(mission, tree, mission.conditions, init, mission.volatile, tuple(c.vars),
                  tuple(c.locations), tuple(c.transitions), tuple(initial), "btcpp",
                  tuple(c.unmodelled))
