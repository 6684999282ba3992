"""The cost of data in a spec (issue 18): one family whose blackboard variable has a growing
domain (2, 4, 16, 256 values by default), with no ``init`` (every value a possible start) or
``init = 0``, checked against specs over data atoms by both engines. Prints a Markdown table of medians of
``--runs`` runs: the compiled system's size and compile seconds, and per spec each engine's
seconds (the check alone, on a freshly compiled system), verdict, method and (explicit)
product states.

The tree, ``(Sequence (Script code="n := n < HI ? n + 1 : n - HI") Act)``, runs a script before
its tick's first event, so every ``Act_s`` ends a tick whose end (what the atoms read,
docs/semantics.md reading 14) differs from the state's values (the next tick's increment):
the case ``Effect.tick_end`` exists for.

    PYTHONPATH=. python scripts/bench_data.py [--runs 3] [--sizes 2,4,16,256]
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

MISSION = '''name = "wrap"
conditions = []
spec = "G {{n <= {hi}}}"
[actions.Act]
[blackboard]
n = {{ type = "int", min = 0, max = {hi}{init} }}
'''
TREE = '(Sequence (Script code="n := n < {hi} ? n + 1 : n - {hi}") Act)'
# a safety spec (HOLDS: the wrap keeps n in range) and a liveness one (HOLDS: n comes round
# to 0 after a tick that ended at the top: at Act_s the atom reads the tick's own increment;
# both ?: branches are doubles, which the symbolic engine needs)
SPECS = ("G {{n <= {hi}}}", "G F (Act_s && {{n == 0}})")


def _median(f, runs: int, fresh=None) -> tuple[float, object]:
    """The median seconds of ``f()`` (``f(fresh())`` with ``fresh``: made before the clock
    starts, so a check times the engine on a system whose caches are empty) and its result."""
    out, last = [], None
    for _ in range(runs):
        arg = fresh() if fresh is not None else None
        t0 = time.perf_counter()
        last = f() if fresh is None else f(arg)
        out.append(time.perf_counter() - t0)
    return statistics.median(out), last


def _cell(t: float, r) -> str:
    states = r.stats.get("states")
    what = r.method or r.reason[:60] or r.verdict.value
    more = f", {states} states" if states is not None else ""
    return f"{t:.3f} s {r.verdict.value[0].upper()} ({what}{more})"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="2,4,16,256")
    ap.add_argument("--time-limit", type=float, default=60)
    args = ap.parse_args()
    heads = [f"`{s.replace('{{', '{').replace('}}', '}').replace('{hi}', 'HI')}` {e}"
             for s in SPECS for e in ("explicit", "symbolic")]
    print("| values | start | locations | transitions | compile s | " + " | ".join(heads)
          + " |")
    print("|---" * (5 + len(heads)) + "|")
    for size, init in ((int(x), i) for x in args.sizes.split(",") for i in ("", "0")):
        hi = size - 1
        m = parse_mission(MISSION.format(hi=hi, init=f", init = {init}" if init else ""))
        tree = parse_tree(TREE.format(hi=hi))
        tc, s = _median(lambda: compile_system(m, tree), args.runs)
        cells = []
        for text in SPECS:
            f = parse_spec(text.format(hi=hi), m)
            for engine in ("explicit", "symbolic"):
                t, r = _median(lambda s: check(s, f, engine,
                                               Options(time_limit=args.time_limit)),
                               args.runs, lambda: compile_system(m, tree))
                assert r.verdict.value in ("holds", "unknown"), (size, text, engine, r.verdict)
                cells.append(_cell(t, r))
        print(f"| {size} | {'n = ' + init if init else 'any'} | {len(s.locations)} | "
              f"{len(s.transitions)} | {tc:.4f} | "
              + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
