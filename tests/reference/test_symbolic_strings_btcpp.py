"""The symbolic engine's string and queue terms held to the real BehaviorTree.CPP
(``behaviortreepy`` 4.8.2, which evaluates the scripts itself), as
``test_blackboard_btcpp.py``'s symbolic sample does for ints and bools: seeded random trees
over two string variables, an int and a bool (``tests/symbolic_string_gen.py``: concatenation,
comparisons of strings with strings and numbers, ``?:`` on a string, strings into typed
entries, Switch cases), run in BT.CPP from a random start blackboard; every run, with the
blackboard's values at every event, is a path of the Z3 encoding (its initial states the
predicate of ``smtbt/verify/symbolic/starts.py``), and the same run with one value changed,
which the system does not have, is not. Then LoopInt over a queue variable that a Script fills
(behaviortreepy cannot set a SharedQueue from Python; the Loop's port makes the entry typed,
the script's string goes through its converter): BT.CPP's runs are paths of the encoding.

BT.CPP's behaviour is read from BT.CPP (the harness imports nothing of smtbt)."""

from __future__ import annotations

import random

import pytest

from blackboard_gen import mission_text, start_values
from btcpp_harness import models_from_mission, run_tree
from symbolic_string_gen import random_board, random_tree
from test_blackboard_btcpp import Snapshots, _board, _indices, observed, symbolic_admits
from smtbt.compiler import compile_system, library
from smtbt.errors import SmtbtError
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission_loader import parse_mission
from smtbt.runs import match_run
from smtbt.syntax.bt import parse_tree
from smtbt.verify.symbolic.scripts import refusal

bt = pytest.importorskip("behaviortreepy")

SEEDS = 24
TICKS = 6


def _run(board, mission, system, rng):
    bb = _board(board, start_values(rng, board))
    snaps = Snapshots(rng, bb, board)
    run = run_tree(to_xml(system), models_from_mission(mission), list(mission.conditions),
                   {"C1": rng.random() < 0.5, "C2": True}, list(mission.volatile), snaps,
                   TICKS, blackboard=bb, stop_on_error=True)
    events, ends, snapshots = observed(run, snaps, bb, board)
    return events, ends, [_indices(system, board, snap) for snap in snapshots]


def _case(seed: int):
    rng = random.Random(f"symstr-btcpp-{seed}")
    board, strings = random_board(rng)
    text = random_tree(rng, strings)
    limit, library.MAX_TRANSITIONS = library.MAX_TRANSITIONS, 300   # Z3 unrolls each one
    try:
        mission = parse_mission(mission_text(board), "strings.toml")
        system = compile_system(mission, parse_tree(text))
    except SmtbtError:
        return None
    finally:
        library.MAX_TRANSITIONS = limit
    return rng, board, mission, text, system


def test_btcpp_runs_with_strings_are_paths_of_the_symbolic_encoding():
    admitted = rejected = left = 0
    for seed in range(SEEDS):
        case = _case(seed)
        if case is None or refusal(case[4]) is not None:
            continue
        rng, board, mission, text, system = case
        events, ends, values = _run(board, mission, system, rng)
        if any(v is None for v in values):
            left += 1          # BT.CPP left a declared domain: the explicit lockstep's case
            continue
        assert symbolic_admits(system, events, ends, values), (seed, text, events, values)
        admitted += 1
        k = next(i for i, name in enumerate(system.var_names) if name == "s0")
        size = system.variables[k].size
        bad = values[:-1] + [{**values[-1], k: (values[-1][k] + 1) % size}]
        if size > 1 and match_run(system, events, ends, bad).mismatch is not None:
            assert not symbolic_admits(system, events, ends, bad), (seed, text)
            rejected += 1
    print(f"strings: {admitted} BT.CPP runs admitted, {rejected} changed runs rejected, "
          f"{left} left a domain")
    assert admitted >= SEEDS // 2 and rejected >= SEEDS // 4, (admitted, rejected, left)


QUEUE_BOARD = [("n", "int", {"type": "int", "min": 0, "max": 3}),
               ("s", "string", {"type": "string", "values": ["a", "5"]})]
QUEUE = 'q = { type = "queue", of = "int", min = 0, max = 3, max_length = 3 }\n'
QUEUE_TREES = [
    '(Sequence (Script code="q := \'2;0;1\'") (LoopInt queue="{q}" value="{n}" '
    '(Fallback (ScriptCondition code="n == s") A)) B)',
    '(Sequence (Script code="q := \'3;1\'") (LoopInt queue="{q}" value="{n}" if_empty="FAILURE" '
    '(Sequence A (Script code="s := n > 1 ? \'5\' : \'a\'"))) (Script code="q := \'1;x\'"))',
    '(ReactiveSequence (Script code="q := \'0;0;2\'") (LoopInt queue="{q}" value="{n}" '
    'if_empty="SKIPPED" (Sequence (ScriptCondition code="n + 1 == s") B)))',
]


@pytest.mark.parametrize("text", QUEUE_TREES)
def test_btcpp_queue_runs_are_paths_of_the_symbolic_encoding(text: str):
    mission = parse_mission(mission_text(QUEUE_BOARD) + QUEUE, "queue.toml")
    system = compile_system(mission, parse_tree(text))
    assert refusal(system) is None
    for seed in range(2):
        events, ends, values = _run(QUEUE_BOARD, mission, system, random.Random(seed))
        assert all(v is not None for v in values), (text, seed)
        assert symbolic_admits(system, events, ends, values), (text, seed, events, values)


UNSET_RANDOM = 6


def test_btcpp_runs_over_inferred_variables_are_paths_of_the_symbolic_encoding():
    """``test_unset_btcpp.py``'s trees (variables the mission does not declare, inferred,
    starting with no entry) and random ones of its generator: BT.CPP's ticks on an empty
    blackboard, each tick's root event or throw with the entries after it, are a path of the
    Z3 encoding (no entry: the unset case); the same with one value changed at the last tick
    is not (the system has one run)."""
    from smtbt.mission import ERROR_EVENTS
    from smtbt.syntax.btcpp_xml import parse_xml
    from test_unset_btcpp import MISSION, TREES, _btcpp, _node, _xml
    bodies = TREES + [_node(random.Random(seed), 3) for seed in range(UNSET_RANDOM)]
    admitted = rejected = 0
    for body in bodies:
        system = compile_system(MISSION, parse_xml(_xml(body), "t.xml", MISSION))
        if refusal(system) is not None:
            continue
        names = system.var_names
        events, ends, values = [], [], []
        for status, entries in _btcpp(body):
            events.append(frozenset(ERROR_EVENTS) if status == "throw" else
                          {"SUCCESS": "root_s", "FAILURE": "root_f", "RUNNING": "idle"}[status])
            ends.append(status != "throw")
            snap = {}
            for d in system.mission.blackboard:
                v = entries.get(d.name)
                snap[names.index(d.name)] = d.unset_index if v is None else d.index(v)
            values.append(snap)
        assert symbolic_admits(system, events, ends, values), (body, events, values)
        admitted += 1
        changed = [(k, v) for k, v in values[-1].items() if system.variables[k].size > 1]
        if changed:
            k, v = changed[0]
            bad = values[:-1] + [{**values[-1], k: (v + 1) % system.variables[k].size}]
            assert not symbolic_admits(system, events, ends, bad), body
            rejected += 1
    print(f"inferred: {admitted} BT.CPP runs admitted, {rejected} changed runs rejected")
    assert admitted >= (len(bodies) * 3) // 4 and rejected >= len(bodies) // 2, (
        admitted, rejected, len(bodies))
