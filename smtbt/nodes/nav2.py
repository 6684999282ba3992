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


# -- the goal ([goal] in the mission): one fact per reader, set when the goal changes ----------
# nav2's goal readers each keep the goal they last read (goal_, goals_) and compare it with the
# blackboard's. The goal changes between ticks (the navigator's preemption, in its loop); a new
# goal differs from every goal read before (a PoseStamped with a new stamp), so one change sets
# every reader's "changed" variable (Var.goal) and a read clears it.

def _goal_controller_enter(c: Ctx) -> Action:
    if c.test("active", "==", 0):                 # not active: record the goal, tick
        c.set("active", 1)
        c.set("changed", 0)
        return Tick(0)
    changed = c.test("changed", "==", 1)          # goal_ != current_goal: record it
    c.set("changed", 0)
    if c.test("child_running", "==", 1) or changed:
        return Tick(0)
    return Return(RUNNING)


GOAL_UPDATED_CONTROLLER_READING = NodeType(
    "GoalUpdatedController", "decorator", _SRC + "decorator/goal_updated_controller.cpp",
    min_children=1, max_children=1,
    variables=lambda n, p, kids: _gated_vars(n, p, kids) + [
        Var("changed", 2, kept_on_halt=True, goal=True)],
    enter=_goal_controller_enter, resume=_gated("")[1], can_skip=_child, open_ports=True,
    description=GOAL_UPDATED_CONTROLLER.description.replace(
        "(here: at any later tick)", "(the mission's goal model)"))


def goal_reader_vars(kind: str) -> list[Var]:
    """The variables of a goal-reading condition instance (``kind`` of the mission's [goal])."""
    changed = Var("changed", 2, kept_on_halt=True, goal=True)    # goal_ is a member
    if kind == "updated":          # GoalUpdatedCondition: reads isStatusActive(status())
        return [Var("active", 2, status=True), changed]
    return [Var("first", 2, init=1, kept_on_halt=True), changed]  # first_time, never reset


def goal_reader_outcomes(kind: str) -> list[tuple[str, tuple, tuple]]:
    """(status, tests, updates) of one tick of a goal-reading condition, over its variables.

    ``updated`` (condition/goal_updated_condition.cpp): not active: record the goal,
    FAILURE; else SUCCESS iff the goal changed since it was recorded (and record it).
    ``globally_updated`` (condition/globally_updated_goal_condition.cpp): SUCCESS at its
    first tick ever (recording the goal), later as ``updated``.
    """
    head = ("active", "==", 0) if kind == "updated" else ("first", "==", 1)
    later = ("active", "==", 1) if kind == "updated" else ("first", "==", 0)
    first = (FAILURE if kind == "updated" else SUCCESS,
             (head,), (("active", 1) if kind == "updated" else ("first", 0), ("changed", 0)))
    return [first,
            (SUCCESS, (later, ("changed", "==", 1)), (("changed", 0),)),
            (FAILURE, (later, ("changed", "==", 0)), ())]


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


# -- NonblockingSequence (control/nonblocking_sequence.cpp) -----------------------------------

def _nb_enter(c: Ctx) -> Action:
    c.set("pending", 0)                           # all_success = true
    return Tick(0)


def _nb_resume(c: Ctx, i: int, status: str) -> Action:
    if status == FAILURE:
        c.reset_children()                        # haltChildren()
        c.set("pending", 0)
        return Return(FAILURE)
    if status == RUNNING:
        c.set("pending", 1)                       # all_success = false
    if i + 1 < c.children:
        return Tick(i + 1)
    if c.test("pending", "==", 0):
        c.reset_children()                        # haltChildren()
        return Return(SUCCESS)
    c.set("pending", 0)                           # a local: cleared to keep states canonical
    return Return(RUNNING)


NONBLOCKING_SEQUENCE = NodeType(
    "NonblockingSequence", "control", _SRC + "control/nonblocking_sequence.cpp",
    min_children=1, max_children=None,
    variables=lambda n, p, kids: [Var("pending", 2)],
    enter=_nb_enter, resume=_nb_resume,
    # a child that completed keeps its status until the node halts its children: an action
    # ticked again then returns it without running (StatefulActionNode::tick)
    keeps_child_status=lambda n, i: True,
    check=lambda n, p, kids: ("NonblockingSequence throws on a child that returns SKIPPED"
                              if any(kids) else None),
    description="ticks every child at every tick, even past a running one; FAILURE at the "
                "first failure (halting all), SUCCESS when all succeeded, else RUNNING")


# -- PersistentSequence (control/persistent_sequence.cpp) -------------------------------------

def _ps_resume(c: Ctx, i: int, status: str) -> Action:
    if status == RUNNING:
        return Return(RUNNING)
    if status == FAILURE:
        c.reset_children()                        # resetChildren()
        c.set("idx", 0)
        return Return(FAILURE)
    if i + 1 < c.children:                        # SUCCESS or SKIPPED: the next child
        c.set("idx", i + 1)
        return Tick(i + 1)
    c.reset_children()
    c.set("idx", 0)
    return Return(SUCCESS)


PERSISTENT_SEQUENCE = NodeType(
    "PersistentSequence", "control", _SRC + "control/persistent_sequence.cpp",
    ports=(Port("current_child_idx", "key"),), min_children=1, max_children=None,
    # the index lives on the blackboard: a halt does not reset it (assumed written by this
    # node only; the usual Script that sets it to 0 at the start agrees with the initial value)
    variables=lambda n, p, kids: [Var("idx", n, kept_on_halt=True)],
    enter=lambda c: Tick(c.get("idx")), resume=_ps_resume,
    description="a Sequence whose place is a blackboard entry: it resumes at the child that "
                "ran, also after a halt; a failure starts it over")


# -- PauseResumeController (control/pause_resume_controller.cpp) ------------------------------
# state_: the child it ticks. PAUSE_REQUESTED / RESUME_REQUESTED last only inside one tick
# (the service callbacks run in spin_some() at the start of tick(), which then at once resets
# the children and moves on to ON_PAUSE / ON_RESUME), so they are not values here.

_RESUMED, _PAUSED, _ON_PAUSE, _ON_RESUME = 0, 1, 2, 3
_NEXT = {_ON_PAUSE: _PAUSED, _ON_RESUME: _RESUMED}        # switchToNextState()


def _switch_next(c: Ctx) -> None:
    for state, nxt in _NEXT.items():
        if c.test("state", "==", state):
            c.set("state", nxt)
            return


def _prc_enter(c: Ctx) -> Action:
    if c.test("active", "==", 0):                 # status() == IDLE: state_ = RESUMED
        c.set("active", 1)
        c.set("state", _RESUMED)
    # spin_some(): the pause / resume requests served now (the environment's choice). A pause
    # is accepted unless PAUSED, a resume only when PAUSED; from PAUSED a resume and then a
    # pause may both be served, ending in PAUSE_REQUESTED
    if c.choose("a pause or resume request was served"):
        c.reset_children()                        # resetChildren()
        if c.test("state", "==", _PAUSED) and c.choose("the last one was a resume"):
            c.set("state", _ON_RESUME)
        else:
            c.set("state", _ON_PAUSE)
    for state in (_RESUMED, _PAUSED, _ON_PAUSE, _ON_RESUME):
        if c.test("state", "==", state):
            if state >= c.children:               # no child for this state
                _switch_next(c)
                return Return(RUNNING)
            return Tick(state)
    raise AssertionError("unreachable")


def _prc_resume(c: Ctx, i: int, status: str) -> Action:
    if status == RUNNING:
        return Return(RUNNING)
    if status == FAILURE:
        return Return(FAILURE)                    # the children are not reset
    if i == _RESUMED:                             # SUCCESS or SKIPPED of the RESUMED child
        return Return(SUCCESS)
    _switch_next(c)
    return Return(RUNNING)


PAUSE_RESUME_CONTROLLER = NodeType(
    "PauseResumeController", "control", _SRC + "control/pause_resume_controller.cpp",
    min_children=1, max_children=4,
    variables=lambda n, p, kids: [Var("state", 4), Var("active", 2, status=True),
                                  Var("running", 2, status=True)],
    enter=_prc_enter, resume=_prc_resume,
    # it completes without resetting its children, and BT.CPP's haltChild() halts (and so
    # resets below) only a RUNNING node: a completed child keeps its status until a request
    # or a halt while RUNNING resets it, and an action ticked again returns it without running
    keeps_child_status=lambda n, i: True, detaches=True, open_ports=True,
    description="ticks its RESUMED child (SUCCESS ends it); a pause request (here: at any "
                "tick) switches to ON_PAUSE then PAUSED, a resume to ON_RESUME then "
                "RESUMED, resetting the children; optional children 2-4 for those states")


NAV2 = (PIPELINE_SEQUENCE, RECOVERY_NODE, ROUND_ROBIN, RATE_CONTROLLER, DISTANCE_CONTROLLER,
        SPEED_CONTROLLER, GOAL_UPDATED_CONTROLLER, SINGLE_TRIGGER, GOAL_UPDATER,
        PATH_LONGER_ON_APPROACH, NONBLOCKING_SEQUENCE, PERSISTENT_SEQUENCE,
        PAUSE_RESUME_CONTROLLER)
