"""Differential tests under the ``btcpp`` semantics: Spin, Spot and both engines agree.

Seeded random trees over the whole BT.CPP node library (:mod:`btcpp_gen`, the lockstep test's
trees) with random specs over their events, halts (``_h``) and ``idle`` included. Spin checks
the Promela export of the very system the engines read; Spot checks the system's runs as an
automaton. Every counterexample must pass the independent lasso judge.
"""

from __future__ import annotations

import itertools
import random

import pytest

from btcpp_gen import MISSION, random_spec, random_tree
from spin_oracle import require_spin, spin_verdicts
from spot_oracle import spot_holds
from smtbt import logic as L
from smtbt.errors import CompileError
from smtbt.compiler import compile_system
from smtbt.tree import to_text
from smtbt.verify import Options, Verdict, check
from smtbt.verify.lasso import confirm


CHUNKS = 4       # each long loop below runs as this many parametrized chunks (pytest-xdist)


def _pairs(seed: int, n_trees: int, per_tree: int, chunk: int = 0):
    """``n_trees / CHUNKS`` systems with ``per_tree`` random specs each: chunk ``chunk``'s
    share of the trees. Tree ``i`` is drawn from its own generator, so a chunk draws and
    compiles only its own trees; the ones the compiler refuses are passed over."""
    made = 0
    for i in itertools.count(chunk, CHUNKS):
        if made == n_trees // CHUNKS:
            return
        rng = random.Random(f"{seed}:{i}")
        tree = random_tree(rng, rng.randint(1, 4))
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        made += 1
        yield system, [random_spec(rng, tree) for _ in range(per_tree)]


def _verdict(system, formula, engine: str):
    """The engine's verdict, a counterexample confirmed by the lasso judge. The symbolic
    engine gets 5 s: a proof it has not found by then is an UNKNOWN the test allows (at 20 s
    one such pair cost 20 s and turned into no verdict either)."""
    r = check(system, formula, engine, Options(time_limit=5 if engine == "symbolic" else 20))
    if r.verdict is Verdict.VIOLATED:
        confirm(system, formula, r.counterexample)
    return r.verdict


@pytest.mark.spin
@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_promela_export_agrees_with_spin_and_spot(chunk: int):
    """300 pairs (60 trees x 5 claims, a quarter per chunk): explicit == Spin (on the Promela
    export) == Spot."""
    require_spin()
    n = held = 0
    for system, formulas in _pairs(seed=91, n_trees=60, per_tree=5, chunk=chunk):
        claims = {f"p{i}": f for i, f in enumerate(formulas)}
        spin = spin_verdicts(system, claims)
        for name, f in claims.items():
            e = _verdict(system, f, "explicit")
            assert e is not Verdict.UNKNOWN
            s = spot_holds(system, f)
            assert (e is Verdict.HOLDS) == s == spin[name], (
                to_text(system.tree), L.to_text(f), {"explicit": e, "spot": s, "spin": spin[name]})
            held += e is Verdict.HOLDS
            n += 1
    assert n == 300 // CHUNKS and 0 < held < n


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_engines_agree(chunk: int):
    """300 more pairs (a quarter per chunk): the symbolic engine never contradicts the
    explicit one, and decides most of them (it may say UNKNOWN where a proof is out of its
    reach, never a wrong verdict)."""
    n = decided = 0
    for system, formulas in _pairs(seed=17, n_trees=100, per_tree=3, chunk=chunk):
        for f in formulas:
            e = _verdict(system, f, "explicit")
            s = _verdict(system, f, "symbolic")
            assert e is not Verdict.UNKNOWN
            assert s in (e, Verdict.UNKNOWN), (to_text(system.tree), L.to_text(f), e, s)
            decided += s is not Verdict.UNKNOWN
            n += 1
    assert n == 300 // CHUNKS and decided >= 0.9 * n, decided
