"""The dynamic half of the BT.CPP compiler: one path of control flow between two events.

:class:`Run` implements the primitives the node rules are written in (:class:`smtbt.nodes.base.Ctx`)
on a :class:`~.paths.Path`: it ticks children, resumes parents, halts subtrees (recording the
running actions to halt, in BT.CPP's order) and crosses tick boundaries, until the next event:
a mission leaf's tick, or an idle tick.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NoReturn

from ..nodes.base import COMPLETED, RUNNING, SKIPPED, SUCCESS, FAILURE, Return, Tick
from ..mission import LOOP_ERROR, POST_ERROR, PRE_ERROR
from ..system import ACTION, CONDITION, HOLE, RESET
from .inst import Inst
from .instances import Builder, where
from ..script.effects import CONDITION as CONDITION_STEP, DOMAIN, FALSE, STOPS, UPDATED
from .paths import Infeasible, Path, Value
from ..errors import CompileError

# steps of one control path between two events past which it is taken to loop forever (a
# path of a finite tree takes far fewer: every step ticks, resumes or returns one node)
LOOP_LIMIT = 100_000


class Stopped(Exception):
    """A script node's error outcome: BT.CPP's tick throws (or the node left a variable
    outside its domain: ``domain``), the tree stops (its event)."""

    def __init__(self, event: str, domain: bool) -> None:
        super().__init__(event)
        self.event, self.domain = event, domain


@dataclass(frozen=True)
class Halt:
    """An action instance halted by the control flow, if it is running then."""

    inst: int
    value: Value                  # its progress value at the halt
    count: int                    # how many times the root returned before the halt
    keep_done: bool = False       # a completed status survives (its parent was not running)
    steps: int = 0                # how many script steps the path took before the halt


@dataclass(frozen=True)
class End:
    """Where a path ends: the next leaf tick, or an idle tick."""

    leaf: int | None              # instance id; None: an idle tick (or the root's completion)
    count: int                    # how many times the root returned before it
    root: str | None = None       # root_events: the root completed (SUCCESS | FAILURE)
    error: str | None = None      # a script node's error event: the tree stopped
    domain: bool = False          # ... because a variable left its declared domain


class Run:
    """One path of control flow between two events; implements the node rules' ``Ctx``."""

    def __init__(self, c: Builder, path: Path) -> None:
        self.c = c
        self.path = path
        self.halts: list[Halt] = []
        self.halted: set[int] = set()
        self.held: dict[int, Value] = {}          # halted progress vars: value at the halt
        self.count = 0                            # times the root returned on this path
        self.emitted_in_tick = True               # the starting event belongs to this tick
        self.leaf_was_idle: dict[int, bool] = {}
        self.node: Inst | None = None
        self.flow: list[tuple[int, str]] = []     # (instance, status | RESET): Transition.flow
        self.used: list[str] = []                 # blackboard variables the steps name
        self.leaf_output: dict[int, tuple] = {}   # the event's per-value outputs (library.py)
        # per tick of the path (by its count), how many script steps it had taken when that
        # tick ended (what a spec's data atoms read: the blackboard when tickOnce returned);
        # a path that starts a tick (count 1) had taken none when the one before it ended
        self.tick_ends: list[int] = []

    # -- Ctx: the primitives rules are written in -----------------------------------------
    @property
    def children(self) -> int:
        return len(self.node.children)

    @property
    def child_can_skip_any(self) -> bool:
        return self.node.child_can_skip

    def param(self, name: str) -> object:
        return self.node.params[name]

    def _v(self, name: str) -> int:
        return self.node.vars[name]

    def test(self, var: str, op: str, value: int) -> bool:
        return self.path.test(self._v(var), op, value)

    def get(self, var: str) -> int:
        return self.path.get(self._v(var))

    def known(self, var: str) -> int | None:
        return self.path.known(self._v(var))

    def set(self, var: str, value: int) -> None:
        self.path.set(self._v(var), value)

    def add(self, var: str, delta: int) -> None:
        self.path.add(self._v(var), delta)

    def choose(self, what: str) -> bool:
        return self.path.fork(2) == 0

    def script(self, kind: str, which: int | str | None = None) -> bool:
        """A script node's step (:mod:`.scripts`); not modelled without a [blackboard].
        ``which``: a Switch's case (True / False where the compiler decided it)."""
        if kind == "loop":                       # a Loop's element into its value port
            steps = self.node.params.get("loop_steps")
            return True if steps is None else self._step(steps[which], LOOP_ERROR)
        if kind == "pop":                        # a Loop's {queue}: pop, if not empty
            step = self.node.params.get("loop_steps")
            return self.path.fork(2) == 0 if step is None else self._step(step, LOOP_ERROR)
        if kind == "count":                      # a count read from the blackboard
            return self._step(self.node.params["count_steps"][which], POST_ERROR)
        if which is not None:
            case = self.node.params["cases"][which]
            if isinstance(case, bool):
                return case
            if case is None:                     # no [blackboard]: the environment's choice
                return self.path.fork(2) == 0
            return self._step(case, "Switch_error")
        step = self.node.params.get("step")
        if step is None:       # a condition or an entry's update: the environment's choice
            return self.path.fork(2) == 0 if kind in (CONDITION_STEP, UPDATED) else True
        return self._step(step, self.node.type.name + "_error")

    def throw(self, event: str) -> NoReturn:
        """The node's tick throws (a LogicError of its release): the tree stops."""
        raise Stopped(event, False)

    def _step(self, step: tuple, event: str) -> bool:
        kind, payload, used, outcomes = step
        outcome = self.path.script_step(kind, payload, outcomes)
        self.used.extend(used)
        if outcome in STOPS:
            raise Stopped(event, outcome == DOMAIN)
        return outcome != FALSE

    def _post(self, inst: Inst, status: str, ticked: bool = True) -> None:
        """The node's post-condition scripts after it returned (TreeNode::executeTick,
        checkPostConditions): ``_onSuccess`` / ``_onFailure``, then ``_post``; before them,
        an action's output ports, only where its ``tick()`` ran (``ticked``: not where a
        pre-condition gave the status, tree_node.cpp 84-117, nor a kept status)."""
        post = inst.params.get("post") or {}
        if status not in COMPLETED or not post and inst.id not in self.leaf_output:
            return
        if status == SUCCESS and ticked:
            # an action's output ports (a mission's outputs) are written inside its tick: the
            # expressions, then each free one, a choice among the values of its domain
            step, free = self.leaf_output.get(inst.id) or (post.get("_output"),
                                                            post.get("_free", ()))
            if step is not None:
                self._step(step, POST_ERROR)
            for steps in free:
                self._step(steps[self.path.fork(len(steps))], POST_ERROR)
        for key in ("_onSuccess",) if status == SUCCESS else ("_onFailure",):
            if key in post:
                self._step(post[key], POST_ERROR)
        if "_post" in post:
            self._step(post["_post"], POST_ERROR)

    def _pre(self, inst: Inst) -> str | None:
        """The node's pre-condition scripts before its tick (TreeNode::executeTick,
        checkPreConditions): while the node is IDLE, ``_failureIf``, ``_successIf``,
        ``_skipIf`` in that order, the first true one gives the status, and a false
        ``_while`` SKIPPED; while it is RUNNING only ``_while``, whose falsity halts the node
        (haltNode: its halt, then its ``_onHalted``) and gives SKIPPED. None: tick it."""
        pre = inst.params["pre"]
        if self._idle(inst):
            for key, status in (("_failureIf", FAILURE), ("_successIf", SUCCESS),
                                ("_skipIf", SKIPPED), ("_while", None)):
                if key in pre:
                    truth = self._step(pre[key], PRE_ERROR)
                    if truth and status is not None:
                        return status
                    if not truth and status is None:
                        return SKIPPED
            return None
        if "_while" in pre and not self._step(pre["_while"], PRE_ERROR):
            self._halt(inst.id, own=True)
            return SKIPPED
        return None

    def _idle(self, inst: Inst) -> bool:
        """Is the node's status IDLE before its tick (else RUNNING)? A mission condition and
        a script node always are; an action while its progress is 0."""
        if inst.kind == ACTION:
            return self.path.test(inst.vars["progress"], "==", 0)
        if "running" in inst.vars:
            return self.path.test(inst.vars["running"], "==", 0)
        return True

    def halt_child(self, i: int) -> None:
        self._halt(self.node.children[i])

    def reset_children(self) -> None:
        for k in self.node.children:
            self._halt(k)

    def reset_child_status(self, i: int) -> None:
        """haltChild of a completed child: resetStatus() only (``control_node.cpp``: halt()
        is called only on a RUNNING child), so nothing below it is halted or reset: the
        child's status variables go back to IDLE (an action's kept status, its ``running``)."""
        k = self.node.children[i]
        self.flow.append((k, RESET))
        child = self.c.insts[k]
        for var in child.vars.values():
            if self.c.status[var]:
                self.path.set(var, self.c.vars[var].init)
        if child.kind == ACTION and child.keeps_status:
            self.path.set(child.vars["progress"], 0)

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

    def unreachable(self, why: str) -> NoReturn:
        """No run reaches the path's start (the node's local invariant): no transition."""
        raise Infeasible(why)

    # -- halting --------------------------------------------------------------------------
    def _halt(self, k: int, own: bool = False) -> None:
        """BT.CPP's haltChild: running actions below get onHalted; members are reset.

        What a halted action keeps is decided on the state before the halt (its parent's
        members are reset by the same halt), then everything is reset in one pass. The
        ``_onHalted`` scripts below run in BT.CPP's order (``haltNode``: the node's halt(),
        its children's first, then its own script), each only where its node is RUNNING
        (``haltChild`` halts only a running child; ``own``: a false ``_while`` halts the
        running node itself).
        """
        self.flow.append((k, RESET))
        plan = self.c.halt_plan(k)
        if plan.gates:
            # a node that detaches passes the halt on only while it is RUNNING
            open_ = {g: self.path.test(g, "==", 1) for g in plan.gates}
            actions = [inst for inst, gate in plan.actions if all(open_[g] for g in gate)]
            resets = {var: ("=", init) for var, init, gate in plan.resets
                      if all(open_[g] for g in gate)}
        else:
            open_ = {}
            actions, resets = plan.plain_actions, plan.plain_resets
        keep = {inst.id: inst.keeps_status and self._parent_idle(inst) for inst in actions}
        now, path = self.path.now, self.path
        scripted = self.c.halt_scripts(k)

        def reached(gate: tuple[int, ...]) -> bool:   # a gate only a script node has: tested now
            for g in gate:
                if g not in open_:
                    open_[g] = self.path.test(g, "==", 1)
            return all(open_[g] for g in gate)
        order = [inst for inst, gate in scripted if reached(gate)] if scripted else actions
        for inst in order:
            if inst.kind != ACTION:        # a node with _onHalted: if it is running
                if "count_steps" in inst.params:      # halt(): repeat_count_ = 0
                    self._step(inst.params["count_steps"]["reset"], POST_ERROR)
                halted = inst.params.get("post", {}).get("_onHalted")
                # (a leaf of the library without a status variable never runs: a script)
                if halted is not None and (inst.id == k and own or "running" in inst.vars and
                                           self.path.test(inst.vars["running"], "==", 1)):
                    self._step(halted, POST_ERROR)
                continue
            var = inst.vars["progress"]
            value = now.get(var, ("+", 0))
            if inst.id not in self.halted:
                self.halted.add(inst.id)
                self.held[var] = value
                self.halts.append(Halt(inst.id, value, self.count, keep[inst.id],
                                       len(path.steps)))
            halted = inst.params.get("post", {}).get("_onHalted")
            if halted is not None and self.path.test(var, ">=", 1, value) \
                    and self.path.test(var, "<=", inst.bound, value):
                self._step(halted, POST_ERROR)  # after its onHalted: the halt event first
        for inst in actions:
            if not keep[inst.id]:
                path.set(inst.vars["progress"], 0)
        now.update(resets)            # Path.set of each (variable, initial value)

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

    def _running(self, h: Halt) -> bool:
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
        # (a mission leaf's own event ran its post-conditions in run(): a status here is a
        # pre-condition's or a kept one, without its tick)
        self._post(inst, status, ticked=not inst.kind)
        self.flow.append((inst.id, status))
        if "running" in inst.vars and status != SKIPPED:
            self.path.set(inst.vars["running"], 1 if status == RUNNING else 0)

    def _tick(self, parent: Inst, k: int):
        """Tick child instance ``k`` of ``parent``: ("emit", k) or ("status", s) or ("enter", act)."""
        child = self.c.insts[k]
        if parent.type.uses_prev_status and "was_idle" in parent.vars and child.kind == "" \
                and child.type.category != "leaf":
            idle = self.path.test(child.vars["running"], "==", 0)
            self.path.set(parent.vars["was_idle"], 1 if idle else 0)
        if "pre" in child.params:
            if child.kind != "" or child.type.category == "leaf":
                self.leaf_was_idle[k] = self._idle(child)
            got = self._pre(child)
            if got is not None:
                return "status", got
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

    def run(self, start: Inst | None, status: str | None) -> End:
        """Control flow from an event (leaf ``start`` returned ``status``) to the next one.

        ``start`` None: a tick begins (the first tick, or the tick after an idle one).
        """
        try:
            if start is not None:            # a mission leaf returned: its post-conditions
                self._post(start, status)
            return self._run(start, status)
        except Stopped as e:
            self._settle()
            return End(None, self.count, error=e.event, domain=e.domain)

    def _settle(self) -> None:
        """A stop inside a halt (an ``_onHalted`` script) may leave a node's member midway
        (a Fallback's index past its last child before its reset): the run stops there, and
        a member out of its range keeps its old value in the stopped state."""
        path = self.path
        for var, (kind, k) in list(path.now.items()):
            starts = path.start_values(var)
            if not starts:
                continue
            lo, hi = (k, k) if kind == "=" else (starts[0][0] + k, starts[-1][1] + k)
            if lo < 0 or hi >= path.sizes[var]:
                del path.now[var]

    def _run(self, start: Inst | None, status: str | None) -> End:
        insts = self.c.insts
        root = insts[0]
        node: Inst | None = start
        act = None
        if start is None:
            self.emitted_in_tick = False
        steps = 0
        while True:
            steps += 1
            if steps > LOOP_LIMIT:
                raise self._endless()
            if act is None and node is None:      # a tick begins at the root
                got = self._pre(root) if "pre" in root.params else None
                if got is not None:
                    node, act = root, Return(got)
                    continue
                if root.kind:
                    return End(root.id, self.count)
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
                return End(k, self.count)
            if what == "status":
                node, status, act = insts[k], x, None
                self._returned(node, x)
                continue
            node, act = insts[k], x

    def _endless(self) -> CompileError:
        """A control flow that ticks no mission leaf and never ends: BT.CPP 3.8's Retry or
        Repeat with -1 looping inside one tick over a child that completes without an event
        (``<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>``: BT.CPP's tick hangs)."""
        loops = [i.tree.kind for i in self.c.insts
                 if i.type is not None and i.type.name in ("RetryUntilSuccessful", "Repeat")
                 and not i.type.uses_prev_status]
        why = (f" ({', '.join(sorted(set(loops)))} loops inside one tick in BT.CPP 3.8)"
               if loops else "")
        return CompileError(f"the tick never ends: its control flow goes round without "
                            f"ticking a mission leaf{why}, so BT.CPP's tick would never "
                            f"return", **where(self.c.insts[0].tree, self.c.source))

    def _root_returned(self, root: Inst, status: str) -> End | None:
        """The tick ends (Tree::tickRoot resets a root that completed); an idle tick ends the path."""
        if status in COMPLETED or status == SKIPPED:
            for var in root.vars.values():
                if self.c.status[var]:
                    self.path.set(var, 0)
        if self.c.mission.root_events and status != RUNNING:
            # the root completed: its event is the tick's last (SKIPPED ends nav2's and
            # BT.CPP's tickWhileRunning loop too, and nav2 reports FAILED: root_f)
            return End(None, self.count, SUCCESS if status == SUCCESS else FAILURE)
        if not self.emitted_in_tick:
            # the tick ticked no leaf: it is idle unless one of its halts finds a running action
            if not any(self._running(h) for h in self.halts if h.count == self.count):
                return End(None, self.count + 1)
        self.tick_ends.append(len(self.path.steps))
        self.count += 1
        self.emitted_in_tick = False
        return None
