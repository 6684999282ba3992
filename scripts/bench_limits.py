#!/usr/bin/env python3
"""``--time-limit`` held by every command (issue 21, item 3): "``--time-limit 5`` ends every
command within 6 s wall on every input of the fuzz corpus and of the benchmark families".

Runs ``smtbt check / lint / synth / repair ... --time-limit SEC`` as a user would (one process
per command, the interpreter's start included in the wall time) over these groups of inputs:

* ``real``      tests/corpus/real (INDEX.toml: each tree with its mission): check, lint, repair;
* ``nav2``      nav2's shipped trees (tests/corpus/nav2) under missions/nav2.toml: check (auto
                and ``--engine symbolic``), lint, repair;
* ``public``    the public project trees (tests/corpus/public) that docs/corpus.md names as
                slow or "too large", checked and linted under the mission ``smtbt init`` infers
                (``check FILE.xml``), repaired under init's skeleton (written once, untimed);
* ``nasty``     the hostile inputs of tests/corpus (each as test_corpus.py feeds it): check;
* ``families``  scripts/bench_scale.py's families at K = 3 and 6 (paper grammar) and
                the bundled missions (both grammars): synth;
* ``slow``      the slow phases of tests/unit/test_phase_limits.py (nested ParallelAll,
                RecoveryNode over 10^6 retries, an exponential spec, 16 volatile conditions,
                a 660 kB tree): check (both engines), lint, repair, synth.

Prints, per group and command, the runs, the median and the largest wall time, the largest
CPU time and the overshoots (wall > SEC + 1; and CPU > SEC + 1, which a loaded machine does
not cause), then each overshoot with its command line and last stderr line.

    nice -n 10 python scripts/bench_limits.py [--limit 5] [--groups real,nav2,...] [--json F]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import tomllib
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus"
PUBLIC_SLOW = (   # docs/corpus.md: "too large" (9) and the limits (7), with --time-limit 20
    "aerostack2__aerostack2/as2_behavior_tree/resource/basic_mission.xml",
    "aerostack2__aerostack2/as2_behavior_tree/resource/takeoff.xml",
    "fkie__fkie_behavior_trees/fkie_bt_move_base_actions/config/tree_move_base_parallel.xml",
    "ros-wg-delib__roscon24-workshop/technologies/BehaviorTree.CPP/pyrobosim_btcpp/trees/"
    "solution/problem3.xml",
    "ros-wg-delib__roscon24-workshop/technologies/BehaviorTree.CPP/pyrobosim_btcpp/trees/"
    "solution/problem4.xml",
    *(f"rshorton__elsabot_bt/bt_xml/{name}.xml" for name in (
        "bt_ball_picker1", "bt_ball_picker2", "bt_greeter", "bt_nav_follow_on_cmd",
        "bt_nav_loop", "bt_robot_find_test1", "bt_robot_find_test2", "bt_robot_find_test3",
        "bt_robot_seek_test4", "bt_speak_listen_ck", "bt_test_det_proc1",
        "bt_track_status_test2")),
)
BUNDLED = ("alarm", "charge", "grasp", "measure", "patrol1", "patrol2", "pickup")
GROUPS = ("real", "nav2", "public", "nasty", "families", "slow")


def _script(name: str):
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def real_runs() -> list[tuple[str, list[str]]]:
    index = tomllib.loads((CORPUS / "real" / "INDEX.toml").read_text())
    out = []
    for t in index["tree"]:
        base = CORPUS / "real"
        tree = ["--bt", f"@{base / t['xml']}", "--tree", t["main"]]
        for also in t.get("also", []):
            tree += ["--include", str(base / also)]
        mission = str(base / t["mission"])
        for command in ("check", "lint", "repair"):
            out.append((command, [command, mission, *tree]))
    return out


def nav2_runs() -> list[tuple[str, list[str]]]:
    out = []
    for xml in sorted((CORPUS / "nav2").glob("*.xml")):
        tree = ["missions/nav2.toml", "--bt", f"@{xml}"]
        out += [("check", ["check", *tree]),
                ("check symbolic", ["check", *tree, "--engine", "symbolic"]),
                ("lint", ["lint", *tree]), ("repair", ["repair", *tree])]
    return out


def public_runs(work: Path) -> list[tuple[str, list[str]]]:
    share = _script("corpus_share")
    out = []
    for rel in PUBLIC_SLOW:
        path = CORPUS / "public" / rel
        text = path.read_text(errors="replace")
        extra: list[str] = []
        ident = share.main_tree(text)
        if ident and len(share.tree_ids(text)) > 1 and \
                f'main_tree_to_execute="{ident}"' not in text:
            extra += ["--tree", ident]
        _, subs = share.nodes_and_subtrees(text)
        if subs - set(share.tree_ids(text)):
            extra += ["--tree-dir", str(path.parent)]
        mission = work / (path.stem + ".toml")
        subprocess.run([sys.executable, "-m", "smtbt.cli", "init", str(path), *extra, "-o",
                        str(mission), "--force"], capture_output=True, cwd=ROOT, timeout=600)
        out += [("check", ["check", str(path), *extra]), ("lint", ["lint", str(path), *extra])]
        if mission.exists():
            out.append(("repair", ["repair", str(mission), "--bt", f"@{path}", *extra]))
    return out


def nasty_runs() -> list[tuple[str, list[str]]]:
    out = []
    for p in sorted(CORPUS.glob("*")):
        if p.suffix == ".toml":
            out.append(("check", ["check", str(p), "--bt", "(-> A)"]))
        elif p.suffix in (".bt", ".xml"):
            out.append(("check", ["check", "pickup", "--bt", f"@{p}"]))
        elif p.suffix == ".ltl":
            out.append(("check", ["check", "pickup", "--bt", "(-> Pickup)", "--spec", f"@{p}"]))
    return out


def family_runs(work: Path) -> list[tuple[str, list[str]]]:
    scale = _script("bench_scale")
    out = []
    for name, f in scale.FAMILIES.items():
        for k in (3, 6):
            if k not in f.ks:
                continue
            path = work / f"{name}{k}.toml"
            path.write_text(f.text(k))
            out.append(("synth", ["synth", str(path)]))
    for m in BUNDLED:
        out += [("synth", ["synth", m]),
                ("synth btcpp", ["synth", m, "--grammar", "grammars/btcpp.grammar",
                                 "--semantics", "btcpp"])]
    return out


def slow_runs(work: Path) -> list[tuple[str, list[str]]]:
    sys.path.insert(0, str(ROOT / "tests"))
    sys.path.insert(0, str(ROOT / "tests" / "unit"))
    import test_phase_limits as T            # its inputs: one definition of "slow"
    files = {"retries.toml": T.RETRIES, "r1e6.xml": T.recovery_xml(1_000_000),
             "wide16.toml": T.wide(16), "par32.toml": T.PARALLEL.mission(32),
             "par84.xml": T.PARALLEL.xml("ParallelAll", 8, 4), "gpvw.toml": T.exponential_spec(),
             "objects8.toml": _script("bench_scale").objects(8),
             "big.bt": "(-> " + " ".join("(? Done A)" for _ in range(60_000)) + ")"}
    for name, text in files.items():
        (work / name).write_text(text)
    w = {name.split(".")[0]: str(work / name) for name in files}
    wide = "(Sequence " + " ".join(f"(Fallback C{i} A{i})" for i in range(16)) + ")"
    out = []
    for engine in ("auto", "symbolic"):
        e = ["--engine", engine]
        out += [("check", ["check", w["par32"], "--bt", f"@{w['par84']}", *e]),
                ("check", ["check", w["retries"], "--bt", f"@{w['r1e6']}", *e]),
                ("check", ["check", w["gpvw"], "--bt", "(-> A)", *e]),
                ("check", ["check", w["wide16"], "--bt", wide, *e]),
                ("check", ["check", w["retries"], "--bt", f"@{w['big']}", *e])]
    out += [("lint", ["lint", w["wide16"], "--bt", wide]),
            ("lint", ["lint", w["par32"], "--bt", f"@{w['par84']}"]),
            ("repair", ["repair", w["par32"], "--bt", f"@{w['par84']}"]),
            ("repair", ["repair", w["wide16"], "--bt", wide]),
            ("synth", ["synth", w["objects8"]]),
            ("synth", ["synth", w["objects8"], "--grammar", "grammars/btcpp.grammar",
                       "--semantics", "btcpp"])]
    return out


def run_one(argv: list[str], limit: float) -> tuple[float, float, int, str]:
    """Wall and CPU seconds (the child's user + system time: on a loaded machine the wall
    time also counts the waits for a core), exit status, last stderr line."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    try:
        p = subprocess.run([sys.executable, "-m", "smtbt.cli", *argv, "--time-limit",
                            str(limit)], capture_output=True, text=True, cwd=ROOT,
                           timeout=limit + 120)
        code, err = p.returncode, p.stderr
    except subprocess.TimeoutExpired:
        code, err = -9, f"killed after {limit + 120:.0f} s"
    last = (err.strip().splitlines() or [""])[-1]
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, code, last


def table(header: list[str], rows: list[list[object]]) -> str:
    cols = [header] + [[str(x) for x in r] for r in rows]
    widths = [max(len(r[i]) for r in cols) for i in range(len(header))]
    lines = [" | ".join(c.ljust(w) for c, w in zip(r, widths)) for r in cols]
    lines.insert(1, "-|-".join("-" * w for w in widths))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--limit", type=float, default=5.0, help="--time-limit SEC (default 5)")
    ap.add_argument("--groups", default=",".join(GROUPS), help=f"of: {', '.join(GROUPS)}")
    ap.add_argument("--json", metavar="FILE", help="write every run to FILE")
    ap.add_argument("-v", "--verbose", action="store_true", help="a line per run")
    args = ap.parse_args(argv)
    groups = [g for g in args.groups.split(",") if g]
    bad = [g for g in groups if g not in GROUPS]
    if bad:
        ap.error(f"unknown group {bad[0]!r}")
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        makers = {"real": real_runs, "nav2": nav2_runs, "nasty": nasty_runs,
                  "public": lambda: public_runs(work), "families": lambda: family_runs(work),
                  "slow": lambda: slow_runs(work)}
        for g in groups:
            for command, cmd in makers[g]():
                wall, cpu, code, last = run_one(cmd, args.limit)
                runs.append({"group": g, "command": command, "argv": cmd, "wall": wall,
                             "cpu": cpu, "exit": code, "last": last,
                             "load": os.getloadavg()[0]})
                if args.verbose:
                    print(f"{wall:6.2f} s  cpu {cpu:6.2f} s  exit {code}  "
                          f"{' '.join(cmd)[:150]}", flush=True)
    by: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in runs:
        by[(r["group"], r["command"])].append(r)
    over = args.limit + 1
    rows = []
    for (g, c), rs in by.items():
        walls = [r["wall"] for r in rs]
        codes = defaultdict(int)
        for r in rs:
            codes[r["exit"]] += 1
        cpus = [r["cpu"] for r in rs]
        rows.append([g, c, len(rs), f"{statistics.median(walls):.2f}", f"{max(walls):.2f}",
                     f"{max(cpus):.2f}", sum(w > over for w in walls),
                     sum(x > over for x in cpus),
                     " ".join(f"{k}:{v}" for k, v in sorted(codes.items()))])
    loads = [r["load"] for r in runs]
    print(f"--time-limit {args.limit:g}: wall seconds per command, overshoot = over "
          f"{over:g} s; load average during the runs: median {statistics.median(loads):.1f}, "
          f"max {max(loads):.1f} on {os.cpu_count()} cores")
    print(table(["group", "command", "runs", "median s", "max s", "max cpu s", "over (wall)",
                 "over (cpu)", "exit codes"], rows))
    bad_runs = sorted((r for r in runs if r["wall"] > over), key=lambda r: -r["wall"])
    if bad_runs:
        print("\novershoots:")
        for r in bad_runs:
            print(f"  {r['wall']:.2f} s (cpu {r['cpu']:.2f} s) exit {r['exit']}: "
                  f"smtbt {' '.join(r['argv'])}\n"
                  f"      {r['last'][:200]}")
    if args.json:
        Path(args.json).write_text(json.dumps(runs, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
