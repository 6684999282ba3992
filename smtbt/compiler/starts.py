"""The start values of a compiled system's variables: the node variables' initial values, and
for each blackboard variable its ``init`` or, where the mission gives none, every value of its
domain. ``System.initial`` lists concrete states, so free variables multiply them: past
:data:`MAX_STARTS` they are not listed (:class:`~smtbt.system.Unlisted`, whose reader gets
:func:`too_many`'s message) and only the symbolic engine, which reads the initial states as a
predicate (``System.start``), checks the system.
"""

from __future__ import annotations

import itertools

from ..mission import Mission
from ..system import StateVar

MAX_STARTS = 100_000      # start valuations of the blackboard (the product of free domains)


def free_variables(mission: Mission, board: dict[str, int]) -> list[tuple[int, int]]:
    """(variable, size) of each blackboard variable without an ``init``."""
    return [(board[d.name], d.size) for d in mission.blackboard or () if d.init is None]


def start_count(mission: Mission, board: dict[str, int]) -> int:
    """How many start valuations the free blackboard variables make."""
    count = 1
    for _, size in free_variables(mission, board):
        count *= size
    return count


def too_many(mission: Mission, board: dict[str, int]) -> str:
    """Why the start valuations are not listed: the message an engine that lists them gives."""
    names = ", ".join(d.name for d in mission.blackboard or () if d.init is None)
    return (f"the blackboard variables without an init ({names}) have "
            f"{start_count(mission, board)} start valuations, more than {MAX_STARTS}: give "
            f"some an 'init', or check with --engine symbolic (or auto), which does not list "
            f"them")


def initial_states(mission: Mission, variables: list[StateVar],
                   board: dict[str, int]) -> list[tuple[int, ...]] | None:
    """Every start valuation of ``variables`` (``board``: blackboard variable -> index), or
    None where there are more than :data:`MAX_STARTS`."""
    base = [v.init for v in variables]
    free = free_variables(mission, board)
    if start_count(mission, board) > MAX_STARTS:
        return None
    out = []
    for values in itertools.product(*(range(size) for _, size in free)):
        vals = list(base)
        for (i, _), v in zip(free, values):
            vals[i] = v
        out.append(tuple(vals))
    return out
