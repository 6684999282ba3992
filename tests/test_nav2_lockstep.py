"""Lockstep of nav2's nodes: the independent reference (tests/nav2_reference.py) and our
compiled system make the same runs.

Random trees mix nav2's controls and decorators with BT.CPP nodes and mission leaves
(``btcpp_gen.random_tree(..., nav2=True)``). Both directions are checked, with the same leaf,
volatile and environment choices:

* the reference, driven by seeded random choices (time / odometry / goal decisions included),
  makes runs that are runs of the system (``first_mismatch``);
* random walks of the system are runs the reference can make under some choice of the
  environment's decisions and volatile values (``nav2_reference.admits``).

The BT.CPP half of the reference is itself checked against the real BT.CPP 4.8.2
(``behaviortreepy``) on random trees of those BT.CPP nodes.

One known disagreement is set aside by a diagnostic reading of the reference
(``Runtime.restart_completed``): an action that a PipelineSequence (or a wrapping RoundRobin)
left SUCCESS/FAILURE and ticks again starts afresh in our system, while BT.CPP's
StatefulActionNode returns the old status without a call. ``test_faithful_lockstep`` runs the
faithful reading and is a strict xfail until our system does the same.
"""

from __future__ import annotations

import os
import random

import pytest

import nav2_reference as R
from btcpp_gen import MISSION, NAV2_BTCPP_MANY, NAV2_BTCPP_ONE, NAV2_LEAVES, random_tree, \
    tick_events
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.export.btcpp import to_xml
from smtbt.simulate import first_mismatch
from smtbt.system import compile_system
from smtbt.tree import Node, to_text

COUNT = int(os.environ.get("SMTBT_NAV2_LOCKSTEP", "300"))
TICKS = 12
WALK = 40
MODELS = R.models_from_mission(MISSION)
CONDS = list(MISSION.conditions)
VOLATILE = list(MISSION.volatile)


def _case(seed: int):
    rng = random.Random(seed)
    tree = random_tree(rng, rng.randint(1, 4), nav2=True)
    try:
        system = compile_system(MISSION, tree)
    except CompileError:
        return None        # too large for the compiler (a located error): not a run
    return rng, tree, system


def reference_run(xml: str, rng: random.Random, restart_completed: bool):
    init = {"C1": rng.random() < 0.5, "C2": True}
    R.Runtime.restart_completed = restart_completed
    try:
        ticks = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(rng), TICKS)
    finally:
        R.Runtime.restart_completed = False
    return tick_events([t.events for t in ticks])


def system_walk(system, rng: random.Random, n: int) -> list[list[str]]:
    st = stepper(system)
    state = rng.choice(sorted(st.initial()))
    ticks, cur = [], []
    for _ in range(n):
        tr, state = rng.choice(list(st.successors(state)))
        cur.append(system.events[state[3]])
        if tr.ends_tick:
            ticks.append(cur)
            cur = []
    return ticks


def reference_admits(xml: str, ticks, restart_completed: bool) -> int | None:
    R.Runtime.restart_completed = restart_completed
    try:
        return R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, ticks)
    finally:
        R.Runtime.restart_completed = False


def _lockstep(seed: int, restart_completed: bool) -> str | None:
    """None if both directions agree on this seed's tree, else what differs."""
    case = _case(seed)
    if case is None:
        return None
    rng, tree, system = case
    xml = to_xml(system)
    events, ends = reference_run(xml, random.Random(seed * 7 + 1), restart_completed)
    bad = first_mismatch(system, events, ends)
    if bad is not None:
        return (f"seed {seed}: {to_text(tree)}: the reference's run leaves our system at event "
                f"{bad}: {events[:bad + 1]}")
    ticks = system_walk(system, rng, WALK)
    t = reference_admits(xml, ticks, restart_completed)
    if t is not None:
        return (f"seed {seed}: {to_text(tree)}: our run is not the reference's at tick {t}: "
                f"{ticks[:t + 1]}")
    return None


def _seeds(count: int):
    """The first ``count`` seeds whose tree compiles and has a nav2 node."""
    seed = found = 0
    while found < count:
        case = _case(seed)
        if case is not None and any(isinstance(n, Node) and n.kind in R.NAV2
                                    for n in _nodes(case[1])):
            found += 1
            yield seed
        seed += 1


def test_lockstep_reference_and_system():
    """A few hundred trees with nav2 nodes, both directions (the completed-action reading
    set aside)."""
    for seed in _seeds(COUNT):
        problem = _lockstep(seed, restart_completed=True)
        assert problem is None, problem


def _nodes(t):
    yield t
    for c in getattr(t, "children", ()):
        yield from _nodes(c)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="our system re-ticks a completed action that a PipelineSequence or a "
                          "wrapping RoundRobin did not reset; BT.CPP's StatefulActionNode "
                          "returns its SUCCESS/FAILURE again without a call")
def test_faithful_lockstep():
    """The same seeds with the reference's faithful reading of a completed action."""
    for seed in _seeds(COUNT):
        problem = _lockstep(seed, restart_completed=False)
        assert problem is None, problem


# -- the reference's BT.CPP half against the real BT.CPP ----------------------------------------

BTCPP_ONLY = set(NAV2_BTCPP_MANY) | set(NAV2_BTCPP_ONE)


def _btcpp_only(t) -> bool:
    return not isinstance(t, Node) or (t.kind in BTCPP_ONLY and all(map(_btcpp_only,
                                                                         t.children)))


def test_reference_btcpp_nodes_match_real_btcpp():
    """Random trees of the BT.CPP nodes the reference implements, run in the real BT.CPP
    (``btcpp_harness``, scripted leaves) and in the reference with the same random choices:
    the same events and root statuses, tick by tick."""
    pytest.importorskip("behaviortreepy")
    from btcpp_harness import RandomChooser, models_from_mission, run_tree
    n = 0
    for seed in range(3000):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4), NAV2_LEAVES)
        if not _btcpp_only(tree):
            continue
        xml = to_xml(compile_system(MISSION, tree))
        init = {"C1": seed % 2 == 0, "C2": True}
        real = run_tree(xml, models_from_mission(MISSION), CONDS, init, VOLATILE,
                        RandomChooser(random.Random(seed)), TICKS)
        ref = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(random.Random(seed)),
                    TICKS)
        assert [(t.events, t.status) for t in real.ticks] == \
            [(t.events, t.status) for t in ref], (seed, to_text(tree))
        n += 1
    assert n >= 1000


def test_admits_can_refuse():
    """The reverse direction can fail: a walk with one event changed is refused by the
    reference wherever our system refuses it too."""
    refused = 0
    for seed in range(60):
        case = _case(seed)
        if case is None:
            continue
        rng, tree, system = case
        ticks = system_walk(system, rng, 20)
        flat = [e for t in ticks for e in t]
        if not flat:
            continue
        i = rng.randrange(len(ticks))
        if not ticks[i]:
            continue
        bad = [list(t) for t in ticks]
        bad[i][-1] = "D_h" if bad[i][-1] != "D_h" else "A_h"
        events, ends = tick_events([[("", e) for e in t] for t in bad])
        if first_mismatch(system, events, ends) is not None:
            assert reference_admits(to_xml(system), bad, True) is not None, (seed, bad)
            refused += 1
    assert refused >= 20
