"""Size-ordered enumeration of the paper's grammar: the plain baseline the search benchmarks
(``bench_synth.py``, ``bench_scale.py``) set smtbt against. It reads only ``smtbt.tree``, so
it runs unchanged against an older checkout (``bench_scale.py``'s before/after columns)."""

from __future__ import annotations

import itertools

from smtbt.tree import Leaf, Node, Tree


def enumerate_trees(m, n: int, memo: dict) -> list[Tree] | itertools.chain:
    """Complete trees of the paper's grammar with exactly n leaves (smallest subtrees first)."""
    if n in memo:
        return memo[n]
    acts = [Leaf(a.name) for a in m.actions]
    conds = [Leaf(c) for c in m.conditions]

    def gen():
        if n == 1:
            yield from acts
            return
        for kind in ("?", "->"):
            for r in enumerate_trees(m, n - 1, memo):
                for c in conds:
                    yield Node(kind, (c, r))
            for i in range(1, n):
                for left in enumerate_trees(m, i, memo):
                    for right in enumerate_trees(m, n - i, memo):
                        yield Node(kind, (left, right))
    if n <= 3:
        memo[n] = list(gen())
        return memo[n]
    return gen()
