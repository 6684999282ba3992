"""``smtbt init`` and the zero-config ``check`` / ``lint`` of a tree with no mission, end to end
through :func:`smtbt.cli.main`.

The corpus test runs init and then check, with no edit of the written mission, on every XML
tree of tests/corpus/real, tests/corpus/nav2 and tests/corpus/lint that BehaviorTree.CPP loads
by itself (real/INDEX.toml's ``loads``, without other files registered first; nav2's trees load
in nav2, the lint corpus was written for BT.CPP 4.8.2); each gets a verdict, or one located
line naming what smtbt does not model.
"""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.mission_loader import load_mission

CORPUS = Path(__file__).parents[1] / "corpus"
INDEX = {e["xml"]: e for e in tomllib.loads((CORPUS / "real" / "INDEX.toml").read_text())["tree"]}


def _loads_alone(path: Path) -> bool:
    rel = path.relative_to(CORPUS / "real").as_posix() if "real" in path.parts else None
    if rel is None:
        return True
    entry = INDEX.get(rel)
    return entry is None or (entry.get("loads", True) and not entry.get("also"))


TREES = [p for folder in ("real", "nav2", "lint") for p in sorted((CORPUS / folder).rglob("*.xml"))
         if _loads_alone(p)]
# what smtbt does not model, said at the node's line (BT.CPP loads these trees); t18's
# LoopDouble, a control smtbt's library does not have, is an opaque [nodes.LoopDouble] now
# (ex03_sqlite_log's script variable type, which SetTask's port names too, was refused: init
# now declares it from the scripts' literals, 'A', 'B' and another value (init_blackboard.guess);
# t11's door_open, named by a SubTree's remapping, is inferred since the remapping is modelled)
REFUSED: dict[str, tuple[str, int]] = {}
# trees whose check needs more than 2 s: t18's two opaque loops (LoopDouble, LoopPose) take
# about 3 s to compile (docs/semantics.md, "Opaque custom nodes": their cost)
TIME_LIMIT = {"t18_waypoints.xml": "20"}
LOCATED = re.compile(r"^smtbt: error: [^:\n]+\.xml:\d+:\d+: [^\n]+\n$")


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_the_corpus_is_there():
    names = {p.name for p in TREES}
    assert len(TREES) >= 50 and "t05_crossdoor.xml" in names and "follow_point.xml" in names


def _tree_id(path: Path) -> tuple[str, ...]:
    """``--tree ID`` where BT.CPP too needs the ID (several trees, no main_tree_to_execute):
    the one the example's C++ passes to createTree (INDEX.toml's ``main``)."""
    text = path.read_text()
    if text.count("<BehaviorTree") < 2 or "main_tree_to_execute" in text:
        return ()
    return ("--tree", INDEX[path.relative_to(CORPUS / "real").as_posix()]["main"])


@pytest.mark.parametrize("path", TREES, ids=lambda p: p.relative_to(CORPUS).as_posix())
def test_init_then_check_runs_without_edits(path: Path, tmp_path: Path, capsys) -> None:
    mission = tmp_path / "mission.toml"
    tree = _tree_id(path)
    code, _, err = _run(capsys, "init", path, "-o", mission, *tree)
    assert code == 0, err
    assert f"smtbt check {mission} --bt @{path}{' '.join(('',) + tree)}\n" in err
    assert ("smtbt check will refuse the tree" in err) == (path.name in REFUSED), err
    load_mission(mission)          # the file as written loads, every named spec included
    code, out, err = _run(capsys, "check", mission, "--bt", f"@{path}", "--time-limit",
                          TIME_LIMIT.get(path.name, "2"), *tree)
    if path.name in REFUSED:
        what, line = REFUSED[path.name]
        assert code == 2 and LOCATED.match(err) and what in err and f":{line}:" in err, err
        return
    assert code in (0, 1, 4), err
    if code == 4 and "verdict:" not in out:
        # a loaded machine: the limit ran out before the engine, and the line says where
        assert re.search(r"time limit \([\d.]+ s\) reached while \w+", err), err
        return
    assert re.search(r"^verdict: (HOLDS|VIOLATED|UNKNOWN)", out, re.M), out


def test_named_specs_check_on_a_real_tree(tmp_path: Path, capsys) -> None:
    """Every named spec of t01's skeleton is checked, and the one a Sequence cannot keep (the
    battery is not checked again while the gripper works) gets a counterexample."""
    path = CORPUS / "real" / "btcpp" / "t01_build_your_first_tree.xml"
    mission = tmp_path / "t01.toml"
    assert _run(capsys, "init", path, "-o", mission)[0] == 0
    specs = dict(load_mission(mission).specs)
    assert {"keeps-completing", "completes", "never-fails", "succeeds", "never-halted",
            "reaches-CloseGripper", "CloseGripper-only-while-CheckBattery"} <= set(specs)
    verdicts = {}
    for name in specs:
        code, out, err = _run(capsys, "check", mission, "--bt", f"@{path}", "--spec", f"@{name}")
        assert code in (0, 1), (name, err)
        verdicts[name] = code
    assert verdicts["keeps-completing"] == 0           # bounded actions: the root completes
    assert verdicts["never-fails"] == 1                 # may_fail actions make it fail
    assert verdicts["CloseGripper-only-while-CheckBattery"] == 1
    assert verdicts["never-halted"] == 0                # a plain Sequence halts nothing


MODEL_XML = """<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <Go/>
      <IsReady/>
      <Condition ID="Fetch"/>
      <DoorOpen/>
      <MoveBase goal="1;2"/>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="Go"/>
    <Action ID="IsReady">
      <input_port name="timeout" default="3"/>
      <output_port name="result"/>
    </Action>
  </TreeNodesModel>
</root>
"""


def test_kinds_come_from_the_tree_nodes_model_first(tmp_path: Path, capsys) -> None:
    """TreeNodesModel wins over the names (Go, a verb, is its Condition; IsReady its Action),
    then the element kind (<Condition ID="Fetch">), then the name (DoorOpen), else an action."""
    xml = tmp_path / "tree.xml"
    xml.write_text(MODEL_XML)
    code, toml, err = _run(capsys, "init", xml)
    assert code == 0 and err == ""
    m = load_mission_text(toml, tmp_path)
    assert m.conditions == ("Go", "Fetch", "DoorOpen")
    assert [a.name for a in m.actions] == ["IsReady", "MoveBase"]
    assert all(a.may_fail and a.running_bound == 1 for a in m.actions)
    assert set(m.volatile) == set(m.conditions)
    assert m.root_events and m.spec_text == "G F (root_s | root_f)"
    assert '# condition Go (line 4): Groot2\'s <TreeNodesModel> declares <Condition ID="Go">' in toml
    assert "# ports (TreeNodesModel): input timeout, output result" in toml
    assert 'the tree writes <Condition ID="Fetch">' in toml
    assert "condition DoorOpen (line 7): its name ends with 'Open', so a condition" in toml
    assert "action MoveBase (line 8): nothing says it is a condition, so an action" in toml
    assert 'goal="1;2" (kept, not modelled)' in toml
    code, out, _ = _run(capsys, "check", tmp_path / "m.toml", "--bt", f"@{xml}",
                        "--spec", "@MoveBase-only-while-DoorOpen")
    assert code == 0, out      # the ReactiveSequence checks DoorOpen again at every tick


def load_mission_text(toml: str, folder: Path):
    path = folder / "m.toml"
    path.write_text(toml)
    return load_mission(path)


def test_zero_config_check_and_lint(tmp_path: Path, capsys) -> None:
    path = CORPUS / "real" / "btcpp" / "t04_reactive_sequence_a.xml"
    note = (f"smtbt: no mission given: using one inferred from {path} (smtbt init writes it)\n")
    code, out, err = _run(capsys, "check", path)
    assert (code, err) == (0, note)
    assert "mission: t04_reactive_sequence_a (btcpp semantics, BehaviorTree.CPP 4.8.2)" in out
    assert "verdict: HOLDS" in out
    code, out, err = _run(capsys, "check", path, "--spec", "@MoveBase-only-while-BatteryOK")
    assert code == 1 and err == note and "counterexample:" in out and "why:" in out
    code, out, err = _run(capsys, "lint", path)
    assert code in (0, 1) and err == note and re.search(r"\d+ findings?; \d+ states", out)
    code, _, err = _run(capsys, "check", path, "--json")
    assert err == note


def test_an_upper_case_suffix_is_xml_too(tmp_path: Path, capsys) -> None:
    xml = tmp_path / "TREE.XML"
    xml.write_text(MODEL_XML)
    code, out, err = _run(capsys, "check", xml)
    assert code in (0, 1) and "no mission given" in err and "(ReactiveSequence" in out
    assert _run(capsys, "check", "pickup", "--bt", f"@{xml}")[2].startswith("smtbt: error: ")


def test_several_trees_need_the_id_as_in_btcpp(capsys) -> None:
    """Several trees and no main_tree_to_execute: BT.CPP needs the ID (createTree), so does
    smtbt (--tree), and the error names the tree no <SubTree> uses."""
    path = CORPUS / "real" / "btcpp" / "t05_crossdoor.xml"
    for command in ("init", "check", "lint"):
        code, out, err = _run(capsys, command, path)
        assert code == 2 and out == "" and LOCATED.match(err), err
        assert "choose one with --tree ID (MainTree is the only one no <SubTree> uses)" in err
    code, out, _ = _run(capsys, "check", path, "--tree", "MainTree")
    assert code in (0, 1) and "(SubTree ID=DoorClosed" in out


BAD = {
    "not_xml.xml": ("hello, world\n", 1, "XML: syntax error"),
    "no_leaves.xml": ('<root BTCPP_format="4">\n  <BehaviorTree ID="Main"/>\n</root>\n', 2,
                      "must have exactly one child, not 0"),
    "both.xml": ('<root BTCPP_format="4">\n <BehaviorTree ID="Main">\n  <Sequence>\n'
                 '   <Action ID="Door"/>\n   <Condition ID="Door"/>\n  </Sequence>\n'
                 ' </BehaviorTree>\n</root>\n', 5, "'Door' is also declared <Action>"),
    "model_both.xml": ('<root BTCPP_format="4">\n <BehaviorTree ID="Main"><Door/></BehaviorTree>\n'
                       ' <TreeNodesModel>\n  <Action ID="Door"/>\n  <Condition ID="Door"/>\n'
                       ' </TreeNodesModel>\n</root>\n', 5, "'Door' is also declared <Action>"),
    "leaf_and_inner.xml": ('<root BTCPP_format="4">\n <BehaviorTree ID="Main">\n  <Pick>\n'
                           '   <Pick/>\n  </Pick>\n </BehaviorTree>\n</root>\n', 4,
                           "is a leaf here and has children at line 3"),
    "leaf_names_tree.xml": ('<root BTCPP_format="4" main_tree_to_execute="Main">\n'
                            ' <BehaviorTree ID="Main">\n  <Sequence>\n   <Go/>\n   <Sub/>\n'
                            '  </Sequence>\n </BehaviorTree>\n <BehaviorTree ID="Sub"><Go/>'
                            '</BehaviorTree>\n</root>\n', 5, "a tree is called with <SubTree"),
    "reserved.xml": ('<root BTCPP_format="4">\n <BehaviorTree ID="Main">\n  <Sequence>\n'
                     '   <F/>\n  </Sequence>\n </BehaviorTree>\n</root>\n', 4, "reserved word"),
}


@pytest.mark.parametrize("command", ["init", "check", "lint"])
@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_xml_is_one_located_line(name: str, command: str, tmp_path: Path, capsys) -> None:
    text, line, what = BAD[name]
    path = tmp_path / name
    path.write_text(text)
    code, out, err = _run(capsys, command, path)
    assert code == 2 and out == "" and LOCATED.match(err), err
    assert f"{path}:{line}:" in err and what in err, err


def test_no_input_gets_another_meaning(tmp_path: Path, capsys) -> None:
    xml = tmp_path / "tree.xml"
    xml.write_text(MODEL_XML)
    disguised = tmp_path / "tree.txt"
    disguised.write_text(MODEL_XML)
    cases = [
        (("check", disguised), f"{disguised}:1:1: this looks like XML, not a mission"),
        (("lint", disguised), f"{disguised}:1:1: this looks like XML, not a mission"),
        (("check", xml, "--bt", f"@{xml}"), "is a tree (XML) and --bt gives the tree"),
        (("export", xml, "--bt", f"@{xml}", "--format", "btcpp"),
         "is a tree (XML) and --bt gives the tree"),
        (("synth", xml), "is a tree (XML), not a mission"),
        (("check", "pickup"), "--bt is required with a mission"),
        (("init", CORPUS.parents[1] / "missions" / "pickup.toml"), "this is a mission file"),
        (("init", tmp_path / "nosuch.xml"), "cannot read tree file"),
    ]
    cases.append((("check", xml, "--semantics", "paper"), "is a btcpp one"))
    for argv, what in cases:
        code, out, err = _run(capsys, *argv)
        assert code == 2 and out == "" and err.count("\n") == 1 and what in err, (argv, err)


def test_init_does_not_overwrite(tmp_path: Path, capsys) -> None:
    xml = tmp_path / "tree.xml"
    xml.write_text(MODEL_XML)
    out = tmp_path / "m.toml"
    out.write_text("mine")
    code, _, err = _run(capsys, "init", xml, "-o", out)
    assert code == 2 and "exists" in err and out.read_text() == "mine"
    assert _run(capsys, "init", xml, "-o", out, "--force")[0] == 0
    assert out.read_text().startswith("# Mission skeleton written by `smtbt init`")


def test_the_walkthrough_in_docs_is_what_the_commands_print(tmp_path: Path, capsys) -> None:
    """docs/missions.md, "Your first check": every spec, verdict (without its timing) and
    counterexample line it shows is printed by the commands it names, on the tree it shows."""
    doc = (CORPUS.parents[1] / "docs" / "missions.md").read_text()
    xml = tmp_path / "tree.xml"
    xml.write_text((CORPUS / "real" / "btcpp" / "t04_reactive_sequence_a.xml").read_text())
    mission = tmp_path / "mission.toml"
    assert _run(capsys, "init", xml, "-o", mission)[0] == 0
    shown = []
    for spec in ((), ("--spec", "@MoveBase-only-while-BatteryOK")):
        code, out, _ = _run(capsys, "check", mission, "--bt", f"@{xml}", *spec)
        assert code == (1 if spec else 0)
        for line in out.splitlines():
            if line.startswith(("spec:", "verdict:", "counterexample:", "  tick", "why:")):
                line = re.sub(r"\d+\.\d ms", "MS", line)
                shown.append(line)
    doc_lines = {re.sub(r"\d+\.\d ms", "MS", ln) for ln in doc.splitlines()}
    missing = [ln for ln in shown if ln not in doc_lines and not ln.startswith("  tick 3")
               and not ln.startswith("  tick 4")]
    assert not missing, missing
    fixed = tmp_path / "fixed.xml"
    fixed.write_text(xml.read_text().replace('<Sequence name="root">', '<ReactiveSequence '
                                             'name="root">').replace("</Sequence>",
                                                                     "</ReactiveSequence>"))
    assert _run(capsys, "check", mission, "--bt", f"@{fixed}", "--spec",
                "@MoveBase-only-while-BatteryOK")[0] == 0
    code, out, _ = _run(capsys, "check", mission, "--bt", f"@{fixed}", "--spec", "@never-halted")
    assert code == 1 and "SaySomething_h" in out


def test_init_reads_back_the_kinds_smtbt_exports(tmp_path: Path, capsys) -> None:
    """Seeded random trees over the whole BT.CPP library, exported to XML (whose
    <TreeNodesModel> declares every mission leaf): init gives each leaf the kind the mission
    gave it, and check decides the skeleton (a verdict or unknown, never an error)."""
    import random

    from btcpp_gen import MISSION, random_tree
    from smtbt.compiler import compile_system
    from smtbt.export.btcpp_xml import to_xml
    from smtbt.tree import leaf_names

    for seed in range(25):
        tree = random_tree(random.Random(seed), 3)
        xml = tmp_path / f"t{seed}.xml"
        xml.write_text(to_xml(compile_system(MISSION, tree, "<random>")))
        mission = tmp_path / f"t{seed}.toml"
        code, _, err = _run(capsys, "init", xml, "-o", mission, "--force")
        assert code == 0, (seed, err)
        got = load_mission(mission)
        used = {n for n in leaf_names(tree) if n in MISSION.node_names}
        assert {a.name for a in got.actions} == {n for n in used if MISSION.is_action(n)}, seed
        assert set(got.conditions) == {n for n in used if MISSION.is_condition(n)}, seed
        code, out, err = _run(capsys, "check", mission, "--bt", f"@{xml}", "--engine",
                              "explicit", "--time-limit", "5")
        assert code in (0, 1, 4) and "verdict:" in out, (seed, err)


def test_the_blackboard_entries_are_named(capsys) -> None:
    code, toml, _ = _run(capsys, "init", CORPUS / "real" / "btcpp" / "t02_basic_ports.xml")
    assert code == 0 and "# Blackboard entries the tree's ports name: the_answer." in toml
    assert "conditions = []" in toml and "No action sets a condition" not in toml


def test_a_script_variable_read_as_a_value_is_declared_as_toml_that_loads(capsys,
                                                                          tmp_path) -> None:
    """``ScriptCondition code="door_open"`` reads the variable as a value, so inference
    refuses it and init declares it a Boolean: as a TOML string (``"bool"``; a bare ``bool``
    was written, and init and the zero-config check refused their own skeleton)."""
    xml = tmp_path / "door.xml"
    xml.write_text(DOOR)
    code, toml, err = _run(capsys, "init", xml)
    assert code == 0, err
    assert tomllib.loads(toml)["blackboard"]["door_open"] == "bool"
    code, out, err = _run(capsys, "check", xml)
    assert code == 0 and "verdict: HOLDS" in out, err


DOOR = ('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Sequence>'
        '<Script code="door_open:=true"/><Action ID="Act"/><ScriptCondition code="door_open"/>'
        '</Sequence></BehaviorTree></root>')


def _verdicts(out: str):
    """A command's output without what the clock and the solver's statistics say."""
    if not out.startswith("{"):
        return out
    d = json.loads(out)
    keep = ("mission", "semantics", "tree", "spec", "status", "repaired_tree", "edits")
    return {k: d.get(k) for k in keep}, \
        {e: r["verdict"] for e, r in d.get("engines", {}).items()}


def test_export_compare_render_and_repair_read_a_tree_file_alone(capsys, tmp_path) -> None:
    """Like check and lint, the other commands that read a tree take ``FILE.xml`` alone and
    say that they infer its mission; the answers are those of the mission init writes."""
    xml = tmp_path / "door.xml"
    xml.write_text(DOOR)
    mission = tmp_path / "m.toml"
    assert _run(capsys, "init", xml, "-o", mission)[0] == 0
    for argv in (["export", "--format", "btcpp"], ["export", "--format", "dot"],
                 ["compare", "--json"], ["repair", "--spec", "G !root_f", "--json"]):
        code, alone, err = _run(capsys, argv[0], xml, *argv[1:])
        assert "no mission given: using one inferred from" in err, (argv, err)
        given = _run(capsys, argv[0], mission, "--bt", f"@{xml}", *argv[1:])
        assert (code, _verdicts(alone)) == (given[0], _verdicts(given[1])), argv
    picture = tmp_path / "t.dot"
    code, _, err = _run(capsys, "render", xml, "-o", picture)
    assert code == 0 and "digraph" in picture.read_text(), err
