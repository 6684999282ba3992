#!/usr/bin/env python3
"""Nested Parallel nodes (issue 21): compile time and system size, before and after.

The family: ``k`` Parallel nodes of ``m`` ``Fallback(Ci, Ai)`` each, under one Parallel of the
same kind (``ParallelAll``, or ``Parallel`` with its default thresholds), over a mission where
each ``Ai`` may run a tick, may fail, and makes ``Ci`` true (:func:`mission`, :func:`xml`).
Each cell compiles the tree in a fresh process (``--runs`` times, the median is printed) and
reports the system's locations and transitions and its reachable states (explored up to
``--states-upto``). "same runs": the reachable graphs before and after are bisimilar, labelled
by event, conditions and tick ends (so the two systems have the same runs; their state counts
may differ, as duplicate halt locations before made copies of a state). ``--before DIR``: the same cells with the package of another checkout (e.g.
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
import tempfile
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


def reachable(system, upto: int) -> dict | None:
    """The reachable graph (None: more than ``upto`` states): per state its label (the last
    event, the true conditions, whether a tick starts next) and its successors, by number;
    ``initial`` the initial states' numbers."""
    from smtbt.explore import stepper
    st = stepper(system)
    number: dict = {}
    labels: list = []
    succ: list[list[int]] = []

    def visit(x) -> int:
        if x not in number:
            pc, conds, _, ev = x
            number[x] = len(labels)
            labels.append([system.events[ev] if ev >= 0 else "", sorted(st.conds(conds)),
                           system.locations[pc].tick_start])
            succ.append([])
            todo.append(x)
        return number[x]

    todo: list = []
    initial = [visit(x) for x in st.initial()]
    while todo:
        x = todo.pop()
        if len(labels) > upto:
            return None
        succ[number[x]] = sorted({visit(y) for _, y in st.successors(x)})
    return {"labels": labels, "succ": succ, "initial": initial}


def bisimilar(a: dict, b: dict) -> bool:
    """Do the two reachable graphs have the same runs, label for label? (Strong bisimulation
    of their initial states, by partition refinement over the two graphs side by side: the
    state numbers differ, the systems' variables may too.)"""
    n = len(a["labels"])
    labels = [json.dumps(x) for x in a["labels"] + b["labels"]]
    succ = a["succ"] + [[n + y for y in ys] for ys in b["succ"]]
    block = labels
    while True:
        sig = [(block[i], tuple(sorted({block[j] for j in succ[i]}))) for i in range(len(succ))]
        ids: dict = {}
        new = [ids.setdefault(x, len(ids)) for x in sig]
        if len(ids) == len(set(block)):
            break
        block = new
    first = {block[i] for i in a["initial"]}
    return first == {block[n + i] for i in b["initial"]}


def one(kind: str, outer: int, inner: int, runs: int, upto: int,
        graph: Path | None = None) -> dict:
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
            text = str(e)
            why = "refused: too large" if "too large" in text else text.split(": ")[-1][:40]
            return {"error": why, "seconds": time.perf_counter() - t0}
        times.append(time.perf_counter() - t0)
        if times[-1] > 20:       # a slow compile: one run is the measurement
            break
    g = reachable(system, upto)
    if g is not None and graph is not None:
        graph.write_text(json.dumps(g))
    return {"seconds": statistics.median(times), "runs": len(times),
            "locations": len(system.locations), "transitions": len(system.transitions),
            "states": None if g is None else len(g["labels"])}


def cell(package: Path, kind: str, outer: int, inner: int, runs: int, upto: int,
         timeout: float, graph: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(package), PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, __file__, "--one", f"{kind}:{outer}x{inner}", "--runs", str(runs),
           "--states-upto", str(upto), "--graph", str(graph)]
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
    ap.add_argument("--graph", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.one:
        kind, size = args.one.split(":")
        outer, inner = map(int, size.split("x"))
        print(json.dumps(one(kind, outer, inner, args.runs, args.states_upto, args.graph)))
        return 0
    sides = ([("before", args.before)] if args.before else []) + [("after", ROOT)]
    head = ["kind", "k x m", "leaves"]
    for side, _ in sides:
        head += [f"{side}: compile s", "locations", "transitions", "reachable states"]
    if args.before:
        head.append("same runs")
    print(f"median of {args.runs} compiles in a fresh process; reachable states explored up "
          f"to {args.states_upto}")
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    for kind in args.kinds.split(","):
        for size in args.sizes.split(","):
            outer, inner = map(int, size.split("x"))
            row = [kind, size, str(outer * inner)]
            graphs = []
            with tempfile.TemporaryDirectory() as tmp:
                for side, package in sides:
                    path = Path(tmp) / f"{side}.json"
                    row += _cells(cell(package, kind, outer, inner, args.runs,
                                       args.states_upto, args.timeout, path), args.runs)
                    graphs.append(json.loads(path.read_text()) if path.exists() else None)
            if args.before:
                row.append("-" if None in graphs else
                           "yes" if bisimilar(graphs[0], graphs[1]) else "**no**")
            print("| " + " | ".join(row) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
