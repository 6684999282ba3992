"""The library entry point of synthesis: ``synthesize(mission, options) -> SynthResult``.

Runs the MCTS of :mod:`.mcts` over the mission's search grammar (by levels,
:mod:`.deepen`; or a portfolio of seeds, :mod:`.portfolio`) and, when it finds an answer,
fills the answer's dead holes minimally, drops the Fallback children no run can tick
(:func:`.space.drop_unreachable`), and re-verifies the tree (:mod:`.reverify`) with every
verification engine that is available (``explicit`` and ``symbolic``), so a wrong answer from
the search's own engine, or a wrong search shortcut, cannot be printed as correct.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .. import logic as L
from ..errors import SmtbtError
from ..mission import Mission
from ..spec import refuse_data
from ..tree import Tree, to_text
from ..verify import Verdict
from .deepen import deepen, search_grammar
from .mcts import Search, Stats
from .options import SearchOptions
from .portfolio import combined, race
from .reverify import MIN_REVERIFY, REVERIFY, REVERIFY_LIMIT, accepted, reverify
from .space import complete_minimally, drop_unreachable


@dataclass(frozen=True)
class SynthResult:
    found: bool
    tree: Tree | None                  # the answer (no holes), or None
    best: Tree | None                  # the answer, or the best open candidate
    reason: str                        # found | exhausted | time | interrupted | limit
    seconds: float
    stats: Stats
    reverified: dict[str, str] = field(default_factory=dict)   # engine -> verdict
    bound: dict = field(default_factory=dict)
    grammar: str = ""
    search_seconds: float = 0.0
    reverify_seconds: float = 0.0
    history: tuple[tuple[float, float], ...] = ()   # (seconds, best value) per new best
    seed: int | None = None            # the seed of the search that gave this result
    portfolio: tuple[dict, ...] = ()   # --jobs N: each search's seed, reason, seconds

    def to_json(self) -> dict:
        st = self.stats.as_dict()
        return {"found": self.found, "tree": to_text(self.tree) if self.tree else None,
                "best": to_text(self.best) if self.best else None, "reason": self.reason,
                "seconds": round(self.seconds, 4),
                "search_seconds": round(self.search_seconds, 4),
                "reverify_seconds": round(self.reverify_seconds, 4), "candidates": st["generated"],
                "verified": st["verified"], "calls": st["calls"], "pruned": st["pruned"],
                "stats": st, "reverified": self.reverified,
                "proved_by": [k for k, v in self.reverified.items() if v == "holds"],
                "bound": self.bound,
                "grammar": self.grammar,
                "best_history": [[round(t, 4), v] for t, v in self.history],
                "seed": self.seed, "portfolio": list(self.portfolio)}


def synthesize(mission: Mission, options: SearchOptions = SearchOptions(),
               formula: L.Formula | None = None, grammar_path: str | Path | None = None,
               progress: Callable[[Search, float], None] | None = None,
               check_answer: bool = True, checkpoint: str | Path | None = None,
               checkpoint_every: float = 5.0, resume: str | Path | None = None,
               stop: threading.Event | None = None,
               reverify_with: str = "both", jobs: int = 1) -> SynthResult:
    """Search for a tree satisfying ``formula`` (default: the mission's spec).

    ``check_answer=False`` (or ``reverify_with="none"``) skips the re-verification (benchmarks
    measure the search alone; the answer is still the search engine's verified one);
    ``reverify_with`` names the engines that re-verify: ``both``, ``explicit``, ``symbolic``,
    ``auto`` (the ``check`` default: explicit within its state budget, else symbolic; the CLI's
    default, since a symbolic proof costs ~0.5 s even on the paper's missions). ``checkpoint``: save
    the search state there every ``checkpoint_every`` seconds and when it stops without an
    answer; ``resume``: continue the search saved in that file (same mission, spec, grammar
    and options, else :class:`.checkpoint_file.CheckpointError`). ``stop``: when set, the search
    stops at the next iteration (reason ``interrupted``). ``jobs`` > 1: a portfolio of that
    many searches seeded ``options.seed`` upward (:mod:`.portfolio`); the result is the
    winner's, with its ``seed``; checkpoints are refused there.

    ``options.time_limit`` bounds this session: the search and the re-verification (each
    engine gets what is left, at least ``MIN_REVERIFY`` seconds)."""
    t_start = time.perf_counter()
    formula = formula if formula is not None else mission.spec
    refuse_data(formula, "smtbt synth")
    grammar = search_grammar(mission, options, grammar_path, formula)
    seed: int | None = options.seed
    runs: tuple[dict, ...] = ()
    if jobs > 1:
        if checkpoint is not None or resume is not None:
            raise SmtbtError("checkpoints need one search (--jobs 1): a portfolio runs "
                             f"{jobs} searches; checkpoint one of them with --seed S")
        winner, ran = race(mission, formula, options, jobs, grammar_path, stop)
        out = combined(winner, ran)      # its seconds: the portfolio's wall time
        out = dataclasses.replace(out, seconds=time.perf_counter() - t_start)
        seed = winner.seed if winner is not None else None
        runs = tuple({"seed": r.seed, "reason": r.outcome.reason,
                      "seconds": round(r.finished, 4)} for r in ran)
    else:
        out = deepen(mission, formula, grammar, options, progress, stop, checkpoint,
                     checkpoint_every, resume)
    t0 = time.perf_counter()
    tree = None
    if out.answer is not None:  # dead holes filled, then unreachable Fallback children dropped
        tree = drop_unreachable(complete_minimally(out.answer, grammar), mission)
    verdicts: dict[str, str] = {}
    found = False
    reason = out.reason
    if reverify_with not in REVERIFY:
        raise ValueError(f"reverify_with must be one of {', '.join(REVERIFY)}")
    if tree is not None and (not check_answer or reverify_with == "none"):
        found = True
    elif tree is not None:
        left = options.time_limit - (t0 - t_start)
        verdicts = reverify(mission, tree, formula,
                            min(REVERIFY_LIMIT, max(left, MIN_REVERIFY)),
                            REVERIFY[reverify_with])
        found = accepted(verdicts)
        if not found and Verdict.VIOLATED.value not in verdicts.values():
            reason = "time"        # no engine finished within the time left: not an answer
        elif not found:  # pragma: no cover - would be a bug in an engine or in the search
            reason = "answer rejected by re-verification: " + ", ".join(
                f"{k}={v}" for k, v in verdicts.items())
    reverify_seconds = time.perf_counter() - t0
    return SynthResult(found, tree if found else None, tree or out.best, reason,
                       out.seconds + reverify_seconds, out.stats, verdicts, out.bound,
                       grammar.source, out.seconds, reverify_seconds, out.history, seed,
                       runs)
