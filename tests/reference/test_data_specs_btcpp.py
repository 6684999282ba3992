"""Specs over data (issue 18, item 6) held to references nobody here wrote.

* **BT.CPP decides each atom.** A data atom ``{expr}`` holds after an event iff a
  ``ScriptCondition code="expr"`` would return SUCCESS on the blackboard then (reading 14 of
  docs/semantics.md): the blackboard up to the next event, and after a tick's last event the
  one ``tickOnce`` returned with. For random blackboard trees and random atoms, at every
  reachable state whose event does not end a tick before more script nodes run, the real
  BT.CPP (behaviortreepy) runs the ScriptCondition on that state's blackboard, and its status
  must be the atom's value in the state. And in lockstep: random trees (some whose ticks
  begin with scripts) run in BT.CPP, which after every event and every tick runs each atom's
  ScriptCondition on its own live blackboard; the run, atom values included, must be a run of
  the system.
* **Spot decides each spec.** The reachable graph, labelled with the atoms' values, goes to Spot
  (``tests/spot_oracle.py``) with random specs mixing events and data atoms: Spot's verdict is
  the explicit engine's, and the symbolic engine's (its own Z3 terms for the atoms) wherever it
  encodes the case.
"""

from __future__ import annotations

import functools
import random

from xml.sax.saxutils import quoteattr

import pytest

from blackboard_gen import random_case, random_condition, random_leading_case, start_values
from btcpp_gen import random_atom
from btcpp_harness import RandomChooser, models_from_mission, run_tree
from btcpp_script import run_btcpp
from smtbt import logic as L
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission import ERROR_EVENTS
from smtbt.spec import check_atoms, with_data_atoms
from smtbt.syntax.ltl import parse_formula
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.result import Options
from smtbt.verify.symbolic.scripts import refusal
from spot_oracle import spot_holds

bt = pytest.importorskip("behaviortreepy")

SEEDS = 80


@functools.lru_cache(maxsize=None)
def _case(seed: int, make=random_case):
    """(board, mission, system, two data atoms) of a seed, or None where it does not compile
    (compiled once for the module's tests: seed 38's 45 000 transitions take 30 s)."""
    board, mission, tree = make(seed)
    try:
        system = compile_system(mission, tree)
    except CompileError:
        return None
    rng = random.Random(seed * 7 + 1)
    atoms = [L.Atom("{" + random_condition(rng, board) + "}") for _ in range(2)]
    return board, mission, tree, system, atoms


def _reachable(system, limit: int = 3000):
    """Reachable states, each with whether some transition into it read its atoms on the
    new values (not where its event ended a tick and the next tick's scripts wrote before
    its first event: there the atoms read the tick's end, the lockstep test's case)."""
    st = stepper(system)
    seen: dict = {}
    todo = list(st.initial())
    while todo and len(seen) < limit:
        s = todo.pop()
        for tr, t in st.successors(s):
            plain = tr.script is None or tr.script.tick_end is None
            if t not in seen:
                seen[t] = plain
                todo.append(t)
            seen[t] |= plain
    return [t for t, plain in seen.items() if plain]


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


# -- lockstep: BT.CPP's own ScriptCondition on its live blackboard, after every event and tick

# the leading-scripts trees find a wrong reading (7 of 40 seeds fail with the atoms on the
# next tick's values); random_case's trees rarely run a script before a tick's first event
LOCKSTEP_SEEDS = {"random": 24, "leading_scripts": 60}
TICKS = 8


class AtomWatch(RandomChooser):
    """Random choices; at every leaf event, tick end and error, the blackboard's values (as
    text) and each atom's ScriptCondition status, run by BT.CPP on the run's own blackboard."""

    def __init__(self, rng, bb, board, codes):
        super().__init__(rng)
        self.bb, self.board, self.factory = bb, board, bt.BehaviorTreeFactory()
        self.trees = [f'<root BTCPP_format="4"><BehaviorTree ID="Main"><ScriptCondition '
                      f'code={quoteattr(c)}/></BehaviorTree></root>' for c in codes]
        self.at_events: list[list[tuple]] = [[]]
        self.at_ends: list[tuple] = []
        self.at_error: tuple | None = None

    def look(self) -> tuple[dict, tuple[bool, ...]]:
        values = {}
        for name, _, _ in self.board:
            try:
                values[name] = self.bb.get_string(name)
            except RuntimeError:
                values[name] = None
        atoms = []
        for xml in self.trees:
            try:
                tree = self.factory.create_tree_from_text(xml, self.bb)
                atoms.append(tree.tick_exactly_once() == bt.NodeStatus.SUCCESS)
            except RuntimeError:        # BT.CPP throws: the atom is false (reading 14)
                atoms.append(False)
        return values, tuple(atoms)

    def on_event(self, tick, instance, event):
        self.at_events[-1].append(self.look())

    def on_tick_end(self, tick, status):
        self.at_ends.append(self.look())
        self.at_events.append([])

    def on_error(self, tick):
        self.at_error = self.look()


def _observed(run, w: AtomWatch):
    """Per position of BT.CPP's run: (event, tick end, the values at the event, the atoms
    after it: at the next event of its tick, else at the tick's end or the error)."""
    out = []
    for i, tick in enumerate(run.ticks):
        names = [e for _, e in tick.events]
        at = w.at_events[i]
        if tick.status == "ERROR":
            after = at[1:] + [w.at_error]
            out += [(n, False, v, a[1]) for n, (v, _), a in zip(names, at, after)]
            out.append((frozenset(ERROR_EVENTS), False, w.at_error[0], w.at_error[1]))
            break
        if not names:
            out.append(("idle", True, w.at_ends[i][0], w.at_ends[i][1]))
            continue
        after = at[1:] + [w.at_ends[i]]
        out += [(n, k == len(names) - 1, v, a[1])
                for k, (n, (v, _), a) in enumerate(zip(names, at, after))]
    return out


def _values(system, board, text: dict) -> dict | None:
    """BT.CPP's values as the system's variable indices; None where one is outside."""
    out = {}
    for name, _, _ in board:
        d = system.mission.variable(name)
        if text[name] is None:
            return None
        try:
            i = d.index(text[name] if d.type == "string" else int(text[name]))
        except ValueError:
            return None
        if i is None:
            return None
        out[system.var_names.index(name)] = i
    return out


def check_atoms_in_lockstep(seed: int, make) -> str:
    """'ok', 'skip' (not compiled) or 'domain' (BT.CPP leaves a declared domain, where the
    system stops: test_blackboard_btcpp's case): one BT.CPP run of the seed's tree, its
    events, values and atom values a run of the system with the atoms."""
    got = _case(seed, make)
    if got is None:
        return "skip"
    board, mission, _, system, atoms = got
    f = L.And(L.Globally(atoms[0]), L.Finally(atoms[1]))
    check_atoms(f, mission)
    aug = with_data_atoms(system, f)
    rng = random.Random(seed)
    bb = bt.Blackboard.create()
    for name, t, _ in board:
        getattr(bb, f"set_{t}")(name, start_values(rng, board)[name])
    w = AtomWatch(rng, bb, board, [L.data_script(a.name) for a in atoms])
    run = run_tree(to_xml(system), models_from_mission(mission), list(mission.conditions),
                   {"C1": rng.random() < 0.5, "C2": True}, list(mission.volatile), w, TICKS,
                   blackboard=bb, stop_on_error=True)
    st = stepper(aug)
    bits = [1 << aug.conditions.index(a.name) for a in atoms]
    index = {e: i for i, e in enumerate(aug.events)}
    frontier = set(st.initial())
    for i, (event, end, text, want) in enumerate(_observed(run, w)):
        values = _values(system, board, text)
        if values is None:
            return "domain"
        names = {event} if isinstance(event, str) else set(event)
        evs = {index[e] for e in names if e in index}
        frontier = {s for s in frontier if all(s[2][k] == v for k, v in values.items())}
        nxt = {t for s in frontier for tr, t in st.successors(s)
               if t[3] in evs and tr.ends_tick == end
               and all(bool(t[1] & b) == a for b, a in zip(bits, want))}
        if not nxt and _values_after_leave(system, board, run, w):
            return "domain"
        assert nxt, (seed, to_text(aug.tree), [a.name for a in atoms], i, event, text, want,
                     sorted({tuple(bool(t[1] & b) for b in bits)
                             for s in frontier for tr, t in st.successors(s)
                             if t[3] in evs and tr.ends_tick == end}))
        frontier = nxt
    return "ok"


def _values_after_leave(system, board, run, w) -> bool:
    """Does BT.CPP's blackboard leave a declared domain anywhere in the run (where the
    system stops and BT.CPP goes on)?"""
    looks = [x for tick in w.at_events for x in tick] + w.at_ends + \
        ([w.at_error] if w.at_error else [])
    return any(_values(system, board, v) is None for v, _ in looks)


@pytest.mark.parametrize("make", [random_case, random_leading_case],
                         ids=["random", "leading_scripts"])
def test_atoms_after_every_event_and_tick_are_btcpps(make):
    """After a tick's last event an atom reads the blackboard tickOnce returned with, not the
    next tick's scripts (``(SequenceWithMemory (Script code="p := 1") (Script code="p :=
    3"))``: the first idle sees p = 1): BT.CPP's runs, atoms included, are runs of the
    system."""
    n = LOCKSTEP_SEEDS["random" if make is random_case else "leading_scripts"]
    counts: dict[str, int] = {}
    for seed in range(n):
        what = check_atoms_in_lockstep(seed, make)
        counts[what] = counts.get(what, 0) + 1
    assert counts.get("ok", 0) >= n * 2 // 3, counts


def test_the_first_idle_sees_the_first_script():
    """The brief's case, asked of BT.CPP and of the system: after the first tick of
    (SequenceWithMemory (Script p := 1) (Script p := 3)) p is 1, after the second 3."""
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    from smtbt.verify import check as verify
    text = ('name = "p"\nsemantics = "btcpp"\nconditions = []\nspec = "F idle"\n'
            '[blackboard]\np = { type = "int", min = 0, max = 3, init = 0 }\n')
    mission = parse_mission(text, "p.toml")
    tree = parse_tree('(SequenceWithMemory (Script code="p := 1") (Script code="p := 3"))')
    system = compile_system(mission, tree)
    bb = bt.Blackboard.create()
    bb.set_int("p", 0)
    t = bt.BehaviorTreeFactory().create_tree_from_text(to_xml(system), bb)
    seen = []
    for _ in range(4):
        t.tick_exactly_once()
        seen.append(bb.get_string("p"))
    assert seen == ["1", "3", "1", "3"]
    for spec, verdict in [("{p == 1} && X {p == 3}", Verdict.HOLDS),
                          ("G ({p == 1} <-> X {p == 3})", Verdict.HOLDS),
                          ("{p == 3}", Verdict.VIOLATED)]:
        for engine in ("explicit", "symbolic"):
            assert verify(system, parse_formula(spec), engine).verdict is verdict, (spec, engine)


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
