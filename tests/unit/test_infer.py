"""Inferred blackboard variables (issue 18, item 1) and unset entries (item 3): what is
inferred, the located error where it cannot be, the unset read as a reachable stop, and
``check --json``'s list. BT.CPP's own runs are tests/reference/test_unset_btcpp.py."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.mission_loader import parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.verify import Verdict, check

MISSION = '''name = "infer"
conditions = []
spec = "G !Script_error"
root_events = true
[actions.Act]
[blackboard]
battery = { type = "int", min = 0, max = 3, init = 1 }
'''


def _system(tree: str):
    return compile_system(parse_mission(MISSION), parse_tree(tree))


def test_literals_and_comparisons_give_the_domain_plus_unset():
    s = _system('(Sequence (Script code="mode := 2; door := \'open\'") '
                '(ScriptCondition code="mode == 5 || door != \'shut\'") Act)')
    got = {d.name: (d.type, d.values, d.init, d.unset) for d in s.mission.blackboard}
    assert got["mode"] == ("int", (2, 3, 4, 5), 4, True)
    assert got["door"] == ("string", ("open", "shut"), 2, True)
    assert got["battery"][3] is False                      # declared: not inferred
    assert [v.size for v in s.variables if v.name == "mode"] == [5]


def test_doubles_are_their_literals():
    s = _system('(Sequence (Script code="speed := 0.5") (ScriptCondition code="speed == 2") '
                '(Script code="speed := 1.25"))')
    d = s.mission.variable("speed")
    assert (d.type, d.values, d.unset) == ("double", (0.5, 1.25, 2.0), True)
    assert d.index(1.25) == 1 and d.index(1) is None and d.show(d.unset_index) == "unset"


def test_true_and_false_are_ints():
    s = _system('(Sequence (Script code="flag := true") (ScriptCondition code="flag == false"))')
    d = s.mission.variable("flag")
    assert (d.type, d.values) == ("int", (0, 1))


@pytest.mark.parametrize("tree, words, column", [
    ('(Sequence Act (Script code="n := n + 1"))', "assigned with ':=' from an expression", 15),
    ('(Sequence Act (Script code="n += 1"))', "assigned with '+='", 15),
    ('(Sequence Act (ScriptCondition code="ok"))', "read as a value", 15),
    ('(Sequence Act (ScriptCondition code="x == y"))', "never assigned or compared with a lit",
     15),
    ('(Sequence Act (Script code="x := 1; x := 1.5"))', "assigned literals of two kinds", 15),
    ('(Sequence Act (Script code="x := 1; x := \'a\'"))', "two kinds", 15),
    ('(Sequence Act (ScriptCondition code="x == 1 || x == \'a\'"))', "never assigned", 15),
    ('(Sequence (SetBlackboard value="3" output_key="t") (Script code="t := 1"))',
     "SetBlackboard", 52),
])
def test_what_cannot_be_inferred_is_a_located_error_saying_what_to_declare(tree, words, column):
    with pytest.raises(CompileError) as e:
        _system(tree)
    msg = e.value.message
    assert words in msg and "declare it, e.g." in msg and "at offset" in msg, msg
    assert e.value.line == 1 and e.value.column == column


def test_reading_an_unset_entry_throws_a_reachable_stop():
    s = _system('(Fallback (ScriptCondition code="mode == 1") '
                '(Sequence Act (Script code="mode := 1")))')
    m = s.mission
    for engine in ("explicit", "symbolic"):    # (the symbolic engine: no entry, a case)
        r = check(s, parse_spec("G !ScriptCondition_error", m), engine)
        assert r.verdict is Verdict.VIOLATED
        assert [st.event for st in r.counterexample.loop] == ["ScriptCondition_error"]
    # written before read: no throw
    s = _system('(Sequence (Script code="mode := 1") (ScriptCondition code="mode == 1") Act)')
    f = parse_spec("G !ScriptCondition_error", s.mission)
    for engine in ("auto", "symbolic"):
        assert check(s, f, engine).verdict is Verdict.HOLDS


def test_without_a_blackboard_nothing_is_inferred():
    mission = parse_mission(MISSION.split("[blackboard]")[0].replace("G !Script_error",
                                                                     "G !root_f"))
    s = compile_system(mission, parse_tree('(Sequence Act (ScriptCondition code="n + 1"))'))
    assert s.mission.blackboard is None


def test_cli_lists_inferred_domains_and_shows_unset(capsys, tmp_path: Path):
    m, t = tmp_path / "m.toml", tmp_path / "t.bt"
    m.write_text(MISSION)
    t.write_text('(Fallback (ScriptCondition code="mode == 1") '
                 '(Sequence Act (Script code="mode := 1")))')
    code = main(["check", str(m), "--bt", "@" + str(t), "--spec", "G !ScriptCondition_error",
                 "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 1 and out["inferred"] == {"mode": {"type": "int", "values": [1, None]}}
    assert out["counterexample"]["ticks"][0]["blackboard"]["mode"] is None
    code = main(["check", str(m), "--bt", "@" + str(t), "--spec", "G !ScriptCondition_error"])
    assert code == 1 and "mode=unset" in capsys.readouterr().out
    t.write_text('(Sequence Act (Script code="n := n + 1"))')
    code = main(["check", str(m), "--bt", "@" + str(t)])
    err = capsys.readouterr().err
    assert code == 2 and "cannot infer the blackboard variable 'n'" in err
    assert len(err.strip().splitlines()) == 1 and ":1:15:" in err


DOOR_XML = '''<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="door_open := true; room := 'kitchen'"/>
      <OpenDoor/>
      <Fallback>
        <ScriptCondition code="mode == 2"/>
        <Script code="mode := 2"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
'''


def test_init_writes_the_inferred_blackboard_with_comments(tmp_path: Path, capsys):
    from smtbt.init_mission import skeleton_toml
    toml = skeleton_toml(DOOR_XML, "door.xml")
    assert "\n[blackboard]\n" in toml
    assert "# mode: inferred, int 2..2 (2) or unset; to declare it: mode = { type = \"int\"" \
        in toml
    assert "# room: inferred, string ('kitchen') or unset" in toml
    # the mission it writes checks, and finds BT.CPP's throw: mode is read before written
    xml, m = tmp_path / "door.xml", tmp_path / "m.toml"
    xml.write_text(DOOR_XML)
    m.write_text(toml)
    code = main(["check", str(m), "--bt", "@" + str(xml), "--spec", "G !ScriptCondition_error"])
    out = capsys.readouterr().out
    assert code == 1 and "mode=unset" in out and "ScriptCondition_error" in out


def test_init_leaves_scripts_unmodelled_where_a_variable_cannot_be_inferred():
    from smtbt.init_mission import skeleton_toml
    toml = skeleton_toml(DOOR_XML.replace("mode := 2", "mode := mode + 1"), "door.xml")
    assert "\n[blackboard]\n" not in toml
    assert "cannot infer the blackboard variable 'mode'" in toml
