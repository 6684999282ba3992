"""``smtbt compare``: run the explicit and the symbolic engine on one check, side by side.

Agreement between the engines is itself a test of both (they share only the compiled
system), so a disagreement is reported loudly with its own exit status.
"""

from __future__ import annotations

import argparse
import json
import sys

from ..result_text import count, reason_text, result_json, shown
from ..verify import BASE_ENGINES, Result, Verdict, check
from .check import add_limit_args, engine_phase, interrupted, options_from
from .arguments import add_tree_args, file_name
from .inputs import describe, load_inputs, print_header
from .signals import StatusLine, is_interrupt

ENGINES = BASE_ENGINES      # each engine with a method of its own
BOTH_HOLD, BOTH_VIOLATED, DISAGREE, UNDECIDED = 0, 1, 3, 4


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "compare", help="run both engines on one check and print them side by side",
        description="Run the explicit and the symbolic engine on the same check. Exit status: "
                    "0 both hold, 1 both violated, 2 bad input, 3 the engines disagree (a bug "
                    "in one of them), 4 undecided (an engine returned unknown).")
    add_tree_args(p)
    add_limit_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("-v", "--verbose", action="store_true",
                   help="name each engine's method, its bound and the automaton's and the "
                        "product's states (as --json does)")
    p.add_argument("--report", metavar="FILE", type=file_name,
                   help="write a self-contained HTML report to FILE (no network needed): both "
                        "verdicts side by side and the counterexamples to step through")
    p.set_defaults(run=run)


def status(results: dict[str, Result]) -> int:
    """The exit status of a comparison (see the command's description)."""
    verdicts = {r.verdict for r in results.values()}
    if Verdict.HOLDS in verdicts and Verdict.VIOLATED in verdicts:
        return DISAGREE
    if Verdict.UNKNOWN in verdicts:
        return UNDECIDED
    return BOTH_HOLD if verdicts == {Verdict.HOLDS} else BOTH_VIOLATED


def size(result: Result, verbose: bool = False) -> str:
    """The engine's problem size: the tree's states (and with the spec's automaton), or the
    solver's variables and clauses and the runs' length; ``verbose``: the stats' own names
    (automaton states, product states, bound), as ``--json`` has them."""
    s = result.stats
    if result.engine == "explicit":
        names = ((("states", "states"), ("automaton_states", "automaton states"),
                  ("product_states", "product states")) if verbose else
                 (("states", "states of the tree"), ("product_states", "with the spec")))
        parts = [f"{s[k]} {label}" for k, label in names if k in s]
    else:
        parts = [f"{s[k]} {k}" for k in ("variables", "clauses") if k in s]
        if not verbose and parts:
            parts[-1] += " in the solver"
        if result.bound is not None:
            parts.append(f"bound {result.bound}" if verbose else
                         f"runs of up to {count(result.bound, 'event')}")
    return ", ".join(parts) or "-"


def run(args: argparse.Namespace) -> int:
    inputs = load_inputs(args)
    system = inputs.system()
    if getattr(args, "report", None) is not None:
        from ..export.html_report import check_target
        check_target(args.report)       # before the engines run
    results = {}
    for k, name in enumerate(ENGINES):
        line = StatusLine(f"compare ({name})")
        try:
            with line.noting_ctrl_c(), engine_phase(args, name, line):
                results[name] = check(system, inputs.formula, name,
                                      options_from(args, len(ENGINES) - k, progress=line))
        except (KeyboardInterrupt, Exception) as e:
            if not is_interrupt(e):
                raise
            return interrupted(args, name, line)
        if line.noted:              # Ctrl-C struck where Python drops exceptions
            return interrupted(args, name, line)
        line.clear()
    code = status(results)
    if getattr(args, "report", None) is not None:
        from ..export.html_report import compare_report, write_report
        write_report(args.report, compare_report(describe(inputs), system, inputs.formula,
                                                 results))
    if args.json:
        out = {**describe(inputs), "engines": {n: result_json(r) for n, r in results.items()},
               "agree": code != DISAGREE, "status": code}
        print(json.dumps(out))
    else:
        print_header(inputs)
        print(table(results, args.verbose))
        for n, r in results.items():
            if r.verdict is Verdict.UNKNOWN and r.reason:
                print(f"{n} unknown: {r.reason if args.verbose else reason_text(r.reason)}")
    if code == DISAGREE:
        print("smtbt: ENGINES DISAGREE: "
              + ", ".join(f"{n} says {r.verdict.value}" for n, r in results.items())
              + " -- this is a bug in one of them; please report it with the command line",
              file=sys.stderr)
    return code


def table(results: dict[str, Result], verbose: bool = False) -> str:
    """The engines side by side: what each showed in words (``verbose``: its method's
    name), its counterexample's length, time and problem size."""
    rows = [("", *results)]
    rows.append(("verdict", *[r.verdict.value for r in results.values()]))
    if verbose:
        rows.append(("method", *[r.method or "-" for r in results.values()]))
    else:
        rows.append(("how", *[shown(r) for r in results.values()]))
    rows.append(("counterexample", *[count(r.length, "event") if r.length is not None else "-"
                                     for r in results.values()]))
    rows.append(("time", *[f"{r.seconds * 1000:.1f} ms" for r in results.values()]))
    rows.append(("size", *[size(r, verbose) for r in results.values()]))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip()
                     for row in rows)
