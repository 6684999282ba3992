"""Smaller generalised Büchi automata with the same language: pruning and direct simulation.

Works on the state-labelled automata of :mod:`.buchi` (a run reads position ``i`` in state
``q_i``; the state's literals must hold there). After :func:`normalize` (which is exact only on
words that respect the exclusive atoms, the events), three language-preserving steps:

1. **Pruning.** States that are unreachable, or from which no *fair* SCC (a nontrivial SCC that
   meets every acceptance set) is reachable, are dropped: no accepting run visits them.
2. **Direct simulation** (Dill, Hu and Wong-Toi, CAV 1991; used for LTL automata by Etessami
   and Holzmann, CONCUR 2000, and Somenzi and Bloem, CAV 2000). ``r`` simulates ``q`` when
   ``r``'s literals are a subset of ``q``'s (it reads at least the letters ``q`` reads), ``r``
   is in every acceptance set that ``q`` is in, and every successor of ``q`` is simulated by a
   successor of ``r``: the greatest such relation, by refinement from the label condition.
   Then every accepting run through ``q`` has an accepting run through ``r`` on the same word.
3. **Quotient and little brothers.** States that simulate each other are merged; a state's
   successor (or an initial state) that is strictly simulated by another successor (initial
   state) is dropped, since the run can take the bigger brother instead.

Soundness: ``tests/reference/test_automata.py`` checks reduced against unreduced automata with Spot's
``are_equivalent`` and with the lasso evaluator, on random formulas.
"""

from __future__ import annotations

from typing import Callable

from .buchi import Buchi
from .sccs import sccs

MAX_SIMULATION = 400      # states: simulation costs O(n^2) pairs; bigger automata are pruned only


def reduce(aut: Buchi, check: Callable[[], None] | None = None) -> Buchi:
    """An automaton with the same language and at most as many states (see the module doc).
    ``check`` (a caller's time limit) is called between the steps (each linear in the
    automaton, or quadratic in at most :data:`MAX_SIMULATION` states) and stops by raising."""
    aut = prune(aut)
    if 1 < aut.size <= MAX_SIMULATION:
        if check is not None:
            check()
        aut = prune(_by_simulation(aut))
    if check is not None:
        check()
    return aut


def normalize(aut: Buchi, exclusive: frozenset[str]) -> Buchi:
    """Drop the literals ``!e`` of a state that also requires another exclusive atom: they
    hold anyway on words where at most one exclusive atom holds at a time. (Equal labels let
    the simulation merge more.)"""
    neg = tuple(n - exclusive if p & exclusive else n for p, n in zip(aut.pos, aut.neg))
    return Buchi(aut.size, aut.initial, aut.succ, aut.pos, neg, aut.acceptance)


def prune(aut: Buchi) -> Buchi:
    """Keep the states reachable from an initial state that can reach a fair SCC."""
    n = aut.size
    reach = _closure(sorted(aut.initial), aut.succ)
    fair: set[int] = set()
    for comp in map(set, sccs(range(n), lambda q: sorted(aut.succ[q]))):
        if len(comp) == 1:
            (q,) = comp
            if q not in aut.succ[q]:
                continue
        if all(any(q in acc for q in comp) for acc in aut.acceptance):
            fair |= comp
    pred: list[list[int]] = [[] for _ in range(n)]
    for q in range(n):
        for r in aut.succ[q]:
            pred[r].append(q)
    useful = _closure(sorted(fair), pred)
    return _restrict(aut, [q for q in range(n) if q in reach and q in useful])


def _closure(starts: list[int], succ) -> set[int]:
    seen = set(starts)
    stack = list(starts)
    while stack:
        q = stack.pop()
        for r in succ[q]:
            if r not in seen:
                seen.add(r)
                stack.append(r)
    return seen


def _restrict(aut: Buchi, keep: list[int]) -> Buchi:
    """The automaton on the states ``keep`` (renumbered in that order)."""
    new = {q: i for i, q in enumerate(keep)}
    return Buchi(len(keep), frozenset(new[q] for q in aut.initial if q in new),
                 tuple(frozenset(new[r] for r in aut.succ[q] if r in new) for q in keep),
                 tuple(aut.pos[q] for q in keep), tuple(aut.neg[q] for q in keep),
                 tuple(frozenset(new[q] for q in acc if q in new) for acc in aut.acceptance))


def simulation(aut: Buchi) -> list[set[int]]:
    """``sim[q]``: the states that directly simulate ``q`` (``q`` itself included)."""
    n = aut.size
    acc = [frozenset(j for j, a in enumerate(aut.acceptance) if q in a) for q in range(n)]
    sim = [{r for r in range(n)
            if aut.pos[r] <= aut.pos[q] and aut.neg[r] <= aut.neg[q] and acc[q] <= acc[r]}
           for q in range(n)]
    succ = aut.succ
    changed = True
    while changed:
        changed = False
        for q in range(n):
            bad = [r for r in sim[q] if r != q
                   and not all(not sim[q2].isdisjoint(succ[r]) for q2 in succ[q])]
            if bad:
                sim[q].difference_update(bad)
                changed = True
    return sim


def _by_simulation(aut: Buchi) -> Buchi:
    n = aut.size
    sim = simulation(aut)
    # Classes of mutual simulation; the representative is the least state of its class.
    rep = list(range(n))
    for q in range(n):
        for r in sim[q]:
            if r < rep[q] and q in sim[r]:
                rep[q] = r

    def strictly_below(q: int, r: int) -> bool:        # r simulates q, not the other way
        return r in sim[q] and q not in sim[r]

    def maximal(states: set[int]) -> frozenset[int]:
        reps = {rep[q] for q in states}
        return frozenset(q for q in reps if not any(strictly_below(q, r) for r in reps))

    keep = sorted(set(rep))
    succ: list[frozenset[int]] = [frozenset()] * n
    for q in keep:
        # a class's successors: those of all its members (each simulates the others)
        members = [p for p in range(n) if rep[p] == q]
        succ[q] = maximal(set().union(*(aut.succ[p] for p in members)))
    merged = Buchi(n, maximal(set(aut.initial)), tuple(succ), aut.pos, aut.neg,
                   aut.acceptance)
    return _restrict(merged, keep)
