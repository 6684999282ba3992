"""Benchmark the verification engines; prints two tables (docs/engines.md shows them).

1. Per paper mission (its synthesized tree): the median in-process time of a proof (the
   mission's spec, which holds) and of a refutation (``G !A_s`` for the tree's first action,
   violated) with the explicit and the symbolic engine, and Spin's end-to-end time (Promela
   export, ``spin -a``, gcc, pan) on the same checks when ``tests/spin_oracle.py`` and Spin
   are there.
2. A scaling family, patrol over K positions (K = 2..12): conditions ``At1..AtK``, actions
   ``Goto1..GotoK`` (each sets its own position and clears the others), the tree
   ``(-> (? At1 Goto1) ... (? AtK GotoK))``; the refutation is ``G !GotoK_s`` (its shortest
   lasso grows linearly in K), the proof ``G F Goto1_s & ... & G F GotoK_s``. Every action
   carries a running counter (0..2), so the reachable state space grows geometrically in K.
   The explicit engine runs under ``Options(max_states=...)`` and a time limit and gives up
   cleanly (UNKNOWN) when it runs out.

Every engine gets a freshly compiled system per run (no result cache); the symbolic engine
keeps its per-mission LTL templates, as it does inside the synthesizer.

Usage: ``python scripts/bench_verify.py [--runs N] [--kmax K] [--limit SEC] [--no-spin]``
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from smtbt.mission import Mission, load_mission, parse_mission  # noqa: E402
from smtbt.spec import parse_spec  # noqa: E402
from smtbt.syntax.bt import parse_tree  # noqa: E402
from smtbt.system import compile_system  # noqa: E402
from smtbt.tree import Tree, leaf_names  # noqa: E402
from smtbt.verify import Options, Result, check  # noqa: E402

PAPER = {
    "charge": "(? (-> LowBattery GotoRechargingPos) GotoDestination)",
    "patrol1": "(-> (-> GotoC GotoB) GotoA)",
    "patrol2": "(-> (-> GotoA GotoB) GotoC)",
    "pickup": "(? Place (-> GotoA (-> Pickup GotoB)))",
    "alarm": "(? (-> (-> GotoB (-> Alarm GotoA)) DoTaskA) DoTaskB)",
}


def timed(mission: Mission, tree: Tree, formula, engine: str, options: Options,
          runs: int) -> tuple[float, Result]:
    times, result = [], None
    for _ in range(runs):
        system = compile_system(mission, tree)
        t0 = time.perf_counter()
        result = check(system, formula, engine, options)
        times.append(time.perf_counter() - t0)
    assert result is not None
    return statistics.median(times), result


def spin_time(mission: Mission, tree: Tree, formula, runs: int) -> str:
    try:
        from spin_oracle import spin_available, spin_verdicts
    except Exception:  # noqa: BLE001 - the oracle is optional here
        return "n/a"
    if not spin_available():
        return "n/a"
    times, verdict = [], None
    for _ in range(runs):
        system = compile_system(mission, tree)
        t0 = time.perf_counter()
        verdict = spin_verdicts(system, {"p": formula})["p"]
        times.append(time.perf_counter() - t0)
    return f"{statistics.median(times) * 1000:.0f} ({'holds' if verdict else 'violated'})"


def cell(seconds: float, r: Result) -> str:
    v = {"holds": "H", "violated": "V", "unknown": "?"}[r.verdict.value]
    return f"{seconds * 1000:.1f} {v}"


def paper_table(runs: int, use_spin: bool, limit: float) -> None:
    print("## Paper missions (median ms of", runs, "runs; H holds, V violated, ? unknown)")
    print()
    print("| mission | explicit prove | symbolic prove (method) | explicit refute "
          "| symbolic refute (cex length) | Spin prove | Spin refute |")
    print("|---|---|---|---|---|---|---|")
    for name, text in PAPER.items():
        m = load_mission(name)
        tree = parse_tree(text)
        first = next(n for n in sorted(leaf_names(tree)) if m.is_action(n))
        refute = parse_spec(f"G !{first}_s", m)
        opts = Options(time_limit=limit)
        ep, epr = timed(m, tree, m.spec, "explicit", opts, runs)
        sp, spr = timed(m, tree, m.spec, "symbolic", opts, runs)
        er, err = timed(m, tree, refute, "explicit", opts, runs)
        sr, srr = timed(m, tree, refute, "symbolic", opts, runs)
        spin_p = spin_time(m, tree, m.spec, runs) if use_spin else "skipped"
        spin_r = spin_time(m, tree, refute, runs) if use_spin else "skipped"
        print(f"| {name} | {cell(ep, epr)} | {cell(sp, spr)} ({spr.method}) | {cell(er, err)} "
              f"| {cell(sr, srr)} ({srr.length}) | {spin_p} | {spin_r} |", flush=True)
    print()


def patrol(k: int) -> tuple[Mission, Tree, object, object]:
    conds = [f"At{i}" for i in range(1, k + 1)]
    lines = [f'name = "patrol{k}"', f"conditions = {conds!r}".replace("'", '"'),
             'spec = "true"', "[init]"] + [f"{c} = false" for c in conds]
    for i in range(1, k + 1):
        res = [f"At{i}"] + [f"!At{j}" for j in range(1, k + 1) if j != i]
        lines += [f"[actions.Goto{i}]", f"results = {res!r}".replace("'", '"')]
    m = parse_mission("\n".join(lines), f"<patrol{k}>")
    tree = parse_tree("(-> " + " ".join(f"(? At{i} Goto{i})" for i in range(1, k + 1)) + ")")
    prove = parse_spec(" & ".join(f"G F Goto{i}_s" for i in range(1, k + 1)), m)
    refute = parse_spec(f"G !Goto{k}_s", m)
    return m, tree, prove, refute


def scaling_table(kmax: int, runs: int, limit: float, max_states: int) -> None:
    print(f"## Scaling: patrol over K positions (median ms of {runs} runs; time limit "
          f"{limit:.0f} s, explicit max_states {max_states})")
    print()
    print("| K | explicit states | explicit refute | symbolic refute (cex, vars, clauses) "
          "| explicit prove | symbolic prove (method) |")
    print("|---|---|---|---|---|---|")
    for k in range(2, kmax + 1):
        m, tree, prove, refute = patrol(k)
        opts = Options(time_limit=limit, max_states=max_states)
        er, err = timed(m, tree, refute, "explicit", opts, runs)
        sr, srr = timed(m, tree, refute, "symbolic", opts, runs)
        ep, epr = timed(m, tree, prove, "explicit", opts, 1)
        sp, spr = timed(m, tree, prove, "symbolic", opts, 1)
        states = err.stats.get("states", "> limit")
        st = srr.stats
        print(f"| {k} | {states} | {cell(er, err)} | {cell(sr, srr)} ({srr.length}, "
              f"{st.get('variables')}, {st.get('clauses')}) | {cell(ep, epr)} "
              f"| {cell(sp, spr)} ({spr.method}) |", flush=True)
    print()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--kmax", type=int, default=12)
    ap.add_argument("--limit", type=float, default=30.0, help="seconds per check")
    ap.add_argument("--max-states", type=int, default=300_000)
    ap.add_argument("--no-spin", action="store_true")
    args = ap.parse_args()
    paper_table(args.runs, not args.no_spin, args.limit)
    scaling_table(args.kmax, max(1, args.runs // 2), args.limit, args.max_states)


if __name__ == "__main__":
    main()
