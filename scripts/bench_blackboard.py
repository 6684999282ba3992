"""The cost of data (issue 18): one counter family over an int variable whose range grows,
compiled once per range and checked by both engines. Prints a Markdown table (medians of
``--runs`` runs): the compiled system does not grow with the range (script steps are
expressions, not values), the explicit engine grows with it, the symbolic engine does not,
from ``init = 0`` nor from any start (no ``init``: its initial states are a predicate, so a
range of 2^31 values is checked without listing them; the explicit engine refuses more than
100,000 start valuations, and is not run past ``--explicit-max`` values).

    PYTHONPATH=. python scripts/bench_blackboard.py [--runs 3] [--max 2147483647]
"""

from __future__ import annotations

import argparse
import statistics
import time

from smtbt.compiler import compile_system
from smtbt.mission_loader import parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.verify import check
from smtbt.verify.result import Options

MISSION = '''name = "count"
conditions = []
spec = "G !Script_error"
root_events = true
[actions.Act]
[blackboard]
n = {{ type = "int", min = 0, max = {hi}{init} }}
'''
TREE = '(Sequence (ScriptCondition code="n < {hi}") (Script code="n += 1") Act)'
SPEC = "G !Script_error"      # HOLDS: the condition keeps n within 0 .. max
RANGES = (4, 64, 256, 1024, 4096, 16384, 65536, 2 ** 20, 2 ** 31 - 1)


def _median(f, runs: int) -> tuple[float, object]:
    out, last = [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        last = f()
        out.append(time.perf_counter() - t0)
    return statistics.median(out), last


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--max", type=int, default=2 ** 31 - 1)
    ap.add_argument("--explicit-max", type=int, default=65536)
    args = ap.parse_args()
    print("| int range | locations | transitions | compile ms | explicit ms (states) | "
          "symbolic ms (method) | symbolic ms, any start (method) |")
    print("|---|---|---|---|---|---|---|")
    for hi in (h for h in RANGES if h <= args.max):
        m = parse_mission(MISSION.format(hi=hi, init=", init = 0"))
        free = parse_mission(MISSION.format(hi=hi, init=""))
        tree = parse_tree(TREE.format(hi=hi))
        tc, s = _median(lambda: compile_system(m, tree), args.runs)
        f = parse_spec(SPEC, m)
        explicit = "—"
        if hi <= args.explicit_max:
            te, e = _median(lambda: check(compile_system(m, tree), f, "explicit"), args.runs)
            assert e.verdict.value == "holds"
            explicit = f"{te * 1000:.0f} ({e.stats.get('states')})"
        cells = []
        for mission in (m, free):
            ts, y = _median(lambda: check(compile_system(mission, tree), f, "symbolic",
                                          Options(time_limit=60)), args.runs)
            assert y.verdict.value in ("holds", "unknown")
            cells.append(f"{ts * 1000:.0f} ({y.method}, {y.verdict.value})")
        print(f"| 0..{hi} | {len(s.locations)} | {len(s.transitions)} | {tc * 1000:.1f} | "
              f"{explicit} | {cells[0]} | {cells[1]} |", flush=True)


if __name__ == "__main__":
    main()
