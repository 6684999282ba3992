"""nav2's control and decorator nodes (``nav2_behavior_tree/plugins``), as tick rules.

nav2 builds them against BehaviorTree.CPP 4, whose ``ControlNode::haltChild(i)`` (and so
``haltChildren()``, ``resetChildren()``) calls the child's ``halt()`` only when the child is
RUNNING, and always resets its status to IDLE. A nav2 node's own ``halt()`` override (which
resets its members) therefore runs only when it is halted while RUNNING. The compiler resets a
halted node's variables unless they are ``kept_on_halt``; where a nav2 member survives a
completion (RoundRobin's index after a SUCCESS, RecoveryNode's retry count after a skipped
recovery) it is kept, and the rule applies the ``halt()`` reset itself at its next tick when a
pair of flags says it was halted while RUNNING: ``ran`` (kept: the node last returned RUNNING)
and ``alive`` (reset by every halt).

The decorators' time, odometry and goal inputs are abstracted soundly by the environment's
choice (``Ctx.choose``) at the point where nav2 decides between ticking the child and returning
the previous status; their ports are kept on the tree and reported as not modelled. A decorator
remembers whether its status is active (``BT::isStatusActive``: not IDLE, not SKIPPED): every
reset by its parent clears it, as does the root's reset after a completed tick.
``DecoratorNode::executeTick`` resets a child that completed, as in :mod:`.decorators`.

Source files (``ros-navigation/navigation2``, ``nav2_behavior_tree/``) are named in each entry.
The later nodes and the goal readers are in :mod:`.nav2_more`.
"""

from __future__ import annotations

from .base import (COMPLETED, FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, NodeType, Port,
                   Return, Tick, Var)

_SRC = "nav2_behavior_tree/plugins/"


def _all(p: dict, kids: list[bool]) -> bool:
    return bool(kids) and all(kids)


def _child(p: dict, kids: list[bool]) -> bool:
    return kids[0]


# -- the halt()-while-RUNNING flags ----------------------------------------------------------

_FLAGS = [Var("ran", 2, kept_on_halt=True), Var("alive", 2)]


def _halted_while_running(c: Ctx) -> bool:
    """Was the node halted (its ``halt()`` called) since it last returned RUNNING?"""
    return c.test("ran", "==", 1) and c.test("alive", "==", 0)


def _returns(c: Ctx, status: str) -> Action:
    running = 1 if status == RUNNING else 0
    c.set("ran", running)
    c.set("alive", running)
    return Return(status)


# -- PipelineSequence (control/pipeline_sequence.cpp) ------------------------------------------

def _pipe_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    out = [Var("last", n)]                        # last_child_ticked_: 0 whenever not RUNNING
    if any(kids):
        out.append(Var("skipped", n + 1))         # the local skipped_count
    return out


def _pipe_enter(c: Ctx) -> Action:
    if c.child_can_skip_any:
        c.set("skipped", 0)
    return Tick(0)


def _pipe_clear(c: Ctx) -> None:
    if c.child_can_skip_any:                      # a local: cleared to keep states canonical
        c.set("skipped", 0)


def _pipe_resume(c: Ctx, i: int, status: str) -> Action:
    n = c.children
    if status == FAILURE:
        c.reset_children()                        # haltChildren()
        c.set("last", 0)
        _pipe_clear(c)
        return Return(FAILURE)
    if status == SKIPPED:
        c.add("skipped", 1)
    elif status == RUNNING:
        if c.test("last", "<=", i):               # i >= last_child_ticked_
            c.set("last", i)
            _pipe_clear(c)
            return Return(RUNNING)
        # else: an earlier child is running again; go on to the next one
    if i + 1 < n:
        return Tick(i + 1)
    all_skipped = c.child_can_skip_any and c.test("skipped", "==", n)
    c.reset_children()
    c.set("last", 0)
    _pipe_clear(c)
    return Return(SKIPPED if all_skipped else SUCCESS)


PIPELINE_SEQUENCE = NodeType(
    "PipelineSequence", "control", _SRC + "control/pipeline_sequence.cpp", min_children=1,
    max_children=None, variables=_pipe_vars, enter=_pipe_enter, resume=_pipe_resume,
    can_skip=_all,
    # an action that succeeded keeps SUCCESS until the node halts its children: ticked again
    # on a later tick it returns SUCCESS without running (BtActionNode / StatefulActionNode)
    keeps_child_status=lambda n, i: True,
    description="ticks its children from the first at every tick, going on past a child "
                "that runs again if a later one ran; a failure halts all")


# -- RecoveryNode (control/recovery_node.cpp) ----------------------------------------------------

def _recovery_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    # retry_count_ survives a FAILURE after a skipped recovery (no halt() there)
    keep = len(kids) > 1 and kids[1]
    out = [Var("idx", 2), Var("retries", p["number_of_retries"] + 1, kept_on_halt=keep)]
    return out + (list(_FLAGS) if keep else [])


def _recovery_check(n: int, p: dict, kids: list[bool]) -> str | None:
    if n != 2:
        return f"RecoveryNode must have exactly 2 children, not {n}"
    return None


def _recovery_halt(c: Ctx) -> None:
    """RecoveryNode::halt(): ControlNode::halt() (reset the children), then the members."""
    c.reset_children()
    c.set("retries", 0)
    c.set("idx", 0)


def _recovery_keeps(c: Ctx) -> bool:
    return c.children > 1 and c.child_can_skip(1)


def _recovery_return(c: Ctx, status: str) -> Action:
    return _returns(c, status) if _recovery_keeps(c) else Return(status)


def _recovery_loop(c: Ctx) -> Action:
    # while (current_child_idx_ < 2 && retry_count_ <= number_of_retries_)
    if c.test("retries", "<=", c.param("number_of_retries")):
        return Tick(1 if c.test("idx", "==", 1) else 0)
    _recovery_halt(c)
    return _recovery_return(c, FAILURE)


def _recovery_enter(c: Ctx) -> Action:
    if _recovery_keeps(c) and _halted_while_running(c):
        c.set("retries", 0)                       # halt() ran when its parent halted it
        c.set("idx", 0)
    return _recovery_loop(c)


def _recovery_resume(c: Ctx, i: int, status: str) -> Action:
    n_retries = c.param("number_of_retries")
    if status == RUNNING:
        return _recovery_return(c, RUNNING)
    if i == 0:
        if status == SKIPPED:
            _recovery_halt(c)
            return _recovery_return(c, SKIPPED)
        if status == SUCCESS:
            c.halt_child(1)
            _recovery_halt(c)
            return _recovery_return(c, SUCCESS)
        if c.test("retries", "<", n_retries):
            c.halt_child(0)
            c.set("idx", 1)
            return _recovery_loop(c)
        _recovery_halt(c)
        return _recovery_return(c, FAILURE)
    if status == SKIPPED:                         # no recovery possible; not a retry
        c.set("idx", 0)
        c.halt_child(1)
        return _recovery_return(c, FAILURE)
    if status == SUCCESS:
        c.halt_child(1)
        c.add("retries", 1)
        c.set("idx", 0)
        return _recovery_loop(c)
    _recovery_halt(c)
    return _recovery_return(c, FAILURE)


RECOVERY_NODE = NodeType(
    "RecoveryNode", "control", _SRC + "control/recovery_node.cpp",
    ports=(Port("number_of_retries", "int", 1, minimum=0),), min_children=2, max_children=2,
    variables=_recovery_vars, enter=_recovery_enter, resume=_recovery_resume,
    can_skip=lambda p, kids: kids[0], check=_recovery_check,
    description="ticks its first child; after a failure the second (the recovery), and the "
                "first again if it succeeded, up to number_of_retries times")


# -- RoundRobin (control/round_robin_node.cpp) -----------------------------------------------

def _rr_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    out = [Var("idx", n, kept_on_halt=True),      # current_child_idx_: kept after SUCCESS
           Var("failed", n + 1)]                  # num_failed_children_: 0 unless RUNNING
    if any(kids):
        out.append(Var("skipped", n + 1))         # the local num_skipped_children
    return out + list(_FLAGS)


def _rr_more(c: Ctx) -> bool:
    """while (num_failed_children_ + num_skipped_children < num_children)"""
    n = c.children
    if not c.child_can_skip_any:
        return c.test("failed", "<", n)
    for k in range(n + 1):
        if c.test("skipped", "==", k):
            return c.test("failed", "<", n - k)
    return False


def _rr_end(c: Ctx) -> Action:
    all_skipped = c.child_can_skip_any and c.test("skipped", "==", c.children)
    c.reset_children()                            # halt(): ControlNode::halt(), members
    c.set("idx", 0)
    c.set("failed", 0)
    if c.child_can_skip_any:
        c.set("skipped", 0)
    return _returns(c, SKIPPED if all_skipped else FAILURE)


def _rr_enter(c: Ctx) -> Action:
    if _halted_while_running(c):
        c.set("idx", 0)
        c.set("failed", 0)
    if c.child_can_skip_any:
        c.set("skipped", 0)
    if not _rr_more(c):
        return _rr_end(c)
    return Tick(c.get("idx"))


def _rr_resume(c: Ctx, i: int, status: str) -> Action:
    n = c.children
    nxt = i + 1
    if status != RUNNING:
        if nxt == n:
            if c.param("wrap_around"):
                nxt = 0
            else:
                if status == SKIPPED:
                    c.add("skipped", 1)
                elif status == FAILURE:
                    c.add("failed", 1)
                return _rr_end(c)                 # break (a SUCCESS here ends in FAILURE too)
        c.set("idx", nxt)
    if status == SUCCESS:
        c.set("failed", 0)
        c.reset_children()                        # haltChildren(); the index is kept
        if c.child_can_skip_any:
            c.set("skipped", 0)
        return _returns(c, SUCCESS)
    if status == RUNNING:
        if c.child_can_skip_any:
            c.set("skipped", 0)
        return _returns(c, RUNNING)
    c.add("failed" if status == FAILURE else "skipped", 1)
    if _rr_more(c):
        return Tick(nxt)
    return _rr_end(c)


ROUND_ROBIN = NodeType(
    "RoundRobin", "control", _SRC + "control/round_robin_node.cpp",
    ports=(Port("wrap_around", "bool", False),), min_children=1, max_children=None,
    variables=_rr_vars, enter=_rr_enter, resume=_rr_resume, can_skip=_all,
    # a child that failed keeps FAILURE until the node halts its children: with wrap_around
    # it may be ticked again first, and then returns FAILURE without running
    keeps_child_status=lambda n, i: True,
    description="ticks its children in turn, starting after the one that last succeeded; "
                "fails when they all failed (wrap_around: cycling past the last)")


# -- the rate-like decorators --------------------------------------------------------------

def _gated_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    return [Var("active", 2, status=True),        # isStatusActive(status())
            Var("child_running", 2)]              # child_node_->status() == RUNNING


def _gated(what: str):
    """RateController, DistanceController, SpeedController, GoalUpdatedController.

    On a tick where the node is not active it (re)starts its timer / pose / goal and ticks the
    child (``first_time_``); later it ticks the child while the child is RUNNING, else when
    ``what`` holds (the environment's choice), else returns ``status()``: RUNNING, just set.
    """
    def enter(c: Ctx) -> Action:
        if c.test("active", "==", 0):
            c.set("active", 1)
            return Tick(0)
        if c.test("child_running", "==", 1):
            return Tick(0)
        if c.choose(what):
            return Tick(0)
        return Return(RUNNING)

    def resume(c: Ctx, i: int, status: str) -> Action:
        # SKIPPED: tick() had set RUNNING and executeTick keeps a status on SKIPPED
        # (tree_node.cpp), so the node stays active
        c.set("child_running", 1 if status == RUNNING else 0)
        if status in COMPLETED:
            c.reset_children()                    # DecoratorNode::executeTick
        return Return(status)

    return enter, resume


def _gated_type(name: str, file: str, what: str, description: str) -> NodeType:
    enter, resume = _gated(what)
    return NodeType(name, "decorator", _SRC + "decorator/" + file, min_children=1,
                    max_children=1, variables=_gated_vars, enter=enter, resume=resume,
                    can_skip=_child, open_ports=True, description=description)


RATE_CONTROLLER = _gated_type(
    "RateController", "rate_controller.cpp", "the period 1/hz has elapsed",
    "ticks its child at its first tick, while it runs, and then at most at hz (here: at any "
    "later tick); otherwise RUNNING")
DISTANCE_CONTROLLER = _gated_type(
    "DistanceController", "distance_controller.cpp", "the robot travelled distance",
    "ticks its child at its first tick, while it runs, and then each time the robot has "
    "travelled distance (here: at any later tick); otherwise RUNNING. The robot pose is "
    "assumed available (nav2 fails when the TF lookup fails)")
SPEED_CONTROLLER = _gated_type(
    "SpeedController", "speed_controller.cpp", "the speed-scaled period elapsed or the goal "
    "changed",
    "ticks its child at its first tick, while it runs, and then at a rate scaled by the "
    "robot's speed or when the goal changes (here: at any later tick); otherwise RUNNING")
GOAL_UPDATED_CONTROLLER = _gated_type(
    "GoalUpdatedController", "goal_updated_controller.cpp", "the goal was updated",
    "ticks its child at its first tick, while it runs, and when the goal was updated (here: "
    "at any later tick); otherwise RUNNING")


# -- SingleTrigger (decorator/single_trigger_node.cpp) ---------------------------------------

def _single_enter(c: Ctx) -> Action:
    if c.test("active", "==", 0):
        c.set("active", 1)
        c.set("fired", 0)                         # first_time_ = true
    if c.test("fired", "==", 0):
        return Tick(0)
    return Return(FAILURE)


def _single_resume(c: Ctx, i: int, status: str) -> Action:
    # SKIPPED: the status set RUNNING in tick() is kept, so the node stays active
    if status in COMPLETED:
        c.set("fired", 1)                         # first_time_ = false
        c.reset_children()                        # DecoratorNode::executeTick
    return Return(status)


SINGLE_TRIGGER = NodeType(
    "SingleTrigger", "decorator", _SRC + "decorator/single_trigger_node.cpp", min_children=1,
    max_children=1,
    variables=lambda n, p, kids: [Var("active", 2, status=True), Var("fired", 2)],
    enter=_single_enter, resume=_single_resume, can_skip=_child,
    description="ticks its child until it completes once, then FAILURE until it is reset")


# -- GoalUpdater (decorator/goal_updater_node.cpp) ---------------------------------------------

def _pass_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.reset_children()                        # DecoratorNode::executeTick
    return Return(status)


GOAL_UPDATER = NodeType(
    "GoalUpdater", "decorator", _SRC + "decorator/goal_updater_node.cpp", min_children=1,
    max_children=1, enter=lambda c: Tick(0), resume=_pass_resume, can_skip=_child,
    open_ports=True,
    description="writes the latest goal to the blackboard (not modelled) and returns its "
                "child's status")


# -- PathLongerOnApproach (decorator/path_longer_on_approach.cpp) -----------------------------

def _longer_enter(c: Ctx) -> Action:
    if c.test("first", "==", 1):                  # first_time_: no old path to compare with
        c.set("first", 0)
        return Return(SUCCESS)
    if c.choose("the path was updated, the robot is near the goal and the new path is "
                "longer, for the same goal"):
        c.set("running", 1)                       # setStatus(RUNNING), kept if it SKIPs
        return Tick(0)
    return Return(SUCCESS)                        # the child is neither ticked nor halted


def _longer_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.reset_children()                        # resetChild()
    return Return(status)


PATH_LONGER_ON_APPROACH = NodeType(
    "PathLongerOnApproach", "decorator", _SRC + "decorator/path_longer_on_approach.cpp",
    min_children=1, max_children=1,
    variables=lambda n, p, kids: [Var("first", 2, init=1, kept_on_halt=True),
                                  Var("running", 2, status=True)],
    enter=_longer_enter, resume=_longer_resume, can_skip=_child, open_ports=True,
    detaches=True,
    description="ticks its child when a new path for the same goal is longer than the old "
                "one near the goal (here: at any tick but its first); otherwise SUCCESS, "
                "leaving a RUNNING child as it is")


# the later nodes build on the rules above
from .nav2_more import NONBLOCKING_SEQUENCE, PAUSE_RESUME_CONTROLLER, PERSISTENT_SEQUENCE  # noqa: E402,E501


NAV2 = (PIPELINE_SEQUENCE, RECOVERY_NODE, ROUND_ROBIN, RATE_CONTROLLER, DISTANCE_CONTROLLER,
        SPEED_CONTROLLER, GOAL_UPDATED_CONTROLLER, SINGLE_TRIGGER, GOAL_UPDATER,
        PATH_LONGER_ON_APPROACH, NONBLOCKING_SEQUENCE, PERSISTENT_SEQUENCE,
        PAUSE_RESUME_CONTROLLER)
