"""The explicit-state engine: reachable states x Büchi automaton of the negated spec.

The classical automata-theoretic check (Vardi and Wolper, LICS 1986): the spec holds iff the
product of the system's runs with a Büchi automaton for its negation (:mod:`.buchi`, GPVW) has
no accepting lasso. The product is explored breadth first, so the counterexample's prefix is a
shortest path to an accepting strongly connected component (Tarjan's algorithm), and its loop is
a chain of shortest paths inside that component through every acceptance set.
"""

from __future__ import annotations

import time
from collections import deque

from .. import logic as L
from ..explore import State, stepper
from ..system import System
from .buchi import Buchi, translate
from .result import Lasso, Options, Result, Step, Verdict

ENGINE = "explicit"


class _Limit(Exception):
    pass


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    """Decide ``system |= formula``; a violation comes with a short counterexample lasso."""
    t0 = time.perf_counter()
    deadline = t0 + options.time_limit if options.time_limit else None
    try:
        graph = _reachable(system, options.avoid, options.max_states, deadline)
    except _Limit as e:
        return Result(Verdict.UNKNOWN, ENGINE, seconds=time.perf_counter() - t0,
                      method="product", reason=str(e))
    states, succ, first = graph
    aut = translate(L.Not(formula), frozenset(system.events))
    try:
        found, product_size = _search(system, states, succ, first, aut, options, deadline)
    except _Limit as e:
        return Result(Verdict.UNKNOWN, ENGINE, seconds=time.perf_counter() - t0,
                      method="product", reason=str(e),
                      stats={"states": len(states), "automaton_states": aut.size})
    stats = {"states": len(states), "automaton_states": aut.size,
             "product_states": product_size}
    if found is None:
        return Result(Verdict.HOLDS, ENGINE, seconds=time.perf_counter() - t0, method="product",
                      stats=stats)
    prefix, loop = found
    st = stepper(system)

    def step(i: int) -> Step:
        pc, conds, ctr, ev = states[i]
        return Step(system.events[ev], st.conds(conds), ctr, pc, pc == 0)

    lasso = Lasso(tuple(step(i) for i in prefix), tuple(step(i) for i in loop))
    return Result(Verdict.VIOLATED, ENGINE, lasso, time.perf_counter() - t0, "product",
                  stats=stats)


def _reachable(system: System, avoid: frozenset[str], max_states: int,
               deadline: float | None) -> tuple[list[State], list[list[int]], list[int]]:
    """Reachable states after at least one event, their successors, and the first positions.

    States whose event is in ``avoid`` are left out, so every run of the graph avoids them.
    """
    key = ("_graph", avoid)
    cache = system.__dict__.setdefault("_explicit_cache", {})
    if key in cache:
        return cache[key]
    st = stepper(system)
    banned = {i for i, e in enumerate(system.events) if e in avoid}
    ids: dict[State, int] = {}
    states: list[State] = []
    succ: list[list[int]] = []

    def intern(s: State) -> int:
        i = ids.get(s)
        if i is None:
            if len(states) >= max_states:
                raise _Limit(f"more than {max_states} states (--max-states)")
            i = ids[s] = len(states)
            states.append(s)
            succ.append([])
            queue.append(i)
        return i

    queue: deque[int] = deque()
    first = sorted({intern(t) for s in st.initial() for _, t in st.successors(s)
                    if t[3] not in banned})
    n = 0
    while queue:
        i = queue.popleft()
        n += 1
        if deadline is not None and n % 1024 == 0 and time.perf_counter() > deadline:
            raise _Limit("time limit reached while building the state space")
        out = succ[i]
        for _, t in st.successors(states[i]):
            if t[3] not in banned:
                j = intern(t)
                if j not in out:
                    out.append(j)
    result = (states, succ, first)
    cache[key] = result
    return result


def _labels(system: System, states: list[State], aut: Buchi) -> list[list[bool]]:
    """``ok[q][i]``: state i satisfies the literals of automaton state q."""
    events = {e: i for i, e in enumerate(system.events)}
    bit = {c: 1 << i for i, c in enumerate(system.conditions)}
    out = []
    for q in range(aut.size):
        pos_ev = {events.get(a, -2) for a in aut.pos[q] if a not in bit}
        neg_ev = {events.get(a, -2) for a in aut.neg[q] if a not in bit}
        pos_mask = sum(bit[a] for a in aut.pos[q] if a in bit)
        neg_mask = sum(bit[a] for a in aut.neg[q] if a in bit)
        if len(pos_ev) > 1 or pos_mask & neg_mask or pos_ev & neg_ev:
            out.append([False] * len(states))
            continue
        want = next(iter(pos_ev)) if pos_ev else None
        out.append([(want is None or s[3] == want) and s[3] not in neg_ev
                    and s[1] & pos_mask == pos_mask and not s[1] & neg_mask for s in states])
    return out


def _search(system: System, states: list[State], succ: list[list[int]], first: list[int],
            aut: Buchi, options: Options, deadline: float | None):
    ok = _labels(system, states, aut)
    nq = aut.size
    # Product nodes are encoded as i * nq + q.
    parent: dict[int, int] = {}
    order: list[int] = []
    adj: dict[int, list[int]] = {}
    queue: deque[int] = deque()
    for i in first:
        for q in sorted(aut.initial):
            if ok[q][i]:
                v = i * nq + q
                if v not in parent:
                    parent[v] = -1
                    queue.append(v)
    limit = options.max_states
    while queue:
        v = queue.popleft()
        order.append(v)
        if len(parent) > limit:
            raise _Limit(f"more than {limit} product states (--max-states)")
        if deadline is not None and len(order) % 1024 == 0 and time.perf_counter() > deadline:
            raise _Limit("time limit reached while exploring the product")
        i, q = divmod(v, nq)
        out = []
        for j in succ[i]:
            for r in aut.succ[q]:
                if ok[r][j]:
                    w = j * nq + r
                    out.append(w)
                    if w not in parent:
                        parent[w] = v
                        queue.append(w)
        adj[v] = out
    depth = {v: k for k, v in enumerate(order)}  # BFS order: earlier is no deeper
    best = None
    for comp in _sccs(order, adj):
        members = set(comp)
        if len(comp) == 1 and comp[0] not in adj[comp[0]]:
            continue
        if not all(any(v % nq in acc for v in comp) for acc in aut.acceptance):
            continue
        entry = min(comp, key=depth.__getitem__)
        if best is None or depth[entry] < depth[best[0]]:
            best = (entry, members)
    if best is None:
        return None, len(parent)
    entry, members = best
    path = []
    v = entry
    while v != -1:
        path.append(v)
        v = parent[v]
    path.reverse()                       # initial ... entry
    cycle = [entry]
    for acc in aut.acceptance:
        if cycle[-1] % nq in acc and len(cycle) > 1:
            continue
        cycle += _bfs(cycle[-1], lambda w: w % nq in acc, members, adj)[1:]
    cycle += _bfs(cycle[-1], lambda w: w == entry, members, adj)[1:]
    # path[-1] == cycle[0] == cycle[-1] == entry
    prefix = [v // nq for v in path[:-1]]
    loop = [v // nq for v in cycle[:-1]]
    return (prefix, loop), len(parent)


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


def _sccs(nodes: list[int], adj: dict[int, list[int]]) -> list[list[int]]:
    """Tarjan's strongly connected components, iteratively (no recursion limit)."""
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    on_stack: set[int] = set()
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, k = work[-1]
            edges = adj[v]
            if k < len(edges):
                work[-1] = (v, k + 1)
                w = edges[k]
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, 0))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                u = work[-1][0]
                low[u] = min(low[u], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
    return out
