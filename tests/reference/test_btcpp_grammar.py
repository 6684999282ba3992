"""grammars/btcpp.grammar: its format (kinds and ports checked against the node library), and
the soundness of the search's rewrites under ``btcpp``, checked in the real BT.CPP.

Each rewrite the search relies on (:mod:`smtbt.search.space`: dropping what no run ticks,
flattening same-kind nesting; :mod:`smtbt.search.prune`: the stutter rule, dead holes) is
applied to random trees of ``btcpp.grammar``; the original and the rewritten tree are then
ticked side by side in BehaviorTree.CPP (``behaviortreepy``) with the same seeded environment,
and their leaf events must be the same (for the stutter rule: the same once a condition event
repeated within a tick is dropped). The search against size-ordered enumeration is in
``tests/reference/test_btcpp_grammar_search.py``.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from btcpp_gen import tick_events
from btcpp_harness import RandomChooser, models_from_mission, run_tree
from smtbt.cli import main
from smtbt.errors import SyntaxError_
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.search.grammar import (grammar_kinds, inline, load_grammar, parse_grammar)
from smtbt.search.prune import live_holes, stutter_duplicate
from smtbt.search.space import ASSOCIATIVE, complete_minimally, drop_unreachable, flatten
from smtbt.runs import first_mismatch
from smtbt.compiler import compile_system
from smtbt.tree import Hole, Leaf, Node, Tree, holes, leaves, to_text

ROOT = Path(__file__).resolve().parents[2]
MISSION = """
semantics = "btcpp"
name = "rw"
conditions = ["Ready", "Done"]
volatile = ["Ready"]
spec = "G F Go_s"

[actions.Go]                # never fails
running_bound = 1
results = ["Done"]

[actions.Try]               # may fail
running_bound = 1
may_fail = true
results = ["Done"]

[actions.Use]               # fails unless Ready
running_bound = 0
requires = ["Ready"]
results = ["!Done"]
"""


def rw_mission():
    return parse_mission(MISSION, "rw.toml")


# -- the format ------------------------------------------------------------------------------
def test_btcpp_missions_get_the_btcpp_grammar_and_paper_missions_the_papers():
    paper = load_mission("pickup")
    assert load_grammar(paper).source == "grammars/paper.grammar"
    g = load_grammar(paper.with_semantics("btcpp"))
    assert g.source == "grammars/btcpp.grammar"
    kinds = {p.rhs.kind for p in g.productions("Root") if isinstance(p.rhs, Node)}
    assert kinds == {"Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback", "Parallel",
                     "Inverter", "ForceSuccess", "ForceFailure", "RetryUntilSuccessful"}
    retry = [to_text(p.rhs) for p in g.productions("Root")
             if isinstance(p.rhs, Node) and p.rhs.kind == "RetryUntilSuccessful"]
    assert retry == ["(RetryUntilSuccessful num_attempts=3 <A>)",
                     "(RetryUntilSuccessful num_attempts=-1 <A>)"]
    # inlining keeps the ports
    gi = inline(g)
    assert "(RetryUntilSuccessful num_attempts=3 Pickup)" in {
        to_text(p.rhs) for p in gi.productions("Root")}


def test_grammar_kinds_is_the_node_library_minus_subtree():
    assert grammar_kinds("paper") == {"->", "?"}
    k = grammar_kinds("btcpp")
    assert {"->", "?", "Sequence", "Parallel", "RetryUntilSuccessful", "Inverter"} <= k
    assert "SubTree" not in k and "AlwaysSuccess" not in k


def test_every_library_kind_and_port_of_the_btcpp_grammar_compiles():
    """Each production's term, completed, compiles in smtbt and is accepted by BT.CPP."""
    pytest.importorskip("behaviortreepy")
    m = rw_mission()
    g = load_grammar(m)
    for p in g.productions("Root"):
        t = complete_minimally(p.rhs, g)
        system = compile_system(m, t)
        run = run_tree(to_xml(system), models_from_mission(m), list(m.conditions),
                       {"Ready": True, "Done": False}, ["Ready"], RandomChooser(random.Random(1)),
                       5)
        assert len(run.ticks) == 5


BAD = [
    ("Root ::= (Sequense Root A) | A\nA ::= @actions", "1:11",
     "unknown node kind 'Sequense' (did you mean Sequence?)"),
    ("Root ::= (RetryUntilSuccessful attempts=3 A) | A\nA ::= @actions", "1:32",
     "RetryUntilSuccessful: unknown port 'attempts'"),
    ("Root ::= (RetryUntilSuccessful num_attempts=x A) | A\nA ::= @actions", "1:32",
     "'x' is not an integer"),
    ("Root ::= (RetryUntilSuccessful num_attempts=-2 A) | A\nA ::= @actions", "1:32",
     "below -1"),
    ("Root ::= A\n  | (RetryUntilSuccessful A)\nA ::= @actions", "2:6",
     "RetryUntilSuccessful needs the port 'num_attempts'"),
    ("Root ::= (Inverter A A) | A\nA ::= @actions", "1:11", "Inverter needs exactly 1"),
    ("Root ::= (Parallel success_count=3 Root Root) | A\nA ::= @actions", "1:11", "Parallel"),
    ("Root ::= (Sequence num_attempts=3 A A) | A\nA ::= @actions", "1:20",
     "Sequence: unknown port 'num_attempts' (its ports: none)"),
    ("Root ::= (SubTree ID=x A) | A\nA ::= @actions", "1:11", "unknown node kind 'SubTree'"),
    ("Root ::= (Inverter Root) | A\nA ::= @actions", "1:1", "derives itself without adding"),
    ("Root ::= (-> Root Root) | D\nD ::= (ForceSuccess E)\nE ::= (Inverter D) | A\n"
     "A ::= @actions", "2:1", "'D' derives itself"),
]


@pytest.mark.parametrize("text, where, message", BAD)
def test_bad_kinds_and_ports_are_located_one_liners(text, where, message):
    m = rw_mission()
    with pytest.raises(SyntaxError_) as e:
        parse_grammar(text, m, "bad.grammar")
    s = str(e.value)
    assert s.startswith(f"bad.grammar:{where}:"), s
    assert message in s and "\n" not in s


def test_a_btcpp_grammar_is_refused_for_a_paper_mission(capsys, tmp_path):
    with pytest.raises(SyntaxError_) as e:
        load_grammar(load_mission("pickup"), "grammars/btcpp.grammar")
    assert "paper semantics, which knows only -> and ?" in str(e.value)
    assert str(e.value).startswith("grammars/btcpp.grammar:")
    assert main(["synth", "pickup", "--grammar", str(ROOT / "grammars" / "btcpp.grammar")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "knows only -> and ?" in err
    # ... and the paper's kinds keep working under btcpp (ReactiveSequence/ReactiveFallback)
    g = parse_grammar("Root ::= (-> A Root) | A\nA ::= @actions", rw_mission())
    assert [to_text(p.rhs) for p in inline(g).productions("Root")][:1] == ["(-> Go <Root>)"]


# -- random trees of the grammar -------------------------------------------------------------
def derive(rng: random.Random, g, symbol: str, depth: int, hole_p: float = 0.0) -> Tree:
    """A random derivation from ``symbol``; below ``depth`` the smallest productions."""
    if hole_p and depth < 3 and rng.random() < hole_p:
        return Hole(symbol)
    prods = g.productions(symbol)
    p = rng.choice(prods) if depth > 0 else g.smallest(symbol)

    def fill(t: Tree) -> Tree:
        if isinstance(t, Hole):
            return derive(rng, g, t.symbol, depth - 1, hole_p)
        if isinstance(t, Node):
            return Node(t.kind, tuple(fill(c) for c in t.children), t.attrs)
        return t
    return fill(p.rhs)


def btcpp_trace(m, tree: Tree, seed: int, ticks: int = 40) -> list[str]:
    """The leaf events of ``tree`` in BT.CPP under a seeded environment (tick ends marked)."""
    system = compile_system(m, tree)
    rng = random.Random(seed)
    init = {"Ready": rng.random() < 0.5, "Done": rng.random() < 0.5}
    run = run_tree(to_xml(system), models_from_mission(m), list(m.conditions), init,
                   list(m.volatile), RandomChooser(rng), ticks)
    events, ends = tick_events(t.events for t in run.ticks)
    assert first_mismatch(system, events, ends) is None, to_text(tree)  # a run of the system
    return [e + ("|" if end else "") for e, end in zip(events, ends)]


def _trees(n: int, seed: int, hole_p: float = 0.0) -> list[Tree]:
    m = rw_mission()
    g = inline(load_grammar(m))
    rng = random.Random(seed)
    return [derive(rng, g, "Root", rng.randint(1, 4), hole_p) for _ in range(n)]


def test_dropping_unreachable_children_keeps_the_btcpp_behaviour():
    pytest.importorskip("behaviortreepy")
    m = rw_mission()
    changed = 0
    for t in _trees(400, 7):
        d = drop_unreachable(t, m)
        if d == t:
            continue
        changed += 1
        for seed in range(3):
            assert btcpp_trace(m, t, seed) == btcpp_trace(m, d, seed), (to_text(t), to_text(d))
    assert changed >= 25


def test_flattening_same_kind_nesting_keeps_the_btcpp_behaviour():
    """``(Sequence a (Sequence b c))`` is ``(Sequence a b c)`` for each of the four
    Sequence/Fallback kinds (memory and reactive), halts included; mixes are not merged."""
    pytest.importorskip("behaviortreepy")
    m = rw_mission()
    changed = kinds = 0
    seen_kinds = set()
    for t in _trees(1500, 11):
        f = flatten(t)
        if f == t:
            continue
        changed += 1
        seen_kinds |= {x.kind for x in _nodes(t) if x.kind in ASSOCIATIVE}
        for seed in range(3):
            assert btcpp_trace(m, t, seed) == btcpp_trace(m, f, seed), (to_text(t), to_text(f))
    kinds = len(seen_kinds)
    assert changed >= 30 and kinds == 4


def test_flatten_merges_only_associative_same_kinds():
    a, b, c = Leaf("Go"), Leaf("Try"), Leaf("Use")
    inv = Node("Inverter", (Node("Inverter", (Leaf("Ready"),)),))
    assert flatten(inv) == inv
    par = Node("Parallel", (a, Node("Parallel", (b, c), (("success_count", "1"),))),
               (("success_count", "1"),))
    assert flatten(par) == par
    mix = Node("Sequence", (a, Node("ReactiveSequence", (b, c))))
    assert flatten(mix) == mix
    assert flatten(Node("Fallback", (a, Node("Fallback", (b, c))))) == Node("Fallback", (a, b, c))


def _nodes(t: Tree):
    if isinstance(t, Node):
        yield t
        for c in t.children:
            yield from _nodes(c)


def _collapse(trace: list[str], conditions) -> list[str]:
    """Drop a condition event that repeats the one before it within the same tick."""
    out: list[str] = []
    for e in trace:
        if out and e == out[-1].rstrip("|") and not out[-1].endswith("|") and \
                e.rstrip("|").rsplit("_", 1)[0] in conditions:
            out[-1] = e                      # keep the later one's tick end
            continue
        out.append(e)
    return out


def test_stutter_rule_smaller_tree_is_stutter_equivalent_in_btcpp():
    """``(K c (K c R))`` against ``(K c R)`` for the four kinds the rule accepts."""
    pytest.importorskip("behaviortreepy")
    m = rw_mission()
    conds = frozenset(m.conditions)
    rng = random.Random(5)
    for r in _trees(40, 13):
        for kind in ("Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback"):
            c = Leaf(rng.choice(m.conditions))
            big = Node(kind, (c, Node(kind, (c, r))))
            small = Node(kind, (c, r))
            assert stutter_duplicate(big, conds)
            for seed in range(2):
                assert _collapse(btcpp_trace(m, big, seed), conds) == \
                    _collapse(btcpp_trace(m, small, seed), conds), to_text(big)
    par = Node("Parallel", (Leaf("Ready"), Leaf("Ready")),
               (("success_count", "1"), ("failure_count", "1")))
    assert not stutter_duplicate(par, conds)        # a Parallel counts its children


def test_dead_holes_stay_dead_with_halts_in_btcpp():
    """A candidate whose holes the abstract interpretation calls dead behaves, in BT.CPP, the
    same whatever fills them (running actions, retries, reactive nodes that halt)."""
    pytest.importorskip("behaviortreepy")
    m = rw_mission()
    g = inline(load_grammar(m))
    rng = random.Random(3)
    determined = 0
    binary = [p.rhs for p in g.productions("Root")
              if isinstance(p.rhs, Node) and p.rhs.children[0] == Hole("Root")]
    for t in _candidates(rng, g, binary, 600):
        if not holes(t) or live_holes(compile_system(m, t)):
            continue
        determined += 1
        minimal = complete_minimally(t, g)
        fills = [_fill(rng, g, t) for _ in range(2)]
        for seed in range(2):
            want = btcpp_trace(m, minimal, seed)
            for f in fills:
                assert btcpp_trace(m, f, seed) == want, (to_text(t), to_text(f))
    assert determined >= 15


def _candidates(rng: random.Random, g, binary: list[Node], n: int) -> list[Tree]:
    """Trees with holes: ``(K x <Root>)``, ``(K <Root> x)`` and such nested in another node."""
    out = []
    for _ in range(n):
        k = rng.choice(binary)
        x = derive(rng, g, "Root", rng.randint(1, 3))
        kids = (x, Hole("Root")) if rng.random() < 0.8 else (Hole("Root"), x)
        t: Tree = Node(k.kind, kids, k.attrs)
        if rng.random() < 0.5:
            k2 = rng.choice(binary)
            y = derive(rng, g, "Root", 2)
            t = Node(k2.kind, (t, y) if rng.random() < 0.5 else (y, t), k2.attrs)
        out.append(t)
    return out


def _fill(rng: random.Random, g, t: Tree) -> Tree:
    if isinstance(t, Hole):
        return derive(rng, g, t.symbol, 3)
    if isinstance(t, Node):
        return Node(t.kind, tuple(_fill(rng, g, c) for c in t.children), t.attrs)
    return t


def test_ports_survive_the_rewrites():
    m = rw_mission()
    t = Node("ReactiveSequence", (Node("RetryUntilSuccessful", (Leaf("Try"),),
                                       (("num_attempts", "3"),)), Hole("Root")))
    assert "num_attempts=3" in to_text(flatten(t))
    assert "num_attempts=3" in to_text(drop_unreachable(t, m))
    g = load_grammar(m)
    assert "num_attempts=3" in to_text(complete_minimally(t, g))
    # a Retry of a child that never fails is the child; of one that may fail, it stays
    assert drop_unreachable(Node("RetryUntilSuccessful", (Leaf("Go"),),
                                 (("num_attempts", "3"),)), m) == Leaf("Go")
    assert sum(1 for x in leaves(drop_unreachable(t, m)) if isinstance(x, Hole)) == 1


@pytest.mark.parametrize("name", ["alarm", "pickup", "grasp"])
def test_cover_rule_under_btcpp_only_rejects_violating_trees(name):
    """Backchaining (also through ``F (DoTaskA_s | DoTaskB_s)``) on the trees of the grammar:
    every tree of btcpp.grammar it rejects violates the spec."""
    from smtbt.search.prune import missing_nodes, required_nodes
    from smtbt.verify import Verdict, check
    m = load_mission(name).with_semantics("btcpp")
    required = required_nodes(m.spec, m, mission_leaves=True)
    g = inline(load_grammar(m))
    rng = random.Random(2)
    rejected = 0
    for _ in range(150):
        t = derive(rng, g, "Root", rng.randint(1, 4))
        if missing_nodes(t, required) > 0:
            rejected += 1
            assert check(compile_system(m, t), m.spec).verdict is Verdict.VIOLATED, to_text(t)
    assert rejected > 30
    if name == "alarm":          # the disjunction's achievers: GotoA or GotoB; with the split
        assert frozenset({"GotoA", "GotoB"}) in required_nodes(m.spec, m, True, split=False)
        assert {frozenset({n}) for n in ALARM_NEEDS} <= set(required)


ALARM_NEEDS = ("DoTaskA", "GotoA", "DoTaskB", "GotoB", "Alarm")


def test_split_on_a_constant_condition_only_rejects_trees_spin_refutes():
    """alarm's Alarm starts free and nothing changes it: the cover rule splits on its value
    (smtbt.search.constants; with Alarm true DoTaskB is blocked, with it false DoTaskA), so
    every answer needs all five of ALARM_NEEDS. Trees of btcpp.grammar that the rule without
    the split accepts and the split rejects violate the spec, for Spin."""
    from smtbt.search.prune import missing_nodes, required_nodes
    from spin_oracle import spin_available, spin_verdicts
    if not spin_available():
        pytest.skip("spin not installed")
    m = load_mission("alarm").with_semantics("btcpp")
    split = required_nodes(m.spec, m, mission_leaves=True)
    plain = required_nodes(m.spec, m, mission_leaves=True, split=False)
    g = inline(load_grammar(m))
    rng = random.Random(7)
    picked: list[Tree] = []
    for _ in range(3000):
        t = derive(rng, g, "Root", rng.randint(2, 4))
        if missing_nodes(t, plain) == 0 and missing_nodes(t, split) > 0 and \
                sum(1 for _ in leaves(t)) >= 4 and t not in picked:
            picked.append(t)
        if len(picked) == 6:
            break
    assert len(picked) == 6
    for t in picked:
        assert spin_verdicts(compile_system(m, t), {"p": m.spec}) == {"p": False}, to_text(t)
    from smtbt.syntax.bt import parse_tree     # and an answer, which has the five, holds
    answer = parse_tree("(? (-> (? DoTaskA (? Alarm DoTaskB)) GotoA) GotoB)")
    assert missing_nodes(answer, split) == 0
    assert spin_verdicts(compile_system(m, answer), {"p": m.spec}) == {"p": True}


def test_reactive_form_keeps_the_btcpp_behaviour():
    """A memory Sequence/Fallback of never-running children (conditions, synchronous actions,
    their Inverter/Force*) behaves as its reactive form, in BT.CPP; a racing Parallel whose
    first child never runs is that child (checked with the drop test above)."""
    pytest.importorskip("behaviortreepy")
    from smtbt.search.space import reactive_form
    m = rw_mission()
    changed = 0
    for t in _trees(1500, 23):
        r = reactive_form(t, m)
        if r == t:
            continue
        changed += 1
        for seed in range(3):
            assert btcpp_trace(m, t, seed) == btcpp_trace(m, r, seed), (to_text(t), to_text(r))
    assert changed >= 15
    par = Node("Parallel", (Leaf("Use"), Leaf("Go")), (("success_count", "1"),
                                                       ("failure_count", "1")))
    assert drop_unreachable(par, m) == Leaf("Use")
    par2 = Node("Parallel", (Leaf("Go"), Leaf("Use")), par.attrs)
    assert drop_unreachable(par2, m) == par2            # Go may run: Use is ticked too
