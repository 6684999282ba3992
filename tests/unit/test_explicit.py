"""The explicit engine on the catalog, with every counterexample confirmed by the lasso judge."""

import pytest

from catalog import cases
from smtbt.mission_loader import load_mission
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.verify import Options, Verdict, check
from smtbt.ltl.buchi import translate
from smtbt.verify.lasso import confirm, evaluate
from smtbt.verify.result import Lasso, Step

CASES = cases()


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_catalog(case):
    system, formula = case.load()
    r = check(system, formula, "explicit")
    assert r.verdict is (Verdict.HOLDS if case.holds else Verdict.VIOLATED)
    if not case.holds:
        confirm(system, formula, r.counterexample)
    assert r.stats["states"] > 0


def test_avoid_asks_for_a_hole_free_counterexample():
    m = load_mission("pickup")
    s = compile_system(m, parse_tree("(? Picked (-> GotoA <Root>))"))
    # A hole-free run would keep GotoA running forever, but it runs at most N = 2 ticks in a
    # row: no lasso avoids unknown, so the answer is "holds" (no such counterexample).
    r = check(s, m.spec, "explicit", Options(avoid=frozenset({"unknown"})))
    assert r.verdict is Verdict.HOLDS
    s2 = compile_system(m, parse_tree("(? GotoA <Root>)"))
    r2 = check(s2, m.spec, "explicit", Options(avoid=frozenset({"unknown"})))
    assert r2.verdict is Verdict.VIOLATED
    assert "unknown" not in sum(r2.counterexample.events(), [])


def test_limits_give_unknown_never_holds():
    m = load_mission("alarm")
    s = compile_system(m, parse_tree("(? (-> (-> GotoB (-> Alarm GotoA)) DoTaskA) DoTaskB)"))
    r = check(s, m.spec, "explicit", Options(max_states=10))
    assert r.verdict is Verdict.UNKNOWN and "max-states" in r.reason


def test_buchi_automata_agree_with_the_lasso_evaluator():
    """Words of one-letter lassos over two atoms: accepted iff the evaluator says true."""
    import itertools
    letters = [frozenset(), frozenset({"a"}), frozenset({"b"}), frozenset({"a", "b"})]
    formulas = ["a U b", "G F a", "F G a", "!(a U b)", "a R b", "X a", "G (a -> X b)",
                "a W b", "(a U b) & G !b"]
    for text in formulas:
        from smtbt.syntax.ltl import parse_formula
        f = parse_formula(text)
        aut = translate(f)
        for word in itertools.product(letters, repeat=3):
            for k in range(3):
                lasso = Lasso(tuple(Step("e", w, (), 1, False) for w in word[:k]),
                              tuple(Step("e", w, (), 1, False) for w in word[k:]))
                assert _accepts(aut, word, k) == evaluate(f, lasso), (text, word, k)


def _accepts(aut, word, k):
    """Does the automaton accept word[:k] word[k:]^omega? (product with the lasso, SCCs)."""
    n = len(word)
    ok = lambda q, i: aut.pos[q] <= word[i] and not (aut.neg[q] & word[i])
    nxt = lambda i: i + 1 if i + 1 < n else k
    start = {(q, 0) for q in aut.initial if ok(q, 0)}
    seen, stack = set(start), list(start)
    while stack:
        q, i = stack.pop()
        for r in aut.succ[q]:
            j = nxt(i)
            if ok(r, j) and (r, j) not in seen:
                seen.add((r, j))
                stack.append((r, j))
    import networkx as nx
    g = nx.DiGraph()
    g.add_nodes_from(seen)
    for q, i in seen:
        for r in aut.succ[q]:
            if (r, nxt(i)) in seen:
                g.add_edge((q, i), (r, nxt(i)))
    for comp in nx.strongly_connected_components(g):
        v = next(iter(comp))
        if len(comp) == 1 and not g.has_edge(v, v):
            continue
        if all(any(q in acc for q, _ in comp) for acc in aut.acceptance):
            return True
    return False


def test_enabled_transitions_by_bit_masks_are_the_filtered_ones():
    """A location with many transitions finds those a state's values allow by bit masks
    (explore._by_tests); they must be exactly the transitions whose tests pass, in table
    order, on every reachable state (random blackboard trees: a location of 183 and one of
    331 transitions testing counters and variables)."""
    from blackboard_gen import random_case
    from smtbt.compiler import compile_system
    from smtbt.explore import MASK_FROM, stepper
    checked = 0
    for seed in (14, 37):
        _, mission, tree = random_case(seed)
        st = stepper(compile_system(mission, tree))
        assert max(len(row) for row in st.table) >= MASK_FROM
        seen, todo = set(), list(st.initial())
        while todo and len(seen) < 1500:
            pc, _, vals, _ = s = todo.pop()
            want = tuple(f for f in st.table[pc]
                         if all(fn(vals[i], k) for i, fn, k in f.tests))
            assert st._enabled(pc, vals) == want
            checked += len(st.table[pc]) >= MASK_FROM
            for _, t in st.successors(s):
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
    assert checked > 100, checked
