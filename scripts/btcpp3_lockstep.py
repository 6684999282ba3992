"""The 3.8 lockstep at any size, and across releases: does a 3.8 build run what smtbt's system
at a release says?

What it is for: issue 19's 3.8 releases (ROS 2 Humble's BT.CPP). For each build B given and
each rules release R (``--rules``, default: B itself), test_lockstep's first ``--count`` seeds
drawn over 3.8's library and ``--versioned`` trees nested of ReactiveSequence,
ReactiveFallback and SequenceStar (``tests/btcpp_release_lockstep.py``, as
``tests/reference/test_btcpp_versions.py``'s ``test_3_8_runs_are_runs_of_the_system_at_that_
release``) are compiled at R, exported as version-3 XML and run in B's build, both directions:
B's runs (random leaf choices) must be runs of R's system, and random runs of R's system must
replay in B. With R = B a difference is a bug of smtbt's 3.8 rules; with R != B the counts
show that the releases differ on these trees (the test can fail). ``--retry-yields``: R's
system with 4.x's Retry/Repeat (RUNNING between attempts) in place of 3.8's, the same check of
sensitivity for the in-tick loops. The table gives per (B, R) the trees compiled per
direction, the differences per direction, and the CPU seconds (this process and the drivers).

    PYTHONPATH=$PWD python scripts/btcpp3_lockstep.py --count 500 --versioned 100 3.8.5 3.8.6 3.8.7
    PYTHONPATH=$PWD python scripts/btcpp3_lockstep.py --count 150 --versioned 150 --rules 3.8.7 3.8.5
"""

from __future__ import annotations

import argparse
import dataclasses
import resource
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

import smtbt.semantics as semantics  # noqa: E402
from btcpp_release_lockstep import both_directions  # noqa: E402
from smtbt.nodes import use_release  # noqa: E402


def cpu() -> float:
    """CPU seconds of this process and of its finished children (the drivers)."""
    own, kids = (resource.getrusage(w) for w in (resource.RUSAGE_SELF,
                                                   resource.RUSAGE_CHILDREN))
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def lockstep(build: str, rules: str, count: int, versioned: int, show: int
             ) -> tuple[list[int], list[int], list[str]]:
    """(trees per direction, differences per direction, the first ``show`` differences)."""
    checked, bad, shown = [0, 0], [0, 0], []
    for k, _, problem, _ in both_directions(build, ((False, count), (True, versioned)), rules):
        checked[k] += 1
        if problem is not None:
            bad[k] += 1
            if len(shown) < show:
                shown.append(problem[:400])
    use_release(None)
    return checked, bad, shown


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("builds", nargs="+", help="3.8 builds (tests/btcpp_builds.py's TAGS)")
    ap.add_argument("--rules", default=None, help="the release the system is compiled at "
                                                  "(default: each build's own)")
    ap.add_argument("--count", type=int, default=500, help="test_lockstep's first N seeds")
    ap.add_argument("--versioned", type=int, default=100, help="nested reactive trees")
    ap.add_argument("--retry-yields", action="store_true",
                    help="the system with 4.x's Retry/Repeat rule (a mutation)")
    ap.add_argument("--show", type=int, default=2, help="differences printed per row")
    args = ap.parse_args(argv)
    if args.retry_yields:
        facts = semantics.node_facts

        def mutated(release: str):
            return dataclasses.replace(facts(release), retry_yields=True)
        semantics.node_facts = mutated          # read by Semantics.node_facts at each call
    print(f"{'build':<7} {'rules':<7} {'trees (run, replay)':>20} {'differences':>12} "
          f"{'CPU s':>7}")
    for build in args.builds:
        rules = args.rules or build
        start = cpu()
        checked, bad, shown = lockstep(build, rules, args.count, args.versioned, args.show)
        print(f"{build:<7} {rules:<7} {f'{checked[0]}, {checked[1]}':>20} "
              f"{f'{bad[0]}, {bad[1]}':>12} {cpu() - start:>7.1f}", flush=True)
        for line in shown:
            print(f"    {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
