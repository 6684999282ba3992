"""SARIF 2.1.0 (OASIS) output of ``smtbt check`` and ``smtbt lint``: what code-scanning tools
read to show a finding on its line.

Only problems are results, as code scanning expects (GitHub shows every result as an alert,
whatever its ``kind``): a violated spec (``kind`` fail, ``level`` error, located at the node its
counterexample ends at, the counterexample as a ``codeFlow``), a lint finding (level warning,
its rule id), and an undecided spec (``kind`` open, level none, the SARIF spec's "could not
tell"; an undecided lint rule is not an alert, as the ports rule would be on every tree with
ports: the JUnit report has it, skipped). A tree that could not be read is a tool execution notification of the run's
invocation, with its file, line and column. Specs that hold and rules that are clean are in
the driver's rules, with no result.

The structure follows the OASIS schema (``tests/sarif/sarif-schema-2.1.0.json``, which the
tests validate against).
"""

from __future__ import annotations

import json
from pathlib import PurePath
from typing import Sequence
from urllib.parse import quote

from .ci_cases import ERROR, FAIL, UNDECIDED, Case, Where

SCHEMA = ("https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/"
          "sarif-schema-2.1.0.json")
INFORMATION_URI = "https://pypi.org/project/smtbt/"


def uri(path: str) -> str:
    """A file name as a SARIF ``uri``: relative names stay relative (to the run's working
    directory, as code scanning expects), absolute ones become ``file://`` URIs."""
    p = PurePath(path)
    text = quote(p.as_posix(), safe="/:")
    return "file://" + text if p.is_absolute() else text


def physical(where: Where) -> dict[str, object]:
    """A SARIF ``location`` for a place in a file."""
    loc: dict[str, object] = {"artifactLocation": {"uri": uri(where.file)}}
    if where.line is not None:
        loc["region"] = {"startLine": where.line, "startColumn": where.column or 1}
    return {"physicalLocation": loc}


def _code_flow(case: Case) -> dict[str, object]:
    locations = []
    for k, step in enumerate(case.flow):
        loc = physical(step.where)
        loc["message"] = {"text": step.message}
        entry: dict[str, object] = {"location": loc, "executionOrder": k + 1}
        if step.loop_start:
            entry["kinds"] = ["loop start"]
        locations.append(entry)
    return {"message": {"text": "a run of the tree that breaks the spec: each step is one "
                                "event; the last part repeats forever"},
            "threadFlows": [{"locations": locations}]}


def _result(case: Case, rule_index: int) -> dict[str, object]:
    out: dict[str, object] = {"ruleId": case.rule, "ruleIndex": rule_index}
    if case.outcome == FAIL:
        out.update(kind="fail", level=case.level)
    else:
        out.update(kind="open", level="none")
    out["message"] = {"text": case.message}
    if case.where is not None:
        out["locations"] = [physical(case.where)]
    if case.flow:
        out["codeFlows"] = [_code_flow(case)]
    return out


def sarif_log(cases: Sequence[Case], version: str, command: str,
              exit_code: int | None = None) -> dict[str, object]:
    """The SARIF log (one run) of a command's cases."""
    rules: dict[str, int] = {}
    descriptors: list[dict[str, object]] = []
    results: list[dict[str, object]] = []
    notes: list[dict[str, object]] = []
    for case in cases:
        if case.outcome == ERROR:
            note: dict[str, object] = {"level": "error", "message": {"text": case.message}}
            if case.where is not None:
                note["locations"] = [physical(case.where)]
            notes.append(note)
            continue
        if case.rule not in rules:
            rules[case.rule] = len(descriptors)
            descriptors.append({"id": case.rule, "name": case.name,
                                "shortDescription": {"text": case.summary}})
        if case.outcome == FAIL or case.outcome == UNDECIDED and case.alert:
            results.append(_result(case, rules[case.rule]))
    invocation: dict[str, object] = {"executionSuccessful": not notes,
                                     "commandLine": command}
    if exit_code is not None:
        invocation["exitCode"] = exit_code
    if notes:
        invocation["toolExecutionNotifications"] = notes
    artifacts = list(dict.fromkeys(c.suite for c in cases))
    run = {"tool": {"driver": {"name": "smtbt", "version": version,
                               "informationUri": INFORMATION_URI, "rules": descriptors}},
           "invocations": [invocation],
           "artifacts": [{"location": {"uri": uri(a)}} for a in artifacts],
           "results": results}
    return {"$schema": SCHEMA, "version": "2.1.0", "runs": [run]}


def sarif_text(cases: Sequence[Case], version: str, command: str,
               exit_code: int | None = None) -> str:
    """:func:`sarif_log` as JSON text."""
    return json.dumps(sarif_log(cases, version, command, exit_code), indent=2) + "\n"
