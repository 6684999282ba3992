"""Transition-based generalised Büchi automata (TGBA) for the explicit engine's product.

A state-labelled automaton (:mod:`.buchi`) keeps one state per (literals, acceptance) pair, so
a ``G F a`` obligation costs two states (reading ``a`` now or not) and the product carries a
copy of the system state for each. A TGBA puts the literals and the acceptance marks on the
edges, as Spot's automata do (Couvreur, "On-the-fly verification of linear temporal logic",
FM 1999; Giannakopoulou and Lerda, FORTE 2002): here a state is a *set of successors* of the
state-labelled automaton (the initial set, or ``succ[q]``), and each member ``r`` of that set
is an edge reading ``r``'s literals, carrying ``r``'s acceptance sets, to the state
``succ[r]``. A run ``r0 r1 ...`` of the state-labelled automaton is the run of edges
``r0 r1 ...`` here, so the language is the same; states whose successor sets are equal are one
state, and states with the same edges up to the classes of their targets are merged
(bisimulation by signature refinement).

:func:`automaton` is what the explicit engine uses: rewriting, GPVW, reduction
(:func:`state_automaton`), then this conversion; cached by the spec. Each step may be long on a
spec whose tableau is exponential: ``check`` (the caller's time limit) is called in their loops
and stops them by raising; a stopped construction leaves nothing in the caches.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .. import logic as L
from .buchi import Buchi, translate
from .reduce import normalize, reduce
from .rewrite import simplify

Edge = tuple[int, frozenset[str], frozenset[str], int]     # target, pos, neg, marks (bit mask)


@dataclass(frozen=True, slots=True)
class Tgba:
    size: int
    initial: int
    edges: tuple[tuple[Edge, ...], ...]    # per state
    sets: int                              # acceptance sets: a run meets each infinitely often

    def num_edges(self) -> int:
        return sum(len(e) for e in self.edges)


Check = Callable[[], None]
CHECK_EVERY = 256            # states between two calls of ``check``
CACHE_SIZE = 4096
_STATE_AUTOMATA: dict[tuple, Buchi] = {}
_AUTOMATA: dict[tuple, "Tgba"] = {}


def _cached(cache: dict, key: tuple, make: Callable[[], object]):
    got = cache.get(key)
    if got is None:
        got = make()
        if len(cache) >= CACHE_SIZE:
            cache.clear()
        cache[key] = got
    return got


def state_automaton(formula: L.Formula, exclusive: frozenset[str] = frozenset(),
                    check: Check | None = None) -> Buchi:
    """A small state-labelled automaton for ``formula``: rewritten (:mod:`.rewrite`),
    translated (:mod:`.buchi`), reduced (:mod:`.reduce`). Same language as
    :func:`~smtbt.ltl.buchi.translate` on words that respect ``exclusive``.

    Cached by the spec: ``exclusive`` is cut down to the formula's atoms (the others play no
    part), so the candidates of one synthesis, whose systems have different events, share one
    automaton per spec.
    """
    names = frozenset(a.name for a in L.atoms(formula))
    exclusive = exclusive & names
    return _cached(_STATE_AUTOMATA, (formula, exclusive), lambda: reduce(
        normalize(translate(simplify(formula), exclusive, check), exclusive), check))


def automaton(formula: L.Formula, exclusive: frozenset[str] = frozenset(),
              check: Check | None = None) -> Tgba:
    """A small TGBA for ``formula`` (exact on words that respect ``exclusive``)."""
    names = frozenset(a.name for a in L.atoms(formula))
    exclusive = exclusive & names
    return _cached(_AUTOMATA, (formula, exclusive),
                   lambda: from_buchi(state_automaton(formula, exclusive, check), check))


def from_buchi(aut: Buchi, check: Check | None = None) -> Tgba:
    """The TGBA whose states are the successor sets of ``aut`` (see the module doc)."""
    marks = [sum(1 << j for j, acc in enumerate(aut.acceptance) if q in acc)
             for q in range(aut.size)]
    ids: dict[frozenset[int], int] = {}
    order: list[frozenset[int]] = []

    def state(xs: frozenset[int]) -> int:
        i = ids.get(xs)
        if i is None:
            i = ids[xs] = len(order)
            order.append(xs)
        return i

    initial = state(aut.initial)
    edges: list[tuple[Edge, ...]] = []
    k = 0
    while k < len(order):
        if check is not None and k % CHECK_EVERY == 0:
            check()
        edges.append(tuple(sorted(
            ((state(aut.succ[r]), aut.pos[r], aut.neg[r], marks[r]) for r in order[k]),
            key=_edge_key)))
        k += 1
    return _merge(Tgba(len(order), initial, tuple(edges), len(aut.acceptance)), check)


def _edge_key(e: Edge) -> tuple:
    return (e[0], sorted(e[1]), sorted(e[2]), e[3])


def _merge(t: Tgba, check: Check | None = None) -> Tgba:
    """Merge bisimilar states: same edges (label, marks, class of the target)."""
    cls = [0] * t.size
    n_classes = 1
    while True:
        if check is not None:           # one refinement round: linear in the edges
            check()
        sig: dict[tuple, int] = {}
        new = [sig.setdefault((cls[q], frozenset((cls[e[0]], e[1], e[2], e[3])
                                                 for e in t.edges[q])), len(sig))
               for q in range(t.size)]
        if len(sig) == n_classes:
            break
        cls, n_classes = new, len(sig)
    if n_classes == t.size:
        return t
    rep: dict[int, int] = {}
    for q in range(t.size):
        rep.setdefault(cls[q], q)
    edges = tuple(tuple(sorted({(cls[e[0]], e[1], e[2], e[3]) for e in t.edges[rep[c]]},
                               key=_edge_key))
                  for c in range(n_classes))
    return Tgba(n_classes, cls[t.initial], edges, t.sets)
