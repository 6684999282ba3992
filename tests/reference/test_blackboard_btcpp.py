"""Lockstep with the real BehaviorTree.CPP, blackboard included: seeded random trees that mix
every data node kind (``tests/blackboard_mixed.py``: Script, ScriptCondition, SetBlackboard,
UnsetBlackboard, Precondition, the pre/post attributes, Switch, counts from the blackboard,
the entry-updated nodes, the Loops, the async Sequence / Fallback, SubTree remapping,
``_autoremap``, ``@`` globals, action output ports) over random declared blackboards with
random start values, run in BT.CPP 4.8.2 (``behaviortreepy``, which evaluates the scripts
itself) and compared with the compiled system.

* BT.CPP -> smtbt: every observed run is a run of the system, and at every event the
  blackboard BT.CPP holds (read in the leaf's callback, or after the tick for an idle tick and
  after the exception for an error) is the state's values. A tick that throws ends the run;
  the system must then emit one of the ``*_error`` events. Where BT.CPP's blackboard leaves a
  variable's declared domain, the system must have stopped there (its ``domain`` outcome).
  A sample of them is asked of the symbolic engine's Z3 encoding, values included.
* smtbt -> BT.CPP: random runs of the system replay in BT.CPP with scripted leaves: the same
  events tick by tick, the same blackboard values.

BT.CPP's behaviour is read from BT.CPP (the harness imports nothing of smtbt). Beside the
mixed trees: Switch's string comparison against BT.CPP's own, and queue variables (which the
random blackboards cannot hold: behaviortreepy can neither set nor read a SharedQueue).
"""

from __future__ import annotations

import collections
import dataclasses
import os
import random
import re

import pytest

from blackboard_gen import mission_text, start_values
from blackboard_mixed import KINDS, literal_case, mixed_tree, random_mixed_case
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


def _board(board, values: dict):
    bb = bt.Blackboard.create()
    for name, t, _ in board:
        getattr(bb, f"set_{t}")(name, values[name])
    return bb


def _read(bb, board) -> dict[str, str | None]:
    """Every variable's value as text; None: the entry is empty (SetBlackboard of a string)."""
    out = {}
    for name, t, _ in board:
        try:      # a double exactly (its text has 6 decimals: 0.1 + 0.2 would read 0.300000)
            out[name] = repr(bb.get_double(name)) if t == "double" else bb.get_string(name)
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
            value = text if d.type == "string" else float(text) if d.type == "double" \
                else int(text)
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


MAX_TRANSITIONS = 1500     # beyond: a skip, as a refusal


def _compiled_case(board, mission, tree):
    """(board, mission, tree, system), or None where the compiler refuses the tree."""
    limit = library.MAX_TRANSITIONS
    library.MAX_TRANSITIONS = MAX_TRANSITIONS
    try:
        return board, mission, tree, compile_system(mission, tree)
    except CompileError:
        return None
    finally:
        library.MAX_TRANSITIONS = limit


def _stopped_outside(system, m, events, ends, values) -> bool:
    """Where BT.CPP's run leaves the system, had the system stopped outside a domain (a value
    BT.CPP held between two events, never seen at one)? Then BT.CPP goes on and we do not.
    (The states before the mismatching event's values are compared: a stop keeps the
    values it had.)"""
    want = events[m.mismatch]
    names = {want} if isinstance(want, str) else set(want)
    st = stepper(system)
    i = m.mismatch
    before = match_run(system, events[:i], ends[:i], values[:i]).frontier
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


def check_btcpp_run(seed: int, case, prepare=None) -> str:
    """'ok', 'error' (BT.CPP throws, the system stops with an error) or 'domain' (the system
    stops where BT.CPP leaves the domain). ``case``: the compiled case; ``prepare(xml,
    models)``: what BT.CPP runs instead of the system's XML and the mission's models."""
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



def symbolic_sample(seed: int, case, prepare) -> bool:
    """The seed's BT.CPP run is a path of the Z3 encoding, and with one value changed it is
    not (False: the symbolic engine refuses the case, or BT.CPP left a domain)."""
    from smtbt.verify.symbolic.scripts import refusal
    board, mission, tree, system = case
    if refusal(system) is not None:
        return False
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
        return False                      # left the domain: the explicit check's case
    assert symbolic_admits(system, events, ends, values), (seed, to_text(tree), events)
    k, v = next(iter(values[-1].items()))
    bad = values[:-1] + [{**values[-1], k: (v + 1) % system.variables[k].size}]
    if match_run(system, events, ends, bad).mismatch is not None:
        assert not symbolic_admits(system, events, ends, bad), (seed, to_text(tree))
    return True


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
            shown = want[name] if t == "string" else repr(float(want[name])) \
                if t == "double" else str(int(want[name]))
            assert shown == got[name], (text, want, got)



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




# -- the mixed trees --------------------------------------------------------------------------

MIXED_COUNT = int(os.environ.get("SMTBT_BLACKBOARD_LOCKSTEP", "528"))
CHUNKS = 8
SYMBOLIC_PER_CHUNK = 3      # BT.CPP runs per chunk also asked of the Z3 encoding
SYMBOLIC_MOST = 300         # of systems up to this many transitions (Z3 over 8 ticks)
_PORT_O = re.compile(r'(<Put\b[^>]*?)\s+o="[^"]*"')


def writers(outputs):
    """``prepare(xml, models)`` for a case's output-port writers: each ``Put`` writes its
    port as ``setOutput`` does (the harness's ``OutputPort``: ``Blackboard::set<T>`` on the
    node's own blackboard, through a SubTree's remapping; a free output's value the chooser's).
    behaviortreepy's simple actions declare no ports, so the attribute goes to the model."""
    def prepare(xml: str, models):
        per = models["Put"]
        for inst, (text, kind, values) in outputs.items():
            per[inst] = dataclasses.replace(per.get(inst, per.get("*")),
                                            outputs=[OutputPort("o", text, kind, values)])
        return _PORT_O.sub(r"\1", xml), models
    return prepare


def mixed_lockstep(seed: int, ask_z3: bool) -> tuple[str, str | None, bool]:
    """One mixed seed in both directions: (what BT.CPP's run was, what the replay of a random
    30-step run of the system was, whether the Z3 encoding was asked: if ``ask_z3`` and the
    symbolic engine encodes the system, of at most SYMBOLIC_MOST transitions);
    ('skip', None, False) where the compiler refuses the tree. The case is compiled once."""
    board, mission, tree, outputs = random_mixed_case(seed)
    case = _compiled_case(board, mission, tree)
    if case is None:
        return "skip", None, False
    prepare = writers(outputs)
    seen = check_btcpp_run(seed, case, prepare)
    system = case[3]
    states = random_states(system, 30, random.Random(seed))
    replayed = _replay(system, board, states, prepare, _free_writes(system, states, outputs))
    asked = ask_z3 and seen != "domain" and len(system.transitions) <= SYMBOLIC_MOST and \
        symbolic_sample(seed, case, prepare)
    return seen, replayed, asked


@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_mixed_trees_are_btcpps_both_ways(chunk: int):
    """The chunk's seeds (every CHUNKS-th of MIXED_COUNT): every BT.CPP run is a run of the
    system, blackboard values at every event included; every random run of the system
    replays in BT.CPP with the same events and values; the first SYMBOLIC_PER_CHUNK BT.CPP
    runs the symbolic engine encodes are paths of its Z3 encoding. One test per chunk does
    all three, so a seed compiles once even when pytest-xdist spreads the tests over
    workers."""
    seen: collections.Counter = collections.Counter()
    replayed: collections.Counter = collections.Counter()
    asked = 0
    for seed in range(chunk, MIXED_COUNT, CHUNKS):
        what, again, z3 = mixed_lockstep(seed, asked < SYMBOLIC_PER_CHUNK)
        seen[what] += 1
        replayed[again] += again is not None
        asked += z3
    n = sum(seen.values())      # 66 seeds: ~38 run through, ~20 throw, ~5 leave a domain
    assert seen["skip"] <= n // 8, seen
    assert seen["ok"] > n // 3 and seen["error"] >= n // 20 and seen["domain"] >= n // 40, seen
    assert replayed["ok"] > n // 3 and replayed["error"] >= n // 20, replayed
    assert replayed["ok"] + replayed["error"] >= n * 2 // 3, replayed
    assert asked >= SYMBOLIC_PER_CHUNK // 2, asked


# trees on which the mixed lockstep found a difference (SMTBT_BLACKBOARD_LOCKSTEP=1400; the
# seed, as the generator drew it then), each fixed in the node rules with a unit test, kept
# as text and checked in both directions whatever their size: (board, tree, outputs, what
# each Put writes in the mission)
FOUND = {
    # a Precondition whose child was SKIPPED ticks it again without its script
    # (tests/unit/test_blackboard_nodes.py)
    278: ([("s0", "string", {"type": "string", "values": ["b", "a", "kitchen"], "init": "b"})],
          '(AsyncFallback (Precondition if="s0 != \'a\'" else=SUCCESS (SequenceWithMemory '
          '_while="s0 != \'kitchen\'" (SubTree ID=O0 p={s0} (Put name=w0 o={p})))) (SubTree '
          'ID=S1 s0="{=}" c0=a (Sequence (WasEntryUpdated entry={s0}) (ScriptCondition '
          'code="c0 != \'zz\'") (Script code="s0 := c0"))))',
          {"w0": ("{p}", "string", ["b", "a", "kitchen"])}, {"w0": "*"}),
    # a Repeat whose count dropped leaves its RUNNING child unhalted (the same file)
    674: ([("i0", "int", {"type": "int", "min": -1, "max": 3, "init": 0})],
          '(Fallback (LoopInt queue="2;0" value={i0} (Repeat num_cycles={i0} (Put name=w0 '
          'o={i0}))) (SubTree ID=S0 (Fallback C2 (Script code="l := 1") (ScriptCondition '
          'code="l == 1"))))', {"w0": ("{i0}", "int", [0])}, {"w0": "0"}),
    # a domain stop at the first event (the test's own comparison)
    943: ([("s0", "string", {"type": "string", "values": ["a", "kitchen"], "init": "kitchen"}),
           ("i1", "int", {"type": "int", "min": 0, "max": 3, "init": 0}),
           ("s2", "string", {"type": "string", "values": ["a", "b"]})],
          '(AsyncFallback (ReactiveFallback (LoopBool queue=1 (SubTree ID=S0 p0s0={s0} '
          'p0i1={i1} c0=kitchen (Fallback (Precondition if="@s2 != \'b\'" else=SKIPPED '
          '(Script code="p0s0 := \'kitchen\'; p0i1 = p0i1 - 1" _post="p0i1 := 3")) (Script '
          'code="l := 2") (ScriptCondition code="l != 1")))) (Put name=w0 o={i1} '
          '_onHalted="i1 := 1")))', {"w0": ("{i1}", "int", [0, 1, 2, 3])}, {"w0": "*"}),
    # an output port is not written where _successIf gives SUCCESS
    # (tests/unit/test_port_values.py)
    951: ([("b0", "bool", {"type": "bool", "init": False}),
           ("b1", "bool", {"type": "bool", "init": True})],
          '(Fallback (SubTree ID=S0 p0b0={b0} p0b1={b1} (Sequence A (ScriptCondition code="l '
          '!= 1") (ScriptCondition code="b0 == 1"))) (SkipUnlessUpdated entry=b1 '
          '(SequenceWithMemory _onFailure="b1 = true" (Put name=w0 o={b1} _successIf=b1))))',
          {"w0": ("{b1}", "bool", [False])}, {"w0": "false"}),
}


@pytest.mark.parametrize("seed", sorted(FOUND))
def test_mixed_trees_that_found_a_difference(seed: int):
    board, mission, tree, outputs = literal_case(*FOUND[seed])
    system = compile_system(mission, tree)
    prepare = writers(outputs)
    assert check_btcpp_run(seed, (board, mission, tree, system), prepare) in (
        "ok", "error", "domain")
    states = random_states(system, 30, random.Random(seed))
    assert _replay(system, board, states, prepare, _free_writes(system, states, outputs)) in (
        "ok", "error", "domain")


def test_mixed_trees_mix_every_kind():
    """Of the MIXED_COUNT trees, each data node kind (blackboard_mixed.KINDS: a node, an
    attribute or a port form) is in at least 1 in 40, and most trees hold 5 kinds or more."""
    held: collections.Counter = collections.Counter()
    per_tree = []
    for seed in range(MIXED_COUNT):
        text = to_text(mixed_tree(seed)[1])
        kinds = [k for k in KINDS if re.search(k, text)]
        held.update(kinds)
        per_tree.append(len(kinds))
    assert all(held[k] >= MIXED_COUNT // 40 for k in KINDS), held
    assert sorted(per_tree)[MIXED_COUNT // 2] >= 5, sorted(per_tree)


def test_mission_is_the_lockstep_mission():
    _, mission, _, _ = random_mixed_case(0)
    assert set(MISSION.actions) <= set(mission.actions) and mission.blackboard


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
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    mission = parse_mission(mission_text([]).replace("[blackboard]\n", "") + QUEUE_BOARD,
                            "queue.toml")
    board = [("n", "int", {"type": "int", "min": 0, "max": 3, "init": 0}),
             ("b", "bool", {"type": "bool", "init": False})]
    tree = parse_tree(text)
    for seed in range(3):
        what = check_btcpp_run(seed, (board, mission, tree, compile_system(mission, tree)))
        assert what in ("ok", "error"), (text, what)


# -- a Loop's value port and the entry's type, against BT.CPP's own ----------------------------

@pytest.mark.parametrize("kind, queue", [("LoopDouble", "1;2.5"), ("LoopInt", "1;2"),
                                         ("LoopBool", "1;0"), ("LoopString", "a;b")])
@pytest.mark.parametrize("var, setter", [("n", ("int", 1)), ("b", ("bool", True)),
                                         ("s", ("string", "a"))])
def test_a_loops_value_type_is_btcpps(kind, queue, var, setter):
    """The application's entry (n: set<int>, b: set<bool>, s: set<std::string>) and the
    Loop's ``value`` port: BT.CPP 4.8.2 refuses to create the tree exactly where smtbt
    refuses the tree quoting it; where both accept, BT.CPP's first tick leaves a value in the
    entry, and the value is in the variable's domain exactly where the system goes on
    (elsewhere the system stops at the pop with ``Loop_error``)."""
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    board = [("n", "int", {"type": "int", "min": 0, "max": 3, "init": 1}),
             ("b", "bool", {"type": "bool", "init": True}),
             ("s", "string", {"type": "string", "values": ["a", "b"], "init": "a"})]
    mission = parse_mission(mission_text(board), "m.toml")
    text = f'(Sequence ({kind} queue="{queue}" value="{{{var}}}" A) D)'
    xml = (f'<root BTCPP_format="4"><BehaviorTree ID="Main"><{kind} queue="{queue}" '
           f'value="{{{var}}}"><AlwaysSuccess/></{kind}></BehaviorTree></root>')
    bb = bt.Blackboard.create()
    getattr(bb, f"set_{setter[0]}")(var, setter[1])
    try:
        bt.BehaviorTreeFactory().create_tree_from_text(xml, bb).tick_exactly_once()
        refused = None
    except RuntimeError as e:
        refused = str(e)
    try:
        system = compile_system(mission, parse_tree(text))
    except CompileError as e:
        assert refused is not None and "initially created with type" in refused, (text, e)
        assert "BT.CPP refuses to create the tree" in e.message, e.message
        return
    assert refused is None, (text, refused)
    got = _indices(system, [b for b in board if b[0] == var], _read(bb, board))
    stops = [loc for loc in system.locations if loc.kind == DOMAIN]
    assert (got is None) == bool(stops), (text, _read(bb, board), stops)


# -- declared doubles (issue 18: "double is allowed where its values are a declared finite
# set"): the application's set<double> entry, read back exactly with get_double ---------------

DOUBLE_COUNT = 80


def test_declared_double_runs_are_btcpps_both_ways():
    """A ``double`` variable with a declared set of values (``blackboard_gen.
    random_double_case``: arithmetic in double, ``=`` of a string through the entry's stod
    converter, an int literal copied into the double, SetBlackboard of a literal or another
    entry, bare doubles cast to bool) beside the other kinds: every BT.CPP run, the double's
    exact value at every event included, is a run of the system (a value off the declared set,
    as 0.5 + 0.5 where 1.0 is not declared, is the system's domain stop); every random run of
    the system replays in BT.CPP."""
    from blackboard_gen import random_double_case
    seen: collections.Counter = collections.Counter()
    replayed: collections.Counter = collections.Counter()
    for seed in range(DOUBLE_COUNT):
        board, mission, tree = random_double_case(seed)
        case = _compiled_case(board, mission, tree)
        if case is None:
            seen["skip"] += 1
            continue
        seen[check_btcpp_run(seed, case)] += 1
        system = case[3]
        replayed[_replay(system, board, random_states(system, 30, random.Random(seed)))] += 1
    print(dict(seen), dict(replayed))
    assert seen["ok"] >= DOUBLE_COUNT // 4 and seen["domain"] >= 3 and seen["error"] >= 3, seen
    assert replayed["ok"] >= DOUBLE_COUNT // 4, replayed
