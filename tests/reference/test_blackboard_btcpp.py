"""Lockstep with the real BehaviorTree.CPP, blackboard included: seeded random trees with
``Script``, ``ScriptCondition`` and ``SetBlackboard`` over random declared blackboards with
random start values (``tests/blackboard_gen.py``), run in BT.CPP 4.8.2 (``behaviortreepy``,
which evaluates the scripts itself) and compared with the compiled system.

* BT.CPP -> smtbt: every observed run is a run of the system, and at every event the
  blackboard BT.CPP holds (read in the leaf's callback, or after the tick for an idle tick and
  after the exception for an error) is the state's values. A tick that throws ends the run;
  the system must then emit one of the ``*_error`` events. Where BT.CPP's blackboard leaves a
  variable's declared domain, the system must have stopped there (its ``domain`` outcome).
* smtbt -> BT.CPP: random runs of the system replay in BT.CPP with scripted leaves: the same
  events tick by tick, the same blackboard values.

BT.CPP's behaviour is read from BT.CPP (the harness imports nothing of smtbt).
"""

from __future__ import annotations

import dataclasses
import functools
import os
import random
import re

import pytest

from blackboard_gen import (random_case, random_output_case, random_subtree_case,
                            random_subtree_entry_case, start_values)
from btcpp_gen import MISSION
from btcpp_harness import (OutputPort, RandomChooser, ScriptedChooser, ScriptTick,
                           models_from_mission, run_tree)
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.export.btcpp_xml import to_xml
from smtbt.compiler import compile_system, library
from smtbt.mission import ERROR_EVENTS
from smtbt.runs import match_run, random_states
from smtbt.system import DOMAIN, ERROR
from smtbt.tree import to_text

bt = pytest.importorskip("behaviortreepy")

TICKS = 8
COUNT = int(os.environ.get("SMTBT_BLACKBOARD_LOCKSTEP", "320"))


def _board(board, values: dict):
    bb = bt.Blackboard.create()
    for name, t, _ in board:
        getattr(bb, f"set_{t}")(name, values[name])
    return bb


def _read(bb, board) -> dict[str, str | None]:
    """Every variable's value as text; None: the entry is empty (SetBlackboard of a string)."""
    out = {}
    for name, _, _ in board:
        try:
            out[name] = bb.get_string(name)
        except RuntimeError:
            out[name] = None
    return out


def _indices(system, board, snapshot: dict[str, str]) -> dict[int, int] | None:
    """The snapshot as variable indices -> domain index; None if a value is outside."""
    out = {}
    names = system.var_names
    for name, _, _ in board:
        d = system.mission.variable(name)
        text = snapshot[name]
        if text is None:
            return None
        try:
            value = text if d.type == "string" else int(text)
        except ValueError:
            return None
        i = d.index(value)
        if i is None:
            return None
        out[names.index(name)] = i
    return out


class Snapshots(RandomChooser):
    """Random choices; the blackboard read at every leaf event and at every tick's end."""

    def __init__(self, rng, bb, board):
        super().__init__(rng)
        self.bb, self.board = bb, board
        self.at_events: list[list[dict]] = [[]]
        self.at_ends: list[dict] = []

    def on_event(self, tick, instance, event):
        self.at_events[-1].append(_read(self.bb, self.board))

    def on_tick_end(self, tick, status):
        self.at_ends.append(_read(self.bb, self.board))
        self.at_events.append([])

    def on_error(self, tick):
        """The blackboard after the exception, before ~Tree() halts (and runs _onHalted)."""
        self.at_error = _read(self.bb, self.board)


def observed(run, snaps: Snapshots, bb, board):
    """(events, ends, blackboard snapshots) of a BT.CPP run, labelled as the system labels it."""
    events, ends, values = [], [], []
    for i, tick in enumerate(run.ticks):
        names = [e for _, e in tick.events]
        at = snaps.at_events[i]
        if tick.status == "ERROR":
            events += names + [frozenset(ERROR_EVENTS)]
            ends += [False] * (len(names) + 1)
            values += at + [snaps.at_error]
            break
        if not names:
            names, at = ["idle"], [snaps.at_ends[i]]
        events += names
        ends += [False] * (len(names) - 1) + [True]
        values += at
    return events, ends, values


MAX_TRANSITIONS = 10_000     # a larger random tree (1 in 320) costs more than the rest


def _case(seed: int, make=random_case):
    if make in (random_subtree_case, random_subtree_entry_case):
        return _subtree_case(seed, make)
    return _compiled(seed, make, MAX_TRANSITIONS)


@functools.cache
def _compiled(seed: int, make, most: int):
    """The seed's case and its system (None: refused); cached, since three tests (both
    directions and the symbolic encoding) run the same seeds."""
    board, mission, tree = make(seed)
    limit = library.MAX_TRANSITIONS
    library.MAX_TRANSITIONS = most      # refused beyond: a skip, as a refusal
    try:
        system = compile_system(mission, tree)
    except CompileError:
        return None
    finally:
        library.MAX_TRANSITIONS = limit
    return board, mission, tree, system


def _stopped_outside(system, m, events, ends, values) -> bool:
    """Where BT.CPP's run leaves the system, had the system stopped outside a domain (a value
    BT.CPP held between two events, never seen at one)? Then BT.CPP goes on and we do not.
    (The states before the mismatching event's values are compared: a stop keeps the
    values it had.)"""
    want = events[m.mismatch]
    names = {want} if isinstance(want, str) else set(want)
    st = stepper(system)
    i = m.mismatch
    before = match_run(system, events[:i], ends[:i], values[:i]).frontier if i else m.frontier
    for state in before:
        if system.locations[state[0]].kind == DOMAIN:
            return True
        for tr, succ in st.successors(state):
            if system.locations[succ[0]].kind == DOMAIN and (
                    system.events[succ[3]] in names or system.events[succ[3]] in ERROR_EVENTS):
                # the event BT.CPP goes on with, or the stop (an UnsetBlackboard that a later
                # script undoes before any leaf sees it)
                return True
    return False


def check_btcpp_run(seed: int, make=random_case, case=None, prepare=None) -> str:
    """'ok', 'domain' (the system stops where BT.CPP leaves the domain) or 'skip'. ``case``:
    the compiled case (else ``make``'s, compiled); ``prepare(xml, models)``: what BT.CPP runs
    instead of the system's XML and the mission's models."""
    case = _case(seed, make) if case is None else case
    if case is None:
        return "skip"
    board, mission, tree, system = case
    rng = random.Random(seed)
    start = start_values(rng, board)
    bb = _board(board, start)
    snaps = Snapshots(rng, bb, board)
    xml, models = to_xml(system), models_from_mission(mission)
    if prepare is not None:
        xml, models = prepare(xml, models)
    run = run_tree(xml, models, list(mission.conditions),
                   {"C1": rng.random() < 0.5, "C2": True}, list(mission.volatile), snaps,
                   TICKS, blackboard=bb, stop_on_error=True)
    events, ends, snapshots = observed(run, snaps, bb, board)
    values = []
    for i, snap in enumerate(snapshots):
        got = _indices(system, board, snap)
        if got is None:
            # BT.CPP left the declared domain: the system must have stopped by now
            # (the node ran before the tick ended, so the last event's tick end is either)
            m = match_run(system, events[:i], ends[:i - 1] + [None], values)
            # (a script that throws after it left the domain stops as an error: either stop)
            assert m.mismatch is None and any(
                system.locations[s[0]].kind in (DOMAIN, ERROR) for s in m.frontier), (
                seed, to_text(tree), start, events[:i + 1], snapshots[:i + 1])
            return "domain"
        values.append(got)
    m = match_run(system, events, ends, values)
    if m.mismatch is not None and _stopped_outside(system, m, events, ends, values):
        return "domain"
    assert m.mismatch is None, (
        f"seed {seed}: {to_text(tree)} from {start}: BT.CPP's run leaves the system at event "
        f"{m.mismatch}: {events[:m.mismatch + 1]}, blackboard {snapshots[:m.mismatch + 1]}, "
        f"error {run.error}")
    return "error" if run.error else "ok"


@pytest.mark.parametrize("chunk", range(4))
def test_btcpp_runs_are_runs_of_the_system(chunk: int):
    counts: dict[str, int] = {}
    for seed in range(chunk, COUNT, 4):
        what = check_btcpp_run(seed)
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())     # the chunk's seeds; most compile, some stop, some throw
    assert counts.get("skip", 0) < n // 10, counts
    assert counts.get("ok", 0) > n // 2 and counts.get("error", 0) >= n // 40, counts
    assert counts.get("domain", 0) >= n // 40, counts


def symbolic_admits(system, events, ends, values) -> bool:
    """Does the symbolic encoding (Z3) have a path with these events, tick ends and values?"""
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
        names = [event] if isinstance(event, str) else sorted(event)
        solver.add(z3.Or([s.ev == enc.ev_val(enc.event_index[e]) for e in names]))
        at_start = z3.Or(*[s.pc == enc.pc_val(pc) for pc in starts]) if starts else \
            z3.BoolVal(False, enc.ctx)
        solver.add(at_start if end else z3.Not(at_start))
        for k, v in values[i - 1].items():
            solver.add(path.states[i - 1].ctrs[k] == enc.var_val(k, v))
    return solver.check() == z3.sat


@pytest.mark.parametrize("chunk", range(2))
def test_btcpp_runs_are_runs_of_the_symbolic_encoding(chunk: int):
    """Every 8th case the symbolic engine encodes (no string variable), its BT.CPP run asked
    of the Z3 encoding, values included; and a run with one value changed is not admitted."""
    checked = sum(_symbolic_sample(seed) for seed in range(chunk * 4, COUNT, 8))
    assert checked >= COUNT // 40


def _symbolic_sample(seed: int, most: int | None = None) -> bool:
    """The seed's BT.CPP run is a path of the Z3 encoding, and with one value changed it is
    not (False: the symbolic engine refuses the case, BT.CPP left a domain, or the system
    has more than ``most`` transitions)."""
    from smtbt.verify.symbolic.scripts import refusal
    for _ in (0,):
        case = _case(seed)
        if case is None or refusal(case[3]) is not None or (
                most is not None and len(case[3].transitions) > most):
            return False
        board, mission, tree, system = case
        rng = random.Random(seed)
        bb = _board(board, start_values(rng, board))
        snaps = Snapshots(rng, bb, board)
        run = run_tree(to_xml(system), models_from_mission(mission), list(mission.conditions),
                       {"C1": rng.random() < 0.5, "C2": True}, list(mission.volatile), snaps,
                       TICKS, blackboard=bb, stop_on_error=True)
        events, ends, snapshots = observed(run, snaps, bb, board)
        values = [_indices(system, board, snap) for snap in snapshots]
        if any(v is None for v in values):
            return False                      # left the domain: the explicit test's case
        assert symbolic_admits(system, events, ends, values), (seed, to_text(tree), events)
        k, v = next(iter(values[-1].items()))
        size = system.variables[k].size
        bad = values[:-1] + [{**values[-1], k: (v + 1) % size}]
        if match_run(system, events, ends, bad).mismatch is not None:
            assert not symbolic_admits(system, events, ends, bad), (seed, to_text(tree))
        return True
    return False


# -- smtbt -> BT.CPP -----------------------------------------------------------------------


def _script(system, states):
    """Per whole tick (and the error, if any): the scripted events; the volatile C1 of each
    tick; where the run stopped with an error, the events of its last, unfinished tick."""
    st = stepper(system)
    ticks, cur, volatile, stopped = [], [], {}, False
    seen, cur_seen = [], []          # the values at each leaf event, of whole ticks / the last
    for i in range(1, len(states)):
        before, after = states[i - 1], states[i]
        pc, conds, vals, ev = before
        if st.starts[pc] and ev != -1:
            for c in st.havoc(conds & ~st.volatile_mask):
                if any(t == after for _, t in st.successors((pc, c, vals, -1))):
                    volatile = {"C1": bool(c >> system.conditions.index("C1") & 1)}
                    break
        src = system.locations[pc]
        if src.kind in (ERROR, DOMAIN):
            stopped = src.kind
            break
        event = system.events[after[3]]
        if event != "idle":
            cur.append(((src.instance or src.name), event))
            cur_seen.append(vals)
        if system.locations[after[0]].tick_start:
            ticks.append(ScriptTick(cur, None, volatile))
            seen += cur_seen
            cur, volatile, cur_seen = [], {}, []
    return ticks, cur, volatile, stopped, seen, cur_seen


class SnapshotsScripted(ScriptedChooser):
    """A scripted chooser that also reads the blackboard at every leaf event."""

    def __init__(self, ticks, bb, board, written=()):
        super().__init__(ticks)
        self.bb, self.board, self.seen = bb, board, []
        self.written = list(written)      # the system run's free outputs, in order

    def value(self, instance, port, values):
        return self.written.pop(0) if self.written else values[0]

    def on_event(self, tick, instance, event):
        self.seen.append(_read(self.bb, self.board))
        super().on_event(tick, instance, event)


def _replay(system, board, states, prepare=None, values_written=()) -> str:
    """Replay a system run in BT.CPP (``prepare``: as :func:`check_btcpp_run`'s;
    ``values_written``: what the free output ports write, in order)."""
    ticks, last, volatile, stopped, seen, last_seen = _script(system, states)
    if stopped == DOMAIN:
        return "domain"         # BT.CPP goes on where the declaration is left: not replayed
    if stopped:
        ticks.append(ScriptTick(last, None, volatile))
        seen += last_seen
    start = states[0]
    names = system.var_names
    # the blackboard before the first tick: a start valuation that leads to states[0]
    at = system.initial.index((start[0], start[2]))
    before = next(vals for i, vals in system.initial_starts if i == at)
    values = {}
    for name, t, _ in board:
        d = system.mission.variable(name)
        v = d.values[before[names.index(name)]]
        values[name] = bool(v) if t == "bool" else v
    bb = _board(board, values)
    init = {c: bool(start[1] >> i & 1) for i, c in enumerate(system.conditions)}
    chooser = SnapshotsScripted(ticks, bb, board, values_written)
    xml, models = to_xml(system), models_from_mission(system.mission)
    if prepare is not None:
        xml, models = prepare(xml, models)
    run = run_tree(xml, models, list(system.conditions), init, list(system.volatile), chooser,
                   len(ticks), blackboard=bb, stop_on_error=True)
    text = to_text(system.tree)
    if stopped:
        assert run.error is not None and [t.events for t in run.ticks] == \
            [t.events for t in ticks], (text, values, run.error, ticks)
        _same_values(system, board, chooser.seen, seen, text)
        return "error"
    assert chooser.mismatch is None and run.error is None, (text, values, chooser.mismatch,
                                                            run.error)
    assert [t.events for t in run.ticks] == [t.events for t in ticks], text
    _same_values(system, board, chooser.seen, seen, text)
    return "ok"


def _same_values(system, board, observed, seen, text):
    """The blackboard at every leaf event: the values of the state the event leaves from."""
    names = system.var_names
    assert len(observed) == len(seen), text
    for got, vals in zip(observed, seen):
        want = {name: system.mission.variable(name).values[vals[names.index(name)]]
                for name, _, _ in board}
        for name, t, _ in board:
            assert str(int(want[name]) if t != "string" else want[name]) == got[name], (
                text, want, got)


def _replay_counts(seeds, make=random_case) -> dict[str, int]:
    """Per outcome of :func:`_replay`, how many of the seeds' systems (``make``'s cases; the
    ones the compiler refuses passed over) replay a random 30-step run so in BT.CPP."""
    counts: dict[str, int] = {}
    for seed in seeds:
        case = _case(seed, make)
        if case is None:
            continue
        board, _, _, system = case
        what = _replay(system, board, random_states(system, 30, random.Random(seed)))
        counts[what] = counts.get(what, 0) + 1
    return counts


@pytest.mark.parametrize("chunk", range(2))
def test_system_runs_replay_in_btcpp(chunk: int):
    counts = _replay_counts(range(chunk, COUNT // 2, 2))
    n = sum(counts.values())
    assert counts.get("ok", 0) > n // 2 and counts.get("error", 0) >= n // 40, counts


def test_mission_is_the_lockstep_mission():
    _, mission, _ = random_case(0)
    assert mission.actions == MISSION.actions and mission.blackboard


# -- Switch's comparison, against BT.CPP's own ------------------------------------------------

_PIECES = ["5", "05", "+5", "-5", " ", "5.0", "5e0", "0x5", "abc", "nan", "inf", "1", "",
           "5.0000001", "99999999999", "kitchen", ".", "e", "x"]


def _btcpp_switch(variable: str, case: str) -> bool:
    """Does BT.CPP's Switch2 take case_1 for this (string) variable?"""
    from xml.sax.saxutils import quoteattr
    bb = bt.Blackboard.create()
    bb.set_string("v", variable)
    xml = (f'<root BTCPP_format="4"><BehaviorTree ID="Main"><Switch2 variable="{{v}}" '
           f'case_1={quoteattr(case)} case_2="zz_none"><AlwaysSuccess/><AlwaysFailure/>'
           f'<AlwaysFailure/></Switch2></BehaviorTree></root>')
    tree = bt.BehaviorTreeFactory().create_tree_from_text(xml, bb)
    return tree.tick_once() == bt.NodeStatus.SUCCESS


def test_switch_compares_as_btcpp_does():
    """``switch_equal`` (CheckStringEquality) on 300 random pairs of number-like strings:
    the case BT.CPP's Switch2 takes is the one smtbt's takes."""
    from smtbt.script.values import switch_equal
    rng = random.Random(18)
    for _ in range(300):
        a = "".join(rng.choice(_PIECES) for _ in range(rng.randint(1, 2)))
        b = "".join(rng.choice(_PIECES) for _ in range(rng.randint(1, 2)))
        if rng.random() < 0.3:
            b = a
        assert switch_equal(a, b, {}) == _btcpp_switch(a, b), (a, b)


# -- SubTree blackboards: remapping, literals, _autoremap, @ ----------------------------------

SUBTREE_COUNT = int(os.environ.get("SMTBT_SUBTREE_LOCKSTEP", "100"))


@functools.lru_cache(maxsize=None)
def _subtree_case(seed: int, make=random_subtree_case):
    """A SubTree case compiled once for both directions (beyond 2000 transitions: a skip; 1
    in 16 is, and those cost half the compile time)."""
    return _compiled(seed, make, 2000)


def test_subtree_runs_are_runs_of_the_system():
    """Random trees with ``<SubTree>`` nodes (``blackboard_gen.random_subtree_case``: remapped
    ports ``p="{v}"`` and ``v="{=}"``, literal ports, ``_autoremap``, ``@v``, a subtree's own
    entries, a SubTree inside a SubTree, scripts and pre/post attributes inside and on the
    SubTree node) run in BT.CPP; every run is a run of the system, the root blackboard's
    values (read from BT.CPP) included."""
    counts: dict[str, int] = {}
    for seed in range(SUBTREE_COUNT):
        what = check_btcpp_run(seed, random_subtree_case)
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())     # 100 seeds: 61 ok, 20 throw, 9 domain, 10 refused
    assert counts.get("skip", 0) <= n // 8, counts
    assert counts.get("ok", 0) > n // 2 and counts.get("error", 0) >= n // 20, counts


def test_subtree_system_runs_replay_in_btcpp():
    """Random runs of those systems replay in BT.CPP: the same events, the same values."""
    counts = _replay_counts(range(0, SUBTREE_COUNT, 2), random_subtree_case)
    n = sum(counts.values())
    assert counts.get("ok", 0) > n // 2 and counts.get("error", 0) >= n // 40, counts


SUBTREE_ENTRY_COUNT = int(os.environ.get("SMTBT_SUBTREE_ENTRY_LOCKSTEP", "30"))


def test_subtree_entry_nodes_are_btcpps():
    """Inside ``<SubTree>`` nodes (``blackboard_gen.random_subtree_entry_case``), the
    entry-updated nodes and the Loops name their ``entry``, ``queue`` and ``value`` as the
    subtree sees them (remapped, autoremapped, ``@``, its own): BT.CPP's runs are runs of the
    system, the root blackboard's values included, and random runs of the system replay in
    BT.CPP with the same events and values."""
    counts: dict[str, int] = {}
    for seed in range(SUBTREE_ENTRY_COUNT):
        what = check_btcpp_run(seed, random_subtree_entry_case)
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())     # 40 seeds: 19 run through, 13 throw, 1 domain, 7 refused
    assert counts.get("skip", 0) <= n // 4, counts
    assert counts.get("ok", 0) + counts.get("error", 0) > n // 2, counts
    replayed = _replay_counts(range(0, SUBTREE_ENTRY_COUNT, 3), random_subtree_entry_case)
    assert replayed.get("ok", 0) > sum(replayed.values()) // 2, replayed


# -- the fourth slice: WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate, LoopInt, LoopBool

ENTRY_COUNT = int(os.environ.get("SMTBT_ENTRY_LOCKSTEP", "24"))


def test_entry_nodes_btcpp_runs_are_runs_of_the_system():
    """Seeds from ENTRY_SEEDS draw the updated-nodes, the Loops and the async Sequence /
    Fallback (tests/blackboard_gen.py); BT.CPP's runs, blackboard included, are runs of the
    system (SMTBT_ENTRY_LOCKSTEP=100: 68 run through, 13 throw, 10 leave a domain, 9 are
    refused, none differs)."""
    from blackboard_gen import ENTRY_SEEDS
    counts: dict[str, int] = {}
    for seed in range(ENTRY_SEEDS, ENTRY_SEEDS + ENTRY_COUNT):
        what = check_btcpp_run(seed)
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())
    assert counts.get("skip", 0) < n // 5 and counts.get("ok", 0) > n // 2, counts


def test_entry_nodes_btcpp_runs_are_runs_of_the_symbolic_encoding():
    from blackboard_gen import ENTRY_SEEDS
    # (a system beyond 500 transitions costs Z3 20 s: seed 100030, with SMTBT_ENTRY_LOCKSTEP=36)
    checked = sum(_symbolic_sample(seed, 500) for seed in range(ENTRY_SEEDS,
                                                                ENTRY_SEEDS + ENTRY_COUNT, 2))
    assert checked >= 6, checked


def test_entry_nodes_system_runs_replay_in_btcpp():
    from blackboard_gen import ENTRY_SEEDS
    counts = _replay_counts(range(ENTRY_SEEDS, ENTRY_SEEDS + ENTRY_COUNT // 2))
    assert counts.get("ok", 0) > sum(counts.values()) // 2, counts


# A queue variable (q = { type = "queue", ... }) cannot be set nor read from Python
# (behaviortreepy has no SharedQueue), so these trees fill it with a Script first: the
# Loop's port creates the entry typed SharedQueue<int> when the tree is created, and the
# script's string goes through its converter (measured). BT.CPP's events and n's values at
# every event must be a run of the system, whatever q's declared start.
QUEUE_BOARD = ('[blackboard]\nn = { type = "int", min = 0, max = 3, init = 0 }\n'
               'b = "bool"\nq = { type = "queue", of = "int", min = 0, max = 3, max_length = 3 }\n'
               'p = { type = "queue", of = "bool", max_length = 2 }\n')
QUEUE_TREES = [
    '(Sequence (Script code="q := \'1;2;3\'") (LoopInt queue="{q}" value="{n}" A))',
    '(Sequence (Script code="q := \'1;2;3\'") (LoopInt queue="{q}" value="{n}" '
    '(ScriptCondition code="n != 2")) D)',
    '(Sequence (Script code="q := \'3\'") (LoopInt queue="{q}" value="{n}" if_empty=FAILURE '
    '(Sequence A (ScriptCondition code="n == 3"))) D)',
    '(Sequence (Script code="q := \'\'") (LoopInt queue="{q}" value="{n}" if_empty=SKIPPED A) '
    'D)',
    '(Sequence (Script code="q := \'0;1\'") (LoopInt queue="{q}" value="{n}" '
    '(Sequence B (Script code="q = \'2\'"))))',
    '(Sequence (Script code="p := \'true;0\'") (LoopBool queue="{p}" value="{b}" '
    '(Sequence (ScriptCondition code="b") A)) D)',
    '(Sequence (Script code="q := \'2;1\'") (WasEntryUpdated entry="n") '
    '(LoopInt queue="{q}" value="{n}" (SkipUnlessUpdated entry="n" A)))',
    '(Sequence (Script code="q := \'1;x\'") (LoopInt queue="{q}" value="{n}" A))',
]


@pytest.mark.parametrize("text", QUEUE_TREES)
def test_queue_loops_are_btcpps(text):
    from blackboard_gen import mission_text
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    mission = parse_mission(mission_text([]).replace("[blackboard]\n", "") + QUEUE_BOARD,
                            "queue.toml")
    board = [("n", "int", {"type": "int", "min": 0, "max": 3, "init": 0}),
             ("b", "bool", {"type": "bool", "init": False})]
    tree = parse_tree(text)
    for seed in range(3):
        what = check_btcpp_run(seed, case=(board, mission, tree, compile_system(mission, tree)))
        assert what in ("ok", "error"), (text, what)


# -- Action output ports: setOutput of a literal or of any value of the domain ----------------

OUTPUT_COUNT = int(os.environ.get("SMTBT_OUTPUT_LOCKSTEP", "100"))
_PORT_O = re.compile(r'(<Put\b[^>]*?)\s+o="[^"]*"')


def check_output_run(seed: int) -> str:
    """One ``random_output_case`` run in BT.CPP: each ``Put`` writes its output port as
    ``setOutput`` does (the harness's ``OutputPort``: ``Blackboard::set<T>`` on the node's own
    blackboard, through a SubTree's remapping; a free output's value the random chooser's);
    the run, the root blackboard after every event included, is a run of the system."""
    case, prepare = _output_case(seed)
    if case is None:
        return "skip"
    return check_btcpp_run(seed, case=case, prepare=prepare)


@functools.lru_cache(maxsize=None)
def _output_case(seed: int):
    """(the compiled case or None, what BT.CPP runs: ``prepare(xml, models)``)."""
    board, mission, tree, outputs = random_output_case(seed)
    case = _compiled_case(seed, board, mission, tree)

    def prepare(xml: str, models):
        # behaviortreepy's simple actions declare no ports: the attribute goes to the model
        per = models["Put"]
        for inst, (text, kind, values) in outputs.items():
            per[inst] = dataclasses.replace(per.get(inst, per.get("*")),
                                            outputs=[OutputPort("o", text, kind, values)])
        return _PORT_O.sub(r"\1", xml), models
    return case, prepare


def _compiled_case(seed: int, board, mission, tree):
    limit = library.MAX_TRANSITIONS
    library.MAX_TRANSITIONS = 2000
    try:
        return board, mission, tree, compile_system(mission, tree)
    except CompileError:
        return None
    finally:
        library.MAX_TRANSITIONS = limit


def test_output_port_runs_are_runs_of_the_system():
    """Random trees whose ``Put`` actions write output ports (a literal of the variable's
    type, sometimes outside its domain, or ``"*"``, any value; some inside a SubTree that
    remaps the entry) run in BT.CPP 4.8.2; every run is a run of the system, the root
    blackboard (read from BT.CPP at every event) included."""
    counts: dict[str, int] = {}
    for seed in range(OUTPUT_COUNT):
        what = check_output_run(seed)
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())
    assert counts.get("skip", 0) <= n // 8, counts
    assert counts.get("ok", 0) > n // 2 and counts.get("domain", 0) >= n // 40, counts


def test_output_port_runs_are_runs_of_the_symbolic_encoding():
    """The output cases the symbolic engine encodes (no string variable): each BT.CPP run is
    a path of the Z3 encoding, values included; one value changed at the end is not."""
    from smtbt.verify.symbolic.scripts import refusal
    checked = 0
    for seed in range(0, OUTPUT_COUNT, 2):
        if checked == OUTPUT_COUNT // 10:     # Z3 over 8 ticks: ~0.3 s a case
            break
        case, prepare = _output_case(seed)
        if case is None or refusal(case[3]) is not None:
            continue
        board, mission, tree, system = case
        rng = random.Random(seed)
        bb = _board(board, start_values(rng, board))
        snaps = Snapshots(rng, bb, board)
        xml, models = prepare(to_xml(system), models_from_mission(mission))
        run = run_tree(xml, models, list(mission.conditions), {"C1": rng.random() < 0.5,
                       "C2": True}, list(mission.volatile), snaps, TICKS, blackboard=bb,
                       stop_on_error=True)
        events, ends, snapshots = observed(run, snaps, bb, board)
        values = [_indices(system, board, snap) for snap in snapshots]
        if any(v is None for v in values):
            continue                          # left the domain: the explicit test's case
        assert symbolic_admits(system, events, ends, values), (seed, to_text(tree), events)
        k, v = next(iter(values[-1].items()))
        bad = values[:-1] + [{**values[-1], k: (v + 1) % system.variables[k].size}]
        if match_run(system, events, ends, bad).mismatch is not None:
            assert not symbolic_admits(system, events, ends, bad), (seed, to_text(tree))
        checked += 1
    assert checked >= OUTPUT_COUNT // 10, checked


def _free_writes(system, states, outputs) -> list:
    """The values the system run's free outputs write, in order: the first step of each
    ``Put_s`` transition of a writer with ``"*"`` is ``entry := literal``."""
    st = stepper(system)
    out = []
    for before, after in zip(states, states[1:]):
        loc = system.locations[before[0]]
        spec = outputs.get(loc.instance or "")
        if system.events[after[3]] != "Put_s" or spec is None or len(spec[2]) < 2:
            continue
        tr = next(tr for tr, succ in st.successors(before) if succ == after)
        literal = tr.script.steps[0][1].text.partition(":=")[2].strip()
        out.append(literal.strip("'") if literal.startswith("'") else
                   literal == "true" if literal in ("true", "false") else int(literal))
    return out


def test_output_port_system_runs_replay_in_btcpp():
    """Random runs of the output cases' systems replay in BT.CPP, each free output writing
    the value the run chose: the same events, the same values at every event."""
    counts: dict[str, int] = {}
    for seed in range(0, OUTPUT_COUNT, 2):
        case, prepare = _output_case(seed)
        if case is None:
            continue
        board, _, _, system = case
        states = random_states(system, 30, random.Random(seed))
        outputs = random_output_case(seed)[3]
        what = _replay(system, board, states, prepare, _free_writes(system, states, outputs))
        counts[what] = counts.get(what, 0) + 1
    n = sum(counts.values())
    assert counts.get("ok", 0) > n // 2, counts
