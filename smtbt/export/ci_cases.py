"""What a CI report holds: one :class:`Case` per spec checked on a tree or per lint rule,
with its outcome, a one-line message, a source location and (for a counterexample) the run as
located steps. :mod:`.sarif` and :mod:`.junit` write the same cases in their formats, so the
two reports of one command can never disagree.

The cases are built from the results the commands already have (a check's ``Result``, a lint
report); nothing is recomputed. Messages are for people: the spec's text, the verdict, the
events of the run; no engine or search internals.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

from ..system import HALTED, IDLE_TICK, ROOT_DONE, System
from ..tree import Node, Tree, leaves
from ..verify.result import Lasso, Result, Verdict
from .dot import leaf_of, step_sources, step_status

PASS, FAIL, UNDECIDED, ERROR = "pass", "fail", "undecided", "error"
_DID = {"success": "succeeded", "failure": "failed", "running": "is running",
        HALTED: "was halted"}


@dataclass(frozen=True)
class Where:
    """A place in a file: 1-based line and column (None: the file as a whole)."""

    file: str
    line: int | None = None
    column: int | None = None

    def text(self) -> str:
        return self.file if self.line is None else f"{self.file}:{self.line}:{self.column}"


@dataclass(frozen=True)
class FlowStep:
    """One event of a counterexample, where its node is, and what it says."""

    where: Where
    message: str
    loop_start: bool = False


@dataclass(frozen=True)
class Case:
    """One test case: a spec on a tree (``smtbt check``) or a lint rule on a tree.

    ``suite`` is the tree's file, ``name`` the spec's or rule's name, ``rule`` its id in SARIF,
    ``summary`` what the rule checks; ``message`` the one-line verdict; ``details`` the longer
    text a JUnit failure carries (the counterexample, the findings)."""

    suite: str
    name: str
    rule: str
    summary: str
    outcome: str                          # PASS | FAIL | UNDECIDED | ERROR
    message: str
    where: Where | None = None
    details: str = ""
    flow: tuple[FlowStep, ...] = ()
    seconds: float = 0.0
    level: str = "error"                  # SARIF's level of a failure: error or warning
    alert: bool = True                    # UNDECIDED: a SARIF result too (a spec), or not (a rule)


def parse_where(location: str) -> Where:
    """``file:line:col`` (a lint finding's location) as a :class:`Where`; a bare file stays
    a file (a tree given as text has no position)."""
    parts = location.rsplit(":", 2)
    if len(parts) == 3 and parts[1].isdigit() and parts[2].isdigit():
        return Where(parts[0], int(parts[1]), int(parts[2]))
    return Where(location)


def tree_where(tree: Tree, source: str) -> Where:
    """The tree's root in its file."""
    pos = getattr(tree, "pos", None)
    return Where(source, pos.line, pos.column) if pos is not None else Where(source)


def _leaf_places(tree: Tree, source: str) -> list[Where]:
    """Every leaf occurrence's place, in the program counter's order."""
    return [tree_where(t, source) for t in leaves(tree)]


def counterexample_flow(system: System, lasso: Lasso, source: str) -> tuple[FlowStep, ...]:
    """The run as located steps: each event at its leaf (an idle tick at the root), with the
    tick it belongs to, what the leaf did and the conditions true after it."""
    places = _leaf_places(system.tree, source)
    root = tree_where(system.tree, source)
    steps = lasso.prefix + lasso.loop
    out: list[FlowStep] = []
    tick = 1
    for i, (pc, step) in enumerate(zip(step_sources(system, lasso), steps)):
        leaf = leaf_of(system, pc)
        where = places[leaf] if leaf is not None and leaf < len(places) else root
        did = _DID.get(step_status(system, pc, step), "")
        conds = ", ".join(sorted(step.conditions)) or "none"
        loop = i == len(lasso.prefix)
        kind = system.locations[pc].kind
        who = ("the tree" if kind == ROOT_DONE else
               system.locations[pc].name if leaf is not None else None)
        what = (f" ({who} {did})" if did and who else
                " (no action or condition ticked)" if kind == IDLE_TICK else "")
        text = (f"tick {tick}: {step.event}" + what
                + f"; true after it: {conds}"
                + ("; from here on the run repeats forever" if loop else ""))
        out.append(FlowStep(where, text, loop))
        if step.ends_tick:
            tick += 1
    return tuple(out)


def _ticks(lasso: Lasso) -> tuple[int, int, bool]:
    """(ticks in the run shown, the tick the repeating part starts in, whether it starts
    part-way through that tick)."""
    tick, start = 1, 1
    for i, step in enumerate(lasso.prefix + lasso.loop):
        if i == len(lasso.prefix):
            start = tick
        if step.ends_tick and i < len(lasso) - 1:
            tick += 1
    return tick, start, bool(lasso.prefix) and not lasso.prefix[-1].ends_tick


def verdict_line(spec_text: str, result: Result) -> str:
    """The one-line verdict of a check, in plain words."""
    if result.verdict is Verdict.HOLDS:
        return f"holds: {spec_text}"
    if result.verdict is Verdict.UNKNOWN:
        return f"undecided: {spec_text}" + (f" ({result.reason})" if result.reason else "")
    line = f"violated: {spec_text}"
    if result.counterexample is not None:
        n, start, inside = _ticks(result.counterexample)
        line += (f"; counterexample over {n} tick{'s' if n != 1 else ''}, repeating "
                 + ((f"from part-way through tick {start}" if inside else f"from tick {start}")
                    if n > 1 else "forever"))
    return line


def check_case(system: System, source: str, spec_name: str, spec_text: str, result: Result,
               details: str = "", witness: Sequence[int] = (), rule: str | None = None
               ) -> Case:
    """The case of one ``smtbt check``: the spec's verdict on the tree of ``source``. A
    violation is located at the leaf of the last event that witnesses the failure
    (``witness``: 1-based positions in the run, as :func:`smtbt.verify.why.why` gives them),
    else of the run's last event; anything else at the root. ``rule``: its SARIF rule id
    (default ``spec/NAME``). A counterexample's ``details`` are its located steps, one a
    line, in the words of the code flow (``details`` given: the text of anything else)."""
    outcome = {Verdict.HOLDS: PASS, Verdict.VIOLATED: FAIL, Verdict.UNKNOWN: UNDECIDED}
    where = tree_where(system.tree, source)
    flow: tuple[FlowStep, ...] = ()
    message = verdict_line(spec_text, result)
    if result.counterexample is not None:
        flow = counterexample_flow(system, result.counterexample, source)
        last = max((p for p in witness if 1 <= p <= len(flow)), default=len(flow))
        where = flow[last - 1].where
        details = "\n".join([message] + [f"{s.where.text()}: {s.message}" for s in flow])
    return Case(source, spec_name, rule or f"spec/{spec_name}", f"the spec {spec_text} holds",
                outcome[result.verdict], message, where, details, flow, result.seconds)


def lint_cases(findings: Iterable, source: str, rules: Sequence[str],
               undecided: Sequence[str] = (), summaries: dict[str, str] | None = None,
               seconds: float = 0.0) -> list[Case]:
    """One case per lint rule on the tree of ``source``: failed with each of its
    ``findings`` (objects with ``rule``, ``location``, ``message``), undecided if
    listed in ``undecided`` (skipped in JUnit, no SARIF result: a rule that is not modelled
    would be an alert on every tree), else passed. A rule with several findings gives one case per
    finding (each is a SARIF result on its own line), all in the rule's JUnit test case (its
    text: ``file:line:col: rule: message`` per finding)."""
    by_rule: dict[str, list] = {}
    for f in findings:
        by_rule.setdefault(f.rule, []).append(f)
    out: list[Case] = []
    names = list(rules) + [r for r in list(undecided) + list(by_rule) if r not in rules]
    for rule in dict.fromkeys(names):
        summary = (summaries or {}).get(rule, rule.replace("-", " "))
        found = by_rule.get(rule, [])
        if found:
            for f in found:
                out.append(Case(source, rule, f"lint/{rule}", summary, FAIL, f.message,
                                parse_where(f.location), f"{f.location}: {rule}: {f.message}",
                                seconds=seconds, level="warning"))
        elif rule in undecided:
            out.append(Case(source, rule, f"lint/{rule}", summary, UNDECIDED,
                            f"not decided: {rule}", seconds=seconds, alert=False))
        else:
            out.append(Case(source, rule, f"lint/{rule}", summary, PASS, f"clean: {rule}",
                            seconds=seconds))
    return out


def error_case(source: str, name: str, message: str, where: Where | None = None) -> Case:
    """A tree that could not be checked (bad input): its one-line error."""
    return Case(source, name, "input", "the input can be read", ERROR, message,
                where or Where(source))



def limit_case(source: str, message: str) -> Case:
    """A tree a time or memory limit stopped before its verdict: undecided, with the limit's
    one line (which phase, how far it got)."""
    return Case(source, "limits", "limits", "the check ends within the limits", UNDECIDED,
                message, Where(source))
