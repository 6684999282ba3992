"""BehaviorTree.CPP 4.8.2's parallel controls (``src/controls/parallel_node.cpp``,
``parallel_all_node.cpp``), as tick rules; the conventions are :mod:`.controls`'.
"""

from __future__ import annotations

import random

from .base import (FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, Generate, NodeType, Port,
                   PyTrees, Return, Tick, Var, Without, all_may_skip)


def runtime_control(name: str, ports: str = "") -> PyTrees:
    """A control class of the shipped py_trees runtime, named as the node."""
    return PyTrees(f"{name}({{label!r}}, [{{kids}}]{ports})")


# -- Parallel (parallel_node.cpp) ---------------------------------------------------------

def _threshold(value: int, n: int) -> int:
    return max(n + value + 1, 0) if value < 0 else value


def _parallel_check(n: int, p: dict, kids: list[bool]) -> str | None:
    s, f = _threshold(p["success_count"], n), _threshold(p["failure_count"], n)
    if n < s:
        return (f"success_count={p['success_count']} needs {s} successes but the node has "
                f"{n} children (BT.CPP: 'Number of children is less than threshold. Can never "
                f"succeed.')")
    if n < f:
        return (f"failure_count={p['failure_count']} needs {f} failures but the node has {n} "
                f"children (BT.CPP: 'Number of children is less than threshold. Can never "
                f"fail.')")
    return None


def _parallel_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    out = [Var(f"done{i}", 2) for i in range(n)]
    out += [Var("successes", n + 1), Var("failures", n + 1)]
    if any(kids):
        out.append(Var("skipped", n + 1))
    return out


def _parallel_enter(c: Ctx) -> Action:
    if c.child_can_skip_any:
        c.set("skipped", 0)
    return _parallel_visit(c, 0, fresh=True)


def _parallel_visit(c: Ctx, i: int, fresh: bool = False) -> Action:
    """Child ``i`` next; ``fresh``: no child was ticked since the node's tick began."""
    if c.test(f"done{i}", "==", 0):
        _done_counted(c)
        return Tick(i)
    return _parallel_after(c, i, fresh)


def _done_counted(c: Ctx) -> None:
    """The done children are the ones counted: a child joins ``completed_list_`` exactly
    when ``success_count_`` or ``failure_count_`` grows by one, and clear() empties all
    three, so the number of done bits is ``successes + failures``. Tested with the done bits
    and the failure count the path has decided already (:meth:`Ctx.known`: no fork)."""
    bits = [c.known(f"done{i}") for i in range(c.children)]
    failures = c.known("failures")
    ones, zeros = bits.count(1), bits.count(0)
    if failures is None or ones + zeros == 0:
        return
    if c.test("successes", "<", ones - failures) or \
            c.test("successes", ">", c.children - zeros - failures):
        c.unreachable("Parallel's done bits are not its counts")


def _parallel_clear(c: Ctx) -> None:
    for i in range(c.children):
        c.set(f"done{i}", 0)
    c.set("successes", 0)
    c.set("failures", 0)


def _parallel_reset(c: Ctx) -> None:
    """``clear(); resetChildren();``. resetChildren() halts only a RUNNING child and resets
    every child's status (``control_node.cpp``). Where the counts say every child is done
    (``successes + failures == n``: a child joins ``completed_list_`` exactly when one of
    the counts grows), every child returned SUCCESS or FAILURE and was not ticked since, so
    nothing is halted: only their status is reset (docs/semantics.md, "Paths no run
    takes"). Otherwise the children are halted as before (the ones not done may run)."""
    n = c.children
    every = _counts_say_all_done(c)
    if every:
        for i in range(n):
            if c.test(f"done{i}", "==", 0):
                c.unreachable("Parallel's counts say every child is done, a done bit not")
    _parallel_clear(c)
    for i in range(n):
        if every:
            c.reset_child_status(i)
        else:
            c.halt_child(i)


def _counts_say_all_done(c: Ctx) -> bool:
    n = c.children
    for f in range(n + 1):
        if c.test("failures", "==", f):
            if c.test("successes", ">", n - f):
                c.unreachable("Parallel with more children done than it has")
            return c.test("successes", "==", n - f)
    return False


def _parallel_after(c: Ctx, i: int, fresh: bool = False) -> Action:
    n = c.children
    raw_s = c.param("success_count")
    need = _threshold(raw_s, n)
    fail_at = _threshold(c.param("failure_count"), n)
    done = c.test("successes", ">=", need)
    if not done and raw_s < 0 and c.child_can_skip_any:
        # success_count_ + skipped_count >= required: one test per possible skipped count
        for k in range(n + 1):
            if c.test("skipped", "==", k):
                done = c.test("successes", ">=", need - k)
                break
    failed = not done and (c.test("failures", ">", n - need) or c.test("failures", "==", fail_at))
    if (done or failed) and fresh:
        _fresh_completion(c)
    if done or failed:
        _parallel_reset(c)
        return Return(SUCCESS if done else FAILURE)
    if i + 1 < n:
        return _parallel_visit(c, i + 1, fresh)
    if fresh:
        c.unreachable("Parallel ticked with every child done")
    _done_counted(c)
    if c.child_can_skip_any and c.test("skipped", "==", n):
        return Return(SKIPPED)
    return Return(RUNNING)


def _fresh_completion(c: Ctx) -> None:
    """The counts decide before any child was ticked in this tick: they are the counts the
    node kept at its last return, where they decided nothing (else it completed and cleared
    them), unless they are the cleared ones (``success_count="0"``: BT.CPP succeeds at once)."""
    if not (c.test("successes", "==", 0) and c.test("failures", "==", 0)):
        c.unreachable("Parallel entered with counts that completed it at its last tick")


def _parallel_decides(c: Ctx) -> bool:
    """Do the counts complete the node (the tests of :func:`_parallel_after`, read only)?"""
    n = c.children
    raw_s = c.param("success_count")
    need = _threshold(raw_s, n)
    if c.test("successes", ">=", need):
        return True
    if raw_s < 0 and c.child_can_skip_any:
        for k in range(n + 1):
            if c.test("skipped", "==", k):
                if c.test("successes", ">=", need - k):
                    return True
                break
    return c.test("failures", ">", n - need) or \
        c.test("failures", "==", _threshold(c.param("failure_count"), n))


def _kept_counts(c: Ctx, i: int) -> None:
    """When child ``i`` returns, the counts are the ones the tests after child ``i - 1``
    found deciding nothing (else the node completed there and ticked no further child);
    for child 0 they are the counts kept at the node's last return, which decided nothing
    either, or the cleared counts 0 (``success_count="0"``: child 0 is ticked before the
    first test)."""
    n = c.children
    cleared_decide = _threshold(c.param("success_count"), n) == 0 or \
        _threshold(c.param("failure_count"), n) == 0
    if i == 0 and cleared_decide and c.test("successes", "==", 0) and \
            c.test("failures", "==", 0):
        return
    if _parallel_decides(c):
        c.unreachable("Parallel's child returned while the counts had completed the node")


def _parallel_resume(c: Ctx, i: int, status: str) -> Action:
    _kept_counts(c, i)
    if status == SUCCESS:
        c.set(f"done{i}", 1)
        c.add("successes", 1)
    elif status == FAILURE:
        c.set(f"done{i}", 1)
        c.add("failures", 1)
    elif status == SKIPPED:
        c.add("skipped", 1)
    return _parallel_after(c, i)


def _parallel_attrs(rng: random.Random, n: int) -> tuple:
    """Thresholds in -n-1 .. n, both reachable (else the default -1 and 1)."""
    s = rng.choice([v for v in range(-n - 1, n + 1) if v != 0 or True])
    f = rng.choice(list(range(-n - 1, n + 1)))
    if (s if s >= 0 else max(n + s + 1, 0)) > n or (f if f >= 0 else max(n + f + 1, 0)) > n:
        s, f = -1, 1
    return (("success_count", str(s)), ("failure_count", str(f)))


_V4_PORTS = (("success_threshold", "BT.CPP 3.8's port; in 4.x it is "
                                    "success_count (check with --btcpp-version 3.8.7)"),
             ("failure_threshold", "BT.CPP 3.8's port; in 4.x it is "
                                   "failure_count (check with --btcpp-version 3.8.7)"),
             ("threshold", "BT.CPP 2's port; in 4.x it is success_count"))
PARALLEL = NodeType(
    "Parallel", "control", "src/controls/parallel_node.cpp",
    ports=(Port("success_count", "int", -1), Port("failure_count", "int", 1)),
    other_ports=_V4_PORTS,
    at_release=lambda facts: PARALLEL if facts.xml_format == 4 else PARALLEL_V3,
    min_children=1, max_children=None, variables=_parallel_vars, enter=_parallel_enter,
    resume=_parallel_resume, can_skip=all_may_skip, check=_parallel_check,
    ticking=lambda n, i: ((f"done{i}", "==", 0),),
    description="ticks every child not yet done; succeeds at success_count successes, fails "
                "at failure_count failures (negative: counted from the number of children)",
    pytrees=runtime_control("Parallel", ", {p[success_count]!r}, {p[failure_count]!r}"),
    generate=Generate(attrs=_parallel_attrs))


# -- Parallel as BT.CPP 3.8 has it (3.8.7 src/controls/parallel_node.cpp) -----------------
#
# A child that completed goes to ``skip_list_`` and is not ticked again; at each tick the
# loop counts, child by child in order, the children that succeeded and failed (a skipped
# child's ``status()``), and checks the thresholds right after counting one:
# ``success == successThreshold()`` succeeds, ``failure > n - successThreshold()`` or
# ``failure == failureThreshold()`` fails (both clear the list and resetChildren()). So a
# child after one that completes the node is not ticked, and a RUNNING child before a
# completed one is ticked again. ``done{i}``: 0 not in the list, 1 succeeded, 2 failed.

def _parallel3_check(n: int, p: dict, kids: list[bool]) -> str | None:
    s, f = p["success_threshold"], p["failure_threshold"]
    # successThreshold(): n + s + 1 in size_t, so below -(n+1) it wraps to a huge value
    for name, v, what in (("success_threshold", s, "succeed"), ("failure_threshold", f, "fail")):
        t = n + v + 1 if v < 0 else v
        if t < 0 or n < t:
            return (f"{name}={v} needs more than the node's {n} children (BT.CPP 3.8: 'Number "
                    f"of children is less than threshold. Can never {what}.')")
    return None


def _parallel3_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    return [Var(f"done{i}", 3) for i in range(n)] + [Var("successes", n + 1),
                                                      Var("failures", n + 1)]


def _parallel3_enter(c: Ctx) -> Action:
    c.set("successes", 0)
    c.set("failures", 0)
    return _parallel3_visit(c, 0)


def _parallel3_visit(c: Ctx, i: int) -> Action:
    """Child ``i`` next: ticked unless in the skip list, where its status is counted."""
    while i < c.children:
        if c.test(f"done{i}", "==", 0):
            return Tick(i)
        status = SUCCESS if c.test(f"done{i}", "==", 1) else FAILURE
        act = _parallel3_count(c, i, status)
        if act is not None:
            return act
        i += 1
    return Return(RUNNING)


def _parallel3_count(c: Ctx, i: int, status: str) -> Action | None:
    n = c.children
    need = _threshold(c.param("success_threshold"), n)
    fail_at = _threshold(c.param("failure_threshold"), n)
    if status == SUCCESS:
        c.add("successes", 1)
        done = c.test("successes", "==", need)
        failed = False
    else:
        c.add("failures", 1)
        done = False
        failed = c.test("failures", ">", n - need) or c.test("failures", "==", fail_at)
    if done or failed:
        for j in range(n):
            c.set(f"done{j}", 0)
        c.reset_children()
        return Return(SUCCESS if done else FAILURE)
    return None


def _parallel3_resume(c: Ctx, i: int, status: str) -> Action:
    if status == RUNNING:
        return _parallel3_visit(c, i + 1)
    c.set(f"done{i}", 1 if status == SUCCESS else 2)
    act = _parallel3_count(c, i, status)
    return act if act is not None else _parallel3_visit(c, i + 1)


def _parallel3_attrs(rng: random.Random, n: int) -> tuple:
    """Thresholds in -n-1 .. n (the ones BT.CPP 3.8 accepts)."""
    return (("success_threshold", str(rng.randint(-n - 1, n))),
            ("failure_threshold", str(rng.randint(-n - 1, n))))


PARALLEL_V3 = NodeType(
    "Parallel", "control", "src/controls/parallel_node.cpp (3.8)",
    ports=(Port("success_threshold", "int", None), Port("failure_threshold", "int", 1)),
    other_ports=(("success_count", "BT.CPP 4's port; in 3.8 it is success_threshold (check "
                                   "with --btcpp-version 4.0.1 or later)"),
                 ("failure_count", "BT.CPP 4's port; in 3.8 it is failure_threshold (check "
                                   "with --btcpp-version 4.0.1 or later)"),
                 ("threshold", "BT.CPP 2's port; in 3.8 it is success_threshold")),
    at_release=PARALLEL.at_release,
    min_children=1, max_children=None, variables=_parallel3_vars, enter=_parallel3_enter,
    resume=_parallel3_resume, check=_parallel3_check,
    ticking=lambda n, i: ((f"done{i}", "==", 0),),
    description="ticks every child not yet done; succeeds when success_threshold of them "
                "succeeded, fails at failure_threshold failures (counted child by child at "
                "each tick)",
    pytrees=Without("BT.CPP 3.8's Parallel counts its children in order at each tick, which "
                    "the shipped runtime's Parallel does not"),
    generate=Generate(attrs=_parallel3_attrs))


# -- ParallelAll (parallel_all_node.cpp) ---------------------------------------------------

def _pall_vars(n: int, p: dict, kids: list[bool]) -> list[Var]:
    # BT.CPP's completed_list_ is the done bits; its size is their sum, a count kept only
    # where SKIPPED children make "finished" a comparison with the skipped count
    out = [Var(f"done{i}", 2) for i in range(n)]
    out += [Var("completed", n + 1), Var("failures", n + 1)] if any(kids) else \
        [Var("failures", n + 1)]
    if any(kids):
        out.append(Var("skipped", n + 1))
    return out


def _pall_check(n: int, p: dict, kids: list[bool]) -> str | None:
    f = _threshold(p["max_failures"], n)
    if n < f:
        return (f"max_failures={p['max_failures']} needs {f} failures but the node has {n} "
                f"children (BT.CPP: 'Number of children is less than threshold. Can never "
                f"fail.')")
    return None


def _pall_enter(c: Ctx) -> Action:
    if c.child_can_skip_any:
        c.set("skipped", 0)
    return _pall_visit(c, 0, fresh=True)


def _pall_visit(c: Ctx, i: int, fresh: bool = False) -> Action:
    """The next child not done from ``i``; ``fresh``: none was ticked in this tick yet."""
    while i < c.children:
        if c.test(f"done{i}", "==", 0):
            return Tick(i)
        i += 1
    if fresh:   # the tick that set the last done bit found them all done and cleared them
        c.unreachable("ParallelAll ticked with every child done")
    return _pall_end(c)


def _pall_end(c: Ctx) -> Action:
    n = c.children
    if c.child_can_skip_any and c.test("skipped", "==", n):
        return Return(SKIPPED)
    finished = False
    if c.child_can_skip_any:
        for k in range(n + 1):
            if c.test("skipped", "==", k):
                finished = c.test("completed", ">=", n - k)
                break
    else:
        finished = all(c.test(f"done{i}", "==", 1) for i in range(n))
    if not finished:
        return Return(RUNNING)
    failed = c.test("failures", ">=", _threshold(c.param("max_failures"), n))
    for i in range(n):
        if c.child_can_skip_any:
            c.halt_child(i)    # a SKIPPED child keeps the status it had (tree_node.cpp)
        else:
            c.reset_child_status(i)    # every child is done: SUCCESS or FAILURE, not halted
        c.set(f"done{i}", 0)
    if c.child_can_skip_any:
        c.set("completed", 0)
    c.set("failures", 0)
    return Return(FAILURE if failed else SUCCESS)


def _pall_resume(c: Ctx, i: int, status: str) -> Action:
    if status in (SUCCESS, FAILURE):
        c.set(f"done{i}", 1)
        if c.child_can_skip_any:
            c.add("completed", 1)
        if status == FAILURE:
            c.add("failures", 1)
    elif status == SKIPPED:
        c.add("skipped", 1)
    return _pall_visit(c, i + 1)


PARALLEL_ALL = NodeType(
    "ParallelAll", "control", "src/controls/parallel_all_node.cpp",
    ports=(Port("max_failures", "int", 1),), min_children=1, max_children=None,
    variables=_pall_vars, enter=_pall_enter, resume=_pall_resume, can_skip=all_may_skip,
    check=_pall_check, ticking=lambda n, i: ((f"done{i}", "==", 0),),
    description="ticks every child until all are done; fails if max_failures of them failed",
    pytrees=runtime_control("ParallelAll", ", {p[max_failures]!r}"), since="4.3.2",  # b376a875
    generate=Generate(attrs=lambda rng, n: (("max_failures", str(rng.randint(0, n))),)))
