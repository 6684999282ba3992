"""SCC induction: deep proofs, resuming with more depth, giving up on a pumpable cycle."""

from __future__ import annotations

import random

import networkx as nx
import pytest

from randgen import random_spec, random_tree
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.verify import Options, Verdict, check
from smtbt.verify.symbolic.encode import encoding
from smtbt.verify.explicit.engine import _reachable
from smtbt.verify.symbolic.scc_induction import SccInduction

DEEP_TREE = "(-> GotoA Pickup GotoB Place)"   # 150 events in a row without Place_s


def _longest_run_without(system, event: str) -> int:
    """The longest path of reachable positions none of which emits ``event`` (explicitly)."""
    states, succ, _ = _reachable(system, frozenset(), 10**6, None)
    g = nx.DiGraph()
    keep = {i for i, s in enumerate(states) if system.events[s[3]] != event}
    g.add_nodes_from(keep)
    g.add_edges_from((i, j) for i in keep for j in succ[i] if j in keep)
    assert nx.is_directed_acyclic_graph(g)
    return nx.dag_longest_path_length(g)


@pytest.mark.slow
def test_a_proof_deeper_than_any_multiple_of_the_bound():
    m = load_mission("pickup")
    system = compile_system(m, parse_tree(DEEP_TREE))
    longest = _longest_run_without(system, "Place_s")
    assert longest >= 150                   # past 3 x the default bound, the old depth cap
    # a limit of its own: without one the deep attempt has 5 s of wall time, which a loaded
    # machine ran out of; with one, half of what is left (engine.deep_attempt)
    r = check(system, m.spec, "symbolic", Options(time_limit=120))
    assert (r.verdict, r.method) == (Verdict.HOLDS, "scc-induction"), r.reason
    # Reachable states satisfy every invariant, so no proof can be shallower than their paths.
    assert r.stats["proof_depth"] > longest
    assert check(system, m.spec, "explicit").verdict is Verdict.HOLDS


@pytest.mark.slow
def test_resuming_gives_the_proof_a_fresh_attempt_gives():
    m = load_mission("pickup")
    enc = encoding(compile_system(m, parse_tree(DEEP_TREE)))
    resumed = SccInduction(enc, m.spec, frozenset(), True)
    first = resumed.attempt(20)
    assert first.proved is None and "admits paths of 20 steps" in first.reason
    fresh = SccInduction(enc, m.spec, frozenset(), True).attempt(400)
    assert fresh.proved and resumed.attempt(400) == fresh


def test_a_reachable_cycle_makes_it_give_up_early():
    """Place_s happens infinitely often, so ``F G !Place_s`` fails on a reachable cycle."""
    m = load_mission("pickup")
    enc = encoding(compile_system(m, parse_tree("(? Place (-> GotoA (-> Pickup GotoB)))")))
    p = SccInduction(enc, parse_spec("F G !Place_s", m), frozenset(), True).attempt(1000)
    assert p.proved is None and "cycle" in p.reason and p.depth < 100


@pytest.mark.parametrize("strengthen", [False, pytest.param(True, marks=pytest.mark.slow)])
def test_never_proves_a_violated_spec(strengthen):
    names = ["charge", "patrol1", "pickup", "alarm"]
    violated = 0
    for i in range(60):
        rng = random.Random(900 + i)
        m = load_mission(names[i % len(names)])
        tree = random_tree(rng, m, 6, True)
        formula = random_spec(rng, m, tree, allow_next=True)
        system = compile_system(m, tree)
        if check(system, formula, "explicit").verdict is not Verdict.VIOLATED:
            continue
        violated += 1
        p = SccInduction(encoding(system), formula, frozenset(), strengthen).attempt(200)
        assert not p.proved, (m.name, tree, formula)
    assert violated >= 20
