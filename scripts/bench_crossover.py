#!/usr/bin/env python3
"""Where the symbolic engine overtakes the explicit one as a state space grows (issue 21,
item 4): explicit and symbolic side by side on three families that grow, and the first size
at which symbolic is faster from there on.

The families are the ones the other benchmarks use, not new ones:

* ``counter``  a count's range: ``RecoveryNode number_of_retries=N`` over two ``may_fail``
  actions (``tests/counters_family.py``, tree ``recovery``; root events, the run stops at the
  completion), spec ``F (root_s | root_f)`` (holds: the retries run out);
* ``data``     a data variable's domain: ``(Sequence (Script code="n := n < HI ? n + 1 :
  n - HI") Act)`` over ``n`` in 0..HI from ``init = 0`` (``scripts/bench_data.py``; from
  any start the symbolic engine's initial condition lists every value and it does not
  overtake, docs/engines.md), spec ``G {n <= HI}`` (holds);
* ``volatile`` K volatile conditions read every tick: ``sensors-K``, ``(? S1 ... SK Work)``
  (``scripts/bench_fairness.py``), its two specs (hold; the second under a fairness
  assumption).

Each cell: the check alone (``smtbt.verify.check``, the compile before the clock starts, a
fresh system per run so no cache carries over), median of ``--runs``; a run that ends
UNKNOWN (the ``--time-limit``) is not repeated, and once an engine ran out of time on a
family it is not run on the family's larger sizes (``-``). "overtakes": the first size from
which symbolic is faster at every larger size measured.

    PYTHONPATH=. python scripts/bench_crossover.py [--runs 3] [--time-limit 10]
                                                   [--families counter,data,volatile]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "scripts"))

import bench_data as D  # noqa: E402
import bench_fairness as FA  # noqa: E402
import counters_family as C  # noqa: E402
from smtbt.compiler import compile_system  # noqa: E402
from smtbt.mission_loader import parse_mission  # noqa: E402
from smtbt.spec import parse_spec  # noqa: E402
from smtbt.syntax.bt import parse_tree  # noqa: E402
from smtbt.verify import Options, check  # noqa: E402

ENGINES = ("explicit", "symbolic")
SIZES = {"counter": "10,100,1000,10000,100000,1000000",
         "data": "16,64,256,1024,4096,16384",
         "volatile": "4,6,8,10,12"}


def counter(n: int) -> tuple[Callable, object, str]:
    """(fresh system, spec, what grows) of the counter family at ``n`` retries."""
    m = C.mission()
    tree = C.tree("recovery", n, m)
    return (lambda: compile_system(m, tree)), parse_spec("F (root_s | root_f)", m), \
        f"{n} retries"


def data(size: int) -> tuple[Callable, object, str]:
    hi = size - 1
    m = parse_mission(D.MISSION.format(hi=hi, init=", init = 0"))
    tree = parse_tree(D.TREE.format(hi=hi))
    return (lambda: compile_system(m, tree)), parse_spec(D.SPECS[0].format(hi=hi), m), \
        f"{size} values"


def volatile(k: int) -> tuple[Callable, object, str]:
    m, _ = FA.sensors(k)
    return (lambda: FA.sensors(k)[1]), m.spec, f"K = {k}"


FAMILIES = {"counter": counter, "data": data, "volatile": volatile}


def cell(fresh: Callable, spec, engine: str, runs: int, limit: float) -> dict:
    """The median check seconds of ``engine`` over ``runs`` fresh systems, its verdict and
    the compile seconds (median)."""
    times, compiles, r = [], [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        system = fresh()
        t1 = time.perf_counter()
        r = check(system, spec, engine, Options(time_limit=limit))
        times.append(time.perf_counter() - t1)
        compiles.append(t1 - t0)
        if r.verdict.value == "unknown":
            break
    assert r is not None
    return {"s": statistics.median(times), "verdict": r.verdict.value,
            "compile": statistics.median(compiles), "runs": len(times),
            "states": r.stats.get("states")}


def _text(c: dict | None, runs: int) -> str:
    if c is None:
        return "-"
    once = "" if c["runs"] >= runs else " (1 run)"
    return f"{c['s']:.2f} {c['verdict'][0].upper()}{once}"


def overtakes(rows: list[tuple[int, dict | None, dict | None]]) -> int | None:
    """The first size from which symbolic is faster at every larger size measured (an
    explicit cell that ran out of time, or was not run after one did, counts as slower)."""
    first = None
    for size, ex, sy in rows:
        ahead = sy is not None and sy["verdict"] != "unknown" and (
            ex is None or ex["verdict"] == "unknown" or sy["s"] < ex["s"])
        if ahead and first is None:
            first = size
        elif not ahead:
            first = None
    return first


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--families", default="counter,data,volatile")
    for name, sizes in SIZES.items():
        ap.add_argument(f"--{name}-sizes", default=sizes)
    args = ap.parse_args(argv)
    print(f"check seconds (compile excluded), median of {args.runs}; --time-limit "
          f"{args.time_limit:g}; H holds, U unknown; states: the explicit engine's")
    print("| family | size | compile s | explicit s | explicit states | symbolic s | faster |")
    print("|---|---|---|---|---|---|---|")
    summary = []
    for family in args.families.split(","):
        make = FAMILIES[family]
        out_of_time = {e: False for e in ENGINES}
        rows = []
        labels: dict[int, str] = {}
        for size in (int(x) for x in getattr(args, f"{family}_sizes").split(",")):
            fresh, spec, what = make(size)
            got = {}
            for engine in ENGINES:
                got[engine] = None if out_of_time[engine] else \
                    cell(fresh, spec, engine, args.runs, args.time_limit)
                if got[engine] is not None and got[engine]["verdict"] == "unknown":
                    out_of_time[engine] = True
            ex, sy = got["explicit"], got["symbolic"]
            rows.append((size, ex, sy))
            labels[size] = what
            comp = next((c["compile"] for c in (ex, sy) if c is not None), float("nan"))
            faster = "symbolic" if overtakes([(size, ex, sy)]) == size else \
                "explicit" if ex is not None and ex["verdict"] != "unknown" else "-"
            states = "-" if ex is None or ex["states"] is None else str(ex["states"])
            print(f"| {family} | {what} | {comp:.3f} | {_text(ex, args.runs)} | {states} | "
                  f"{_text(sy, args.runs)} | {faster} |", flush=True)
        first = overtakes(rows)
        summary.append((family, None if first is None else labels[first]))
    print()
    for family, what in summary:
        print(f"{family}: symbolic overtakes from {what} on" if what is not None else
              f"{family}: symbolic does not overtake in the sizes measured")
    return 0


if __name__ == "__main__":
    sys.exit(main())
