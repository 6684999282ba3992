#!/usr/bin/env python3
"""The garbage collector's settings (smtbt/collector.py) against CPython's defaults.

Each sample compiles nav2's 15 shipped trees and checks each against the nav2 mission's
first three specs with the explicit engine, in a fresh process, once with CPython's default
collector and once as the ``smtbt`` command sets it (``collector.for_one_run`` after the
imports); ``--runs`` times each, alternating. The table shows the median CPU seconds and the
ratio, side by side.

    python scripts/bench_collector.py [--runs 5]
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
import json, sys, time
from pathlib import Path
from smtbt.compiler import compile_system
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.verify import Options, check
if sys.argv[1] == "tuned":
    from smtbt import collector
    collector.for_one_run()
mission = load_mission("nav2")
specs = [parse_spec(text, mission) for _, text in mission.specs[:3]]
t0 = time.process_time()
compile_s = 0.0
for path in sorted(Path("tests/corpus/nav2").glob("*.xml")):
    a = time.process_time()
    system = compile_system(mission, parse_xml(path.read_text(), str(path), mission), str(path))
    compile_s += time.process_time() - a
    for f in specs:
        check(system, f, "explicit", Options(time_limit=60))
print(json.dumps({"total": time.process_time() - t0, "compile": compile_s}))
"""


def sample(mode: str) -> dict:
    out = subprocess.run([sys.executable, "-c", WORKER, mode], cwd=ROOT, check=True,
                         capture_output=True, text=True,
                         env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}).stdout
    return json.loads(out.splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    runs = ap.parse_args().runs
    got: dict[str, list[dict]] = {"default": [], "tuned": []}
    for _ in range(runs):
        for mode in got:
            got[mode].append(sample(mode))
    print(f"nav2's 15 trees, compiled and checked (explicit, 3 specs each); median CPU s of "
          f"{runs} runs")
    print(f"{'phase':<22}{'default':>10}{'tuned':>10}{'ratio':>8}")
    for key, label in (("total", "compile + check"), ("compile", "compile")):
        d = statistics.median(s[key] for s in got["default"])
        t = statistics.median(s[key] for s in got["tuned"])
        print(f"{label:<22}{d:>10.2f}{t:>10.2f}{t / d:>8.2f}")


if __name__ == "__main__":
    main()
