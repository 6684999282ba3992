"""The lockstep trees run in several BehaviorTree.CPP releases: where do they differ from 4.8.2?

What it is for: issue 19's version facts, measured rather than recalled. The seeded random
trees of ``tests/reference/test_lockstep.py`` (same seeds, same leaf choices) are run in the
4.8.2 that PyPI ``behaviortreepy`` bundles and in each given release built from source
(``tests/btcpp_builds.py``, cached), and the runs are compared event by event. A run that
differs is a behaviour of that release that 4.8.2 does not have (or BT.CPP refusing the tree,
or raising during a tick). The table gives per release the trees run, how many agree, and the
differing ones grouped by the node kinds of the tree; ``--show N`` prints N differences each.
``--system``: also, for a release smtbt models (``MODELLED_RELEASES``), how many of the
release's runs are runs of the system compiled at that release (its node rules; column
``system``, ``-`` for a release not modelled).

    PYTHONPATH=$PWD python scripts/btcpp_version_diff.py --count 300 4.3.5 4.10.0
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from btcpp_gen import MISSION, random_tree  # noqa: E402
from btcpp_release_lockstep import btcpp_mismatch, case  # noqa: E402
from btcpp_versions import BTCPPError, RandomChooser, models_from_mission, run_tree  # noqa: E402
from smtbt.compiler import compile_system  # noqa: E402
from smtbt.errors import CompileError  # noqa: E402
from smtbt.export.btcpp_xml import to_xml  # noqa: E402
from smtbt.semantics import MODELLED_RELEASES  # noqa: E402
from smtbt.tree import Node, Tree, to_text  # noqa: E402

TICKS = 12          # as test_lockstep


def kinds(tree: Tree) -> set[str]:
    """The control and decorator kinds a tree uses."""
    out: set[str] = set()
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            out.add(t.kind)
            stack.extend(t.children)
    return out


def run(xml: str, seed: int, version: str) -> list[str]:
    """The compact run of ``xml`` in ``version`` (test_lockstep's seeds and chooser); a tick
    in which BT.CPP raised ends it, its status ``ERROR: <BT.CPP's message>``."""
    rng = random.Random(seed)
    init = {"C1": rng.random() < 0.5, "C2": True}
    try:
        r = run_tree(xml, models_from_mission(MISSION), list(MISSION.conditions), init,
                     list(MISSION.volatile), RandomChooser(rng), TICKS, version=version,
                     stop_on_error=True)
    except BTCPPError as err:       # BT.CPP refused the tree
        return [f"|ERROR: {err}"]
    out = r.compact()
    if r.error is not None:
        out[-1] += f": {r.error}"
    return out


def trees(count: int):
    """(seed, tree, xml) of test_lockstep's first ``count`` seeds that compile."""
    for seed in range(count):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4))
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        yield seed, tree, to_xml(system)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("versions", nargs="+")
    ap.add_argument("--count", type=int, default=200, help="seeds (test_lockstep's first N)")
    ap.add_argument("--show", type=int, default=3, help="differences printed per release")
    ap.add_argument("--system", action="store_true",
                    help="also compare each run with the system compiled at its release")
    args = ap.parse_args(argv)
    cases = list(trees(args.count))
    base = {seed: run(xml, seed, "4.8.2") for seed, _, xml in cases}
    print(f"{'release':<8} {'trees':>5} {'agree':>5} {'differ':>6} {'errors':>6} {'s':>6}  "
          + (f"{'system':>6}  " if args.system else "") + "kinds in differing trees (count)")
    shown: list[str] = []
    for v in args.versions:
        start = time.monotonic()
        differ: Counter[str] = Counter()
        n_diff = n_err = 0
        for seed, tree, xml in cases:
            got = run(xml, seed, v)
            if got == base[seed]:
                continue
            n_diff += 1
            n_err += bool(got) and "|ERROR" in got[-1]
            differ.update(kinds(tree))
            if sum(s.startswith(f"{v} ") for s in shown) < args.show:
                i = next(i for i, (a, b) in enumerate(zip(got + ["<end>"], base[seed] + ["<end>"]))
                         if a != b)
                shown.append(f"{v} seed {seed}: {to_text(tree)}\n  from tick {i}\n"
                             f"  {v}: {got[i:]}\n  4.8.2: {base[seed][i:]}\n  before: "
                             f"{got[:i]}")
        secs = time.monotonic() - start
        top = ", ".join(f"{k} {c}" for k, c in differ.most_common(8))
        system = ""
        if args.system:
            system = f"{'-':>6}  "
            if v in MODELLED_RELEASES:
                fits = 0                 # (a tree that does not compile there: no fit)
                for seed, _, _ in cases:
                    got = case(v, seed)
                    fits += got is not None and btcpp_mismatch(v, seed, *got)[0] is None
                system = f"{fits:>6}  "
        print(f"{v:<8} {len(cases):>5} {len(cases) - n_diff:>5} {n_diff:>6} {n_err:>6} "
              f"{secs:>6.1f}  {system}{top}", flush=True)
    for s in shown:
        print(s)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
