"""The events of a mission leaf in the BT.CPP compiler: what a condition or an action may
return when ticked, under which guard, with which updates (``docs/semantics.md``).

A leaf's model is its action's (or an ``[instances]`` table's, chosen by XML name or by
ports); a leaf with ``when`` tables (:mod:`.port_values`) has the events of each case's
model, each under the case's tests on the blackboard variables its ports read.
"""

from __future__ import annotations

from ..mission import UNKNOWN, Action, Lit
from ..nodes.base import FAILURE, RUNNING, SUCCESS
from ..system import CONDITION, HOLE, Guard
from .inst import Inst
from .paths import Value

# (event, status, condition guard, sets, progress value after, was idle, tests, outputs)
Outcome = tuple[str, str, Guard, tuple[Lit, ...], Value | None, bool | None, tuple, object]


def leaf_outcomes(inst: Inst, parent: Inst | None, board: dict[str, int]) -> list[Outcome]:
    """The events of leaf ``inst`` (``parent``: its parent instance; ``board``: blackboard
    variable -> state variable index): (event, status, condition guard, sets, progress value
    after, was idle, tests on the start state, the outputs the event writes: None for the
    node's own, else (step, free steps) of its case's model)."""
    if inst.kind == HOLE:
        return [(UNKNOWN, RUNNING, Guard(), (), None, False, (), None)]
    if inst.kind == CONDITION:
        name = inst.tree.name
        out: list[Outcome] = []
        for case in inst.params.get("by_value") or [None]:
            model = inst.params.get("model") if case is None else case.model
            tests = () if case is None else tuple((board[v], op, k) for v, op, k in case.tests)
            lit = ((name, True),) if model is None else model.holds
            out.append((name + "_s", SUCCESS, Guard(lit), (), None, True, tests, None))
            if lit:
                out.append((name + "_f", FAILURE, Guard(lit, holds=False), (), None, True,
                            tests, None))
        return out
    out = []
    for case, output in inst.params.get("by_value") or [(None, None)]:
        a = inst.action if case is None else case.model
        more = () if case is None else tuple((board[v], op, k) for v, op, k in case.tests)
        for row in action_outcomes(inst, parent, a):
            out.append(row[:6] + (row[6] + more, output))
    return out


def action_outcomes(inst: Inst, parent: Inst | None, a: Action) -> list[tuple]:
    """The events of action instance ``inst`` under model ``a``: failure where a required
    literal is false, RUNNING below its bound, success, and failure anyway with ``may_fail``;
    split by its status before the tick where the parent reads it."""
    var, n = inst.vars["progress"], inst.bound
    done_s = ("=", n + 1) if inst.keeps_status else ("=", 0)
    done_f = ("=", n + 2) if inst.keeps_status else ("=", 0)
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
