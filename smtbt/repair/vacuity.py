"""A repair must keep doing what the spec speaks of: no repair by switching the tree off.

A safety spec ("move only with the battery checked") also holds on a tree that never moves:
replacing the first leaf by one that always fails is one edit, and it "repairs" every such
spec. A user asking to repair a tree does not mean that. So a candidate that satisfies the
spec is a repair only if it can still *tick* every node the spec names that the given tree can
tick (some event ``X_s``, ``X_f`` or ``X_r`` reachable). Halts are not ticks: "never halt
MoveBase" keeps MoveBase ticked, not halted. ``--allow-vacuous`` turns this off.

Whether a node can be ticked is asked of the engine, as the spec ``G !(X_s | X_f | X_r)``:
it holds exactly when no reachable transition ticks ``X``.
"""

from __future__ import annotations

from .. import logic as L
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
                 engine: str = "explicit") -> tuple[frozenset[str], bool]:
    """Which of the nodes ``wanted`` some run ticks; and whether every answer was decided
    (an engine that says unknown counts the node as ticked: the answer is then an upper
    bound and the second value is False)."""
    from ..verify import Options, Verdict, check
    found: set[str] = set()
    decided = True
    for name in sorted(wanted):
        ticks = [L.Atom(name + s) for s in TICKS if name + s in system.events]
        if not ticks:
            continue
        any_tick = ticks[0]
        for a in ticks[1:]:
            any_tick = L.Or(any_tick, a)
        r = check(system, L.Globally(L.Not(any_tick)), engine, Options(max_states=MAX_STATES))
        if r.verdict is not Verdict.HOLDS:
            found.add(name)
            decided = decided and r.verdict is Verdict.VIOLATED
    return frozenset(found), decided
