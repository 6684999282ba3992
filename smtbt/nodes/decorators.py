"""BehaviorTree.CPP 4.8.2's decorators (``src/decorators``, ``include/.../decorators``).

Every decorator has one child. ``DecoratorNode::executeTick`` resets a child that completed;
the rules reset it where the sources do. Time is abstracted soundly: a ``Timeout`` whose child
is running may fire at any later tick (its timer runs between ticks), and a ``Delay`` may end at
any tick; the environment chooses (``Ctx.choose``).
"""

from __future__ import annotations

from dataclasses import replace

from .base import (COMPLETED, FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, Generate,
                   NodeType, Port, PyTrees, Return, Tick, Var, Without)

ALL_FACTS = frozenset({SUCCESS, FAILURE, RUNNING})
_TIME = Without("time: BT.CPP's timer runs in real time, which a lockstep run does not choose")


def _builtin(cls: str) -> PyTrees:
    """One of py_trees' decorators, which behaves as the node."""
    return PyTrees(f"py_trees.decorators.{cls}(name={{label!r}}, child={{child}})")


def _drawn(port: str, values: list) -> Generate:
    """Drawn with ``port`` one of ``values``."""
    return Generate(attrs=lambda rng, n: ((port, str(rng.choice(values))),))


def _child(p: dict, kids: list[bool]) -> bool:
    return kids[0]


def _tick0(c: Ctx) -> Action:
    return Tick(0)


def _decorator(name: str, source: str, resume, description: str, **kw) -> NodeType:
    kw.setdefault("enter", _tick0)
    kw.setdefault("can_skip", _child)
    return NodeType(name, "decorator", source, min_children=1, max_children=1, resume=resume,
                    description=description, **kw)


def _reset_done(c: Ctx) -> None:
    """``resetChild()`` after the child returned SUCCESS or FAILURE: ``DecoratorNode::
    resetChild`` (``decorator_node.cpp``, 3.8.7 and 4.x) halts only a RUNNING child, so it
    is the child's ``resetStatus()``, and nothing below it is halted (docs/semantics.md,
    "Paths no run takes")."""
    c.reset_child_status(0)


def _inverter(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        _reset_done(c)
        return Return(FAILURE if status == SUCCESS else SUCCESS)
    return Return(status)


def _force(to: str):
    def resume(c: Ctx, i: int, status: str) -> Action:
        if status in COMPLETED:
            _reset_done(c)
            return Return(to)
        return Return(status)
    return resume


def _keep_running(c: Ctx, i: int, status: str) -> Action:
    if status == FAILURE:
        _reset_done(c)
        return Return(FAILURE)
    if status == SUCCESS:
        _reset_done(c)
    return Return(RUNNING)          # RUNNING, and SKIPPED's "return status()" (RUNNING)


def _subtree(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        _reset_done(c)
    return Return(status)


# -- RetryUntilSuccessful (retry_node.cpp) and Repeat (repeat_node.cpp) --------------------

def _counted_vars(port: str):
    def variables(n: int, p: dict, kids: list[bool]) -> list[Var]:
        m = p[port]
        if isinstance(m, str):
            # a count read from the blackboard keeps its counter beside the variables; it is
            # read at every tick, so the node may complete while its child is RUNNING (the
            # count dropped): its status, which gates the halts below (``detaches``)
            return [Var("running", 2, status=True)]
        return [Var("count", m + 1)] if m > 0 else []
    return variables


def _counted(port: str, again: str, yields: bool = True):
    """Retry (``again`` = FAILURE: try again after a failure) and Repeat (after a success).

    ``yields``: 4.x's rule, which returns RUNNING after an attempt that completed from IDLE
    (the next attempt is at the next root tick) and re-reads Retry's count after a failure;
    False: 3.8's (``retry_node.cpp``, ``repeat_node.cpp`` at 3.8.7), a ``while`` loop over the
    attempts inside one tick, the count read once at the top of ``tick()``.

    A count from the blackboard (``num_cycles="{n}"``) is read as BT.CPP reads it: at every
    tick (``getInput`` at the top of ``tick()``) and, for Retry, again after each failure
    ("Refresh max_attempts_"); the counter and the value read are then variables of the
    scripts (``Ctx.script("count", op)``: ``read``, ``more`` (count < n or n == -1),
    ``inc``, ``reset``), so the variable's range forks no path."""
    stop = SUCCESS if again == FAILURE else FAILURE
    final = FAILURE if again == FAILURE else SUCCESS

    def enter(c: Ctx) -> Action:
        m = c.param(port)
        if isinstance(m, str):
            c.script("count", "read")
            if not c.script("count", "more"):
                c.script("count", "reset")
                return Return(final)
            return Tick(0)
        if m == 0:
            return Return(final)            # do_loop is false from the start
        return Tick(0)

    def resume(c: Ctx, i: int, status: str) -> Action:
        m = c.param(port)
        read = isinstance(m, str)
        if status == stop:
            if read:
                c.script("count", "reset")
            elif m > 0:
                c.set("count", 0)
            _reset_done(c)
            return Return(stop)
        if status == RUNNING:
            return Return(RUNNING)
        if status == SKIPPED:
            c.reset_children()
            return Return(SKIPPED)
        # status == again: count it, and loop while attempts remain
        if read:
            c.script("count", "inc")
            if again == FAILURE and yields:
                c.script("count", "read")
            more = c.script("count", "more")
            if not more:
                c.script("count", "reset")
        else:
            more = m == -1 or c.test("count", "<", m - 1)
            if m > 0:
                c.add("count", 1) if more else c.set("count", 0)
        was_idle = yields and c.child_was_idle(0)
        _reset_done(c)
        if not more:
            return Return(final)
        if was_idle:
            return Return(RUNNING)          # emitWakeUpSignal(): the root is ticked again
        return Tick(0)

    return enter, resume


def _counted_type(name: str, source: str, port: str, again: str, description: str,
                  yields: bool = True, **facets) -> NodeType:
    enter, resume = _counted(port, again, yields)
    entry = _decorator(name, source, resume, description, enter=enter,
                      ports=(Port(port, "count", None, minimum=-1),),
                      variables=_counted_vars(port), uses_prev_status=yields,
                      detaches=lambda p: isinstance(p[port], str),
                      pytrees=facets.pop("pytrees", PyTrees(
                          f"{name}({{label!r}}, {{child}}, {{p[{port}]!r}})",
                          refuse=lambda p: _FROM_BOARD if isinstance(p[port], str) else None)),
                      generate=_drawn(port, [-1, 1, 2, 3]),
                      at_release=lambda facts: _COUNTED[(name, facts.retry_yields)], **facets)
    _COUNTED[(name, yields)] = entry
    return entry


# (name, yields) -> the entry: Retry and Repeat as each release has them
_COUNTED: dict[tuple[str, bool], NodeType] = {}


_FROM_BOARD = ("a count read from the blackboard cannot be exported to py_trees (it has no "
               "BT.CPP blackboard); use --format btcpp")


_RETRY = ("RetryUntilSuccessful", "src/decorators/retry_node.cpp", "num_attempts", FAILURE,
          "ticks its child again after each failure, up to num_attempts times (-1: forever)")
_REPEAT = ("Repeat", "src/decorators/repeat_node.cpp", "num_cycles", SUCCESS,
           "ticks its child again after each success, num_cycles times (-1: forever)")
_RETRY_FACETS = dict(search_facts=frozenset({FAILURE}), repair=(("num_attempts", "3"),))
_IN_ONE_TICK = Without("BT.CPP 3.8's loop over the attempts inside one tick is no class of the "
                       "shipped py_trees runtime: export under --btcpp-version 4.8.2")
RETRY = _counted_type(*_RETRY, **_RETRY_FACETS)
REPEAT = _counted_type(*_REPEAT)
RETRY_V3 = _counted_type(*_RETRY, yields=False, **{**_RETRY_FACETS, "pytrees": _IN_ONE_TICK})
REPEAT_V3 = _counted_type(*_REPEAT, yields=False, pytrees=_IN_ONE_TICK)


# -- RunOnce (run_once_node.h) -------------------------------------------------------------

def _run_once_enter(c: Ctx) -> Action:
    if c.test("done", "==", 1):
        if c.param("then_skip"):
            return Return(SKIPPED)
        return Return(SUCCESS if c.test("result", "==", 1) else FAILURE)
    return Tick(0)


def _run_once_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.set("done", 1)
        c.set("result", 1 if status == SUCCESS else 0)
        _reset_done(c)
    return Return(status)


_RUN_ONCE_SKIPS = ("RunOnce with then_skip=true (its default) cannot be exported to py_trees: "
                   "once its child completed it returns SKIPPED, and py_trees 2.x has no such "
                   "status (only SUCCESS, FAILURE, RUNNING, INVALID); write then_skip=false, "
                   "or use --format btcpp")
RUN_ONCE = _decorator(
    "RunOnce", "include/behaviortree_cpp/decorators/run_once_node.h", _run_once_resume,
    "ticks its child until it completes once; afterwards SKIPPED (then_skip=true) or the same "
    "status", enter=_run_once_enter, ports=(Port("then_skip", "bool", True),),
    variables=lambda n, p, kids: [Var("done", 2, kept_on_halt=True),
                                  Var("result", 2, kept_on_halt=True)],
    can_skip=lambda p, kids: bool(p["then_skip"]) or kids[0],
    pytrees=PyTrees("py_trees.decorators.OneShot(name={label!r}, child={child}, "
                    "policy=py_trees.common.OneShotPolicy.ON_COMPLETION)",
                    refuse=lambda p: _RUN_ONCE_SKIPS if p["then_skip"] else None),
    since="4.2.0",                                  # 3efde1e7, src/bt_factory.cpp
    generate=Generate(attrs=lambda rng, n: (("then_skip", rng.choice(["true", "false"])),)))


# -- Timeout (timeout_node.cpp) and Delay (delay_node.cpp) ---------------------------------

def _timeout_enter(c: Ctx) -> Action:
    if c.test("started", "==", 0):
        c.set("started", 1)
        return Tick(0)
    # the timer was started at an earlier tick and the child is still running: it may fire
    if c.param("msec") > 0 and c.choose("timeout fires"):
        c.halt_child(0)
        c.set("started", 0)
        return Return(FAILURE)
    return Tick(0)


def _timeout_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.set("started", 0)
        _reset_done(c)
    return Return(status)


TIMEOUT = _decorator(
    "Timeout", "src/decorators/timeout_node.cpp", _timeout_resume,
    "fails and halts its child when msec run out (here: at any tick while the child runs)",
    enter=_timeout_enter, ports=(Port("msec", "int", None, minimum=0),),
    variables=lambda n, p, kids: [Var("started", 2)],
    pytrees=PyTrees("Timeout({label!r}, {child}, env, {p[msec]!r})"), generate=_TIME)


def _delay_enter(c: Ctx) -> Action:
    if c.test("started", "==", 0):
        c.set("started", 1)
        c.set("complete", 0)
    if c.test("complete", "==", 1):
        return Tick(0)
    if c.choose("delay over"):
        c.set("complete", 1)
        return Tick(0)
    return Return(RUNNING)


def _delay_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.set("started", 0)
        c.set("complete", 0)
        _reset_done(c)
    return Return(status)


DELAY = _decorator(
    "Delay", "src/decorators/delay_node.cpp", _delay_resume,
    "returns RUNNING until delay_msec have passed (here: any number of ticks), then ticks "
    "its child", enter=_delay_enter, ports=(Port("delay_msec", "int", None, minimum=0),),
    variables=lambda n, p, kids: [Var("started", 2), Var("complete", 2)],
    pytrees=PyTrees("Delay({label!r}, {child}, env, {p[delay_msec]!r})"), generate=_TIME)


INVERTER = _decorator("Inverter", "src/decorators/inverter_node.cpp", _inverter,
                      "swaps its child's success and failure", pytrees=_builtin("Inverter"),
                      search_facts=ALL_FACTS, repair=(), generate=Generate())
FORCE_SUCCESS = _decorator("ForceSuccess",
                           "include/behaviortree_cpp/decorators/force_success_node.h",
                           _force(SUCCESS), "succeeds whenever its child completes",
                           pytrees=_builtin("FailureIsSuccess"), search_facts=ALL_FACTS,
                           repair=(), generate=Generate())
FORCE_FAILURE = _decorator("ForceFailure",
                           "include/behaviortree_cpp/decorators/force_failure_node.h",
                           _force(FAILURE), "fails whenever its child completes",
                           pytrees=_builtin("SuccessIsFailure"), search_facts=ALL_FACTS,
                           repair=(), generate=Generate())
KEEP_RUNNING = _decorator(
    "KeepRunningUntilFailure",
    "include/behaviortree_cpp/decorators/keep_running_until_failure_node.h", _keep_running,
    "returns RUNNING after each success of its child, FAILURE when it fails",
    can_skip=lambda p, kids: False, pytrees=_builtin("SuccessIsRunning"), generate=Generate())
SUBTREE = _decorator("SubTree", "src/decorators/subtree_node.cpp", _subtree,
                     "the root of another <BehaviorTree>, inlined; passes its status through",
                     ports=(Port("ID", "str", None),), open_ports=True,
                     pytrees=_builtin("PassThrough"), synthesis=False,
                     generate=Without("the root of another <BehaviorTree>: the generator "
                                      "writes one tree"), blackboard="4",
                     at_release=lambda facts: SUBTREE if facts.xml_format == 4 else SUBTREE_V3,
                     other_ports=(("__shared_blackboard", "BT.CPP 3.8's attribute; a 4.x "
                                   "<SubTree> is always isolated: remap its ports "
                                   "(goal=\"{goal}\") or _autoremap=\"true\""),))
# 3.8's SubTree (xml_parsing.cpp 677-709 at 3.8.7): isolated unless __shared_blackboard,
# remapping every other attribute to the caller's entry named by its value, braces not read
SUBTREE_V3 = replace(SUBTREE, source="src/decorators/subtree_node.cpp (3.8)", blackboard="3",
                     other_ports=(("_autoremap", "BT.CPP 4's attribute; 3.8's <SubTree> "
                                   "shares the caller's blackboard with "
                                   "__shared_blackboard=\"true\", its <SubTreePlus> reads "
                                   "__autoremap"),))

# -- Precondition (decorators/script_precondition.h 41-91) --------------------------------

_ELSE = ("SUCCESS", "FAILURE", "SKIPPED")


def _precondition_enter(c: Ctx) -> Action:
    """The ``if`` script only while ``_children_running`` is false: set when the script holds,
    cleared only when the child completes, so a SKIPPED child leaves it set (and the next
    tick ticks the child without the script). Its own name: a parent that reads the previous
    status gives the node a status variable ``running``, which a reset clears."""
    if c.test("children_running", "==", 1):
        return Tick(0)
    if c.script("condition"):
        c.set("children_running", 1)
        return Tick(0)
    return Return({"SUCCESS": SUCCESS, "FAILURE": FAILURE}.get(c.param("else"), SKIPPED))


def _precondition_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        _reset_done(c)
        c.set("children_running", 0)
    return Return(status)


def _precondition_check(n: int, p: dict, kids: list[bool]) -> str | None:
    if p["else"] not in _ELSE:
        return (f"Precondition else={p['else']!r}: one of {', '.join(_ELSE)} (RUNNING and "
                f"IDLE are not modelled)")
    return None


PRECONDITION = _decorator(
    "Precondition", "include/behaviortree_cpp/decorators/script_precondition.h",
    _precondition_resume, "ticks its child while the `if` script holds (checked only when the "
    "child is not running), else returns `else`; the script is modelled with a [blackboard], "
    "else the environment's choice", enter=_precondition_enter,
    ports=(Port("if", "str"), Port("else", "str", "FAILURE")),
    # halt() (DecoratorNode's) does not clear _children_running
    variables=lambda n, p, kids: [Var("children_running", 2, kept_on_halt=True)],
    can_skip=lambda p, kids: p["else"] == "SKIPPED" or kids[0], check=_precondition_check,
    synthesis=False,
    pytrees=Without("py_trees has no script language; a Precondition reads the blackboard"),
    generate=Without("its script reads the blackboard: drawn by tests/blackboard_gen.py"),
    since="4.0.1")

DECORATORS = (INVERTER, FORCE_SUCCESS, FORCE_FAILURE, RETRY, REPEAT, KEEP_RUNNING, RUN_ONCE,
              TIMEOUT, DELAY, SUBTREE, PRECONDITION)
