"""nav2's RoundRobin by distribution: does a successful last recovery end the navigation?

Humble's nav2 RoundRobin (a BT.CPP 3.x release) goes on from its last child to the first;
main's (navigation2 10ad099d9, #5308) has ``wrap_around``, default false, and ends in FAILURE
at its last child's completion, a SUCCESS too (docs/nav2.md, "nav2 by distribution"). nav2's
recovery trees end their RoundRobin with BackUp and set no wrap_around, so under main a
BackUp that succeeds makes the RoundRobin, the recovery fallback and the RecoveryNode fail:
``G (BackUp_s -> X !root_f)`` ("a successful back-up does not end the navigation in failure")
is violated. This checks the spec on the trees with a RoundRobin of tests/corpus/nav2/
(main's) and tests/corpus/nav2_humble/ (Humble's) under each release (the nav2 mission,
explicit engine, compile included) and prints the verdict and the wall time of one run.

    PYTHONPATH=$PWD python scripts/round_robin_versions.py [--limit S] [RELEASE ...]

(default releases: 3.8.7 4.8.2). A tree a release cannot read is a row "refused".
"""

from __future__ import annotations

import argparse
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

CORPORA = (ROOT / "tests" / "corpus" / "nav2", ROOT / "tests" / "corpus" / "nav2_humble")
SPEC = "G (BackUp_s -> X !root_f)"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("releases", nargs="*", default=["3.8.7", "4.8.2"])
    ap.add_argument("--limit", type=float, default=60.0, help="per check, seconds")
    args = ap.parse_args(argv)
    print(f"| tree | {' | '.join(args.releases)} |")
    print(f"|---|{'---|' * len(args.releases)}")
    for folder in CORPORA:
        for path in sorted(folder.glob("*.xml")):
            text = path.read_text()
            if "RoundRobin" not in text:
                continue
            cells = []
            for release in args.releases:
                mission = load_mission("nav2").with_btcpp_version(release)
                try:
                    start = time.perf_counter()
                    system = compile_system(mission, parse_xml(text, str(path), mission),
                                            str(path))
                    result = check(system, parse_spec(SPEC, mission), "explicit",
                                   Options(time_limit=args.limit))
                    cells.append(f"{result.verdict.name} ({time.perf_counter() - start:.1f} s)")
                except SmtbtError as err:   # a name or attribute the release does not read
                    cells.append(f"refused: {str(err).split(': ', 1)[-1][:60]}")
            print(f"| {folder.name}/{path.stem} | {' | '.join(cells)} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
