"""Differential tests: the engines against Spot and Spin on seeded random (tree, spec)
pairs over the bundled missions and the test missions in ``tests/missions/`` (volatile
conditions; explicit ``on_running``/``on_failure`` with N = 3; unknown initial values with
N = 1). Every counterexample must pass the independent lasso judge.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from catalog import cases
from randgen import random_spec, random_tree
from spin_oracle import require_spin, spin_verdicts
from spot_oracle import spot_holds
from smtbt import logic as L
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.lasso import confirm

HERE = Path(__file__).parents[1]
MISSIONS = ("charge", "patrol1", "patrol2", "pickup", "alarm",
            *(str(p) for p in sorted((HERE / "missions").glob("*.toml"))))


def _holds(system, formula, engine: str = "explicit") -> bool:
    """The engine's verdict, which must be decided; a counterexample must pass the judge."""
    r = check(system, formula, engine)
    assert r.verdict is not Verdict.UNKNOWN, r.reason
    if r.verdict is Verdict.VIOLATED:
        confirm(system, formula, r.counterexample)
    return r.verdict is Verdict.HOLDS


CHUNKS = 4          # the Spin comparison below runs as this many parametrized chunks


def _pairs(seed: int, n_trees: int, specs_per_tree: int, allow_next: bool,
           chunk: int | None = None):
    """Seeded (mission, system, [formulas]) triples, missions in turn; with ``chunk``, only
    every ``CHUNKS``-th of them (the same triples: all are drawn, the chunk's compiled)."""
    rng = random.Random(seed)
    missions = [load_mission(m) for m in MISSIONS]
    for i in range(n_trees):
        m = missions[i % len(missions)]
        tree = random_tree(rng, m, max_leaves=9, holes=True)
        formulas = [random_spec(rng, m, tree, allow_next) for _ in range(specs_per_tree)]
        if chunk is None or i % CHUNKS == chunk:
            yield m, compile_system(m, tree), formulas


def test_spot_oracle_on_the_catalog():
    """The oracle itself gets the catalog's expected verdicts (X cases included)."""
    for c in cases():
        m = load_mission(c.mission)
        f = parse_spec(c.spec, m) if c.spec else m.spec
        assert spot_holds(compile_system(m, parse_tree(c.tree)), f) == c.holds, c.id


def test_test_missions_cover_the_features():
    ms = {load_mission(p).name: load_mission(p) for p in MISSIONS[5:]}
    assert any(m.volatile for m in ms.values())
    assert any(a.on_running or a.on_failure for m in ms.values() for a in m.actions)
    assert any(m.running_bound in (1, 3) and any(m.initial_value(c) is None
                                                 for c in m.conditions) for m in ms.values())


def test_explicit_agrees_with_spot():
    """~300 pairs, X allowed: explicit engine vs Spot's emptiness check."""
    n = 0
    verdicts = set()
    for m, system, formulas in _pairs(seed=2024, n_trees=100, specs_per_tree=3,
                                      allow_next=True):
        for f in formulas:
            e, s = _holds(system, f), spot_holds(system, f)
            assert e == s, (m.name, to_text(system.tree), L.to_text(f), e, s)
            verdicts.add(e)
            n += 1
    assert n == 300 and verdicts == {True, False}


@pytest.mark.spin
@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_engines_agree_with_spin_and_spot(chunk: int):
    """300 X-free pairs (a quarter per chunk), 5 claims per Spin model: explicit and symbolic
    vs Spin (pan on the exported model, Spin's own LTL translation) vs Spot; all four must
    agree."""
    require_spin()
    n = 0
    held = 0
    for m, system, formulas in _pairs(seed=77, n_trees=60, specs_per_tree=5, allow_next=False,
                                      chunk=chunk):
        claims = {f"p{i}": f for i, f in enumerate(formulas)}
        spin = spin_verdicts(system, claims)
        for name, f in claims.items():
            e, s = _holds(system, f), spot_holds(system, f)
            sym = _holds(system, f, "symbolic")
            assert e == sym == s == spin[name], (
                m.name, to_text(system.tree), L.to_text(f),
                {"explicit": e, "symbolic": sym, "spot": s, "spin": spin[name]})
            held += e
            n += 1
    assert n == 300 // CHUNKS and 0 < held < n
