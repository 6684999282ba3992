"""JUnit XML output of ``smtbt check`` and ``smtbt lint``: what CI servers read to list test
cases. One ``<testsuite>`` per tree file, one ``<testcase>`` per spec (check) or lint rule;
a violated spec or a rule with findings is a ``<failure>`` whose message is the one-line
verdict and whose text the counterexample or the findings; an undecided one is
``<skipped>`` (the exit status, 4, still fails the job); a tree that could not be read is an
``<error>``.
"""

from __future__ import annotations

from typing import Sequence
from xml.etree import ElementTree as ET

from .ci_cases import ERROR, FAIL, UNDECIDED, Case


def _merge(cases: Sequence[Case]) -> list[tuple[str, str, list[Case]]]:
    """(suite, name, cases) per test case: a lint rule's findings are one test case."""
    out: dict[tuple[str, str], list[Case]] = {}
    for c in cases:
        out.setdefault((c.suite, c.name), []).append(c)
    return [(s, n, cs) for (s, n), cs in out.items()]


def _testcase(suite: str, name: str, cases: list[Case]) -> ET.Element:
    first = cases[0]
    tc = ET.Element("testcase", classname=suite, name=name,
                    time=f"{max(c.seconds for c in cases):.3f}")
    if first.where is not None:
        tc.set("file", first.where.file)
        if first.where.line is not None:
            tc.set("line", str(first.where.line))
    outcome = first.outcome
    if outcome == FAIL:
        message = first.message if len(cases) == 1 else \
            f"{len(cases)} findings: {first.message}; ..."
        el = ET.SubElement(tc, "failure", message=message, type=first.rule)
        el.text = "\n".join(c.details or c.message for c in cases)
    elif outcome == ERROR:
        el = ET.SubElement(tc, "error", message=first.message, type="bad input")
        el.text = first.message
    elif outcome == UNDECIDED:
        ET.SubElement(tc, "skipped", message=first.message)
    return tc


def junit_xml(cases: Sequence[Case], command: str) -> str:
    """The JUnit XML document of a command's cases (``command``: the suites' common name)."""
    root = ET.Element("testsuites", name=command)
    totals = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    suites: dict[str, ET.Element] = {}
    counts: dict[str, dict[str, int]] = {}
    for suite, name, group in _merge(cases):
        if suite not in suites:
            suites[suite] = ET.SubElement(root, "testsuite", name=suite)
            counts[suite] = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0,
                             "time": 0.0}  # type: ignore[dict-item]
        suites[suite].append(_testcase(suite, name, group))
        c = counts[suite]
        c["tests"] += 1
        key = {FAIL: "failures", ERROR: "errors", UNDECIDED: "skipped"}.get(group[0].outcome)
        if key:
            c[key] += 1
        c["time"] = max(c["time"], max(g.seconds for g in group))  # lint: one run, all rules
    for suite, el in suites.items():
        c = counts[suite]
        for k in ("tests", "failures", "errors", "skipped"):
            el.set(k, str(c[k]))
            totals[k] += c[k]
        el.set("time", f"{c['time']:.3f}")
    for k, v in totals.items():
        root.set(k, str(v))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, "unicode") + "\n"
