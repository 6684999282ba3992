"""Benchmark one check per bundled mission: the explicit engine in-process beside Spin end to end.

For each mission's paper tree (``tests/catalog.py``, the first tree of each mission) and two
specs, the mission's spec (holds) and ``G !A_s`` for the tree's first action (violated), it
prints the median over ``--runs`` runs of

* one explicit check in-process (a freshly compiled system every run, nothing cached), and
* Spin end to end on the same check: Promela export, ``spin -a``, gcc (the oracle's flags,
  ``tests/spin_oracle.py``) and ``./pan -a``, timed as one wall-clock interval,

and the number of reachable states (the explicit engine's count). The mission's negated spec is
not timed with Spin: Spin's own LTL translation of it runs for minutes on alarm and patrol2.

Usage: ``python scripts/bench_check.py [--runs N] [--no-spin]``
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from catalog import PAPER_TREES  # noqa: E402
from smtbt import logic as L  # noqa: E402
from smtbt.export.promela import to_promela  # noqa: E402
from smtbt.mission import load_mission  # noqa: E402
from smtbt.spec import parse_spec  # noqa: E402
from smtbt.syntax.bt import parse_tree  # noqa: E402
from smtbt.system import compile_system  # noqa: E402
from smtbt.tree import Leaf, Node, Tree  # noqa: E402
from smtbt.verify import Verdict, check  # noqa: E402


def first_action(tree: Tree, mission) -> str:
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            stack.extend(reversed(t.children))
        elif isinstance(t, Leaf) and mission.is_action(t.name):
            return t.name
    raise ValueError("the tree has no action")


def explicit_time(mission, tree: Tree, formula: L.Formula, runs: int) -> tuple[float, Verdict, int]:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        r = check(compile_system(mission, tree), formula, "explicit")
        times.append(time.perf_counter() - t0)
    return statistics.median(times), r.verdict, r.stats.get("states", 0)


def spin_time(mission, tree: Tree, formula: L.Formula, runs: int) -> tuple[float, bool]:
    from spin_oracle import compile_model, run_claim

    times = []
    holds = None
    for _ in range(runs):
        with tempfile.TemporaryDirectory(prefix="smtbt-bench-") as d:
            t0 = time.perf_counter()
            model = to_promela(compile_system(mission, tree), {"p": formula})
            compile_model(model, Path(d))
            holds = run_claim(Path(d), "p")
            times.append(time.perf_counter() - t0)
    assert holds is not None
    return statistics.median(times), holds


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs per measurement (median)")
    ap.add_argument("--no-spin", action="store_true", help="skip the Spin columns")
    args = ap.parse_args(argv)
    use_spin = not args.no_spin
    if use_spin:
        from spin_oracle import spin_available
        use_spin = spin_available()

    head = ["mission", "states", "spec", "explicit ms", "spin s", "G !A_s", "explicit ms",
            "spin s"]
    rows = []
    for name, trees in PAPER_TREES.items():
        m = load_mission(name)
        tree = parse_tree(trees[0])
        violated = parse_spec(f"G !{first_action(tree, m)}_s", m)
        row = [name]
        for k, f in enumerate((m.spec, violated)):
            secs, verdict, states = explicit_time(m, tree, f, args.runs)
            if k == 0:
                row.append(str(states))
            row += [verdict.value, f"{secs * 1000:.2f}"]
            if use_spin:
                ssecs, holds = spin_time(m, tree, f, args.runs)
                if holds != (verdict is Verdict.HOLDS):
                    raise SystemExit(f"{name}: Spin and the explicit engine disagree on "
                                     f"{L.to_text(f)}")
                row.append(f"{ssecs:.2f}")
            else:
                row.append("-")
        rows.append(row)
    widths = [max(len(r[i]) for r in [head] + rows) for i in range(len(head))]
    print(f"median of {args.runs} runs; Spin = export + spin -a + gcc + pan, wall clock")
    print("| " + " | ".join(h.ljust(w) for h, w in zip(head, widths)) + " |")
    print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    for r in rows:
        print("| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
