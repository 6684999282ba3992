"""The symbolic engine on its own: shortest lassos, no HOLDS from a bound, limits, avoid."""

from __future__ import annotations

import random

import pytest
import z3

from randgen import random_spec, random_tree
from smtbt.explore import stepper
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.verify import Lasso, Options, Step, Verdict
from smtbt.verify.symbolic import engine as symbolic
from smtbt.verify.lasso import confirm, evaluate
from z3_stubs import giving_up_solver_for


def _system(mission: str, tree: str):
    m = load_mission(mission)
    return m, compile_system(m, parse_tree(tree))


def _violating_lasso_up_to(system, formula, n: int) -> Lasso | None:
    """Exhaustively, a lasso of at most ``n`` positions that violates ``formula``."""
    st = stepper(system)

    def step(tr, s) -> Step:
        pc, conds, ctr, ev = s
        return Step(system.events[ev], st.conds(conds), ctr, pc, tr.ends_tick)

    stack = [([], [], s) for s in st.initial()]       # (states, steps, last state)
    while stack:
        states, steps, last = stack.pop()
        if states:
            succ = {t for _, t in st.successors(last)}
            for l, target in enumerate(states):
                if target in succ:
                    lasso = Lasso(tuple(steps[:l]), tuple(steps[l:]))
                    if not evaluate(formula, lasso):
                        return lasso
        if len(states) < n:
            for tr, t in st.successors(last):
                stack.append((states + [t], steps + [step(tr, t)], t))
    return None


def _small_violations(count: int):
    names = ["pickup", "patrol1", "charge", "alarm"]
    found, seed = 0, 0
    while found < count:
        rng = random.Random(5000 + seed)
        seed += 1
        m = load_mission(names[seed % len(names)])
        tree = random_tree(rng, m, 4, True)
        formula = random_spec(rng, m, tree, allow_next=True)
        system = compile_system(m, tree)
        result = symbolic.check(system, formula, Options(bound=6))
        if result.verdict is Verdict.VIOLATED:
            found += 1
            yield system, formula, result


@pytest.mark.slow
def test_counterexamples_are_shortest():
    """No lasso of the system with fewer positions violates the spec (exhaustive search)."""
    for system, formula, result in _small_violations(40):
        confirm(system, formula, result.counterexample)
        n = len(result.counterexample)
        assert result.bound == n
        assert _violating_lasso_up_to(system, formula, n - 1) is None, (system.tree, formula)
        assert _violating_lasso_up_to(system, formula, n) is not None


def test_lasso_carries_full_states():
    m, system = _system("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    result = symbolic.check(system, parse_spec("G !Place_s", m))
    cex = result.counterexample
    assert result.verdict is Verdict.VIOLATED and result.method == "bmc"
    assert [s.event for s in cex.prefix + cex.loop].count("Place_s") >= 1
    assert all(len(s.counters) == len(system.variables) for s in cex.prefix + cex.loop)
    assert {"variables", "clauses", "bound"} <= result.stats.keys()
    assert result.stats["variables"] > 0 and result.stats["clauses"] > 0


def test_a_bound_alone_never_proves():
    """The shortest violation of this spec has 6 positions: bound 3 finds none -> UNKNOWN."""
    m, system = _system("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    formula = parse_spec("G !Place_s", m)
    result = symbolic.check(system, formula, Options(bound=3))
    assert result.verdict is Verdict.UNKNOWN
    assert result.bound == 3 and "bound 3" in result.reason
    assert symbolic.check(system, formula, Options(bound=6)).verdict is Verdict.VIOLATED


def test_proofs_name_their_method():
    for tree, spec, method in [("Pickup", "G Pickup_f", "kinduction"),
                               ("GotoA", "G F GotoA_s", "scc-induction"),
                               # no SCC induction depth kills the F G part's SCC; the
                               # abstract product (relational.py) has no fair cycle (k-liveness
                               # proved it before; test_kliveness names that method)
                               ("(? AtA GotoA)", "F G AtA_s", "relational")]:
        m, system = _system("pickup", tree)
        result = symbolic.check(system, parse_spec(spec, m))
        assert (result.verdict, result.method) == (Verdict.HOLDS, method), result.reason


def test_solver_unknown_is_unknown(monkeypatch):
    """A solver that gives up (time-out) gives UNKNOWN, never a verdict."""
    giving_up = giving_up_solver_for()
    monkeypatch.setattr(symbolic.z3, "SolverFor", giving_up)
    m, system = _system("pickup", "(-> GotoA Pickup)")
    result = symbolic.check(system, parse_spec("G !Pickup_s", m), Options(solver_timeout=0.5))
    assert result.verdict is Verdict.UNKNOWN and "timeout" in result.reason


def test_avoid_finds_a_lasso_without_those_events():
    m, system = _system("pickup", "GotoA")
    formula = parse_spec("G !GotoA_s", m)
    plain = symbolic.check(system, formula)
    assert plain.verdict is Verdict.VIOLATED and len(plain.counterexample) == 1
    avoid = symbolic.check(system, parse_spec("G !GotoA_s | F GotoA_r", m),
                           Options(avoid=frozenset({"GotoA_r"})))
    cex = avoid.counterexample
    assert avoid.verdict is Verdict.VIOLATED
    assert all(s.event == "GotoA_s" for s in cex.prefix + cex.loop)


@pytest.mark.parametrize("volatile", [(), ("LowBattery",)])
def test_volatile_rechoice(volatile):
    """A volatile condition may change before every tick but the first."""
    from dataclasses import replace
    m = replace(load_mission("charge"), volatile=volatile, _by_name={})
    system = compile_system(m, parse_tree("LowBattery"))
    formula = parse_spec("G LowBattery_s | G LowBattery_f", m)
    result = symbolic.check(system, formula)
    if volatile:
        assert result.verdict is Verdict.VIOLATED
        confirm(system, formula, result.counterexample)
        assert len(result.counterexample) == 2
    else:
        assert result.verdict is Verdict.HOLDS


def _reachable_positions(system):
    st = stepper(system)
    seen, todo = set(), [t for s in st.initial() for _, t in st.successors(s)]
    while todo:
        s = todo.pop()
        if s not in seen:
            seen.add(s)
            todo.extend(t for _, t in st.successors(s))
    return seen


def _concrete(enc, state) -> list:
    """Values for ``enc.state(...).all()`` of a concrete explore state."""
    pc, conds, ctr, ev = state
    return ([enc.pc_val(pc)] + [z3.BoolVal(bool(conds >> i & 1))
                                for i in range(len(enc.system.conditions))]
            + [enc.var_val(k, n) for k, n in enumerate(ctr)] + [enc.ev_val(ev)])


@pytest.mark.parametrize("mission,tree", [
    ("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))"),
    ("alarm", "(? (-> Alarm (? TaskFinishedA (-> (? AtA GotoA) DoTaskA))) "
              "(? TaskFinishedB (-> (? AtB GotoB) DoTaskB)))")])
def test_mined_invariants_hold_on_every_reachable_state(mission, tree):
    """Houdini keeps only inductive clauses: each holds on every reachable (product) state."""
    from smtbt import logic as L
    from smtbt.ltl.buchi import translate
    from smtbt.verify.symbolic.encode import encoding
    from smtbt.verify.symbolic.invariants import holds_at, invariant, product_invariant
    m, system = _system(mission, tree)
    enc = encoding(system)
    clauses = invariant(enc)
    assert clauses
    tpl = enc.state("?h1")
    states = _reachable_positions(system)
    for s in states:
        inst = z3.substitute(z3.And(*clauses), *zip(tpl.all(), _concrete(enc, s)))
        assert z3.is_true(z3.simplify(inst)), s
    aut = translate(L.Not(m.spec), frozenset(system.events))
    qbits = max(1, aut.size.bit_length())
    pclauses = product_invariant(enc, aut, frozenset(), qbits)
    assert pclauses
    st = stepper(system)

    def label(q, s):
        def atom(x):
            return x in st.conds(s[1]) or system.events[s[3]] == x
        return all(atom(x) for x in aut.pos[q]) and not any(atom(x) for x in aut.neg[q])

    todo = [(t, q) for s in st.initial() for _, t in st.successors(s)
            for q in aut.initial if label(q, t)]
    seen = set()
    while todo:
        s, q = todo.pop()
        if (s, q) in seen:
            continue
        seen.add((s, q))
        args = dict(zip(tpl.all(), _concrete(enc, s)))
        inst = holds_at(enc, pclauses, enc.state("?h1"), z3.BitVecVal(q, qbits))[0]
        inst = z3.substitute(inst, *args.items())
        assert z3.is_true(z3.simplify(inst)), (s, q)
        todo.extend((t, r) for _, t in st.successors(s) for r in aut.succ[q] if label(r, t))
