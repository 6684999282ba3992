"""Goals no tree can meet (issue 20): ``synth`` and ``repair`` say at once that a ``may_fail``
action makes ``F Act_s`` impossible for every tree (or a condition no action sets makes
``F C`` so), with the reason, instead of searching to their limit. The notice is held to the
model checker: every tree tried is VIOLATED where it is given, and no bundled mission's spec
(each has a tree that satisfies it) gets it."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.mission_loader import bundled_names, load_mission, parse_mission
from smtbt.search.impossible import impossible_goal
from smtbt.spec import parse_spec

ROOT = Path(__file__).resolve().parents[2]
DOOR = """name = "door"
conditions = ["DoorOpen", "AtDoor", "Inside"]
volatile = ["DoorOpen"]
spec = "G (GoThrough_s -> DoorOpen) & F GoThrough_s"
[actions.GotoDoor]
results = ["AtDoor"]
[actions.GoThrough]
requires = ["AtDoor", "DoorOpen"]
results = ["Inside"]
may_fail = true
"""
TREES = ["(-> GotoDoor GoThrough)", "(? GoThrough GotoDoor)",
         '(-> GotoDoor (RetryUntilSuccessful num_attempts="-1" GoThrough))',
         '(ReactiveSequence GotoDoor (KeepRunningUntilFailure (Inverter GoThrough)))']


@pytest.fixture
def door(tmp_path: Path) -> Path:
    p = tmp_path / "door.toml"
    p.write_text(DOOR)
    return p


def run(capsys, *argv: str) -> tuple[int, str, str, float]:
    t0 = time.perf_counter()
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err, time.perf_counter() - t0


def test_synth_says_at_once_that_no_tree_can_succeed_and_why(capsys, door):
    code, out, _, seconds = run(capsys, "synth", str(door), "--time-limit", "5")
    assert code == 1 and seconds < 3
    assert out.startswith("# no tree found for door: no tree can satisfy G (GoThrough_s -> "
                          "DoorOpen) & F GoThrough_s: every tree has a run in which "
                          "GoThrough_s never happens, because GoThrough may fail each time "
                          "it is ticked (may_fail = true)")
    code, out, _, _ = run(capsys, "synth", str(door), "--time-limit", "5", "--json")
    d = json.loads(out)
    assert (code, d["found"], d["reason"]) == (1, False, "impossible")
    assert d["impossible"]["never"] == ["GoThrough_s never happens"]


def test_repair_says_at_once_that_no_edit_can_help(capsys, door):
    code, out, _, seconds = run(capsys, "repair", str(door), "--bt", TREES[0],
                                "--time-limit", "5")
    assert code == 1 and seconds < 3
    assert out.startswith("no repair: no tree can satisfy") and "may_fail = true" in out
    code, out, _, _ = run(capsys, "repair", str(door), "--bt", TREES[0], "--time-limit", "5",
                          "--json")
    assert json.loads(out)["status"] == "impossible"


def test_a_condition_only_a_failing_action_sets_is_never_true(capsys, door):
    """``F Inside``: only GoThrough's results set Inside, and GoThrough may always fail."""
    code, out, _, _ = run(capsys, "synth", str(door), "--spec", "F Inside",
                          "--time-limit", "5")
    assert code == 1
    assert "Inside is never true, because GoThrough may fail each time it is ticked " \
           "(may_fail = true); Inside may start false, the world does not change it, and " \
           "only the results of GoThrough set it true" in out


@pytest.mark.parametrize("spec", ["F GoThrough_s", "F Inside", "G F Inside_s",
                                  "G (GoThrough_s -> DoorOpen) & F GoThrough_s"])
def test_every_tree_tried_violates_a_goal_called_impossible(capsys, door, spec):
    mission = load_mission(door)
    assert impossible_goal(mission, parse_spec(spec, mission)) is not None
    for tree in TREES:
        code, out, _, _ = run(capsys, "check", str(door), "--bt", tree, "--spec", spec)
        assert code == 1, (tree, out)


def test_reachable_goals_get_no_notice():
    """Without may_fail the door may be gone through; a goal an action's on_running or a
    volatile condition can meet is not impossible; nor is any bundled mission's spec."""
    plain = parse_mission(DOOR.replace("may_fail = true\n", ""))
    assert impossible_goal(plain) is None
    door = parse_mission(DOOR)
    for spec in ("F AtDoor", "G F GotoDoor_s", "F DoorOpen", "G !GoThrough_s",
                 "F GoThrough_s | F AtDoor", "F GoThrough_f"):
        assert impossible_goal(door, parse_spec(spec, door)) is None, spec
    running = parse_mission(DOOR.replace('results = ["Inside"]',
                                         'results = ["Inside"]\non_running = ["Inside"]'))
    assert impossible_goal(running, parse_spec("F Inside", running)) is None
    for name in bundled_names():
        mission = load_mission(name)
        assert impossible_goal(mission) is None, name


def test_the_corpus_crossdoor_chain():
    """t05's mission: PickLock may fail, so DoorLocked stays true, so OpenDoor fails, so the
    door stays closed and PassThroughDoor fails; every fact of the chain is said."""
    mission = load_mission(ROOT / "tests/corpus/real/btcpp/t05_crossdoor.toml")
    found = impossible_goal(mission, parse_spec("F PassThroughDoor_s", mission))
    assert found is not None and found.claims == ("PassThroughDoor_s never happens",)
    assert [r.split(" ")[0] for r in found.reasons] == ["PickLock", "DoorLocked", "OpenDoor",
                                                        "IsDoorClosed", "PassThroughDoor"]
