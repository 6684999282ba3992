"""The explicit-state engine: reachable states x automaton of the negated spec.

The classical automata-theoretic check (Vardi and Wolper, LICS 1986): the spec holds iff the
product of the system's runs with an automaton for its negation has no accepting lasso. The
automaton (:func:`smtbt.ltl.tgba.automaton`, cached by spec) is GPVW's tableau of the
rewritten formula (:mod:`smtbt.ltl.rewrite`), reduced by direct simulation
(:mod:`smtbt.ltl.reduce`) and read as a transition-based generalised Büchi automaton
(:mod:`smtbt.ltl.tgba`). The product is explored on the
fly by Couvreur's SCC-based algorithm, which stops at the first strongly connected part that
meets every acceptance set. The counterexample is then recomputed over the whole product
reachable from the start (:mod:`.shortest`: the bad event as early as possible, then a short
loop), within a budget; past it, a shortest path to the part found in the explored product and
a loop made of shortest paths inside it through every acceptance set
(:func:`.product_paths.lasso_in`).
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass
from typing import Callable

from ... import logic as L
from ...explore import State, Stepper, stepper
from ...spec import with_data_atoms
from ...ltl.tgba import Tgba, automaton
from ...system import System
from ..result import Lasso, Options, Result, Step, Verdict
from .labels import Labels
from .product_paths import Adjacency, lasso_in
from .shortest import short_lasso

ENGINE = "explicit"
# Once a violation is found, recompute a short lasso (:mod:`.shortest`) over the product
# reachable from the start, if it has at most this many nodes and time remains; else (or with
# SHORT_LASSO off) the lasso is made of shortest paths into the component Couvreur's DFS found.
SHORT_LASSO = True
SHORT_LASSO_MAX_NODES = 2_000_000


class LimitReached(Exception):
    """A limit stopped the search: ``kind`` is "states", "transitions" or "time" (also in the
    stats)."""

    def __init__(self, message: str, kind: str) -> None:
        super().__init__(message)
        self.kind = kind


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    """Decide ``system |= formula``; a violation comes with a short counterexample lasso."""
    t0 = time.perf_counter()
    deadline = t0 + options.time_limit if options.time_limit else None
    try:
        lg = labelled_graph(system, formula, options.avoid, options.max_states, deadline,
                            options.progress, options.max_transitions)
    except LimitReached as e:
        return Result(Verdict.UNKNOWN, ENGINE, seconds=time.perf_counter() - t0,
                      method="product", reason=str(e), stats={"limit": e.kind})
    states, aut = lg.states, lg.aut
    try:
        found, product_size = _search(lg, options, deadline)
    except LimitReached as e:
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
    run = [states[i] for i in prefix + loop]
    st, events = lg.stepper, lg.events
    conds = st.settle(run, len(prefix))

    def step(k: int) -> Step:
        pc, _, ctr, ev = run[k]
        return Step(events[ev], st.conds(conds[k]), ctr, pc,
                    system.locations[pc].tick_start)

    lasso = Lasso(tuple(step(k) for k in range(len(prefix))),
                  tuple(step(k) for k in range(len(prefix), len(run))))
    return Result(Verdict.VIOLATED, ENGINE, lasso, time.perf_counter() - t0, "product",
                  stats=stats)


def event_names(st) -> dict[int, str]:
    """Event index -> name, from a stepper's transitions (every state's event is one); asking
    ``system.events`` costs a walk over the whole mission on every access."""
    return {f.event: f.tr.event for row in st.table for f in row}


def negated_automaton(system: System, formula: L.Formula,
                      deadline: float | None = None) -> Tgba:
    """The TGBA of ``!formula`` the product is made with (cached by spec); past ``deadline``
    (``time.perf_counter()``) the construction stops with :class:`LimitReached`."""
    spec_events = frozenset(a.name for a in L.atoms(formula)) - frozenset(system.conditions)
    return automaton(L.Not(formula), spec_events, _deadline_check(deadline))


def _deadline_check(deadline: float | None) -> Callable[[], None] | None:
    """What the automaton's construction calls in its loops: stop past ``deadline``."""
    if deadline is None:
        return None

    def check() -> None:
        if time.perf_counter() > deadline:
            raise LimitReached("time limit reached while translating the spec into an "
                               "automaton", "time")
    return check


def universal_states(aut: Tgba) -> frozenset[int]:
    """Automaton states with a self-loop that reads every letter and carries every acceptance
    mark: from one, every word is accepted (a sufficient test, read off the edges)."""
    everything = (1 << aut.sets) - 1
    return frozenset(q for q in range(aut.size) for t, pos, neg, m in aut.edges[q]
                     if t == q and not pos and not neg and m == everything)


@dataclass(frozen=True)
class LabelledGraph:
    """The system side of the product for one spec: the reachable graph (see
    :func:`_reachable`), the TGBA of the negated spec, the letters of the states, and the
    stepper and event names that turn a run back into steps."""

    states: list[State]
    succ: list[list[int]]
    first: list[int]
    aut: Tgba
    labels: Labels
    stepper: Stepper
    events: dict[int, str]


def labelled_graph(system: System, formula: L.Formula, avoid: frozenset[str],
                   max_states: int, deadline: float | None = None,
                   progress: Callable[[str], None] | None = None,
                   max_transitions: int | None = None) -> LabelledGraph:
    """:class:`LabelledGraph` of ``system`` for ``formula``, cached on the system (the search
    checks one system against one spec several times: bad prefixes, avoid, determined);
    raises :class:`LimitReached` when a limit stops the graph. The spec's data atoms become
    conditions of the system (:func:`smtbt.spec.with_data_atoms`)."""
    system = with_data_atoms(system, formula)
    observe = _observed(system, formula)
    key = ("_labelled", formula, avoid, observe)
    cache = system.memo.table("explicit")
    hit = cache.get(key)
    if hit is not None:
        return hit
    states, succ, first = _reachable(system, avoid, max_states, deadline, progress, observe,
                                     max_transitions)
    st = stepper(system, observe)
    events = event_names(st)
    if progress is not None:      # GPVW may take long (exponential in the spec): say so
        progress(f"explicit: {len(states)} reachable states; translating the spec into an "
                 f"automaton")
    aut = negated_automaton(system, formula, deadline)
    out = LabelledGraph(states, succ, first, aut, Labels(events, system.conditions, states, aut),
                        st, events)
    cache[key] = out
    return out


def _observed(system: System, formula: L.Formula) -> frozenset[str]:
    """The conditions the formula reads: the others need not be remembered across ticks."""
    conds = set(system.conditions)
    return frozenset(a.name for a in L.atoms(formula) if a.name in conds)


def _reachable(system: System, avoid: frozenset[str], max_states: int, deadline: float | None,
               progress: Callable[[str], None] | None = None,
               observe: frozenset[str] | None = None, max_transitions: int | None = None
               ) -> tuple[list[State], list[list[int]], list[int]]:
    """Reachable states after at least one event, their successors, and the first positions.

    States whose event is in ``avoid`` are left out, so every run of the graph avoids them.
    With ``observe``, volatile conditions outside it are chosen only where they are read
    (:func:`smtbt.explore.stepper`): the graph is then exact for formulas over ``observe``.
    """
    key = ("_graph", avoid, observe)
    cache = system.memo.table("explicit")
    if key in cache:
        return cache[key]
    st = stepper(system, observe)
    banned = {i for i, e in enumerate(system.events) if e in avoid} if avoid else set()
    ids: dict[State, int] = {}
    states: list[State] = []
    succ: list[list[int]] = []

    def intern(s: State) -> int:
        i = ids.get(s)
        if i is None:
            if len(states) >= max_states:
                raise LimitReached(f"more than {max_states} states (--max-states)", "states")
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
            if max_transitions is not None and n > max_transitions:
                raise LimitReached(f"more than {max_transitions} transitions", "transitions")
            if deadline is not None and time.perf_counter() > deadline:
                raise LimitReached("time limit reached while building the state space", "time")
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


_ARRAY_INDEX = 1 << 22                  # product index ranges up to this use a flat list


class _Unseen(dict):
    """A dict of DFS numbers that answers -2 (not seen) for a missing node."""

    def __missing__(self, key: int) -> int:
        return -2


def _search(lg: LabelledGraph, options: Options, deadline: float | None):
    """On-the-fly emptiness check of the product (Couvreur, FM 1999: one DFS that keeps a stack
    of SCC roots with the union of the acceptance marks inside each, and stops as soon as a
    strongly connected part of the product meets every acceptance set; marks are on the
    automaton's edges, so each root also keeps the marks of the edge that entered it).

    A product node ``j * nq + Y`` is "system state ``j`` read, automaton in state ``Y``".
    Returns ((prefix, loop) as system state indices, or None) and the product states seen.
    The lasso is then made short by :func:`.shortest.short_lasso` (within the budget) or by
    breadth-first searches in the explored product.
    """
    successors = _product_successors(lg)
    starts = _product_starts(lg)
    found, num, index = _accepting_part(lg, starts, successors, options, deadline)
    limit = options.max_states
    if num > limit:
        raise LimitReached(f"more than {limit} product states (--max-states)", "states")
    if found is None:
        return None, num
    return _counterexample(lg, found, starts, successors, index, options, deadline), num


def _product_successors(lg: LabelledGraph) -> Callable[[int], list[int]]:
    """The coded product edges ``w << sh | marks`` out of a product node (``sh``: the
    automaton's number of acceptance sets)."""
    nq, sh = lg.aut.size, lg.aut.sets
    letter, table, nl, step = lg.labels.letter, lg.labels.table, lg.labels.nl, lg.labels.step
    # a system state's successors, coded (j * nq) << sh, with their letters
    out_letters = [[((j * nq) << sh, letter[j]) for j in out] for out in lg.succ]

    def successors(v: int) -> list[int]:
        """Coded product edges ``w << sh | marks``."""
        i, q = divmod(v, nq)
        out: list[int] = []
        base = q * nl
        for jn, lt in out_letters[i]:
            es = table.get(base + lt)
            if es is None:
                es = step(q, lt)
            for e in es:
                out.append(jn + e)
        return out

    return successors


def _product_starts(lg: LabelledGraph) -> list[int]:
    """The coded product edges from the automaton's initial state into the first positions."""
    nq, sh, labels = lg.aut.size, lg.aut.sets, lg.labels
    return [(i * nq << sh) + e for i in lg.first
            for e in labels.step(lg.aut.initial, labels.letter[i])]


def _accepting_part(lg: LabelledGraph, starts: list[int], successors: Callable[[int], list[int]],
                    options: Options, deadline: float | None
                    ) -> tuple[list[int] | None, int, list[int] | _Unseen]:
    """Couvreur's DFS from ``starts``: the product nodes of the first strongly connected part
    found that meets every acceptance set (None: no such part), the product nodes numbered,
    and the DFS numbers (-1 once dead, -2 not seen) of every product node."""
    sh = lg.aut.sets
    low = (1 << sh) - 1                 # the marks in a coded edge; all of them: accepting
    everything = low
    # product node -> DFS number, -1 once dead, -2 not seen: a flat list while the product's
    # index range is small (faster), else a dict
    size = len(lg.states) * lg.aut.size
    index: list[int] | _Unseen = [-2] * size if size <= _ARRAY_INDEX else _Unseen()
    roots: list[int] = []               # DFS numbers of the SCC roots on the stack
    root_acc: list[int] = []            # the marks met inside each root's part
    arc_acc: list[int] = []             # the marks of the edge that entered each root
    live: list[int] = []
    limit = options.max_states
    found: list[int] | None = None
    num = 0
    for c0 in starts:
        v0 = c0 >> sh
        if index[v0] != -2:
            continue
        index[v0] = num
        roots.append(num)
        root_acc.append(0)
        arc_acc.append(0)
        live.append(v0)
        num += 1
        stack = [(v0, iter(successors(v0)))]
        while stack:
            v, it = stack[-1]
            for c in it:
                w = c >> sh
                iw = index[w]
                if iw == -2:                         # a new node: descend
                    index[w] = num
                    roots.append(num)
                    root_acc.append(0)
                    arc_acc.append(c & low)
                    live.append(w)
                    num += 1
                    if num & 1023 == 0:
                        _within_limits(num, limit, deadline, options.progress)
                    stack.append((w, iter(successors(w))))
                    break
                if iw >= 0:                          # live: merge the roots above it
                    mask = c & low
                    while roots[-1] > iw:
                        roots.pop()
                        mask |= root_acc.pop() | arc_acc.pop()
                    mask |= root_acc[-1]
                    root_acc[-1] = mask
                    if mask == everything:
                        start = roots[-1]
                        found = [u for u in live if index[u] >= start]
                        break
            else:
                stack.pop()
                if roots[-1] == index[v]:            # v's SCC is complete and not accepting
                    roots.pop()
                    root_acc.pop()
                    arc_acc.pop()
                    while True:
                        u = live.pop()
                        index[u] = -1
                        if u == v:
                            break
                continue
            if found is not None:
                break
        if found is not None:
            break
    return found, num, index


def _within_limits(num: int, limit: int, deadline: float | None,
                   progress: Callable[[str], None] | None) -> None:
    """Raise :class:`LimitReached` past the product state limit or the deadline; report."""
    if num > limit:
        raise LimitReached(f"more than {limit} product states (--max-states)", "states")
    if deadline is not None and time.perf_counter() > deadline:
        raise LimitReached("time limit reached while exploring the product", "time")
    if progress is not None:
        progress(f"explicit: {num} product states")


def _counterexample(lg: LabelledGraph, found: list[int], starts: list[int],
                    successors: Callable[[int], list[int]], index: list[int] | _Unseen,
                    options: Options, deadline: float | None) -> tuple[list[int], list[int]]:
    """(prefix, loop) as system state indices: a short lasso over the product reachable from
    the start (:func:`.shortest.short_lasso`, within its budget), else shortest paths into the
    part ``found`` and through every acceptance set inside it."""
    nq, sh, limit = lg.aut.size, lg.aut.sets, options.max_states
    low = (1 << sh) - 1
    path_cycle = None
    if SHORT_LASSO and options.short_counterexample:
        term = universal_states(lg.aut)
        path_cycle = short_lasso([c >> sh for c in starts], successors, sh,
                                 early=lambda v: v % nq in term,
                                 skip=lambda v: index[v] == -1,
                                 max_nodes=min(SHORT_LASSO_MAX_NODES, limit),
                                 deadline=deadline)
    if path_cycle is None:
        adj = Adjacency(lambda v: [(c >> sh, c & low) for c in successors(v)
                                    if index[c >> sh] != -2])
        path_cycle = lasso_in(set(found), [c >> sh for c in starts], adj, sh)
    path, cycle = path_cycle
    # path[-1] == cycle[0] == cycle[-1]
    prefix = [v // nq for v in path[:-1]]
    loop = [v // nq for v in cycle[:-1]]
    return prefix, loop
