"""A project file (issue 20, item 3), end to end through the CLI: ``smtbt check`` / ``lint``
with no tree argument check the trees of ``smtbt.toml`` (or ``[tool.smtbt]`` in
``pyproject.toml``) found from the current folder upward, one line per tree and a summary,
exit status the most serious; SARIF and JUnit are one report for all trees; ``--jobs 2``
prints what ``--jobs 1`` prints; a bad project file is one located line, exit status 2."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

from ci_trees import NEVER_TICKED
from cli_run import run
from smtbt.commands.project import PROJECT_KEYS, TREE_KEYS

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT / "tests/corpus/real/btcpp"
PROJECT = """# the robot's trees
[[trees]]
files = "trees/t01*.xml"            # under the mission smtbt init infers

[[trees]]
files = ["trees/t04*.xml"]
mission = "t04.toml"
specs = ["@arrive-with-battery", "F MoveBase_s"]
"""
# lint: OpenDoor is never ticked
UNREACHABLE = NEVER_TICKED



@pytest.fixture
def project(tmp_path: Path, monkeypatch) -> Path:
    """A repository with two trees, a mission and smtbt.toml; the current folder is a
    subfolder of it (the project file is found upward)."""
    (tmp_path / "trees").mkdir()
    for name in ("t01_build_your_first_tree.xml", "t04_reactive_sequence_a.xml"):
        shutil.copy(REAL / name, tmp_path / "trees" / name)
    shutil.copy(REAL / "t04_reactive_sequence_a.toml", tmp_path / "t04.toml")
    (tmp_path / "smtbt.toml").write_text(PROJECT)
    (tmp_path / "src").mkdir()
    monkeypatch.chdir(tmp_path / "src")
    return tmp_path


def test_check_with_no_tree_checks_the_projects_trees_one_line_each(capsys, project):
    code, out, err = run(capsys, "check")
    assert code == 1                          # a spec is violated: the most serious status
    lines = out.splitlines()
    assert lines[-1] == "2 trees, 3 checks: 1 hold, 2 violated"
    t01, t04 = "../trees/t01_build_your_first_tree.xml", "../trees/t04_reactive_sequence_a.xml"
    assert re.fullmatch(rf"{re.escape(t01)}:\d+:\d+: holds: G F \(root_s \| root_f\)", lines[0])
    assert re.fullmatch(rf"{re.escape(t04)}:\d+:\d+: arrive-with-battery: violated: .*",
                        lines[1])
    assert re.fullmatch(rf"{re.escape(t04)}:\d+:\d+: violated: F MoveBase_s; .*", lines[2])
    assert len(lines) == 4
    assert "project ../smtbt.toml: 2 trees" in err


def test_sarif_and_junit_are_one_report_for_all_trees(capsys, project):
    code, out, _ = run(capsys, "check", "--format", "sarif")
    assert code == 1
    results = json.loads(out)["runs"][0]["results"]
    assert sorted(r["ruleId"] for r in results) == ["spec/arrive-with-battery", "spec/custom"]
    assert {r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
            for r in results} == {"../trees/t04_reactive_sequence_a.xml"}
    code, out, _ = run(capsys, "check", "--format", "junit")
    suites = ET.fromstring(out)
    assert (suites.get("tests"), suites.get("failures")) == ("3", "2")
    assert len(suites.findall("testsuite")) == 2


def test_jobs_2_prints_what_jobs_1_prints(capsys, project, tmp_path_factory, monkeypatch):
    one = run(capsys, "check")
    two = run(capsys, "check", "--jobs", "2")
    assert two[:2] == one[:2]
    # joblib keeps its worker processes for the next call, in the folder they started in:
    # the same project from another folder, in the same process, reads its own trees
    moved = tmp_path_factory.mktemp("moved")
    shutil.copytree(project, moved / "repo")
    shutil.rmtree(project / "trees")
    monkeypatch.chdir(moved / "repo" / "src")
    assert run(capsys, "check", "--jobs", "2")[:2] == one[:2]


def test_lint_reads_tool_smtbt_of_pyproject_and_exits_with_the_worst_tree(capsys, project):
    (project / "smtbt.toml").unlink()
    (project / "trees" / "unreachable.xml").write_text(UNREACHABLE)
    (project / "trees" / "broken.xml").write_text("<root BTCPP_format=\"4\">\n")
    (project / "pyproject.toml").write_text(
        '[project]\nname = "robot"\n\n[tool.smtbt]\n\n[[tool.smtbt.trees]]\n'
        'files = ["trees/*.xml"]\nexclude = ["trees/t04*.xml"]\n')
    code, out, err = run(capsys, "lint")
    assert code == 2                                # a tree cannot be read: 2 before 1
    assert out.splitlines()[-1] == "3 trees: 1 clean, 1 with findings, 1 bad input"
    assert "../trees/t01_build_your_first_tree.xml: clean" in out
    assert re.search(r"smtbt: error: \.\./trees/broken\.xml:\d+:\d+: ", err)


@pytest.mark.parametrize("text, where, words", [
    ("[[trees]]\nfiles = \"trees/*.xml\"\nmision = \"t04.toml\"\n", "3:10",
     "unknown key 'mision' in a [[trees]] table (did you mean mission?)"),
    ("[[trees]]\nfiles = [\"trees/*.xml\", \"tres/*.xml\"]\n", "2:25",
     "no file matches 'tres/*.xml'"),
    ("[[trees]]\nfiles = \"trees/t04*\"\nexclude = [\"trees/*.xml\"]\n", "2:9",
     "every file 'trees/t04*' matches is excluded"),
    ("[[trees]]\nfiles = \"*\"\n", "2:9", "smtbt.toml is not a BT.CPP XML file"),
    ("[[trees]]\nfiles = \"trees/t04*.xml\"\nmission = \"t04.toml\"\n"
     "specs = [\"@arrive\"]\n", "4:10", "mission 't04_a' has no spec named 'arrive'"),
    ("[[trees]]\nfiles = \"trees/t04*.xml\"\nmission = \"t04.toml\"\n"
     "specs = [\"F (MoveBase_s\"]\n", "4:", "spec 'F (MoveBase_s'"),
    ("[[trees]]\nfiles = \"trees/*.xml\"\nmission = \"nosuch.toml\"\n", "3:11",
     "'mission': no file nosuch.toml"),
    ("[[trees]\nfiles = 1\n", "1:", "invalid TOML"),
    ("tree = 1\n", "1:8", "unknown key 'tree' (did you mean trees?)"),
    ("[[trees]]\nexclude = \"x\"\n", "1:1", "needs 'files'"),
])
def test_a_bad_project_file_is_one_located_line(capsys, project, text, where, words):
    (project / "smtbt.toml").write_text(text)
    for command in ("check", "lint"):
        code, out, err = run(capsys, command)
        assert code == 2 and out == ""
        assert err.startswith(f"smtbt: error: ../smtbt.toml:{where}") and words in err, err
        assert err.count("\n") == 1


def test_no_tree_and_no_project_file_says_what_to_do(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    if any((p / "smtbt.toml").is_file() for p in tmp_path.parents):   # pragma: no cover
        pytest.skip("a smtbt.toml above the temporary folder")
    code, out, err = run(capsys, "check")
    assert code == 2 and "no project file (smtbt.toml" in err and err.count("\n") == 1


def test_docs_list_every_project_key():
    """docs/missions.md, 'A project file': one table row per key the loader knows."""
    doc = (ROOT / "docs" / "missions.md").read_text()
    section = doc[doc.index("## A project file"):]
    section = section[:section.index("\n## ", 1)]
    rows = set(re.findall(r"^\| `([a-z_]+)` \|", section, re.M))
    assert rows == PROJECT_KEYS | TREE_KEYS
