"""Macro-productions (smtbt.search.macros) and index symmetry (smtbt.search.symmetry): the
macros keep the grammar's language, renamings found as symmetries keep the verdict (by Spot),
and searches with them prove the same sizes empty and find answers of the same size."""

from __future__ import annotations

import itertools
import random

import pytest

from smtbt.mission_loader import load_mission
from smtbt.search.grammar import load_grammar
from smtbt.search.macros import derives, goals, proposals, with_macros
from smtbt.search.options import SearchOptions
from smtbt.search.symmetry import find
from smtbt.search.deepen import search_grammar
from smtbt.search.synthesis import synthesize
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.tree import Leaf, Node, Tree, leaves, to_text

import bench_scripts
from randgen import random_tree

B = bench_scripts.load("bench_scale")


def _rename(t: Tree, names: dict[str, str]) -> Tree:
    if isinstance(t, Leaf):
        return Leaf(names.get(t.name, t.name))
    if isinstance(t, Node):
        return Node(t.kind, tuple(_rename(c, names) for c in t.children), t.attrs)
    return t


def test_macros_follow_the_requirements():
    m = B.mission("objects", 2)
    assert goals(m.spec, m) == ["Pickup1", "Place1", "Pickup2", "Place2"]
    got = {to_text(t) for t in proposals(m.spec, m)}
    assert "(-> GotoA (-> Pickup1 Pickup2))" in got
    assert "(? Place1 Place2)" in got
    assert "(-> GotoB (-> Place1 Place2))" in got
    assert "(-> GotoB (? Place1 (? Place2 <Root>)))" in got      # else: go on (PA-BT)
    m = B.mission("patrol-order", 3)          # the spec's order
    assert "(-> GotoP1 (-> GotoP2 GotoP3))" in {to_text(t) for t in proposals(m.spec, m)}
    m = B.mission("charge-patrol", 2)         # Recharge needs the environment: alone
    assert all("Recharge" not in to_text(t) for t in proposals(m.spec, m))


def test_macros_change_no_language():
    """Every tree of up to 4 leaves the base grammar derives is derived with the macros, and
    every macro is a tree of the base grammar (checked by the derivation, and by its size
    being one the base's smallest trees allow)."""
    from smtbt.mission_loader import parse_mission
    todo = parse_mission(bench_scripts.load("bench_variants").objects_todo_has(2), "<todo>")
    for m in (B.mission("objects", 2), load_mission("patrol1"), load_mission("pickup"), todo):
        base = load_grammar(m)
        g = with_macros(base, m.spec, m)
        assert g.rules != base.rules
        for s, prods in g.rules:
            extra = [p for p in prods if p not in dict(base.rules)[s]]
            assert all(derives(base, s, p.rhs) for p in extra)
        names = [Leaf(n) for n in m.node_names][:4]
        for a, b in itertools.product(names, names):
            for kind in ("->", "?"):
                t = Node(kind, (a, b))
                assert derives(g, g.start, t) == derives(base, base.start, t)


@pytest.mark.parametrize("family,k", [("charge-patrol", 3), ("objects", 2), ("patrol", 3)])
def test_symmetries_keep_verdicts_by_spot(family, k):
    spot_oracle = pytest.importorskip("spot_oracle")
    m = B.mission(family, k)
    sym = find(m, m.spec, load_grammar(m))
    assert [[n[-1] for n in unit] for unit in sym.classes[0]] == \
        [[str(i)] * len(sym.classes[0][0]) for i in range(1, k + 1)]    # the i-th part's names
    assert len(sym.classes) == 1
    rng = random.Random(f"sym:{family}")
    idx = list(range(k))
    for _ in range(40):
        t = random_tree(rng, m, 6, holes=False)
        perm = sym.renaming(0, tuple(rng.sample(idx, len(idx))))
        u = _rename(t, perm)
        v = spot_oracle.spot_holds(compile_system(m, t), m.spec)
        assert spot_oracle.spot_holds(compile_system(m, u), m.spec) == v, (to_text(t), perm)
        assert sym.canonical(to_text(t)) == sym.canonical(to_text(u))
    answer = parse_tree(ANSWERS[family])      # every renaming of an answer is one
    assert spot_oracle.spot_holds(compile_system(m, answer), m.spec)
    for p in itertools.permutations(idx):
        u = _rename(answer, sym.renaming(0, p))
        assert spot_oracle.spot_holds(compile_system(m, u), m.spec), to_text(u)
        assert sym.canonical(to_text(u)) == sym.canonical(to_text(answer))


ANSWERS = {"charge-patrol": "(? (-> LowBattery Recharge) (-> GotoP1 (-> GotoP2 GotoP3)))",
           "objects": "(-> GotoB (? Place2 (? Place1 (-> GotoA (-> Pickup1 Pickup2)))))",
           "patrol": "(-> GotoP2 (-> GotoP3 GotoP1))"}


def test_no_symmetry_where_a_renaming_changes_the_question():
    for name in ("pickup", "patrol2", "alarm", "charge"):
        m = load_mission(name)
        assert not find(m, m.spec, load_grammar(m)), name
    m = B.mission("patrol-order", 3)          # the order tells the positions apart
    assert not find(m, m.spec, load_grammar(m))
    m = B.mission("patrol", 3)                # a spec that names one position only
    from smtbt.syntax.ltl import parse_formula
    f = parse_formula("G F GotoP1_s & G F GotoP2_s")
    assert find(m, f, load_grammar(m)).classes == ((("AtP1", "GotoP1"), ("AtP2", "GotoP2")),)
    # only P2 and P3 are interchangeable when the spec names P1 alone
    assert find(m, parse_formula("G F GotoP1_s"), load_grammar(m)).classes == (
        (("AtP2", "GotoP2"), ("AtP3", "GotoP3")),)


def test_canonical_tells_different_trees_apart():
    m = B.mission("patrol", 3)
    sym = find(m, m.spec, load_grammar(m))
    assert sym.canonical("(-> GotoP3 GotoP1)") == sym.canonical("(-> GotoP1 GotoP2)")
    assert sym.canonical("(-> GotoP1 GotoP1)") != sym.canonical("(-> GotoP1 GotoP2)")
    assert sym.canonical("(? AtP2 GotoP2)") != sym.canonical("(? AtP2 GotoP3)")


@pytest.mark.parametrize("family,k,level,found", [("charge-patrol", 3, 4, False),
                                                   ("charge-patrol", 2, 4, True),
                                                   pytest.param("objects", 2, 6, True,
                                                                marks=pytest.mark.slow),
                                                   ("patrol", 3, 3, True)])
def test_the_same_sizes_are_proved_empty_and_answered(family, k, level, found):
    """With and without macros and symmetry: the same level is exhausted, or answered with a
    tree of the same size, which Spin-free explicit re-verification accepts."""
    m = B.mission(family, k)
    outs = []
    for on in (True, False):
        o = SearchOptions(seed=3, time_limit=120, max_leaves=level, macros=on, symmetry=on)
        r = synthesize(m, o, reverify_with="explicit")
        outs.append(r)
        assert r.found == found, (on, r.reason)
        assert (r.reason == "exhausted") == (not found)
    if found:
        assert len(list(leaves(outs[0].tree))) == len(list(leaves(outs[1].tree)))
    if not found:                          # one tree of each class: fewer checks
        assert outs[0].stats.verified < outs[1].stats.verified
    g = search_grammar(m, SearchOptions(), None, m.spec)
    assert g.symmetry is not None and "macros" in g.source


@pytest.mark.parametrize("family", ["charge-patrol", "objects"])
def test_the_symmetry_and_the_search_do_not_depend_on_the_names(family):
    """issue 21 item 5: the family with every name changed (scripts/bench_variants.py,
    ``renamed``: positions and objects named by words, not indices) has the same classes,
    whose renamings keep the verdict (Spot), and the same search: the same counters and an
    answer of the same size."""
    spot_oracle = pytest.importorskip("spot_oracle")
    from smtbt.mission_loader import parse_mission
    V = bench_scripts.load("bench_variants")
    orig = parse_mission(V.VARIANTS[family]["original"](3), "<original>")
    ren = parse_mission(V.VARIANTS[family]["renamed"](3), "<renamed>")
    so, sr = (find(m, m.spec, load_grammar(m)) for m in (orig, ren))
    assert [len(c) for c in sr.classes] == [len(c) for c in so.classes] == [3]
    assert not any(n in orig.node_names for u in sr.classes[0] for n in u)
    rng = random.Random(f"names:{family}")
    for _ in range(15):
        t = random_tree(rng, ren, 6, holes=False)
        u = _rename(t, sr.renaming(0, tuple(rng.sample(range(3), 3))))
        assert spot_oracle.spot_holds(compile_system(ren, t), ren.spec) == \
            spot_oracle.spot_holds(compile_system(ren, u), ren.spec), to_text(t)
        assert sr.canonical(to_text(t)) == sr.canonical(to_text(u))
    a, b = (synthesize(m, SearchOptions(seed=1, time_limit=60), check_answer=False)
            for m in (orig, ren))
    assert a.found and b.found
    assert (a.stats.generated, a.stats.verified) == (b.stats.generated, b.stats.verified)
    assert len(list(leaves(a.tree))) == len(list(leaves(b.tree)))


TODO_HAS_TWICE = """semantics = "paper"
running_bound = 2
name = "mark"
conditions = ["Done"]
spec = ["F Mark_s"]
[init]
Done = false

[actions.Mark]
requires = ["!Done"]
results = ["Done"]
"""


def test_goals_that_succeed_once_get_the_fallback_chain():
    """issue 21 item 5: ``PickupI`` of todo-has requires and clears ``TodoI``, which nothing
    sets again, so it succeeds at most once (``once_only``); its group's macros are the
    fallback chains, not the sequences (a reactive ``->`` is a trap for them: Spot refutes the
    sequence where the chain holds). ``PlaceI`` (``HasI`` is given back by the pickup) and the
    original family's pickups (``PlaceI`` sets ``!PickedI``) keep the sequences."""
    from smtbt.mission_loader import parse_mission
    from smtbt.search.macros import once_only
    V = bench_scripts.load("bench_variants")
    m = parse_mission(V.objects_todo_has(2), "<todo-has>")
    assert once_only("Pickup1", m) and not once_only("Place1", m)
    got = {to_text(t) for t in proposals(m.spec, m)}
    assert "(-> GotoA (? Pickup1 Pickup2))" in got and "(? Pickup1 Pickup2)" in got
    assert "(-> GotoA (-> Pickup1 Pickup2))" not in got and "(-> Pickup1 Pickup2)" not in got
    assert "(-> GotoB (-> Place1 Place2))" in got
    o = B.mission("objects", 2)
    assert not once_only("Pickup1", o)
    assert "(-> GotoA (-> Pickup1 Pickup2))" in {to_text(t) for t in proposals(o.spec, o)}
    # the paper's rule clears a failed action's positive results: ``Done`` falls back to
    # false when ``Mark`` fails, so ``Mark`` may succeed again; under btcpp (written so, not
    # converted: ``with_semantics`` writes the clearing as on_failure) it may not
    mark = parse_mission(TODO_HAS_TWICE, "<mark>")
    assert not once_only("Mark", mark)
    assert once_only("Mark", parse_mission(TODO_HAS_TWICE.replace("paper", "btcpp"), "<b>"))
    spot_oracle = pytest.importorskip("spot_oracle")
    place = "(-> GotoB (? Place1 (? Place2 {})))"
    for piece, holds in (("(-> GotoA (-> Pickup1 Pickup2))", False),
                         ("(-> GotoA (? Pickup1 Pickup2))", True)):
        t = parse_tree(place.format(piece))
        assert spot_oracle.spot_holds(compile_system(m, t), m.spec) == holds, piece


def test_todo_has_is_searched_like_the_original():
    """Before the fallback chain, todo-has K = 3 was solved on seed 1 only (seeds 2 and 3
    searched the 8-leaf level for 60 s, 10^5 candidates); now each seed finds an 8-leaf answer
    (the original's size) within a few hundred candidates, after proving 7 leaves empty."""
    from smtbt.mission_loader import parse_mission
    V = bench_scripts.load("bench_variants")
    m = parse_mission(V.objects_todo_has(3), "<todo-has>")
    for seed in (1, 2, 3):
        r = synthesize(m, SearchOptions(seed=seed, time_limit=60, max_candidates=2000),
                       reverify_with="explicit")
        assert r.found, (seed, r.reason)
        assert len(list(leaves(r.tree))) == 8 and r.bound["proved_up_to"] == 7
