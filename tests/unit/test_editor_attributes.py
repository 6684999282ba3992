"""What an editor writes is read as BT.CPP reads it: an attribute whose name does not start
with a letter and is not a pre/post-condition or ``_autoremap`` (Groot2's ``_collapsed``,
``_description``, ``_uid``, ``_fullpath``; MoveIt Pro's ``_favorite``) is ignored, as
BT.CPP 4.8.2's XML parser ignores it (smtbt/nodes/attributes.py); ``<TreeNodesModel>`` with
``editable``, port descriptions and ``<MetadataFields>`` is read. Any other unknown attribute
stays a located error. tests/reference/test_tree_files_btcpp.py asks BT.CPP itself."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli_run import run
from smtbt.nodes.attributes import POST_CONDITIONS, PRE_CONDITIONS, btcpp_ignores, is_port_name

DIR = Path(__file__).resolve().parents[1] / "corpus" / "groot2"
MISSION = DIR / "pick.toml"



@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
@pytest.mark.parametrize("spec", ["grasps-only-near", "holds", "never-fails"])
def test_the_editor_saved_tree_has_the_plain_trees_verdict(capsys, spec, engine):
    answers = []
    for name in ("pick_editor.xml", "pick_plain.xml"):
        code, out, err = run(capsys, "check", MISSION, "--bt", f"@{DIR / name}", "--spec",
                             f"@{spec}", "--engine", engine, "--json")
        assert code in (0, 1), err
        data = json.loads(out)
        answers.append((data["verdict"], data.get("unmodelled")))
    assert answers[0] == answers[1]
    assert answers[0][0] == {"grasps-only-near": "holds"}.get(spec, "violated")
    assert answers[0][1] == ["MoveTo.goal=table", "CloseGripper.force=10"]   # no _uid etc.


def _tree(tmp_path, body: str) -> Path:
    f = tmp_path / "t.xml"
    f.write_text(f'<root BTCPP_format="4">\n  <BehaviorTree ID="T">\n    {body}\n'
                 f'  </BehaviorTree>\n</root>\n')
    return f


@pytest.mark.parametrize("attr", ["_collapsed", "_uid", "_whatever", "__x", ":x", "\u00e9ta",
                                  "_autoremap"])
def test_ignored_attributes_on_any_node(capsys, tmp_path, attr):
    f = _tree(tmp_path, f'<RetryUntilSuccessful num_attempts="2" {attr}="1"><Sequence '
                        f'{attr}="1"><IsNear {attr}="1"/><AlwaysSuccess {attr}="1"/>'
                        f'</Sequence></RetryUntilSuccessful>')
    code, out, err = run(capsys, "check", MISSION, "--bt", f"@{f}", "--spec", "G true")
    assert code == 0, err
    assert "kept, not modelled" not in out


@pytest.mark.parametrize("attr, message", [
    ("colour", "Sequence: unknown attribute 'colour' (its ports: none)"),
    ("Colour", "Sequence: unknown attribute 'Colour'"),
    ("x:y", "Sequence: unknown attribute 'x:y'"),
    ("_skipIf", "attribute _skipIf='1': pre- and post-condition scripts are modelled only with a [blackboard]"),
])
def test_other_attributes_stay_located_errors(capsys, tmp_path, attr, message):
    f = _tree(tmp_path, f'<Sequence {attr}="1"><IsNear/></Sequence>')
    code, out, err = run(capsys, "check", MISSION, "--bt", f"@{f}", "--spec", "G true")
    assert code == 2 and out == ""
    assert err.startswith(f"smtbt: error: {f}:3:5: ") and message in err
    assert len(err.strip().splitlines()) == 1


def test_the_paper_semantics_ignores_them_too(capsys, tmp_path):
    f = _tree(tmp_path, '<ReactiveSequence _collapsed="true"><IsNear _uid="1"/>'
                        '<CloseGripper name="grip" _uid="2"/></ReactiveSequence>')
    code, out, err = run(capsys, "check", MISSION, "--bt", f"@{f}", "--semantics", "paper",
                         "--spec", "G true")
    assert code == 0, err
    f = _tree(tmp_path, '<ReactiveSequence><IsNear force="1"/></ReactiveSequence>')
    code, _, err = run(capsys, "check", MISSION, "--bt", f"@{f}", "--semantics", "paper",
                       "--spec", "G true")
    assert code == 2 and "outside the paper semantics" in err


def test_the_rule_is_btcpps():
    for name in PRE_CONDITIONS + POST_CONDITIONS + ("name", "ID"):
        assert not btcpp_ignores(name) and not is_port_name(name)
    assert btcpp_ignores("_autoremap") and not is_port_name("_autoremap")
    assert is_port_name("goal") and is_port_name("Goal") and is_port_name("x_1")
    assert not btcpp_ignores("goal") and btcpp_ignores("") and btcpp_ignores("1x")
