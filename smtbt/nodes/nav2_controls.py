"""nav2's control nodes (``nav2_behavior_tree/plugins/control``), as tick rules.

PipelineSequence, RecoveryNode, RoundRobin, NonblockingSequence, PersistentSequence and
PauseResumeController; the conventions are :mod:`.nav2`'s. Source files
(``ros-navigation/navigation2``, ``nav2_behavior_tree/``) are named in each entry.
"""

from __future__ import annotations

from typing import Callable

from .base import (FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, Generate, Port, Return, Tick,
                   Var, all_may_skip)
from .nav2_common import HALT_FLAGS, halted_while_running, nav2_type, not_in_humble, returns

NAV2 = ("nav2",)                     # drawn by the nav2 lockstep generator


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


PIPELINE_SEQUENCE = nav2_type(
    "PipelineSequence", "control", "control/pipeline_sequence.cpp", min_children=1,
    max_children=None, variables=_pipe_vars, enter=_pipe_enter, resume=_pipe_resume,
    can_skip=all_may_skip,
    # an action that succeeded keeps SUCCESS until the node halts its children: ticked again
    # on a later tick it returns SUCCESS without running (BtActionNode / StatefulActionNode)
    keeps_child_status=lambda n, i: True,
    description="ticks its children from the first at every tick, going on past a child "
                "that runs again if a later one ran; a failure halts all",
    generate=Generate(NAV2))


# -- RecoveryNode (control/recovery_node.cpp) ----------------------------------------------------

def _recovery_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    # retry_count_ survives a FAILURE after a skipped recovery (no halt() there)
    keep = len(kids) > 1 and kids[1]
    out = [Var("idx", 2), Var("retries", p["number_of_retries"] + 1, kept_on_halt=keep)]
    return out + (list(HALT_FLAGS) if keep else [])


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
    return returns(c, status) if _recovery_keeps(c) else Return(status)


def _recovery_loop(c: Ctx) -> Action:
    # while (current_child_idx_ < 2 && retry_count_ <= number_of_retries_)
    if c.test("retries", "<=", c.param("number_of_retries")):
        return Tick(1 if c.test("idx", "==", 1) else 0)
    _recovery_halt(c)
    return _recovery_return(c, FAILURE)


def _recovery_enter(c: Ctx) -> Action:
    if _recovery_keeps(c) and halted_while_running(c):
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


RECOVERY_NODE = nav2_type(
    "RecoveryNode", "control", "control/recovery_node.cpp",
    ports=(Port("number_of_retries", "int", 1, minimum=0),), min_children=2, max_children=2,
    variables=_recovery_vars, enter=_recovery_enter, resume=_recovery_resume,
    can_skip=lambda p, kids: kids[0], check=_recovery_check,
    description="ticks its first child; after a failure the second (the recovery), and the "
                "first again if it succeeded, up to number_of_retries times",
    generate=Generate(NAV2, lambda rng, n: (("number_of_retries",
                                             str(rng.choice([0, 1, 1, 2]))),)))


# -- RoundRobin (control/round_robin_node.cpp) -----------------------------------------------

def _rr_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    out = [Var("idx", n, kept_on_halt=True),      # current_child_idx_: kept after SUCCESS
           Var("failed", n + 1)]                  # num_failed_children_: 0 unless RUNNING
    if any(kids):
        out.append(Var("skipped", n + 1))         # the local num_skipped_children
    return out + list(HALT_FLAGS)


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
    return returns(c, SKIPPED if all_skipped else FAILURE)


def _rr_enter(c: Ctx) -> Action:
    if halted_while_running(c):
        c.set("idx", 0)
        c.set("failed", 0)
    if c.child_can_skip_any:
        c.set("skipped", 0)
    if not _rr_more(c):
        return _rr_end(c)
    return Tick(c.get("idx"))


def _rr_resume_rule(wraps: Callable[[Ctx], bool]) -> Callable[[Ctx, int, str], Action]:
    """RoundRobin's rule after child ``i`` returned ``status``; ``wraps``: does it go on from
    the last child to the first (main: its wrap_around port; Humble: always)."""
    def resume(c: Ctx, i: int, status: str) -> Action:
        n = c.children
        nxt = i + 1
        if status != RUNNING:
            if nxt == n:
                if wraps(c):
                    nxt = 0
                else:
                    if status == SKIPPED:
                        c.add("skipped", 1)
                    elif status == FAILURE:
                        c.add("failed", 1)
                    return _rr_end(c)             # break (a SUCCESS here ends in FAILURE too)
            c.set("idx", nxt)
        if status == SUCCESS:
            c.set("failed", 0)
            c.reset_children()                    # haltChildren(); the index is kept
            if c.child_can_skip_any:
                c.set("skipped", 0)
            return returns(c, SUCCESS)
        if status == RUNNING:
            if c.child_can_skip_any:
                c.set("skipped", 0)
            return returns(c, RUNNING)
        c.add("failed" if status == FAILURE else "skipped", 1)
        if _rr_more(c):
            return Tick(nxt)
        return _rr_end(c)

    return resume


_RR_FACETS = dict(
    min_children=1, max_children=None, variables=_rr_vars, enter=_rr_enter,
    can_skip=all_may_skip,
    # a child that failed keeps FAILURE until the node halts its children: with wrap_around
    # it may be ticked again first, and then returns FAILURE without running
    keeps_child_status=lambda n, i: True)

# Humble's (navigation2 humble, plugins/control/round_robin_node.cpp): no ports; a child's
# completion moves the index on, from the last child to the first; FAILURE once every child
# failed in turn. Its rule is main's with wrap_around true (3.8 has no SKIPPED). A
# wrap_around attribute is refused, as BT.CPP 3.8's XML parser refuses a port the node does
# not declare (xml_parsing.cpp: "the manifest of this node does not contain a port")
ROUND_ROBIN_HUMBLE = nav2_type(
    "RoundRobin", "control", "control/round_robin_node.cpp",
    resume=_rr_resume_rule(lambda c: True),
    other_ports=(("wrap_around", "a port of nav2's RoundRobin from navigation2 10ad099d9 "
                                 "(#5308) on, not in Humble's, which always wraps around "
                                 "(check with a 4.x --btcpp-version)"),),
    description="ticks its children in turn, starting after the one that last succeeded and "
                "cycling past the last; fails when they all failed in turn (Humble's nav2)",
    generate=Generate(NAV2), **_RR_FACETS)

ROUND_ROBIN = nav2_type(
    "RoundRobin", "control", "control/round_robin_node.cpp",
    ports=(Port("wrap_around", "bool", False),), resume=_rr_resume_rule(
        lambda c: bool(c.param("wrap_around"))),
    description="ticks its children in turn, starting after the one that last succeeded; "
                "fails when they all failed (wrap_around: cycling past the last)",
    at_release=lambda facts: ROUND_ROBIN if facts.round_robin_wrap_port else ROUND_ROBIN_HUMBLE,
    generate=Generate(NAV2, lambda rng, n: (("wrap_around", rng.choice(["true", "false"])),)),
    **_RR_FACETS)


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


NONBLOCKING_SEQUENCE = nav2_type(
    "NonblockingSequence", "control", "control/nonblocking_sequence.cpp",
    min_children=1, max_children=None,
    variables=lambda n, p, kids: [Var("pending", 2)],
    enter=_nb_enter, resume=_nb_resume,
    # a child that completed keeps its status until the node halts its children: an action
    # ticked again then returns it without running (StatefulActionNode::tick)
    keeps_child_status=lambda n, i: True,
    check=lambda n, p, kids: ("NonblockingSequence throws on a child that returns SKIPPED"
                              if any(kids) else None),
    description="ticks every child at every tick, even past a running one; FAILURE at the "
                "first failure (halting all), SUCCESS when all succeeded, else RUNNING",
    at_release=lambda facts: NONBLOCKING_SEQUENCE if facts.nav2_newer_controls
    else not_in_humble(NONBLOCKING_SEQUENCE, "fc8a642a8 (#5325)",
                         facts.nav2),
    generate=Generate(NAV2))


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


PERSISTENT_SEQUENCE = nav2_type(
    "PersistentSequence", "control", "control/persistent_sequence.cpp",
    ports=(Port("current_child_idx", "key"),), min_children=1, max_children=None,
    # the index lives on the blackboard: a halt does not reset it (assumed written by this
    # node only; the usual Script that sets it to 0 at the start agrees with the initial value)
    variables=lambda n, p, kids: [Var("idx", n, kept_on_halt=True)],
    enter=lambda c: Tick(c.get("idx")), resume=_ps_resume,
    description="a Sequence whose place is a blackboard entry: it resumes at the child that "
                "ran, also after a halt; a failure starts it over",
    # its own blackboard entry, 0 at the start
    at_release=lambda facts: PERSISTENT_SEQUENCE if facts.nav2_newer_controls
    else not_in_humble(PERSISTENT_SEQUENCE, "8e3aee684 (#5247)",
                         facts.nav2),
    generate=Generate(NAV2, lambda rng, n: (("current_child_idx",
                                             "{ps%d}" % rng.randrange(10**6)),)))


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


PAUSE_RESUME_CONTROLLER = nav2_type(
    "PauseResumeController", "control", "control/pause_resume_controller.cpp",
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
                "RESUMED, resetting the children; optional children 2-4 for those states",
    at_release=lambda facts: PAUSE_RESUME_CONTROLLER if facts.nav2_newer_controls
    else not_in_humble(PAUSE_RESUME_CONTROLLER, "8e3aee684 (#5247)",
                         facts.nav2),
    generate=Generate(NAV2))
