"""Ports and SubTree blackboards (issue 18, item 4): how a name inside a ``<SubTree>`` resolves
(``smtbt.compiler.scopes``, BT.CPP 4.8.2's ``recursivelyCreateSubtree`` and
``Blackboard::getEntry``), a leaf model chosen by its ports (``[instances.NAME] ports``), and
the located errors. The lockstep with the real BT.CPP is
``tests/reference/test_blackboard_btcpp.py::test_mixed_trees_are_btcpps_both_ways``
(every mixed tree holds SubTrees)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.compiler.scopes import Scopes, resolve
from smtbt.errors import CompileError, MissionError
from smtbt.mission_loader import parse_mission
from smtbt.tree import Leaf, Node

LOCATED = re.compile(r"^smtbt: error: [^:\n]+:\d+:\d+: [^\n]+\n$")


def _scope(attrs, parent=None, scopes=None):
    scopes = scopes or Scopes()
    return scopes.enter(parent, Node("SubTree", (Leaf("A"),), (("ID", "Sub"),) + attrs))


def test_names_resolve_as_btcpp_looks_them_up():
    s = _scope((("a", "{b}"), ("c", "text"), ("d", "{=}"), ("e", "{@g}")))
    assert resolve(s, "a") == "b"                 # remapped: the caller's b
    assert resolve(s, "d") == "d"                 # {=}: the caller's own d
    assert resolve(s, "e") == "g"                 # {@g}: the root's g
    assert resolve(s, "c") == "Sub/c"             # a literal: the subtree's own entry
    assert resolve(s, "x") == "Sub/x"             # neither: the subtree's own
    assert resolve(s, "@x") == "x"                # @: the root's
    auto = _scope((("_autoremap", "true"), ("c", "text")))
    assert resolve(auto, "x") == "x"              # autoremapped
    assert resolve(auto, "_x") == "Sub/_x"        # a private key is never autoremapped
    assert resolve(auto, "c") == "Sub/c"          # a literal is the subtree's, autoremap or not


def test_nested_subtrees_resolve_through_each_caller():
    scopes = Scopes()
    outer = _scope((("p", "{v}"),), scopes=scopes)
    inner = _scope((("q", "{p}"), ("_autoremap", "1")), outer, scopes)
    assert resolve(inner, "q") == "v"             # q -> the outer's p -> the root's v
    assert resolve(inner, "y") == "Sub/y"         # autoremapped to the outer, its own there
    assert inner.prefix == "Sub/Sub/"
    again = _scope((), scopes=scopes)             # a second SubTree ID=Sub under the root
    assert resolve(again, "y") == "Sub#2/y"


def _check(capsys, *args) -> tuple[int, str, str]:
    code = main(["check", *map(str, args)])
    out, err = capsys.readouterr()
    return code, out, err


MISSION = '''name = "m"
semantics = "btcpp"
conditions = []
spec = "F Act_s"
[actions.Act]
running_bound = 0
[blackboard]
x = { type = "int", min = 0, max = 3, init = 1 }
'''


def _files(tmp_path: Path, sub_attrs: str, sub: str, mission: str = MISSION):
    (tmp_path / "m.toml").write_text(mission)
    (tmp_path / "t.xml").write_text(
        f'<root BTCPP_format="4" main_tree_to_execute="Main">\n'
        f'<BehaviorTree ID="Main"><Sequence><SubTree ID="Sub"{sub_attrs}/><Act/></Sequence>'
        f'</BehaviorTree>\n<BehaviorTree ID="Sub">\n  {sub}\n</BehaviorTree>\n</root>\n')
    return tmp_path / "m.toml", f"@{tmp_path / 't.xml'}"


@pytest.mark.parametrize("attrs, code, verdict", [
    ("", "x == 1", 1),                     # the subtree's own x: never written, it throws
    (' a="{x}"', "a == 1", 0),             # the caller's x, which is 1
    (' _autoremap="true"', "x == 1", 0),   # autoremapped
    (' c="kitchen"', "c == 'kitchen'", 0),  # a literal: a string entry of its own
    ("", "@x == 1", 0),                    # the root's
])
def test_a_subtree_reads_what_btcpp_reads(tmp_path, capsys, attrs, code, verdict):
    """``F Act_s`` holds iff the ScriptCondition inside the SubTree succeeds (values measured
    with behaviortreepy: 'Variable not found: x' without a remapping)."""
    mission, tree = _files(tmp_path, attrs, f'<ScriptCondition code="{code}"/>')
    got, out, err = _check(capsys, mission, "--bt", tree)
    assert got == verdict, out + err
    if verdict:
        assert "ScriptCondition_error" in out and "Sub/x=unset" in out, out


def test_a_subtree_writes_the_caller_entry_through_the_remapping(tmp_path, capsys):
    mission, tree = _files(tmp_path, ' a="{x}"', '<Script code="a := 3"/>')
    got, out, _ = _check(capsys, mission, "--bt", tree, "--spec", "F {x == 3}")
    assert got == 0, out


@pytest.mark.parametrize("attrs, sub, what", [
    # a remap to a variable the mission does not declare and cannot infer
    (' a="{b}"', '<Script code="a += 1"/>', "'b' ('a' in the subtree: <SubTree ID='Sub'> "
                                            "(line 2) remaps 'a' to 'b')"),
    (' _autoremap="yes"', '<AlwaysSuccess/>', "_autoremap='yes': not a bool"),
    (' a="{x}"', '<SetBlackboard value="1" output_key="a"/>', "inside a <SubTree>"),
])
def test_bad_subtrees_are_one_located_line(tmp_path, capsys, attrs, sub, what):
    mission, tree = _files(tmp_path, attrs, sub)
    got, out, err = _check(capsys, mission, "--bt", tree)
    assert got == 2 and LOCATED.match(err) and what in err, err


PORTS = '''name = "ports"
semantics = "btcpp"
conditions = ["AtKitchen", "AtDoor"]
spec = "G (Cook_s -> AtKitchen)"
[init]
AtKitchen = false
AtDoor = false
[actions.MoveTo]
running_bound = 0
results = ["AtDoor"]
[actions.Cook]
running_bound = 0
[instances.to_kitchen]
action = "MoveTo"
ports = { goal = "{kitchen}" }
results = ["AtKitchen", "!AtDoor"]
'''
TREE = '''<root BTCPP_format="4" main_tree_to_execute="Main">
<BehaviorTree ID="Main"><Sequence><MoveTo goal="{door}"/><SubTree ID="Go" where="WHERE"/><Cook/>
</Sequence></BehaviorTree>
<BehaviorTree ID="Go"><MoveTo goal="{where}"/></BehaviorTree>
</root>
'''


def test_per_port_leaves_remove_a_false_alarm(tmp_path, capsys):
    """Two MoveTo leaves that differ by their goal port: with ``ports`` the one that goes to
    the kitchen (through the SubTree's remapping) gets its own model, and ``G (Cook_s ->
    AtKitchen)`` HOLDS; with one model for both (the table without ``ports``) it was a false
    alarm; a goal that is not the kitchen is VIOLATED."""
    (tmp_path / "m.toml").write_text(PORTS)
    (tmp_path / "old.toml").write_text(PORTS.replace('ports = { goal = "{kitchen}" }\n', ""))
    (tmp_path / "t.xml").write_text(TREE.replace("WHERE", "{kitchen}"))
    (tmp_path / "door.xml").write_text(TREE.replace("WHERE", "{door}"))
    got, out, err = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 't.xml'}")
    assert got == 0 and "verdict: HOLDS" in out, out + err
    assert "MoveTo.goal={door}" in out and "SubTree.where" not in out, out
    got, out, _ = _check(capsys, tmp_path / "old.toml", "--bt", f"@{tmp_path / 't.xml'}")
    assert got == 1, out
    got, out, _ = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 'door.xml'}")
    assert got == 1, out


@pytest.mark.parametrize("ports, what", [
    ("{ goal = 3 }", "ports.goal must be a string"),
    ("{ _goal = \"x\" }", "not a port name"),
    ("\"kitchen\"", "'ports' must be a table"),
])
def test_bad_port_values_are_located(tmp_path, capsys, ports, what):
    text = PORTS.replace('{ goal = "{kitchen}" }', ports)
    with pytest.raises(MissionError, match=re.escape(what)) as e:
        parse_mission(text, "m.toml")
    assert e.value.line == text.splitlines().index(f"ports = {ports}") + 1
    (tmp_path / "m.toml").write_text(text)
    (tmp_path / "t.xml").write_text(TREE.replace("WHERE", "{kitchen}"))
    got, _, err = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 't.xml'}")
    assert got == 2 and LOCATED.match(err) and what in err, err


def test_pytrees_export_refuses_port_models(tmp_path, capsys):
    (tmp_path / "m.toml").write_text(PORTS)
    (tmp_path / "t.xml").write_text(TREE.replace("WHERE", "{kitchen}"))
    code = main(["export", str(tmp_path / "m.toml"), "--bt", f"@{tmp_path / 't.xml'}",
                 "--format", "pytrees"])
    assert code == 2 and "by its ports" in capsys.readouterr().err


def test_compile_error_names_the_subtree_own_entry():
    """A name the subtree neither remaps nor autoremaps, used where it cannot be inferred
    (arithmetic), is the subtree's own entry: the error says how to remap it."""
    from smtbt.compiler import compile_system
    mission = parse_mission(MISSION, "m.toml")
    tree = Node("Sequence", (Node("SubTree", (Leaf("Script", (("code", "x += 1"),)),),
                                  (("ID", "Sub"),)), Leaf("Act")))
    with pytest.raises(CompileError, match=r"'Sub/x'.*remap it .*x=\"\{x\}\""):
        compile_system(mission, tree)


def test_docs_name_every_instance_key():
    """docs/missions.md's actions and instances tables list the loader's keys (outputs,
    ports), as the blackboard's docs test does for the top-level keys."""
    from smtbt.mission_loader import ACTION_KEYS, INSTANCE_KEYS
    doc = (Path(__file__).parents[2] / "docs" / "missions.md").read_text()
    section = doc[doc.index("## Node instances"):doc.index("## The blackboard")]
    for key in sorted(INSTANCE_KEYS):
        assert f"| `{key}` |" in section, key
    actions = doc[doc.index("## Actions"):doc.index("## Node instances")]
    for key in sorted(ACTION_KEYS):
        assert f"| `{key}` |" in actions, key


def test_lint_finds_data_written_never_read_and_read_before_write(tmp_path, capsys):
    """``written-never-read``: 'done' at the root and the subtree's own 'y' are written and
    never read; ``read-before-write``: the subtree's own 'x' (no remapping) is read unset in a
    reachable run. With the remapping x="{x}" the subtree reads the caller's x: no finding."""
    mission, tree = _files(tmp_path, "", '<Sequence><ScriptCondition code="x == 1"/>'
                                         '<Script code="y := 2"/></Sequence>')
    text = (tmp_path / "t.xml").read_text().replace(
        "<Sequence><SubTree", '<Sequence><Act/><Script code="done := 1"/><SubTree')
    (tmp_path / "t.xml").write_text(text)
    code = main(["lint", str(mission), "--bt", tree])
    out = capsys.readouterr().out
    found = {(m.group(1), m.group(2)) for m in re.finditer(
        r": ([a-z-]+): blackboard entry '([^']+)'", out)}
    assert code == 1 and found == {("written-never-read", "done"),
                                   ("written-never-read", "Sub/y"),
                                   ("read-before-write", "Sub/x")}, out
    (tmp_path / "t.xml").write_text(text.replace('<SubTree ID="Sub"', '<SubTree ID="Sub" x="{x}"'))
    main(["lint", str(mission), "--bt", tree])
    out = capsys.readouterr().out
    assert "read-before-write" not in out and "'Sub/y'" in out, out


OUTPUTS = '''name = "out"
semantics = "btcpp"
conditions = []
spec = "G F Done_s"
[actions.Pick]
running_bound = 1
outputs = { obj = "'cup'", n = "1" }
[actions.Done]
running_bound = 0
[blackboard]
held = { type = "string", values = ["none", "cup"], init = "none" }
count = { type = "int", min = 0, max = 3, init = 0 }
'''
OUT_TREE = '''<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>
<Pick obj="{held}" n="{count}"/><ScriptCondition code="held == 'cup' &amp;&amp; count CMP"/>
<Done/></Sequence></BehaviorTree></root>
'''


@pytest.mark.parametrize("cmp, verdict", [("== 1", 0), ("== 0", 1)])
def test_an_action_output_port_writes_what_the_mission_says(tmp_path, capsys, cmp, verdict):
    """Pick writes 'cup' into {held} and 1 into {count} when it succeeds, before the
    ScriptCondition after it reads them (so Done is reached iff the condition wants 1)."""
    (tmp_path / "m.toml").write_text(OUTPUTS)
    (tmp_path / "t.xml").write_text(OUT_TREE.replace("CMP", cmp))
    got, out, err = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 't.xml'}")
    assert got == verdict, out + err
    assert "Pick.obj" not in out, out          # the ports are modelled, not kept


def test_an_output_expression_reads_the_blackboard(tmp_path, capsys):
    """outputs n = "count + 1": each success of Pick counts; at 3 the next one leaves the
    declared domain, a stop (shown with the values)."""
    (tmp_path / "m.toml").write_text(OUTPUTS.replace('n = "1"', 'n = "count + 1"'))
    (tmp_path / "t.xml").write_text(OUT_TREE.replace("CMP", ">= 1"))
    got, out, _ = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 't.xml'}",
                         "--spec", "G {count < 3}", "--engine", "explicit")
    assert got == 1 and "count=3" in out, out


@pytest.mark.parametrize("outputs, what", [
    ("{ obj = 5 }", "outputs.obj must be a string"),
    ("{ obj = \"1 +\" }", "outputs.obj:"),
])
def test_bad_outputs_are_located(tmp_path, capsys, outputs, what):
    text = OUTPUTS.replace('{ obj = "\'cup\'", n = "1" }', outputs)
    (tmp_path / "m.toml").write_text(text)
    (tmp_path / "t.xml").write_text(OUT_TREE.replace("CMP", "== 1"))
    got, _, err = _check(capsys, tmp_path / "m.toml", "--bt", f"@{tmp_path / 't.xml'}")
    assert got == 2 and LOCATED.match(err) and what in err and ":7:" in err, err
