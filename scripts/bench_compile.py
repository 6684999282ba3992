#!/usr/bin/env python3
"""The BT.CPP compiler's speed: CPU seconds to compile fixed samples of random trees.

Most of the test suite's time, and of repair's and the btcpp-grammar search's, is compiling
trees, so this is the figure to watch when the compiler changes. The samples are the lockstep
tests' generators (tests/btcpp_gen.py): ``btcpp`` (the node library, depth 1-4) and ``nav2``
(nav2's nodes too), seeds 0 .. ``--trees``. Each checkout given
runs in its own process (its own ``smtbt``), ``--runs`` times; the table shows the median CPU
seconds per sample and, for every checkout after the first, the ratio to the first.

    python scripts/bench_compile.py [CHECKOUT ...] [--runs 3] [--trees 300]

With no checkout, this one. ``CHECKOUT`` is a directory with an ``smtbt`` package (a git
worktree of another commit, say).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

WORKER = r"""
import json, random, sys, time
sys.path.insert(0, "tests")
import btcpp_gen
from smtbt.errors import CompileError
from smtbt.compiler import compile_system

def sample(nav2, n):
    out = []
    for seed in range(n):
        rng = random.Random(seed)
        out.append(btcpp_gen.random_tree(rng, rng.randint(1, 4), nav2=nav2))
    return out

def timed(trees):
    t0 = time.process_time()
    refused = 0
    for tree in trees:
        try:
            compile_system(btcpp_gen.MISSION, tree)
        except CompileError:
            refused += 1
    return time.process_time() - t0, refused

n = int(sys.argv[1])
out = {}
for name, nav2 in (("btcpp", False), ("nav2", True)):
    out[name] = timed(sample(nav2, n))
print(json.dumps(out))
"""


def run(checkout: Path, trees: int) -> dict[str, tuple[float, int]]:
    got = subprocess.run([sys.executable, "-c", WORKER, str(trees)], cwd=checkout,
                         env={"PYTHONPATH": str(checkout), "PATH": "/usr/bin:/bin"},
                         capture_output=True, text=True, check=True)
    return json.loads(got.stdout)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("checkouts", nargs="*", type=Path, default=[ROOT])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--trees", type=int, default=300)
    a = ap.parse_args()
    results: dict[Path, list[dict]] = {c: [] for c in a.checkouts}
    for _ in range(a.runs):                  # interleaved, so that load hits all alike
        for c in a.checkouts:
            results[c].append(run(c.resolve(), a.trees))
    samples = list(results[a.checkouts[0]][0])
    head = f"{'checkout':40} " + " ".join(f"{s + ' s':>10} {'ratio':>6}" for s in samples)
    print(f"{a.trees} trees per sample, median CPU seconds of {a.runs} runs")
    print(head)
    first = {s: statistics.median(r[s][0] for r in results[a.checkouts[0]]) for s in samples}
    for c in a.checkouts:
        cells = []
        for s in samples:
            med = statistics.median(r[s][0] for r in results[c])
            cells.append(f"{med:10.2f} {med / first[s]:6.2f}")
        refused = {s: results[c][0][s][1] for s in samples}
        print(f"{str(c)[-40:]:40} " + " ".join(cells) + f"   refused {refused}")


if __name__ == "__main__":
    main()
