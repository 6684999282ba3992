"""Spin agrees on nav2's nodes: 200 random (tree, spec) pairs whose trees use them.

The trees are ``btcpp_gen.random_tree(..., nav2=True)`` (nav2's controls and decorators mixed
with BT.CPP nodes and mission leaves), the specs ``btcpp_gen.random_spec`` (events, halts,
conditions, ``idle``). Spin checks the Promela export of the very system the explicit engine
reads, Spot the system's runs as an automaton; every counterexample must pass the lasso judge.
As in ``test_btcpp_differential``, this checks the engines and the export against each other,
not the node rules (``test_nav2_lockstep`` and ``test_nav2_scenarios`` do that).
"""

from __future__ import annotations

import random

import pytest

from btcpp_gen import MISSION, random_spec, random_tree
from nav2_reference import NAV2
from spin_oracle import require_spin, spin_verdicts
from spot_oracle import spot_holds
from smtbt import logic as L
from smtbt.errors import CompileError
from smtbt.system import compile_system
from smtbt.tree import Node, to_text
from smtbt.verify import Options, Verdict, check
from smtbt.verify.lasso import confirm


def _kinds(t):
    if isinstance(t, Node):
        yield t.kind
        for c in t.children:
            yield from _kinds(c)


def nav2_pairs(seed: int, n_trees: int, per_tree: int):
    """Trees that compile and use a nav2 node, each with ``per_tree`` random specs."""
    rng = random.Random(seed)
    made = 0
    while made < n_trees:
        tree = random_tree(rng, rng.randint(2, 4), nav2=True)
        if not any(k in NAV2 for k in _kinds(tree)):
            continue
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        made += 1
        yield system, [random_spec(rng, tree) for _ in range(per_tree)]


@pytest.mark.spin
@pytest.mark.slow
def test_nav2_trees_spin_agrees():
    """200 pairs (40 trees x 5 claims): explicit == Spin (on the Promela export) == Spot."""
    require_spin()
    n = held = 0
    kinds: set[str] = set()
    for system, formulas in nav2_pairs(seed=2026, n_trees=40, per_tree=5):
        kinds |= set(_kinds(system.tree)) & set(NAV2)
        claims = {f"p{i}": f for i, f in enumerate(formulas)}
        spin = spin_verdicts(system, claims)
        for name, f in claims.items():
            r = check(system, f, "explicit", Options(time_limit=20))
            assert r.verdict is not Verdict.UNKNOWN
            if r.verdict is Verdict.VIOLATED:
                confirm(system, f, r.counterexample)
            e = r.verdict is Verdict.HOLDS
            s = spot_holds(system, f)
            assert e == s == spin[name], (to_text(system.tree), L.to_text(f),
                                          {"explicit": e, "spot": s, "spin": spin[name]})
            held += e
            n += 1
    assert n == 200 and 0 < held < n
    assert len(kinds) >= 8, kinds    # most of nav2's nodes were drawn
