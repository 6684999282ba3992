"""``smtbt lint``: defects of a tree, from the reachable states of its compiled system."""

from __future__ import annotations

import argparse
import json
import sys
import time

from ..lint import DEFAULT_MAX_STATES, lint
from ..result_text import count
from .arguments import add_bt_arg, add_mission_arg, add_time_limit_arg, positive_int
from .ci_output import add_ci_args, run_trees
from .inputs import describe, load_inputs
from .signals import StatusLine

EXIT_CLEAN, EXIT_FINDINGS, EXIT_UNDECIDED = 0, 1, 4


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("lint", help="find defects of a tree (unreachable nodes, nodes that "
                                    "never succeed, livelocks, ...) from its reachable states",
                       description="Report defects of a tree, each with its location and a "
                                   "one-line reason, judged on every reachable state of the "
                                   "compiled system (docs/lint.md). Exit status: 0 clean, 1 "
                                   "findings, 2 bad input, 4 no finding but the state budget, "
                                   "the time limit or the memory budget ran out before every "
                                   "rule was decided, 130 interrupted (Ctrl-C) with no "
                                   "finding; several trees FILE.xml: the first of 2, 1, 4 that "
                                   "occurred, else 0.")
    add_mission_arg(p, infer=True)
    add_bt_arg(p, required=False)
    add_ci_args(p)
    p.add_argument("--max-states", type=positive_int, default=DEFAULT_MAX_STATES, metavar="N",
                   help=f"explore at most N states (default {DEFAULT_MAX_STATES}); beyond it "
                        f"only witnessed findings are reported")
    add_time_limit_arg(p, what="stop (compiling, or exploring: then only witnessed findings "
                               "are reported)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


WORDS = {0: "clean", 1: "with findings", 2: "bad input", 4: "undecided"}
# what each rule asks of a tree (SARIF's rule descriptions; docs/lint.md, "The rules")
SUMMARIES = {
    "unreachable": "every node is ticked in some run",
    "action-never-ticked": "every mission action is ticked in some run",
    "never-succeeds": "every node whose type can succeed succeeds in some run",
    "never-fails": "every node whose type can fail fails in some run",
    "parallel-threshold": "every Parallel threshold is met in some run",
    "retry-livelock": "no RetryUntilSuccessful num_attempts=-1 retries forever",
    "constant-condition": "every condition that is not volatile changes in some run",
    "reactive-multiple-running": "no reactive node has two children RUNNING together "
                                 "(BehaviorTree.CPP issue #573)",
    "port-written-never-read": "every port written is read",
    "written-never-read": "every blackboard entry a node writes is read by some node",
    "read-before-write": "no run reads a blackboard entry before it is written",
}


def run(args: argparse.Namespace) -> int:
    return run_trees(args, lint_tree, WORDS)


def lint_tree(args: argparse.Namespace) -> tuple[int, list]:
    """Lint one tree; print the text or JSON output (``--format``); the exit status and one
    CI case per rule."""
    from ..export.ci_cases import lint_cases
    from ..lint import RULES
    inputs = load_inputs(args)
    system = inputs.system()
    status = StatusLine("lint")
    t0 = time.perf_counter()
    with status.ticking():
        report = lint(system, inputs.tree_source, args.max_states, progress=status,
                      budget=getattr(args, "budget", None))
    seconds = time.perf_counter() - t0
    status.clear()
    if report.limit is not None:
        print(f"smtbt: {report.limit}", file=sys.stderr)
    if args.format == "json":
        d = describe(inputs)
        d.pop("spec", None)
        print(json.dumps({**d, **report.to_json()}))
    elif args.format == "text":
        for f in report.findings:
            print(f.text())
        for note in report.notes:
            print(f"note: {note}")
        print(f"{count(len(report.findings), 'finding')}; {count(report.states, 'state')} explored"
              f"{'' if report.complete else ' (incomplete)'}")
    cases = lint_cases(report.findings, inputs.tree_source, RULES, report.undecided,
                       SUMMARIES, seconds)
    if report.findings:
        return EXIT_FINDINGS, cases
    if report.interrupted:
        return 130, cases
    return (EXIT_CLEAN if report.complete else EXIT_UNDECIDED), cases
