"""nav2 #6082 by BT.CPP release: ``G !GoalUpdated_s`` on nav2's shipped trees, per release.

nav2 issue #6082 ("GoalUpdated condition node cannot halt global recovery"): the trees that
put GoalUpdated before the recovery RoundRobin under a ReactiveFallback never see a goal
update while the recovery runs, since BT.CPP 4.3.6. This checks the spec on every shipped tree
with a RoundRobin (tests/corpus/nav2/) under each given release's node rules (the nav2
mission, explicit engine) and prints per tree and release the verdict, the check's median wall
time (compile included) and, for a violation, the tick of the first ``GoalUpdated_s``.

    PYTHONPATH=$PWD python scripts/goal_updated_versions.py [--runs N] [RELEASE ...]

(default releases: 4.3.5 4.3.6 4.8.2 4.10.0). A tree a release cannot read (a 4.x tree under
3.8, at its first 4.x-only name) is a row "refused" with the reason.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from smtbt.compiler import compile_system  # noqa: E402
from smtbt.errors import SmtbtError  # noqa: E402
from smtbt.mission_loader import load_mission  # noqa: E402
from smtbt.spec import parse_spec  # noqa: E402
from smtbt.syntax.btcpp_xml import parse_xml  # noqa: E402
from smtbt.verify import Options, check  # noqa: E402

CORPUS = ROOT / "tests" / "corpus" / "nav2"
SPEC = "G !GoalUpdated_s"


def first_update_tick(result) -> int | None:
    """The tick (from 1) of the counterexample's first GoalUpdated_s."""
    tick = 1
    for step in list(result.counterexample.prefix) + list(result.counterexample.loop):
        if step.event == "GoalUpdated_s":
            return tick
        tick += step.ends_tick
    return None


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("releases", nargs="*", default=["4.3.5", "4.3.6", "4.8.2", "4.10.0"])
    ap.add_argument("--runs", type=int, default=1, help="runs per check (median time)")
    ap.add_argument("--limit", type=float, default=60.0, help="per check, seconds")
    args = ap.parse_args(argv)
    trees = [p for p in sorted(CORPUS.glob("*.xml")) if "RoundRobin" in p.read_text()]
    print(f"{'tree':<70} {'release':<8} {'verdict':<9} {'s':>6}  first GoalUpdated_s")
    for path in trees:
        for release in args.releases:
            mission = load_mission("nav2").with_btcpp_version(release)
            formula = parse_spec(SPEC, mission)
            times, result = [], None
            try:
                system = compile_system(mission, parse_xml(path.read_text(), str(path),
                                                           mission), str(path))
            except SmtbtError as err:     # a 4.x tree under 3.8: its first 4.x-only name
                print(f"{path.stem:<70} {release:<8} {'refused':<9} {'':>6}  {err}", flush=True)
                continue
            for _ in range(args.runs):
                start = time.perf_counter()
                system = compile_system(mission, parse_xml(path.read_text(), str(path),
                                                           mission), str(path))
                result = check(system, formula, "explicit", Options(time_limit=args.limit))
                times.append(time.perf_counter() - start)
            assert result is not None
            tick = first_update_tick(result) if result.verdict.name == "VIOLATED" else None
            print(f"{path.stem:<70} {release:<8} {result.verdict.name:<9} "
                  f"{statistics.median(times):>6.1f}  {'tick ' + str(tick) if tick else '-'}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
