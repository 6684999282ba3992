"""``smtbt repair``: the fewest edits to a given tree that make the spec hold (issue 11).

A thin layer over :func:`smtbt.repair.repair`: the edits come out as a numbered script, the
repaired tree in the BT language, a diff of the XML when the tree came from XML, and the
verdicts of both engines on the result. Exit status 0 repaired (or already holding), 1 no
repair within the limits (or interrupted), 2 bad input.
"""

from __future__ import annotations

import argparse
import difflib
import json
import sys
import threading
from pathlib import Path

from ..errors import SmtbtError
from ..limits import LimitReached, phase, seconds_text
from ..result_text import count
from ..tree import to_text
from ..verify import BASE_ENGINES
from .arguments import (add_time_limit_arg, add_tree_args, file_name, positive_float,
                        positive_int)
from .inputs import describe, load_inputs, read_arg_text, registered
from .signals import PlainLines, stop_on_signals

REVERIFY = ("both", *BASE_ENGINES, "none")
REVERIFY_LIMIT = 30.0    # seconds for re-verifying the repaired tree (a symbolic proof may be slow)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("repair", help="find the fewest edits that make a tree satisfy the spec",
                       description="Search edit scripts (insert, delete, replace, wrap, move, "
                                   "swap) by number of edits, guided by counterexamples, for a "
                                   "tree that satisfies the spec; see docs/repair.md. Exit "
                                   "status: 0 repaired or already holding, 1 no repair within "
                                   "the limits, 2 bad input, 4 a time or memory limit stopped "
                                   "a phase before the search could answer.")
    add_tree_args(p)
    p.add_argument("--max-edits", type=positive_int, default=3, metavar="K",
                   help="look for scripts of at most K edits (default 3)")
    p.add_argument("--engine", choices=BASE_ENGINES, default="explicit",
                   help="the verifier in the search loop (default explicit); the answer is "
                        "re-verified by --reverify")
    p.add_argument("--reverify", choices=REVERIFY, default="both",
                   help="engines that check the repaired tree (default both)")
    add_time_limit_arg(p, 60.0, what="stop searching (and re-verifying)")
    p.add_argument("--max-candidates", type=positive_int, default=None, metavar="N",
                   help="stop after N candidate trees")
    p.add_argument("--max-states", type=positive_int, default=None, metavar="N",
                   help="explicit engine: states per check before it says unknown")
    p.add_argument("--no-localize", dest="localize", action="store_false",
                   help="try every edit of every tree, not only those that change a node the "
                        "counterexample ticks (the plain baseline)")
    p.add_argument("--allow-vacuous", action="store_true",
                   help="accept a tree that no longer ticks a node the spec names and the "
                        "given tree ticks (by default such a tree is no repair: it satisfies "
                        "the spec by switching that behaviour off)")
    p.add_argument("--out", metavar="FILE", type=file_name,
                   help="write the repaired tree to FILE: .xml keeps the rest of the given "
                        "XML file as it was; .bt writes the BT language")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--checkpoint", metavar="FILE", type=file_name,
                   help="save the search to FILE every few seconds and when it stops")
    p.add_argument("--checkpoint-every", type=positive_float, default=5.0, metavar="SEC",
                   help="seconds between checkpoints (default 5)")
    p.add_argument("--resume", metavar="FILE", type=file_name,
                   help="continue the search saved in FILE (same mission, tree, spec and "
                        "options); --time-limit is the time of this session")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..repair.repair_report import outcome_json, outcome_text, repaired_xml
    from ..repair.search import RepairOptions, repair
    from ..search.reverify import MIN_REVERIFY, REVERIFY as ENGINES_FOR, accepted, reverify
    from ..verify import Options
    budget = getattr(args, "budget", None)
    inputs = load_inputs(args)
    _check_out(args.out)
    from ..search.impossible import impossible_goal
    impossible = impossible_goal(inputs.mission, inputs.formula)
    if impossible is not None:      # no edit can help: say why, at once
        if args.json:
            print(json.dumps({**describe(inputs), "status": "impossible",
                              "repaired_tree": None, "impossible": impossible.to_json()}))
        else:
            print(f"no repair: {impossible.text}; no edit script was searched (make the goal "
                  f"reachable in the mission, or check another spec)")
        return 1
    check = Options() if args.max_states is None else Options(max_states=args.max_states)
    left = budget.remaining() if budget is not None else None   # parsing took its part
    options = RepairOptions(max_edits=args.max_edits, engine=args.engine,
                            time_limit=args.time_limit if left is None else left,
                            max_candidates=args.max_candidates,
                            localize=args.localize, allow_vacuous=args.allow_vacuous,
                            check=check)
    tty = sys.stderr.isatty()
    lines = None if tty else PlainLines("repair")   # a log: a plain line every 10 s
    stop = threading.Event()
    seen: list = []

    def progress(r) -> None:
        seen[:] = [r]
        if tty:
            _progress(r)
        elif lines is not None:
            lines(lambda: _plain_counts(r))
    try:
        with stop_on_signals(stop), phase(budget, "repairing",
                                          lambda: _plain_counts(seen[0]) if seen else ""):
            out = repair(inputs.mission, inputs.tree, inputs.formula, options,
                         progress=progress, stop=stop,
                         checkpoint=args.checkpoint or args.resume,
                         checkpoint_every=args.checkpoint_every, resume=args.resume)
    except LimitReached as e:    # the search was given what was left: say the user's limit
        if e.kind != "time" or budget is None or budget.time_limit is None:
            raise
        raise LimitReached("time", seconds_text(budget.time_limit), e.phase, e.how_far) from None
    if tty:
        sys.stderr.write("\r\033[K")
    verdicts: dict[str, str] = {}
    if out.status == "repaired" and args.reverify != "none":
        left = budget.remaining() if budget is not None else None
        limit = REVERIFY_LIMIT if left is None else min(REVERIFY_LIMIT, max(left, MIN_REVERIFY))
        with phase(budget, "re-verifying the repaired tree"):
            verdicts = reverify(inputs.mission, out.tree, inputs.formula, limit,
                                engines=ENGINES_FOR[args.reverify])
        if not accepted(verdicts) and "violated" in verdicts.values():  # pragma: no cover
            raise SmtbtError("internal error: the repaired tree was refuted on re-verification"
                             f" ({verdicts}); please report it")
    xml_text = xml_new = None
    if out.status == "repaired" and inputs.tree_source.endswith(".xml"):
        xml_text, _ = read_arg_text("@" + inputs.tree_source, "tree")   # the file read
        also = registered(args, inputs.mission, inputs.tree_source)
        xml_new = repaired_xml(xml_text, inputs, out.tree, getattr(args, "tree", None), also)
    diff = None
    if xml_new is not None:
        name = inputs.tree_source
        diff = "".join(difflib.unified_diff(xml_text.splitlines(True), xml_new.splitlines(True),
                                            name, args.out or name + " (repaired)"))
    if args.out and out.status == "repaired":
        _write(args.out, inputs, out.tree, xml_new)
    if args.json:
        d = {**describe(inputs), **outcome_json(out, inputs, verdicts, diff, args.max_edits)}
        # ``tree`` is the input in check's JSON and, for compatibility, the output here
        d["repaired_tree"] = d["tree"] if out.status == "repaired" else None
        print(json.dumps(d))
    else:
        print(outcome_text(out, inputs, describe(inputs), verdicts, diff, args.max_edits,
                           args.out))
    return 0 if out.status in ("repaired", "holds") else 1


def _check_out(path: str | None) -> None:
    """A bad ``--out`` fails before the search, not after it."""
    if path is not None and Path(path).suffix not in (".xml", ".bt"):
        raise SmtbtError(f"--out {path}: write the repair as .xml or .bt")


def _write(path: str, inputs, tree, xml_new: str | None) -> None:
    if path.endswith(".xml") and xml_new is None:
        from ..export.btcpp_xml import to_xml
        from ..compiler import compile_system
        text = to_xml(compile_system(inputs.mission, tree), inputs.formula)
    elif path.endswith(".xml"):
        text = xml_new
    else:
        text = to_text(tree) + "\n"
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write {path}: {e.strerror}") from None


def _plain_counts(r) -> str:
    """How far the repair got, in words for people."""
    c = r.counters
    return (f"trying {count(r.level, 'edit')} (of at most {r.options.max_edits}), "
            f"{count(c.candidates, 'candidate')}, {c.verified} verified")


def _progress(r) -> None:
    sys.stderr.write(f"\r\033[Krepair: {r.elapsed:6.1f} s  {_plain_counts(r)}")
    sys.stderr.flush()
