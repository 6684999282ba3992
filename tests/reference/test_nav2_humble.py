"""ROS 2 Humble's nav2 unit tests, on the reference and as scenarios under BT.CPP 3.8.7.

A BT.CPP 3.x release runs Humble's nav2 (smtbt/semantics.py, ``NodeFacts.nav2``;
docs/nav2.md, "nav2 by distribution"). The tests are nav2's own, from the ``humble`` branch
(ros-navigation/navigation2 3c3db59d6, ``nav2_behavior_tree/test/plugins/control/``), in the
two layers of ``test_nav2_scenarios.py``:

1. ``test_ref_*``: the nav2 test step by step on ``tests/nav2_reference.py`` with Humble's
   classes (``nav2_reference.HUMBLE``: RoundRobin and RecoveryNode transcribed from the
   humble branch; PipelineSequence's humble source is main's without the SKIPPED case).
2. ``test_scn_*``: the same child statuses in a tree of mission actions, compiled under
   ``btcpp_version = "3.8.7"``; the compiled system and the Humble reference must agree on
   where each run is left. The reference's BT.CPP part is 4.8.2's; the node contract these
   trees use (``ControlNode::haltChild`` / ``resetChildren`` halt only a RUNNING child,
   ``DecoratorNode::executeTick`` resets a completed child, ``StatefulActionNode::tick``,
   Sequence) is the same in 3.8.7's ``src/control_node.cpp``, ``src/decorator_node.cpp``,
   ``src/action_node.cpp`` (tests/btcpp_sources/3.8.7.tar.xz).

Where Humble differs from main in control flow (RoundRobin: always wraps around, no
``wrap_around`` port), the scenarios also run under 4.8.2, whose verdict must differ.
"""

from __future__ import annotations

import pytest

import nav2_reference as R
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.export.btcpp_xml import to_xml
from smtbt.runs import first_mismatch
from smtbt.syntax.bt import parse_tree
from test_nav2_nodes import MISSION as MAIN   # A, B, C run up to 3 ticks, D 1

S, F, RN, I = R.SUCCESS, R.FAILURE, R.RUNNING, R.IDLE

HUMBLE = MAIN.with_btcpp_version("3.8.7")
MODELS = R.models_from_mission(HUMBLE)

# -- layer 1: Humble's tests on the reference ---------------------------------------------------


def fixture(xml_body: str) -> R.Runtime:
    xml = f'<root main_tree_to_execute="T"><BehaviorTree ID="T">{xml_body}</BehaviorTree></root>'
    return R.Runtime(xml, {}, [], {}, None, classes=dict(
        R.HUMBLE, Dummy=R.DummyNode, RecoveryDummy=R.RecoveryDummy))


RR_XML = '<RoundRobin name="T"><Dummy name="a"/><Dummy name="b"/><Dummy name="c"/></RoundRobin>'


def test_ref_humble_round_robin_failure_on_idle_child():
    # test_round_robin_node.cpp (humble), test_failure_on_idle_child
    rt = fixture(RR_XML)
    rt.node("a").change_status(I)
    with pytest.raises(R.TreeError):
        rt.root.execute_tick()


def test_ref_humble_round_robin_failure():
    # test_round_robin_node.cpp (humble), test_failure
    rt = fixture(RR_XML)
    a, b, c = (rt.node(n) for n in "abc")
    a.change_status(F), b.change_status(RN)
    assert rt.root.execute_tick() == RN
    b.change_status(F), c.change_status(RN)
    assert rt.root.execute_tick() == RN
    c.change_status(F)
    assert rt.root.execute_tick() == F
    assert [a.status, b.status, c.status] == [I, I, I]


def test_ref_humble_round_robin_behavior():
    # test_round_robin_node.cpp (humble), test_behavior: the fixture sets no wrap_around (main's
    # fixture sets it true to keep this test): after the third child's FAILURE it wraps around
    rt = fixture(RR_XML)
    a, b, c = (rt.node(n) for n in "abc")
    for statuses, want in [((RN, I, I), RN), ((F, RN, I), RN), ((F, S, I), S),
                           ((I, I, RN), RN), ((RN, I, F), RN), ((F, S, F), S)]:
        for d, s in zip((a, b, c), statuses):
            d.change_status(s)
        assert rt.root.execute_tick() == want, (statuses, want)
    assert [a.status, b.status, c.status] == [I, I, I]


def test_ref_humble_round_robin_has_no_wrap_around():
    # round_robin_node.hpp (humble): providedPorts() is empty; BT.CPP 3.8's XML parser
    # refuses a port the manifest does not have (src/xml_parsing.cpp)
    with pytest.raises(R.TreeError):
        fixture('<RoundRobin wrap_around="true"><Dummy/></RoundRobin>')


REC_XML = '<RecoveryNode name="T" number_of_retries="1"><RecoveryDummy name="a"/>' \
          '<RecoveryDummy name="b"/></RecoveryNode>'


def _recovery() -> tuple[R.Runtime, R.Node, R.Node]:
    """A fresh RecoveryNode fixture over dummies a and b, and the two."""
    rt = fixture(REC_XML)
    return rt, rt.node("a"), rt.node("b")


def test_ref_humble_recovery():
    # test_recovery_node.cpp (humble): test_only_two_children, test_running,
    # test_failure_on_idle_child, test_success_one_retry, test_failure_one_retry
    rt = fixture('<RecoveryNode name="T"><Dummy/><Dummy/><Dummy/></RecoveryNode>')
    with pytest.raises(R.TreeError):
        rt.root.execute_tick()
    rt, a, b = _recovery()
    a.change_status(RN)
    assert rt.root.execute_tick() == RN
    a.change_status(F), b.change_status(RN)
    assert rt.root.execute_tick() == RN
    rt, a, b = _recovery()
    a.change_status(I)
    with pytest.raises(R.TreeError):
        rt.root.execute_tick()
    a.change_status(F), b.change_status(I)
    with pytest.raises(R.TreeError):
        rt.root.execute_tick()
    rt, a, b = _recovery()
    a.change_status(S)
    assert rt.root.execute_tick() == S
    a.return_success_on(1), a.change_status(F), b.change_status(S)
    assert rt.root.execute_tick() == S
    assert rt.root.status == S and a.status == I and b.status == I
    rt, a, b = _recovery()
    a.change_status(F), b.change_status(F)
    assert rt.root.execute_tick() == F
    assert rt.root.status == F and a.status == I and b.status == I
    a.return_failure_on(1), a.change_status(F), b.change_status(S)
    assert rt.root.execute_tick() == F
    assert rt.root.status == F and a.status == I and b.status == I


# -- layer 2: the scenarios under BT.CPP 3.8.7 --------------------------------------------------


def verdicts(mission, tree: str, ticks, expect=None) -> tuple[int | None, int | None]:
    """(the tick where the system compiled under ``mission``'s release leaves the run, the
    tick where the Humble reference does), None where it admits the whole run."""
    system = compile_system(mission, parse_tree(tree))
    events, ends, tick_of = [], [], []
    for t, tick in enumerate(ticks):
        tick = list(tick) or ["idle"]
        events += tick
        ends += [False] * (len(tick) - 1) + [True]
        tick_of += [t] * len(tick)
    bad = first_mismatch(system, events, ends)
    ref = R.admits(to_xml(system), MODELS, [], {}, [], ticks, expect=expect, classes=R.HUMBLE)
    return None if bad is None else tick_of[bad], ref


def agree(tree: str, ticks, expect=None) -> int | None:
    model, ref = verdicts(HUMBLE, tree, ticks, expect)
    assert model == ref, f"{tree}: our system leaves at tick {model}, the reference at {ref}"
    return model


def test_scn_humble_round_robin_failure():
    # test_round_robin_node.cpp (humble), test_failure; then the index is back at A
    rr = "(RoundRobin name=T A B C)"
    assert agree(rr, [["A_f", "B_r"], ["B_f", "C_r"], ["C_f"], ["A_s"]],
                 [{"T": RN}, {"T": RN}, {"T": F, "A:after": I, "B:after": I, "C:after": I},
                  {"T": S}]) is None
    assert agree(rr, [["A_f", "B_r"], ["B_f", "C_r"], ["C_f", "A_s"]]) == 2


def test_scn_humble_round_robin_behavior():
    # test_round_robin_node.cpp (humble), test_behavior: C fails and A runs in the same tick
    # (main's default, wrap_around false, ends the node there: FAILURE)
    rr = "(RoundRobin name=T A B C)"
    ticks = [["A_r"], ["A_f", "B_r"], ["B_s"], ["C_r"], ["C_f", "A_r"], ["A_f", "B_s"]]
    expect = [{"T": RN}, {"T": RN}, {"T": S}, {"T": RN}, {"T": RN},
              {"T": S, "A:after": I, "B:after": I, "C:after": I}]
    assert agree(rr, ticks, expect) is None
    assert agree(rr, ticks + [["C_s"]]) is None
    assert agree(rr, [["A_r"], ["A_f", "B_r"], ["B_s"], ["A_s"]]) == 3
    assert verdicts(MAIN, rr, ticks)[0] == 4          # main: no A after C's FAILURE


def test_scn_humble_round_robin_last_success_wraps():
    # round_robin_node.cpp (humble): the last child's SUCCESS is the node's, and the next
    # start is at the first child; main (10ad099d9, wrap_around false) ends it in FAILURE
    tree = "(Sequence (RoundRobin name=T A B) D)"
    ticks = [["A_f", "B_s", "D_s"], ["A_s", "D_s"]]
    assert agree(tree, ticks, [{"T": S}, {"T": S}]) is None
    assert agree(tree, [["A_f", "B_s"], ["A_s", "D_s"]]) == 0
    assert verdicts(MAIN, tree, ticks)[0] == 0
    assert verdicts(MAIN, tree, [["A_f", "B_s"], ["A_s", "D_s"]])[0] is None


def test_scn_humble_round_robin_refuses_wrap_around():
    # round_robin_node.hpp (humble): no ports
    with pytest.raises(CompileError, match="wrap_around"):
        compile_system(HUMBLE, parse_tree("(RoundRobin wrap_around=true A B)"))


REC = "(Sequence (RecoveryNode name=T A B) D)"


def test_scn_humble_recovery():
    # test_recovery_node.cpp (humble): test_running, test_success_one_retry,
    # test_failure_one_retry (the same rule as main's without the SKIPPED cases)
    assert agree(REC, [["A_r"], ["A_f", "B_r"], ["B_s", "A_s", "D_s"]],
                 [{"T": RN}, {"T": RN}, {"T": S}]) is None
    assert agree(REC, [["A_s", "D_s"], ["A_f", "B_s", "A_s", "D_s"]],
                 [{"T": S}, {"T": S, "A:after": I, "B:after": I}]) is None
    assert agree(REC, [["A_f", "B_f"], ["A_f", "B_s", "A_f"], ["A_s", "D_s"]],
                 [{"T": F, "A:after": I, "B:after": I}, {"T": F, "A:after": I, "B:after": I},
                  {"T": S}]) is None
    assert agree(REC, [["A_f", "B_s", "A_f", "B_s"]]) == 0     # one retry only
    assert agree("(Sequence (RecoveryNode number_of_retries=2 A B) D)",
                 [["A_f", "B_s", "A_f", "B_s", "A_s", "D_s"]]) is None


def test_scn_humble_pipeline():
    # test_pipeline_sequence.cpp (humble): test_failure, test_behavior (A and B under
    # GoalUpdater, so that they may complete and run again: see test_nav2_scenarios.py)
    tree = "(PipelineSequence name=T (GoalUpdater A) B C)"
    after = {"A:after": I, "B:after": I, "C:after": I}
    assert agree(tree, [["A_f"], ["A_s", "B_f"], ["A_s", "B_s", "C_f"], ["A_s", "B_s", "C_r"],
                        ["A_f", "C_h"]],
                 [dict(after, T=F)] * 3 + [{"T": RN}, dict(after, T=F)]) is None
    tree = "(PipelineSequence name=T (GoalUpdater name=G A) (GoalUpdater B) C)"
    ticks = [["A_r"], ["A_s", "B_r"], ["A_r", "B_s", "C_r"], ["A_r", "B_s", "C_s", "A_h"]]
    assert agree(tree, ticks, [{"T": RN}, {"T": RN}, {"T": RN}, dict(after, T=S)]) is None
    assert agree(tree, ticks[:3] + [["A_r", "B_s", "C_s"], ["A_r"]]) == 3   # A_h missing


@pytest.mark.parametrize("node", ["NonblockingSequence", "PersistentSequence",
                                  "PauseResumeController"])
def test_humble_lacks_the_newer_controls(node):
    # navigation2 humble has no plugins/control/{nonblocking,persistent}_sequence.cpp nor
    # pause_resume_controller.cpp (fc8a642a8, 8e3aee684 on main)
    port = " current_child_idx={i}" if node == "PersistentSequence" else ""
    with pytest.raises(CompileError, match="not in ROS 2 Humble"):
        compile_system(HUMBLE, parse_tree(f"({node}{port} A B)"))
    compile_system(MAIN, parse_tree(f"({node}{port} A B)"))


def test_humble_recovery_tree_goes_on_after_a_successful_back_up():
    # scripts/round_robin_versions.py on one of Humble's trees (tests/corpus/nav2_humble/):
    # Humble's RoundRobin wraps, so BackUp's SUCCESS is a successful recovery and the
    # navigation retries; under main's RoundRobin (4.8.2) it ends in FAILURE at once
    from pathlib import Path

    from smtbt.mission_loader import load_mission
    from smtbt.spec import parse_spec
    from smtbt.syntax.btcpp_xml import parse_xml
    from smtbt.verify import Options, check

    path = (Path(__file__).parents[1] / "corpus" / "nav2_humble"
            / "navigate_to_pose_w_replanning_and_recovery.xml")
    verdicts = {}
    for release in ("3.8.7", "4.8.2"):
        mission = load_mission("nav2").with_btcpp_version(release)
        system = compile_system(mission, parse_xml(path.read_text(), str(path), mission))
        result = check(system, parse_spec("G (BackUp_s -> X !root_f)", mission), "explicit",
                       Options(time_limit=60))
        verdicts[release] = result.verdict.name
    assert verdicts == {"3.8.7": "HOLDS", "4.8.2": "VIOLATED"}
