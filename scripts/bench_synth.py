#!/usr/bin/env python3
"""Benchmark of ``smtbt synth``: the paper's Table 3 beside ours, the Fig. 9 ablation, baselines.

Every run has the same time limit (``--time-limit``); figures are medians over ``--seeds`` seeds.
Sections (``--only`` picks some):

* ``table3``   ours (default profile) per mission: search wall time, candidates generated,
               verified (sent to the verifier), verifier calls, pruned; the paper's figures
               (``shared/reference/missions.md``) and the ratio paper / ours;
* ``paper``    our implementation of the paper's values (``--values paper``: V1..V4 as
               printed, every child of an expansion simulated, no inlining);
* ``ablation`` the default with each of V1..V4 disabled: speed-up = median time of ALL /
               median time without it (the paper's Fig. 9: < 1 means the value helps);
* ``baselines`` "MCTS with simulator" (values from random rollouts, no verifier pruning; the
               verifier only recognises a complete answer) and size-ordered enumeration of the
               paper's grammar with the same verifier (first satisfying tree);
* ``jobs``     leaf parallelisation, ``--workers 2`` against 1 (``SearchOptions.jobs``; ``--jobs`` is the portfolio since issue 12);
* ``engines``  the verifier's cost per call, explicit against symbolic, in the default search;
* ``reverify`` the cost of re-verifying each answer with every engine;
* ``btcpp``    the five missions re-declared under ``btcpp`` (BT.CPP's semantics) searched over
               ``grammars/btcpp.grammar`` (its default), beside the ``paper`` rows and the paper's
               grammar under ``btcpp``; and the two bundled missions that need memory or a
               decorator (``measure``, ``grasp``): solved, median search s, candidates,
               verifier calls, answer leaves, and the size proved to have no answer.

Run: ``python scripts/bench_synth.py`` (about 5 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import itertools
import statistics
import sys
import time
from pathlib import Path

from smtbt.mission_loader import load_mission
from smtbt.search.mcts import SearchOptions
from smtbt.search.reverify import reverify
from smtbt.search.synthesis import synthesize
from smtbt.search.value import Weights
from smtbt.compiler import compile_system
from smtbt.tree import leaves, to_text
from smtbt.verify import Verdict, get_engine

sys.path.insert(0, str(Path(__file__).resolve().parent))  # its sibling modules
from size_enumeration import enumerate_trees  # noqa: E402

MISSIONS = ["charge", "patrol1", "patrol2", "pickup", "alarm"]
# shared/reference/missions.md: time (s), candidates, sent to the verifier, pruned by verification
PAPER = {"charge": (173.7, 1116, 516, 79), "patrol1": (123.8, 777, 384, 57),
         "patrol2": (182.2, 1140, 557, 78), "pickup": (1101.5, 7269, 3427, 313),
         "alarm": (2534.8, 15181, 7178, 353)}
ENUM_ANCHOR = {"charge": 84, "patrol1": 504, "patrol2": 504, "pickup": 13097, "alarm": 490102}
TARGET_S = {"charge": 2, "patrol1": 2, "patrol2": 2, "pickup": 5, "alarm": 10}

PAPER_PROFILE = dict(values="paper", width=None, progress=0.0, penalty=None, inline=False)
# The paper as printed: its values, UCT c = 1, no pruning of ours, no table, no inlining.
PAPER_LITERAL = dict(PAPER_PROFILE, uct_c=1.0, refute=False, static=False, transposition=False,
                     stutter=False, cover=False, lookahead=False)
SIMULATOR = dict(values="simulator", refute=False, static=False, stutter=False, cover=False,
                 progress=0.0,
                 penalty=None)


def runs(name: str, seeds: list[int], limit: float, semantics: str | None = None,
         grammar: str | None = None, **kw) -> list[dict]:
    m = load_mission(name)
    if semantics is not None:
        m = m.with_semantics(semantics)
    out = []
    for s in seeds:
        r = synthesize(m, SearchOptions(seed=s, time_limit=limit, **kw), check_answer=False,
                       grammar_path=grammar)
        d = r.to_json()
        d["search_seconds"] = r.search_seconds
        d["leaves"] = len(list(leaves(r.tree))) if r.tree is not None else None
        out.append(d)
    return out


def med(rows: list[dict], key: str) -> float:
    return statistics.median(r[key] if key in r else r["stats"][key] for r in rows)


def table(header: list[str], rows: list[list[object]]) -> str:
    cells = [header] + [[str(c) for c in r] for r in rows]
    w = [max(len(r[i]) for r in cells) for i in range(len(header))]
    line = lambda r: "| " + " | ".join(c.rjust(w[i]) for i, c in enumerate(r)) + " |"
    return "\n".join([line(cells[0]), "|" + "|".join("-" * (x + 2) for x in w) + "|"]
                     + [line(r) for r in cells[1:]])


def solved(rows: list[dict]) -> str:
    return f"{sum(r['found'] for r in rows)}/{len(rows)}"


def time_cell(rows: list[dict], limit: float) -> str:
    t = med(rows, "search_seconds")
    return f"{t:.2f}" if sum(r["found"] for r in rows) * 2 > len(rows) else f">{limit:g}"


def section_table3(args) -> dict:
    print("\n## Table 3: the paper (PAT, 8 cores) beside ours (explicit engine, 2 cores)\n")
    res, rows = {}, []
    for name in MISSIONS:
        rs = runs(name, args.seeds, args.time_limit)
        res[name] = rs
        pt, pc, pv, pp = PAPER[name]
        v = med(rs, "verified")
        rows.append([name, solved(rs), time_cell(rs, args.time_limit), TARGET_S[name],
                     int(med(rs, "candidates")), int(v), int(med(rs, "calls")),
                     int(med(rs, "pruned_determined")), int(med(rs, "pruned_refuted")),
                     int(med(rs, "pruned_structure")), int(med(rs, "cache_hits")),
                     f"{pt:g}", pc, pv, pp, f"{pv / max(v, 1):.0f}x",
                     f"{ENUM_ANCHOR[name] / max(med(rs, 'calls'), 1):.0f}x"])
        print(f"  {name}: {[to_text_or(r) for r in rs][:1]}", file=sys.stderr)
    print(table(["mission", "solved", "s", "target s", "cand.", "verified", "calls",
                 "pr.det", "pr.hole", "pr.struct", "cache", "paper s", "paper cand.",
                 "paper verified", "paper pruned", "paper/ours verified",
                 "enum anchor/ours calls"], rows))
    return res


def to_text_or(r: dict) -> str:
    return r["tree"] or "-"


def section_paper(args) -> None:
    print("\n## The paper's values (--values paper)\n")
    print("`paper values`: V1..V4 as printed and every child of an expansion simulated, with our "
          "pruning rules; `paper literal`: also UCT c = 1 and none of our rules "
          f"({len(args.baseline_seeds)} seeds).\n")
    rows = []
    for name in MISSIONS:
        for label, kw, seeds in (("paper values", PAPER_PROFILE, args.seeds),
                                 ("paper literal", PAPER_LITERAL, args.baseline_seeds)):
            rs = runs(name, seeds, args.time_limit, **kw)
            rows.append([name, label, solved(rs), time_cell(rs, args.time_limit),
                         int(med(rs, "candidates")), int(med(rs, "verified")),
                         int(med(rs, "calls")), int(med(rs, "pruned"))])
    print(table(["mission", "profile", "solved", "s", "cand.", "verified", "calls", "pruned"],
                rows))


def section_ablation(args, base: dict | None) -> None:
    print("\n## Fig. 9 ablation: speed-up w.r.t. ALL (time ALL / time without Vi; "
          "timeouts count as the limit)\n")
    rows = []
    for name in MISSIONS:
        allr = base[name] if base else runs(name, args.seeds, args.time_limit)
        t_all = statistics.median(r["search_seconds"] for r in allr)
        row: list[object] = [name, f"{t_all:.2f}"]
        for v in ("v1", "v2", "v3", "v4"):
            rs = runs(name, args.seeds, args.time_limit, weights=Weights(**{v: 0.0}))
            t = statistics.median(r["search_seconds"] for r in rs)
            row.append(f"{t_all / t:.2f} ({solved(rs)}, {int(med(rs, 'verified'))} ver.)")
        rows.append(row)
    print(table(["mission", "ALL s", "no V1", "no V2", "no V3", "no V4"], rows))


def enumeration(name: str, limit: float) -> tuple[int, float, str | None]:
    m = load_mission(name)
    check = get_engine("explicit")
    t0 = time.perf_counter()
    n_checks, memo = 0, {}
    for n in itertools.count(1):
        for t in enumerate_trees(m, n, memo):
            if time.perf_counter() - t0 > limit:
                return n_checks, time.perf_counter() - t0, None
            n_checks += 1
            if check(compile_system(m, t), m.spec).verdict is Verdict.HOLDS:
                return n_checks, time.perf_counter() - t0, to_text(t)


def section_baselines(args, base: dict | None) -> None:
    print(f"\n## Baselines under the same limit ({args.time_limit:g} s per run)\n")
    rows = []
    for name in MISSIONS:
        ours = base[name] if base else runs(name, args.seeds, args.time_limit)
        sim = runs(name, args.baseline_seeds, args.time_limit, **SIMULATOR)
        n, secs, tree = enumeration(name, args.time_limit)
        rows.append([name, f"{solved(ours)} {time_cell(ours, args.time_limit)} s "
                           f"{int(med(ours, 'calls'))} calls",
                     f"{solved(sim)} {time_cell(sim, args.time_limit)} s "
                     f"{int(med(sim, 'candidates'))} cand.",
                     f"{'found' if tree else 'none'} {secs:.2f} s {n} checks",
                     ENUM_ANCHOR[name]])
    print(table(["mission", "ours (default)", "MCTS with simulator",
                 "size-ordered enumeration", "enum. anchor (missions.md)"], rows))


def section_jobs(args) -> None:
    print("\n## Leaf parallelisation: --workers 2 against --workers 1 (median search s)\n")
    print("`all children`: every child of an expansion simulated in one batch (the paper's "
          "scheme, width=None), so the two runs do the same search; `default`: one child per "
          "visit with 1 job, J children per visit (--width J) with J jobs, which changes the "
          "search (the search never depends on --workers alone).\n")
    rows = []
    for name in ("pickup", "alarm"):
        for label, kw in (("all children", dict(width=None)), ("default", {})):
            one = runs(name, args.seeds, args.time_limit, **kw)
            two = runs(name, args.seeds, args.time_limit, jobs=2,
                       **(kw or dict(width=2)))
            rows.append([name, label, f"{solved(one)} {time_cell(one, args.time_limit)}",
                         f"{solved(two)} {time_cell(two, args.time_limit)}",
                         int(med(one, "verified")), int(med(two, "verified"))])
    print(table(["mission", "scheme", "jobs 1: solved, s", "jobs 2: solved, s",
                 "verified (1)", "verified (2)"], rows))


def section_engines(args) -> None:
    print("\n## Verifier cost per call inside the search (default profile, seed 1)\n")
    rows = []
    for name in ("charge", "pickup"):
        for engine in ("explicit", "symbolic"):
            rs = runs(name, [1], max(args.time_limit, 30), engine=engine)
            r = rs[0]
            st = r["stats"]
            rows.append([name, engine, solved(rs), f"{r['search_seconds']:.2f}", st["calls"],
                         f"{1000 * st['verifier_seconds'] / max(st['calls'], 1):.2f}"])
    print(table(["mission", "engine", "solved", "search s", "calls", "ms per call"], rows))


def section_reverify(args, base: dict | None) -> None:
    print("\n## Re-verification of each answer (seed 1) by every engine\n")
    rows = []
    for name in MISSIONS:
        rs = base[name] if base else runs(name, [1], args.time_limit)
        text = rs[0]["tree"]
        if not text:
            continue
        from smtbt.syntax.bt import parse_tree
        m = load_mission(name)
        t0 = time.perf_counter()
        v = reverify(m, parse_tree(text), m.spec)
        rows.append([name, text, ", ".join(f"{k} {x}" for k, x in v.items()),
                     f"{time.perf_counter() - t0:.2f}"])
    print(table(["mission", "answer (seed 1)", "verdicts", "s"], rows))


BTCPP_MISSIONS = ["measure", "grasp"]
PAPER_GRAMMAR = str(Path(__file__).resolve().parents[1] / "grammars" / "paper.grammar")


def section_btcpp(args, base: dict | None) -> None:
    print(f"\n## Synthesis over the BT.CPP library ({len(args.seeds)} seeds, "
          f"{args.time_limit:g} s per run, medians)\n")
    print("`paper`: the paper's semantics and grammar (Table 3's runs); `btcpp, paper.grammar`: "
          "BT.CPP's semantics (-> and ? are ReactiveSequence and ReactiveFallback) over the "
          "paper's grammar; `btcpp`: BT.CPP's semantics over grammars/btcpp.grammar, the "
          "default. `no answer <= k`: every run exhausted the trees of k leaves.\n")
    rows = []
    for name in MISSIONS + BTCPP_MISSIONS:
        variants = [("btcpp", "btcpp.grammar", dict(semantics="btcpp"))]
        if name in MISSIONS:
            variants = [("paper", "paper.grammar", {}),
                        ("btcpp", "paper.grammar", dict(semantics="btcpp",
                                                        grammar=PAPER_GRAMMAR))] + variants
        for sem, gname, kw in variants:
            rs = (base[name] if base and sem == "paper" and name in base
                  else runs(name, args.seeds, args.time_limit, **kw))
            found = [r for r in rs if r["found"]]
            size = statistics.median(r["leaves"] for r in found) if found else "-"
            proved = min((r["bound"].get("proved_up_to") or 0) for r in rs)
            answer = found[0]["tree"] if found else f"no answer <= {proved}"
            rows.append([name, sem, gname, solved(rs), time_cell(rs, args.time_limit),
                         int(med(rs, "candidates")), int(med(rs, "verified")),
                         int(med(rs, "calls")), size, answer])
            print(f"  {name} {sem} {gname}: {answer}", file=sys.stderr)
    print(table(["mission", "semantics", "grammar", "solved", "s", "cand.", "verified",
                 "calls", "leaves", "answer (first seed that found one)"], rows))
    # issue 21 item 5: each of the two changes alone, on alarm (--baseline-seeds seeds)
    rows = []
    for label, kw in (("both (default)", {}), ("no split", dict(split=False)),
                      ("no turns", dict(phases=False))):
        rs = runs("alarm", args.baseline_seeds, args.time_limit, semantics="btcpp", **kw)
        proved = min((r["bound"].get("proved_up_to") or 0) for r in rs)
        phases = sorted({r["bound"].get("phase", "one deepening") for r in rs if r["found"]})
        rows.append(["alarm", label, solved(rs), time_cell(rs, args.time_limit),
                     int(med(rs, "candidates")), int(med(rs, "verified")), proved,
                     ", ".join(phases) or "-"])
    print("\nalarm over btcpp.grammar: the cover rule's split on constant conditions and the "
          "paper-shaped part in turns, each alone\n")
    print(table(["mission", "search", "solved", "s", "cand.", "verified", "proved <=",
                 "answer from"], rows))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--baseline-seeds", type=int, default=3)
    p.add_argument("--time-limit", type=float, default=10.0)
    p.add_argument("--only", nargs="*", default=["table3", "paper", "ablation", "baselines",
                                                 "jobs", "engines", "reverify", "btcpp"])
    args = p.parse_args()
    args.seeds = list(range(1, args.seeds + 1))
    args.baseline_seeds = list(range(1, args.baseline_seeds + 1))
    t0 = time.perf_counter()
    print(f"# bench_synth: seeds {args.seeds}, {args.time_limit:g} s per run, "
          f"defaults {SearchOptions()}")
    base = section_table3(args) if "table3" in args.only else None
    if "paper" in args.only:
        section_paper(args)
    if "ablation" in args.only:
        section_ablation(args, base)
    if "baselines" in args.only:
        section_baselines(args, base)
    if "jobs" in args.only:
        section_jobs(args)
    if "engines" in args.only:
        section_engines(args)
    if "reverify" in args.only:
        section_reverify(args, base)
    if "btcpp" in args.only:
        section_btcpp(args, base)
    print(f"\n(total bench time {time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
