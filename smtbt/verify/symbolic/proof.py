"""What every proof method of the symbolic engine returns, and its shared time rule.

The symbolic engine may say HOLDS only when one of the complete methods proves it:
:mod:`.kinduction` (invariants ``G p``), :mod:`.scc_induction` and :mod:`.kliveness` (any
spec, on the product with the Büchi automaton of its negation). Each returns a :class:`Proof`;
none returns a counterexample: the lasso BMC (:mod:`.bmc`) finds those, shortest first. All
honour ``avoid`` (runs never emit those events): then HOLDS means "no run that avoids them
violates the spec".
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import z3


class Late(Exception):
    """The caller's deadline passed in Python code between two solver calls (the automaton's
    tableau): the engine answers unknown, saying where."""


def deadline_check(deadline: float | None, where: str) -> Callable[[], None] | None:
    """A ``check`` for a long Python loop (:func:`smtbt.ltl.buchi.translate`): raises
    :class:`Late` ("time limit reached while ``where``") once ``deadline`` has passed."""
    if deadline is None:
        return None

    def check() -> None:
        if time.perf_counter() > deadline:
            raise Late(f"time limit reached while {where}")
    return check


@dataclass(frozen=True)
class Proof:
    """The outcome of a proof attempt: ``proved`` None means undecided within the limits."""

    proved: bool | None
    method: str
    depth: int                 # k of k-induction, K of k-liveness
    reason: str = ""


def within(solver: z3.Solver, timeout: float | None, deadline: float | None) -> None:
    """Let the solver's next query run at most ``timeout`` seconds and not past ``deadline``:
    one query deep in an unrolling can take seconds, and the caller's time limit is a promise
    (a loaded machine or a long-lived process made a 1 s check take 2.2 s)."""
    limits = [t for t in (timeout, None if deadline is None else
                          deadline - time.perf_counter()) if t is not None]
    if limits:
        solver.set(timeout=max(1, int(min(limits) * 1000)))
