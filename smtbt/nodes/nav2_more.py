"""nav2's later nodes: NonblockingSequence, PersistentSequence, PauseResumeController, and the
goal readers of a mission's ``[goal]`` (GoalUpdated, GlobalUpdatedGoal, and GoalUpdatedController
reading the goal).

They follow the conventions of :mod:`.nav2` (BT.CPP 4's haltChild halts only a RUNNING node; the
environment's choices through ``Ctx.choose``) and build on its rate-like decorators. Source
files (``ros-navigation/navigation2``, ``nav2_behavior_tree/``) are named in each entry.
"""

from __future__ import annotations

from .base import FAILURE, RUNNING, SUCCESS, Action, Ctx, NodeType, Port, Return, \
    Tick, Var
from .nav2 import (_SRC, GOAL_UPDATED_CONTROLLER, PATH_LONGER_ON_APPROACH, _child, _gated,
                   _gated_vars, _longer_resume)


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


# -- PathLongerOnApproach reading the path (a mission's path_writers) --------------------------
# old_path_ is the path it recorded; isPathUpdated(new, old) (nav2_util/src/path_utils.cpp)
# needs a new path, so the child can be ticked only if a writer succeeded since the record: the
# variable "updated" (Var.path). The record is made whenever the child is not left RUNNING.

def _longer_path_enter(c: Ctx) -> Action:
    if c.test("first", "==", 1):                  # first_time_: record the path, SUCCESS
        c.set("first", 0)
        c.set("updated", 0)
        return Return(SUCCESS)
    if c.test("updated", "==", 1) and c.choose(
            "the new path is longer, the robot near the goal, for the same goal"):
        c.set("running", 1)
        return Tick(0)
    c.set("updated", 0)                           # old_path_ = new_path_
    return Return(SUCCESS)


def _longer_path_resume(c: Ctx, i: int, status: str) -> Action:
    if status in (SUCCESS, FAILURE):
        c.set("updated", 0)                       # old_path_ = new_path_
    return _longer_resume(c, i, status)


PATH_LONGER_ON_APPROACH_READING = NodeType(
    "PathLongerOnApproach", "decorator", PATH_LONGER_ON_APPROACH.source,
    min_children=1, max_children=1,
    variables=lambda n, p, kids: [Var("first", 2, init=1, kept_on_halt=True),
                                  Var("running", 2, status=True),
                                  Var("updated", 2, kept_on_halt=True, path=True)],
    enter=_longer_path_enter, resume=_longer_path_resume, can_skip=_child, open_ports=True,
    detaches=True, description=PATH_LONGER_ON_APPROACH.description.replace(
        "(here: at any tick but its first)", "(here: when a path writer succeeded since)"))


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
