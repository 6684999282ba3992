"""Spin agrees on nav2's nodes: 200 random (tree, spec) pairs whose trees use them.

The trees are ``btcpp_gen.random_tree(..., nav2=True)`` (nav2's controls and decorators mixed
with BT.CPP nodes and mission leaves), the specs ``btcpp_gen.random_spec`` (events, halts,
conditions, ``idle``). Spin checks the Promela export of the very system the explicit engine
reads, Spot the system's runs as an automaton; every counterexample must pass the lasso judge.
As in ``test_btcpp_differential``, this checks the engines and the export against each other,
not the node rules (``test_nav2_lockstep`` and ``test_nav2_scenarios`` do that).
"""

from __future__ import annotations

import itertools
import random
from dataclasses import replace

import pytest

from btcpp_gen import MISSION, random_spec, random_tree
from nav2_reference import NAV2
from spin_oracle import require_spin, spin_verdicts
from spot_oracle import spot_holds
from smtbt import logic as L
from smtbt.errors import CompileError
from smtbt.compiler import compile_system
from smtbt.tree import Node, to_text
from smtbt.verify import Options, Verdict, check
from smtbt.verify.lasso import confirm


def _kinds(t):
    if isinstance(t, Node):
        yield t.kind
        for c in t.children:
            yield from _kinds(c)


CHUNKS = 4        # the long comparison below runs as this many parametrized chunks


def _nav2_tree(seed: int, i: int):
    """Tree ``i`` of the sample ``seed`` and its generator: a tree with a nav2 node (drawn
    again until it has one), from its own generator so that a chunk draws only its own."""
    rng = random.Random(f"{seed}:{i}")
    while True:
        tree = random_tree(rng, rng.randint(2, 4), nav2=True)
        if any(k in NAV2 for k in _kinds(tree)):
            return rng, tree


def nav2_pairs(seed: int, n_trees: int, per_tree: int, chunk: int = 0, chunks: int = 1):
    """Trees that compile and use a nav2 node, each with ``per_tree`` random specs: chunk
    ``chunk`` of ``chunks``'s share, ``n_trees / chunks`` of them (the ones the compiler
    refuses are passed over)."""
    made = 0
    for i in itertools.count(chunk, chunks):
        if made == n_trees // chunks:
            return
        rng, tree = _nav2_tree(seed, i)
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        made += 1
        yield system, [random_spec(rng, tree) for _ in range(per_tree)]


def _agree(system, formulas, context: tuple = ()) -> list[bool]:
    """explicit == Spin (on the Promela export) == Spot on each formula, every counterexample
    confirmed; the verdicts (True: holds), in order."""
    claims = {f"p{i}": f for i, f in enumerate(formulas)}
    spin = spin_verdicts(system, claims)
    out = []
    for name, f in claims.items():
        r = check(system, f, "explicit", Options(time_limit=20))
        assert r.verdict is not Verdict.UNKNOWN
        if r.verdict is Verdict.VIOLATED:
            confirm(system, f, r.counterexample)
        e = r.verdict is Verdict.HOLDS
        s = spot_holds(system, f)
        assert e == s == spin[name], (*context, to_text(system.tree), L.to_text(f),
                                      {"explicit": e, "spot": s, "spin": spin[name]})
        out.append(e)
    return out


@pytest.mark.spin
@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_nav2_trees_spin_agrees(chunk: int):
    """200 pairs (40 trees x 5 claims, a quarter per chunk): explicit == Spin (on the Promela
    export) == Spot."""
    require_spin()
    n = held = 0
    for system, formulas in nav2_pairs(2026, 40, 5, chunk, CHUNKS):
        verdicts = _agree(system, formulas)
        held += sum(verdicts)
        n += len(verdicts)
    assert n == 200 // CHUNKS and 0 < held < n


def test_nav2_sample_draws_most_nodes():
    """The first 40 trees drawn for the comparison above have most of nav2's nodes."""
    kinds: set[str] = set()
    for i in range(40):
        kinds |= set(_kinds(_nav2_tree(2026, i)[1])) & set(NAV2)
    assert len(kinds) >= 8, kinds


# -- the root's events and the stop at completion (docs/semantics.md, btcpp readings 11, 12) --

ROOT_MISSIONS = {
    "root_events": replace(MISSION, root_events=True, _by_name={}),
    "stop": replace(MISSION, root_events=True, stop_on_completion=True, _by_name={}),
}


def root_spec(rng: random.Random, tree) -> L.Formula:
    """A random spec that names the root's events (and the tree's)."""
    r = L.Atom(rng.choice(["root_s", "root_f"]))
    a = random_spec(rng, tree)
    b = L.atoms(a)
    x = rng.choice(sorted(b, key=lambda t: t.name)) if b else L.Atom("idle")
    return rng.choice([L.Finally(r), L.Globally(L.Finally(r)), L.Finally(L.Globally(r)),
                       L.Globally(L.Implies(x, L.Finally(r))), L.Until(L.Not(r), x),
                       L.Or(a, L.Finally(r)), L.Implies(L.Globally(L.Finally(x)), L.Finally(r)),
                       L.Globally(L.Implies(r, L.Until(L.Not(x), L.Not(r))))])


@pytest.mark.spin
@pytest.mark.slow
@pytest.mark.parametrize("variant", sorted(ROOT_MISSIONS))
def test_root_events_spin_agrees(variant: str):
    """100 pairs per variant (20 trees x 5 claims naming root_s / root_f): explicit ==
    Spin == Spot; the root events are emitted, and with the stop every run that completes
    stays completed (``G (root_s -> G root_s)``, checked by the three)."""
    require_spin()
    mission = ROOT_MISSIONS[variant]
    rng = random.Random(7 if variant == "stop" else 8)
    n = held = 0
    emitted: set[str] = set()
    made = 0
    while made < 20:
        tree = random_tree(rng, rng.randint(2, 4), nav2=True)
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if len(system.transitions) > 1500:     # Spin's parser runs out of memory on the export
            continue
        made += 1
        emitted |= system.emitted & {"root_s", "root_f"}
        formulas = [root_spec(rng, tree) for _ in range(4)]
        formulas.append(L.Globally(L.Implies(L.Atom("root_s"), L.Globally(L.Atom("root_s")))))
        verdicts = _agree(system, formulas, (variant,))
        if variant == "stop":                   # the stutter: root_s is never left
            assert verdicts[4], to_text(system.tree)
        held += sum(verdicts)
        n += len(verdicts)
    assert n == 100 and 0 < held < n
    assert emitted == {"root_s", "root_f"}


@pytest.mark.spin
@pytest.mark.slow
def test_goal_readers_spin_agrees():
    """100 pairs (20 trees with goal readers x 5 claims, under [goal] with root events and
    the stop): explicit == Spin == Spot. The goal change is the transitions' own choice
    (a second copy of each tick-ending transition), which Spin and Spot read as any other."""
    from test_nav2_lockstep import GOAL_MISSION, _goal_drawn
    require_spin()
    mission = replace(GOAL_MISSION, root_events=True, stop_on_completion=True, _by_name={})
    rng = random.Random(11)
    n = held = made = 0
    for seed in itertools.count():
        if made == 20:
            break
        drawn = _goal_drawn(seed, 3)       # the lockstep test's trees with goal readers
        if drawn is None:
            continue
        tree = drawn[1]
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        made += 1
        formulas = [root_spec(rng, tree) for _ in range(2)] + [random_spec(rng, tree)
                                                                for _ in range(2)]
        formulas.append(L.Globally(L.Implies(L.Atom("GoalUpdated_s"),
                                             L.Finally(L.Atom("GlobalUpdatedGoal_s")))))
        verdicts = _agree(system, formulas)
        held += sum(verdicts)
        n += len(verdicts)
    assert n == 100 and 0 < held < n
