"""Issue 20's messages still open after stop 26 ("Output that a roboticist cannot act on",
"Claims and messages that are wrong"): unknown node kinds, counterexample positions, method
names in the verdict line. Each test failed before its fix."""

from __future__ import annotations

from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.init_mission import skeleton_toml


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


# --- unknown node kinds: "did you mean", BT.CPP 3's names -----------------------------------

XML = ('<root BTCPP_format="4"><BehaviorTree ID="M">\n'
       '  <{kind}><GotoA/><GotoB/></{kind}>\n</BehaviorTree></root>\n')


@pytest.mark.parametrize("kind,says", [
    ("Sequenc", "unknown node 'Sequenc' (did you mean Sequence?)"),
    ("ReactivFallbak", "(did you mean ReactiveFallback?)"),
    ("SequenceStar", "BT.CPP 3's name; BT.CPP 4 calls it SequenceWithMemory"),
    ("FallbackStar", "BT.CPP 2's name; BT.CPP 3 and 4 call it Fallback"),
    ("RetryUntilSuccesful", "since 3.6.1; the node is RetryUntilSuccessful"),
    ("BlackboardCheckInt", "BT.CPP 3 only (removed in 4.0); in BT.CPP 4, a <Precondition"),
    ("SubTreePlus", "in BT.CPP 4, SubTree remaps its ports itself"),
    ("Frobnicate", "unknown node 'Frobnicate'; smtbt's nodes: docs/semantics.md"),
])
@pytest.mark.parametrize("form", ["sexpr", "xml"])
def test_an_unknown_kind_names_the_closest_or_the_bt_cpp_4_node(capsys, tmp_path, kind, says,
                                                                form):
    if form == "xml":
        path = tmp_path / "t.xml"
        path.write_text(XML.format(kind=kind))
        bt, where = f"@{path}", f"{path}:2:3: "
    else:
        bt, where = f"({kind} GotoA GotoB)", "--bt:1:1: "
    code, out, err = run(capsys, "check", "pickup", "--semantics", "btcpp", "--bt", bt)
    assert code == 2 and out == ""
    line = err.strip()
    assert "\n" not in line and where + "unknown node" in line, line
    assert says in line, line
    assert "supported:" not in line and "AsyncFallback" not in line    # not the whole library
    assert len(line.split(where, 1)[1]) < 200, line     # one line a terminal shows


def test_a_childless_bt_cpp_3_node_gets_the_hint_too(capsys):
    code, _, err = run(capsys, "check", "pickup", "--semantics", "btcpp", "--bt", "SequenceStar")
    assert code == 2 and "SequenceWithMemory" in err


def test_init_says_which_bt_cpp_4_node_an_old_name_is():
    toml = skeleton_toml(XML.format(kind="SequenceStar"), "t.xml")
    assert "[nodes.SequenceStar]" in toml
    assert "# SequenceStar is BT.CPP 3's name; BT.CPP 4 calls it SequenceWithMemory" in toml
