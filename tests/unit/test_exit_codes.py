"""Every exit status of the README's table, produced through the CLI as the table says; the
table's statuses and the ones produced here are the same set, so a status added to one and
not the other fails. Ctrl-C as a real signal is tests/unit/test_limits.py's (here the
interrupt is raised where the engine runs); a disagreement of the engines needs an engine bug,
so one engine is replaced by one that says the opposite."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

import smtbt.commands.check as check_cmd
import smtbt.commands.compare as compare_cmd
from smtbt.cli import main
from smtbt.verify import check as real_check
from smtbt.verify.result import Result, Verdict
from ci_trees import NEVER_DONE

ROOT = Path(__file__).resolve().parents[2]
T04 = ROOT / "tests/corpus/real/btcpp/t04_reactive_sequence_a.xml"
PICKUP = ["pickup", "--bt", "(-> GotoA Pickup GotoB Place)"]


def readme_statuses() -> dict[int, str]:
    text = (ROOT / "README.md").read_text()
    table = text[text.index("## Exit status"):]
    table = table[:table.index("\n\n", table.index("| Status |"))]
    return {int(m.group(1)): m.group(2) for m in re.finditer(r"^\| (\d+) \| (.*) \|$", table,
                                                             re.M)}


@pytest.fixture
def t04(tmp_path: Path) -> Path:
    p = tmp_path / "t04.xml"
    shutil.copy(T04, p)
    return p


def _status(capsys, *argv: str) -> tuple[int, str]:
    code = main(list(argv))
    return code, capsys.readouterr().err


def test_0_holds_and_lint_clean(capsys, t04):
    assert _status(capsys, "check", str(t04))[0] == 0
    assert _status(capsys, "lint", str(t04))[0] == 0
    assert "holds" in readme_statuses()[0] and "lint clean" in readme_statuses()[0]


def test_1_violated_and_lint_findings(capsys, t04, tmp_path):
    assert _status(capsys, "check", str(t04), "--spec", "@MoveBase-only-while-BatteryOK")[0] == 1
    bad = tmp_path / "bad.xml"
    bad.write_text(T04.read_text().replace("<BatteryOK/>", "<AlwaysFailure/><BatteryOK/>"))
    assert _status(capsys, "lint", str(bad))[0] == 1
    assert "violated" in readme_statuses()[1] and "lint findings" in readme_statuses()[1]


def test_2_bad_input_is_one_line_with_file_line_and_column(capsys, tmp_path):
    broken = tmp_path / "broken.xml"
    broken.write_text("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n")
    for command in ("check", "lint"):
        code, err = _status(capsys, command, str(broken))
        assert code == 2
        assert re.fullmatch(rf"smtbt: error: {re.escape(str(broken))}:\d+:\d+: .*\n", err)
    assert "bad input" in readme_statuses()[2]


def test_3_the_engines_disagree(capsys, monkeypatch):
    # the symbolic engine's answer is made the opposite of the explicit one's, without
    # running it: a proof it does not find in time (a loaded machine) would be UNKNOWN,
    # which disagrees with nothing
    def opposite(system, formula, engine, options):
        r = real_check(system, formula, "explicit", options)
        if engine == "symbolic":
            return Result(Verdict.VIOLATED if r.verdict is Verdict.HOLDS else Verdict.HOLDS,
                          engine)
        return r
    monkeypatch.setattr(compare_cmd, "check", opposite)
    code, err = _status(capsys, "compare", *PICKUP)
    assert code == 3 and "ENGINES DISAGREE" in err
    assert "disagree" in readme_statuses()[3]


def test_4_undecided_and_limits(capsys, t04):
    code, _ = _status(capsys, "check", str(t04), "--engine", "explicit", "--max-states", "5")
    assert code == 4
    assert main(["lint", str(t04), "--max-states", "3"]) == 4
    assert "note: exploration stopped (more than 3 states)" in capsys.readouterr().out
    assert "undecided" in readme_statuses()[4]


def test_130_interrupted(capsys, monkeypatch):
    def interrupt(*a, **k):
        raise KeyboardInterrupt
    monkeypatch.setattr(check_cmd, "check", interrupt)
    code, err = _status(capsys, "check", *PICKUP)
    assert code == 130 and err.startswith("smtbt: interrupted after ")
    assert "interrupted" in readme_statuses()[130]


def test_several_trees_exit_with_the_first_of_2_1_4_that_occurred(capsys, t04, tmp_path):
    never = tmp_path / "never.xml"
    never.write_text(NEVER_DONE)           # 4 states: decided within --max-states 10
    broken = tmp_path / "broken.xml"
    broken.write_text("<root>\n")
    small = ["--engine", "explicit", "--max-states", "10"]     # t04 (22 states): undecided
    assert _status(capsys, "check", str(t04), str(t04), *small)[0] == 4
    assert _status(capsys, "check", str(t04), str(never), *small)[0] == 1
    assert _status(capsys, "check", str(never), str(broken), str(t04), *small)[0] == 2
    assert _status(capsys, "check", str(t04), str(t04))[0] == 0
    readme = (ROOT / "README.md").read_text()
    assert "the first of 2, 1, 4 that occurred" in readme


def test_the_table_lists_exactly_the_statuses_tested_here():
    tested = {int(m.group(1)) for m in re.finditer(r"^def test_(\d+)_", Path(__file__).read_text(),
                                                   re.M)}
    assert set(readme_statuses()) == tested == {0, 1, 2, 3, 4, 130}
