#!/usr/bin/env python3
"""Nested Parallel nodes (issue 21): compile time and system size, before and after.

The family: ``k`` Parallel nodes of ``m`` ``Fallback(Ci, Ai)`` each, under one Parallel of the
same kind (``ParallelAll``, or ``Parallel`` with its default thresholds), over a mission where
each ``Ai`` may run a tick, may fail, and makes ``Ci`` true (:func:`mission`, :func:`xml`).
Each cell compiles the tree in a fresh process (``--runs`` times, the median is printed) and
reports the system's locations and transitions and its reachable states (explored up to
``--states-upto``; the same count before and after is a check that the two systems have the
same runs). ``--before DIR``: the same cells with the package of another checkout (e.g.
``git archive main | tar -x -C DIR``), compiled by that checkout's compiler.

    python scripts/bench_parallel_nodes.py [--sizes 2x2,2x3,3x3,4x3,4x4] [--kinds ParallelAll]
                                           [--runs 3] [--before DIR] [--timeout 300]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def mission(n: int) -> str:
    """``n`` conditions ``Ci`` (false at first) and actions ``Ai`` that make them true."""
    conds = ", ".join(f'"C{i}"' for i in range(n))
    lines = ['semantics = "btcpp"', f'name = "parallel{n}"', f"conditions = [{conds}]",
             'spec = "G F A0_s"', "[init]", *(f"C{i} = false" for i in range(n))]
    for i in range(n):
        lines += [f"[actions.A{i}]", "running_bound = 1", "may_fail = true",
                  f'results = ["C{i}"]']
    return "\n".join(lines) + "\n"


def xml(kind: str, outer: int, inner: int) -> str:
    """``outer`` nodes of ``kind`` with ``inner`` ``Fallback(Ci, Ai)`` each, under one more."""
    kids = []
    for i in range(outer):
        leaves = "".join(f'<Fallback><Condition ID="C{i * inner + j}"/>'
                         f'<Action ID="A{i * inner + j}"/></Fallback>' for j in range(inner))
        kids.append(f'      <{kind} name="Inner{i}">{leaves}</{kind}>')
    body = "\n".join(kids)
    return (f'<root BTCPP_format="4" main_tree_to_execute="Main">\n  <BehaviorTree ID="Main">\n'
            f'    <{kind} name="Outer">\n{body}\n    </{kind}>\n  </BehaviorTree>\n</root>\n')


def reachable(system, upto: int) -> int | None:
    """The number of reachable states (None: more than ``upto``)."""
    from smtbt.explore import stepper
    st = stepper(system)
    seen = set(st.initial())
    todo = list(seen)
    while todo:
        for _, nxt in st.successors(todo.pop()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
                if len(seen) > upto:
                    return None
    return len(seen)


def one(kind: str, outer: int, inner: int, runs: int, upto: int) -> dict:
    """One cell in this process (the ``smtbt`` on ``sys.path``): median compile seconds."""
    from smtbt.compiler import compile_system
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.btcpp_xml import parse_xml
    m = parse_mission(mission(outer * inner), "parallel.toml")
    tree = parse_xml(xml(kind, outer, inner), "parallel.xml", m)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        try:
            system = compile_system(m, tree)
        except Exception as e:   # noqa: BLE001 - "too large" before: reported in the table
            return {"error": str(e).split(" (")[0][-60:], "seconds": time.perf_counter() - t0}
        times.append(time.perf_counter() - t0)
        if times[-1] > 20:       # a slow compile: one run is the measurement
            break
    return {"seconds": statistics.median(times), "runs": len(times),
            "locations": len(system.locations), "transitions": len(system.transitions),
            "states": reachable(system, upto)}


def cell(package: Path, kind: str, outer: int, inner: int, runs: int, upto: int,
         timeout: float) -> dict:
    env = dict(os.environ, PYTHONPATH=str(package), PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, __file__, "--one", f"{kind}:{outer}x{inner}", "--runs", str(runs),
           "--states-upto", str(upto)]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout,
                           cwd=package)
    except subprocess.TimeoutExpired:
        return {"error": f"over {timeout:.0f} s", "seconds": timeout}
    if p.returncode != 0:
        return {"error": p.stderr.strip().splitlines()[-1][:60], "seconds": 0.0}
    return json.loads(p.stdout)


def _cells(r: dict, runs_asked: int) -> list[str]:
    if "error" in r:
        return [f"{r['seconds']:.2f} ({r['error']})", "-", "-", "-"]
    states = "> upto" if r["states"] is None else str(r["states"])
    runs = "" if r["runs"] >= runs_asked else f" ({r['runs']} run)"
    return [f"{r['seconds']:.2f}{runs}", str(r["locations"]), str(r["transitions"]), states]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="2x2,2x3,3x3,4x3,4x4")
    ap.add_argument("--kinds", default="ParallelAll")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--before", type=Path, help="another checkout's root (its smtbt/)")
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--states-upto", type=int, default=200_000)
    ap.add_argument("--one", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.one:
        kind, size = args.one.split(":")
        outer, inner = map(int, size.split("x"))
        print(json.dumps(one(kind, outer, inner, args.runs, args.states_upto)))
        return 0
    sides = ([("before", args.before)] if args.before else []) + [("after", ROOT)]
    head = ["kind", "k x m", "leaves"]
    for side, _ in sides:
        head += [f"{side}: compile s", "locations", "transitions", "reachable states"]
    print(f"median of {args.runs} compiles in a fresh process; reachable states explored up "
          f"to {args.states_upto}")
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    for kind in args.kinds.split(","):
        for size in args.sizes.split(","):
            outer, inner = map(int, size.split("x"))
            row = [kind, size, str(outer * inner)]
            for _, package in sides:
                row += _cells(cell(package, kind, outer, inner, args.runs, args.states_upto,
                                   args.timeout), args.runs)
            print("| " + " | ".join(row) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
