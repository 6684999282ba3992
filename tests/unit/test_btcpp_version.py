"""``btcpp_version`` (mission key) and ``--btcpp-version``: the BT.CPP release a robot runs.

A released version from 3.8.0 to 4.10.0 is kept in the semantics record (``Semantics.release``),
anything else is one located line, exit 2; the default stays 4.8.2. The node rules are the
release's for the modelled ones (``MODELLED_RELEASES``, part 2), else 4.8.2's, which a command
says on stderr.
"""

from __future__ import annotations

import pickle

import pytest

from btcpp_gen import MISSION_TEXT
from smtbt.cli import main
from smtbt.errors import MissionError
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.semantics import BTCPP, BTCPP_RELEASES, DEFAULT, PAPER

TREE = "(ReactiveFallback GoalUpdated (RoundRobin Spin Wait))"


def test_the_releases_are_the_tags_from_3_8_0_to_the_newest():
    assert BTCPP_RELEASES[0] == "3.8.0" and BTCPP_RELEASES[-1] == "4.10.0"
    assert "4.8.2" in BTCPP_RELEASES and "4.0.0" not in BTCPP_RELEASES  # 4.0.0 was never tagged
    key = [tuple(map(int, v.split("."))) for v in BTCPP_RELEASES]
    assert key == sorted(key) and len(set(key)) == len(key)


def test_the_default_is_4_8_2_and_models_itself():
    assert DEFAULT.runs_release == "4.8.2" and DEFAULT.models_release
    assert PAPER.runs_release is None


def test_a_release_is_kept_in_the_record():
    r = BTCPP.at_release("4.3.5")
    assert (r.release, r.runs_release, r.btcpp_version, r.models_release) == (
        "4.3.5", "4.3.5", "4.8.2", True)
    assert r.node_facts.release == "4.3.5"
    assert BTCPP.at_release("4.8.2").models_release
    other = BTCPP.at_release("4.5.0")
    assert not other.models_release and other.node_facts.release == "4.8.2"
    assert pickle.loads(pickle.dumps(r)) == r and r != BTCPP


@pytest.mark.parametrize("bad", ["4.3.9", "4.0.0", "3.7.0", "4.10", "v4.8.2", ""])
def test_an_unknown_release_is_one_line_with_the_range(bad: str):
    with pytest.raises(MissionError) as err:
        BTCPP.at_release(bad)
    msg = str(err.value)
    assert "\n" not in msg and "3.8.0 to 4.10.0" in msg and repr(bad) in msg


def test_the_paper_semantics_has_no_release():
    with pytest.raises(MissionError, match="key of the btcpp semantics"):
        PAPER.at_release("4.8.2")


def test_the_mission_key():
    m = parse_mission('btcpp_version = "3.8.7"\n' + MISSION_TEXT, "m.toml")
    assert m.btcpp_version == "3.8.7" and m.rules.runs_release == "3.8.7"
    assert parse_mission(MISSION_TEXT, "m.toml").rules.runs_release == "4.8.2"
    with pytest.raises(MissionError) as err:
        parse_mission('\n\nbtcpp_version = "4.3.9"\n' + MISSION_TEXT, "m.toml")
    e = err.value
    assert (e.source, e.line, e.column) == ("m.toml", 3, 17)  # at the value and "3.8.0 to 4.10.0" in e.message
    with pytest.raises(MissionError, match="'btcpp_version' must be a string"):
        parse_mission("btcpp_version = 4.3\n" + MISSION_TEXT, "m.toml")
    paper = MISSION_TEXT.replace('semantics = "btcpp"', 'semantics = "paper"')
    with pytest.raises(MissionError, match="key of the btcpp semantics") as err:
        parse_mission('btcpp_version = "4.8.2"\n' + paper.replace(
            "[actions.A]\nrunning_bound = 1\nmay_fail = true", "[actions.A]"), "m.toml")
    assert err.value.line == 1


def test_a_mission_for_a_release_cannot_go_paper():
    m = load_mission("nav2").with_btcpp_version("4.3.6")
    assert m.rules.release == "4.3.6"
    with pytest.raises(MissionError, match="key of the btcpp semantics"):
        m.with_semantics("paper")


def test_the_flag(capsys):
    code = main(["check", "nav2", "--bt", TREE, "--spec", "G !GoalUpdated_s",
                 "--btcpp-version", "4.3.9"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--btcpp-version" in err and "3.8.0 to 4.10.0" in err
    code = main(["check", "nav2", "--bt", TREE, "--spec", "G !GoalUpdated_s",
                 "--btcpp-version", "4.5.0"])
    out, err = capsys.readouterr()
    assert "BehaviorTree.CPP 4.5.0 with the node rules of 4.8.2" in err and "verdict:" in out
    assert len(err.strip().splitlines()) == 1 and "4.3.5, 4.3.6, 4.8.2, 4.10.0" in err
    # a modelled release: no line, and its own verdict (nav2 #6082; test_goal_updated_versions)
    code = main(["check", "nav2", "--bt", TREE, "--spec", "G !GoalUpdated_s",
                 "--btcpp-version", "4.3.5"])
    out, err = capsys.readouterr()
    assert "node rules" not in err and "verdict: VIOLATED" in out and code == 1
    for argv in ([], ["--btcpp-version", "4.8.2"]):
        main(["check", "nav2", "--bt", TREE, "--spec", "G !GoalUpdated_s", *argv])
        out, err = capsys.readouterr()
        assert "node rules" not in err and "verdict: HOLDS" in out


# -- the versioned node rules (part 2) ----------------------------------------------------

def test_releases_compare_as_numbers():
    from smtbt.semantics import release_key
    assert release_key("4.10.0") > release_key("4.3.5") > release_key("4.3.1")
    assert [v for v in BTCPP_RELEASES if release_key(v) >= release_key("4.9.0")] == [
        "4.9.0", "4.9.1", "4.10.0"]


def test_the_facts_of_the_modelled_releases():
    """The rows of docs/semantics.md's table, per release."""
    from smtbt.semantics import MODELLED_RELEASES, node_facts
    assert MODELLED_RELEASES == ("3.8.5", "3.8.6", "3.8.7", "4.3.5", "4.3.6", "4.8.2", "4.10.0")
    f = {v: node_facts(v) for v in MODELLED_RELEASES[3:]}
    assert [(x.reactive_sequence_halts, x.reactive_fallback_halts) for x in f.values()] == [
        ("before", "after"), ("before", "before"), ("other", "other"), ("other", "other")]
    assert [x.reactive_fallback_resets_on_failure for x in f.values()] == [False, True, True,
                                                                          True]
    assert [x.error_events for x in f.values()] == [("ReactiveSequence_error",)] * 2 + [()] * 2
    assert [x.sequence_with_memory_halt_keeps_index for x in f.values()] == [False, False,
                                                                            True, True]
    from dataclasses import replace
    assert replace(f["4.10.0"], release="4.8.2") == f["4.8.2"]   # nothing in between


def test_the_library_follows_the_release_and_comes_back():
    from smtbt.compiler import compile_system
    from smtbt.nodes import LIBRARY, use_release
    from smtbt.semantics import node_facts
    from smtbt.syntax.bt import parse_tree
    base = dict(LIBRARY)
    m = load_mission("nav2").with_btcpp_version("4.3.5")
    assert "ReactiveSequence_error" in m.events
    assert "ReactiveSequence_error" not in load_mission("nav2").events
    compile_system(m, parse_tree("(ReactiveSequence Spin Wait)"))
    changed = {n for n in base if LIBRARY[n] is not base[n]}
    assert changed == {"ReactiveSequence", "ReactiveFallback", "SequenceWithMemory",
                       "UnsetBlackboard", "WasEntryUpdated", "SkipUnlessUpdated",
                       "WaitValueUpdate"}      # the rules, and names 4.3.5 does not register
    use_release(node_facts("4.10.0"))          # the same rules as 4.8.2: the same entries
    assert all(LIBRARY[n] is base[n] for n in base)
    use_release(None)
    assert all(LIBRARY[n] is base[n] for n in base)


def test_a_release_rule_is_not_exported_to_py_trees(capsys):
    code = main(["export", "nav2", "--bt", "(ReactiveFallback Spin Wait)", "--format",
                 "pytrees", "--btcpp-version", "4.3.5"])
    out, err = capsys.readouterr()
    assert code == 2 and "no py_trees composite" in err and len(err.strip().splitlines()) == 1
    from smtbt.nodes import use_release
    use_release(None)


@pytest.mark.parametrize("tree,version,since", [
    ("(Sequence Spin UnsetBlackboard)", "4.3.5", "4.4.3"),
    ("(Sequence Spin (SkipUnlessUpdated entry=goal Wait))", "4.3.6", "4.6.0"),
    ("(Sequence Spin UnsetBlackboard)", "4.4.0", "4.4.3")])     # not modelled: names still
def test_a_node_the_release_does_not_register_is_one_located_line(capsys, tree, version,
                                                                   since):
    """src/bt_factory.cpp: UnsetBlackboard from ceb25a7f (4.4.3), the entry-updated nodes from
    ecd41b1c (4.6.0)."""
    code = main(["check", "nav2", "--bt", tree, "--spec", "G !Spin_s", "--btcpp-version",
                 version])
    out, err = capsys.readouterr()
    line = err.strip().splitlines()[-1]
    assert code == 2 and out == "" and line.startswith("smtbt: error: --bt:1:")
    assert f"registered from BT.CPP {since} on; {version} does not have it" in line
    assert main(["check", "nav2", "--bt", tree, "--spec", "G !Spin_s"]) in (0, 1)
    capsys.readouterr()
