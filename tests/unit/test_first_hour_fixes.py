"""More of issue 20's list ("Claims and messages that are wrong", "Output that a roboticist
cannot act on"), through the CLI: each test failed before its fix."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from smtbt.cli import main

ROOT = Path(__file__).resolve().parents[2]
DOOR = """name = "door"
conditions = ["DoorOpen", "AtDoor"]
volatile = ["DoorOpen"]
spec = "F GoThrough_s"
[actions.GotoDoor]
results = ["AtDoor"]
[actions.GoThrough]
requires = ["AtDoor", "DoorOpen"]
"""


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture
def door(tmp_path: Path) -> Path:
    p = tmp_path / "door.toml"
    p.write_text(DOOR)
    return p


def test_sequence_over_force_failure_never_succeeds(capsys, door):
    """``(Sequence A (ForceFailure B))`` gets the finding ``(Sequence A AlwaysFailure)`` gets:
    ForceFailure passes a RUNNING on, it does not run on by design."""
    for tree in ("(Sequence GotoDoor (ForceFailure GoThrough))",
                 "(Sequence GotoDoor AlwaysFailure)"):
        code, out, _ = run(capsys, "lint", str(door), "--bt", tree)
        assert code == 1 and "--bt:1:1: never-succeeds: Sequence never succeeds" in out, tree
    code, out, _ = run(capsys, "lint", str(door), "--bt",
                       "(Sequence GotoDoor (KeepRunningUntilFailure GoThrough))")
    assert "never-succeeds" not in out      # the idiom "run until something fails"


def test_a_dead_place_of_an_action_ticked_elsewhere_is_not_action_never_ticked(capsys, door):
    code, out, _ = run(capsys, "lint", str(door), "--bt", "(Fallback GotoDoor GotoDoor)")
    assert code == 1
    assert "action-never-ticked" not in out and "its events never happen" not in out
    assert "--bt:1:20: unreachable: never ticked" in out
    code, out, _ = run(capsys, "lint", str(door), "--bt", "(Fallback GotoDoor GoThrough)")
    assert "action-never-ticked: action GoThrough is never ticked" in out


def test_a_goal_reader_is_not_explained_as_no_action_writes_it(capsys):
    code, out, _ = run(capsys, "lint", "nav2", "--bt", "(Sequence GoalUpdated ComputePathToPose)")
    line = next(x for x in out.splitlines() if "constant-condition" in x)
    assert "no action writes it" not in line
    assert 'it reads the goal ([goal] GoalUpdated = "updated")' in line


def test_a_misspelt_table_is_located(capsys, tmp_path):
    bad = tmp_path / "m.toml"
    bad.write_text('name = "x"\nconditions = ["A"]\nspec = "F A"\n\n[action.OpenDoor]\n'
                   'results = ["A"]\n')
    code, _, err = run(capsys, "check", str(bad), "--bt", "A")
    assert code == 2
    assert err.startswith(f"smtbt: error: {bad}:5:1: unknown key 'action' (did you mean "
                          f"actions?)")


def test_a_mission_given_as_the_tree_says_so(capsys, monkeypatch):
    monkeypatch.chdir(Path(__file__).resolve().parents[2])   # the path as a user writes it
    code, _, err = run(capsys, "check", "pickup", "--bt", "@missions/pickup.toml")
    assert code == 2
    assert err == ("smtbt: error: missions/pickup.toml:1:1: this is a mission file (.toml), "
                   "not a tree: --bt takes a tree, as @FILE.xml (BehaviorTree.CPP XML), "
                   "@FILE.bt or text like '(Sequence A B)'; the mission is the first "
                   "argument\n")


def test_lint_counts_one_finding_in_the_singular(capsys, door):
    _, out, _ = run(capsys, "lint", str(door), "--bt", "(Sequence GotoDoor AlwaysFailure)")
    assert out.splitlines()[-1].startswith("1 finding; ")


@pytest.mark.parametrize("mission", ["pickup", "patrol1", "patrol2"])
def test_the_readmes_synthesis_table_is_what_synth_prints(capsys, mission):
    """README, "The paper's missions, synthesized" (drawn by scripts/render_missions.py
    --synth 60): the tree of each row is the first line `smtbt synth MISSION --seed 1`
    prints (charge and alarm, the slowest searches, are left to that script)."""
    import re
    readme = (ROOT / "README.md").read_text()
    row = re.search(rf"^\| {mission} \| `([^`]*)` \|", readme, re.M)
    assert row is not None
    assert main(["synth", mission, "--seed", "1"]) == 0
    assert capsys.readouterr().out.splitlines()[0] == row.group(1)


def test_synth_says_what_it_did_in_words(capsys):
    """No `<Root>` hole in the best candidate, no "counterexample no completion can avoid"."""
    assert main(["synth", "alarm", "--max-candidates", "200", "--seed", "1"]) == 1
    out = capsys.readouterr().out
    best = next(x for x in out.splitlines() if x.startswith("# best candidate"))
    assert "<" not in best and "... : a part the search had not chosen yet" in best
    assert "no completion can avoid" not in out
    assert "unfinished trees that break it however they are completed" in out


PORTS_XML = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Say message="a" volume="1"/>
      <Say message="b" volume="2"/>
      <Say message="c" volume="3"/>
    </Sequence>
  </BehaviorTree>
</root>
"""


def test_a_long_tree_and_many_unmodelled_ports_are_folded(capsys, tmp_path):
    """A nav2 tree printed its 3,000 characters on one line and 55 ports before the verdict:
    the header folds both, with the tree's file and line and the count."""
    tree = "(-> " + " ".join(["GotoA Pickup GotoB Place"] * 16) + ")"
    code, out, _ = run(capsys, "check", "pickup", "--bt", tree)
    line = next(x for x in out.splitlines() if x.startswith("tree:"))
    assert len(line) < 400 and line.endswith("... (65 nodes, at --bt:1:1; --json gives it "
                                             "whole)")
    xml = tmp_path / "ports.xml"
    xml.write_text(PORTS_XML)
    code, out, _ = run(capsys, "check", str(xml))
    kept = next(x for x in out.splitlines() if x.startswith("kept, not modelled"))
    assert kept == ("kept, not modelled: 6 ports and attributes the verdict does not read, as "
                    "Say.message=a, Say.volume=1 (--json lists them all)")
    code, out, _ = run(capsys, "check", str(xml), "--json")
    assert len(json.loads(out)["unmodelled"]) == 6


def test_the_html_report_shows_no_compiler_counter(capsys, door, tmp_path):
    """``RoundRobin[RecoveryActions]@31.idx = 0``, ``GoThrough@4 = 0``: the page's step
    detail shows the blackboard, by the mission's names, and no compiler counter."""
    import re
    report = tmp_path / "r.html"
    code, _, _ = run(capsys, "check", str(door), "--bt",
                     "(Sequence GotoDoor (RoundRobin GoThrough GotoDoor))", "--report",
                     str(report))
    assert code == 1
    page = report.read_text()
    assert "blackboard after" in page and "counters after" not in page
    assert not re.search(r"@\d", page)
    assert "automaton_states" not in page and "product_states" not in page
    # the spec is written in the header, the counterexample's spec line and the why line;
    # no "failing conjunct"/"failing part" repeats it when it is the whole spec
    import html as H
    text = H.unescape(re.sub(r"<[^>]+>", "", re.sub(r"(?s)<(script|style).*?</\1>", "", page)))
    assert text.count("F GoThrough_s") == 3, text
    assert re.search(r"\d+ states of the tree, \d+ states of the spec&#x27;s automaton", page)


def test_a_silent_engine_still_gets_a_progress_line_and_the_header_comes_first(
        capsys, monkeypatch, door):
    """A symbolic nav2 check printed nothing for its first 10 s, then nothing for 25 s while
    one solver call ran: in a log, the header is printed before the engine starts, and a
    plain line comes every interval (here 0.1 s) even while the engine reports nothing."""
    import time as T
    import smtbt.commands.check as check_cmd
    from smtbt.verify import check as real_check
    seen = {}

    def silent(system, formula, engine, options):
        seen["out"] = capsys.readouterr().out        # what was printed before the engine
        T.sleep(0.6)                                  # and no progress report
        return real_check(system, formula, engine, options)
    monkeypatch.setattr(check_cmd, "check", silent)
    monkeypatch.setenv("SMTBT_PROGRESS_EVERY", "0.1")
    code, out, err = run(capsys, "check", str(door), "--bt", "(Sequence GotoDoor GoThrough)")
    assert code == 1
    assert seen["out"].startswith("mission: door (btcpp semantics, BehaviorTree.CPP 4.8.2)\ntree:")
    lines = [x for x in err.splitlines() if x.startswith("check (auto): ")]
    assert len(lines) >= 3 and all(x.endswith(": starting") for x in lines), err
    assert out.startswith("verdict: VIOLATED")


def test_the_line_of_an_interrupted_search_counts_in_words(capsys, monkeypatch):
    """"interrupted ... while synthesizing: candidates 5, ..., best value 3.13" said what only
    the search's authors read: now the counts in words, and no value."""
    import types
    import smtbt.search.synthesis as synthesis

    def interrupted(mission, options, formula, grammar, progress, **_):
        stats = types.SimpleNamespace(generated=5, verified=2, pruned=1)
        progress(types.SimpleNamespace(stats=stats, best=types.SimpleNamespace(value=3.13)),
                 1.0)
        raise KeyboardInterrupt
    monkeypatch.setattr(synthesis, "synthesize", interrupted)
    assert main(["synth", "pickup"]) == 130
    err = capsys.readouterr().err
    assert "while synthesizing: 5 candidate trees built, 2 verified, 1 ruled out" in err, err
    assert "best value" not in err and "3.13" not in err
