"""``smtbt synth``: search for a BT that provably satisfies the mission's spec (issue 4).

A thin layer over :func:`smtbt.search.synthesis.synthesize`: options in, the tree and the
statistics out (text or one JSON object). Exit status 0 with an answer, 1 without one (time
or candidate limit, space exhausted, SIGINT/SIGTERM), 2 on bad input (including an unusable
checkpoint). Checkpoints, limits and the dask backend: ``docs/robustness.md`` (issue 6).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import threading
from typing import TYPE_CHECKING

from ..search.options import SearchOptions
from ..search.value import Weights
from ..result_text import count
from ..tree import to_text
from ..verify import BASE_ENGINES

if TYPE_CHECKING:   # the search is imported when synth runs, not when the parser is built
    from ..search.mcts import Search
    from ..search.synthesis import SynthResult
from .arguments import (SPEC_AT, add_mission_arg, add_time_limit_arg, file_name, finite_float,
                        positive_float, positive_int)
from .inputs import mission_of, spec_arg
from .signals import PlainLines, stop_on_signals

DEFAULTS = SearchOptions()


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("synth", help="synthesize a tree that satisfies the mission's spec",
                       description="Grammar-based MCTS with verifier feedback (Hong et al., "
                                   "section 4.2). Exit status: 0 found, 1 not found, "
                                   "2 bad input, 4 a time or memory limit stopped a phase "
                                   "(one line says which).")
    add_mission_arg(p)
    p.add_argument("--seed", type=int, default=DEFAULTS.seed, help="random seed (ties)")
    add_time_limit_arg(p, DEFAULTS.time_limit, what="stop")
    p.add_argument("--jobs", type=_jobs, default=1, metavar="N",
                   help="a portfolio of N searches seeded --seed, --seed+1, ... in parallel "
                        "processes; the first proven answer wins and its seed is printed "
                        "(0 = one per core; default 1: see docs/synthesis.md)")
    p.add_argument("--workers", type=_jobs, default=DEFAULTS.jobs, metavar="W",
                   help="leaf parallelism inside one search: W worker processes (or the "
                        "dask workers, --backend dask) simulate the children of a visit; "
                        f"0 = all cores (default {DEFAULTS.jobs})")
    p.add_argument("--engine", default=DEFAULTS.engine, choices=BASE_ENGINES,
                   help=f"verifier used by the search (default {DEFAULTS.engine}: the faster "
                        "per call on these systems); the answer is then re-verified as "
                        "--reverify says")
    p.add_argument("--max-leaves", type=positive_int, default=DEFAULTS.max_leaves, metavar="K",
                   help="size bound of the search space: trees of 1, 2, ... K leaves are "
                        "searched in turn (iterative deepening), so an answer is a smallest "
                        f"one (default {DEFAULTS.max_leaves})")
    p.add_argument("--no-deepen", dest="deepen", action="store_false",
                   help="search the trees of up to --max-leaves leaves at once (no "
                        "deepening: answers need not be the smallest)")
    p.add_argument("--values", default=DEFAULTS.values, choices=("default", "paper"),
                   help="value profile: 'paper' = the paper's V1..V4 exactly, every child of "
                        "an expansion simulated")
    p.add_argument("--uct-c", type=finite_float, default=DEFAULTS.uct_c, metavar="C",
                   help=f"UCT exploration constant (default {DEFAULTS.uct_c:g})")
    p.add_argument("--disable", action="append", default=[], metavar="V",
                   choices=("v1", "v2", "v3", "v4"), help="disable one value (ablation)")
    p.add_argument("--grammar", metavar="FILE", type=file_name, help="search grammar file (default: the "
                                                     "mission's, else grammars/btcpp.grammar "
                                                     "or, for a paper mission, grammars/paper.grammar)")
    p.add_argument("--spec", metavar="LTL", help="synthesize for this formula instead of the "
                                                 "mission's spec; " + SPEC_AT)
    p.add_argument("--width", type=_width, default=DEFAULTS.width, metavar="N|all",
                   help="children simulated per visit (default 1: progressive widening; "
                        "'all': every child of an expansion, the paper's scheme). The batch is "
                        "what --workers share; the search does not depend on --workers")
    p.add_argument("--max-candidates", type=positive_int, default=None, metavar="N",
                   help="stop after N generated candidates (deterministic, unlike time)")
    p.add_argument("--solver-timeout", type=positive_float, default=None, metavar="SEC",
                   help="seconds per Z3 query of the symbolic engine")
    p.add_argument("--max-states", type=positive_int, default=DEFAULTS.max_states, metavar="N",
                   help="explicit engine: states per check before it says unknown "
                        f"(default {DEFAULTS.max_states})")
    p.add_argument("--checkpoint", metavar="FILE", type=file_name,
                   help="save the search state to FILE (atomically) every few seconds and "
                        "on SIGINT/SIGTERM; see docs/robustness.md")
    p.add_argument("--checkpoint-every", type=positive_float, default=5.0, metavar="SEC",
                   help="seconds between checkpoints (default 5)")
    p.add_argument("--resume", metavar="FILE", type=file_name,
                   help="continue the search saved in FILE (same mission and options) and keep "
                        "saving to it (unless --checkpoint); --time-limit is then the time "
                        "of this session")
    p.add_argument("--backend", choices=("local", "dask"), default=DEFAULTS.backend,
                   help="where --workers run: local processes (loky, default) or a dask "
                        "scheduler (--scheduler; needs smtbt[dask])")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="dask scheduler address, tcp://HOST:PORT or tls://HOST:PORT (TLS from "
                        "Dask's own configuration, docs/robustness.md)")
    p.add_argument("--reverify", choices=("auto", "both", *BASE_ENGINES, "none"),
                   default="auto", help="engines that re-verify the answer within what is "
                                        "left of --time-limit (default auto: as 'smtbt check', "
                                        "explicit within its state budget, else symbolic; "
                                        "both: explicit and a symbolic proof; none: trust the "
                                        "search's own verdict)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--out", metavar="FILE", type=file_name,
                   help="write the tree to FILE (.bt, .xml, .py, .dot, .svg, .png)")
    p.add_argument("--report", metavar="FILE", type=file_name,
                   help="write a self-contained HTML report to FILE (no network needed): the "
                        "answer, the search statistics and a plot of the best value over time")
    p.set_defaults(run=run)


def options_from(args: argparse.Namespace) -> SearchOptions:
    import os
    from ..errors import SmtbtError
    jobs = args.workers if args.workers > 0 else (os.cpu_count() or 1)
    if args.backend == "dask" and not args.scheduler:
        raise SmtbtError("--backend dask needs --scheduler tcp://HOST:PORT (or tls://...)")
    if args.scheduler and args.backend != "dask":
        raise SmtbtError("--scheduler is for --backend dask")
    w = Weights(**{v: 0.0 for v in args.disable})
    common = dict(seed=args.seed, time_limit=args.time_limit, jobs=jobs, engine=args.engine,
                  max_leaves=args.max_leaves, weights=w, uct_c=args.uct_c,
                  max_candidates=args.max_candidates, solver_timeout=args.solver_timeout,
                  max_states=args.max_states, backend=args.backend, scheduler=args.scheduler,
                  deepen=args.deepen)
    if args.values == "paper":
        return SearchOptions(values="paper", width=None, progress=0.0, penalty=None,
                             inline=False, **common)
    return SearchOptions(width=args.width, **common)


def run(args: argparse.Namespace) -> int:
    from ..limits import phase
    budget = getattr(args, "budget", None)
    mission = mission_of(args)
    formula = None
    if args.spec:
        from ..spec import parse_spec
        with phase(budget, "reading the spec"):
            text, source = spec_arg(args.spec, mission)
            formula = parse_spec(text, mission, source or "--spec")
    from ..search.impossible import impossible_goal
    impossible = impossible_goal(mission, formula)
    if impossible is not None:      # no search could find one: say why, at once
        return _say_impossible(args, mission.name, impossible)
    options = options_from(args)
    if budget is not None and budget.deadline is not None:   # reading took its part
        options = dataclasses.replace(options, time_limit=max(budget.remaining(), 0.001))
    from ..search.synthesis import synthesize
    if args.report is not None:
        from ..export.html_report import check_target
        check_target(args.report)       # before the search, not after it
    tty = sys.stderr.isatty()
    lines = None if tty else PlainLines("synth")    # a log: a plain line every 10 s
    stop = threading.Event()
    seen: list = []

    def progress(search: Search, seconds: float) -> None:
        seen[:] = [search]
        if tty:
            _progress(search, seconds)
        elif lines is not None:
            lines(lambda: _plain_counts(search))
    with stop_on_signals(stop), phase(budget, "synthesizing",
                                      lambda: _plain_counts(seen[0]) if seen else ""):
        result = synthesize(mission, options, formula, args.grammar,
                            progress=progress,
                            checkpoint=args.checkpoint or args.resume,
                            checkpoint_every=args.checkpoint_every, resume=args.resume,
                            stop=stop, reverify_with=args.reverify,
                            jobs=_portfolio_jobs(args))
    if tty:
        sys.stderr.write("\r\033[K")
    if args.out and result.tree is not None:
        from ..export.files import write_tree
        for w in write_tree(args.out, mission, result.tree, formula):
            print(f"smtbt: warning: {w}", file=sys.stderr)
    if getattr(args, "report", None) is not None:
        _write_report(args.report, mission, formula, result)
    if args.json:
        out = {"mission": mission.name}
        out.update(result.to_json())
        print(json.dumps(out))
    else:
        print(_text(mission.name, result))
    return 0 if result.found else 1


def _say_impossible(args: argparse.Namespace, name: str, impossible) -> int:
    """No tree can satisfy the spec (:mod:`smtbt.search.impossible`): exit status 1 (not
    found), with the reason, and no search."""
    if args.json:
        print(json.dumps({"mission": name, "found": False, "reason": "impossible",
                          "impossible": impossible.to_json()}))
    else:
        print(f"# no tree found for {name}: {impossible.text}; nothing was searched (make the "
              f"goal reachable in the mission, or check another spec)")
    return 1


def _write_report(path: str, mission, formula, result: SynthResult) -> None:
    from ..export.html_report import synth_report, write_report
    from ..compiler import compile_system
    system = compile_system(mission, result.tree) if result.tree is not None else None
    write_report(path, synth_report(mission.name, mission.semantics,
                                    formula if formula is not None else mission.spec, result,
                                    system))


def _plain_counts(search: Search) -> str:
    """How far the search got, in words for people (no search internals)."""
    st = search.stats
    return (f"{count(st.generated, 'candidate tree')} built, {st.verified} verified, "
            f"{st.pruned} ruled out")


def _progress(search: Search, seconds: float) -> None:
    sys.stderr.write(f"\r\033[Ksynth: {seconds:6.1f} s  {_plain_counts(search)}")
    sys.stderr.flush()


def _text(name: str, r: SynthResult) -> str:
    st = r.stats
    lines = []
    if r.found and r.tree is not None:
        lines.append(to_text(r.tree))
        lines.append(f"# found for {name} in {r.seconds:.2f} s (search {r.search_seconds:.2f} s, "
                     f"re-verification {r.reverify_seconds:.2f} s); "
                     + ("re-verified: " + ", ".join(f"{k} {v}" for k, v in r.reverified.items())
                        if r.reverified else "not re-verified (--reverify none)"))
        proved = r.bound.get("proved_up_to")
        if r.bound.get("deepen") and proved is not None and proved >= 1:
            lines.append(f"# smallest: no tree of at most {_leaves(proved)} satisfies the spec "
                         "(searched through)")
    else:
        why = {"time": "time limit reached", "exhausted": "search space exhausted",
               "interrupted": "interrupted (checkpoint saved if --checkpoint)",
               "limit": "candidate limit reached (--max-candidates)"}.get(
            r.reason, r.reason)
        lines.append(f"# no tree found for {name}: {why} after {r.seconds:.2f} s")
        k = r.bound.get("max_leaves")
        proved = r.bound.get("proved_up_to")
        level = r.bound.get("level", k)
        if r.reason == "exhausted" and k is not None and (proved == k or
                                                          not r.bound.get("deepen")):
            lines.append(f"# no tree of at most {_leaves(k)} satisfies the spec: try "
                         f"--max-leaves {k + 1}")
        elif r.reason == "exhausted" and k is not None:
            lines.append(f"# every tree of at most {_leaves(k)} was looked at, but the engine "
                         f"could not decide some (undecided: {st.undecided}); no tree of at "
                         f"most {_leaves(proved)} satisfies the spec")
        elif k is not None and proved is not None and proved >= 1:
            lines.append(f"# no tree of at most {_leaves(proved)} satisfies the spec (searched "
                         f"through); the trees of {_leaves(level)} were not all looked at: more "
                         "--time-limit, or --jobs N to race N seeds")
        elif r.reason == "time" and k is not None:
            lines.append(f"# the space of trees up to {_leaves(level)} was not searched to the "
                         f"end: more --time-limit, or a smaller --max-leaves to search it "
                         "through")
        if r.best is not None:
            lines.append(_best_line(r.best))
    lines.append(f"# tried {count(st.generated, 'candidate')} (trees, some still with open "
                 f"places); {st.verified} went to the model checker ({count(st.calls, 'check')}, "
                 f"{st.verifier_seconds:.2f} s)")
    lines.append(f"# ruled out: {count(st.pruned_determined, 'complete tree')} that break"
                 f"{'s' if st.pruned_determined == 1 else ''} the spec, "
                 f"{count(st.pruned_refuted, 'unfinished tree')} that break"
                 f"{'s' if st.pruned_refuted == 1 else ''} it however "
                 f"{'it is' if st.pruned_refuted == 1 else 'they are'} completed, "
                 f"{st.pruned_structure} by their shape alone; {st.cache_hits} seen before")
    lines.append(f"# looked at trees of at most "
                 f"{_leaves(r.bound.get('level', r.bound.get('max_leaves')))} "
                 f"(--max-leaves {r.bound.get('max_leaves')}), grown in up to "
                 f"{count(r.bound.get('max_depth_seen'), 'step')} from "
                 f"{r.grammar.replace(' (inlined)', '')}")
    if r.portfolio:
        won = (f"seed {r.seed} won (alone: --seed {r.seed} --jobs 1 gives this tree)"
               if r.seed is not None else "no seed found an answer")
        lines.append(f"# portfolio of {len(r.portfolio)} searches (seeds "
                     f"{min(x['seed'] for x in r.portfolio)}..."
                     f"{max(x['seed'] for x in r.portfolio)}): {won}; the counters are the "
                     "winner's" if r.seed is not None else
                     f"# portfolio of {len(r.portfolio)} searches: {won}")
    return "\n".join(lines)


def _best_line(best) -> str:
    """The best candidate, its open places (the grammar's ``<Root>``...) written ``...``."""
    import re
    text, holes = re.subn(r"<[A-Za-z_][A-Za-z0-9_]*>", "...", to_text(best))
    return f"# best candidate: {text}" + (
        f" (... : {'a part' if holes == 1 else 'parts'} the search had not chosen yet)"
        if holes else "")


def _leaves(n: int | None) -> str:
    return count(n, "leaf", "leaves")  # type: ignore[arg-type]


def _jobs(text: str) -> int:
    """0 (one per core) to MAX_JOBS."""
    from ..search.portfolio import MAX_JOBS
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if not 0 <= n <= MAX_JOBS:
        raise argparse.ArgumentTypeError(f"must be 0 (all cores) to {MAX_JOBS}, not {n}")
    return n


def _portfolio_jobs(args: argparse.Namespace) -> int:
    import os
    from ..errors import SmtbtError
    n = args.jobs if args.jobs > 0 else (os.cpu_count() or 1)
    if n > 1 and (args.checkpoint or args.resume):
        raise SmtbtError("--checkpoint/--resume need --jobs 1: a portfolio runs several "
                         "searches (checkpoint one of them with --seed S)")
    if n > 1 and (args.workers != 1 or args.backend != "local"):
        raise SmtbtError("--jobs N (a portfolio) runs each search in one process: "
                         "--workers and --backend dask need --jobs 1")
    return n


def _width(text: str) -> int | None:
    return None if text == "all" else positive_int(text)
