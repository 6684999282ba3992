"""Tarjan's strongly connected components of a graph given by its nodes and a successor
function, iteratively (the symbolic engine's key graphs have 10^4-10^5 nodes): the automata's
pruning (:mod:`.reduce`), the fair SCCs of SCC induction and the abstract product's fair
cycles (:mod:`smtbt.verify.symbolic`) all read it."""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable
from typing import TypeVar

N = TypeVar("N", bound=Hashable)


def sccs(nodes: Iterable[N], succ: Callable[[N], Iterable[N]]) -> list[list[N]]:
    """The SCCs of the graph, each as its nodes in the order Tarjan pops them, in the order
    Tarjan completes them (a depth-first search from each node of ``nodes`` not yet reached,
    following ``succ`` in its order: the same order and components as the recursive
    algorithm)."""
    index: dict[N, int] = {}
    low: dict[N, int] = {}
    on: set[N] = set()
    stack: list[N] = []
    out: list[list[N]] = []
    for root in nodes:
        if root in index:
            continue
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        frames = [(root, iter(succ(root)))]
        while frames:
            v, it = frames[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on.add(w)
                    frames.append((w, iter(succ(w))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                frames.pop()
                if frames:
                    u = frames[-1][0]
                    low[u] = min(low[u], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    out.append(comp)
    return out
