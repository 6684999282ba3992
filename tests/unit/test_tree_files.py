"""Trees spread over files, end to end: ``--include FILE``, ``--tree-dir DIR`` and the mission
keys ``tree_files`` / ``tree_dirs`` register other XML files, as an application does before
``createTree(ID)`` (smtbt/syntax/tree_files.py). BT.CPP's own examples t07 and t14 check
unchanged; a project folder registers its ``*.xml`` files and nothing else; a tree ID defined
twice, or an XML error in an included file, is one located line naming the file(s), exit 2."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from cli_run import run

ROOT = Path(__file__).resolve().parents[1] / "corpus"
REAL = ROOT / "real" / "btcpp"
DIR = ROOT / "treedir"
T07 = [REAL / f"t07_load_multiple_xml_{x}.xml" for x in "abc"]
T14 = [REAL / f"t14_subtree_model_{x}.xml" for x in "ab"]



def verdict(capsys, *argv) -> str:
    code, out, err = run(capsys, "check", *argv, "--engine", "explicit", "--json")
    assert code in (0, 1), err
    return json.loads(out)["verdict"]


def test_t07_is_refused_alone_and_checks_with_its_other_documents(capsys):
    mission = REAL / "t07_load_multiple_xml_a.toml"
    code, _, err = run(capsys, "check", mission, "--bt", f"@{T07[0]}")
    assert code == 2 and "<SubTree ID='SubA'>: no <BehaviorTree> has that ID" in err
    for spec in ("always-talks", "talks-forever", "never-fails"):    # INDEX.toml: all hold
        assert verdict(capsys, mission, "--bt", f"@{T07[0]}", "--include", T07[1],
                       "--include", T07[2], "--spec", f"@{spec}") == "holds"
    # the inlined tree has both subtrees' leaves, from their own files
    code, out, _ = run(capsys, "check", mission, "--bt", f"@{T07[0]}", "--include", T07[1],
                       "--include", T07[2])
    assert code == 0 and "(SubTree ID=SubA (SaySomething message=\"Executing SubA\"))" in out
    assert "(SubTree ID=SubB (SaySomething message=\"Executing SubB\"))" in out


def test_t14_checks_with_the_model_file_registered(capsys):
    mission = REAL / "t14_subtree_model_b.toml"
    assert verdict(capsys, mission, "--bt", f"@{T14[1]}", "--include", T14[0]) == "holds"


def test_the_mission_key_tree_files_is_include(capsys, tmp_path):
    text = (REAL / "t07_load_multiple_xml_a.toml").read_text()
    mission = tmp_path / "t07.toml"
    mission.write_text(f"tree_files = [{json.dumps(str(T07[1]))}, {json.dumps(str(T07[2]))}]\n"
                       + text)
    assert verdict(capsys, mission, "--bt", f"@{T07[0]}") == "holds"
    # relative to the mission's folder
    for f in T07:
        shutil.copy(f, tmp_path / f.name)
    mission.write_text(f"tree_files = [{json.dumps(T07[1].name)}, {json.dumps(T07[2].name)}]\n"
                       + text)
    assert verdict(capsys, mission, "--bt", f"@{tmp_path / T07[0].name}") == "holds"


def test_zero_config_check_and_init_read_included_files(capsys, tmp_path):
    code, out, err = run(capsys, "check", T07[0], "--include", T07[1], "--include", T07[2])
    assert code == 0 and "verdict: HOLDS" in out and "inferred" in err
    out_file = tmp_path / "m.toml"
    code, _, err = run(capsys, "init", T07[0], "--include", T07[1], "--include", T07[2],
                       "-o", out_file)
    assert code == 0 and "note:" not in err
    text = out_file.read_text()
    assert "[actions.SaySomething]" in text
    assert f'tree_files = ["{T07[1].as_posix()}", "{T07[2].as_posix()}"]' in text   # absolute:
    assert verdict(capsys, out_file, "--bt", f"@{T07[0]}") == "holds"    # not below tmp_path


def test_init_writes_tree_dirs_relative_to_the_mission(capsys, tmp_path):
    lib = tmp_path / "lib"
    shutil.copytree(DIR / "project", lib)
    out_file = tmp_path / "m.toml"
    code, _, _ = run(capsys, "init", lib / "main.xml", "--tree-dir", lib, "-o", out_file)
    assert code == 0 and 'tree_dirs = ["lib"]' in out_file.read_text()
    assert verdict(capsys, out_file, "--bt", f"@{lib / 'main.xml'}") == "holds"


def test_a_folder_registers_its_xml_files_only(capsys):
    """project/: main.xml calls Approach and Grasp from two other files; archive/ (a
    subfolder, never entered) holds another Grasp, NOTES.XML is not *.xml and not XML, the
    Groot2 project.btproj is not a tree file: none of them is read."""
    main_xml = DIR / "project" / "main.xml"
    mission = DIR / "project.toml"           # tree_dirs = ["project"]
    assert verdict(capsys, mission, "--bt", f"@{main_xml}") == "holds"
    assert verdict(capsys, mission, "--bt", f"@{main_xml}", "--spec", "@holds") == "violated"
    code, out, _ = run(capsys, "check", main_xml, "--tree-dir", DIR / "project")
    assert code == 0 and "(SubTree ID=Grasp (RetryUntilSuccessful" in out
    # entering archive/ too registers a second Grasp: by naming it, or with DIR/**
    code, _, err = run(capsys, "check", main_xml, "--tree-dir", DIR / "project",
                       "--tree-dir", DIR / "project" / "archive")
    assert code == 2 and "grasp_v1.xml" in err and "grasp.xml" in err
    code, _, err = run(capsys, "check", main_xml, "--tree-dir", f"{DIR / 'project'}/**")
    assert code == 2 and "archive/grasp_v1.xml:4:3" in err
    from smtbt.syntax.tree_files import folder_files
    assert [Path(f).relative_to(DIR).as_posix() for f in folder_files(f"{DIR}/**")] == [
        "dup/a.xml", "dup/b.xml", "project/approach.xml", "project/archive/grasp_v1.xml",
        "project/grasp.xml", "project/main.xml"]


@pytest.mark.parametrize("how", ["--tree-dir", "--include"])
def test_a_tree_id_defined_in_two_files_names_both(capsys, how):
    a, b = DIR / "dup" / "a.xml", DIR / "dup" / "b.xml"
    extra = DIR / "dup" if how == "--tree-dir" else b
    code, out, err = run(capsys, "check", a, how, extra)
    assert code == 2 and out == "" and "\n" not in err.strip().split("error: ", 1)[1]
    line = err.strip().splitlines()[-1]
    assert f"{a}:5:3: <BehaviorTree ID='Grasp'> is defined twice" in line
    assert f"{b}:2:3" in line


def test_an_error_in_an_included_file_is_located_in_that_file(capsys, tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<root BTCPP_format="4">\n  <BehaviorTree ID="SubA">\n    <Oops>\n'
                   '  </BehaviorTree>\n</root>\n')
    code, _, err = run(capsys, "check", REAL / "t07_load_multiple_xml_a.toml", "--bt",
                       f"@{T07[0]}", "--include", bad)
    assert code == 2 and f"{bad}:4:" in err and "mismatched tag" in err
    # a node error inside an included tree: located in the included file too
    bad.write_text('<root BTCPP_format="4">\n  <BehaviorTree ID="SubA">\n'
                   '    <Inverter/>\n  </BehaviorTree>\n</root>\n')
    code, _, err = run(capsys, "check", REAL / "t07_load_multiple_xml_a.toml", "--bt",
                       f"@{T07[0]}", "--include", bad, "--include", T07[2])
    assert code == 2 and f"{bad}:3:5:" in err


@pytest.mark.parametrize("args, message", [
    (["--include", "nowhere.xml"], "nowhere.xml: cannot read tree file"),
    (["--include", "mission.toml"], "is a mission (TOML), not a file of trees"),
    (["--tree-dir", "nowhere"], "--tree-dir nowhere: does not exist"),
    (["--tree-dir", "empty"], "no .xml file in it"),
])
def test_bad_registrations_are_one_line(capsys, tmp_path, monkeypatch, args, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "empty").mkdir()
    (tmp_path / "mission.toml").write_text("")
    code, out, err = run(capsys, "check", T07[0], *args)
    assert code == 2 and out == "" and message in err and len(err.strip().splitlines()) <= 2


def test_bad_mission_keys_are_located(capsys, tmp_path):
    mission = tmp_path / "m.toml"
    text = (REAL / "t07_load_multiple_xml_a.toml").read_text()
    mission.write_text('tree_dirs = ["no_such_folder"]\n' + text)
    code, _, err = run(capsys, "check", mission, "--bt", f"@{T07[0]}")
    assert code == 2 and f"{mission}:1:" in err and "'no_such_folder' is not a folder" in err
    mission.write_text('tree_files = "b.xml"\n' + text)
    code, _, err = run(capsys, "check", mission, "--bt", f"@{T07[0]}")
    assert code == 2 and f"{mission}:1:" in err and "must be a list of paths" in err


def test_include_needs_an_xml_tree(capsys):
    code, _, err = run(capsys, "check", "pickup", "--bt", "(-> GotoA Pickup)", "--include",
                       T07[1])
    assert code == 2 and "--include and --tree-dir register BehaviorTree.CPP XML" in err


def test_a_repair_is_written_into_the_main_file_with_the_other_files_registered():
    from smtbt.errors import SmtbtError
    from smtbt.mission_loader import load_mission
    from smtbt.repair.xml_patch import patch
    from smtbt.syntax.btcpp_xml import parse_xml
    from smtbt.syntax.tree_files import registered_files
    from smtbt.tree import Node
    mission = load_mission(DIR / "project.toml")
    main_xml = DIR / "project" / "main.xml"
    also = registered_files([], [str(DIR / "project")], exclude=str(main_xml))
    tree = parse_xml(main_xml.read_text(), str(main_xml), mission, None, also)
    swapped = Node(tree.kind, tree.children[::-1], tree.attrs, tree.pos)
    new = patch(main_xml.read_text(), str(main_xml), tree, swapped, mission, None, also)
    assert new.index('ID="Grasp"') < new.index('ID="Approach"')
    grasp = tree.children[1]
    inner = Node(grasp.kind, (Node("ForceSuccess", grasp.children),), grasp.attrs, grasp.pos)
    with pytest.raises(SmtbtError, match="cannot write the repair into .*main.xml exactly"):
        patch(main_xml.read_text(), str(main_xml), tree,
              Node(tree.kind, (tree.children[0], inner), tree.attrs, tree.pos), mission, None,
              also)


def test_a_tree_of_the_library_by_its_id_alone(capsys):
    """No --bt: with --tree ID the tree is the registered file that defines ID, as an
    application registers its folder and calls createTree(ID)."""
    mission = DIR / "project.toml"
    assert verdict(capsys, mission, "--tree", "MainTree") == "holds"
    code, out, _ = run(capsys, "check", mission, "--tree", "Grasp")
    assert code == 0 and "tree:    (RetryUntilSuccessful num_attempts=2" in out
    code, _, err = run(capsys, "check", mission, "--tree", "Nope")
    assert code == 2 and "no registered file defines <BehaviorTree ID='Nope'>" in err
    code, _, err = run(capsys, "check", mission)
    assert code == 2 and "--bt is required" in err and "--tree ID with --include" in err


@pytest.mark.parametrize("node, message", [
    ('<RetryUntilSuccessful num_attempts="x"><SaySomething/></RetryUntilSuccessful>',
     "num_attempts='x' is not an integer"),
    ("<Sequence><Nobody/></Sequence>", "'Nobody' is neither an action nor a condition"),
    ('<Sequence colour="red"><SaySomething/></Sequence>', "unknown attribute 'colour'"),
])
def test_a_compile_error_in_an_included_tree_names_its_file(capsys, tmp_path, node, message):
    inc = tmp_path / "sub_a.xml"
    inc.write_text(f'<root BTCPP_format="4">\n  <BehaviorTree ID="SubA">\n\n    {node}\n'
                   f'  </BehaviorTree>\n</root>\n')
    code, _, err = run(capsys, "check", REAL / "t07_load_multiple_xml_a.toml", "--bt",
                       f"@{T07[0]}", "--include", inc, "--include", T07[2])
    assert code == 2 and message in err
    assert err.startswith(f"smtbt: error: {inc}:4:"), err


def test_lint_findings_in_another_file_name_it(capsys):
    code, out, _ = run(capsys, "lint", DIR / "project.toml", "--tree", "MainTree")
    assert code == 1 and f"{DIR / 'project' / 'grasp.xml'}:5:9: never-fails" in out


def test_a_groot2_project_file_registers_the_files_it_includes(capsys):
    """project.btproj <include>s main.xml, approach.xml and grasp.xml: registered with the
    tree's own main.xml (and the mission's folder), each tree is the same element, once."""
    main_xml = DIR / "project" / "main.xml"
    btproj = DIR / "project" / "project.btproj"
    assert verdict(capsys, DIR / "project.toml", "--bt", f"@{main_xml}", "--include",
                   btproj) == "holds"
    code, out, _ = run(capsys, "check", main_xml, "--include", btproj)
    assert code == 0 and "(SubTree ID=Grasp (RetryUntilSuccessful" in out
