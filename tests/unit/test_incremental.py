"""The incremental symbolic engine (one solver per question, shared by many trees) against the
fresh one: the same verdict and the same (shortest) lasso length on every pair, and every
counterexample confirmed by the independent judge :func:`smtbt.verify.lasso.confirm`.

The sessions persist across the trees of a test, as they do across a search's candidates, so
each tree is checked on a solver that earlier trees (other pc ranges, other variables) have
used: that sharing is what is under test.
"""

from __future__ import annotations

import random
from dataclasses import replace

import pytest
import z3

import btcpp_gen
from randgen import random_spec, random_tree
from smtbt import logic as L
from smtbt.errors import CompileError
from smtbt.mission_loader import load_mission
from smtbt.search import evaluation as simulate
from smtbt.search.mcts import SearchOptions
from smtbt.search.synthesis import synthesize
from smtbt.compiler import compile_system
from smtbt.verify import Options, Verdict, search_engine, symbolic
from smtbt.verify.symbolic import incremental
from smtbt.verify.lasso import confirm
from z3_stubs import giving_up_solver_for

UNKNOWN_AVOIDED = frozenset({"unknown"})
NEVER_UNKNOWN = L.Globally(L.Not(L.Atom("unknown")))


@pytest.fixture(autouse=True)
def _fresh_sessions():
    incremental.reset()
    yield
    incremental.reset()


def _same(system_of, formula, avoid=frozenset()) -> Verdict:
    """Both engines on fresh copies of the system; assert they agree; the verdict."""
    opts = Options(avoid=avoid)
    a = symbolic.check(system_of(), formula, opts)
    sys_b = system_of()
    b = incremental.check(sys_b, formula, opts)
    assert b.verdict is a.verdict, (sys_b.tree, formula, avoid, a.verdict, b.verdict, b.method)
    if b.counterexample is not None:
        confirm(sys_b, formula, b.counterexample)
        steps = b.counterexample.prefix + b.counterexample.loop
        assert not any(s.event in avoid for s in steps)
        assert b.length == a.length, (sys_b.tree, formula, a.length, b.length)
    return b.verdict


def _mission(name: str):
    if name == "charge-volatile":
        return replace(load_mission("charge"), volatile=("LowBattery",), _by_name={})
    return load_mission(name)


@pytest.mark.parametrize("name", [
    "charge", *[pytest.param(n, marks=pytest.mark.slow)
                for n in ("patrol1", "patrol2", "pickup", "alarm", "charge-volatile")]])
def test_random_trees_share_a_session(name):
    """Per mission, 3 random specs x 10 random trees (6 on charge, the one not marked slow) (holes included), each asked as the
    search asks: the spec, the spec avoiding ``unknown``, and ``G !unknown``."""
    m = _mission(name)
    rng = random.Random(f"incremental:{name}")
    trees = [random_tree(rng, m, 7, True) for _ in range(6 if name == "charge" else 10)]
    seen = set()
    for _ in range(3):
        formula = random_spec(rng, m, trees[0], allow_next=True)
        for tree in trees:
            def system_of(tree=tree):
                return compile_system(m, tree)
            seen.add(_same(system_of, formula))
            seen.add(_same(system_of, formula, UNKNOWN_AVOIDED))
            seen.add(_same(system_of, NEVER_UNKNOWN))
    assert Verdict.VIOLATED in seen and Verdict.HOLDS in seen   # both kinds were exercised


@pytest.mark.slow
def test_btcpp_trees_grow_the_variable_pool():
    """BT.CPP trees have node-local variables that differ from tree to tree: the pool gains
    columns mid-session, and trees checked before and after agree with the fresh engine."""
    rng = random.Random(17)
    made = 0
    while made < 20:
        tree = btcpp_gen.random_tree(rng, rng.randint(1, 4))
        try:
            compile_system(btcpp_gen.MISSION, tree)
        except CompileError:
            continue
        made += 1
        for formula in (L.Globally(L.Finally(L.Atom("A_s"))), L.Finally(L.Atom("B_s"))):
            _same(lambda: compile_system(btcpp_gen.MISSION, tree), formula)
    sessions = list(incremental._sessions.values())
    assert sessions and max(len(s.pool) for s in sessions) > 2


@pytest.mark.slow
def test_small_pool_and_narrow_pc_force_rebuilds(monkeypatch):
    """With a 1-bit pc and two candidates per session, sessions are rebuilt wider and anew;
    verdicts do not change."""
    monkeypatch.setattr(incremental, "PC_BITS", 1)
    monkeypatch.setattr(incremental, "POOL", 2)
    m = load_mission("pickup")
    rng = random.Random(3)
    formula = L.Finally(L.Atom("Place_s"))
    for _ in range(10):
        tree = random_tree(rng, m, 6, True)
        _same(lambda: compile_system(m, tree), formula, UNKNOWN_AVOIDED)
    assert all(s.pc_bits >= 1 for s in incremental._sessions.values())


def test_time_limit_gives_unknown_not_a_verdict():
    m = load_mission("pickup")
    system = compile_system(m, random_tree(random.Random(1), m, 5, False))
    r = incremental.check(system, L.Globally(L.Finally(L.Atom("Place_s"))),
                          Options(time_limit=1e-9))
    assert r.verdict is Verdict.UNKNOWN


def _checked_search(monkeypatch, mission: str, **kw) -> int:
    """Run a search with ``--engine symbolic`` where every call is also asked of the fresh
    engine; the number of calls compared."""
    calls = []

    def both(name):
        inc = search_engine(name)

        def check(system, formula, options):
            fresh = symbolic.check(compile_system(system.mission, system.tree), formula,
                                   replace(options, time_limit=None))
            r = inc(system, formula, options)
            assert r.verdict is fresh.verdict, (system.tree, formula, options.avoid)
            assert r.length == fresh.length
            if r.counterexample is not None:
                confirm(system, formula, r.counterexample)
            calls.append(r.verdict)
            return r
        return check

    monkeypatch.setattr(simulate, "search_engine", both)
    synthesize(load_mission(mission), SearchOptions(seed=1, engine="symbolic", **kw),
               check_answer=False)
    return len(calls)


@pytest.mark.slow
@pytest.mark.parametrize("mission", ["charge", "patrol1", "patrol2", "pickup"])
def test_every_candidate_of_a_paper_search(monkeypatch, mission):
    """Every call of a whole search on a paper mission: incremental == fresh."""
    # without the macros, the symmetry and the bad prefixes, which solve patrol1 in one call
    # and patrol2 in nine: the point is many calls
    assert _checked_search(monkeypatch, mission, time_limit=120, macros=False,
                           symmetry=False, prefixes=False) > 10


@pytest.mark.slow
def test_candidates_of_the_alarm_search(monkeypatch):
    """The first 300 candidates of alarm's search (the whole search takes minutes)."""
    assert _checked_search(monkeypatch, "alarm", time_limit=120, max_candidates=300) > 50


def test_solver_unknown_is_unknown(monkeypatch):
    """Queries that give up (time-out) leave the candidate to the fresh engine, whose solver
    here gives up too: UNKNOWN, never a verdict, and the session stays usable."""
    giving_up = giving_up_solver_for()
    m = load_mission("pickup")
    tree = random_tree(random.Random(2), m, 5, False)
    formula = L.Globally(L.Not(L.Atom("Pickup_s")))
    with monkeypatch.context() as patch:
        patch.setattr(z3, "SolverFor", giving_up)
        r = incremental.check(compile_system(m, tree), formula, Options(solver_timeout=0.5))
        assert r.verdict is Verdict.UNKNOWN
    incremental.reset()
    _same(lambda: compile_system(m, tree), formula)


@pytest.mark.parametrize("spec", ["GotoA_s", "!GotoA_r", "true", "false", "X GotoA_s", "AtA"])
def test_literal_and_constant_specs(spec):
    """Specs whose negation is a literal or a constant (the top of the encoding is not a
    subformula variable), with and without holes, avoiding ``unknown`` or not."""
    from smtbt.spec import parse_spec
    from smtbt.syntax.bt import parse_tree
    m = load_mission("pickup")
    formula = parse_spec(spec, m)
    for text in ("(-> GotoA Pickup)", "(? <Root> GotoA)"):
        for avoid in (frozenset(), UNKNOWN_AVOIDED):
            _same(lambda: compile_system(m, parse_tree(text)), formula, avoid)
