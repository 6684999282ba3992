"""The blackboard's second slice (issue 18): the pre-condition attributes (``_skipIf``,
``_successIf``, ``_failureIf``, ``_while``), ``_onHalted``, ``Switch2`` ... ``Switch6``,
``UnsetBlackboard`` and counts read from the blackboard. What BT.CPP does is held to in
``tests/reference/test_blackboard_btcpp.py`` (random trees in lockstep with BT.CPP 4.8.2);
here: end to end through the CLI, the located errors, and the costs that must not grow."""

from __future__ import annotations

from pathlib import Path

import pytest

from cli_run import run
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.mission_loader import parse_mission
from smtbt.script import ScriptSyntaxError
from smtbt.script.values import switch_equal
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.verify import Verdict, check

ROBOT = '''name = "robot"
conditions = []
spec = "G !Alarm_s"
[actions.GoKitchen]
[actions.GoDoor]
[actions.Alarm]
[actions.Act]
running_bound = 2
may_fail = true
'''
BOARD = '''[blackboard]
target = { type = "string", values = ["kitchen", "door"] }
n = { type = "int", min = 0, max = 3, init = 0 }
'''
SWITCH = ('(Switch3 variable="{target}" case_1="kitchen" case_2="door" case_3="lab" GoKitchen '
          'GoDoor Alarm Alarm)')
# the tree of the CLI test: the Script decides the target, so neither the Switch's lab and
# default branches nor the skipped Alarm can run
TREE = (f'(Sequence (Script code="target := \'kitchen\'") {SWITCH} '
        f'(Alarm _skipIf="target != \'door\'"))')



def _files(tmp_path: Path, mission: str, tree: str) -> tuple[str, str]:
    m, t = tmp_path / "m.toml", tmp_path / "t.bt"
    m.write_text(mission)
    t.write_text(tree)
    return str(m), "@" + str(t)


def test_skipif_and_switch3_make_the_false_alarm_disappear(capsys, tmp_path):
    """With the [blackboard], _skipIf and Switch3 read the variable the Script wrote: the
    Alarm never succeeds. Without it the Switch is the environment's choice (the false
    alarm) and _skipIf is refused."""
    m, t = _files(tmp_path, ROBOT + BOARD, TREE)
    for engine in ("explicit", "auto"):
        code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", engine)
        assert code == 0 and "HOLDS" in out, out
    old, t2 = _files(tmp_path, ROBOT, f'(Sequence (Script code="target := \'kitchen\'") '
                                      f'{SWITCH})')
    code, out, _ = run(capsys, "check", old, "--bt", t2, "--engine", "explicit")
    assert code == 1 and "VIOLATED" in out and "Alarm_s" in out
    _, t3 = _files(tmp_path, ROBOT, TREE)
    code, _, err = run(capsys, "check", old, "--bt", t3)
    assert code == 2 and "_skipIf" in err and "[blackboard]" in err


@pytest.mark.parametrize("tree,message", [
    (SWITCH.replace('case_3="lab"', 'case_3="lab" case_4="x"'), "unknown attribute 'case_4'"),
    ('(Switch3 variable="{target}" case_1="a" GoKitchen GoDoor Alarm)',
     "needs exactly 4 child(ren), not 3"),
    ('(Sequence (Alarm _skipIf="target == ") Act)', "at offset"),
    ('(Sequence (Alarm _while="") Act)', "empty script"),
    ('(Switch2 variable="{n}" case_1="1" case_2="2" Act Act Act)', "n is a int variable"),
    ('(Switch2 variable="{target}" case_1="{n}" case_2="2" Act Act Act)',
     "case read from the blackboard"),
    ('(Repeat num_cycles="{m}" Act)', "'m' is not a variable"),
    ('(Repeat num_cycles="{target}" Act)', "a string one is not modelled"),
    ('(UnsetBlackboard key="m")', "not a variable"),
])
def test_bad_input_is_one_located_line_and_exit_2(capsys, tmp_path, tree, message):
    m, t = _files(tmp_path, ROBOT + BOARD, tree)
    code, out, err = run(capsys, "check", m, "--bt", t)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and message in lines[0], err
    assert f"{t[1:]}:1:" in lines[0], lines[0]     # file, line and column


def _system(tree: str, board: str = BOARD):
    mission = parse_mission(ROBOT + board, "m.toml")
    return mission, compile_system(mission, parse_tree(tree))


def _holds(tree: str, spec: str, board: str = BOARD, engines=("explicit", "symbolic")):
    mission, system = _system(tree, board)
    return {e: check(system, parse_spec(spec, mission), e).verdict for e in engines}


def test_preconditions_give_the_status_while_idle():
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    # _failureIf before _successIf before _skipIf (tree_node.h, PreCond's order)
    both = '(Sequence (Fallback (Act _successIf="n == 0" _failureIf="n == 0") Alarm))'
    assert set(_holds(both, "F Alarm_s", ints).values()) == {Verdict.HOLDS}
    assert set(_holds(both, "F Act_r", ints).values()) == {Verdict.VIOLATED}
    # _successIf skips the tick: Act never runs; the post-condition follows the status
    post = '(Sequence (Act _successIf="true" _onSuccess="n := 2") (Alarm _skipIf="n == 2"))'
    assert set(_holds(post, "G !Alarm_s && G !Act_r", ints).values()) == {Verdict.HOLDS}


def test_while_halts_the_running_node_then_runs_its_onhalted():
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    tree = ('(ReactiveSequence (Script code="n += 1") '
            '(Act _while="n < 2" _onHalted="n := 0"))')
    # tick 1: n = 1, Act RUNNING; tick 2: n = 2, _while is false: Act is halted (Act_h),
    # its _onHalted sets n back to 0, the node is SKIPPED; tick 3: n = 1, Act is ticked
    # (without the reset n would be 3 and Act skipped: an idle tick)
    got = _holds(tree, "G (Act_h -> X (Act_r || Act_s || Act_f))", ints)
    assert set(got.values()) == {Verdict.HOLDS}, got
    got = _holds(tree, "G !Act_h", ints)
    assert set(got.values()) == {Verdict.VIOLATED}, got


def test_unset_blackboard_is_a_stop_outside_the_domain():
    got = _holds('(Sequence GoKitchen (UnsetBlackboard key="n") Alarm)',
                 "G !Alarm_s && F UnsetBlackboard_error")
    assert set(got.values()) == {Verdict.HOLDS}, got


@pytest.mark.parametrize("tree", [
    '(Sequence (Repeat num_cycles="{n}" Act) Alarm)',
    '(Sequence (Script code="n := 2") (RetryUntilSuccessful num_attempts="{n}" Act) Alarm)',
])
def test_a_count_from_a_variable_costs_the_same_whatever_its_range(tree):
    """The count and its counter are script variables: a range of 3000 compiles to the
    transitions of a range of 3."""
    sizes = []
    for hi in (3, 3000):
        board = BOARD.replace("max = 3", f"max = {hi}").replace("min = 0", "min = -1")
        _, system = _system(tree, board)
        sizes.append((len(system.locations), len(system.transitions)))
    assert sizes[0] == sizes[1]


@pytest.mark.slow
def test_repeat_reads_its_count_at_every_tick():
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    # n = 0 from the start: Repeat succeeds at once and never ticks Act
    assert set(_holds('(Sequence (Repeat num_cycles="{n}" Act) Alarm)', "G !Act_r",
                      ints).values()) == {Verdict.HOLDS}
    # Act may fail: Retry with n := 2 tries twice, then the Sequence fails (no Alarm)
    tree = ('(Fallback (Sequence (Script code="n := 2") (RetryUntilSuccessful '
            'num_attempts="{n}" (Sequence Act (Script code="n := 0")))) Alarm)')
    assert set(_holds(tree, "G !Alarm_s", ints).values()) == {Verdict.VIOLATED}
    # ... and never before a failure of Act (the inner Script runs only after a success)
    assert set(_holds(tree, "!Alarm_s W Act_f", ints).values()) == {Verdict.HOLDS}


@pytest.mark.parametrize("a,b,same", [
    ("5", "5", True), ("5", " 5", True), ("5", "+5", True), ("5", "5abc", True),
    ("5", "5.0", True), ("5", "0x5", True), ("5", "5e0", True), ("5", "nan", False),
    ("kitchen", "kitchen ", False), ("", "", True), ("a", "b", False),
])
def test_switch_comparison_is_btcpps(a, b, same):
    """CheckStringEquality as measured in BT.CPP 4.8.2 (the reference test compares random
    strings with BT.CPP itself)."""
    assert switch_equal(a, b, {}) is same


def test_pre_and_post_attributes_need_a_blackboard_and_parse():
    mission = parse_mission(ROBOT, "m.toml")
    with pytest.raises(CompileError, match="only with a \\[blackboard\\]"):
        compile_system(mission, parse_tree('(Act _onHalted="n := 1")'))
    mission = parse_mission(ROBOT + BOARD, "m.toml")
    with pytest.raises(ScriptSyntaxError, match="offset"):
        compile_system(mission, parse_tree('(Act _skipIf="n ==")'))
    with pytest.raises(CompileError, match="ticks again before resetting"):
        compile_system(mission, parse_tree('(IfThenElse (Act _successIf="n == 1") Alarm)'))


def test_a_precondition_under_a_memory_sequence_has_two_variables_with_two_names():
    """Precondition keeps its own member ``running`` (BT.CPP's ``_children_running``), and
    under a parent that reads its previous status it gets a status variable too: they used to
    share a name, which Z3 made one variable, so the symbolic engine answered HOLDS for
    ``G !Act_s`` where the explicit engine (and BT.CPP: GoDoor succeeds, the SequenceWithMemory
    yields, the next tick reaches Act) finds a run."""
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    tree = '(SequenceWithMemory GoDoor (Precondition if="true" else=SKIPPED Act))'
    _, system = _system(tree, ints)
    names = [v.name for v in system.variables]
    assert len(names) == len(set(names)), names
    assert set(_holds(tree, "G !Act_s", ints).values()) == {Verdict.VIOLATED}


def test_a_count_that_drops_leaves_the_running_child_unhalted():
    """Repeat reads num_cycles at every tick (repeat_node.cpp 35-45): when the count drops to
    what was done while its child is RUNNING, it returns SUCCESS without ticking or halting
    the child, and its parent's resetChild halts only a RUNNING child (the Repeat is not), so
    Act stays RUNNING and is never halted; the next tick from IDLE ticks it on (onRunning).
    Measured in behaviortreepy. smtbt used to halt the whole subtree there (found by the
    mixed lockstep, seed 674)."""
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    tree = ('(LoopInt queue="2;0" value="{n}" (Repeat num_cycles="{n}" (Sequence '
            '(Script code="n := 0") Act)))')
    assert set(_holds(tree, "G !Act_h", ints).values()) == {Verdict.HOLDS}
    # the running Act ticked on after the LoopInt wrote 2: the Script before it not run again
    assert set(_holds(tree, "G !(Act_r && {n == 2})", ints).values()) == {Verdict.VIOLATED}


def test_a_precondition_whose_child_skips_ticks_it_again_without_its_script():
    """BT.CPP's ``_children_running`` is set when the ``if`` script holds and cleared only
    when the child completes (script_precondition.h 52-66): a SKIPPED child leaves it set,
    and a parent's resetChildren (resetStatus) does not touch it, so the next tick ticks the
    child without the script. Measured in behaviortreepy: the first tick skips Act and sets
    n to 0; the second ticks Act although ``n == 1`` is false. The rule's member used to be
    the status variable a parent that reads the previous status gives the node (the same
    key), which the reset cleared: Act never ran (found by the mixed lockstep, seed 278)."""
    ints = BOARD.replace('target = { type = "string", values = ["kitchen", "door"] }\n', "")
    ints = ints.replace("init = 0", "init = 1")
    tree = ('(SequenceWithMemory (Precondition if="n == 1" else=FAILURE (Act _skipIf="n == 1"))'
            ' (Script code="n := 0"))')
    assert set(_holds(tree, "G !Act_r", ints).values()) == {Verdict.VIOLATED}
