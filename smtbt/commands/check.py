"""``smtbt check``: verify a hand-written tree against a mission's spec (or another formula)."""

from __future__ import annotations

import argparse
import json
import sys

from .. import logic as L

from ..result_text import format_result, result_json
from ..errors import SmtbtError
from ..limits import phase
from ..verify import ENGINES, Options, Verdict, check
from .arguments import add_time_limit_arg, add_tree_args, file_name, positive_float, positive_int
from .ci_output import add_ci_args, run_trees
from .inputs import describe, load_inputs, print_header
from .signals import StatusLine, is_interrupt, plain

EXIT = {Verdict.HOLDS: 0, Verdict.VIOLATED: 1, Verdict.UNKNOWN: 4}
DEFAULT_ENGINE = "auto"  # explicit within a state budget, symbolic beyond it


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("check", help="check a tree against a mission's LTL spec",
                       description="Check a tree against the mission's spec (or --spec). With a "
                                   "tree FILE.xml alone, its mission is the one `smtbt init "
                                   "FILE.xml` writes; several FILE.xml: each so, one after "
                                   "the other. Exit status: 0 holds, 1 violated, 2 bad input, "
                                   "4 unknown (or a time or memory limit stopped a phase); "
                                   "several trees: the first of 2, 1, 4 that occurred, else 0.")
    add_tree_args(p, infer=True)
    p.add_argument("--all-specs", action="store_true",
                   help="check the mission's spec and each of its named specs ([specs]): one "
                        "result each (one JUnit test case each); the exit status is the most "
                        "serious one")
    add_ci_args(p)
    add_engine_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("-v", "--verbose", action="store_true",
                   help="the verdict line names the engine's method, bound and states (as "
                        "--json does), and an undecided check's reason each proof attempt")
    p.add_argument("--replay-test", metavar="FILE", type=file_name,
                   help="btcpp: write a standalone pytest FILE that replays the counterexample "
                        "in BehaviorTree.CPP and fails while the tree can still make it (a "
                        "regression test for your repository)")
    p.add_argument("--render", metavar="FILE", type=file_name,
                   help="draw the counterexample, if any, to FILE (.svg, .png or .dot): the "
                        "tree once per tick, ticked nodes coloured by status, the loop marked")
    p.add_argument("--report", metavar="FILE", type=file_name,
                   help="write a self-contained HTML report to FILE (no network needed): the "
                        "verdict, the tree, and the counterexample as a timeline to step through")
    p.set_defaults(run=run)


def add_engine_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--engine", default=DEFAULT_ENGINE, choices=sorted(ENGINES),
                   help=f"verification engine (default: {DEFAULT_ENGINE})")
    add_limit_args(p)


def add_limit_args(p: argparse.ArgumentParser) -> None:
    d = Options()
    p.add_argument("--bound", type=positive_int, default=d.bound, metavar="K",
                   help=f"symbolic engine: deepest BMC unrolling (default {d.bound})")
    p.add_argument("--solver-timeout", type=positive_float, default=None, metavar="SEC",
                   help="symbolic engine: seconds per solver query")
    p.add_argument("--max-states", type=positive_int, default=d.max_states, metavar="N",
                   help=f"explicit engine: give up beyond N states (default {d.max_states})")
    add_time_limit_arg(p, what="give up (verdict unknown)")


def options_from(args: argparse.Namespace, share: int = 1, **extra) -> Options:
    """The engine's options; its time limit is what is left of the command's (of
    ``--time-limit``, counted from the start: parsing and compiling took their part), split
    evenly among ``share`` engines still to run."""
    budget = getattr(args, "budget", None)
    limit = args.time_limit
    if budget is not None and budget.deadline is not None:
        limit = max(budget.remaining() / share, 0.001)
    return Options(bound=args.bound, solver_timeout=args.solver_timeout,
                   max_states=args.max_states, time_limit=limit, **extra)


def engine_phase(args: argparse.Namespace, engine: str, status: StatusLine):
    """The phase of the command's budget in which ``engine`` runs (its status line says how
    far it got)."""
    return phase(getattr(args, "budget", None), engine_phase_name(engine),
                 lambda: plain(status.text))


def engine_phase_name(engine: str) -> str:
    return f"checking with the {engine} engine"


def interrupted(args: argparse.Namespace, engine: str, status: StatusLine) -> int:
    """Ctrl-C in an engine: the line every phase prints, from the command's start."""
    budget = getattr(args, "budget", None)
    return status.interrupted(engine_phase_name(engine),
                              budget.elapsed() if budget is not None else None)


def write_replay_test(path: str, inputs, system, lasso) -> None:
    """The replay test, beside the user's XML (or with the tree written as XML beside it)."""
    import os
    from pathlib import Path

    from ..export.btcpp_xml import to_xml
    from ..export.replay import replay_test
    out = Path(path)
    xml_path = None
    if inputs.tree_source.endswith(".xml"):
        xml = os.path.relpath(Path(inputs.tree_source).resolve(), out.resolve().parent)
    else:
        xml_path = out.with_suffix(".xml")
        xml = xml_path.name
    text = replay_test(system, inputs.formula, lasso, xml)   # refuses before anything is written
    try:
        if xml_path is not None:
            xml_path.write_text(to_xml(system, inputs.formula), encoding="utf-8")
        out.write_text(text, encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write {e.filename or path}: {e.strerror}") from None
    beside = f" (with the tree as {xml_path}, which it loads)" if xml_path is not None else ""
    print(f"replay test written to {path}{beside}: it fails while BehaviorTree.CPP can still "
          f"make this counterexample", file=sys.stderr)


WORDS = {0: "hold", 1: "violated", 2: "bad input", 4: "undecided"}


def run(args: argparse.Namespace) -> int:
    if getattr(args, "all_specs", False) and getattr(args, "spec", None):
        raise SmtbtError("--all-specs checks every spec of the mission: drop --spec")
    return run_trees(args, check_all_specs if args.all_specs else check_tree, WORDS)


def check_all_specs(args: argparse.Namespace) -> tuple[int, list]:
    """The mission's spec and each named spec on one tree, one after the other (as many
    ``smtbt check --spec @NAME`` runs); the most serious exit status (2, 1, 4, else 0)."""
    from .ci_output import SEVERITY
    from .inputs import mission_of
    mission = mission_of(args)
    names = [name for name, _ in mission.specs]
    same = any(text.strip() == mission.spec_text.strip() for _, text in mission.specs)
    codes, cases = [], []
    for k, name in enumerate(([] if same else [None]) + names):   # the spec once, by its name
        sub = argparse.Namespace(**vars(args))
        sub.spec, sub.inferred_said = (None if name is None else f"@{name}"), True
        if sub.format == "text":
            print(("" if k == 0 else "\n") + f"-- {'spec' if name is None else name} --")
        code, found = check_tree(sub)
        codes.append(code)
        cases += found
        if code == 130:
            return code, cases
    return next((c for c in SEVERITY if c in codes), max(codes)), cases


def spec_name(args: argparse.Namespace, inputs) -> tuple[str, str]:
    """The checked spec's name and rule id in a report: a named spec of the mission
    (``spec/NAME``), the mission's own spec (``spec``), or a formula given with ``--spec``
    (named by its text, rule ``spec/custom``)."""
    value = getattr(args, "spec", None)
    if not value:
        return "spec", "spec"
    if value.startswith("@") and value[1:] in dict(inputs.mission.specs):
        return value[1:], f"spec/{value[1:]}"
    return L.to_text(inputs.formula), "spec/custom"


def check_tree(args: argparse.Namespace) -> tuple[int, list]:
    """Check one tree; print the text or JSON output (``--format``); the exit status and the
    check's CI case."""
    from ..export.ci_cases import check_case
    inputs = load_inputs(args)
    system = inputs.system()
    if getattr(args, "render", None):
        from ..export.files import PICTURE_FORMATS, format_of
        format_of(args.render, PICTURE_FORMATS)   # a bad extension fails before the check
    if getattr(args, "report", None) is not None:
        from ..export.html_report import check_target
        check_target(args.report)                 # so does a report path that cannot be written
    if args.format == "text":
        print_header(inputs)        # what is checked, before a check that may take minutes
        sys.stdout.flush()
    status = StatusLine(f"check ({args.engine})")
    try:
        with status.noting_ctrl_c(), engine_phase(args, args.engine, status):
            result = check(system, inputs.formula, args.engine,
                           options_from(args, progress=status))
    except (KeyboardInterrupt, Exception) as e:
        if not is_interrupt(e):
            raise
        return interrupted(args, args.engine, status), []
    if status.noted:                # Ctrl-C struck where Python drops exceptions
        return interrupted(args, args.engine, status), []
    status.clear()
    if getattr(args, "render", None):
        if result.counterexample is not None:
            from ..export.files import write_counterexample
            write_counterexample(args.render, system, result.counterexample, inputs.formula)
        else:
            print(f"smtbt: no counterexample to draw; {args.render} not written",
                  file=sys.stderr)
    if getattr(args, "replay_test", None):
        if result.counterexample is not None:
            write_replay_test(args.replay_test, inputs, system, result.counterexample)
        else:
            print(f"smtbt: no counterexample to replay (verdict {result.verdict.value}); "
                  f"{args.replay_test} not written", file=sys.stderr)
    explanation = None
    if result.counterexample is not None:
        from ..verify.why import why
        explanation = why(inputs.formula, result.counterexample)
    if getattr(args, "report", None) is not None:
        from ..export.html_report import check_report, write_report
        write_report(args.report, check_report(describe(inputs), system, inputs.formula, result))
    text = format_result(result, system, getattr(args, "verbose", False))
    if explanation is not None:
        text += f"\nwhy: {explanation.text}"
    if args.format == "json":
        out = {**describe(inputs), **result_json(result, system)}
        if explanation is not None:
            out["reason"] = explanation.to_json()
        print(json.dumps(out))
    elif args.format == "text":
        print(text)
        if result.verdict is Verdict.UNKNOWN and args.engine == "symbolic":
            print("hint: --engine explicit decides every spec whose state space fits in "
                  "--max-states")
    name, rule = spec_name(args, inputs)
    case = check_case(system, inputs.tree_source, name, L.to_text(inputs.formula), result,
                      text, explanation.positions if explanation is not None else (), rule)
    return EXIT[result.verdict], [case]
