"""The explicit engine's small automata against Spot and the lasso evaluator.

``smtbt.ltl.rewrite.simplify`` must give an equivalent formula, and
``smtbt.ltl.tgba.state_automaton`` (rewritten, translated, normalized, reduced) and the TGBA
made from it (``smtbt.ltl.tgba.automaton``, what the explicit engine reads) must accept
exactly the words that the plain GPVW ``translate`` accepts, among words where at most one
exclusive atom (event) holds per position. Both are checked on seeded random formulas with
Spot's ``are_equivalent`` (our automata exported edge by edge) and, independently of Spot, on
random ultimately periodic words with the lasso evaluator.
"""

from __future__ import annotations

import itertools
import random

import pytest

from spot_oracle import buddy, spot, spot_text
from smtbt import logic as L
from smtbt.ltl.buchi import Buchi, translate
from smtbt.verify.lasso import evaluate
from smtbt.ltl.reduce import prune, simulation
from smtbt.verify.result import Lasso, Step
from smtbt.ltl.rewrite import eventual, simplify, universal
from smtbt.ltl.tgba import Tgba
from smtbt.ltl.tgba import automaton as tgba_automaton
from smtbt.ltl.tgba import state_automaton as automaton
from smtbt.syntax.ltl import parse_formula

ATOMS = ("a", "b", "c")
EXCLUSIVE = frozenset({"a", "b"})       # like two events: never together


def random_formula(rng: random.Random, depth: int) -> L.Formula:
    if depth == 0 or rng.random() < 0.2:
        r = rng.random()
        if r < 0.05:
            return L.Const(rng.random() < 0.5)
        return L.Atom(rng.choice(ATOMS))
    k = rng.randrange(10)
    if k < 4:
        return [L.Not, L.Next, L.Finally, L.Globally][k](random_formula(rng, depth - 1))
    op = ["&", "|", "->", "U", "R", "W"][k - 4]
    return L.Binary(op, random_formula(rng, depth - 1), random_formula(rng, depth - 1))


def formulas(seed: int, n: int) -> list[L.Formula]:
    rng = random.Random(seed)
    out = [parse_formula(t) for t in (
        "G F (a & F (b & F c))", "F G (!a | G (!b | G !c))", "G F a & G F b", "F G a | F G b",
        "!(G F (a & F b)) | !((!b & !c) U a)", "F (a & G F b)", "G (a | F G b)",
        "X G F a", "F G a & F G b", "G F a | G F b", "a U F b", "a R G b", "F (a | X F b)")]
    while len(out) < n:
        out.append(random_formula(rng, rng.randint(1, 5)))
    return out


# -- Spot ---------------------------------------------------------------------------------

def to_spot(aut: Buchi, bdict) -> spot.twa_graph:
    """Our state-labelled automaton as a Spot automaton: an edge into ``q`` reads ``q``'s
    literals and carries the acceptance sets ``q`` is in; a fresh initial state."""
    t = spot.make_twa_graph(bdict)
    var = {a: t.register_ap(a) for a in ATOMS}
    m = len(aut.acceptance)
    if m:
        t.set_generalized_buchi(m)
    else:
        t.set_acceptance(0, spot.acc_code.t())
    t.new_states(aut.size + 1)
    t.set_init_state(aut.size)

    def label(q: int):
        b = buddy.bddtrue
        for a in aut.pos[q]:
            b &= buddy.bdd_ithvar(var[a])
        for a in aut.neg[q]:
            b &= buddy.bdd_nithvar(var[a])
        return b

    def marks(q: int) -> list[int]:
        return [j for j, acc in enumerate(aut.acceptance) if q in acc]

    for q in aut.initial:
        t.new_edge(aut.size, q, label(q), marks(q))
    for q in range(aut.size):
        for r in aut.succ[q]:
            t.new_edge(q, r, label(r), marks(r))
    return t


def tgba_to_spot(aut: Tgba, bdict) -> spot.twa_graph:
    t = spot.make_twa_graph(bdict)
    var = {a: t.register_ap(a) for a in ATOMS}
    if aut.sets:
        t.set_generalized_buchi(aut.sets)
    else:
        t.set_acceptance(0, spot.acc_code.t())
    t.new_states(aut.size)
    t.set_init_state(aut.initial)
    for q in range(aut.size):
        for r, pos, neg, m in aut.edges[q]:
            b = buddy.bddtrue
            for a in pos:
                b &= buddy.bdd_ithvar(var[a])
            for a in neg:
                b &= buddy.bdd_nithvar(var[a])
            t.new_edge(q, r, b, [j for j in range(aut.sets) if m >> j & 1])
    return t


def _exclusive(bdict) -> spot.twa_graph:
    return spot.translate(spot.formula('G !("a" & "b")'), dict=bdict)


def test_rewriting_is_equivalent_by_spot():
    changed = 0
    for f in formulas(seed=7, n=400):
        g = simplify(f)
        assert L.is_literal(g) or g == L.nnf(g), L.to_text(g)         # stays in NNF
        assert spot.are_equivalent(spot.formula(spot_text(f)), spot.formula(spot_text(g))), \
            (L.to_text(f), L.to_text(g))
        changed += g != L.nnf(f)
    assert changed > 100          # the rules do fire


def test_classes_are_sound_by_spot():
    """``eventual(f)`` implies ``f == F f``, ``universal(f)`` implies ``f == G f``."""
    seen = [0, 0]
    for f in formulas(seed=8, n=300):
        g = simplify(f)
        s = spot.formula(spot_text(g))
        if eventual(g):
            seen[0] += 1
            assert spot.are_equivalent(s, spot.formula.F(s)), L.to_text(g)
        if universal(g):
            seen[1] += 1
            assert spot.are_equivalent(s, spot.formula.G(s)), L.to_text(g)
    assert min(seen) > 20


@pytest.mark.parametrize("exclusive", [frozenset(), EXCLUSIVE], ids=["free", "exclusive"])
def test_reduced_automata_accept_the_same_words_by_spot(exclusive):
    bdict = spot.make_bdd_dict()
    excl = _exclusive(bdict)
    smaller = 0
    for f in formulas(seed=9, n=300):
        big, small = translate(f, exclusive), automaton(f, exclusive)
        a, b = to_spot(big, bdict), to_spot(small, bdict)
        if exclusive:
            a, b = spot.product(a, excl), spot.product(b, excl)
        assert spot.are_equivalent(a, b), L.to_text(f)
        # and both are right about f itself (the oracle's own translation)
        ref = spot.translate(spot.formula(spot_text(f)), dict=bdict)
        assert spot.are_equivalent(b, spot.product(ref, excl) if exclusive else ref), \
            L.to_text(f)
        smaller += small.size < big.size
        tg = tgba_to_spot(tgba_automaton(f, exclusive), bdict)
        assert spot.are_equivalent(spot.product(tg, excl) if exclusive else tg, a), \
            L.to_text(f)
    assert smaller > 100


# -- the lasso evaluator (no Spot) ------------------------------------------------------------

def accepts(aut: Buchi, word: list[frozenset[str]], k: int) -> bool:
    """Does the automaton accept ``word[:k] word[k:]^omega``? (product with the lasso; a
    nontrivial SCC that meets every acceptance set)."""
    n = len(word)
    ok = lambda q, i: aut.pos[q] <= word[i] and not (aut.neg[q] & word[i])  # noqa: E731
    nxt = lambda i: i + 1 if i + 1 < n else k                                # noqa: E731
    nodes = {(q, 0) for q in aut.initial if ok(q, 0)}
    stack = list(nodes)
    while stack:
        q, i = stack.pop()
        for r in aut.succ[q]:
            if ok(r, nxt(i)) and (r, nxt(i)) not in nodes:
                nodes.add((r, nxt(i)))
                stack.append((r, nxt(i)))
    succ = {v: [(r, nxt(v[1])) for r in aut.succ[v[0]] if (r, nxt(v[1])) in nodes]
            for v in nodes}
    from smtbt.ltl.sccs import sccs
    for vs in sccs(sorted(nodes), lambda v: succ[v]):
        if len(vs) == 1 and vs[0] not in succ[vs[0]]:
            continue
        if all(any(q in acc for q, _ in vs) for acc in aut.acceptance):
            return True
    return False


def tgba_accepts(aut: Tgba, word: list[frozenset[str]], k: int) -> bool:
    """Does the TGBA accept ``word[:k] word[k:]^omega``? Nodes (state, position), an edge per
    automaton edge that reads the letter at that position; a nontrivial SCC whose inner edges
    carry every mark."""
    n = len(word)
    nxt = lambda i: i + 1 if i + 1 < n else k                                # noqa: E731
    edges = {}
    nodes = {(aut.initial, -1)}
    stack = list(nodes)
    while stack:
        q, i = stack.pop()
        j = 0 if i < 0 else nxt(i)
        out = edges[(q, i)] = [((r, j), m) for r, pos, neg, m in aut.edges[q]
                               if pos <= word[j] and not neg & word[j]]
        for w, _ in out:
            if w not in nodes:
                nodes.add(w)
                stack.append(w)
    from smtbt.ltl.sccs import sccs
    for comp in sccs(sorted(nodes), lambda v: [w for w, _ in edges[v]]):
        inner = set(comp)
        marks = 0
        loop = False
        for v in inner:
            for w, m in edges[v]:
                if w in inner:
                    loop = True
                    marks |= m
        if loop and marks == (1 << aut.sets) - 1:
            return True
    return False


def test_reduced_automata_agree_with_the_lasso_evaluator():
    rng = random.Random(11)
    letters = [frozenset(s) for r in range(len(ATOMS) + 1)
               for s in itertools.combinations(ATOMS, r) if not EXCLUSIVE <= set(s)]
    for f in formulas(seed=12, n=150):
        aut = automaton(f, EXCLUSIVE)
        for _ in range(20):
            n = rng.randint(1, 6)
            word = [rng.choice(letters) for _ in range(n)]
            k = rng.randrange(n)
            lasso = Lasso(tuple(Step("e", w, (), 1, False) for w in word[:k]),
                          tuple(Step("e", w, (), 1, False) for w in word[k:]))
            truth = evaluate(f, lasso)
            assert accepts(aut, word, k) == truth, (L.to_text(f), word, k)
            assert tgba_accepts(tgba_automaton(f, EXCLUSIVE), word, k) == truth, \
                (L.to_text(f), word, k)


def test_simulation_is_a_preorder_and_pruning_keeps_only_useful_states():
    for f in formulas(seed=13, n=80):
        aut = prune(translate(f, EXCLUSIVE))
        sim = simulation(aut)
        for q in range(aut.size):
            assert q in sim[q]
            for r in sim[q]:
                assert sim[r] <= sim[q]       # transitive: whoever simulates r simulates q
        # every kept state lies on an accepting run: pruning again changes nothing
        assert prune(aut) == aut


def test_patrol_in_order_automaton_is_small():
    """patrol2's spec over 7 positions (the issue's case): GPVW gives 156 states."""
    ps = [f"P{i}" for i in range(1, 8)]
    order = f"{ps[-1]}"
    for p in reversed(ps[:-1]):
        order = f"({p} & F {order})"
    text = [f"G F {order}"] + [f"({' & '.join('!' + q for q in ps[i + 1:])}) U {p}"
                               for i, p in enumerate(ps[:-1])]
    f = L.Not(parse_formula(" & ".join(f"({t})" for t in text)))
    assert translate(f, frozenset(ps)).size == 156
    assert automaton(f, frozenset(ps)).size <= 24
    assert tgba_automaton(f, frozenset(ps)).size <= 16      # Spot 2.13: 16 states
