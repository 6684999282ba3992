"""An executable reference for nav2's control and decorator nodes, independent of smtbt.

What it is for: the scenario, lockstep and Spin tests of nav2's nodes compare smtbt's compiled
system with this interpreter. It must stay the independent side: it never imports ``smtbt``
and knows nothing of smtbt's tick rules. It reads the same BT.CPP v4 XML that BT.CPP would
(``smtbt export``'s output) and runs it.

Why not the real BT.CPP: PyPI ``behaviortreepy`` 0.1.4 (BT.CPP 4.8.2) cannot register a Python
control node (``ControlNode`` has no constructor bound) and its ``register_simple_decorator``
always ticks the child before calling back (``SimpleDecoratorNode::tick``), so nav2's
decorators, which decide whether to tick the child, cannot run inside it. So the BT.CPP node
contract and the few BT.CPP nodes the random trees mix in are transcribed here too, from
BehaviorTree.CPP 4.8.2 (tag ``4.8.2``); the lockstep test checks this BT.CPP part against the
real BT.CPP on random trees.

Every class names the source file it follows (facts, not code: nav2 is Apache-2.0, BT.CPP MIT):

* BT.CPP 4.8.2: ``src/tree_node.cpp`` (``TreeNode::executeTick``: a SKIPPED result leaves the
  status as it was, so a node that did ``setStatus(RUNNING)`` before returning SKIPPED stays
  RUNNING; ``haltNode`` calls ``halt()``), ``src/control_node.cpp`` (``halt()`` =
  ``resetChildren()`` + ``resetStatus()``; ``haltChild(i)``/``resetChildren()`` call the
  child's ``halt()`` only when it is RUNNING and always reset it to IDLE),
  ``src/decorator_node.cpp`` (``executeTick`` resets a child that completed; ``resetChild``),
  ``src/action_node.cpp`` (``StatefulActionNode``: ``onStart`` when IDLE, ``onRunning`` when
  RUNNING, otherwise its completed status again without a call; ``halt()`` calls
  ``onHalted`` only when RUNNING), ``src/bt_factory.cpp`` (``Tree::tickExactlyOnce``: one root
  ``executeTick``, the root's status reset when it completed), ``include/.../basic_types.h``
  (``isStatusActive``: not IDLE, not SKIPPED).
* nav2 (ros-navigation/navigation2 a3a97043, ``nav2_behavior_tree/``): ``plugins/control/*.cpp``
  and ``plugins/decorator/*.cpp``, named per class.

The leaves follow a mission's leaf model per node instance, as ``btcpp_harness`` does (an
action is a StatefulActionNode with a progress counter ``k``; a condition reads the world), and
the same chooser protocol: ``action(instance, allowed)`` and ``volatile(tick, conds,
volatile)``, plus ``env(instance, node_id, what)`` for what nav2 reads from time, odometry,
the goal or the path (``what`` says which decision). Events are ``(instance, "ID_x")``.
"""

from __future__ import annotations

import copy
import itertools
import random
import weakref
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Any, Callable

IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED = "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"
OUTCOMES = ("s", "r", "f")


def is_active(s: str) -> bool:            # BT::isStatusActive (basic_types.h)
    return s not in (IDLE, SKIPPED)


def is_completed(s: str) -> bool:         # BT::isStatusCompleted (basic_types.h)
    return s in (SUCCESS, FAILURE)


class TreeError(Exception):
    """The XML names a node this reference does not know, or breaks a node's contract (BT.CPP
    or nav2 would throw: wrong children count, a child returning IDLE)."""


# ---------------------------------------------------------------------------------------------
# The BT.CPP node contract


class Node:
    """``BT::TreeNode`` (src/tree_node.cpp), without pre/post-condition scripts."""

    members: tuple[str, ...] = ()     # the state a test compares (besides the status)

    def __init__(self, rt: "Runtime", name: str, node_id: str, ports: dict[str, str]):
        # a weak reference: a runtime and its nodes make no cycle, so that the copies the
        # search in ``admits`` makes are freed when dropped, not left to the collector
        self.rt = rt if isinstance(rt, weakref.ProxyType) else weakref.proxy(rt)
        self.name, self.id, self.ports = name, node_id, ports
        self.status = IDLE

    def execute_tick(self) -> str:
        new = self.tick()
        if new == IDLE:
            raise TreeError(f"{self.id} returned IDLE")
        if new != SKIPPED:            # "preserve the IDLE state if skipped"
            self.status = new
        self.rt.returned[self.name] = new
        return new

    def tick(self) -> str:
        raise NotImplementedError

    def halt(self) -> None:
        self.status = IDLE

    def halt_node(self) -> None:      # TreeNode::haltNode: halt() (+ _onHalted, not used)
        self.halt()

    def reset_status(self) -> None:
        self.status = IDLE

    def set_status(self, s: str) -> None:
        self.status = s

    def walk(self):
        yield self

    def key(self) -> tuple:
        return (self.status,) + tuple(getattr(self, m) for m in self.members)

    # ports (TreeNode::getInput)
    def port(self, name: str, default: Any, kind: Callable[[str], Any]) -> Any:
        raw = self.ports.get(name)
        return default if raw is None else kind(raw)


def _bool(raw: str) -> bool:
    low = raw.strip().lower()
    if low in ("true", "1"):
        return True
    if low in ("false", "0"):
        return False
    raise TreeError(f"bad bool {raw!r}")


def _no_idle(s: str, who: Node) -> str:
    """Every control here throws when a child returns IDLE (BT.CPP: LogicError "A children
    should not return IDLE"; nav2: "Invalid node status" / "A child node must never return
    IDLE")."""
    if s == IDLE:
        raise TreeError(f"{who.id} '{who.name}': a child returned IDLE")
    return s


class ControlNode(Node):
    """``BT::ControlNode`` (src/control_node.cpp)."""

    def __init__(self, *a, children: list[Node]):
        super().__init__(*a)
        self.children = children

    def tick_child(self, i: int) -> str:
        return _no_idle(self.children[i].execute_tick(), self)

    def halt(self) -> None:
        self.reset_children()
        self.reset_status()

    def reset_children(self) -> None:
        for c in self.children:
            if c.status == RUNNING:
                c.halt_node()
            c.reset_status()

    def halt_child(self, i: int) -> None:
        c = self.children[i]
        if c.status == RUNNING:
            c.halt_node()
        c.reset_status()

    def halt_children(self) -> None:
        for i in range(len(self.children)):
            self.halt_child(i)

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()


class DecoratorNode(Node):
    """``BT::DecoratorNode`` (src/decorator_node.cpp)."""

    def __init__(self, *a, children: list[Node]):
        super().__init__(*a)
        if len(children) != 1:
            raise TreeError(f"{self.id} must have exactly one child")
        self.child = children[0]

    def halt(self) -> None:
        self.reset_child()
        self.reset_status()

    def reset_child(self) -> None:
        if self.child.status == RUNNING:
            self.child.halt_node()
        self.child.reset_status()

    def execute_tick(self) -> str:
        s = Node.execute_tick(self)
        if self.child.status in (SUCCESS, FAILURE):
            self.child.reset_status()
        return s

    def walk(self):
        yield self
        yield from self.child.walk()


# ---------------------------------------------------------------------------------------------
# Leaves


class Action(Node):
    """A mission action as ``btcpp_harness`` registers it (``register_simple_stateful_action``):
    ``BT::StatefulActionNode`` (src/action_node.cpp) whose onStart sets ``k = 0`` and whose
    onStart/onRunning then fail if the requirement is false, else let the chooser pick among
    s, r (while ``k < running_bound``), f (when ``may_fail``); onHalted emits ``_h``."""

    members = ("k",)

    def __init__(self, *a, model: Any):
        super().__init__(*a)
        self.model, self.k = model, 0

    def tick(self) -> str:
        if self.status == IDLE:
            self.k = 0                      # onStart
            return self._step()
        if self.status == RUNNING:
            return self._step()             # onRunning
        return self.status                  # completed and not reset: no call

    def halt(self) -> None:
        if self.status == RUNNING:
            self.rt.emit(self.name, self.id + "_h")     # onHalted
        self.reset_status()

    def _step(self) -> str:
        m, world = self.model, self.rt.world
        if not all(world[c] == v for c, v in m.requires):
            x = "f"
        else:
            allowed = [x for x in OUTCOMES if x == "s" or (x == "r" and self.k < m.running_bound)
                       or (x == "f" and m.may_fail)]
            x = self.rt.chooser.action(self.name, allowed)
            if x not in allowed:
                raise ValueError(f"chooser answered {x!r} for {self.name}, allowed {allowed}")
        if x == "r":
            self.k += 1
        if x == "s" and self.id in (self.rt.path_writers or ()):
            self.rt.path += 1                   # a new path on the blackboard
        for c, v in {"s": m.results, "r": m.on_running, "f": m.on_failure}[x]:
            world[c] = v
        self.rt.emit(self.name, f"{self.id}_{x}")
        return {"s": SUCCESS, "r": RUNNING, "f": FAILURE}[x]


class SyncAction(Action):
    """A mission action as a ``BT::SyncActionNode`` (src/action_node.cpp): its tick runs at
    every tick, whatever its status (nav2's selectors and path utilities are such nodes);
    it never returns RUNNING (its model's running bound must be 0)."""

    def tick(self) -> str:
        if self.model.running_bound:
            raise TreeError(f"{self.id}: a SyncActionNode cannot run")
        self.k = 0
        return self._step()


class Condition(Node):
    """``BT::SimpleConditionNode`` (src/condition_node.cpp): the callback at every tick."""

    def tick(self) -> str:
        ok = self.rt.world[self.id]
        self.rt.emit(self.name, self.id + ("_s" if ok else "_f"))
        return SUCCESS if ok else FAILURE


class AlwaysSuccess(Node):        # include/behaviortree_cpp/actions/always_success_node.h
    def tick(self) -> str:
        return SUCCESS


class AlwaysFailure(Node):        # include/behaviortree_cpp/actions/always_failure_node.h
    def tick(self) -> str:
        return FAILURE


# ---------------------------------------------------------------------------------------------
# BT.CPP 4.8.2 controls and decorators the random trees mix in


class Sequence(ControlNode):
    """src/controls/sequence_node.cpp (not async)."""

    members = ("idx", "skipped")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.idx = self.skipped = 0

    def halt(self) -> None:
        self.idx = self.skipped = 0
        ControlNode.halt(self)

    def tick(self) -> str:
        n = len(self.children)
        if not is_active(self.status):
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            s = self.tick_child(self.idx)
            if s == RUNNING:
                return RUNNING
            if s == FAILURE:
                self.reset_children()
                self.idx = 0
                return s
            if s == SUCCESS:
                self.idx += 1
            elif s == SKIPPED:
                self.idx += 1
                self.skipped += 1
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = self.skipped = 0
        return SKIPPED if all_skipped else SUCCESS


class Fallback(ControlNode):
    """src/controls/fallback_node.cpp (not async)."""

    members = ("idx", "skipped")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.idx = self.skipped = 0

    def halt(self) -> None:
        self.idx = self.skipped = 0
        ControlNode.halt(self)

    def tick(self) -> str:
        n = len(self.children)
        if not is_active(self.status):
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            s = self.tick_child(self.idx)
            if s == RUNNING:
                return s
            if s == SUCCESS:
                self.reset_children()
                self.idx = 0
                return s
            if s == FAILURE:
                self.idx += 1
            elif s == SKIPPED:
                self.idx += 1
                self.skipped += 1
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = self.skipped = 0
        return SKIPPED if all_skipped else FAILURE


class _Reactive(ControlNode):
    """src/controls/reactive_sequence.cpp, reactive_fallback.cpp (no exception for two
    running children: ``throw_if_multiple_running`` is false by default)."""

    members = ("running_child",)
    stop_on = FAILURE                # the status that ends the loop and is returned

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.running_child = -1

    def halt(self) -> None:
        self.running_child = -1
        ControlNode.halt(self)

    def tick(self) -> str:
        all_skipped = True
        if self.status == IDLE:
            self.running_child = -1
        self.set_status(RUNNING)
        for index in range(len(self.children)):
            s = self.tick_child(index)
            all_skipped &= s == SKIPPED
            if s == RUNNING:
                for i in range(len(self.children)):
                    if i != index:
                        self.halt_child(i)
                if self.running_child == -1:
                    self.running_child = index
                return RUNNING
            if s == self.stop_on:
                self.reset_children()
                return s
            if s == SKIPPED:
                self.halt_child(index)
        self.reset_children()
        return SKIPPED if all_skipped else (SUCCESS if self.stop_on == FAILURE else FAILURE)


class ReactiveSequence(_Reactive):
    stop_on = FAILURE


class ReactiveFallback(_Reactive):
    stop_on = SUCCESS


class Inverter(DecoratorNode):
    """src/decorators/inverter_node.cpp."""

    def tick(self) -> str:
        self.set_status(RUNNING)
        s = self.child.execute_tick()
        if s == SUCCESS:
            self.reset_child()
            return FAILURE
        if s == FAILURE:
            self.reset_child()
            return SUCCESS
        return s


class _Force(DecoratorNode):
    """include/behaviortree_cpp/decorators/force_success_node.h, force_failure_node.h."""

    result = SUCCESS

    def tick(self) -> str:
        self.set_status(RUNNING)
        s = self.child.execute_tick()
        if is_completed(s):
            self.reset_child()
            return self.result
        return s


class ForceSuccess(_Force):
    result = SUCCESS


class ForceFailure(_Force):
    result = FAILURE


class KeepRunningUntilFailure(DecoratorNode):
    """include/behaviortree_cpp/decorators/keep_running_until_failure_node.h."""

    def tick(self) -> str:
        self.set_status(RUNNING)
        s = self.child.execute_tick()
        if s == FAILURE:
            self.reset_child()
            return FAILURE
        if s == SUCCESS:
            self.reset_child()
            return RUNNING
        if s == RUNNING:
            return RUNNING
        return self.status               # SKIPPED: "return status()", RUNNING here


class RunOnce(DecoratorNode):
    """include/behaviortree_cpp/decorators/run_once_node.h (no halt() override: what it
    remembers survives every reset)."""

    members = ("already_ticked", "returned")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.already_ticked, self.returned = False, IDLE

    def tick(self) -> str:
        skip = self.port("then_skip", True, _bool)
        if self.already_ticked:
            return SKIPPED if skip else self.returned
        self.set_status(RUNNING)
        s = self.child.execute_tick()
        if is_completed(s):
            self.already_ticked, self.returned = True, s
            self.reset_child()
        return s


class SequenceWithMemory(ControlNode):
    """src/controls/sequence_with_memory_node.cpp: a FAILURE halts the children from the
    current one on and keeps the index; ``halt()`` keeps it too. After a child that was IDLE
    succeeds with more to go it emits the wake-up signal and returns RUNNING (every node of
    a built tree has the signal: ``requiresWakeUp()``; ``tickExactlyOnce`` does not re-tick)."""

    members = ("idx", "skipped")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.idx = self.skipped = 0

    def tick(self) -> str:
        n = len(self.children)
        if not is_active(self.status):
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            prev = self.children[self.idx].status
            s = self.tick_child(self.idx)
            if s == RUNNING:
                return s
            if s == FAILURE:
                for i in range(self.idx, n):
                    self.halt_child(i)
                return s
            if s == SUCCESS:
                self.idx += 1
                if prev == IDLE and self.idx < n:
                    return RUNNING                    # emitWakeUpSignal()
            elif s == SKIPPED:
                self.idx += 1
                self.skipped += 1
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = self.skipped = 0
        return SKIPPED if all_skipped else SUCCESS


class WhileDoElse(ControlNode):
    """src/controls/while_do_else_node.cpp: the condition (child 0) at every tick; SUCCESS:
    halt the else-branch, tick child 1; FAILURE: halt child 1, tick child 2 (two children:
    FAILURE). Not RUNNING: resetChildren(). While RUNNING the condition keeps its status."""

    def tick(self) -> str:
        n = len(self.children)
        if n not in (2, 3):
            raise TreeError("WhileDoElse must have either 2 or 3 children")
        self.set_status(RUNNING)
        cond = _no_idle(self.tick_child(0), self)
        if cond == RUNNING:
            return cond
        status = IDLE
        if cond == SUCCESS:
            if n == 3:
                self.halt_child(2)
            status = self.tick_child(1)
        elif cond == FAILURE:
            if n == 3:
                self.halt_child(1)
                status = self.tick_child(2)
            else:
                status = FAILURE
        if status == RUNNING:
            return RUNNING
        self.reset_children()
        return status


class _Loop(DecoratorNode):
    """src/decorators/retry_node.cpp (``num_attempts``) and repeat_node.cpp (``num_cycles``):
    the port is read at every tick (and Retry's again after a failure); -1 loops forever; after
    a child that was IDLE ends an attempt with more to go, the wake-up signal and RUNNING."""

    members = ("count",)
    port_name, again = "", SUCCESS           # Repeat goes on after SUCCESS, Retry after FAILURE

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.count = 0

    def halt(self) -> None:
        self.count = 0
        DecoratorNode.halt(self)

    def tick(self) -> str:
        if self.port_name not in self.ports:
            raise TreeError(f"Missing parameter [{self.port_name}] in {self.id}")
        limit = int(self.ports[self.port_name])
        loop = self.count < limit or limit == -1
        self.set_status(RUNNING)
        while loop:
            prev = self.child.status
            s = self.child.execute_tick()
            if s == IDLE:
                raise TreeError(f"{self.id}: a child returned IDLE")
            if s == RUNNING:
                return RUNNING
            if s == SKIPPED:
                self.reset_child()
                return SKIPPED
            if s == self.again:
                self.count += 1
                loop = self.count < limit or limit == -1
                self.reset_child()
                if prev == IDLE and loop:
                    return RUNNING                    # emitWakeUpSignal()
            else:
                self.count = 0
                self.reset_child()
                return s
        self.count = 0
        return FAILURE if self.again == FAILURE else SUCCESS


class RetryUntilSuccessful(_Loop):
    port_name, again = "num_attempts", FAILURE


class Repeat(_Loop):
    port_name, again = "num_cycles", SUCCESS


# ---------------------------------------------------------------------------------------------
# nav2's control nodes


class PipelineSequence(ControlNode):
    """nav2_behavior_tree/plugins/control/pipeline_sequence.cpp: every child from the first
    at every tick; a RUNNING child at or past ``last_child_ticked_`` returns RUNNING, an
    earlier one is passed; FAILURE halts all; the end halts all; all SKIPPED: SKIPPED. It does
    not ``setStatus(RUNNING)`` itself."""

    members = ("last",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.last = 0

    def tick(self) -> str:
        skipped = 0
        for i in range(len(self.children)):
            s = self.tick_child(i)
            if s == FAILURE:
                self.halt_children()
                self.last = 0
                return s
            if s == SKIPPED:
                skipped += 1
            elif s == RUNNING:
                if i >= self.last:
                    self.last = i
                    return s
        self.halt_children()
        self.last = 0
        return SKIPPED if skipped == len(self.children) else SUCCESS

    def halt(self) -> None:
        ControlNode.halt(self)
        self.last = 0


class RecoveryNode(ControlNode):
    """nav2_behavior_tree/plugins/control/recovery_node.cpp (``number_of_retries`` read at
    every tick, default 1; exactly two children, else it throws at its tick)."""

    members = ("idx", "retry_count")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.idx = self.retry_count = 0

    def tick(self) -> str:
        n_retries = self.port("number_of_retries", 1, int)
        if len(self.children) != 2:
            raise TreeError(f"Recovery Node '{self.name}' must only have 2 children.")
        self.set_status(RUNNING)
        while self.idx < 2 and self.retry_count <= n_retries:
            s = self.tick_child(self.idx)
            if self.idx == 0:
                if s == SKIPPED:
                    self.halt()
                    return SKIPPED
                if s == SUCCESS:
                    self.halt_child(1)
                    self.halt()
                    return SUCCESS
                if s == RUNNING:
                    return RUNNING
                if s == FAILURE:
                    if self.retry_count < n_retries:
                        self.halt_child(0)
                        self.idx += 1
                    else:
                        self.halt()
                        return FAILURE
            else:
                if s == SKIPPED:
                    self.idx = 0
                    self.halt_child(1)
                    return FAILURE
                if s == RUNNING:
                    return s
                if s == SUCCESS:
                    self.halt_child(1)
                    self.retry_count += 1
                    self.idx = 0
                elif s == FAILURE:
                    self.halt()
                    return FAILURE
        self.halt()
        return FAILURE

    def halt(self) -> None:
        ControlNode.halt(self)
        self.retry_count = 0
        self.idx = 0


class RoundRobin(ControlNode):
    """nav2_behavior_tree/plugins/control/round_robin_node.cpp (``wrap_around`` read in the
    constructor, default false)."""

    members = ("idx", "failed")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.idx = self.failed = 0
        self.wrap_around = self.port("wrap_around", False, _bool)

    def tick(self) -> str:
        n = len(self.children)
        self.set_status(RUNNING)
        skipped = 0
        while self.failed + skipped < n:
            s = self.tick_child(self.idx)
            if s != RUNNING:
                self.idx += 1
                if self.idx == n:
                    if self.wrap_around:
                        self.idx = 0
                    else:
                        if s == SKIPPED:
                            skipped += 1
                        elif s == FAILURE:
                            self.failed += 1
                        break
            if s == SUCCESS:
                self.failed = 0
                self.halt_children()
                return SUCCESS
            if s == FAILURE:
                self.failed += 1
            elif s == SKIPPED:
                skipped += 1
            elif s == RUNNING:
                return RUNNING
        all_skipped = skipped == n
        self.halt()
        return SKIPPED if all_skipped else FAILURE

    def halt(self) -> None:
        ControlNode.halt(self)
        self.idx = 0
        self.failed = 0


class HumbleRecoveryNode(RecoveryNode):
    """ROS 2 Humble's nav2 (navigation2 branch ``humble``, on behaviortree_cpp_v3):
    ``plugins/control/recovery_node.cpp``. ``number_of_retries`` is read once, in the
    constructor (default 1); no SKIPPED cases (BT.CPP 3 has no SKIPPED); a first child's
    SUCCESS calls ``halt()`` alone (main also calls ``haltChild(1)`` first)."""

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.n_retries = self.port("number_of_retries", 1, int)

    def tick(self) -> str:
        if len(self.children) != 2:
            raise TreeError(f"Recovery Node '{self.name}' must only have 2 children.")
        self.set_status(RUNNING)
        while self.idx < 2 and self.retry_count <= self.n_retries:
            s = self.tick_child(self.idx)
            if self.idx == 0:
                if s == SUCCESS:
                    self.halt()
                    return SUCCESS
                if s == FAILURE:
                    if self.retry_count < self.n_retries:
                        self.halt_child(0)
                        self.idx += 1
                    else:
                        self.halt()
                        return FAILURE
                elif s == RUNNING:
                    return RUNNING
                else:
                    raise TreeError("A child node must never return IDLE")
            else:
                if s == SUCCESS:
                    self.halt_child(1)
                    self.retry_count += 1
                    self.idx -= 1
                elif s == FAILURE:
                    self.halt()
                    return FAILURE
                elif s == RUNNING:
                    return RUNNING
                else:
                    raise TreeError("A child node must never return IDLE")
        self.halt()
        return FAILURE


class HumbleRoundRobin(ControlNode):
    """ROS 2 Humble's nav2: ``plugins/control/round_robin_node.cpp``. No ports (main's
    ``wrap_around`` came with 10ad099d9): a child's SUCCESS or FAILURE moves the index on,
    from the last child back to the first; SUCCESS halts the children and keeps the index;
    FAILURE once every child failed in turn; ``halt()`` resets the index and the count."""

    members = ("idx", "failed")

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        if "wrap_around" in self.ports:       # BT.CPP 3.8: a port not in providedPorts()
            raise TreeError("RoundRobin has no port wrap_around")
        self.idx = self.failed = 0

    def tick(self) -> str:
        n = len(self.children)
        self.set_status(RUNNING)
        while self.failed < n:
            s = self.tick_child(self.idx)
            if s == SUCCESS:
                self.idx = 0 if self.idx + 1 >= n else self.idx + 1
                self.failed = 0
                self.halt_children()
                return SUCCESS
            if s == FAILURE:
                self.idx = 0 if self.idx + 1 >= n else self.idx + 1
                self.failed += 1
            elif s == RUNNING:
                return RUNNING
            else:
                raise TreeError("Invalid status return from BT node")
        self.halt()
        return FAILURE

    def halt(self) -> None:
        ControlNode.halt(self)
        self.idx = 0
        self.failed = 0


# Humble's classes in place of main's (Runtime's ``classes``): where Humble's source differs
# in more than the SKIPPED cases (PipelineSequence and the decorators differ only there)
HUMBLE: dict[str, type[Node]] = {"RoundRobin": HumbleRoundRobin,
                                 "RecoveryNode": HumbleRecoveryNode}


class NonblockingSequence(ControlNode):
    """nav2_behavior_tree/plugins/control/nonblocking_sequence.cpp: every child at every tick;
    FAILURE halts all; all SUCCESS halts all and succeeds; otherwise RUNNING. A SKIPPED child
    throws ("Invalid node status")."""

    def tick(self) -> str:
        all_success = True
        for c in self.children:
            s = c.execute_tick()
            if s == FAILURE:
                self.halt_children()
                return s
            if s == RUNNING:
                all_success = False
            elif s != SUCCESS:            # SKIPPED or IDLE: "default: throw"
                raise TreeError(f"Invalid node status. Received status {s} from child {c.name}")
        if all_success:
            self.halt_children()
            return SUCCESS
        return RUNNING


class PersistentSequence(ControlNode):
    """nav2_behavior_tree/plugins/control/persistent_sequence.cpp: a Sequence whose index is
    the ``current_child_idx`` port, read at every tick and written back (a blackboard entry
    ``{key}``; missing: it throws)."""

    def _key(self) -> str:
        raw = self.ports.get("current_child_idx", "").strip()
        if not (raw.startswith("{") and raw.endswith("}")):
            raise TreeError("PersistentSequence: current_child_idx must be a {blackboard} entry")
        return raw[1:-1]

    def tick(self) -> str:
        n = len(self.children)
        key = self._key()
        if key not in self.rt.blackboard:
            raise TreeError("Missing required input [current_child_idx] in "
                            "PersistentSequenceNode")
        idx = int(self.rt.blackboard[key])
        self.set_status(RUNNING)
        while idx < n:
            s = self.tick_child(idx)
            if s == RUNNING:
                return s
            if s == FAILURE:
                self.reset_children()
                self.rt.blackboard[key] = 0
                return s
            if s in (SUCCESS, SKIPPED):
                idx += 1
                self.rt.blackboard[key] = idx
        if idx >= n:
            self.reset_children()
            self.rt.blackboard[key] = 0
        return SUCCESS


class PauseResumeController(ControlNode):
    """nav2_behavior_tree/plugins/control/pause_resume_controller.cpp. ``state_`` starts
    RESUMED (and again when ticked while IDLE); at each tick ``spin_some()`` serves the pause
    and resume requests: the environment's ``env(..., "pause")`` / ``"resume"`` say whether
    one arrives (a pause is accepted unless PAUSED, a resume only when PAUSED; a resume is
    asked first, then a pause, as both may be queued). A request resets the children and
    moves to ON_PAUSE / ON_RESUME; the child of the state is ticked (RESUMED 0, PAUSED 1,
    ON_PAUSE 2, ON_RESUME 3; without it, the next state and RUNNING). SUCCESS / SKIPPED of
    the RESUMED child: SUCCESS; of another: the next state, RUNNING; FAILURE: FAILURE. It
    never resets its children on completion. ``halt()``: RESUMED, then ControlNode::halt."""

    members = ("state",)
    NEXT = {"PAUSE_REQUESTED": "ON_PAUSE", "ON_PAUSE": "PAUSED",
            "RESUME_REQUESTED": "ON_RESUME", "ON_RESUME": "RESUMED"}
    CHILD = {"RESUMED": 0, "PAUSED": 1, "ON_PAUSE": 2, "ON_RESUME": 3}

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        if not 1 <= len(self.children) <= 4:
            raise TreeError("PauseResumeController needs 1 to 4 children")
        self.state = "RESUMED"

    def _next(self) -> None:
        self.state = self.NEXT.get(self.state, self.state)

    def tick(self) -> str:
        if self.status == IDLE:
            self.state = "RESUMED"
        self.set_status(RUNNING)
        env = self.rt.chooser.env
        if self.state == "PAUSED" and env(self.name, self.id, "resume"):
            self.state = "RESUME_REQUESTED"
        if self.state != "PAUSED" and env(self.name, self.id, "pause"):
            self.state = "PAUSE_REQUESTED"
        if self.state in ("PAUSE_REQUESTED", "RESUME_REQUESTED"):
            self.reset_children()
            self._next()
        idx = self.CHILD[self.state]
        if len(self.children) <= idx:
            self._next()
            return RUNNING
        s = self.children[idx].execute_tick()
        if s == RUNNING:
            return RUNNING
        if s in (SUCCESS, SKIPPED):
            if self.state == "RESUMED":
                return SUCCESS
            self._next()
            return RUNNING
        if s == FAILURE:
            return FAILURE
        raise TreeError("PauseResumeController: a child returned IDLE")

    def halt(self) -> None:
        self.state = "RESUMED"
        super().halt()


# ---------------------------------------------------------------------------------------------
# nav2's decorators


class _Gated(DecoratorNode):
    """The common shape of RateController, DistanceController, SpeedController and
    GoalUpdatedController: when not active, restart (timer / start pose / goal) and tick the
    child (``first_time_``); ``setStatus(RUNNING)``; tick the child if it is the first time,
    if the child is RUNNING, or if the environment says so (``what``); else ``status()``
    (RUNNING, just set)."""

    members = ("first_time",)
    what = ""

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.first_time = False

    def tick(self) -> str:
        if not is_active(self.status):
            self.first_time = True
        self.set_status(RUNNING)
        if self.first_time or self.child.status == RUNNING or \
                self.rt.chooser.env(self.name, self.id, self.what):
            self.first_time = False
            return self.result(self.child.execute_tick())
        return self.status

    def result(self, s: str) -> str:
        return FAILURE if s == IDLE else s     # "default: return FAILURE"


class RateController(_Gated):
    """nav2_behavior_tree/plugins/decorator/rate_controller.cpp: ``seconds >= period_``
    (1/hz since the start or the last SUCCESS) is the environment's."""

    what = "period elapsed"


class DistanceController(_Gated):
    """nav2_behavior_tree/plugins/decorator/distance_controller.cpp: ``travelled >=
    distance_`` is the environment's. The robot pose is taken as available (when the TF
    lookup fails nav2 returns FAILURE without ticking the child: not modelled here either)."""

    what = "distance travelled"


class SpeedController(_Gated):
    """nav2_behavior_tree/plugins/decorator/speed_controller.cpp: a goal change (which sets
    ``first_tick_``) or ``elapsed >= period_`` is the environment's; the child's status is
    returned as it is."""

    what = "period elapsed or goal changed"

    def result(self, s: str) -> str:
        if s == IDLE:                          # returned as it is: setStatus(IDLE) throws
            raise TreeError("SpeedController: the child returned IDLE")
        return s


class GoalUpdatedController(_Gated):
    """nav2_behavior_tree/plugins/decorator/goal_updated_controller.cpp: ``goal_was_updated_``
    is true when not active (the first tick); later the goal change is the environment's."""

    what = "goal updated"


class SingleTrigger(DecoratorNode):
    """nav2_behavior_tree/plugins/decorator/single_trigger_node.cpp."""

    members = ("first_time",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.first_time = True

    def tick(self) -> str:
        if not is_active(self.status):
            self.first_time = True
        self.set_status(RUNNING)
        if self.first_time:
            s = self.child.execute_tick()
            if s in (SKIPPED, RUNNING):
                return s
            self.first_time = False
            return s if s in (SUCCESS, FAILURE) else FAILURE   # "default: FAILURE"
        return FAILURE


class GoalUpdater(DecoratorNode):
    """nav2_behavior_tree/plugins/decorator/goal_updater_node.cpp: writes the newest goal
    (not modelled), then returns ``child_node_->executeTick()``."""

    def tick(self) -> str:
        return self.child.execute_tick()


class PathLongerOnApproach(DecoratorNode):
    """nav2_behavior_tree/plugins/decorator/path_longer_on_approach.cpp: the child is ticked
    only when the path was updated, the robot is near the goal, the new path is longer and it
    is not ``first_time_`` (initially true; set again when the goal pose changes): the path
    tests are the environment's (``what``), the goal change too. Otherwise SUCCESS, without
    halting a RUNNING child. A completed child is reset (``resetChild``)."""

    members = ("first_time",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.first_time = True

    def tick(self) -> str:
        # first_time_ is set again when the goal pose changed, which makes the test below
        # false: one decision of the environment covers both
        self.set_status(RUNNING)
        if not self.first_time and self.rt.chooser.env(
                self.name, self.id, "path updated, near the goal, longer, goal unchanged"):
            s = self.child.execute_tick()
            if s in (SUCCESS, FAILURE):
                self.reset_child()
            return s
        self.first_time = False
        return SUCCESS


# ---------------------------------------------------------------------------------------------
# nav2's goal readers (a run with ``goal=``): the blackboard's goal is ``rt.goal``, a version
# number that the navigator's preemption bumps between two ticks (a new goal never equals an
# old one: its stamp is new)


class _GoalReader(Node):
    """Keeps ``goal_`` (the goal it last read); its key says only whether it is stale."""

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.goal = 0

    def key(self) -> tuple:
        return (self.status, self.goal != self.rt.goal) + tuple(
            getattr(self, m) for m in self.members)

    def answer(self, ok: bool) -> str:
        self.rt.emit(self.name, self.id + ("_s" if ok else "_f"))
        return SUCCESS if ok else FAILURE

    def changed(self) -> bool:
        if self.goal != self.rt.goal:
            self.goal = self.rt.goal
            return True
        return False


class GoalUpdatedCondition(_GoalReader):
    """nav2_behavior_tree/plugins/condition/goal_updated_condition.cpp: when not active,
    record the goal and FAILURE; else SUCCESS iff it changed (recording it)."""

    def tick(self) -> str:
        if not is_active(self.status):
            self.goal = self.rt.goal
            return self.answer(False)
        return self.answer(self.changed())


class GloballyUpdatedGoalCondition(_GoalReader):
    """nav2_behavior_tree/plugins/condition/globally_updated_goal_condition.cpp: SUCCESS at
    its first tick ever (``first_time``, never reset), later SUCCESS iff the goal changed."""

    members = ("first_time",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.first_time = True

    def tick(self) -> str:
        if self.first_time:
            self.first_time = False
            self.goal = self.rt.goal
            return self.answer(True)
        return self.answer(self.changed())


class GoalReadingController(DecoratorNode):
    """nav2_behavior_tree/plugins/decorator/goal_updated_controller.cpp, reading the goal:
    when not active, record it and ``goal_was_updated_``; then a change sets it too; tick
    the child while it runs or if ``goal_was_updated_`` (cleared), else ``status()``."""

    members = ("goal_was_updated",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.goal, self.goal_was_updated = 0, False

    def key(self) -> tuple:
        return (self.status, self.goal != self.rt.goal, self.goal_was_updated)

    def tick(self) -> str:
        if not is_active(self.status):
            self.goal = self.rt.goal
            self.goal_was_updated = True
        self.set_status(RUNNING)
        if self.goal != self.rt.goal:
            self.goal = self.rt.goal
            self.goal_was_updated = True
        if self.child.status == RUNNING or self.goal_was_updated:
            self.goal_was_updated = False
            s = self.child.execute_tick()
            return FAILURE if s == IDLE else s
        return self.status


GOAL_CLASSES = {"updated": GoalUpdatedCondition, "globally_updated": GloballyUpdatedGoalCondition}


class PathReadingLongerOnApproach(DecoratorNode):
    """nav2_behavior_tree/plugins/decorator/path_longer_on_approach.cpp with the path read
    (a run with ``path_writers=``): ``rt.path`` is the path's version, bumped by a writer's
    SUCCESS. ``isPathUpdated(new_path_, old_path_)`` needs a new path (its size differs);
    whether it holds for a new one, and the proximity and length tests, are the
    environment's. ``old_path_ = new_path_`` unless the child is left RUNNING / SKIPPED."""

    members = ("first_time",)

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.first_time, self.old = True, 0

    def key(self) -> tuple:
        return (self.status, self.first_time, self.old != self.rt.path)

    def tick(self) -> str:
        self.set_status(RUNNING)
        if not self.first_time and self.old != self.rt.path and self.rt.chooser.env(
                self.name, self.id, "path updated, near the goal, longer, goal unchanged"):
            s = self.child.execute_tick()
            if s in (SUCCESS, FAILURE):
                self.old = self.rt.path
                self.reset_child()
            return s
        self.old = self.rt.path
        self.first_time = False
        return SUCCESS


class DummyNode(Node):
    """nav2_behavior_tree/test/utils/test_dummy_tree_node.hpp: returns the status the test
    requested (``changeStatus``), setting it itself (its ``executeTick`` is its ``tick``);
    IDLE resets the status; ``halt()`` resets it."""

    members = ("requested",)

    def __init__(self, *a):
        super().__init__(*a)
        self.requested = IDLE

    def change_status(self, s: str) -> None:
        self.requested = s
        self.status = s                   # IDLE: resetStatus(), else setStatus()

    def execute_tick(self) -> str:
        s = self.tick()
        self.rt.returned[self.name] = s
        return s

    def tick(self) -> str:
        self.status = self.requested
        return self.status

    def halt(self) -> None:
        self.reset_status()


class RecoveryDummy(DummyNode):
    """The ``RecoveryDummy`` of nav2_behavior_tree/test/plugins/control/test_recovery_node.cpp:
    SUCCESS at its ``num_success_``-th tick, FAILURE at its ``num_failure_``-th (counted from
    ``returnSuccessOn``/``returnFailureOn``), else its status as it is."""

    members = ("requested", "ticks", "num_success", "num_failure")

    def __init__(self, *a):
        super().__init__(*a)
        self.ticks, self.num_success, self.num_failure = 0, -1, -1

    def return_success_on(self, tick: int) -> None:
        self.num_success, self.ticks = tick, 0

    def return_failure_on(self, tick: int) -> None:
        self.num_failure, self.ticks = tick, 0

    def tick(self) -> str:
        if self.ticks == self.num_success:
            self.status = SUCCESS
        elif self.ticks == self.num_failure:
            self.status = FAILURE
        self.ticks += 1
        return self.status


CLASSES: dict[str, type[Node]] = {c.__name__: c for c in (
    AlwaysSuccess, AlwaysFailure, Sequence, Fallback, ReactiveSequence, ReactiveFallback,
    Inverter, ForceSuccess, ForceFailure, KeepRunningUntilFailure, RunOnce, SequenceWithMemory,
    RetryUntilSuccessful, Repeat, WhileDoElse, PipelineSequence, RecoveryNode, RoundRobin, NonblockingSequence,
    PersistentSequence, PauseResumeController,
    RateController, DistanceController, SpeedController, GoalUpdatedController, SingleTrigger,
    GoalUpdater, PathLongerOnApproach)}
NAV2 = ("PipelineSequence", "RecoveryNode", "RoundRobin", "NonblockingSequence",
        "PersistentSequence", "PauseResumeController", "RateController", "DistanceController",
        "SpeedController", "GoalUpdatedController", "SingleTrigger", "GoalUpdater", "PathLongerOnApproach")
LABELS = ("name", "_description", "_uid", "_fullpath", "_autoremap")


# ---------------------------------------------------------------------------------------------
# Models, choosers, runs


@dataclass
class LeafModel:
    requires: list = field(default_factory=list)
    results: list = field(default_factory=list)
    on_running: list = field(default_factory=list)
    on_failure: list = field(default_factory=list)
    running_bound: int = 0
    may_fail: bool = False

    def __deepcopy__(self, memo):          # read only: shared by every copy of a runtime
        return self


def models_from_mission(mission: Any) -> dict[str, LeafModel]:
    """Leaf models from a mission object (duck-typed: ``actions`` with ``name``, ``requires``,
    ``results``, ``on_running``, ``on_failure``, optional ``running_bound``, ``may_fail``;
    ``running_bound`` the default)."""
    out = {}
    for a in mission.actions:
        own = getattr(a, "running_bound", None)
        out[a.name] = LeafModel([(c, bool(v)) for c, v in a.requires],
                                [(c, bool(v)) for c, v in a.results],
                                [(c, bool(v)) for c, v in a.on_running],
                                [(c, bool(v)) for c, v in a.on_failure],
                                int(mission.running_bound if own is None else own),
                                bool(getattr(a, "may_fail", False)))
    return out


class RandomChooser:
    """Seeded random choices, as ``btcpp_harness.RandomChooser`` makes them, and the
    environment's decisions true with ``p_env``."""

    def __init__(self, rng: random.Random, p_running=0.5, p_fail=0.3, p_true=0.5, p_env=0.5):
        self.rng, self.p_running, self.p_fail = rng, p_running, p_fail
        self.p_true, self.p_env = p_true, p_env

    def action(self, instance: str, allowed: list[str]) -> str:
        if "r" in allowed and self.rng.random() < self.p_running:
            return "r"
        if "f" in allowed and self.rng.random() < self.p_fail:
            return "f"
        return "s"

    def volatile(self, tick: int, conds: dict, volatile: list[str]) -> dict[str, bool]:
        return {c: self.rng.random() < self.p_true for c in volatile}

    def env(self, instance: str, node_id: str, what: str) -> bool:
        return self.rng.random() < self.p_env


class Runtime:
    """A built tree, its world (condition values, blackboard) and the events of the tick."""

    def __init__(self, xml: str, models: dict[str, Any], conditions: list[str],
                 init: dict[str, bool], chooser: Any, blackboard: dict | None = None,
                 classes: dict[str, type[Node]] | None = None,
                 sync: frozenset[str] | None = None, goal: dict[str, str] | None = None,
                 path_writers: tuple[str, ...] | None = None):
        self.classes = dict(CLASSES, **(classes or {}))
        # path_writers: the action IDs whose SUCCESS writes a new path; with them,
        # PathLongerOnApproach reads the path
        self.path_writers, self.path = path_writers, 0
        if path_writers is not None:
            self.classes["PathLongerOnApproach"] = PathReadingLongerOnApproach
        # goal: condition ID -> "updated" | "globally_updated" (the mission's [goal]); with
        # it, GoalUpdatedController reads the goal too
        self.goal_readers = goal
        self.goal = 0
        if goal is not None:
            self.classes["GoalUpdatedController"] = GoalReadingController
        # action IDs that are SyncActionNodes; by default the synchronous ones (running
        # bound 0), as nav2's selectors and path utilities are
        self.sync = sync if sync is not None else frozenset(
            a for a, m in models.items() if getattr(m, "running_bound", 1) == 0)
        self.returned: dict[str, str] = {}   # node name -> what it returned in this tick
        self.models, self.conditions = models, list(conditions)
        self.world = {c: bool(init[c]) for c in conditions}
        self.blackboard = dict(blackboard or {})
        self.chooser = chooser
        self.events: list[tuple[str, str]] = []
        self.root = self._build(_main_tree(xml))
        self.nodes = list(self.root.walk())

    def _build(self, el: ET.Element) -> Node:
        tag = el.tag
        ports = {k: v for k, v in el.attrib.items() if k not in LABELS}
        name = el.attrib.get("name", tag)
        kids = [self._build(c) for c in el]
        if tag in self.models:
            if kids:
                raise TreeError(f"action {tag} with children")
            cls = SyncAction if tag in self.sync else Action
            return cls(self, name, tag, ports, model=self.models[tag])
        if tag in self.conditions:
            if kids:
                raise TreeError(f"condition {tag} with children")
            if self.goal_readers is not None and tag in self.goal_readers:
                return GOAL_CLASSES[self.goal_readers[tag]](self, name, tag, ports)
            return Condition(self, name, tag, ports)
        cls = self.classes.get(tag)
        if cls is None:
            raise TreeError(f"unknown node {tag!r}")
        if issubclass(cls, (ControlNode, DecoratorNode)):
            if issubclass(cls, ControlNode) and not kids:
                raise TreeError(f"{tag} without children")
            return cls(self, name, tag, ports, children=kids)
        return cls(self, name, tag, ports)

    def node(self, name: str) -> Node:
        found = [n for n in self.nodes if n.name == name]
        if len(found) != 1:
            raise KeyError(f"{len(found)} nodes named {name!r}")
        return found[0]

    def emit(self, instance: str, event: str) -> None:
        self.events.append((instance, event))
        hook = getattr(self.chooser, "on_event", None)
        if hook is not None:
            hook(instance, event)

    def tick(self) -> tuple[list[tuple[str, str]], str]:
        """``Tree::tickExactlyOnce()``: one root executeTick; a completed root is reset."""
        self.events, self.returned = [], {}
        s = self.root.execute_tick()
        if is_completed(s):
            self.root.reset_status()
        return self.events, s

    def key(self) -> tuple:
        return (tuple(n.key() for n in self.nodes), tuple(sorted(self.world.items())),
                tuple(sorted(self.blackboard.items())))

    def __deepcopy__(self, memo: dict) -> "Runtime":
        """The copy ``copy.deepcopy`` makes, built directly: the nodes and the containers are
        new, re-linked to the new runtime; immutable values and the read-only leaf models
        are shared. The search in :func:`admits` copies a runtime for every trial, and
        deepcopy's generic walk was a quarter of the nav2 lockstep tests' time."""
        new = object.__new__(Runtime)
        memo[id(self)] = new
        for n in self.nodes:
            memo[id(n)] = object.__new__(type(n))
        rt = weakref.proxy(new)
        for n in self.nodes:
            memo[id(n)].__dict__.update({k: rt if k == "rt" else _clone(v, memo)
                                         for k, v in n.__dict__.items()})
        new.__dict__.update({k: _clone(v, memo) for k, v in self.__dict__.items()})
        return new


_SHARED = (str, int, float, type(None), frozenset, type)


def _clone(v: Any, memo: dict) -> Any:
    """``v`` for a copied runtime: a node or the runtime -> its copy (in ``memo``); lists,
    tuples, dicts and sets -> new ones of cloned items (one copy of each, as in deepcopy;
    the runtime being copied keeps the originals alive, so their ids stay unique);
    immutable values and leaf models shared; anything else deep-copied."""
    if isinstance(v, _SHARED) or isinstance(v, LeafModel):
        return v
    got = memo.get(id(v))
    if got is not None:
        return got
    if isinstance(v, tuple):
        return tuple(_clone(x, memo) for x in v)
    if isinstance(v, list):
        out: Any = []
        memo[id(v)] = out
        out += (_clone(x, memo) for x in v)
    elif isinstance(v, dict):
        out = memo[id(v)] = {}
        out.update((k, _clone(x, memo)) for k, x in v.items())
    elif isinstance(v, set):
        out = memo[id(v)] = {_clone(x, memo) for x in v}
    else:
        return copy.deepcopy(v, memo)
    return out


def persistent_entries(xml: str) -> dict[str, int]:
    """The blackboard a tree's PersistentSequence nodes start from: each ``{key}`` at 0 (the
    ``Script code="key := 0"`` nav2's trees run first)."""
    out = {}
    for el in ET.fromstring(xml).iter("PersistentSequence"):
        raw = el.attrib.get("current_child_idx", "").strip()
        if raw.startswith("{") and raw.endswith("}"):
            out[raw[1:-1]] = 0
    return out


def _main_tree(xml: str) -> ET.Element:
    root = ET.fromstring(xml)
    main = root.attrib.get("main_tree_to_execute")
    trees = root.findall("BehaviorTree")
    for t in trees:
        if main is None or t.attrib.get("ID") == main:
            kids = list(t)
            if len(kids) != 1:
                raise TreeError("a BehaviorTree must have exactly one root node")
            return kids[0]
    raise TreeError(f"no BehaviorTree {main!r}")


@dataclass
class RefTick:
    events: list[tuple[str, str]]
    status: str


def run(xml: str, models: dict[str, Any], conditions: list[str], init: dict[str, bool],
        volatile: list[str], chooser: Any, ticks: int, blackboard: dict | None = None,
        sync: frozenset[str] | None = None, stop: bool = False,
        goal: dict[str, str] | None = None,
        path_writers: tuple[str, ...] | None = None) -> list[RefTick]:
    """Tick the tree ``ticks`` times; before every tick but the first the chooser gives the
    volatile conditions new values (as ``btcpp_harness.run_tree`` does).

    ``stop``: nav2's navigator loop instead, which ticks only while the root returns RUNNING
    (``BehaviorTreeEngine::run``, nav2_behavior_tree/src/behavior_tree_engine.cpp: ``while
    (rclcpp::ok() && result == BT::NodeStatus::RUNNING) { ... result = tree->tickOnce(); }``,
    called by ``BtActionServer::executeCallback`` in
    include/nav2_behavior_tree/bt_action_server_impl.hpp, which then reports SUCCEEDED for a
    SUCCESS and FAILED otherwise): at most ``ticks`` ticks, none after the first that is not
    RUNNING.

    ``goal``: the goal readers (``Runtime``); before every tick but the first the chooser's
    ``env("navigator", "goal", "goal changed")`` says whether a new goal arrived."""
    rt = Runtime(xml, models, conditions, init, chooser, blackboard, sync=sync, goal=goal,
                 path_writers=path_writers)
    out = []
    for t in range(ticks):
        if t > 0:
            rt.world.update(chooser.volatile(t, dict(rt.world), list(volatile)))
            if goal is not None and chooser.env("navigator", "goal", "goal changed"):
                rt.goal += 1
        events, status = rt.tick()
        out.append(RefTick(list(events), status))
        if stop and status != RUNNING:
            break
    return out


# ---------------------------------------------------------------------------------------------
# Does the reference admit a given run?


class _Mismatch(Exception):
    pass


class _NeedChoice(Exception):
    pass


class _Replay:
    """Within one tick: the action outcomes come from the expected events, the environment's
    decisions from ``choices`` (a prefix; past it, ``_NeedChoice``)."""

    def __init__(self, expected: list[str], choices: list[bool]):
        self.expected, self.choices, self.pos, self.used = expected, choices, 0, 0

    def action(self, instance: str, allowed: list[str]) -> str:
        if self.pos >= len(self.expected):
            raise _Mismatch
        x = self.expected[self.pos].rpartition("_")[2]
        if x not in allowed:
            raise _Mismatch
        return x

    def on_event(self, instance: str, event: str) -> None:
        if self.pos >= len(self.expected) or self.expected[self.pos] != event:
            raise _Mismatch
        self.pos += 1

    def env(self, instance: str, node_id: str, what: str) -> bool:
        if self.used >= len(self.choices):
            raise _NeedChoice
        self.used += 1
        return self.choices[self.used - 1]

    def volatile(self, *a) -> dict:
        return {}


def admits(xml: str, models: dict[str, Any], conditions: list[str],
           init: dict[str, bool | None], volatile: list[str], ticks: list[list[str]],
           statuses: list[str | None] | None = None,
           blackboard: dict | None = None, limit: int = 5000,
           expect: list[dict | None] | None = None,
           sync: frozenset[str] | None = None, goal: dict[str, str] | None = None,
           path_writers: tuple[str, ...] | None = None,
           classes: dict[str, type[Node]] | None = None) -> int | None:
    """Is there a choice of the environment's decisions (and of the volatile values before
    each tick, and of the initial values ``init`` leaves as None) under which the reference
    makes exactly these ticks (lists of event names; ``[]`` or ``["idle"]``: no event), and
    returns these root statuses where ``statuses`` gives one (a status or a set of them), and meets ``expect`` (per
    tick: node name -> the status it returned in the tick, None: not ticked; ``"name:after"``
    -> its status after the tick)? Returns None if so, else the
    index of the first tick no configuration could make. The configurations are the
    reference's whole states, merged at tick boundaries."""
    frontier = {rt.key(): rt for rt in initial_configurations(xml, models, conditions, init,
                                                              blackboard, classes, sync=sync,
                                                              goal=goal,
                                                              path_writers=path_writers)}
    for t, want in enumerate(ticks):
        want = [e for e in want if e != "idle"]
        nxt: dict = {}
        for rt in frontier.values():
            vol_choices = [{}] if t == 0 or not volatile else [
                dict(zip(volatile, vs)) for vs in itertools.product([False, True],
                                                                    repeat=len(volatile))]
            news = [False, True] if goal is not None and t > 0 else [False]
            for vol, new_goal in itertools.product(vol_choices, news):
                stack: list[list[bool]] = [[]]
                while stack:
                    choices = stack.pop()
                    trial = copy.deepcopy(rt)
                    trial.world.update(vol)
                    trial.goal += new_goal
                    replay = _Replay(want, choices)
                    trial.chooser = replay
                    try:
                        _, status = trial.tick()
                    except _Mismatch:
                        continue
                    except _NeedChoice:
                        stack += [choices + [False], choices + [True]]
                        continue
                    if replay.pos != len(want):
                        continue
                    if statuses is not None and statuses[t] is not None and \
                            status not in _statuses(statuses[t]):
                        continue
                    if expect is not None and expect[t] and not _meets(trial, expect[t]):
                        continue
                    trial.chooser = None
                    nxt.setdefault(trial.key(), trial)
                    if len(nxt) > limit:
                        raise RuntimeError("admits: too many configurations")
        if not nxt:
            return t
        frontier = nxt
    return None


def _statuses(want: str | frozenset | set | tuple) -> frozenset:
    return frozenset([want]) if isinstance(want, str) else frozenset(want)


def _meets(rt: Runtime, want: dict) -> bool:
    for k, v in want.items():
        name, _, what = k.partition(":")
        got = rt.node(name).status if what == "after" else rt.returned.get(name)
        if got != v:
            return False
    return True


# ---------------------------------------------------------------------------------------------
# Every way one tick can go, from a configuration


class _Enumerate:
    """A chooser that plays the choices of ``prefix`` and asks for more (``_NeedChoice`` with
    the options) past it."""

    def __init__(self, prefix: list):
        self.prefix, self.used, self.options = prefix, 0, None

    def _next(self, options: list):
        if self.used < len(self.prefix):
            self.used += 1
            return self.prefix[self.used - 1]
        self.options = options
        raise _NeedChoice

    def action(self, instance: str, allowed: list[str]) -> str:
        return self._next(list(allowed))

    def env(self, instance: str, node_id: str, what: str) -> bool:
        return self._next([False, True])


def tick_outcomes(rt: Runtime, volatile: list[str], first: bool):
    """Every (events, status, configuration after) of one tick from ``rt``: all volatile
    values and goal changes (not before the first tick), action outcomes and environment
    decisions."""
    vols = [{}] if first or not volatile else [
        dict(zip(volatile, vs)) for vs in itertools.product([False, True], repeat=len(volatile))]
    news = [False, True] if rt.goal_readers is not None and not first else [False]
    for vol, new_goal in itertools.product(vols, news):
        base = copy.deepcopy(rt)
        base.world.update(vol)
        base.goal += new_goal
        stack: list[list] = [[]]
        while stack:
            prefix = stack.pop()
            trial = copy.deepcopy(base)
            chooser = trial.chooser = _Enumerate(prefix)
            try:
                events, status = trial.tick()
            except _NeedChoice:
                stack += [prefix + [o] for o in chooser.options]
                continue
            trial.chooser = None
            yield tuple(e for _, e in events), status, trial


def initial_configurations(xml: str, models, conditions, init: dict, blackboard=None,
                           classes=None, sync: frozenset[str] | None = None,
                           goal: dict[str, str] | None = None,
                           path_writers: tuple[str, ...] | None = None) -> list[Runtime]:
    free = [c for c in conditions if init.get(c) is None]
    out = []
    for values in itertools.product([False, True], repeat=len(free)):
        start = {c: (dict(zip(free, values))[c] if c in free else bool(init[c]))
                 for c in conditions}
        out.append(Runtime(xml, models, conditions, start, None, blackboard, classes, sync,
                           goal, path_writers))
    return out
