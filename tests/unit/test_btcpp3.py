"""BT.CPP 3.8 (ROS 2 Humble): version-3 XML read as 3.8.7 reads it (issue 19, item 3).

What the reader and the library do under ``--btcpp-version 3.8.x``, each rule from 3.8.7's
sources (``src/bt_factory.cpp``, ``src/xml_parsing.cpp``, the node files; docs/semantics.md,
"BT.CPP 3.8 (version-3 XML)"): 3.8's names are library nodes only there, 4.x's are refused
there with the releases that have them, each version's port spelling is refused under the
other, a SubTree's blackboard follows 3.8's rules, and the export writes what 3.8 reads. That
3.8's builds run the trees as the system does is tests/reference/test_btcpp_versions.py's.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from btcpp_gen import MISSION
from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.compiler.scopes import Scopes, resolve
from smtbt.errors import CompileError, SmtbtError
from smtbt.export.btcpp_xml import to_xml
from smtbt.nodes import LIBRARY, use_release
from smtbt.semantics import node_facts
from smtbt.syntax.bt import parse_tree
from smtbt.syntax.btcpp_xml import parse_xml

V3 = MISSION.with_btcpp_version("3.8.7")


@pytest.fixture(autouse=True)
def _library_at_4_8_2():
    yield
    use_release(None)


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def doc(body: str, *trees: str) -> str:
    """A version-3 document (no BTCPP_format) whose main tree is ``body``."""
    rest = "".join(f'<BehaviorTree ID="{t.split(":", 1)[0]}">{t.split(":", 1)[1]}</BehaviorTree>'
                   for t in trees)
    return f'<root main_tree_to_execute="M"><BehaviorTree ID="M">{body}</BehaviorTree>{rest}</root>'


def test_the_facts_of_3_8():
    """3.8.5's reactive nodes halt the children after the RUNNING one, 3.8.6's those before
    (51f92c49), 3.8.7's every other (db25cfbd); SequenceStar's halt keeps the index only in
    3.8.0-3.8.1 (ac72e9aa reverts #329 in 3.8.2); Retry loops inside the tick."""
    f = {v: node_facts(v) for v in ("3.8.0", "3.8.5", "3.8.6", "3.8.7")}
    assert [x.reactive_fallback_halts for x in f.values()] == ["after", "after", "before",
                                                               "other"]
    assert [x.sequence_with_memory_halt_keeps_index for x in f.values()] == [True, False,
                                                                            False, False]
    assert {(x.xml_format, x.retry_yields, x.error_events) for x in f.values()} == {
        (3, False, ())}
    assert (node_facts("4.3.5").xml_format, node_facts("4.3.5").retry_yields) == (4, True)


def test_an_unbuilt_3_x_release_takes_the_nearest_built_one():
    assert [V3.with_btcpp_version(v).rules.rules_release
            for v in ("3.8.0", "3.8.4", "3.8.5", "3.8.6", "3.8.8")] == [
        "3.8.5", "3.8.5", "3.8.5", "3.8.6", "3.8.7"]
    assert V3.with_btcpp_version("4.5.0").rules.rules_release == "4.8.2"


def test_the_library_has_3_8s_names_only_under_3_8():
    compile_system(V3, parse_tree("(SequenceStar A E)"))
    assert {"SequenceStar", "SubTreePlus", "BlackboardCheckInt"} <= set(LIBRARY)
    assert LIBRARY["Parallel"].ports[0].name == "success_threshold"
    use_release(None)
    assert not {"SequenceStar", "SubTreePlus", "BlackboardCheckInt"} & set(LIBRARY)
    assert LIBRARY["Parallel"].ports[0].name == "success_count"


@pytest.mark.parametrize("tree,says", [
    ("(SequenceWithMemory A E)", "SequenceWithMemory is registered from BT.CPP 4.0.1 on; in 3.8 "
                                 "it is SequenceStar; 3.8.7 does not have it"),
    ("(RunOnce A)", "RunOnce is registered from BT.CPP 4.2.0 on; 3.8.7 does not have it"),
    ("(Sequence A (ScriptCondition code=true))", "ScriptCondition is registered from BT.CPP "
                                                 "4.3.1 on"),
    ("(Parallel success_count=1 A E)", "Parallel: success_count is BT.CPP 4's port; in 3.8 it "
                                       "is success_threshold"),
    ("(WhileDoElse C1 A)", "WhileDoElse must have 3 children, not 2, before BT.CPP 4.3.5"),
    ("(Sequence _skipIf=C1 A E)", "BT.CPP 3.8 has no scripting"),
    ("(Sequence _collapsed=true A E)", "Sequence: attribute '_collapsed': 3.8.7 refuses it"),
    ("(Repeat num_cycles=-1 AlwaysSuccess)", "the tick never ends"),
])
def test_what_3_8_refuses(tree: str, says: str):
    with pytest.raises(SmtbtError) as err:
        compile_system(V3, parse_tree(tree))
    assert says in str(err.value) and "\n" not in str(err.value), str(err.value)


def test_3_8s_nodes_compile_and_4_x_refuses_them():
    for tree in ("(SequenceStar A E)", "(Parallel success_threshold=1 failure_threshold=2 A E)",
                 "(BlackboardCheckInt value_A=1 value_B=+1 return_on_mismatch=SUCCESS A)",
                 "(RetryUntilSuccessful num_attempts=2 A)"):
        compile_system(V3, parse_tree(tree))
    with pytest.raises(CompileError, match="success_threshold is BT.CPP 3.8's port; in 4.x it "
                                           "is success_count"):
        compile_system(MISSION, parse_tree("(Parallel success_threshold=1 A E)"))


def test_blackboard_check_compares_as_3_8_converts():
    """A match ticks the child, a mismatch returns return_on_mismatch: with literals the
    system has only one of the two (std::stoi reads "+1" and "1 " as 1; a text it cannot
    convert fails getInput, a mismatch)."""
    def first(attrs: str) -> set[str]:
        s = compile_system(V3, parse_tree(f"(BlackboardCheckInt {attrs} A)"))
        return {t.event for t in s.transitions}
    assert "A_s" in first("value_A=1 value_B=+1")
    assert "A_s" not in first("value_A=1 value_B=2") and "A_s" not in first(
        "value_A=x value_B=x")
    s = compile_system(V3, parse_tree("(BlackboardCheckString value_A=x value_B=x A)"))
    assert "A_s" in {t.event for t in s.transitions}


def test_a_3_8_subtree_is_isolated_and_remaps_without_braces():
    """3.8.7 xml_parsing.cpp 677-709: a <SubTree> gets a new blackboard whose remapping names
    the caller's entry by the value as written; __shared_blackboard="true" shares the caller's.
    A SubTreePlus remaps {key}, sets a literal, reads __autoremap (711-745)."""
    scopes = Scopes("t.xml")
    sub = parse_tree('(SubTree ID=S goal=target A)')
    use_release(node_facts("3.8.7"))
    inner = scopes.enter(None, sub)
    assert resolve(inner, "goal") == "target" and resolve(inner, "other") == "S/other"
    shared = parse_tree('(SubTree ID=S __shared_blackboard=true A)')
    assert scopes.enter(None, shared) is None
    plus = scopes.enter(None, parse_tree('(SubTreePlus ID=S a={b} c=lit __autoremap=1 A)'))
    assert (resolve(plus, "a"), resolve(plus, "c"), resolve(plus, "z")) == ("b", "S#2/c", "z")
    with pytest.raises(CompileError, match="braces included; write goal=\"target\""):
        scopes.enter(None, parse_tree('(SubTree ID=S goal={target} A)'))
    with pytest.raises(CompileError, match="_autoremap is BT.CPP 4's attribute"):
        scopes.enter(None, parse_tree('(SubTree ID=S _autoremap=true A)'))
    use_release(None)
    with pytest.raises(CompileError, match="__shared_blackboard is BT.CPP 3.8's attribute"):
        Scopes().enter(None, parse_tree('(SubTree ID=S __shared_blackboard=true A)'))


def test_a_v3_file_reads_and_exports_as_v3():
    xml = doc('<SequenceStar><A/><SubTreePlus ID="S" x="{y}"/><SubTree ID="S" x="y"/>'
              '</SequenceStar>', 'S:<Parallel success_threshold="1"><E/><C1/></Parallel>')
    out = to_xml(compile_system(V3, parse_xml(xml, "t.xml", V3)))
    assert "<root main_tree_to_execute=" in out and "BTCPP_format" not in out
    assert '<SubTreePlus ID="S" x="{y}"/>' in out and '<SubTree ID="S" x="y"/>' in out
    again = parse_xml(out, "out.xml", V3)           # what we write, we read back the same
    assert again == parse_xml(xml, "t.xml", V3)
    assert 'BTCPP_format="4"' in to_xml(compile_system(MISSION, parse_tree("(Sequence A E)")))


# -- bad input: one located line, exit 2 ---------------------------------------------------

@pytest.mark.parametrize("version,body,says", [
    ("4.8.2", "<SequenceStar><Pickup/><Place/></SequenceStar>",
     "SequenceStar is BT.CPP 3's name; in 4.x it is SequenceWithMemory (their halts differ: "
     "docs/semantics.md, 'BT.CPP versions'); check with --btcpp-version 3.8.7"),
    ("3.8.7", "<SequenceWithMemory><Pickup/><Place/></SequenceWithMemory>",
     "SequenceWithMemory is registered from BT.CPP 4.0.1 on; in 3.8 it is SequenceStar; 3.8.7 "
     "does not have it (check with --btcpp-version 4.0.1 or later)"),
    ("4.8.2", '<Parallel success_threshold="1"><Pickup/><Place/></Parallel>',
     "Parallel: success_threshold is BT.CPP 3.8's port; in 4.x it is success_count (check with "
     "--btcpp-version 3.8.7)"),
    ("3.8.7", '<Parallel success_count="1"><Pickup/><Place/></Parallel>',
     "Parallel: success_count is BT.CPP 4's port; in 3.8 it is success_threshold (check with "
     "--btcpp-version 4.0.1 or later)"),
])
def test_the_other_versions_names_and_ports(capsys, tmp_path, version, body, says):
    path = tmp_path / "t.xml"
    path.write_text(f'<root main_tree_to_execute="M">\n<BehaviorTree ID="M">\n  {body}\n'
                    f'</BehaviorTree></root>\n')
    code, out, err = run(capsys, "check", "pickup", "--semantics", "btcpp", "--bt", f"@{path}",
                         "--btcpp-version", version, "--spec", "F Place_s")
    lines = err.strip().splitlines()
    assert code == 2 and out == "" and len(lines) == 1, err
    assert lines[0] == f"smtbt: error: {path}:3:3: {says}", lines[0]


def test_goal_updated_by_3_8_release_via_the_cli(capsys):
    """nav2 #6082 on the 3.x branch: 3.8.5's ReactiveFallback halts only the children after
    the RUNNING RoundRobin, so GoalUpdated keeps its FAILURE and sees the next goal; 51f92c49
    (3.8.6) halts the ones before it, db25cfbd (3.8.7) every other one: GoalUpdated is IDLE
    at every tick and never succeeds."""
    tree, spec = "(ReactiveFallback GoalUpdated (RoundRobin Spin Wait))", "G !GoalUpdated_s"
    for version, verdict, code in (("3.8.5", "VIOLATED", 1), ("3.8.6", "HOLDS", 0),
                                   ("3.8.7", "HOLDS", 0)):
        got, out, err = run(capsys, "check", "nav2", "--btcpp-version", version, "--bt", tree,
                            "--spec", spec)
        assert got == code and f"verdict: {verdict}" in out and err == "", (version, out, err)
        if verdict == "VIOLATED":
            assert "GoalUpdated_s Spin_h" in out


def test_set_blackboard_with_a_blackboard_is_not_read_under_3_8():
    """3.8's SetBlackboard is not 4.x's (set_blackboard_node.h: 3.8.6 ``setOutput`` through
    the output_key port, 3.8.7 ``blackboard->set`` of the key the port's value names), nor the
    one step smtbt models with a [blackboard]: refused there."""
    from smtbt.mission_loader import parse_mission
    from btcpp_gen import MISSION_TEXT
    board = '\n[blackboard]\nx = { type = "int", min = 0, max = 2, init = 0 }\n'
    m = parse_mission(MISSION_TEXT + board, "m.toml")
    tree = parse_tree('(Sequence (SetBlackboard value=1 output_key=x) A)')
    compile_system(m, tree)
    with pytest.raises(CompileError, match="not modelled under BT.CPP 3.8"):
        compile_system(m.with_btcpp_version("3.8.7"), tree)


HUMBLE = sorted((Path(__file__).parents[1] / "corpus" / "nav2_humble").glob("*.xml"))


@pytest.mark.slow
def test_humbles_twelve_trees_read_and_check_under_3_8_7(capsys):
    """ROS 2 Humble's own nav2 trees (tests/corpus/nav2_humble, unchanged): each reads under
    3.8.7 and a goal update never pre-empts a recovery there (docs/nav2.md's table); under
    4.8.2 the one with SequenceStar is refused at its line, naming the 3.x release."""
    assert len(HUMBLE) == 12
    for path in HUMBLE:
        got, out, err = run(capsys, "check", "nav2", "--btcpp-version", "3.8.7", "--bt",
                            f"@{path}", "--spec", "G !GoalUpdated_s", "--engine", "explicit")
        assert got == 0 and "verdict: HOLDS" in out, (path.name, out, err)
    patience = next(p for p in HUMBLE if "goal_patience" in p.name)
    got, out, err = run(capsys, "check", "nav2", "--bt", f"@{patience}", "--spec",
                        "G !GoalUpdated_s")
    assert got == 2 and f"{patience}:21:" in err and "SequenceStar is BT.CPP 3's name" in err \
        and "--btcpp-version 3.8.7" in err, err


def test_init_and_the_inferred_mission_read_by_the_release(capsys, tmp_path):
    """``smtbt init --btcpp-version 3.8.7`` reads Humble's SequenceStar tree as 3.8.7 reads it
    (SequenceStar is a library node there, not an opaque custom node) and its mission says
    btcpp_version; ``check TREE.xml --btcpp-version`` infers its mission the same way, and the
    header names the release. A release smtbt does not know is one line, exit 2."""
    patience = next(p for p in HUMBLE if "goal_patience" in p.name)
    mission = tmp_path / "m.toml"
    got, out, err = run(capsys, "init", str(patience), "--btcpp-version", "3.8.7", "-o",
                        str(mission))
    text = mission.read_text()
    assert got == 0 and 'btcpp_version = "3.8.7"' in text and "[nodes.SequenceStar]" not in text
    assert "will refuse" not in err, err
    got, out, err = run(capsys, "check", str(mission), "--bt", f"@{patience}", "--spec",
                        "F root_s", "--engine", "explicit")
    assert got in (0, 1) and "(btcpp semantics, BehaviorTree.CPP 3.8.7)" in out, (out, err)
    got, out, err = run(capsys, "check", str(patience), "--btcpp-version", "3.8.5", "--spec",
                        "F root_s", "--engine", "explicit", "--json")
    import json
    assert got in (0, 1) and json.loads(out)["btcpp_version"] == "3.8.5", err
    got, out, err = run(capsys, "init", str(patience), "--btcpp-version", "3.9.9")
    assert got == 2 and out == "" and len(err.strip().splitlines()) == 1 \
        and "--btcpp-version: unknown BehaviorTree.CPP version '3.9.9'" in err, err


def test_a_custom_node_of_a_3_8_name_is_refused_under_3_8(capsys, tmp_path):
    """A skeleton written under 4.8.2 models SequenceStar as an opaque custom node; under 3.8.7
    that name is the library's own (BT.CPP's factory refuses a second registration), so the
    mission's table is an error that names it, not a silent replacement of the library node;
    and the skeleton's comment says to write the mission for 3.8 instead."""
    patience = next(p for p in HUMBLE if "goal_patience" in p.name)
    mission = tmp_path / "m.toml"
    assert run(capsys, "init", str(patience), "-o", str(mission))[0] == 0
    text = mission.read_text()
    assert "[nodes.SequenceStar]" in text and "smtbt\n# init --btcpp-version 3.8.7" in text
    got, out, err = run(capsys, "check", str(mission), "--bt", f"@{patience}",
                        "--btcpp-version", "3.8.7")
    assert got == 2 and f"--btcpp-version: {mission}: [nodes.SequenceStar]: SequenceStar is " \
        f"a node of BehaviorTree.CPP 3.8.7's own library" in err, err
    pinned = tmp_path / "pinned.toml"
    pinned.write_text(text.replace('semantics = "btcpp"\n',
                                   'semantics = "btcpp"\nbtcpp_version = "3.8.7"\n', 1))
    line = pinned.read_text().splitlines().index("[nodes.SequenceStar]") + 1
    got, out, err = run(capsys, "check", str(pinned), "--bt", f"@{patience}")
    assert got == 2 and f"{pinned}:{line}:1: [nodes.SequenceStar]: 'SequenceStar' is a node " \
        f"of the library already" in err, err
