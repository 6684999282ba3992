"""A repair must keep doing what the spec speaks of: no repair by switching the tree off.

A safety spec ("move only with the battery checked") also holds on a tree that never moves:
replacing the first leaf by one that always fails is one edit, and it "repairs" every such
spec. A user asking to repair a tree does not mean that. So a candidate that satisfies the
spec is a repair only if it can still *tick* every node the spec names that the given tree can
tick (some event ``X_s``, ``X_f`` or ``X_r`` reachable). Halts are not ticks: "never halt
MoveBase" keeps MoveBase ticked, not halted. ``--allow-vacuous`` turns this off.

Reachable events come from a breadth-first walk of the system's states through
:func:`smtbt.explore.stepper`, the one meaning of a transition.
"""

from __future__ import annotations

from collections import deque

from .. import logic as L
from ..explore import stepper
from ..system import System

MAX_STATES = 200_000


TICKS = ("_s", "_f", "_r")


def spec_nodes(formula: L.Formula, events: tuple[str, ...]) -> frozenset[str]:
    """The nodes whose events ``formula`` names."""
    out, stack = set(), [formula]
    while stack:
        f = stack.pop()
        if isinstance(f, L.Atom) and f.name in events:
            out.add(f.name.rsplit("_", 1)[0])
        for k in ("arg", "left", "right"):
            x = getattr(f, k, None)
            if x is not None:
                stack.append(x)
    return frozenset(out)


def ticked_nodes(system: System, wanted: frozenset[str],
                 max_states: int = MAX_STATES) -> tuple[frozenset[str], bool]:
    """Which of the nodes ``wanted`` some reachable transition ticks; and whether the walk
    finished (it stops once all are seen, or at ``max_states``: the answer is then a lower
    bound and the second value is False)."""
    if not wanted:
        return frozenset(), True
    ticks = {n + s: n for n in wanted for s in TICKS}
    st = stepper(system)
    seen_states = set()
    queue: deque = deque()
    for s in st.initial():
        if s not in seen_states:
            seen_states.add(s)
            queue.append(s)
    found: set[str] = set()
    while queue:
        s = queue.popleft()
        for t, nxt in st.successors(s):
            name = ticks.get(t.event)
            if name is not None:
                found.add(name)
                if found == wanted:
                    return frozenset(found), True
            if nxt not in seen_states:
                if len(seen_states) >= max_states:
                    return frozenset(found), False
                seen_states.add(nxt)
                queue.append(nxt)
    return frozenset(found), True
