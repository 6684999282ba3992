"""Check nav2's shipped navigation trees (tests/corpus/nav2/) against the bundled nav2 model.

Prints one table, per tree: its nodes, the compiled transitions, the reachable states the
explicit engine explores, then, per engine, the median wall time of ``check`` (compile
included, fresh system each run), its verdict and the method that decided it, and whether the
two engines agree.
The spec is ``follow-needs-plan`` (the mission's default) unless ``--spec NAME`` names another
of its ``[specs]``; ``--all-specs`` prints one block per named spec.

``--engine symbolic`` (or ``explicit``) runs one engine only (the states column then needs the
explicit engine and shows ``-``); a summary line per engine counts the decided pairs.

Usage: ``python scripts/bench_nav2.py [--runs N] [--limit SEC] [--spec NAME | --all-specs]
[--trees SUBSTRING] [--engine both|explicit|symbolic]``
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from smtbt.mission_loader import load_mission  # noqa: E402
from smtbt.spec import parse_spec  # noqa: E402
from smtbt.syntax.btcpp_xml import parse_xml  # noqa: E402
from smtbt.compiler import compile_system  # noqa: E402
from smtbt.tree import Node  # noqa: E402
from smtbt.verify import Options, check  # noqa: E402

CORPUS = ROOT / "tests" / "corpus" / "nav2"


def nodes(tree) -> int:
    return 1 + sum(nodes(c) for c in tree.children) if isinstance(tree, Node) else 1


def run(path: Path, mission, formula, engine: str, limit: float):
    t0 = time.perf_counter()
    tree = parse_xml(path.read_text(), str(path), mission)
    system = compile_system(mission, tree, str(path))
    result = check(system, formula, engine, Options(time_limit=limit))
    return time.perf_counter() - t0, result, tree, system


ENGINES = ("explicit", "symbolic")


def block(mission, name: str, text: str, args, tally: dict) -> None:
    formula = parse_spec(text, mission)
    print(f"\nspec {name}: {text}")
    print(f"{'tree':<70} {'nodes':>5} {'trans':>6} {'states':>8} "
          f"{'explicit':>9} {'verdict':<8} {'method':<13} {'symbolic':>9} {'verdict':<8} "
          f"{'method':<13} agree")
    for path in sorted(CORPUS.glob("*.xml")):
        if args.trees and args.trees not in path.stem:
            continue
        cells = {}
        for engine in ENGINES:
            if args.engine not in ("both", engine):
                continue
            times, result = [], None
            for _ in range(args.runs):
                sec, result, tree, system = run(path, mission, formula, engine, args.limit)
                times.append(sec)
                if result.verdict.name == "UNKNOWN":
                    break                        # a time-out is not repeated
            cells[engine] = (statistics.median(times), result)
            done = result.verdict.name != "UNKNOWN"
            t = tally.setdefault(engine, [0, 0, 0.0])
            t[0] += done
            t[1] += 1
            t[2] = max(t[2], cells[engine][0]) if done else t[2]
        decided = {r.verdict.name for _, r in cells.values() if r.verdict.name != "UNKNOWN"}
        agree = "yes" if len(decided) == 1 else ("-" if not decided else "NO")
        if len(decided) > 1:
            tally["disagree"] = tally.get("disagree", 0) + 1
        ex = cells.get("explicit", (None, None))[1]
        states = ex.stats.get("states", "?") if ex is not None else "-"

        def cell(engine):
            if engine not in cells:
                return f"{'-':>9} {'-':<8} {'-':<13}"
            sec, r = cells[engine]
            return f"{sec:>8.2f}s {r.verdict.name:<8} {r.method or '-':<13}"

        print(f"{path.stem:<70} {nodes(tree):>5} {len(system.transitions):>6} "
              f"{states!s:>8} {cell('explicit')} {cell('symbolic')} {agree}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--limit", type=float, default=10.0, help="per check, seconds")
    ap.add_argument("--spec", default=None, help="a named spec of missions/nav2.toml")
    ap.add_argument("--all-specs", action="store_true")
    ap.add_argument("--trees", default="", help="only trees whose name contains this")
    ap.add_argument("--engine", default="both", choices=("both",) + ENGINES)
    args = ap.parse_args()
    mission = load_mission("nav2")
    specs = dict(mission.specs)
    if args.all_specs:
        chosen = list(specs.items())
    elif args.spec:
        chosen = [(args.spec, specs[args.spec])]
    else:
        chosen = [("follow-needs-plan", specs["follow-needs-plan"])]
    tally: dict = {}
    for name, text in chosen:
        block(mission, name, text, args, tally)
    print()
    for engine in ENGINES:
        if engine in tally:
            done, total, worst = tally[engine]
            print(f"{engine}: {done} of {total} decided within {args.limit:g} s "
                  f"(slowest decided {worst:.2f} s)")
    print(f"disagreements: {tally.get('disagree', 0)}")


if __name__ == "__main__":
    main()
