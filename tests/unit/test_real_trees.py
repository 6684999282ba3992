"""Real BehaviorTree.CPP trees: the 4.8.2 examples and BehaviorTree.ROS2 samples, verbatim.

``tests/corpus/real/INDEX.toml`` lists each XML file with its mission and the verdict expected
of each named spec under BT.CPP 4.8.2 (written from the examples' C++ and BT.CPP's sources,
and checked by running the trees in BT.CPP; see the corpus README). Each file either imports
and gets the expected verdicts from both engines, or is refused with one located line naming
what smtbt does not model (below: what, and why).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.compiler import compile_system
from smtbt.verify import Options, Verdict, check

ROOT = Path(__file__).parents[1] / "corpus" / "real"
INDEX = tomllib.loads((ROOT / "INDEX.toml").read_text())["tree"]

# Files smtbt refuses, with the reason it gives (each a located one-line error).
REFUSED = {
    # BT.CPP 4.8.2 does not register ManualSelector; smtbt models it, but not childless
    "btcpp/ex03_ncurses_manual_selector.xml": "<ManualSelector> has no children",
    "btcpp/ex03_sqlite_log.xml": "attribute _skipIf=",           # pre-conditions: not modelled
    "btcpp/t11_groot_howto.xml": "attribute _onSuccess=",        # post-conditions: not modelled
    # the mission models CheckBattery as the condition it is in C++; the file says <Action>
    "btcpp/test_files/Check.xml": "'CheckBattery' is a condition of mission",
    "btcpp/test_files/subtree_test.xml": "'CheckStatus' is neither",  # BT.CPP refuses it too
}


def _load(entry):
    m = load_mission(ROOT / entry["mission"])
    also = tuple(((ROOT / a).read_text(), str(ROOT / a)) for a in entry.get("also", []))
    path = ROOT / entry["xml"]
    tree = parse_xml(path.read_text(), str(path), m, entry.get("main"), also)
    return m, compile_system(m, tree, str(path))


@pytest.mark.parametrize("entry", INDEX, ids=[e["xml"] for e in INDEX])
def test_real_tree(entry):
    if entry["xml"] in REFUSED:
        with pytest.raises(SmtbtError) as e:
            _load(entry)
        text = str(e.value)
        assert REFUSED[entry["xml"]] in text and "\n" not in text, text
        assert e.value.line is not None, text
        return
    m, system = _load(entry)
    # XML -> smtbt -> XML keeps the tree, its ports, names and SubTree remappings
    from smtbt.export.btcpp_xml import to_xml
    assert parse_xml(to_xml(system), "back.xml", m) == system.tree
    named = dict(m.specs)
    assert entry.get("expect"), "every imported tree has expectations"
    for name, want in entry["expect"].items():
        formula = parse_spec(named[name], m)
        e = check(system, formula, "explicit")
        s = check(system, formula, "symbolic", Options(time_limit=20))
        assert e.verdict is not Verdict.UNKNOWN
        assert s.verdict in (e.verdict, Verdict.UNKNOWN), (name, e.verdict, s.verdict)
        if m.blackboard is None:
            # without a [blackboard] scripts are the environment's choice (t09's Precondition)
            want = entry.get("expect_abstract", {}).get(name, want)
        if want != "unknown":
            assert e.verdict.value == want, (entry["xml"], name, named[name])


def test_corpus_is_mostly_imported():
    imported = [e for e in INDEX if e["xml"] not in REFUSED]
    assert len(imported) >= 0.7 * len(INDEX), len(imported)


def test_named_spec_from_the_cli(capsys):
    from smtbt.cli import main
    xml = ROOT / "btcpp" / "t04_reactive_sequence_a.xml"
    mission = ROOT / "btcpp" / "t04_reactive_sequence_a.toml"
    assert main(["check", str(mission), "--bt", f"@{xml}", "--spec",
                 "@move-only-with-battery", "--engine", "explicit"]) == 1
    out = capsys.readouterr().out
    assert "G (MoveBase_r -> BatteryOK)" in out and "VIOLATED" in out
    reactive = ROOT / "btcpp" / "t04_reactive_sequence_b.xml"
    assert main(["check", str(ROOT / "btcpp" / "t04_reactive_sequence_b.toml"), "--bt",
                 f"@{reactive}", "--spec", "@move-only-with-battery"]) == 0
