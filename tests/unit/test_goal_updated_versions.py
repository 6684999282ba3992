"""nav2 issue #6082 by BT.CPP release: can a goal update pre-empt a running recovery?

nav2's trees put ``GoalUpdated`` first under a ``ReactiveFallback`` whose second child is the
recovery ``RoundRobin``. GoalUpdated returns FAILURE when ticked from IDLE and SUCCESS only
when ticked while active with a new goal. Up to 4.3.5 the RUNNING RoundRobin halts only the
children after it, so the failed GoalUpdated keeps its status and sees the next goal: a goal
update pre-empts the recovery. From 4.3.6 (4fec9893) the children before it are halted, from
4.3.8 every other one: GoalUpdated is IDLE at each tick and never succeeds (docs/nav2.md,
"GoalUpdated by BT.CPP release"). The rules are the release's (smtbt.semantics.NodeFacts); the
ReactiveFallback facts themselves are checked against the releases built from source
(tests/reference/test_btcpp_versions.py).
"""

from __future__ import annotations

import pytest

from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.mission_loader import load_mission
from smtbt.nodes import use_release
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.verify import Verdict, check

TREE = "(ReactiveFallback GoalUpdated (RoundRobin Spin Wait))"
SPEC = "G !GoalUpdated_s"


@pytest.fixture(autouse=True)
def _library_at_4_8_2():
    yield
    use_release(None)


@pytest.mark.parametrize("version,verdict", [("4.3.5", Verdict.VIOLATED),
                                             ("4.3.6", Verdict.HOLDS),
                                             ("4.8.2", Verdict.HOLDS),
                                             ("4.10.0", Verdict.HOLDS)])
def test_goal_updated_preempts_the_recovery_only_before_4_3_6(version: str, verdict: Verdict):
    mission = load_mission("nav2").with_btcpp_version(version)
    system = compile_system(mission, parse_tree(TREE))
    spec = parse_spec(SPEC, mission)
    for engine in ("explicit", "symbolic"):
        r = check(system, spec, engine)
        assert r.verdict is verdict, (version, engine)
    if verdict is Verdict.VIOLATED:
        # the pre-emption itself: GoalUpdated fails as Spin starts, keeps its FAILURE while
        # Spin runs, then sees the new goal and halts Spin
        events = [s.event for s in r.counterexample.prefix] + \
            [s.event for s in r.counterexample.loop]
        assert events[:4] == ["GoalUpdated_f", "Spin_r", "GoalUpdated_s", "Spin_h"], events


def test_the_command_says_it(capsys):
    """``smtbt check nav2 --btcpp-version``: the verdict of issue 19's example, and no line
    about unmodelled rules for a modelled release."""
    code = main(["check", "nav2", "--bt", TREE, "--spec", SPEC, "--btcpp-version", "4.3.5"])
    out, err = capsys.readouterr()
    assert code == 1 and "verdict: VIOLATED" in out and "GoalUpdated_s Spin_h" in out
    assert "node rules" not in err
    code = main(["check", "nav2", "--bt", TREE, "--spec", SPEC, "--btcpp-version", "4.3.6"])
    out, err = capsys.readouterr()
    assert code == 0 and "verdict: HOLDS" in out and "node rules" not in err


def test_lint_says_it_by_release(capsys):
    """lint's never-succeeds finding on GoalUpdated is 4.3.6+'s: under 4.3.5 it can succeed
    (the stand-ins that say what a node can return are compiled at the mission's release)."""
    for version, findings in (("4.3.5", False), ("4.8.2", True)):
        main(["lint", "nav2", "--bt", TREE, "--btcpp-version", version])
        out, err = capsys.readouterr()
        assert ("never-succeeds: condition GoalUpdated" in out + err) is findings, version
