"""Leaf models by the value a port reads (issue 18, item 4): ``[instances.NAME] when = {...}``
for actions and conditions (``condition = "C"``, ``holds``), and ``outputs = { port = "*" }``
(any value of the entry's domain). ``smtbt.compiler.port_values``; docs/blackboard.md,
"Models by port value". The lockstep with the real BT.CPP of an action's output port is
``tests/reference/test_blackboard_btcpp.py::test_mixed_trees_are_btcpps_both_ways``
(every mixed tree holds output-port writers)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.errors import MissionError
from smtbt.mission_loader import parse_mission
from smtbt.syntax.btcpp_xml import parse_xml

LOCATED = re.compile(r"^smtbt: error: [^:\n]+:\d+:\d+: [^\n]+\n$")

MISSION = '''name = "values"
semantics = "btcpp"
conditions = ["AtKitchen", "AtDoor"]
spec = "G (Cook_s -> AtKitchen)"
[init]
AtKitchen = false
AtDoor = false
[actions.MoveTo]
running_bound = 0
results = ["AtDoor", "!AtKitchen"]
[actions.Cook]
running_bound = 0
[instances.to_kitchen]
action = "MoveTo"
when = { goal = "KITCHEN" }
results = ["AtKitchen", "!AtDoor"]
[blackboard]
target = { type = "enum", values = ["KITCHEN", "DOOR", "GARDEN"] }
'''
# the tree goes to the kitchen through a SubTree's remapping, then cooks
TREE = '''<root BTCPP_format="4" main_tree_to_execute="Main">
<BehaviorTree ID="Main"><Sequence>GUARD<SubTree ID="Go" where="{target}"/><Cook/>
</Sequence></BehaviorTree>
<BehaviorTree ID="Go"><MoveTo goal="{where}"/></BehaviorTree>
</root>
'''
GUARD = '<ScriptCondition code="target == KITCHEN"/>'


def _check(capsys, *args) -> tuple[int, str, str]:
    code = main(["check", *map(str, args)])
    out, err = capsys.readouterr()
    return code, out, err


def _files(tmp_path: Path, mission: str, tree: str) -> tuple[Path, str]:
    (tmp_path / "m.toml").write_text(mission)
    (tmp_path / "t.xml").write_text(tree)
    return tmp_path / "m.toml", f"@{tmp_path / 't.xml'}"


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_a_per_value_model_removes_a_false_alarm(tmp_path, capsys, engine):
    """MoveTo goal="{target}" goes to the kitchen only where target is KITCHEN: the tree
    checks target first, so ``G (Cook_s -> AtKitchen)`` HOLDS. With one model for every
    value (no ``when``) it was a false alarm; without the check it is VIOLATED, and the
    counterexample's target is not KITCHEN."""
    mission, tree = _files(tmp_path, MISSION, TREE.replace("GUARD", GUARD))
    got, out, err = _check(capsys, mission, "--bt", tree, "--engine", engine)
    assert got == 0 and "verdict: HOLDS" in out, out + err
    assert "MoveTo.goal" not in out, out            # the port is modelled, not kept
    old, _ = _files(tmp_path / "..", MISSION.replace('when = { goal = "KITCHEN" }\n', ""),
                    TREE)
    got, out, _ = _check(capsys, old, "--bt", tree, "--engine", engine)
    assert got == 1, out
    mission, tree = _files(tmp_path, MISSION, TREE.replace("GUARD", ""))
    got, out, _ = _check(capsys, mission, "--bt", tree, "--engine", engine)
    assert got == 1 and re.search(r"Cook_s .*\{target=(DOOR|GARDEN)\}", out), out


def _system(mission: str, tree: str):
    return compile_system(parse_mission(mission, "m.toml"), parse_xml(tree))


def test_one_case_per_named_value_plus_other_whatever_the_domain():
    """The compiler tests the variable, one case per value the mission names and one for
    the others: MoveTo's transitions are as many for 3 values as for 300 (an int domain)."""
    tree = TREE.replace("GUARD", "")
    counts = []
    for n in (3, 300):
        text = MISSION.replace('"KITCHEN" }', '2 }').replace(
            'target = { type = "enum", values = ["KITCHEN", "DOOR", "GARDEN"] }',
            f'target = {{ type = "int", min = 0, max = {n - 1} }}')
        s = _system(text, tree)
        moves = [t for t in s.transitions if t.event.startswith("MoveTo")]
        counts.append(len(moves))
        tests = {t.guard.tests for t in moves}
        assert len(tests) == 2, tests           # target == 2 | target != 2
    assert counts[0] == counts[1], counts


def test_a_literal_port_is_decided_when_compiling():
    """goal="KITCHEN" written in the XML reads that value: the table applies, no test."""
    s = _system(MISSION, TREE.replace("GUARD", "").replace('"{where}"', '"KITCHEN"'))
    move = [t for t in s.transitions if t.event == "MoveTo_s"]
    assert len(move) == 1 and ("AtKitchen", True) in move[0].sets, move


CONDITIONS = '''name = "sensors"
semantics = "btcpp"
conditions = ["CheckReading", "ReadingA", "ReadingB"]
spec = "G (Alarm_s -> !ReadingA & !ReadingB)"
[actions.Alarm]
running_bound = 0
[instances.a]
condition = "CheckReading"
ports = { sensor = "a" }
holds = ["ReadingA"]
[instances.b]
condition = "CheckReading"
when = { sensor = "B" }
holds = ["ReadingB"]
[blackboard]
s = { type = "enum", values = ["A", "B"], init = "B" }
'''
SENSORS = '''<root BTCPP_format="4"><BehaviorTree ID="Main"><Fallback>
<CheckReading sensor="a"/><CheckReading sensor="{s}"/><Alarm/></Fallback></BehaviorTree></root>
'''


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_a_condition_answers_per_port_and_per_value(tmp_path, capsys, engine):
    """CheckReading sensor="a" answers ReadingA (by its port's text), sensor="{s}" ReadingB
    while s is B (by the value it reads): the alarm rings only when neither holds. With one
    answer for both (CheckReading's own) the spec was a false alarm; with s = A the second
    answers CheckReading's own value, and the spec fails."""
    mission, tree = _files(tmp_path, CONDITIONS, SENSORS)
    got, out, err = _check(capsys, mission, "--bt", tree, "--engine", engine)
    assert got == 0, out + err
    mission, _ = _files(tmp_path, CONDITIONS.replace('init = "B"', 'init = "A"'), SENSORS)
    got, out, _ = _check(capsys, mission, "--bt", tree, "--engine", engine)
    assert got == 1 and "ReadingB" in out, out
    code = main(["lint", str(mission), "--bt", tree])
    out = capsys.readouterr().out
    assert "constant-condition: condition CheckReading" not in out, out


FREE = '''name = "free"
semantics = "btcpp"
conditions = []
spec = "G (Done_s -> {held == CUP})"
[actions.Pick]
running_bound = 1
outputs = { obj = "*" }
[actions.Done]
running_bound = 0
[blackboard]
held = { type = "enum", values = ["NONE", "CUP", "PLATE"], init = "NONE" }
'''
PICK = '''<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>
<Pick obj="{held}"/><ScriptCondition code="held == CUP"/><Done/></Sequence></BehaviorTree></root>
'''


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_a_free_output_writes_any_value_of_the_domain(tmp_path, capsys, engine):
    """outputs obj = "*": Pick's success writes NONE, CUP or PLATE, the environment's
    choice. Done follows only a CUP (HOLDS); ``G F Done_s`` fails (a run that never picks
    a cup), and so does ``G {held != PLATE}`` (PLATE is written)."""
    mission, tree = _files(tmp_path, FREE, PICK)
    got, out, err = _check(capsys, mission, "--bt", tree, "--engine", engine)
    assert got == 0, out + err
    got, out, _ = _check(capsys, mission, "--bt", tree, "--engine", engine, "--spec",
                         "G F Done_s")
    assert got == 1, out
    got, out, _ = _check(capsys, mission, "--bt", tree, "--engine", engine, "--spec",
                         "G {held != PLATE}")
    assert got == 1 and "held=PLATE" in out, out


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_an_output_is_not_written_when_a_pre_condition_gives_the_status(tmp_path, capsys,
                                                                          engine):
    """``_successIf`` returns SUCCESS instead of the tick (TreeNode::executeTick,
    tree_node.cpp 84-117): Pick's tick, and the setOutput inside it, never run, so held
    stays NONE and Done runs (``G !Done_s`` fails). smtbt used to write the outputs on every
    SUCCESS of the action (found by the mixed lockstep, seed 951)."""
    free = FREE.replace('outputs = { obj = "*" }', 'outputs = { obj = "CUP" }')
    pick = PICK.replace('<Pick obj="{held}"/>', '<Pick obj="{held}" _successIf="true"/>')
    pick = pick.replace('held == CUP', 'held == NONE')
    mission, tree = _files(tmp_path, free, pick)
    got, out, _ = _check(capsys, mission, "--bt", tree, "--engine", engine, "--spec",
                         "G !Done_s")
    assert got == 1 and "Done" in out, out


@pytest.mark.parametrize("edit, what, line", [
    # mission errors: located in the TOML
    (('when = { goal = "KITCHEN" }', 'when = { goal = 1.5 }'), "when.goal must be a string",
     15),
    (('when = { goal = "KITCHEN" }', 'when = { goal = "KITCHEN" }\nrunning_bound = 1'),
     "cannot set running_bound", 16),
    # compile errors: located at the node
    (('when = { goal = "KITCHEN" }', 'when = { goal = "HALL" }'),
     "'HALL' is not a value of the enum variable 'target'", 4),
    (('target = { type = "enum"', 'other = { type = "enum"'),
     "reads 'target', which the mission's [blackboard] does not declare", 4),
])
def test_bad_when_tables_are_one_located_line(tmp_path, capsys, edit, what, line):
    mission, tree = _files(tmp_path, MISSION.replace(*edit), TREE.replace("GUARD", ""))
    got, _, err = _check(capsys, mission, "--bt", tree)
    assert got == 2 and LOCATED.match(err) and what in err and f":{line}:" in err, err


def test_bad_condition_tables_and_free_outputs_are_located(tmp_path, capsys):
    bad = CONDITIONS.replace('holds = ["ReadingA"]', 'holds = ["Nope"]')
    with pytest.raises(MissionError, match="holds: 'Nope' is not a condition") as e:
        parse_mission(bad, "m.toml")
    assert e.value.line == 10
    mission, tree = _files(tmp_path, FREE.replace('held', 'kept'),
                           PICK.replace('<ScriptCondition code="held == CUP"/>', '').replace(
                               'obj="{held}"', 'obj="{other}"'))
    got, _, err = _check(capsys, mission, "--bt", tree)
    assert got == 2 and LOCATED.match(err) and 'outputs.obj = "*"' in err, err


def test_docs_name_every_condition_instance_key():
    from smtbt.mission_loader import CONDITION_INSTANCE_KEYS
    doc = (Path(__file__).parents[2] / "docs" / "missions.md").read_text()
    section = doc[doc.index("## Node instances"):doc.index("## The blackboard")]
    for key in sorted(CONDITION_INSTANCE_KEYS):
        assert f"| `{key}` |" in section, key
