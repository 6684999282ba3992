"""WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate, the Loop* decorators and ManualSelector
(BT.CPP 4.8.2; docs/blackboard.md, "Entry updates, loops and ManualSelector"): verdicts on
both engines, the CLI check a new node decides, and the located refusals (exit 2)."""

from __future__ import annotations

import pytest

from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.mission_loader import parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.verify import Verdict, check

MISSION = '''name = "robot"
conditions = []
spec = "G !Alarm_s"
[actions.Alarm]
[actions.Go]
[actions.Act]
running_bound = 1
'''
BOARD = '''[blackboard]
n = { type = "int", min = 0, max = 3, init = 0 }
b = "bool"
s = { type = "string", values = ["a", "b"], init = "a" }
'''


def _verdicts(tree: str, spec: str, board: str = BOARD,
              engines: tuple[str, ...] = ("explicit", "symbolic")) -> set:
    mission = parse_mission(MISSION + board, "m.toml")
    system = compile_system(mission, parse_tree(tree))
    return {check(system, parse_spec(spec, mission), e).verdict for e in engines}


@pytest.mark.parametrize("tree,spec,verdict", [
    # a declared entry is "updated" at the first look only (sequence_id_ starts at 0)
    ('(Sequence (WasEntryUpdated entry="n") Alarm)', "F Alarm_s", Verdict.HOLDS),
    ('(Sequence (WasEntryUpdated entry="{n}") Alarm)', "F G !Alarm_s", Verdict.HOLDS),
    # a write of the same value still bumps the sequence id
    ('(Sequence (Script code="n := n") (WasEntryUpdated entry="n") Alarm)', "G F Alarm_s",
     Verdict.HOLDS),
    # a write of another entry does not
    ('(Sequence (Script code="b := true") (WasEntryUpdated entry="n") Alarm)', "F G !Alarm_s",
     Verdict.HOLDS),
    # one bit per node: a second node's look does not clear the first's
    ('(Sequence (Script code="n := 1") (WasEntryUpdated entry="n") (WasEntryUpdated entry="n") '
     'Alarm)', "G F Alarm_s", Verdict.HOLDS),
    ('(Sequence (SkipUnlessUpdated entry="n" Alarm) Go)', "F G !Alarm_s", Verdict.HOLDS),
    # WaitValueUpdate: RUNNING while not updated, so the Sequence never reaches Go again
    ('(Sequence (WaitValueUpdate entry="n" Act) Go)', "F G !Go_s", Verdict.HOLDS),
    # a loop pops one element per tick; 1;2;3 never reaches the failing 0
    ('(Sequence (LoopInt queue="1;2;3" value="{n}" (ScriptCondition code="n > 0")) Alarm)',
     "F Alarm_s", Verdict.HOLDS),
    ('(Sequence (LoopInt queue="1;0" value="{n}" (ScriptCondition code="n > 0")) Alarm)',
     "G !Alarm_s", Verdict.HOLDS),
    ('(Sequence (LoopInt queue="1;2;5" value="{n}" Act) Alarm)', "G !Loop_error",
     Verdict.VIOLATED),
    ('(Sequence (LoopBool queue="" if_empty="FAILURE" Act) Alarm)', "G !Alarm_s",
     Verdict.HOLDS),
])
def test_verdicts_on_both_engines(tree, spec, verdict):
    assert _verdicts(tree, spec) == {verdict}


def test_loop_string_writes_a_string_variable():
    """(the symbolic engine refuses string variables by name: auto decides explicitly)"""
    both = ("explicit", "auto")
    fails = ('(Sequence (LoopString queue="b;a" value="{s}" '
             '(ScriptCondition code="s == \'b\'")) Alarm)')
    assert _verdicts(fails, "G !Alarm_s", BOARD, both) == {Verdict.HOLDS}
    assert _verdicts(fails.replace("b;a", "b;b"), "F Alarm_s", BOARD, both) == {Verdict.HOLDS}
    assert _verdicts(fails.replace("b;a", "b;zz"), "G !Loop_error", BOARD, both) == \
        {Verdict.VIOLATED}


def test_a_number_a_loop_writes_into_a_string_variable_leaves_the_domain():
    """LoopDouble (or LoopInt) into a string variable, an untyped entry: BT.CPP stores the
    number (measured), outside the declared strings, so the run stops at the pop; an empty
    queue pops nothing and never stops."""
    both = ("explicit", "auto")
    tree = '(Sequence (LoopDouble queue="1;2.5" value="{s}" Act) Alarm)'
    assert _verdicts(tree, "G !Loop_error", BOARD, both) == {Verdict.VIOLATED}
    assert _verdicts(tree.replace("1;2.5", ""), "G !Loop_error && F Alarm_s", BOARD,
                     both) == {Verdict.HOLDS}
    assert _verdicts(tree.replace("LoopDouble", "LoopInt").replace("2.5", "2"),
                     "G !Loop_error", BOARD, both) == {Verdict.VIOLATED}


def test_manual_selector_is_the_operators_choice():
    assert _verdicts('(Sequence (ManualSelector Act Go) Alarm)', "G !Alarm_s", "") == \
        {Verdict.VIOLATED}
    assert _verdicts('(ManualSelector Act Go)', "G !Alarm_s", "") == {Verdict.HOLDS}


def _run(capsys, tmp_path, mission: str, tree: str, *more):
    m, t = tmp_path / "m.toml", tmp_path / "t.bt"
    m.write_text(mission)
    t.write_text(tree)
    code = main(["check", str(m), "--bt", "@" + str(t), *more])
    out, err = capsys.readouterr()
    return code, out, err, str(t)


def test_cli_check_decided_by_skip_unless_updated(capsys, tmp_path):
    """The Alarm runs only when n was written since the SkipUnlessUpdated last looked, and
    nothing writes it after the first tick: F G !Alarm_s holds with the [blackboard], and is
    a false alarm without it (the look is then the environment's choice)."""
    tree = '(Sequence (SkipUnlessUpdated entry="n" Alarm) Go)'
    code, out, _, _ = _run(capsys, tmp_path, MISSION + BOARD, tree, "--spec", "F G !Alarm_s",
                           "--engine", "explicit")
    assert code == 0 and "HOLDS" in out, out
    code, out, _, _ = _run(capsys, tmp_path, MISSION, tree, "--spec", "F G !Alarm_s",
                           "--engine", "explicit")
    assert code == 1 and "VIOLATED" in out, out


@pytest.mark.parametrize("tree,message", [
    ('(WasEntryUpdated)', "needs the attribute 'entry'"),
    ('(WasEntryUpdated entry="")', "Missing port 'entry'"),
    ('(WasEntryUpdated entry="{m}")', "'m' is not a variable"),
    ('(LoopInt queue="1;x;3" value="{n}" Act)', "element 2 'x'"),
    ('(LoopInt queue="1;;3" Act)', "element 2 ''"),
    ('(LoopInt queue="{q}" value="{n}" Act)', "declare it a queue of int"),
    ('(LoopInt queue="1" value="{b}" Act)', "a bool variable"),
    ('(LoopDouble queue="1;2.5" value="{n}" Act)', "BT.CPP refuses to create the tree"),
    ('(LoopDouble queue="1" value="{b}" Act)', "initially created with type [bool]"),
    ('(LoopDouble queue="1" value="{d}" Act)', "no declared type holds a double"),
    ('(ManualSelector)', "must have 1 or more children"),
    ('(LoopInt queue="1" if_empty="RUNNING" Act)', "if_empty='RUNNING'"),
    ('(ManualSelector repeat_last_selection="true" Act Go)', "undefined behaviour"),
    ('(Sequence (SetBlackboard value="a" output_key="s") (LoopString queue="b" value="{s}" Act))',
     "a SetBlackboard also writes 's'"),
])
def test_bad_input_is_one_located_line_and_exit_2(capsys, tmp_path, tree, message):
    code, _, err, path = _run(capsys, tmp_path, MISSION + BOARD, tree)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and message in lines[0], err
    assert f"{path}:1:" in lines[0], lines[0]


QUEUE = '''q = { type = "queue", of = "int", min = 0, max = 3, max_length = 2 }
p = { type = "queue", of = "bool", max_length = 1, init = [true] }
'''


def test_a_queue_from_the_blackboard_is_consumed_in_place():
    """A {q} queue is popped in the entry itself: after a failure the next tick goes on
    with what is left (no copy, unlike a literal queue), so the Alarm always comes."""
    tree = ('(Sequence (LoopInt queue="{q}" value="{n}" (ScriptCondition code="n > 0")) '
            'Alarm)')
    # (the symbolic engine encodes the queue as a bounded sequence: the same verdicts)
    both = ("explicit", "auto", "symbolic")
    assert _verdicts(tree, "F Alarm_s", BOARD + QUEUE, both) == {Verdict.HOLDS}
    literal = tree.replace('"{q}"', '"0"')
    assert _verdicts(literal, "F Alarm_s", BOARD + QUEUE, both) == {Verdict.VIOLATED}
    # a script assigns it a string: the SharedQueue converter
    filled = ('(Sequence (Script code="q := \'1;2\'") (LoopInt queue="{q}" value="{n}" '
              '(ScriptCondition code="n > 0")) Alarm)')
    assert _verdicts(filled, "G F Alarm_s", BOARD + QUEUE, both) == {Verdict.HOLDS}


@pytest.mark.parametrize("board,message", [
    ('q = { type = "queue", of = "int", max_length = 2 }', "needs 'min' and 'max'"),
    ('q = { type = "queue", of = "string", max_length = 2 }', "needs 'of'"),
    ('q = { type = "queue", of = "bool" }', "needs 'max_length'"),
    ('q = { type = "queue", of = "int", min = 0, max = 9, max_length = 6 }', "more than"),
    ('q = { type = "queue", of = "int", min = 0, max = 3, max_length = 1, init = [1, 2] }',
     "'init' must be one of"),
])
def test_bad_queue_declarations_are_located(capsys, tmp_path, board, message):
    code, _, err, _ = _run(capsys, tmp_path, MISSION + "[blackboard]\n" + board + "\n",
                           '(Sequence Act)')
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and message in lines[0], err
    assert "m.toml:" in lines[0]


@pytest.mark.parametrize("tree,message", [
    ('(LoopInt queue="{p}" value="{n}" Act)', "a queue of bool variable"),
    ('(LoopInt queue="{n}" Act)', "a int variable"),
    ('(Sequence (ScriptCondition code="q == 1") Act)', "uses the queue variable 'q'"),
    ('(Sequence (Script code="q := n") Act)', "uses the queue variable 'q'"),
    ('(SetBlackboard value="1;2" output_key="q")', "SetBlackboard of a queue"),
])
def test_queue_misuse_is_one_located_line(capsys, tmp_path, tree, message):
    code, _, err, path = _run(capsys, tmp_path, MISSION + BOARD + QUEUE, tree)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and message in lines[0], err
    assert f"{path}:1:" in lines[0], lines[0]


def test_an_inferred_entry_is_not_updated_until_a_script_creates_it():
    """Measured in BT.CPP: with no entry WasEntryUpdated fails and takes no id; the first
    ':=' creates and writes it, so the next look succeeds."""
    both = ("explicit", "auto")
    before = '(Sequence (WasEntryUpdated entry="m") (Script code="m := 1") Alarm)'
    assert _verdicts(before, "G !Alarm_s", "[blackboard]\n", both) == {Verdict.HOLDS}
    after = '(Sequence (Script code="m := 1") (WasEntryUpdated entry="m") Alarm)'
    assert _verdicts(after, "G F Alarm_s", "[blackboard]\n", both) == {Verdict.HOLDS}


def test_a_data_atom_over_a_queue_is_located(capsys, tmp_path):
    code, _, err, _ = _run(capsys, tmp_path, MISSION + BOARD + QUEUE, '(Sequence Act)',
                           "--spec", "G {q == 1}")
    assert code == 2 and err.count("\n") == 1 and "--spec:1:" in err and "queue" in err, err


@pytest.mark.parametrize("tree,spec,verdict", [
    # the entry reached through the SubTree's remapping: the root's n, written by the root
    ('(Sequence (Script code="n := n") (SubTree ID=Inner p={n} (Sequence (WasEntryUpdated '
     'entry="p") Alarm)))', "G F Alarm_s", Verdict.HOLDS),
    ('(Sequence (Script code="b := true") (SubTree ID=Inner p={n} (Sequence (WasEntryUpdated '
     'entry="{p}") Alarm)))', "F G !Alarm_s", Verdict.HOLDS),
    # _autoremap and @: the root's n; a write inside the subtree bumps the root's entry
    ('(Sequence (SubTree ID=Inner _autoremap=true (Script code="n := 1")) (WasEntryUpdated '
     'entry="n") Alarm)', "G F Alarm_s", Verdict.HOLDS),
    ('(SubTree ID=Inner (Sequence (Script code="@n := 2") (SkipUnlessUpdated entry="@n" '
     'Alarm) Go))', "G F Alarm_s", Verdict.HOLDS),
    # a Loop's value and queue through the remapping: the root's n takes 1, then 2
    ('(Sequence (SubTree ID=Inner v={n} (LoopInt queue="1;2" value="{v}" Act)) '
     '(ScriptCondition code="n == 2") Alarm)', "F Alarm_s", Verdict.HOLDS),
    ('(Sequence (SubTree ID=Inner v={n} (LoopInt queue="1;2" value="{v}" '
     '(ScriptCondition code="n == 1"))) Alarm)', "G !Alarm_s", Verdict.HOLDS),
    ('(Sequence (SubTree ID=Inner v={n} (LoopInt queue="1;5" value="{v}" Act)) Alarm)',
     "G !Loop_error", Verdict.VIOLATED),
])
def test_inside_a_subtree_entries_are_resolved_through_its_blackboard(tree, spec, verdict):
    assert _verdicts(tree, spec) == {verdict}


@pytest.mark.parametrize("node", ['<WasEntryUpdated entry="n"/>',
                                  '<LoopInt queue="1;2" value="{n}"><Act/></LoopInt>'])
def test_a_subtrees_own_entry_is_not_read_as_the_roots(capsys, tmp_path, node):
    """Inside a SubTree that does not remap ``n``, ``n`` is the subtree's own entry
    (``Inner/n``), never the root's: nothing declares it, a located refusal that names it."""
    xml = ('<root BTCPP_format="4" main_tree_to_execute="Main">\n'
           '<BehaviorTree ID="Main"><SubTree ID="Inner" m="{n}"/></BehaviorTree>\n'
           f'<BehaviorTree ID="Inner"><Sequence>{node}<Go/></Sequence></BehaviorTree>\n'
           '</root>\n')
    m, t = tmp_path / "m.toml", tmp_path / "t.xml"
    m.write_text(MISSION + BOARD)
    t.write_text(xml)
    code = main(["check", str(m), "--bt", "@" + str(t)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "'Inner/n'" in err[0], err
    assert f"{t}:3:" in err[0], err
