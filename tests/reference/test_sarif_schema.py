"""SARIF and JUnit output read by libraries nobody here wrote: the OASIS SARIF 2.1.0 schema
(vendored in tests/sarif/) through ``jsonschema``'s draft-4 validator, and the JUnit XML
through ``junitparser``. Neither is a dependency yet: each test is skipped where its library
is missing (tests/unit/test_ci_formats.py checks the schema's rules without it)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

import sarif_check
from smtbt.cli import main

ROOT = Path(__file__).resolve().parents[2]
TREES = sorted((ROOT / "tests/corpus/real/btcpp").glob("t0[1-4]*.xml"))


def _out(capsys, *argv: str) -> tuple[int, str]:
    code = main(list(argv))
    return code, capsys.readouterr().out


@pytest.fixture
def broken(tmp_path: Path) -> Path:
    p = tmp_path / "broken.xml"
    p.write_text("<root>\n  <BehaviorTree ID='x'>\n    <Sequence>\n")
    return p


def test_sarif_validates_against_the_oasis_schema(capsys, broken):
    jsonschema = pytest.importorskip("jsonschema")
    validator = jsonschema.Draft4Validator(sarif_check.schema())
    logs = []
    for argv, expected in ((["check", *map(str, TREES), str(broken), "--spec", "@never-fails"],
                            2),
                           (["check", *map(str, TREES)], 0),
                           (["lint", *map(str, TREES), str(broken)], 2)):
        code, out = _out(capsys, *argv, "--format", "sarif")
        logs.append(json.loads(out))
        assert code == expected
    assert any(r["codeFlows"] for r in logs[0]["runs"][0]["results"])
    for log in logs:
        errors = [f"{list(e.absolute_path)}: {e.message}" for e in validator.iter_errors(log)]
        assert errors == []
    # and the schema is enforced: a result without its message is refused
    bad = json.loads(json.dumps(logs[0]))
    del bad["runs"][0]["results"][0]["message"]
    assert list(validator.iter_errors(bad))
    assert sarif_check.problems(bad)


def test_junit_reads_in_junitparser(capsys, tmp_path, broken):
    junitparser = pytest.importorskip("junitparser")
    report = tmp_path / "lint.xml"
    code, _ = _out(capsys, "lint", *map(str, TREES), str(broken), "--format", "junit",
                   "--output", str(report))
    assert code == 2
    xml = junitparser.JUnitXml.fromfile(str(report))
    suites = list(xml)
    assert [s.name for s in suites] == [str(t) for t in TREES] + [str(broken)]
    for suite in suites[:-1]:
        assert suite.tests == len(list(suite)) >= 8
    (case,) = list(suites[-1])
    assert isinstance(case.result[0], junitparser.Error)
    t04 = tmp_path / "t04.xml"
    shutil.copy(ROOT / "tests/corpus/real/btcpp/t04_reactive_sequence_a.xml", t04)
    code, _ = _out(capsys, "check", str(t04), "--spec", "@never-fails", "--format", "junit",
                   "--output", str(report))
    (suite,) = list(junitparser.JUnitXml.fromfile(str(report)))
    (case,) = list(suite)
    assert (code, suite.failures) == (1, 1)
    assert isinstance(case.result[0], junitparser.Failure)
    assert case.result[0].message.startswith("violated: G !root_f")
