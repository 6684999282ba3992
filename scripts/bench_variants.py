#!/usr/bin/env python3
"""The search must not depend on how a task is written (issue 21, item 5): families of
``scripts/bench_scale.py`` rewritten in equivalent ways, each searched like the original.

Variants of ``objects`` (move K objects from A to B; answers of 2K + 2 leaves):

* ``original``   the family as ``bench_scale.py`` writes it (``PickupI``, ``PlacedI``);
* ``renamed``    every name changed, objects named by colour, not by an index
                 (``GrabRed``, ``HoldingRed``, ``AtShelf``, ``DriveShelf``);
* ``reordered``  conditions, actions and spec conjuncts listed in reverse order;
* ``todo-has``   one Pickup/Place action per object over ``TodoI``/``HasI`` conditions
                 (``TodoI`` starts true; a pickup clears it and sets ``HasI``);
* ``irrelevant`` the original plus K conditions nothing reads or writes.

Variants of ``charge-patrol`` (K positions, a volatile ``LowBattery``; answers of K + 2):
``original``, ``renamed`` (positions named by letters, ``Charge``/``BatteryLow``),
``reordered``, ``guarded`` (a charge requirement on every move: ``GotoPi`` requires
``!LowBattery``), ``irrelevant``.

For each variant K goes up from ``--kmin`` while the median of ``--seeds`` seeds finds an
answer within ``--limit`` seconds. Paper semantics, as the families are written; ``--semantics
btcpp`` searches the same missions under BT.CPP's (over btcpp.grammar).

    python scripts/bench_variants.py [--families objects,charge-patrol] [--variants ...]
                                     [--kmin N] [--kmax N] [--seeds N] [--limit SEC]
                                     [--semantics paper|btcpp] [--max-leaves N]

``--max-leaves`` is the search's bound (default 12, ``smtbt synth``'s): objects K = 6 needs 14.
"""

from __future__ import annotations

import argparse
import re
import statistics
import sys
import time
from pathlib import Path

from smtbt.mission_loader import parse_mission
from smtbt.search.options import SearchOptions
from smtbt.search.synthesis import synthesize
from smtbt.tree import leaves

sys.path.insert(0, str(Path(__file__).resolve().parent))  # its sibling modules
import bench_scale  # noqa: E402

COLOURS = ["Red", "Green", "Blue", "Yellow", "Cyan", "Magenta", "Black", "White"]
LETTERS = ["North", "South", "East", "West", "Dock", "Gate", "Hall", "Lab"]
HEADER = bench_scale.HEADER


def _list(xs: list[str]) -> str:
    return "[" + ", ".join(f'"{x}"' for x in xs) + "]"


def _rename(text: str, names: dict[str, str]) -> str:
    """Whole-word renaming of node and condition names (longest first)."""
    for old in sorted(names, key=len, reverse=True):
        text = re.sub(rf"\b{old}(?=_[srfh]\b|\b)", names[old], text)
    return text


def _reorder(text: str) -> str:
    """Lists (conditions, spec, results) reversed and the action tables in reverse order."""
    head, *tables = re.split(r"\n(?=\[actions\.)", text)

    def rev(m: re.Match) -> str:
        items = re.findall(r'"[^"]*"', m.group(2))
        return f"{m.group(1)}[{', '.join(reversed(items))}]"
    head = re.sub(r"^(conditions = |spec = )\[(.*)\]$", rev, head, flags=re.M)
    return "\n".join([head] + [t.rstrip("\n") + "\n" for t in reversed(tables)])


def _irrelevant(text: str, k: int) -> str:
    extra = [f"Lamp{i}" for i in range(1, k + 1)]
    text = re.sub(r"^conditions = \[(.*)\]$",
                  lambda m: f"conditions = [{m.group(1)}, {', '.join(map(repr, extra))}]"
                  .replace("'", '"'), text, count=1, flags=re.M)
    return text.replace("[init]\n", "[init]\n" + "".join(f"{c} = false\n" for c in extra), 1)


def objects_todo_has(k: int) -> str:
    ids = range(1, k + 1)
    conds = ["AtA", "AtB"] + [f"Todo{i}" for i in ids] + [f"Has{i}" for i in ids]
    spec = [x for i in ids for x in (f"F Pickup{i}_s", f"F Place{i}_s")]
    acts = "".join(
        f'\n[actions.Pickup{i}]\nrequires = ["AtA", "Todo{i}"]\nresults = ["Has{i}", "!Todo{i}"]\n'
        f'\n[actions.Place{i}]\nrequires = ["AtB", "Has{i}"]\nresults = ["!Has{i}"]\n'
        for i in ids)
    init = "[init]\nAtA = false\nAtB = false\n" + "".join(
        f"Todo{i} = true\nHas{i} = false\n" for i in ids)
    return (f'{HEADER}name = "objects-todo-{k}"\nconditions = {_list(conds)}\n'
            f"spec = {_list(spec)}\n{init}\n{bench_scale.PICKUP_ACTIONS}{acts}")


def objects_renamed(k: int) -> str:
    names = {"AtA": "AtShelf", "AtB": "AtTable", "GotoA": "DriveShelf", "GotoB": "DriveTable"}
    for i in range(1, k + 1):
        c = COLOURS[i - 1]
        names |= {f"Pickup{i}": f"Grab{c}", f"Place{i}": f"Drop{c}",
                  f"Picked{i}": f"Holding{c}", f"Placed{i}": f"Delivered{c}"}
    return _rename(bench_scale.objects(k), names)


def charge_renamed(k: int) -> str:
    names = {"LowBattery": "BatteryLow", "AtCharger": "Docked", "Recharge": "Charge"}
    for i in range(1, k + 1):
        names |= {f"GotoP{i}": f"Drive{LETTERS[i - 1]}", f"AtP{i}": f"At{LETTERS[i - 1]}"}
    return _rename(bench_scale.charge_patrol(k), names)


def charge_guarded(k: int) -> str:
    text = bench_scale.charge_patrol(k)
    return re.sub(r"(\[actions\.GotoP\d+\]\n)", r'\1requires = ["!LowBattery"]\n', text)


VARIANTS = {
    "objects": {"original": bench_scale.objects, "renamed": objects_renamed,
                "reordered": lambda k: _reorder(bench_scale.objects(k)),
                "todo-has": objects_todo_has,
                "irrelevant": lambda k: _irrelevant(bench_scale.objects(k), k)},
    "charge-patrol": {"original": bench_scale.charge_patrol, "renamed": charge_renamed,
                      "reordered": lambda k: _reorder(bench_scale.charge_patrol(k)),
                      "guarded": charge_guarded,
                      "irrelevant": lambda k: _irrelevant(bench_scale.charge_patrol(k), k)},
}


def run(text: str, seeds: list[int], limit: float, semantics: str,
        max_leaves: int = SearchOptions.max_leaves) -> list[dict]:
    m = parse_mission(text, "<variant>")
    if semantics != m.semantics:
        m = m.with_semantics(semantics)
    out = []
    for s in seeds:
        r = synthesize(m, SearchOptions(seed=s, time_limit=limit, max_leaves=max_leaves),
                       check_answer=False)
        out.append({"found": r.found, "s": r.search_seconds,
                    "leaves": len(list(leaves(r.tree))) if r.tree is not None else None,
                    "proved": r.bound.get("proved_up_to")})
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--families", default="objects,charge-patrol")
    ap.add_argument("--variants", default="", help="comma-separated (default: all)")
    ap.add_argument("--kmin", type=int, default=2)
    ap.add_argument("--kmax", type=int, default=None)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--semantics", default="paper")
    ap.add_argument("--max-leaves", type=int, default=SearchOptions.max_leaves)
    args = ap.parse_args(argv)
    seeds = list(range(1, args.seeds + 1))
    t0 = time.perf_counter()
    print(f"# bench_variants: seeds {seeds}, {args.limit:g} s per run, {args.semantics} "
          f"semantics, at most {args.max_leaves} leaves; cells: median s (solved/seeds, answer "
          "leaves) per K")
    for fam in args.families.split(","):
        kmax = args.kmax or bench_scale.FAMILIES[fam].target
        ks = list(range(args.kmin, kmax + 1))
        print(f"\n| {fam} variant | " + " | ".join(f"K = {k}" for k in ks) + " |")
        print("|---|" + "---|" * len(ks))
        wanted = [v for v in args.variants.split(",") if v] or list(VARIANTS[fam])
        for name in wanted:
            cells = []
            failed = False
            for k in ks:
                if failed:
                    cells.append("-")
                    continue
                rows = run(VARIANTS[fam][name](k), seeds, args.limit, args.semantics,
                           args.max_leaves)
                found = [r for r in rows if r["found"]]
                times = sorted(r["s"] if r["found"] else float("inf") for r in rows)
                med = times[len(times) // 2]
                size = statistics.median(r["leaves"] for r in found) if found else "-"
                cells.append((f"{med:.2f} s" if med != float("inf") else f">{args.limit:g} s")
                             + f" ({len(found)}/{len(rows)}, {size})")
                failed = 2 * len(found) <= len(rows)
                print(f"  {fam} {name} K={k}: {cells[-1]}", file=sys.stderr, flush=True)
            print(f"| {name} | " + " | ".join(cells) + " |", flush=True)
    print(f"\n(total {time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
