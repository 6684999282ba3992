"""nav2's shipped navigation trees (tests/corpus/nav2/, unchanged) under the bundled nav2 model:
all import, and the two engines agree on the named navigation specs, every counterexample
being a run of the system that violates the spec (the independent judge of verify.lasso)."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.compiler import compile_system
from smtbt.verify import Options, Verdict, check
from smtbt.verify.lasso import confirm

CORPUS = Path(__file__).parents[1] / "corpus" / "nav2"
TREES = sorted(CORPUS.glob("*.xml"))
MISSION = load_mission("nav2")


@functools.cache
def _system(path: Path):
    tree = parse_xml(path.read_text(), str(path), MISSION)
    return compile_system(MISSION, tree, str(path))


def test_every_shipped_tree_imports_unchanged() -> None:
    assert len(TREES) == 15                      # the folder at nav2 a3a97043 (NOTICE)
    for path in TREES:
        system = _system(path)
        assert system.semantics == "btcpp" and system.transitions, path.name


SMALL = [p for p in TREES if len(_system(p).transitions) <= 700]
TINY = [p for p in TREES if len(_system(p).transitions) <= 50]


@pytest.mark.parametrize("path", SMALL, ids=lambda p: p.stem)
def test_explicit_decides_the_navigation_specs(path: Path) -> None:
    system = _system(path)
    for name, text in MISSION.specs:
        formula = parse_spec(text, MISSION)
        ex = check(system, formula, "explicit", Options(time_limit=60))
        assert ex.verdict is not Verdict.UNKNOWN, (path.name, name)
        if ex.verdict is Verdict.VIOLATED:
            confirm(system, formula, ex.counterexample)


def _out_of_reach(path: Path, spec: str) -> bool:
    """The pairs the symbolic engine does not decide in minutes (issue 21, item 4): the
    liveness under fairness everywhere, and "navigation ends" on the replanning trees."""
    return spec == "follow-under-fairness" or (
        spec == "navigation-ends" and path.stem.startswith("navigate_w_replanning"))


@pytest.mark.slow
@pytest.mark.parametrize("path", TINY, ids=lambda p: p.stem)
def test_symbolic_agrees_where_it_decides(path: Path) -> None:
    """The symbolic engine decides every navigation spec on the small trees but the ones out
    of its reach (20 volatile conditions), and agrees with the explicit one. Those it does
    not decide get a short budget: whatever it answers in it must agree too."""
    system = _system(path)
    for name, text in MISSION.specs:
        formula = parse_spec(text, MISSION)
        hard = _out_of_reach(path, name)
        sy = check(system, formula, "symbolic", Options(time_limit=1 if hard else 60))
        if sy.verdict is Verdict.UNKNOWN:
            assert hard, (path.name, name, sy.reason)
            continue
        assert sy.verdict == check(system, formula, "explicit").verdict, (path.name, name)
        if sy.verdict is Verdict.VIOLATED:
            confirm(system, formula, sy.counterexample)


@pytest.mark.slow
@pytest.mark.parametrize("path", [p for p in TREES if p not in SMALL], ids=lambda p: p.stem)
def test_large_trees_are_decided(path: Path) -> None:
    system = _system(path)
    for name in ("recovery-round-robin", "follow-failure-handled"):
        formula = parse_spec(dict(MISSION.specs)[name], MISSION)
        ex = check(system, formula, "explicit", Options(time_limit=120))
        assert ex.verdict is not Verdict.UNKNOWN, (path.name, name)
        if ex.verdict is Verdict.VIOLATED:
            confirm(system, formula, ex.counterexample)


def test_follow_needs_plan_holds_on_the_default_tree() -> None:
    """nav2's default tree plans before it follows: FollowPath is reached only through the
    planner branch, whose shortcut (the path is still valid) needs a path (HavePath)."""
    path = CORPUS / "navigate_to_pose_w_replanning_and_recovery.xml"
    formula = parse_spec(dict(MISSION.specs)["follow-needs-plan"], MISSION)
    assert check(_system(path), formula, "explicit",
                 Options(time_limit=120)).verdict is Verdict.HOLDS
