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
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Callable

from .. import __version__
from ..errors import SmtbtError
from ..limits import LimitReached
from ..result_text import count
from .arguments import file_name, positive_int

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
    p.add_argument("--jobs", "-j", type=positive_int, default=1, metavar="N",
                   help="check N trees at a time, each in a process of its own (default 1); "
                        "the output is in the trees' order all the same")
    p.add_argument("--project", metavar="FILE", type=file_name, default=None,
                   help="with no tree named: the project file (smtbt.toml, or pyproject.toml "
                        "with [tool.smtbt]) whose trees to check; default: the one in the "
                        "current folder or the nearest folder above it")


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


def _runs(args: argparse.Namespace) -> "tuple[list[tuple[str, dict[str, object]]], str | None]":
    """The runs of the command, each a tree file and the argument values that differ from the
    command line's (the mission, --bt, --spec, --tree), and the project file they come from
    (None: the trees were named on the command line)."""
    if args.mission is not None:
        if getattr(args, "project", None) is not None:
            raise SmtbtError(f"--project names the trees to check: drop {args.mission}, or "
                             f"drop --project")
        return [(t, {"mission": t, "more": []}) for t in _trees(args)], None
    from .project import find_project, load_project
    if getattr(args, "bt", None) is not None:
        raise SmtbtError("--bt gives the tree: give its mission first (smtbt "
                         f"{args.command} MISSION --bt TREE), or TREE.xml alone")
    path = Path(args.project) if getattr(args, "project", None) is not None else find_project()
    if path is None:
        raise SmtbtError(f"no tree given, and no project file (smtbt.toml, or pyproject.toml "
                         f"with [tool.smtbt]) in {Path.cwd()} or above: name a tree "
                         f"(smtbt {args.command} TREE.xml) or write a project file "
                         f"(docs/missions.md, 'A project file')")
    if not path.is_file():
        raise SmtbtError(f"--project {path}: no such file")
    project = load_project(path)
    runs: list[tuple[str, dict[str, object]]] = []
    seen = set()
    for e in project.entries:
        values: dict[str, object] = {"mission": e.mission or e.tree, "more": [],
                                     "bt": None if e.mission is None else "@" + e.tree,
                                     "tree": e.tree_id or getattr(args, "tree", None)}
        if args.command != "check":
            specs: list[str | None] = [None]
        elif getattr(args, "spec", None) or getattr(args, "all_specs", False):
            specs = [getattr(args, "spec", None)]     # the command line's, for every tree
        else:
            specs = list(e.specs) or [None]
        for spec in specs:
            key = (e.tree, e.mission, e.tree_id, spec)
            if key in seen:
                continue
            seen.add(key)
            runs.append((e.tree, {**values, "spec": spec} if args.command == "check"
                         else values))
    print(f"smtbt: project {project.source}: {count(len(project.trees), 'tree')}",
          file=sys.stderr)
    return runs, project.source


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
    """Run ``one`` on each tree named (or, with none, on each of the project file's); print
    the ``--format`` report; the exit status.

    ``words``: what each exit status means, for the summary of several trees."""
    fmt = output_format(args)
    runs, project = _runs(args)
    trees = [tree for tree, _ in runs]          # as named (a tree named twice: twice)
    if project is not None:                     # a project's tree under two specs: once
        trees = list(dict.fromkeys(trees))
    _check_output(args.output)
    if args.output is not None and fmt in ("text",):
        raise SmtbtError("--output writes a report: give --format json, sarif or junit too")
    args.format = fmt
    compact = fmt == "text" and (len(runs) > 1 or project is not None)
    capture = io.StringIO() if fmt == "json" and args.output is not None else None
    with contextlib.redirect_stdout(capture) if capture is not None else \
            contextlib.nullcontext():
        if getattr(args, "jobs", 1) > 1 and len(runs) > 1:
            codes, cases, limit = _each_in_processes(args, runs, one, fmt, compact)
        else:
            codes, cases, limit = _each(args, runs, one, fmt, compact)
    if capture is not None:
        _write(capture.getvalue(), args.output)
    if limit is not None and fmt not in ("sarif", "junit"):
        raise limit
    if codes and codes[-1] == INTERRUPTED:
        return INTERRUPTED
    status = next((c for c in SEVERITY if c in codes), max(codes)) if limit is None else 4
    if compact:
        parts = [f"{codes.count(c)} {words.get(c, f'exit status {c}')}"
                 for c in (0, 1, 4, 2) if codes.count(c)]
        what = count(len(trees), "tree")
        if len(runs) != len(trees):
            what += f", {count(len(runs), 'check' if args.command == 'check' else 'run')}"
        print(f"{what}: {', '.join(parts)}")
    command = " ".join(["smtbt", args.command] + (trees if project is None else
                                                  ["--project", project]))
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


def _sub(args: argparse.Namespace, values: dict[str, object], compact: bool
         ) -> argparse.Namespace:
    sub = argparse.Namespace(**vars(args))
    for k, v in values.items():
        setattr(sub, k, v)
    if compact:
        sub.format = "lines"            # the tree's lines are printed here, from its cases
    return sub


def _each(args: argparse.Namespace, runs: "list[tuple[str, dict[str, object]]]", one: TreeRun,
          fmt: str, compact: bool) -> "tuple[list[int], list[Case], LimitReached | None]":
    """The exit status and cases of each run, in order, stopping after an interrupt or at a
    time or memory limit (which is returned, its tree an undecided case: the command's limit
    covers every tree, so the next ones would stop too)."""
    codes: list[int] = []
    cases: list["Case"] = []
    for tree, values in runs:
        try:
            code, found = one(_sub(args, values, compact))
        except LimitReached as e:
            from ..export.ci_cases import limit_case
            cases.append(limit_case(tree, str(e)))
            codes.append(4)
            return codes, cases, e
        except SmtbtError as e:
            if len(runs) == 1 and fmt in ("text", "json") and not compact:
                raise                           # one tree: the CLI's one line, as ever
            print(f"smtbt: error: {e}", file=sys.stderr)
            code, found = 2, [_error_case(tree, e)]
        _record(tree, code, found, codes, cases, compact)
        if code == INTERRUPTED:
            break
    return codes, cases, None


def _record(tree: str, code: int, found: "list[Case]", codes: list[int],
            cases: "list[Case]", compact: bool) -> None:
    """A tree's exit status and cases appended, its compact lines printed (both loops)."""
    codes.append(code)
    cases += found
    if compact:
        for line in tree_lines(tree, found):
            print(line)


def _job(one: TreeRun, values: dict[str, object], start: float, time_limit: float | None,
         max_memory: int | None, cwd: str) -> "tuple[tuple, str, str]":
    """One run in a worker process (``--jobs``): the per-tree function under a budget of its
    own that ends when the command's does (the same start: the monotonic clock is the
    machine's), its stdout and stderr kept to be printed in the trees' order. Errors come
    back as values (a located :class:`SmtbtError`'s parts, a limit's), since the parent
    prints them. ``cwd``: the caller's folder, which the paths are relative to (joblib
    reuses its workers, which keep the folder of the call that started them)."""
    from ..limits import Budget
    os.chdir(cwd)
    sub = argparse.Namespace(**values)
    sub.budget = budget = Budget(time_limit, max_memory, start=start)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            with budget.watch(hard_exit=False):
                code, found = one(sub)
            result: tuple = ("done", code, found)
        except LimitReached as e:
            result = ("limit", e.kind, e.limit, e.phase, e.how_far)
        except SmtbtError as e:
            result = ("error", e.message, e.source, e.line, e.column)
    return result, out.getvalue(), err.getvalue()


def _each_in_processes(args: argparse.Namespace, runs: "list[tuple[str, dict[str, object]]]",
                       one: TreeRun, fmt: str, compact: bool
                       ) -> "tuple[list[int], list[Case], LimitReached | None]":
    """:func:`_each` with ``--jobs N`` processes (joblib): the same codes, cases and lines in
    the same order; a tree that cannot be read is its error case, a limit its undecided
    case (the trees after it, running already, finish within the same deadline)."""
    from joblib import Parallel, delayed
    budget = getattr(args, "budget", None)
    start = budget.start if budget is not None else None
    time_limit = budget.time_limit if budget is not None else None
    memory = budget.max_memory if budget is not None else None
    base = {k: v for k, v in vars(args).items() if k != "budget"}
    jobs = (delayed(_job)(one, vars(_sub(argparse.Namespace(**base), values, compact)),
                          start, time_limit, memory, os.getcwd()) for _, values in runs)
    codes: list[int] = []
    cases: list["Case"] = []
    limit = None
    try:
        results = Parallel(n_jobs=min(args.jobs, len(runs)), return_as="generator")(jobs)
        for (tree, _), (result, out, err) in zip(runs, results):
            sys.stdout.write(out)
            sys.stderr.write(err)
            if result[0] == "done":
                code, found = result[1], result[2]
            elif result[0] == "limit":
                from ..export.ci_cases import limit_case
                e = LimitReached(*result[1:])
                limit = limit or e
                code, found = 4, [limit_case(tree, str(e))]
            else:
                e = SmtbtError(result[1], source=result[2], line=result[3], column=result[4])
                print(f"smtbt: error: {e}", file=sys.stderr)
                code, found = 2, [_error_case(tree, e)]
            _record(tree, code, found, codes, cases, compact)
            sys.stdout.flush()
    except KeyboardInterrupt:
        codes.append(INTERRUPTED)
    return codes, cases, limit
