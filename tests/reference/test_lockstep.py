"""Lockstep with the real BehaviorTree.CPP: every run BT.CPP makes is a run of our system.

Seeded random trees over the whole node library (depth up to 4, volatile conditions, actions
that may fail, per-action running bounds) are exported to XML by smtbt, loaded into BT.CPP 4.8.2
(PyPI ``behaviortreepy``) and ticked there with leaves that follow the mission's leaf model per
node instance (:mod:`btcpp_harness`, which knows nothing of smtbt's semantics). The event
sequence BT.CPP produces, halts and tick ends included (a tick with no leaf event is our
``idle``), must be a run prefix of the compiled system. Timeout and Delay are not drawn: their
timers run in real time, which a lockstep test cannot choose.
"""

from __future__ import annotations

import functools
import os
import random

import pytest

from btcpp_gen import MISSION, random_tree, tick_events
from btcpp_harness import RandomChooser, models_from_mission, run_tree
from replay_script import script_of_run
from smtbt.export.btcpp_xml import to_xml
from smtbt.runs import first_mismatch, random_states
from smtbt.compiler import compile_system
from smtbt.tree import to_text

pytest.importorskip("behaviortreepy")

TICKS = 12
COUNT = int(os.environ.get("SMTBT_LOCKSTEP", "1000"))

def bt_events(xml: str, seed: int) -> tuple[list[str], list[bool]]:
    rng = random.Random(seed)
    init = {"C1": rng.random() < 0.5, "C2": True}
    run = run_tree(xml, models_from_mission(MISSION), list(MISSION.conditions), init,
                   list(MISSION.volatile), RandomChooser(rng), TICKS)
    return tick_events(t.events for t in run.ticks)


@functools.cache
def _case(seed: int):
    rng = random.Random(seed)
    tree = random_tree(rng, rng.randint(1, 4))
    try:
        system = compile_system(MISSION, tree)
    except Exception as e:   # noqa: BLE001 - only static errors BT.CPP also refuses
        from smtbt.errors import CompileError
        assert isinstance(e, CompileError), e
        return None
    return tree, system


RUN_CHUNKS = 5        # the lockstep loop below, as this many parametrized chunks


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(RUN_CHUNKS))
def test_btcpp_runs_are_runs_of_the_system(chunk: int):
    """COUNT random trees (every ``RUN_CHUNKS``-th seed per chunk): each of BT.CPP's runs is
    a run of the system."""
    checked = 0
    seeds = range(chunk, COUNT, RUN_CHUNKS)
    for seed in seeds:
        case = _case(seed)
        if case is None:
            continue
        tree, system = case
        xml = to_xml(system)
        events, ends = bt_events(xml, seed)
        bad = first_mismatch(system, events, ends)
        assert bad is None, (f"seed {seed}: {to_text(tree)}: BT.CPP's run leaves our system at "
                             f"event {bad}: {events[:bad + 1]}")
        checked += 1
    assert checked >= len(seeds) * 0.9


def symbolic_admits(system, events: list[str], ends: list[bool]) -> bool:
    """Does the symbolic encoding (Z3) have a path with exactly these events and tick ends?"""
    import z3

    from smtbt.verify.symbolic.encode import encoding
    from smtbt.verify.symbolic.unroll import Unrolling
    enc = encoding(system)
    solver = z3.SolverFor("QF_FD", ctx=enc.ctx)
    path = Unrolling(enc, solver)
    path.extend_to(len(events))
    starts = [loc.index for loc in system.locations if loc.tick_start]
    for i, (event, end) in enumerate(zip(events, ends), start=1):
        s = path.states[i]
        solver.add(s.ev == enc.ev_val(enc.event_index[event]))
        at_start = z3.Or(*[s.pc == enc.pc_val(pc) for pc in starts]) if starts else \
            z3.BoolVal(False, enc.ctx)
        solver.add(at_start if end else z3.Not(at_start))
    return solver.check() == z3.sat


SAMPLE_CHUNKS = 5     # the symbolic sample below, as this many parametrized chunks


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(SAMPLE_CHUNKS))
def test_btcpp_runs_are_runs_of_the_symbolic_encoding(chunk: int):
    """A sample of the lockstep runs (every 20th seed), asked of the Z3 encoding the symbolic
    engine reads; every ``SAMPLE_CHUNKS``-th of the sample per chunk, and
    ``test_symbolic_sample_is_large_enough`` counts the sample."""
    for seed in range(20 * chunk, COUNT, 20 * SAMPLE_CHUNKS):
        case = _case(seed)
        if case is None:
            continue
        tree, system = case
        events, ends = bt_events(to_xml(system), seed)
        assert symbolic_admits(system, events, ends), (seed, to_text(tree), events)
        # and the check can fail: a run with one event changed is not admitted (where the
        # explicit stepper agrees it is not a run)
        bad = events[:-1] + ["D_h" if events[-1] != "D_h" else "A_h"]
        if first_mismatch(system, bad, ends) is not None:
            assert not symbolic_admits(system, bad, ends)


def test_symbolic_sample_is_large_enough():
    """The chunks above check at least COUNT / 25 trees."""
    checked = sum(_case(seed) is not None for seed in range(0, COUNT, 20))
    assert checked >= COUNT // 25


@pytest.mark.parametrize("text,script", [
    ("(Sequence A E)", None),
    ("(ReactiveSequence C1 (Sequence A B))", None),
    ("(Parallel success_count=1 failure_count=1 E B)", None),
    ("(RetryUntilSuccessful num_attempts=3 A)", None),
])
def test_small_trees_lockstep(text, script):
    from smtbt.syntax.bt import parse_tree
    system = compile_system(MISSION, parse_tree(text))
    for seed in range(30):
        events, ends = bt_events(to_xml(system), seed)
        assert first_mismatch(system, events, ends) is None, (seed, events)


def test_patrol1_livelock_is_found_and_replays_in_btcpp():
    """The synthesized patrol1 tree livelocks under BT.CPP: the halts show it (issue 9)."""
    import subprocess
    import sys

    from btcpp_harness import ScriptedChooser
    from smtbt.mission_loader import load_mission
    from smtbt.spec import parse_spec
    from smtbt.syntax.bt import parse_tree
    from smtbt.verify import Verdict, check

    tree = "(-> GotoC (-> GotoB GotoA))"
    out = subprocess.run([sys.executable, "-m", "smtbt.cli", "check", "patrol1", "--semantics",
                          "btcpp", "--bt", tree, "--engine", "explicit"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 1 and "VIOLATED" in out.stdout and "GotoB_h" in out.stdout
    m = load_mission("patrol1").with_semantics("btcpp")
    system = compile_system(m, parse_tree(tree))
    for engine in ("explicit", "symbolic"):
        r = check(system, m.spec, engine)
        assert r.verdict is Verdict.VIOLATED, engine
    # the lasso, replayed in BT.CPP with leaves scripted to make the same choices
    lasso = check(system, m.spec, "explicit").counterexample
    ticks, cur = [], []
    for step in list(lasso.prefix) + list(lasso.loop) * 5:
        cur.append(step.event)
        if step.ends_tick:
            ticks.append(" ".join(cur))
            cur = []
    chooser = ScriptedChooser(ticks)
    init = {c: bool(m.initial_value(c)) for c in m.conditions}
    run = run_tree(to_xml(system), models_from_mission(m), list(m.conditions), init,
                   list(m.volatile), chooser, len(ticks))
    assert chooser.mismatch is None, chooser.mismatch
    assert [" ".join(e for _, e in t.events) for t in run.ticks] == ticks
    assert parse_spec("G F GotoA_s", m)


# -- the other direction: our runs, replayed in BT.CPP with leaves scripted to match -------

REPLAY_LEAVES = ["A", "B", "D", "E", "C1", "C2", "AlwaysSuccess", "AlwaysFailure"]




def _replay(system, states) -> None:
    from btcpp_harness import ScriptedChooser
    ticks = script_of_run(system, states)
    if not ticks:
        return
    st0 = states[0]
    init = {c: bool(st0[1] >> i & 1) for i, c in enumerate(system.conditions)}
    chooser = ScriptedChooser(ticks)
    run = run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions), init,
                   list(MISSION.volatile), chooser, len(ticks))
    assert chooser.mismatch is None, (to_text(system.tree), chooser.mismatch)
    assert [t.events for t in run.ticks] == [t.events for t in ticks], to_text(system.tree)


@pytest.mark.slow
def test_system_runs_replay_in_btcpp():
    """Random runs of the system, and counterexamples to random specs, replayed in BT.CPP
    with scripted leaves: BT.CPP makes exactly the same events, tick by tick."""
    from btcpp_gen import random_spec
    from smtbt.explore import stepper
    from smtbt.verify import Verdict, check
    n = cex = 0
    for seed in range(COUNT // 4):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4), REPLAY_LEAVES)
        try:
            system = compile_system(MISSION, tree)
        except Exception:  # noqa: BLE001 - static errors, as in _case
            continue
        _replay(system, random_states(system, 40, rng))
        n += 1
        r = check(system, random_spec(rng, tree), "explicit")
        if r.verdict is Verdict.VIOLATED:
            st = stepper(system)
            steps = list(r.counterexample.prefix) + list(r.counterexample.loop) * 3
            states = [(s.pc, st.mask(s.conditions), tuple(s.counters),
                       system.events.index(s.event)) for s in steps]
            first = next(i for i in st.initial() if any(t == states[0]
                                                       for _, t in st.successors(i)))
            _replay(system, [first] + states)
            cex += 1
    assert n >= COUNT // 5 and cex > n // 4, (n, cex)


def test_halted_if_then_else_resets_its_condition():
    """Found by the py_trees lockstep: halting a running IfThenElse resets its condition child
    too (BT.CPP: C1_s A_s E_r | C1_f E_h | C1_s A_s E_r); only a failed, not running,
    IfThenElse leaves it completed."""
    from btcpp_harness import ScriptedChooser
    from smtbt.syntax.bt import parse_tree
    system = compile_system(MISSION, parse_tree("(ReactiveSequence C1 (IfThenElse A E))"))
    script = ["C1_s A_s E_r", "C1=0 C1_f E_h", "C1=1 C1_s A_s E_r"]
    chooser = ScriptedChooser(script)
    run = run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                   {"C1": True, "C2": True}, list(MISSION.volatile), chooser, 3)
    assert chooser.mismatch is None, chooser.mismatch
    events = [e for t in run.ticks for _, e in t.events]
    assert events == ["C1_s", "A_s", "E_r", "C1_f", "E_h", "C1_s", "A_s", "E_r"]
    ends = [False, False, True, False, True, False, False, True]
    assert first_mismatch(system, events, ends) is None


# -- nested Parallel nodes (issue 21: the compiler drops the paths no run reaches) -----------

PARALLEL_QUICK = 30   # seeds the quick tier checks; the slow test checks the rest
PARALLEL_COUNT = int(os.environ.get("SMTBT_LOCKSTEP_PARALLEL", "200"))


def _parallel_case(seed: int):
    from btcpp_gen import random_parallel_tree
    from smtbt.errors import CompileError
    rng = random.Random(seed)
    tree = random_parallel_tree(rng, rng.randint(2, 3), REPLAY_LEAVES)
    try:
        return tree, compile_system(MISSION, tree), rng
    except CompileError:     # thresholds beyond the children: BT.CPP refuses them too
        return None


def _parallel_lockstep(seeds: range) -> None:
    """Both directions on random trees of nested Parallel / ParallelAll: every BT.CPP run is
    a run of the system (no path the compiler dropped as unreachable is one BT.CPP takes),
    and random runs of the system replay in BT.CPP event for event."""
    checked = nested = 0
    for seed in seeds:
        case = _parallel_case(seed)
        if case is None:
            continue
        tree, system, rng = case
        xml = to_xml(system)
        for run in range(3):
            events, ends = bt_events(xml, 1000 * seed + run)
            bad = first_mismatch(system, events, ends)
            assert bad is None, (f"seed {seed}: {to_text(tree)}: BT.CPP's run leaves our "
                                 f"system at event {bad}: {events[:bad + 1]}")
        _replay(system, random_states(system, 40, rng))
        checked += 1
        nested += to_text(tree).count("Parallel") >= 2
    assert checked >= len(seeds) * 0.8 and nested >= checked // 2, (checked, nested)


def test_nested_parallel_runs_are_runs_of_the_system():
    _parallel_lockstep(range(PARALLEL_QUICK))


@pytest.mark.slow
def test_more_nested_parallel_runs_are_runs_of_the_system():
    _parallel_lockstep(range(PARALLEL_QUICK, PARALLEL_COUNT))
