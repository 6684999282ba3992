"""``smtbt check`` / ``smtbt lint`` with ``--format sarif|junit`` and several tree files, end
to end through the CLI: the SARIF log keeps the OASIS schema's rules (tests/sarif_check.py
reads the vendored schema; tests/reference/test_sarif_schema.py also runs ``jsonschema``),
results sit on the XML line of the node, the counterexample is a code flow with one located
step per event; JUnit has one test case per spec or rule."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

from ci_trees import NEVER_TICKED
from cli_run import run
import sarif_check
from smtbt.cli import main
from smtbt.lint import RULES

ROOT = Path(__file__).resolve().parents[2]
T04 = ROOT / "tests/corpus/real/btcpp/t04_reactive_sequence_a.xml"
SAFETY = "@MoveBase-only-while-BatteryOK"     # a named spec of t04's inferred mission
LINT_XML = NEVER_TICKED
# words of the engines and the search that a report for people must not carry (issue 20)
INTERNAL = re.compile(r"\bbmc\b|lasso|product|automaton|\(cont\.\)|positions?\b|best value"
                      r"|kliveness|scc|@\d")


def line_of(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)



@pytest.fixture
def trees(tmp_path: Path) -> dict[str, Path]:
    t04 = tmp_path / "t04.xml"
    shutil.copy(T04, t04)
    lint = tmp_path / "lintme.xml"
    lint.write_text(LINT_XML)
    broken = tmp_path / "broken.xml"
    broken.write_text("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n")
    return {"t04": t04, "lint": lint, "broken": broken}


def test_a_violated_spec_is_an_error_on_the_line_of_its_node_with_the_run_as_code_flow(
        capsys, trees):
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--spec", SAFETY, "--format",
                       "sarif")
    assert code == 1
    log = json.loads(out)
    assert sarif_check.problems(log) == []
    assert log["version"] == "2.1.0"
    (res,) = log["runs"][0]["results"]
    assert (res["kind"], res["level"], res["ruleId"]) == \
        ("fail", "error", "spec/MoveBase-only-while-BatteryOK")
    assert res["message"]["text"].startswith("violated: G (MoveBase_s -> BatteryOK)")
    region = res["locations"][0]["physicalLocation"]["region"]
    assert region["startLine"] == line_of(trees["t04"], "<MoveBase")   # the event that breaks it
    assert res["locations"][0]["physicalLocation"]["artifactLocation"]["uri"].endswith("t04.xml")
    # the code flow: one located step per event of the counterexample --json prints
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--spec", SAFETY, "--json")
    cex = json.loads(out)["counterexample"]
    steps = res["codeFlows"][0]["threadFlows"][0]["locations"]
    assert [s["location"]["message"]["text"].split(";")[0].split(": ")[1].split()[0]
            for s in steps] == cex["prefix"] + cex["loop"]
    starts = [k for k, s in enumerate(steps) if s.get("kinds") == ["loop start"]]
    assert starts == [len(cex["prefix"])]
    lines = {s["location"]["physicalLocation"]["region"]["startLine"] for s in steps}
    assert line_of(trees["t04"], "<BatteryOK") in lines
    assert all(not INTERNAL.search(s["location"]["message"]["text"]) for s in steps)
    assert not INTERNAL.search(res["message"]["text"])


def test_a_spec_that_holds_is_a_rule_with_no_result(capsys, trees):
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--format", "sarif")
    assert code == 0
    log = json.loads(out)
    assert sarif_check.problems(log) == []
    assert log["runs"][0]["results"] == []
    assert [r["id"] for r in log["runs"][0]["tool"]["driver"]["rules"]] == ["spec"]
    assert log["runs"][0]["invocations"][0] == {
        "executionSuccessful": True, "commandLine": f"smtbt check {trees['t04']}",
        "exitCode": 0}


def test_lint_findings_are_warnings_with_their_rule_ids_on_their_lines(capsys, trees):
    code, out, _ = run(capsys, "lint", str(trees["lint"]), "--format", "sarif")
    assert code == 1
    log = json.loads(out)
    assert sarif_check.problems(log) == []
    got = {(r["ruleId"], r["level"],
            r["locations"][0]["physicalLocation"]["region"]["startLine"])
           for r in log["runs"][0]["results"]}
    assert got == {("lint/never-succeeds", "warning", line_of(trees["lint"], "<Sequence")),
                   ("lint/action-never-ticked", "warning", line_of(trees["lint"], "<OpenDoor"))}
    ids = [r["id"] for r in log["runs"][0]["tool"]["driver"]["rules"]]
    assert set(f"lint/{r}" for r in RULES) <= set(ids)
    from smtbt.commands.lint import SUMMARIES
    from smtbt.lint import PORTS_RULE
    assert set(SUMMARIES) == set(RULES) | {PORTS_RULE}      # a new rule gets its description
    described = {r["id"]: r["shortDescription"]["text"]
                 for r in log["runs"][0]["tool"]["driver"]["rules"]}
    assert described["lint/never-succeeds"] == SUMMARIES["never-succeeds"]


def test_junit_has_one_test_case_per_rule_and_the_finding_as_failure(capsys, trees):
    code, out, _ = run(capsys, "lint", str(trees["lint"]), "--format", "junit")
    assert code == 1
    root = ET.fromstring(out)
    (suite,) = root.findall("testsuite")
    cases = {tc.get("name"): tc for tc in suite.findall("testcase")}
    assert set(RULES) <= set(cases)
    assert len(cases) == int(suite.get("tests"))
    failed = {n for n, tc in cases.items() if tc.find("failure") is not None}
    assert failed == {"never-succeeds", "action-never-ticked"} == \
        {n for n in cases if cases[n].find("failure") is not None}
    assert suite.get("failures") == "2" == root.get("failures")
    f = cases["action-never-ticked"].find("failure")
    assert f.get("message") == "action OpenDoor is never ticked: its events never happen"
    assert f.text == f"{trees['lint']}:5:7: action-never-ticked: {f.get('message')}"
    assert cases["action-never-ticked"].get("line") == str(line_of(trees["lint"], "<OpenDoor"))


def test_junit_of_a_check_fails_with_the_one_line_verdict(capsys, trees):
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--spec", SAFETY, "--format",
                       "junit")
    assert code == 1
    (tc,) = ET.fromstring(out).iter("testcase")
    assert tc.get("name") == "MoveBase-only-while-BatteryOK"
    failure = tc.find("failure")
    assert "\n" not in failure.get("message")
    assert failure.get("message").startswith("violated: G (MoveBase_s -> BatteryOK); "
                                             "counterexample over ")
    # the counterexample, one located step a line, as the SARIF code flow says it
    steps = failure.text.splitlines()[1:]
    assert steps[0] == f"{trees['t04']}:{line_of(trees['t04'], '<BatteryOK')}:13: tick 1: " \
                       "BatteryOK_s (BatteryOK succeeded); true after it: BatteryOK"
    assert not INTERNAL.search(failure.text)


def test_several_trees_one_report_a_bad_one_reported_and_the_most_serious_status(
        capsys, trees):
    files = [str(trees[k]) for k in ("t04", "broken", "lint")]
    code, out, err = run(capsys, "lint", *files, "--format", "junit")
    assert code == 2                              # bad input outranks findings
    assert f"smtbt: error: {trees['broken']}:" in err
    root = ET.fromstring(out)
    assert [s.get("name") for s in root.findall("testsuite")] == files
    (bad,) = root.findall(f"testsuite[@name='{trees['broken']}']/testcase")
    assert bad.find("error").get("message").startswith(f"{trees['broken']}:3:")
    code, out, err = run(capsys, "lint", str(trees["t04"]), str(trees["lint"]))
    assert code == 1        # one line per tree or finding, at its place, and the summary
    assert out.splitlines() == [
        f"{trees['t04']}: clean",
        f"{trees['lint']}:5:7: action-never-ticked: action OpenDoor is never ticked: its "
        "events never happen",
        f"{trees['lint']}:3:5: never-succeeds: Sequence never succeeds (returns only "
        "{failure}): given what its children return: AlwaysFailure {failure}, OpenDoor nothing",
        "2 trees: 1 clean, 1 with findings"]
    code, out, err = run(capsys, "check", str(trees["t04"]), str(trees["t04"]), "--spec", SAFETY)
    assert out.splitlines()[0] == f"{trees['t04']}:9:13: MoveBase-only-while-BatteryOK: " \
        "violated: G (MoveBase_s -> BatteryOK); counterexample over 4 ticks, repeating from part-way through tick 2"
    assert out.splitlines()[-1] == "2 trees: 2 violated"
    code, out, _ = run(capsys, "check", *files, "--format", "sarif")
    log = json.loads(out)
    assert sarif_check.problems(log) == []
    (note,) = log["runs"][0]["invocations"][0]["toolExecutionNotifications"]
    assert note["level"] == "error"
    assert note["locations"][0]["physicalLocation"]["region"]["startLine"] == 3
    assert log["runs"][0]["invocations"][0]["executionSuccessful"] is False


def test_output_file_and_refusals(capsys, trees, tmp_path):
    report = tmp_path / "out.sarif"
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--format", "sarif", "--output",
                       str(report))
    assert code == 0 and out == ""
    assert sarif_check.problems(json.loads(report.read_text())) == []
    code, out, _ = run(capsys, "lint", str(trees["lint"]), "--json", "-o", str(report))
    assert code == 1 and out == "" and json.loads(report.read_text())["findings"]
    for argv, says in [(["--output", str(tmp_path / "no/such/x.sarif"), "--format", "sarif"],
                        "no folder"),
                       (["--output", str(report)], "give --format json, sarif or junit"),
                       (["--json", "--format", "junit"], "give one of them")]:
        code, _, err = run(capsys, "check", str(trees["t04"]), *argv)
        assert code == 2 and says in err and len(err.strip().splitlines()) == 1
    code, _, err = run(capsys, "check", "pickup", str(trees["t04"]), "--bt", "(-> GotoA)")
    assert code == 2 and "several trees" in err


def test_a_limit_still_writes_the_report_with_the_tree_undecided(capsys, trees, monkeypatch,
                                                                 tmp_path):
    import smtbt.commands.check as check_cmd
    from smtbt.limits import LimitReached
    calls = []

    def limited(*a, **k):
        calls.append(1)
        raise LimitReached("time", "1 s", "checking with the auto engine", "12 states explored")
    monkeypatch.setattr(check_cmd, "check", limited)
    report = tmp_path / "r.sarif"
    code, out, err = run(capsys, "check", str(trees["t04"]), str(trees["lint"]), "--format",
                         "sarif", "-o", str(report))
    assert code == 4 and len(calls) == 1          # the limit covers every tree: stop at once
    assert err.strip().splitlines()[-1] == \
        "smtbt: time limit (1 s) reached while checking with the auto engine: 12 states explored"
    log = json.loads(report.read_text())
    assert sarif_check.problems(log) == []
    (res,) = log["runs"][0]["results"]
    assert (res["kind"], res["level"], res["ruleId"]) == ("open", "none", "limits")
    assert log["runs"][0]["invocations"][0]["exitCode"] == 4


def test_all_specs_is_one_test_case_per_spec_of_the_mission(capsys, trees):
    from smtbt.init_mission import inferred_mission
    named = [n for n, _ in inferred_mission(str(trees["t04"]), None).specs]
    code, out, err = run(capsys, "check", str(trees["t04"]), "--all-specs", "--format", "junit")
    assert code == 1
    assert err.count("no mission given") == 1
    cases = {tc.get("name"): tc for tc in ET.fromstring(out).iter("testcase")}
    assert list(cases) == named         # the mission's spec is one of them (keeps-completing)
    for name in named:                  # each verdict as a check of that spec alone says
        alone = main(["check", str(trees["t04"]), "--spec", f"@{name}"])
        capsys.readouterr()
        assert (cases[name].find("failure") is not None) == (alone == 1), name
    code, _, err = run(capsys, "check", str(trees["t04"]), "--all-specs", "--spec", "@succeeds")
    assert code == 2 and "drop --spec" in err


def test_the_code_flow_names_the_tree_completing_and_ticks_without_a_leaf(capsys, tmp_path):
    never = tmp_path / "never.xml"
    never.write_text(T04.read_text().replace("<BatteryOK/>", "<BatteryOK/>\n<KeepRunningUntilFailure>"
                                             "<AlwaysSuccess/></KeepRunningUntilFailure>"))
    code, out, _ = run(capsys, "check", str(never), "--format", "sarif")
    assert code == 1                   # G F (root_s | root_f): the tree never completes
    (res,) = json.loads(out)["runs"][0]["results"]
    steps = [s["location"]["message"]["text"]
             for s in res["codeFlows"][0]["threadFlows"][0]["locations"]]
    assert steps[-1].startswith("tick 2: idle (no action or condition ticked)")
    code, out, _ = run(capsys, "check", str(never), "--spec", "@never-fails", "--format",
                       "sarif")
    (res,) = json.loads(out)["runs"][0]["results"]
    texts = [s["location"]["message"]["text"]
             for s in res["codeFlows"][0]["threadFlows"][0]["locations"]]
    assert any(t.startswith("tick 1: root_f (the tree failed)") for t in texts)
    root = res["locations"][0]["physicalLocation"]["region"]["startLine"]
    assert root == line_of(never, "<Sequence")     # root_f breaks G !root_f: at the root


def test_an_undecided_lint_rule_is_no_alert_but_an_undecided_spec_is(capsys, trees):
    ports = ROOT / "tests/corpus/real/btcpp/t02_basic_ports.xml"     # ports: not modelled
    code, out, _ = run(capsys, "lint", str(ports), "--format", "sarif")
    assert code == 0 and json.loads(out)["runs"][0]["results"] == []
    code, out, _ = run(capsys, "lint", str(ports), "--format", "junit")
    (skipped,) = [tc for tc in ET.fromstring(out).iter("testcase") if tc.find("skipped") is not None]
    assert skipped.get("name") == "port-written-never-read"
    code, out, _ = run(capsys, "check", str(trees["t04"]), "--engine", "explicit",
                       "--max-states", "5", "--format", "sarif")
    assert code == 4
    (res,) = json.loads(out)["runs"][0]["results"]
    assert (res["kind"], res["level"]) == ("open", "none")
    assert res["message"]["text"].startswith("undecided: G F (root_s | root_f)")
