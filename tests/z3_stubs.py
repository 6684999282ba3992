"""A Z3 solver that gives up on every query, for tests of what an engine does with
``unknown`` (shared by the symbolic and incremental engines' tests)."""

from __future__ import annotations

import z3


class GivingUp:
    """Wraps a real solver; ``check`` answers ``unknown`` (reason: timeout)."""

    def __init__(self, solver):
        self.solver = solver

    def __getattr__(self, name):
        return getattr(self.solver, name)

    def check(self, *args):
        return z3.unknown

    def reason_unknown(self):
        return "timeout"


def giving_up_solver_for():
    """A drop-in for ``z3.SolverFor`` whose solvers give up."""
    real = z3.SolverFor
    return lambda *a, **k: GivingUp(real(*a, **k))
