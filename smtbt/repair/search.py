"""The repair search: the tree with the fewest edits that satisfies the spec.

Breadth-first on the number of edits, so the first tree that holds has the fewest edits of any
the search can reach: level ``d`` holds the trees ``d`` edits away, each verified once (a tree
reached twice is seen before). Within a level, the trees whose counterexample is longest are
expanded first (the paper's V4: a longer counterexample is further from failing at once), so an
answer at the last level comes early.

With ``localize`` (the default), a tree's successors are only the edits that change a node its
counterexample ticks (:mod:`.localize`): every repair made of independent edits is still found
with the fewest edits, and each level holds far fewer trees. ``localize=False`` is the plain
baseline: every edit of every tree, by number of edits.

The search stops at the first repair, when ``max_edits`` levels are searched through (a proof
that no repair of at most that many edits exists, when every verdict was decided and the
edits were not localised past a dependent script), at the time or candidate limit, or when
``stop`` is set (Ctrl-C): each reports what was proved so far.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Callable

from .. import logic as L
from ..errors import SmtbtError
from ..limits import LimitReached, seconds_text
from ..mission import Mission
from ..spec import refuse_data
from ..search.prune import missing_nodes
from ..compiler import compile_system
from ..tree import Tree
from ..verify import Options, Result, Verdict, get_engine
from .edits import Edit
from .frontier import Entry, State
from .localize import ticked
from .neighbours import Vocabulary, neighbours, vocabulary
from .repair_checkpoint import Saver, load as load_checkpoint, restore as restore_checkpoint


# Product states beyond which the loop's checks skip the short-lasso pass: a shorter
# counterexample ticks fewer nodes (fewer edits to try), which pays on small products (pickup:
# 8x fewer calls) but not where one shortening costs seconds (nav2's large trees).
LARGE_PRODUCT = 100_000


@dataclass(frozen=True)
class RepairOptions:
    max_edits: int = 3
    engine: str = "explicit"              # the engine in the loop
    time_limit: float = 60.0
    max_candidates: int | None = None
    localize: bool = True
    allow_vacuous: bool = False           # accept a tree that no longer emits what the spec names
    check: Options = Options()


@dataclass
class Counters:
    candidates: int = 0                   # distinct trees generated
    verified: int = 0                     # verifier calls
    seen: int = 0                         # trees reached again
    invalid: int = 0                      # edits the compiler refused (ports, child counts)
    unknown: int = 0                      # verifier calls that decided nothing
    vacuous: int = 0                      # trees that hold only by no longer doing it
    uncovered: int = 0                    # trees lacking more nodes the spec needs than edits left
    verifier_seconds: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return {"candidates": self.candidates, "verified": self.verified, "seen": self.seen,
                "invalid": self.invalid, "unknown": self.unknown, "vacuous": self.vacuous,
                "uncovered": self.uncovered,
                "verifier_seconds": round(self.verifier_seconds, 4)}


@dataclass
class Outcome:
    status: str                           # holds | repaired | exhausted | time | limit | interrupted
    tree: Tree                            # the repaired tree (or the given one)
    script: tuple[Edit, ...]
    proved: int                           # no repair of at most this many edits exists
    counters: Counters
    seconds: float
    level: int = 0                        # the level searched last
    original: Tree | None = None          # the given tree


class _Stop(Exception):
    def __init__(self, status: str) -> None:
        self.status = status


class Repairer:
    """One repair search over (mission, tree, formula); :meth:`run` does it."""

    def __init__(self, mission: Mission, tree: Tree, formula: L.Formula,
                 options: RepairOptions = RepairOptions(),
                 progress: Callable[["Repairer"], None] | None = None,
                 stop: threading.Event | None = None) -> None:
        self.mission, self.tree, self.formula = mission, tree, formula
        self.options = options
        self.progress = progress
        self.stop = stop
        self.counters = Counters()
        self.vocab: Vocabulary = vocabulary(mission, tree)
        self.engine = get_engine(options.engine)
        # the cover rule (smtbt.search.prune): one edit adds at most one leaf, so a tree that
        # lacks more of the nodes the spec needs than it has edits left cannot be repaired
        from ..search.prune import required_nodes
        self.required = required_nodes(formula, mission)
        self.level = 0
        self.t0 = time.perf_counter()
        self.before = 0.0                  # seconds searched in earlier sessions (--resume)
        self._shown = 0.0

    @property
    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def _limits(self) -> None:
        if self.stop is not None and self.stop.is_set():
            raise _Stop("interrupted")
        if self.elapsed >= self.options.time_limit:
            raise _Stop("time")
        mc = self.options.max_candidates
        if mc is not None and self.counters.candidates >= mc:
            raise _Stop("limit")
        if self.progress is not None and self.elapsed - self._shown >= 0.1:
            self._shown = self.elapsed
            self.progress(self)

    def verify(self, tree: Tree, counted: bool = True) -> Result | None:
        """The engine's verdict on ``tree``; None if the tree does not compile."""
        try:
            system = compile_system(self.mission, tree)
        except LimitReached:       # the command's limit (smtbt.limits), not a bad candidate
            raise
        except SmtbtError:
            self.counters.invalid += 1
            return None
        left = self.options.time_limit - self.elapsed
        opts = self.options.check
        if opts.time_limit is None or opts.time_limit > left:
            from dataclasses import replace
            opts = replace(opts, time_limit=max(left, 0.01))
        t = time.perf_counter()
        r = self.engine(system, self.formula, opts)
        if counted:
            self.counters.verifier_seconds += time.perf_counter() - t
            self.counters.verified += 1
            if r.verdict is Verdict.UNKNOWN:
                self.counters.unknown += 1
        r.stats["_system"] = system          # for localisation; dropped before reporting
        return r

    def _keeps(self, r: Result) -> bool:
        """Does the tree of ``r`` still tick every node of ``self.keep`` (:mod:`.vacuity`)?"""
        if not self.keep:
            return True
        from .vacuity import ticked_nodes
        got, complete = ticked_nodes(r.stats["_system"], self.keep)
        return got == self.keep or not complete

    def _successors(self, entry: Entry):
        changeable = None
        r = entry.result
        if self.options.localize and r.counterexample is not None:
            paths = ticked(r.stats["_system"], r.counterexample)
            changeable = paths.__contains__
        return neighbours(entry.tree, self.vocab, changeable)

    def run(self, saver=None, resume: dict | None = None) -> Outcome:
        """Search; ``saver`` (a :class:`.repair_checkpoint.Saver`) saves the state now and then and
        when the search stops without a repair; ``resume`` continues a saved state."""
        first = self.verify(self.tree)
        if first is None:        # pragma: no cover - the CLI compiles the tree before
            raise SmtbtError("the given tree does not compile")
        if first.verdict is Verdict.HOLDS:
            return self._outcome("holds", self.tree, (), 0)
        if first.verdict is Verdict.UNKNOWN and (first.stats.get("limit") == "time" or
                                                 "time limit" in (first.reason or "")):
            raise LimitReached("time", seconds_text(self.options.time_limit),
                               f"checking the given tree with the {self.options.engine} engine",
                               first.reason or "")
        if first.verdict is Verdict.UNKNOWN:
            raise SmtbtError(f"the {self.options.engine} engine cannot decide the given tree "
                             f"({first.reason or 'unknown'}): nothing to repair against")
        if first.stats.get("product_states", 0) > LARGE_PRODUCT:
            # a short lasso costs more than it saves there: any counterexample will do
            from dataclasses import replace
            self.options = replace(self.options, check=replace(self.options.check,
                                                               short_counterexample=False))
        self.keep = frozenset()
        if not self.options.allow_vacuous:
            from .vacuity import spec_nodes, ticked_nodes
            wanted = spec_nodes(self.formula, self.mission.events)
            self.keep = ticked_nodes(first.stats["_system"], wanted)[0]
        st = State(level=1, frontier=[Entry(self.tree, (), first)], done=0, nxt=[],
                    seen={self.tree}, proved=0, exact=True)
        if resume is not None:
            st = restore_checkpoint(self, resume)
        self.state = st
        try:
            while st.level <= self.options.max_edits:
                self.level = st.level
                last = st.level == self.options.max_edits
                if st.done == 0:
                    st.frontier.sort(key=_priority)
                while st.done < len(st.frontier):
                    entry = st.frontier[st.done]
                    found = self._expand(entry, st, last)
                    if found is not None:
                        return self._outcome("repaired", found.tree, found.script,
                                             st.proved if st.exact else 0)
                    st.done += 1
                    if saver is not None and saver.due():
                        saver.save(self)
                if st.exact:
                    st.proved = st.level
                st.level, st.frontier, st.done, st.nxt = st.level + 1, st.nxt, 0, []
        except _Stop as s:
            if saver is not None:
                saver.save(self)
            return self._outcome(s.status, self.tree, (), st.proved if st.exact else 0)
        if saver is not None:
            saver.save(self)
        return self._outcome("exhausted", self.tree, (), st.proved if st.exact else 0)

    def _expand(self, entry: Entry, st: "State", last: bool) -> Entry | None:
        """Verify every new successor of ``entry``; the first that holds, if any. A stop
        in the middle leaves ``entry`` to be expanded again (the trees it made are seen)."""
        for edit, child in self._successors(entry):
            self._limits()
            if child in st.seen:
                self.counters.seen += 1
                continue
            st.seen.add(child)
            self.counters.candidates += 1
            if self.required and missing_nodes(child, self.required) > \
                    self.options.max_edits - len(entry.script) - 1:
                self.counters.uncovered += 1
                continue
            r = self.verify(child)
            if r is None:
                continue
            made = Entry(child, entry.script + (edit,), r)
            if r.verdict is Verdict.HOLDS:
                if self._keeps(r):
                    return made
                self.counters.vacuous += 1
            if r.verdict is Verdict.UNKNOWN:
                st.exact = False
            if not last:
                st.nxt.append(made)
        return None

    def _outcome(self, status: str, tree: Tree, script: tuple[Edit, ...],
                 proved: int) -> Outcome:
        return Outcome(status, tree, script, proved, self.counters, self.before + self.elapsed,
                       self.level, self.tree)


def _priority(e: Entry) -> tuple:
    """Longest counterexample first; then the fewest edits; then a stable order."""
    n = len(e.result.counterexample) if e.result.counterexample is not None else 0
    return (-n, len(e.script))


def repair(mission: Mission, tree: Tree, formula: L.Formula | None = None,
           options: RepairOptions = RepairOptions(),
           progress: Callable[[Repairer], None] | None = None,
           stop: threading.Event | None = None, checkpoint: str | None = None,
           checkpoint_every: float = 5.0, resume: str | None = None) -> Outcome:
    """The fewest-edit repair of ``tree`` for ``formula`` (default: the mission's spec).

    ``checkpoint``: save the search there every ``checkpoint_every`` seconds and when it
    stops without a repair; ``resume``: continue the search saved in that file (the same
    mission, spec, tree and options, else
    :class:`~smtbt.search.checkpoint_file.CheckpointError`)."""
    formula = formula if formula is not None else mission.spec
    refuse_data(formula, "smtbt repair")
    r = Repairer(mission, tree, formula, options, progress, stop)
    saver = data = None
    if checkpoint is not None or resume is not None:
        if resume is not None:
            data = load_checkpoint(resume)
        saver = Saver(checkpoint or resume, checkpoint_every)
    return r.run(saver, data)
