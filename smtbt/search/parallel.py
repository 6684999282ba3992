"""Leaf parallelisation (Chaslot, Winands and van den Herik, "Parallel Monte-Carlo Tree
Search", CG 2008; the paper's section 4.2): the children made by one expansion are simulated
in parallel and their values are backpropagated by the one search process.

Workers are ``joblib`` (loky) processes kept for the whole search; each has its own engine
state (the explicit engine's caches, a Z3 context of its own). The children are sent as a few
batches, one per worker, because a single check costs about a millisecond, less than a
round trip to a worker. ``scripts/bench_synth.py`` measures whether that pays on a machine.
"""

from __future__ import annotations

from typing import Sequence

from ..tree import Tree
from .grammar import Production
from .simulate import Evaluation, Settings, evaluate

Item = tuple[Tree, Tree | None, Production | None]


def _batch(settings: Settings, items: Sequence[Item]) -> list[Evaluation]:
    return [evaluate(t, p, prod, settings) for t, p, prod in items]


class Evaluator:
    """Evaluates batches of candidates, in this process (``jobs=1``) or in ``jobs`` workers."""

    def __init__(self, settings: Settings, jobs: int = 1, min_parallel: int = 4) -> None:
        self.settings = settings
        self.jobs = max(1, jobs)
        self.min_parallel = min_parallel
        self._pool = None

    def __enter__(self) -> "Evaluator":
        if self.jobs > 1:
            from joblib import Parallel
            self._pool = Parallel(n_jobs=self.jobs, backend="loky")
            self._pool.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._pool is not None:
            self._pool.__exit__(None, None, None)
            self._pool = None

    def map(self, items: Sequence[Item]) -> list[Evaluation]:
        if self._pool is None or len(items) < self.min_parallel:
            return _batch(self.settings, items)
        from joblib import delayed
        n = min(self.jobs, len(items))
        chunks = [items[i::n] for i in range(n)]
        parts = self._pool(delayed(_batch)(self.settings, c) for c in chunks)
        out: list[Evaluation | None] = [None] * len(items)
        for i, part in enumerate(parts):
            for j, e in enumerate(part):
                out[i + j * n] = e
        return out  # type: ignore[return-value]
