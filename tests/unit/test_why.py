"""Why a spec fails: the explanation names a conjunct the independent judge finds false, and
witness positions that really witness it."""

from __future__ import annotations

import random

import pytest

from catalog import compiled
from randgen import random_spec, random_tree
from smtbt import logic as L
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.compiler import compile_system
from smtbt.verify import Verdict, check
from smtbt.verify.lasso import evaluate, truth
from smtbt.verify.why import conjuncts, why


@pytest.mark.parametrize("mission,tree,spec,text", [
    ("pickup", "(-> GotoA Pickup GotoB Place)", "G !Place_s",
     "G !Place_s fails: Place_s holds at the fourth event (in tick 1)"),
    ("pickup", "(-> GotoA Pickup)", None,
     "F Place_s fails: Place_s never holds: the run repeats events 1 to 4 (ticks 1 to 2) "
     "forever"),
    ("pickup", "(-> GotoA Pickup GotoB Place)", "G (GotoA_s -> AtB)",
     "G (GotoA_s -> AtB) fails: GotoA_s holds at the first event (in tick 1) and AtB does not"),
])
def test_sentences(mission, tree, spec, text):
    m, system = compiled(mission, tree)
    f = parse_spec(spec, m) if spec else m.spec
    r = check(system, f, "explicit")
    assert why(f, r.counterexample).text == text


def test_the_livelock_is_explained():
    m = load_mission("patrol1").with_semantics("btcpp")
    from smtbt.syntax.bt import parse_tree
    system = compile_system(m, parse_tree("(-> GotoC (-> GotoB GotoA))"))
    r = check(system, m.spec, "symbolic")
    w = why(m.spec, r.counterexample)
    assert w.conjunct == parse_spec("G F GotoA_s", m)
    assert "GotoA_s never holds in the loop" in w.text


def test_explanations_are_true_of_the_lasso():
    """300 random violated pairs: the conjunct is false; a G p's witness falsifies p; a G F p
    or F p witness has no p where it says; positions lie inside the lasso."""
    rng = random.Random(5)
    seen = 0
    for name in ["pickup", "alarm", "charge", "patrol2"] * 100:
        m = load_mission(name)
        tree = random_tree(rng, m, max_leaves=6, holes=False)
        system = compile_system(m, tree)
        f = random_spec(rng, m, tree)
        r = check(system, f, "explicit")
        if r.verdict is not Verdict.VIOLATED:
            continue
        w = why(f, r.counterexample)
        lasso = r.counterexample
        n = len(lasso)
        assert w.conjunct in conjuncts(f) and not evaluate(w.conjunct, lasso)
        assert all(1 <= p <= n for p in w.positions)
        table = truth(lasso)
        sub = w.subformula
        if isinstance(sub, L.Globally) and L.is_propositional(sub.arg) and w.positions:
            assert not table(sub.arg)[w.positions[0] - 1]
        if isinstance(sub, L.Finally) and not w.positions and "never holds:" in w.text:
            assert not any(table(sub.arg))
        seen += 1
    assert seen > 100


def test_check_prints_and_json_carries_it(capsys):
    import json

    from smtbt.cli import main
    assert main(["check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)", "--spec",
                 "G !Place_s", "--engine", "explicit"]) == 1
    assert "why: G !Place_s fails: Place_s holds at the fourth event (in tick 1)" in capsys.readouterr().out
    main(["check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)", "--spec", "G !Place_s",
          "--engine", "explicit", "--json"])
    reason = json.loads(capsys.readouterr().out)["reason"]
    assert reason["conjunct"] == "G !Place_s" and reason["positions"] == [4]
