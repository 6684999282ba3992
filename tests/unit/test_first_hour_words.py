"""Issue 20's messages still open after stop 26 ("Output that a roboticist cannot act on",
"Claims and messages that are wrong"): unknown node kinds, counterexample positions, method
names in the verdict line. Each test failed before its fix."""

from __future__ import annotations

import re

import pytest

from smtbt.cli import main
from smtbt.init_mission import skeleton_toml
from smtbt.nodes.old_names import OLD_NAMES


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
    ("SequenceStar", "SequenceStar is BT.CPP 3's name; in 4.x it is SequenceWithMemory"),
    ("FallbackStar", "FallbackStar is BT.CPP 2's name; BT.CPP 3 and 4 call it Fallback"),
    ("RetryUntilSuccesful", "since 3.6.1; the node is RetryUntilSuccessful"),
    ("BlackboardCheckInt", "BT.CPP 3's node (removed in 4.0.1); in 4.x, a <Precondition"),
    ("SubTreePlus", "in 4.x, SubTree remaps its ports itself"),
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
    old = kind in OLD_NAMES           # an older BT.CPP's name: "X is BT.CPP 3's name; ..."
    assert "\n" not in line and where + (f"{kind} is" if old else "unknown node") in line, line
    assert says in line, line
    assert "supported:" not in line and "AsyncFallback" not in line    # not the whole library
    assert len(line.split(where, 1)[1]) < 200, line     # one line a terminal shows


def test_a_childless_bt_cpp_3_node_gets_the_hint_too(capsys):
    code, _, err = run(capsys, "check", "pickup", "--semantics", "btcpp", "--bt", "SequenceStar")
    assert code == 2 and "SequenceWithMemory" in err


def test_init_says_which_bt_cpp_4_node_an_old_name_is():
    toml = skeleton_toml(XML.format(kind="SequenceStar"), "t.xml")
    assert "[nodes.SequenceStar]" in toml
    assert "# SequenceStar is BT.CPP 3's name; in 4.x it is SequenceWithMemory" in toml


# --- the counterexample in ticks and events, not "positions 1-1" ----------------------------

def test_why_speaks_of_events_and_ticks_and_json_keeps_the_numbers(capsys):
    """A one-event prefix was "not in the prefix (positions 1-1)"."""
    import json
    argv = ["check", "pickup", "--bt", "(? Pickup GotoA)", "--spec", "F Place_s",
            "--engine", "explicit"]
    code, out, _ = run(capsys, *argv)
    assert code == 1
    why = next(ln for ln in out.splitlines() if ln.startswith("why: "))
    assert why == ("why: F Place_s fails: Place_s never holds: not in the first event "
                   "(Pickup_f in tick 1), nor in the loop after it, events 2 to 4 (ticks 1 to "
                   "3), which repeats forever")
    code, out, _ = run(capsys, *argv, "--json")
    reason = json.loads(out)["reason"]
    assert reason["positions"] == [] and "position" not in reason["text"]
    code, out, _ = run(capsys, "check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)",
                       "--spec", "G !Place_s", "--engine", "explicit", "--json")
    assert json.loads(out)["reason"]["positions"] == [4]


def test_a_loop_that_starts_inside_a_tick_claims_no_tick_it_is_not(capsys):
    """The loop starts after GotoB_s, inside tick 1: its first line is the rest of tick 1,
    its last one the first part of tick 2, which the loop's first line ends (it was "tick 1
    (cont.)" and a "tick 2" of three events that was not a whole tick)."""
    code, out, _ = run(capsys, "check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)",
                       "--spec", "G !Place_s", "--engine", "explicit")
    assert code == 1
    lines = [ln.strip() for ln in out.splitlines() if ln.startswith("  ")]
    assert lines == [
        "tick 1, first part: GotoA_s Pickup_s GotoB_s    [AtB, Picked]",
        "-- loop: from here on the run repeats forever --",
        "tick 1, rest:       Place_s    [AtB, Placed]",
        "tick 2, first part: GotoA_s Pickup_s GotoB_s    [AtB, Picked, Placed]",
        "-- back to the loop's start: its first line ends tick 2 --"]
    assert "(cont.)" not in out


# --- the verdict line says what was shown, not the method's name ----------------------------

METHODS = re.compile(r"\bbmc\b|product|kinduction|kliveness|scc|bound \d|automaton")


@pytest.mark.parametrize("engine,bt,spec,words,method", [
    ("explicit", "GotoA", "F GotoA_s", "HOLDS (explicit: all 3 states of the tree checked, ",
     "product"),
    ("symbolic", "GotoA", "G !GotoA_s", "VIOLATED (symbolic: found by trying runs of up to 1 "
     "event, ", "bmc"),
    ("symbolic", "Pickup", "G Pickup_f", "HOLDS (symbolic: proved by induction, ",
     "kinduction"),
])
def test_the_verdict_line_says_what_was_shown_in_words(capsys, engine, bt, spec, words,
                                                       method):
    import json
    argv = ["check", "pickup", "--bt", bt, "--spec", spec, "--engine", engine]
    code, out, _ = run(capsys, *argv)
    verdict = next(ln for ln in out.splitlines() if ln.startswith("verdict: "))
    assert verdict.startswith("verdict: " + words), verdict
    assert not METHODS.search(verdict), verdict
    code, out, _ = run(capsys, *argv, "--verbose")
    assert f"({engine}, {method}" in out
    code, out, _ = run(capsys, *argv, "--json")
    assert json.loads(out)["method"] == method


def test_an_undecided_check_says_why_in_words(capsys):
    from smtbt.result_text import reason_text
    said = reason_text("no counterexample up to bound 12 and no proof (kinduction: not "
                       "inductive up to k = 10; kliveness: spacer: canceled)")
    assert said == ("no counterexample of up to 12 events, and no proof found (--verbose "
                    "names the attempts)")
    assert reason_text("time limit reached at bound 1") == (
        "time limit reached, with no counterexample of up to 1 event")


# --- init declares the counts a tree reads from the blackboard ------------------------------

COUNTS = """<root BTCPP_format="4"><BehaviorTree ID="M">
  <Sequence>
    <SetCount n="{{n}}"/>
    <RetryUntilSuccessful num_attempts="{{n}}"><Try/></RetryUntilSuccessful>
    <Repeat num_cycles="{{k}}"><Ping/></Repeat>{extra}
  </Sequence>
</BehaviorTree>{model}</root>
"""
OUTPUT = '<TreeNodesModel><Action ID="SetCount"><output_port name="n"/></Action></TreeNodesModel>'
INPUT = '<TreeNodesModel><Action ID="SetCount"><input_port name="n"/></Action></TreeNodesModel>'


def _declared(toml: str) -> dict:
    import tomllib
    return tomllib.loads(toml)


@pytest.mark.parametrize("model,writes", [(OUTPUT, True), ("", True), (INPUT, False)])
def test_init_declares_counts_read_from_the_blackboard_and_check_decides(capsys, tmp_path,
                                                                         model, writes):
    xml = tmp_path / "t.xml"
    xml.write_text(COUNTS.format(extra="", model=model))
    toml = skeleton_toml(xml.read_text(), str(xml))
    data = _declared(toml)
    assert data["blackboard"] == {"n": {"type": "int", "min": -1, "max": 3},
                                  "k": {"type": "int", "min": -1, "max": 3}}
    assert "-1 (forever), 0 (the node returns at once) and 1 to 3" in toml
    # a port that may write the count writes any value of its domain when the action succeeds
    assert data["actions"]["SetCount"].get("outputs") == ({"n": "*"} if writes else None)
    mission = tmp_path / "m.toml"
    mission.write_text(toml)
    code, out, err = run(capsys, "check", str(mission), "--bt", f"@{xml}", "--engine",
                         "explicit")
    assert code in (0, 1) and "verdict:" in out, err


def test_a_count_a_script_also_names_is_left_to_the_user(capsys, tmp_path):
    """A script that assigns the count could leave the small domain: init declares nothing
    and says what to declare (inference's own reason)."""
    xml = tmp_path / "t.xml"
    xml.write_text(COUNTS.format(extra='<Script code="k := 2"/>', model=""))
    toml = skeleton_toml(xml.read_text(), str(xml))
    assert "blackboard" not in _declared(toml)
    assert "cannot infer the blackboard variable 'k': a Repeat reads its count from it" in \
        " ".join(ln.lstrip("# ") for ln in toml.splitlines())


def test_init_asks_did_you_mean_for_a_misspelt_library_node():
    toml = skeleton_toml(XML.format(kind="Sequenc"), "t.xml")
    said = " ".join(ln[2:] for ln in toml.splitlines() if ln.startswith("# "))
    assert "Sequenc (did you mean Sequence?): BT.CPP loads this tree only if the project " \
           "registers a node Sequenc" in said


# --- init declares script variables inference refuses, from the scripts' literals ----------

SKILL = """<root BTCPP_format="4"><BehaviorTree ID="M">
  <Sequence>
    <ForceSuccess>
      <HasParameter name="p" _onSuccess="msg := @msg" _onFailure="msg := 'none'"/>
    </ForceSuccess>
    <Say text="{msg}"/>
    <Say text="again" _skipIf="msg == 'quiet'"/>
  </Sequence>
</BehaviorTree></root>
"""


def test_init_declares_a_variable_a_pre_or_post_script_copies(capsys, tmp_path):
    """auto-apms' simple_skill_tree: ``msg := @msg`` (a copy) and a port that names msg made
    inference refuse it, and the tree's _onSuccess, _onFailure and _skipIf were refused
    without a [blackboard]."""
    xml = tmp_path / "t.xml"
    xml.write_text(SKILL)
    toml = skeleton_toml(SKILL, str(xml))
    assert _declared(toml)["blackboard"] == {
        "msg": {"type": "string", "values": ["none", "quiet", "(another value)"]}}
    assert "The application is assumed to write it before the first tick" in toml
    mission = tmp_path / "m.toml"
    mission.write_text(toml)
    code, out, err = run(capsys, "check", str(mission), "--bt", f"@{xml}")
    assert code in (0, 1) and "verdict:" in out, err


def test_init_guesses_no_domain_an_expression_would_leave(capsys):
    """``text := 'My name is ' + name`` (auto-apms' demo), ``n := n + 1``: no guess, and the
    scripts stay unmodelled with inference's reason."""
    for script in ("text := 'My name is ' + msg", "msg := msg + 1"):
        toml = skeleton_toml(SKILL.replace("msg := 'none'", script), "t.xml")
        assert "blackboard" not in _declared(toml)
        assert "# The tree's scripts are not modelled: cannot infer the blackboard variable" \
            in toml
