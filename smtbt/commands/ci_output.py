"""``check`` and ``lint`` in a pipeline: several tree files in one command, ``--format
text|json|sarif|junit`` and ``--output FILE``.

A command's per-tree function returns its exit status and its CI cases
(:mod:`smtbt.export.ci_cases`); :func:`run_trees` runs it on every tree named, keeps going past
a tree that cannot be read (its one-line error on stderr, an error case in the report), and
exits with the most serious status: 2 (bad input), then 1 (violated, findings), then 4
(undecided), else 0. Ctrl-C stops at once (130); so does a time or memory limit (4), after the
SARIF or JUnit report is written, its tree undecided.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Callable

from .. import __version__
from ..errors import SmtbtError
from ..limits import LimitReached
from .arguments import file_name

if TYPE_CHECKING:     # the report's modules load only when a command runs
    from ..export.ci_cases import Case

FORMATS = ("text", "json", "sarif", "junit")
SEVERITY = (2, 1, 4, 0)          # the exit status of several trees: the first one that occurred
INTERRUPTED = 130

TreeRun = Callable[[argparse.Namespace], "tuple[int, list[Case]]"]


def add_ci_args(p: argparse.ArgumentParser) -> None:
    """More tree files, ``--format`` and ``--output``."""
    p.add_argument("more", nargs="*", metavar="TREE.xml",
                   help="more BT.CPP tree files, each checked under its inferred mission "
                        "(as the first): one line per verdict or finding, at its "
                        "file:line:col, and a summary line")
    p.add_argument("--format", choices=FORMATS, default=None,
                   help="text (default), json (as --json), sarif (SARIF 2.1.0, for code "
                        "scanning) or junit (JUnit XML, one test case per spec or rule)")
    p.add_argument("--output", "-o", metavar="FILE", type=file_name, default=None,
                   help="write the --format output to FILE instead of standard output")


def output_format(args: argparse.Namespace) -> str:
    """The output format: ``--format``, or json with ``--json``."""
    fmt = getattr(args, "format", None)
    if fmt is None:
        return "json" if getattr(args, "json", False) else "text"
    if getattr(args, "json", False) and fmt != "json":
        raise SmtbtError(f"--json and --format {fmt}: give one of them")
    return fmt


def _trees(args: argparse.Namespace) -> list[str]:
    more = list(getattr(args, "more", []) or [])
    if not more:
        return [args.mission]
    if getattr(args, "bt", None) is not None:
        raise SmtbtError(f"several trees ({args.mission}, {more[0]}, ...) and --bt: give "
                         f"the tree files alone (each under its inferred mission), or one "
                         f"mission with --bt")
    for f in [args.mission] + more:
        if not f.lower().endswith(".xml"):
            raise SmtbtError(f"{f}: with several arguments, each is a tree file FILE.xml "
                             f"(a mission with --bt checks one tree)")
    return [args.mission] + more


def _check_output(path: str | None) -> None:
    if path is None:
        return
    parent = Path(path).resolve().parent
    if not parent.is_dir():
        raise SmtbtError(f"cannot write --output {path}: no folder {parent}")
    if Path(path).is_dir():
        raise SmtbtError(f"cannot write --output {path}: it is a folder")


def _write(text: str, path: str | None) -> None:
    if path is None:
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write --output {path}: {e.strerror}") from None


def _error_case(tree: str, e: SmtbtError) -> "Case":
    from ..export.ci_cases import Where, error_case
    where = Where(e.source or tree, e.line, e.column if e.line is not None else None)
    return error_case(tree, "input", str(e), where)


def run_trees(args: argparse.Namespace, one: TreeRun, words: dict[int, str]) -> int:
    """Run ``one`` on each tree named; print the ``--format`` report; the exit status.

    ``words``: what each exit status means, for the summary of several trees."""
    fmt = output_format(args)
    trees = _trees(args)
    _check_output(args.output)
    if args.output is not None and fmt in ("text",):
        raise SmtbtError("--output writes a report: give --format json, sarif or junit too")
    args.format = fmt
    capture = io.StringIO() if fmt == "json" and args.output is not None else None
    with contextlib.redirect_stdout(capture) if capture is not None else \
            contextlib.nullcontext():
        codes, cases, limit = _each(args, trees, one, fmt)
    if capture is not None:
        _write(capture.getvalue(), args.output)
    if limit is not None and fmt not in ("sarif", "junit"):
        raise limit
    if codes and codes[-1] == INTERRUPTED:
        return INTERRUPTED
    status = next((c for c in SEVERITY if c in codes), max(codes)) if limit is None else 4
    if len(trees) > 1 and fmt == "text":
        parts = [f"{codes.count(c)} {words.get(c, f'exit status {c}')}"
                 for c in (0, 1, 4, 2) if codes.count(c)]
        print(f"{len(trees)} trees: {', '.join(parts)}")
    command = " ".join(["smtbt", args.command] + trees)
    if fmt == "sarif":
        from ..export.sarif import sarif_text
        _write(sarif_text(cases, __version__, command, status), args.output)
    elif fmt == "junit":
        from ..export.junit import junit_xml
        _write(junit_xml(cases, f"smtbt {args.command}"), args.output)
    if limit is not None:      # the report is written: now the limit's line, exit status 4
        raise limit
    return status


def tree_lines(tree: str, cases: "list[Case]") -> list[str]:
    """One tree's lines among several: each verdict, each finding or undecided spec, at its
    ``file:line:col``; a tree with nothing to say, ``FILE: clean``. A tree that could not be
    read has its line on stderr already."""
    from ..export.ci_cases import ERROR, FAIL, PASS
    out = []
    for c in cases:
        where = c.where.text() if c.where is not None else c.suite
        if c.outcome == FAIL or (c.outcome != PASS and c.outcome != ERROR and c.alert) or \
                (c.outcome == PASS and c.rule.startswith("spec")):
            named = "" if c.rule in ("spec", "spec/custom") else f"{c.name}: "
            out.append(f"{where}: {named}{c.message}")
    if not out and not any(c.outcome == ERROR for c in cases):
        out.append(f"{tree}: clean")
    return out


def _each(args: argparse.Namespace, trees: list[str], one: TreeRun,
          fmt: str) -> "tuple[list[int], list[Case], LimitReached | None]":
    """The exit status and cases of each tree, in order, stopping after an interrupt or at a
    time or memory limit (which is returned, its tree an undecided case: the command's limit
    covers every tree, so the next ones would stop too)."""
    codes: list[int] = []
    cases: list["Case"] = []
    for k, tree in enumerate(trees):
        sub = argparse.Namespace(**vars(args))
        sub.mission, sub.more = tree, []
        compact = len(trees) > 1 and fmt == "text"
        if compact:
            sub.format = "lines"            # the tree's lines are printed here, from its cases
        try:
            code, found = one(sub)
        except LimitReached as e:
            from ..export.ci_cases import limit_case
            cases.append(limit_case(tree, str(e)))
            codes.append(4)
            return codes, cases, e
        except SmtbtError as e:
            if len(trees) == 1 and fmt in ("text", "json"):
                raise                           # one tree: the CLI's one line, as ever
            print(f"smtbt: error: {e}", file=sys.stderr)
            code, found = 2, [_error_case(tree, e)]
        codes.append(code)
        cases += found
        if compact:
            for line in tree_lines(tree, found):
                print(line)
        if code == INTERRUPTED:
            break
    return codes, cases, None
