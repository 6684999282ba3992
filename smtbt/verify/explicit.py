"""The explicit-state engine: reachable states x Büchi automaton of the negated spec.

The classical automata-theoretic check (Vardi and Wolper, LICS 1986): the spec holds iff the
product of the system's runs with a Büchi automaton for its negation (:mod:`.buchi`, GPVW) has
no accepting lasso. The product is explored on the fly by Couvreur's SCC-based algorithm, which
stops at the first strongly connected part that meets every acceptance set; the counterexample is
then a shortest path to that part in the explored product, and a loop made of shortest paths
inside it through every acceptance set.
"""

from __future__ import annotations

import time
from collections import deque
from typing import Callable

from .. import logic as L
from ..explore import State, stepper
from ..system import System
from .buchi import Buchi, automaton
from .result import Lasso, Options, Result, Step, Verdict

ENGINE = "explicit"


class _Limit(Exception):
    """A limit stopped the search: ``kind`` is "states" or "time" (also in the stats)."""

    def __init__(self, message: str, kind: str) -> None:
        super().__init__(message)
        self.kind = kind


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    """Decide ``system |= formula``; a violation comes with a short counterexample lasso."""
    t0 = time.perf_counter()
    deadline = t0 + options.time_limit if options.time_limit else None
    try:
        graph = _reachable(system, options.avoid, options.max_states, deadline,
                           options.progress, _observed(system, formula))
    except _Limit as e:
        return Result(Verdict.UNKNOWN, ENGINE, seconds=time.perf_counter() - t0,
                      method="product", reason=str(e), stats={"limit": e.kind})
    states, succ, first = graph
    aut = automaton(L.Not(formula), frozenset(system.events))
    try:
        found, product_size = _search(system, states, succ, first, aut, options, deadline)
    except _Limit as e:
        return Result(Verdict.UNKNOWN, ENGINE, seconds=time.perf_counter() - t0,
                      method="product", reason=str(e),
                      stats={"states": len(states), "automaton_states": aut.size,
                             "limit": e.kind})
    stats = {"states": len(states), "automaton_states": aut.size,
             "product_states": product_size}
    if found is None:
        return Result(Verdict.HOLDS, ENGINE, seconds=time.perf_counter() - t0, method="product",
                      stats=stats)
    prefix, loop = found
    st = stepper(system, _observed(system, formula))
    run = [states[i] for i in prefix + loop]
    conds = st.settle(run, len(prefix))

    def step(k: int) -> Step:
        pc, _, ctr, ev = run[k]
        return Step(system.events[ev], st.conds(conds[k]), ctr, pc,
                    system.locations[pc].tick_start)

    lasso = Lasso(tuple(step(k) for k in range(len(prefix))),
                  tuple(step(k) for k in range(len(prefix), len(run))))
    return Result(Verdict.VIOLATED, ENGINE, lasso, time.perf_counter() - t0, "product",
                  stats=stats)


def _observed(system: System, formula: L.Formula) -> frozenset[str]:
    """The conditions the formula reads: the others need not be remembered across ticks."""
    conds = set(system.conditions)
    return frozenset(a.name for a in L.atoms(formula) if a.name in conds)


def _reachable(system: System, avoid: frozenset[str], max_states: int, deadline: float | None,
               progress: Callable[[str], None] | None = None,
               observe: frozenset[str] | None = None
               ) -> tuple[list[State], list[list[int]], list[int]]:
    """Reachable states after at least one event, their successors, and the first positions.

    States whose event is in ``avoid`` are left out, so every run of the graph avoids them.
    With ``observe``, volatile conditions outside it are chosen only where they are read
    (:func:`smtbt.explore.stepper`): the graph is then exact for formulas over ``observe``.
    """
    key = ("_graph", avoid, observe)
    cache = system.__dict__.setdefault("_explicit_cache", {})
    if key in cache:
        return cache[key]
    st = stepper(system, observe)
    banned = {i for i, e in enumerate(system.events) if e in avoid}
    ids: dict[State, int] = {}
    states: list[State] = []
    succ: list[list[int]] = []

    def intern(s: State) -> int:
        i = ids.get(s)
        if i is None:
            if len(states) >= max_states:
                raise _Limit(f"more than {max_states} states (--max-states)", "states")
            i = ids[s] = len(states)
            states.append(s)
            succ.append([])
            queue.append(i)
        return i

    queue: deque[int] = deque()
    n = 0

    def tick() -> None:
        # A state may have 2^volatile successors: the clock is read every 4096 of them.
        nonlocal n
        n += 1
        if n & 4095 == 0:
            if deadline is not None and time.perf_counter() > deadline:
                raise _Limit("time limit reached while building the state space", "time")
            if progress is not None:
                progress(f"explicit: {len(states)} reachable states")

    firsts = set()
    for s in st.initial():
        for _, t in st.successors(s):
            tick()
            if t[3] not in banned:
                firsts.add(intern(t))
    first = sorted(firsts)
    while queue:
        i = queue.popleft()
        out = succ[i]
        known = set()
        for _, t in st.successors(states[i]):
            tick()
            if t[3] not in banned:
                j = intern(t)
                if j not in known:
                    known.add(j)
                    out.append(j)
    result = (states, succ, first)
    cache[key] = result
    return result


class _Labels:
    """Which automaton states may read each system state, through the system state's *letter*:
    its event and conditions cut down to the atoms the automaton reads. Few letters occur, so
    ``step(q, j)`` (the successors of automaton state ``q`` that may read system state ``j``) is
    computed once per (q, letter) and then looked up."""

    def __init__(self, system: System, states: list[State], aut: Buchi) -> None:
        events = {e: i for i, e in enumerate(system.events)}
        bit = {c: 1 << i for i, c in enumerate(system.conditions)}
        read = set().union(*aut.pos, *aut.neg) if aut.size else set()
        cmask = sum(bit[a] for a in read if a in bit)
        seen_ev = {events[a] for a in read if a in events}
        ids: dict[tuple[int, int], int] = {}
        self.letter = [ids.setdefault((ev if ev in seen_ev else -1, conds & cmask), len(ids))
                       for _, conds, _, ev in states]
        self.reps = list(ids)                  # letter -> (event or -1, conditions)
        self.nl = len(ids)
        self.tests: list[tuple[int | None, frozenset[int], int, int] | None] = []
        for q in range(aut.size):
            pos_ev = {events.get(a, -2) for a in aut.pos[q] if a not in bit}
            neg_ev = frozenset(events.get(a, -2) for a in aut.neg[q] if a not in bit)
            pos_mask = sum(bit[a] for a in aut.pos[q] if a in bit)
            neg_mask = sum(bit[a] for a in aut.neg[q] if a in bit)
            if len(pos_ev) > 1 or pos_mask & neg_mask or pos_ev & neg_ev:
                self.tests.append(None)          # unsatisfiable label
            else:
                self.tests.append((next(iter(pos_ev)) if pos_ev else None, neg_ev, pos_mask,
                                   neg_mask))
        self.aut = aut
        self.table: dict[int, tuple[int, ...]] = {}

    def reads(self, q: int, letter: int) -> bool:
        test = self.tests[q]
        if test is None:
            return False
        want, neg_ev, pos_mask, neg_mask = test
        ev, conds = self.reps[letter]
        return ((want is None or ev == want) and ev not in neg_ev
                and conds & pos_mask == pos_mask and not conds & neg_mask)

    def step(self, q: int, letter: int) -> tuple[int, ...]:
        """The successors of ``q`` (``q = -1``: the initial states) that read ``letter``."""
        key = q * self.nl + letter
        r = self.table.get(key)
        if r is None:
            targets = self.aut.initial if q < 0 else self.aut.succ[q]
            r = self.table[key] = tuple(sorted(t for t in targets if self.reads(t, letter)))
        return r


def _search(system: System, states: list[State], succ: list[list[int]], first: list[int],
            aut: Buchi, options: Options, deadline: float | None):
    """On-the-fly emptiness check of the product (Couvreur, FM 1999: one DFS that keeps a stack
    of SCC roots with the union of their acceptance sets, and stops as soon as a strongly
    connected part of the product meets every acceptance set).

    Returns ((prefix, loop) as system state indices, or None) and the product states seen.
    The lasso is then made short by breadth-first searches in the explored product.
    """
    labels = _Labels(system, states, aut)
    nq = aut.size
    acc_of = [sum(1 << j for j, acc in enumerate(aut.acceptance) if q in acc)
              for q in range(nq)]
    everything = (1 << len(aut.acceptance)) - 1
    dead = -1
    index: dict[int, int] = {}          # product node -> DFS number, or dead
    adj: dict[int, list[int]] = {}
    roots: list[list[int]] = []         # [DFS number, acceptance mask]
    live: list[int] = []
    limit = options.max_states

    letter = labels.letter
    table = labels.table
    nl = labels.nl
    step = labels.step

    def successors(v: int) -> list[int]:
        i, q = divmod(v, nq)
        out = []
        base = q * nl
        for j in succ[i]:
            rs = table.get(base + letter[j])
            if rs is None:
                rs = step(q, letter[j])
            if rs:
                jn = j * nq
                out.extend([jn + r for r in rs])
        return out

    starts = [i * nq + q for i in first for q in labels.step(-1, letter[i])]
    found: list[int] | None = None
    for v0 in starts:
        if v0 in index:
            continue
        work: list[tuple[int, int]] = []

        def push(v: int) -> None:
            index[v] = len(index)
            if len(index) > limit:
                raise _Limit(f"more than {limit} product states (--max-states)", "states")
            if len(index) % 1024 == 0:
                if deadline is not None and time.perf_counter() > deadline:
                    raise _Limit("time limit reached while exploring the product", "time")
                if options.progress is not None:
                    options.progress(f"explicit: {len(index)} product states")
            adj[v] = successors(v)
            roots.append([index[v], acc_of[v % nq]])
            live.append(v)
            work.append((v, 0))

        push(v0)
        while work and found is None:
            v, k = work[-1]
            out = adj[v]
            if k < len(out):
                work[-1] = (v, k + 1)
                w = out[k]
                if w not in index:
                    push(w)
                elif index[w] != dead:
                    mask = 0
                    while roots[-1][0] > index[w]:
                        mask |= roots.pop()[1]
                    roots[-1][1] |= mask
                    if roots[-1][1] == everything:
                        start = roots[-1][0]
                        found = [u for u in live if index[u] >= start]
                continue
            work.pop()
            if roots[-1][0] == index[v]:
                roots.pop()
                while True:
                    u = live.pop()
                    index[u] = dead
                    if u == v:
                        break
        if found is not None:
            break
    if found is None:
        return None, len(index)
    members = set(found)
    path = _bfs_from(starts, members, adj)            # an initial node ... first member
    entry = path[-1]
    cycle = [entry]
    for acc in aut.acceptance:
        if len(cycle) > 1 and any(v % nq in acc for v in cycle):
            continue
        cycle += _bfs(cycle[-1], lambda w: w % nq in acc, members, adj)[1:]
    cycle += _bfs(cycle[-1], lambda w: w == entry, members, adj)[1:]
    # path[-1] == cycle[0] == cycle[-1] == entry
    prefix = [v // nq for v in path[:-1]]
    loop = [v // nq for v in cycle[:-1]]
    return (prefix, loop), len(index)


def _bfs_from(starts: list[int], goal: set[int], adj: dict[int, list[int]]) -> list[int]:
    """A shortest path (possibly of no edge) from a start node to a goal node."""
    parent: dict[int, int] = {}
    queue: deque[int] = deque()
    for v in starts:
        if v not in parent:
            parent[v] = -1
            queue.append(v)
    while queue:
        v = queue.popleft()
        if v in goal:
            path = [v]
            while parent[path[-1]] != -1:
                path.append(parent[path[-1]])
            return path[::-1]
        for w in adj.get(v, ()):
            if w not in parent:
                parent[w] = v
                queue.append(w)
    raise AssertionError("the accepting component is not reachable")


def _bfs(start: int, goal, members: set[int], adj: dict[int, list[int]]) -> list[int]:
    """Shortest path of at least one edge from ``start`` to a goal node, inside ``members``."""
    parent = {}
    queue = deque()
    for w in adj[start]:
        if w in members and w not in parent:
            parent[w] = start
            queue.append(w)
    while queue:
        v = queue.popleft()
        if goal(v):
            path = [v]
            while path[-1] != start or len(path) == 1:
                path.append(parent[path[-1]])
            return path[::-1]
        for w in adj[v]:
            if w in members and w not in parent:
                parent[w] = v
                queue.append(w)
    raise AssertionError("no path inside a strongly connected component")
