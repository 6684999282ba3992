"""The synthesis search by iterative deepening on the number of leaves: one MCTS run
(:mod:`.mcts`) per level, each level proving that no smaller tree satisfies the spec, and the
grammar the runs search (the mission's, inlined, with macro-productions and symmetries).

A grammar richer than the paper's (btcpp.grammar) is searched by two deepenings that take
turns (``SearchOptions.phases``, issue 21 item 5): its paper-shaped part
(:func:`.grammar.paper_shaped`) and the whole grammar, ``SearchOptions.slice`` iterations
each. The whole grammar's levels are the proof (its exhausted levels are what
``proved_up_to`` reports); the paper-shaped part, a smaller space with the same answers
wherever the paper's trees suffice, finds such an answer sooner. Whichever finds an answer
first ends both. Iterations, not seconds, make the turns, so the search stays a function of
its seed."""

from __future__ import annotations

import contextlib
import dataclasses
import threading
import time
from pathlib import Path
from typing import Callable

from .. import logic as L
from ..mission import Mission
from ..tree import Hole
from .grammar import Grammar, inline, load_grammar, paper_shaped
from .mcts import Outcome, Search, Stats
from .mcts_checkpoint import Checkpointer, level_of
from .mcts_checkpoint import load as load_checkpoint, restore as restore_checkpoint
from .options import SearchOptions
from .parallel import Evaluator
from .prune import missing_nodes, required_nodes


def search_grammar(mission: Mission, options: SearchOptions,
                   grammar_path: str | Path | None = None,
                   formula: L.Formula | None = None) -> Grammar:
    """The grammar the search runs on: the mission's (or ``grammar_path``), inlined, with the
    backchained macro-productions for ``formula`` (:mod:`.macros`; same language) and the
    mission's interchangeable indices (:mod:`.symmetry`)."""
    g = load_grammar(mission, grammar_path)
    g = inline(g) if options.inline else g
    if formula is None:
        return g
    sym = None
    if options.symmetry and options.transposition:
        from .symmetry import find
        sym = find(mission, formula, g)      # of the language, before the macros
    if options.macros:
        from .macros import with_macros
        g = with_macros(g, formula, mission)
    return dataclasses.replace(g, symmetry=sym) if sym else g


def first_level(mission: Mission, formula: L.Formula, grammar: Grammar,
                options: SearchOptions) -> int:
    """The fewest leaves an answer can have, known without search: the grammar's smallest
    tree, and (cover rule) the fewest nodes that meet every set the spec requires."""
    lo = grammar.min_leaves[grammar.start]
    if options.cover:
        need = required_nodes(formula, mission, mission_leaves=True, split=options.split)
        lo = max(lo, missing_nodes(Hole(grammar.start), need))
    return lo


def deepen(mission: Mission, formula: L.Formula, grammar: Grammar, options: SearchOptions,
           progress: Callable[[Search, float], None] | None = None,
           stop: threading.Event | None = None, checkpoint: str | Path | None = None,
           checkpoint_every: float = 5.0, resume: str | Path | None = None) -> Outcome:
    """The search, by iterative deepening on the number of leaves (``options.deepen``).

    Level ``k`` is one MCTS run whose space is the trees of at most ``k`` leaves; the levels
    go from :func:`first_level` up to ``options.max_leaves`` and a level is left only when its
    space is exhausted. Every pruning rule is sound, so an exhausted level is a proof that
    no tree of at most ``k`` leaves satisfies the spec, and an answer found at level ``k``
    is minimal: it has ``k`` leaves (its smallest completion is within the bound, and the
    level below was exhausted). A level whose engine said ``unknown`` for some complete
    candidate (``Stats.undecided``) is searched through but proves nothing; the bound reports
    the largest proved size as ``proved_up_to``.

    The levels share the counters, the time limit, the candidate limit and the checkpoint
    (which records the level); each level has a fresh search tree and transposition table,
    since the bound decides which children a candidate has. Without ``options.deepen``
    there is one level, ``options.max_leaves`` (the search before issue 12).

    With ``options.phases`` and a grammar that has a paper-shaped part (and no checkpoint:
    a checkpoint holds one search), that part is searched by a second deepening in turns with
    this one (the module doc); an answer it finds at level ``k`` is a smallest one when the
    whole grammar's levels below ``k`` are exhausted, which ``proved_up_to`` says."""
    top = options.max_leaves
    level = min(first_level(mission, formula, grammar, options), top) if options.deepen else top
    proved = level - 1 if options.deepen else None
    data = None
    if resume is not None:
        data = load_checkpoint(resume)
        level, proved = level_of(data, level, top, str(resume))
    session = time.perf_counter()       # options.time_limit bounds this session
    saver = Checkpointer(checkpoint, checkpoint_every) if checkpoint is not None else None
    core = paper_shaped(grammar) if options.phases and checkpoint is None and \
        resume is None else None
    with contextlib.ExitStack() as stack:
        shared = _Shared(stack, Stats(), session)
        full = Deepening(mission, formula, grammar, options, progress, stop, shared, level,
                         top, proved, saver, data, resume)
        if core is None:
            out = full.step()
            assert out is not None
            return out
        first = min(first_level(mission, formula, core, options), top) if options.deepen \
            else top
        part = Deepening(mission, formula, core, options, progress, stop, shared, first, top,
                         first - 1 if options.deepen else None)
        return _turns(part, full, options, shared)


LEAD = 1        # levels the paper-shaped part may search ahead of the whole grammar


class _Shared:
    """What the deepenings of one session share: the evaluator (its worker processes start
    once), the counters (so ``--max-candidates`` counts both) and the session's clock."""

    def __init__(self, stack: contextlib.ExitStack, stats: Stats, session: float) -> None:
        self.stack = stack
        self.stats = stats
        self.session = session
        self.evaluator: Evaluator | None = None

    def evaluator_for(self, search: Search) -> Evaluator:
        if self.evaluator is None:
            o = search.options
            self.evaluator = self.stack.enter_context(
                Evaluator(search.settings, o.jobs, backend=o.backend, scheduler=o.scheduler))
        return self.evaluator


class Deepening:
    """One iterative deepening over one grammar, run to its end (:meth:`step` without
    ``iterations``) or in turns."""

    def __init__(self, mission: Mission, formula: L.Formula, grammar: Grammar,
                 options: SearchOptions, progress, stop, shared: _Shared, level: int,
                 top: int, proved: int | None, saver=None, data=None, resume=None) -> None:
        self.mission, self.formula, self.grammar, self.options = mission, formula, grammar, options
        self.progress, self.stop, self.shared = progress, stop, shared
        self.level, self.top, self.proved = level, top, proved
        self.saver, self.data, self.resume = saver, data, resume
        self.stats = shared.stats
        self.elapsed = 0.0              # seconds searched, over every level and session
        self.base = 0.0                 # seconds searched in earlier sessions
        self.history: list[tuple[float, float]] = []
        self.search: Search | None = None
        self.undecided = 0
        self.outcome: Outcome | None = None
        self.iterations = 0             # over every level

    def _start_level(self) -> Search:
        o = self.options
        search = Search(self.mission, self.formula, self.grammar, o, self.progress, self.stop,
                        level=self.level)
        search.proved = self.proved
        if self.data is not None:
            restore_checkpoint(search, self.data, str(self.resume))
            self.shared.stats = self.stats = search.stats
            self.elapsed, self.data = search.elapsed, None
            self.base = self.elapsed
        search.stats, search.elapsed = self.stats, self.elapsed
        self.undecided = self.stats.undecided
        return search

    def step(self, iterations: int | None = None) -> Outcome | None:
        """Search on: to the end (``iterations`` None), or for ``iterations`` iterations at
        most and not past the end of a level. The outcome once the deepening has ended (an
        answer, every level up to the bound exhausted, a limit), else None."""
        while self.outcome is None:
            if self.search is None:
                self.search = self._start_level()
            search = self.search
            ev = self.shared.evaluator_for(search)
            left = max(self.options.time_limit - (time.perf_counter() - self.shared.session),
                       0.0)
            before = search.iterations
            out: Outcome = search.run(self.saver, left, ev, iterations)
            self.iterations += search.iterations - before
            if out.reason == "slice":
                return None
            offset = search.origin - self.shared.session + self.base
            self.history.extend((t + offset, v) for t, v in out.history)
            self.elapsed = self.base + time.perf_counter() - self.shared.session
            if out.reason == "exhausted" and self.stats.undecided == self.undecided and \
                    self.proved == self.level - 1:
                self.proved = self.level
            if out.reason != "exhausted" or self.level >= self.top:
                self.outcome = self._ended(out)
                break
            self.level += 1
            self.search = None
            if iterations is not None:
                return None
        return self.outcome

    def bound(self, out_bound: dict) -> dict:
        bound = dict(out_bound, max_leaves=self.top, level=self.level,
                     deepen=self.options.deepen)
        if self.options.deepen:
            bound["proved_up_to"] = self.proved
        return bound

    def _ended(self, out: Outcome) -> Outcome:
        return Outcome(out.answer, out.best, self.stats, self.elapsed, out.reason,
                       self.bound(out.bound), tuple(self.history))


def _turns(part: Deepening, full: Deepening, options: SearchOptions,
           shared: _Shared) -> Outcome:
    """``part`` (the paper-shaped part) and ``full`` take turns, ``options.part_slice`` and
    ``options.slice`` iterations, until one finds an answer or ``full`` ends. ``part`` is at
    most :data:`LEAD` levels ahead of ``full`` (it waits there, ``full`` takes its turns).

    An answer of ``part`` at level ``k`` is a smallest one once ``full`` has proved ``k - 1``
    leaves; until then it is held, and ``full`` goes on alone for as many iterations again as
    both have run: its own answer (of fewer leaves) or its proof of ``k - 1`` decides, else
    the held answer is the outcome, with the proof ``full`` has (``proved_up_to``). The bound
    is ``full``'s, with ``phase``: the deepening whose answer it is."""
    held: Outcome | None = None
    held_level = 0
    until = 0
    while full.outcome is None:
        if held is None and part.outcome is None and part.level <= full.level + LEAD:
            out = part.step(options.part_slice)
            if out is not None and out.answer is not None:
                held, held_level = out, part.level
                until = 2 * full.iterations + part.iterations
            elif out is not None and out.reason == "interrupted":
                break                   # Ctrl-C inside its run: the whole search stops
        if held is not None and (not options.deepen or full.proved >= held_level - 1):
            break
        if held is not None and full.iterations >= until:
            break
        full.step(options.slice)
    full_answer = full.outcome.answer if full.outcome is not None else None
    if full_answer is not None:
        answer, phase = full_answer, "full"
    elif held is not None:
        answer, phase = held.answer, "paper-shaped"
    else:
        answer, phase = None, None
    if answer is None:
        ended = full.outcome or part.outcome
        assert ended is not None
        reason, best = ended.reason, full.outcome.best if full.outcome else None
        fb = full.outcome.bound if full.outcome else full.bound(
            {"max_depth_seen": shared.stats.max_depth})
        if best is None and part.outcome is not None:
            best = part.outcome.best
    else:
        reason, best = "found", answer
        fb = full.bound({"max_depth_seen": shared.stats.max_depth}
                        if full.outcome is None else full.outcome.bound)
    bound = dict(fb, paper_shaped_level=part.level)
    if phase is not None:
        bound["phase"] = phase
    history = tuple(sorted(part.history + full.history))
    seconds = time.perf_counter() - shared.session + full.base
    return Outcome(answer, best, shared.stats, seconds, reason, bound, history)
