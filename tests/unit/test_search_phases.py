"""The cover rule's case split on constant conditions (smtbt.search.constants) and the search's
paper-shaped part taken in turns with the whole grammar (smtbt.search.deepen, issue 21 item 5).

The soundness of the split against Spin is tests/reference/test_btcpp_grammar.py; alarm solved
under btcpp.grammar is tests/reference/test_btcpp_synth.py."""

from __future__ import annotations

from smtbt import logic as L
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.search import constants
from smtbt.search.grammar import inline, load_grammar, paper_shaped
from smtbt.search.options import SearchOptions
from smtbt.search.prune import required_nodes
from smtbt.search.synthesis import synthesize
from smtbt.syntax.ltl import parse_formula as parse_ltl
from smtbt.tree import Node, leaves, to_text

DOOR = """
semantics = "btcpp"
name = "door"
conditions = ["Locked", "Open", "Key"]
spec = "F Pass_s"
[init]
Open = false
[actions.Unlock]
requires = ["Key"]
results = ["!Locked"]
[actions.Push]
requires = ["!Locked"]
results = ["Open"]
[actions.Pass]
requires = ["Open"]
"""


def test_alarm_splits_on_alarm_and_blocks_the_other_task():
    m = load_mission("alarm").with_semantics("btcpp")
    assert constants.split_conditions(m) == ("Alarm",)
    cases = constants.cases(m)
    assert [c.initial_value("Alarm") for c in cases] == [False, True]
    const, blocked = constants.constants(cases[1])             # Alarm true
    assert const["Alarm"] is True and blocked == {"DoTaskB"}
    f = constants.specialise(parse_ltl("F (DoTaskA_s | DoTaskB_s) & G !Alarm_f"), cases[1])
    assert f == L.nnf(parse_ltl("F DoTaskA_s"))
    needs = required_nodes(m.spec, m, mission_leaves=True)
    assert {frozenset({n}) for n in ("DoTaskA", "GotoA", "DoTaskB", "GotoB", "Alarm")} <= \
        set(needs)


def test_a_condition_some_action_writes_is_neither_split_nor_constant():
    m = parse_mission(DOOR, "door.toml")
    # Key: free and written by no one: split; Locked: free but Unlock writes it: not split
    assert constants.split_conditions(m) == ("Key",)
    without_key = constants.cases(m)[0]
    assert without_key.initial_value("Key") is False
    const, blocked = constants.constants(without_key)
    # Key false for good blocks Unlock; Locked starts free, so Push and Pass may still run
    assert const == {"Key": False} and blocked == {"Unlock"}
    # Locked starting true: the chain to the fixpoint, and F Pass_s is false without the Key
    locked = parse_mission(DOOR.replace("Open = false", "Open = false\nLocked = true"),
                           "door.toml")
    const, blocked = constants.constants(constants.cases(locked)[0])
    assert const == {"Key": False, "Locked": True, "Open": False}
    assert blocked == {"Unlock", "Push", "Pass"}
    assert constants.specialise(locked.spec, constants.cases(locked)[0]) == L.FALSE
    # the case with the Key needs the chain Unlock, Push, Pass (backchained)
    assert set(required_nodes(locked.spec, locked, mission_leaves=True)) == {
        frozenset({n}) for n in ("Pass", "Push", "Unlock")}
    # on_failure literals count whatever the action's requirement
    fails = parse_mission(DOOR.replace('[actions.Pass]', '[actions.Pass]\non_failure = ["Key"]'),
                          "door.toml")
    assert constants.split_conditions(fails) == ()
    assert "Key" not in constants.constants(fails)[0]


def test_the_paper_semantics_keeps_its_cover_rule():
    m = load_mission("alarm")                                  # paper: no split
    assert required_nodes(m.spec, m) == required_nodes(m.spec, m, split=False)


def test_the_paper_shaped_part_of_btcpp_grammar_is_the_papers():
    m = load_mission("pickup").with_semantics("btcpp")
    core = paper_shaped(inline(load_grammar(m)))
    assert core is not None
    kinds = {p.rhs.kind for p in core.productions("Root") if isinstance(p.rhs, Node)}
    assert kinds == {"ReactiveSequence", "ReactiveFallback"}
    paper = inline(load_grammar(m, "grammars/paper.grammar"))
    assert len(core.productions("Root")) == len(paper.productions("Root"))
    assert paper_shaped(paper) is None                   # nothing to search first


def test_turns_keep_the_search_a_function_of_the_seed_and_answers_smallest():
    """charge under btcpp: the paper-shaped part's 3-leaf answer is held until the whole
    grammar has proved 2 leaves; the same seed gives the same tree and counters."""
    m = load_mission("charge").with_semantics("btcpp")
    runs = [synthesize(m, SearchOptions(seed=3, time_limit=60), check_answer=False)
            for _ in range(2)]
    a, b = runs
    assert a.found and to_text(a.tree) == to_text(b.tree)
    assert a.stats.as_dict() | {"verifier_seconds": 0} == \
        b.stats.as_dict() | {"verifier_seconds": 0}
    n = sum(1 for _ in leaves(a.tree))
    assert a.bound["proved_up_to"] == n - 1 == 2
    assert a.bound["phase"] in ("paper-shaped", "full")
    off = synthesize(m, SearchOptions(seed=3, time_limit=60, phases=False),
                     check_answer=False)
    assert "phase" not in off.bound and sum(1 for _ in leaves(off.tree)) == n
