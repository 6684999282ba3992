"""Specs over data (issue 18, item 6) held to references nobody here wrote.

* **BT.CPP decides each atom.** A data atom ``{expr}`` holds after an event iff a
  ``ScriptCondition code="expr"`` would return SUCCESS on the blackboard then (reading 14 of
  docs/semantics.md). For random blackboard trees and random atoms, at every reachable state of
  the system, the real BT.CPP (behaviortreepy) runs the ScriptCondition on that state's
  blackboard, and its status must be the atom's value in the state.
* **Spot decides each spec.** The reachable graph, labelled with the atoms' values, goes to Spot
  (``tests/spot_oracle.py``) with random specs mixing events and data atoms: Spot's verdict is
  the explicit engine's, and the symbolic engine's (its own Z3 terms for the atoms) wherever it
  encodes the case.
"""

from __future__ import annotations

import random

import pytest

from blackboard_gen import random_case, random_condition
from btcpp_gen import random_atom
from btcpp_script import run_btcpp
from smtbt import logic as L
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.spec import check_atoms, with_data_atoms
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.result import Options
from smtbt.verify.symbolic.scripts import refusal
from spot_oracle import spot_holds

SEEDS = 80


def _case(seed: int):
    """(board, mission, system, two data atoms) of a seed, or None where it does not compile."""
    board, mission, tree = random_case(seed)
    try:
        system = compile_system(mission, tree)
    except CompileError:
        return None
    rng = random.Random(seed * 7 + 1)
    atoms = [L.Atom("{" + random_condition(rng, board) + "}") for _ in range(2)]
    return board, mission, tree, system, atoms


def _reachable(system, limit: int = 3000):
    st = stepper(system)
    seen, todo = set(), list(st.initial())
    while todo and len(seen) < limit:
        s = todo.pop()
        for _, t in st.successors(s):
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


def _init(board, mission, values) -> dict:
    """BT.CPP's blackboard for a state's variable values (set<bool>, set<int>,
    set<std::string>, as the application would have made it)."""
    out = {}
    for name, t, _ in board:
        d = mission.variable(name)
        v = d.values[values[name]]
        out[name] = (("bool", bool(v)) if t == "bool" else ("int", int(v)) if t == "int"
                     else ("string", str(v)))
    return out


def test_every_atom_value_is_what_btcpp_script_condition_returns():
    compared = true = 0
    for seed in range(SEEDS):
        got = _case(seed)
        if got is None:
            continue
        board, mission, _, system, atoms = got
        f = L.And(L.Globally(atoms[0]), L.Finally(atoms[1]))
        check_atoms(f, mission)
        aug = with_data_atoms(system, f)
        index = {v.name: i for i, v in enumerate(aug.variables)}
        bits = {a.name: 1 << aug.conditions.index(a.name) for a in atoms}
        asked: dict = {}
        for _, conds, vals, ev in _reachable(aug):
            if ev == -1:
                continue
            values = {name: vals[index[name]] for name, _, _ in board}
            for a in atoms:
                key = (a.name, tuple(sorted(values.items())))
                if key not in asked:
                    run = run_btcpp(L.data_script(a.name), _init(board, mission, values),
                                    "ScriptCondition")
                    assert run.parsed, (a.name, run.error)
                    asked[key] = run.status == "SUCCESS"
                    compared += 1
                    true += asked[key]
                assert bool(conds & bits[a.name]) == asked[key], (seed, a.name, values)
    print(f"data atoms: {compared} (atom, blackboard) pairs asked of BT.CPP, {true} true")
    assert compared >= 200 and 0 < true < compared, (compared, true)


def _spec(rng: random.Random, tree, atoms) -> L.Formula:
    def atom():
        return rng.choice(atoms) if rng.random() < 0.6 else random_atom(rng, tree)
    a, b = atom(), atom()
    return rng.choice([L.Globally(a), L.Finally(a), L.Until(a, b), L.Globally(L.Finally(a)),
                       L.Finally(L.Globally(a)), L.Globally(L.Implies(a, L.Finally(b))),
                       L.Globally(L.Not(L.And(a, b))), L.Release(a, b)])


@pytest.mark.parametrize("chunk", range(2))
def test_spot_explicit_and_symbolic_agree_on_specs_over_data(chunk: int):
    spot_same = symbolic_same = violated = 0
    for seed in range(chunk, SEEDS, 2):
        got = _case(seed)
        if got is None:
            continue
        _, mission, tree, system, atoms = got
        rng = random.Random(seed)
        for k in range(3):
            f = _spec(rng, tree, atoms)
            check_atoms(f, mission)
            a = check(system, f, "explicit")
            assert a.verdict is not Verdict.UNKNOWN
            expected = spot_holds(with_data_atoms(system, f), f)
            assert (a.verdict is Verdict.HOLDS) == expected, (seed, to_text(tree), L.to_text(f))
            spot_same += 1
            violated += a.verdict is Verdict.VIOLATED
            if k == 0 and refusal(with_data_atoms(system, f)) is None:   # Z3: a second each
                b = check(system, f, "symbolic", Options(time_limit=5))
                if b.verdict is not Verdict.UNKNOWN:
                    assert a.verdict is b.verdict, (seed, to_text(tree), L.to_text(f))
                    symbolic_same += 1
    print(f"data specs: {spot_same} agree with Spot ({violated} violated), {symbolic_same} "
          f"with the symbolic engine")
    assert spot_same >= SEEDS and symbolic_same >= SEEDS // 6 and 0 < violated < spot_same, \
        (spot_same, symbolic_same, violated)
