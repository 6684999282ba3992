"""Grammar-based Monte Carlo Tree Search over candidate BTs (Hong et al., section 4.2).

One iteration: *selection* descends from the root candidate ``<Root>`` by UCT (Kocsis and
Szepesvari, ECML 2006) to a candidate not yet expanded; *expansion* replaces its leftmost live
hole (:mod:`.space`) by every production of the hole's symbol within the size bound;
*simulation* verifies each new child (:mod:`.evaluation`, in parallel: :mod:`.parallel`);
*backpropagation* adds the children's values to the expanded candidate and its ancestors.
An answer (+inf) ends the search; a pruned child (-inf) is never selected; a candidate left
with no selectable child is *exhausted* and removed, so an exhausted root means the bounded
space holds no answer.

The choices the paper leaves open, each an option of :class:`SearchOptions`:

* which hole: the leftmost live one (see :mod:`.space` for why);
* how many children are simulated: all of an expansion at once (``width=None``, the paper's
  leaf parallelisation) or, by default, ``width=1`` per visit in the order of a verifier-free
  prior (progressive widening, :func:`.evaluation.prior`); the best pending child competes in
  UCT with score ``prior + c * sqrt(ln N)``;
* ``lookahead``: a child valued without a verifier call (its first location is a hole, so V
  says nothing about it) is expanded at once, so its value comes from its children;
* UCT: ``Q/n + c * sqrt(ln N / n)`` over the mean value Q of a child's simulated
  descendants; ``c`` is ``uct_c``; ties are broken by a seeded random number, so ``seed``
  chooses among equally good candidates;
* pruned children: with ``penalty`` set, each backpropagates that value (so a candidate whose
  children keep being refuted looks worse); ``None`` backpropagates nothing (the paper);
* the transposition table (``transposition``): a child whose canonical form was seen before is
  dropped, counted as a cache hit; the stutter rule (``stutter``, :mod:`.prune`) drops
  candidates that tick a condition twice in a row, for specs without ``X``; the cover rule
  (``cover``) drops candidates with no room left for the nodes the spec needs.
"""

from __future__ import annotations

import contextlib
import math
import random
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Iterator, Protocol

from .. import logic as L
from ..mission import Mission
from ..tree import Hole, Tree, holes
from .grammar import Grammar
from .parallel import Evaluator
from .prune import (cannot_cover, grammar_wraps_conditions, required_nodes,
                    stutter_duplicate)
from .evaluation import (ANSWER, DETERMINED, LIMITED, OPEN, REFUTED, UNCOVERED, UNDECIDED,
                       Evaluation, Settings, prior)
from .space import canonical, expand
from .options import SearchOptions


class Saver(Protocol):
    """What :meth:`Search.run` saves its state with (:class:`.mcts_checkpoint.Checkpointer`)."""

    def due(self) -> bool: ...

    def save(self, search: "Search", elapsed: float) -> None: ...


@dataclass
class Stats:
    generated: int = 0                 # children produced by expansions
    verified: int = 0                  # candidates sent to the verifier (>= 1 call)
    calls: int = 0                     # verifier calls
    free: int = 0                      # open candidates valued without a call
    pruned_determined: int = 0         # determined and violating (the paper's pruning)
    pruned_refuted: int = 0            # hole-avoiding counterexample
    pruned_structure: int = 0          # structural rules: the two below
    pruned_stutter: int = 0            # a condition ticked twice in a row
    pruned_cover: int = 0              # cannot hold the nodes the spec needs
    cache_hits: int = 0                # transposition table
    undecided: int = 0                 # determined, the engine said unknown (bounded engine)
    expansions: int = 0
    verifier_seconds: float = 0.0
    max_depth: int = 0

    @property
    def pruned(self) -> int:
        return self.pruned_determined + self.pruned_refuted + self.pruned_structure

    def as_dict(self) -> dict:
        d = dict(self.__dict__)
        d["pruned"] = self.pruned
        d["verifier_seconds"] = round(self.verifier_seconds, 4)
        return d


@dataclass(eq=False)
class SNode:
    """A node of the search tree: one candidate and its statistics."""

    tree: Tree
    parent: "SNode | None"
    live: tuple[int, ...]
    value: float
    v4: float = 0.0
    at_hole: tuple | None = None
    depth: int = 0
    visits: int = 1
    total: float = 0.0
    children: list["SNode"] | None = None   # None: not expanded yet
    pending: list[tuple[float, float, Tree, object]] = field(default_factory=list)
    exhausted: bool = False


@dataclass(frozen=True)
class Outcome:
    answer: Tree | None
    best: Tree | None
    stats: Stats
    seconds: float
    reason: str        # "found" | "exhausted" | "time" | "interrupted" | "limit" | "slice"
    bound: dict = field(default_factory=dict)
    history: tuple[tuple[float, float], ...] = ()   # (seconds, best value) when the best improved


class Search:
    """One MCTS run; :meth:`run` returns an :class:`Outcome`."""

    def __init__(self, mission: Mission, formula: L.Formula, grammar: Grammar,
                 options: SearchOptions,
                 progress: Callable[["Search", float], None] | None = None,
                 stop: "threading.Event | None" = None, level: int | None = None) -> None:
        self.mission = mission
        # The leaf bound of this search: ``options.max_leaves``, or one level of iterative
        # deepening (``deepen.py`` runs one search per level, smallest first).
        self.level = options.max_leaves if level is None else level
        self.formula = formula
        self.grammar = grammar
        self.options = options
        self.progress = progress
        required = required_nodes(formula, mission, mission_leaves=True,
                                  split=options.split) if options.cover else ()
        self.settings = Settings(mission, formula, options.engine, options.values,
                                 options.weights, options.refute, options.static,
                                 options.seed, required, self.level,
                                 solver_timeout=options.solver_timeout,
                                 max_states=options.max_states, prefixes=options.prefixes)
        self.rng = random.Random(options.seed)
        self.symmetry = grammar.symmetry if options.symmetry else None
        self.stats = Stats()
        self.seen: set[str] = set()
        self.best: SNode | None = None
        self.stutter = options.stutter and not L.has_next(formula) and \
            grammar_wraps_conditions(grammar)
        self.conditions = frozenset(mission.conditions)
        self.root: SNode | None = None
        self.todo: list[SNode] = []    # expanded next, before any selection (last first)
        self.elapsed = 0.0             # seconds searched, over every resumed session
        self.iterations = 0            # iterations run (selections and expansions)
        self.stop = stop               # set by another thread or a signal handler: stop
        self.history: list[tuple[float, float]] = []   # (seconds into run(), value) per new best
        self.origin = time.perf_counter()              # the clock of ``history``

    def run(self, checkpoint: Saver | None = None,
            time_limit: float | None = None, evaluator: Evaluator | None = None,
            iterations: int | None = None) -> Outcome:
        """Search until an answer, exhaustion or a limit; ``checkpoint`` (see
        :mod:`.mcts_checkpoint`) is saved at iteration boundaries and when the search stops.

        The search is a function of the seed and the options alone: the clock only decides
        *when* it stops. An iteration cut short by the time limit (a verifier call that ran out
        of time) is not applied: its node goes back on the work stack, so a resumed search
        repeats it whole. ``time_limit`` (default ``options.time_limit``): this run's time;
        ``evaluator``: an open :class:`.parallel.Evaluator` to use (the deepening levels share
        one, so its worker processes start once), else one is opened for this run.
        ``iterations``: pause after that many iterations (reason ``slice``); a later call
        continues the same search (``history`` keeps the clock of the first call)."""
        o = self.options
        t0 = time.perf_counter()
        self.deadline = t0 + (o.time_limit if time_limit is None else time_limit)
        if self.root is None:
            self.origin = t0
            init = tuple((c, v) for c, v in self.mission.init)
            self.root = SNode(Hole(self.grammar.start), None, (0,), 0.0, 0.0, init)
            self.seen.add(canonical(self.root.tree, self.mission))
        root = self.root
        answer: Tree | None = None
        reason = "time"
        last_report = t0
        boundary = True                # the state is between two iterations
        done = 0                       # iterations of this call
        try:
            with _evaluator(self, evaluator) as ev:
                self.evaluator = ev
                while True:
                    if checkpoint is not None and checkpoint.due():
                        checkpoint.save(self, self.elapsed + time.perf_counter() - t0)
                    now = time.perf_counter()
                    if self.stop is not None and self.stop.is_set():
                        reason = "interrupted"
                        break
                    if now >= self.deadline:
                        reason = "time"
                        break
                    if o.max_candidates is not None and self.stats.generated >= o.max_candidates:
                        reason = "limit"
                        break
                    if self.progress and now - last_report > 0.2:
                        self.progress(self, self.elapsed + now - t0)
                        last_report = now
                    if iterations is not None and done >= iterations:
                        reason = "slice"
                        break
                    done += 1
                    self.iterations += 1
                    if self.todo:
                        node = self.todo.pop()
                    else:
                        node = self.select(root)
                    if node is None:
                        reason = "exhausted"
                        break
                    boundary = False
                    try:
                        answer = self.expand(node, ev)
                    except _OutOfTime:
                        reason = "time"
                        boundary = True
                        break
                    boundary = True
                    if answer is not None:
                        reason = "found"
                        break
        except KeyboardInterrupt:
            reason = "interrupted"
        seconds = time.perf_counter() - t0
        self.elapsed += seconds
        if checkpoint is not None and boundary and reason != "found":
            checkpoint.save(self, self.elapsed)
        best = answer if answer is not None else (self.best.tree if self.best else None)
        return Outcome(answer, best, self.stats, self.elapsed, reason,
                       {"max_leaves": self.level, "max_depth_seen": self.stats.max_depth},
                       tuple(self.history))

    # -- selection ---------------------------------------------------------------------------
    def select(self, root: SNode) -> SNode | None:
        """The candidate to work on: unexpanded, or expanded with children still to simulate
        (progressive widening: the best-prior pending child competes in UCT with score
        ``prior + c * sqrt(ln N)``, as if simulated once with its prior as value)."""
        c = self.options.uct_c
        while True:
            node = root
            while node.children is not None:
                ln = math.log(max(node.visits, 1))
                best, best_key = None, None
                for k in node.children:
                    if k.exhausted:
                        continue
                    n = max(k.visits, 1)
                    key = (k.total / n + c * math.sqrt(ln / n), self.rng.random())
                    if best_key is None or key > best_key:
                        best, best_key = k, key
                if node.pending:
                    key = (node.pending[0][0] + c * math.sqrt(ln), self.rng.random())
                    if best_key is None or key > best_key:
                        return node
                if best is None:
                    self.exhaust(node)
                    break
                node = best
            else:
                return node
            if root.exhausted:
                return None

    def exhaust(self, node: SNode) -> None:
        node.exhausted = True
        p = node.parent
        if p is not None and not p.pending and p.children is not None and \
                all(k.exhausted for k in p.children):
            self.exhaust(p)

    # -- expansion, simulation, backpropagation -----------------------------------------------
    def expand(self, node: SNode, ev: Evaluator) -> Tree | None:
        """Expand ``node`` (first visit) or simulate more of its pending children."""
        o = self.options
        if node.children is None and not node.live:
            node.children = []                 # a complete tree (simulator baseline)
            self.exhaust(node)
            return None
        if node.children is None:
            self._open(node)
        width = len(node.pending) if o.width is None else o.width
        batch = node.pending[:width]
        fresh = [(child, node.tree, prod) for _, _, child, prod in batch]
        remaining = self.deadline - time.perf_counter()
        if fresh and remaining <= 0:
            self.todo.append(node)
            raise _OutOfTime
        results: list[Evaluation] = ev.map(fresh, remaining) if fresh else []
        if any(e.kind == LIMITED for e in results):
            self.todo.append(node)     # not applied: a resumed search repeats this batch
            raise _OutOfTime
        node.pending = node.pending[width:]
        answer, gained, count, eager = self._take(node, fresh, results)
        if answer is not None:
            return answer
        p: SNode | None = node
        while p is not None:
            p.visits += count
            p.total += gained
            p = p.parent
        # Valued without information: expanded next, before any selection, depth first in
        # the order made (a work stack, so that an iteration is one expansion and the state
        # between two iterations is all a checkpoint needs).
        self.todo.extend(reversed(eager))
        if not node.pending and not eager and not any(not k.exhausted for k in node.children):
            self.exhaust(node)
        return None

    def _open(self, node: SNode) -> None:
        """A first visit: ``node``'s children, those no rule prunes, as pending children
        ranked by their prior (ties: a random number)."""
        o = self.options
        st = self.stats
        before = (dict(st.__dict__), self.rng.getstate())
        added: list = []               # keys this expansion adds to self.seen
        node.children = []
        st.expansions += 1
        kids = expand(node.tree, node.live[0], self.grammar, self.level)
        st.generated += len(kids)
        for child, prod in kids:
            if time.perf_counter() >= self.deadline:
                # out of time midway (the cover rule may take a second per child of a large
                # mission): undone, so that the iteration is not applied (see :meth:`run`)
                st.__dict__.update(before[0])
                self.rng.setstate(before[1])
                self.seen.difference_update(added)
                node.children, node.pending = None, []
                self.todo.append(node)
                raise _OutOfTime
            if o.transposition:
                key = canonical(child, self.mission)
                if self.symmetry:
                    key = self.symmetry.canonical(key)
                if key in self.seen:
                    st.cache_hits += 1
                    continue
                self.seen.add(key)
                added.append(key)
            if self.stutter and stutter_duplicate(child, self.conditions):
                st.pruned_structure += 1
                st.pruned_stutter += 1
                continue
            if self.settings.required and self.settings.values == "default" and \
                    cannot_cover(child, self.settings.required, self.level):
                st.pruned_structure += 1       # even with every hole live: no call,
                st.pruned_cover += 1           # no compile, no visit spent on it
                continue
            pr = prior(child, node.tree, prod, self.settings, node.v4, node.at_hole,
                       o.progress)
            node.pending.append((pr, self.rng.random(), child, prod))
        node.pending.sort(key=lambda x: (-x[0], x[1]))

    def _take(self, node: SNode, fresh: list, results: list[Evaluation]
              ) -> tuple[Tree | None, float, int, list[SNode]]:
        """Count the evaluated children of ``node`` and add the open ones to the tree: the
        first answer, the value gained and how many children it counts for, and the children
        valued without information (expanded next)."""
        o = self.options
        st = self.stats
        gained = 0.0
        count = 0
        eager: list[SNode] = []
        answer = None
        for (child, _, _), e in zip(fresh, results):
            st.calls += e.calls
            st.verifier_seconds += e.seconds
            if e.calls:
                st.verified += 1
            elif e.kind == OPEN:
                st.free += 1
            if e.kind == ANSWER:
                answer = child if answer is None else answer
                continue
            if e.kind == UNDECIDED:
                st.undecided += 1
                continue
            if e.kind in (DETERMINED, REFUTED, UNCOVERED):
                if e.kind == DETERMINED:
                    st.pruned_determined += 1
                elif e.kind == REFUTED:
                    st.pruned_refuted += 1
                else:
                    st.pruned_structure += 1
                    st.pruned_cover += 1
                if o.penalty is not None:
                    gained += o.penalty
                    count += 1
                continue
            assert e.kind == OPEN
            k = SNode(child, node, e.live, e.value, e.v4, e.at_hole, node.depth + 1, 1, e.value)
            node.children.append(k)
            st.max_depth = max(st.max_depth, k.depth)
            if self.best is None or _better(k, self.best):
                self.best = k
                if math.isfinite(k.value):
                    self.history.append((time.perf_counter() - self.origin, k.value))
            if o.lookahead and e.calls == 0 and self.settings.values == "default":
                eager.append(k)        # valued without information: expand it at once
                k.visits, k.total = 0, 0.0
                continue
            if math.isfinite(e.value):
                gained += e.value
                count += 1
        return answer, gained, count, eager


@contextlib.contextmanager
def _evaluator(search: "Search", given: Evaluator | None) -> Iterator[Evaluator]:
    if given is not None:
        given.settings = search.settings       # this level's bound (the cover rule)
        yield given
        return
    o = search.options
    with Evaluator(search.settings, o.jobs, backend=o.backend, scheduler=o.scheduler) as ev:
        yield ev


class _OutOfTime(Exception):
    """A verifier call ran out of the search's time: the iteration is not applied."""


def _better(a: SNode, b: SNode) -> bool:
    return (a.value, -len(holes(a.tree))) > (b.value, -len(holes(b.tree)))

