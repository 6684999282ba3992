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

nav2's shipped trees (tests/corpus/nav2) run the same way from their unchanged XML.
"""

from __future__ import annotations

import functools
import os
import random
from pathlib import Path

import pytest

import nav2_reference as R
from btcpp_gen import MISSION, MISSION_TEXT, NAV2_BTCPP_MANY, NAV2_BTCPP_ONE, NAV2_LEAVES, \
    random_tree, tick_events
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.mission_loader import parse_mission
from smtbt.export.btcpp_xml import to_xml
from smtbt.runs import first_mismatch
from smtbt.compiler import compile_system
from smtbt.tree import Leaf, Node, to_text

COUNT = int(os.environ.get("SMTBT_NAV2_LOCKSTEP", "300"))
CHUNKS = 10            # the long loops below run as this many parametrized chunks
TICKS = 12
WALK = 40
MODELS = R.models_from_mission(MISSION)
CONDS = list(MISSION.conditions)
VOLATILE = list(MISSION.volatile)


@functools.cache
def _drawn(seed: int):
    """The seed's tree and the generator's state after drawing it."""
    rng = random.Random(seed)
    tree = random_tree(rng, rng.randint(1, 4), nav2=True)
    return rng.getstate(), tree


@functools.cache
def _compiled(seed: int):
    """The seed's tree, its system and the generator's state after drawing the tree, or None
    if the compiler refuses the tree (too large: a located error, not a run); cached, since
    several tests run the same seeds."""
    state, tree = _drawn(seed)
    try:
        system = compile_system(MISSION, tree)
    except CompileError:
        return None
    return state, tree, system


def _case(seed: int):
    compiled = _compiled(seed)
    if compiled is None:
        return None
    state, tree, system = compiled
    rng = random.Random()
    rng.setstate(state)
    return rng, tree, system


def reference_run(xml: str, rng: random.Random):
    init = {"C1": rng.random() < 0.5, "C2": True}
    ticks = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(rng), TICKS,
                  blackboard=R.persistent_entries(xml))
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


def reference_admits(xml: str, ticks) -> int | None:
    return R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, ticks,
                    blackboard=R.persistent_entries(xml))


def _lockstep(seed: int) -> str | None:
    """None if both directions agree on this seed's tree, else what differs."""
    case = _case(seed)
    if case is None:
        return REFUSED
    rng, tree, system = case
    xml = to_xml(system)
    events, ends = reference_run(xml, random.Random(seed * 7 + 1))
    bad = first_mismatch(system, events, ends)
    if bad is not None:
        return (f"seed {seed}: {to_text(tree)}: the reference's run leaves our system at event "
                f"{bad}: {events[:bad + 1]}")
    ticks = system_walk(system, rng, WALK)
    t = reference_admits(xml, ticks)
    if t is not None:
        return (f"seed {seed}: {to_text(tree)}: our run is not the reference's at tick {t}: "
                f"{ticks[:t + 1]}")
    return None


def _nodes(t):
    yield t
    for c in getattr(t, "children", ()):
        yield from _nodes(c)


def _has_nav2(tree) -> bool:
    return any(isinstance(n, Node) and n.kind in R.NAV2 for n in _nodes(tree))


def _seeds(count: int):
    """The first ``count`` seeds whose tree has a nav2 node. They are chosen from the drawn
    trees, not the compiled ones, so that a chunk compiles only its own seeds (pytest-xdist
    runs the chunks on different workers); the few trees the compiler refuses are counted by
    :func:`_run_chunk`."""
    seed = found = 0
    while found < count:
        if _has_nav2(_drawn(seed)[1]):
            found += 1
            yield seed
        seed += 1


@functools.cache
def _seed_list(count: int) -> tuple[int, ...]:
    return tuple(_seeds(count))


REFUSED = "refused"     # what a check returns for a tree the compiler refuses (too large)


def _run_chunk(seeds, check) -> None:
    """``check(seed)`` on each seed: fails on the first problem, or if the compiler refused
    more than one tree in twenty (the test would then check little)."""
    refused = 0
    for seed in seeds:
        problem = check(seed)
        refused += problem is REFUSED
        assert problem in (None, REFUSED), problem
    assert refused * 20 <= len(seeds), f"{refused} of {len(seeds)} trees refused"


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_lockstep_reference_and_system(chunk: int):
    """A few hundred trees with nav2 nodes, both directions (every ``CHUNKS``-th of them per
    chunk, so that pytest-xdist can spread them; the chunks together take every seed)."""
    _run_chunk(_seed_list(COUNT)[chunk::CHUNKS], _lockstep)


def test_a_copied_reference_runtime_runs_on_as_the_original():
    """``admits`` copies a runtime for every trial with ``Runtime.__deepcopy__`` (a direct
    copy, not deepcopy's generic walk). On random nav2 trees, after each tick, a copy ticks
    on to the same events, statuses and states as a runtime that made the same ticks without
    being copied, and ticking the copy leaves the original as it was."""
    import copy
    compared = 0
    for seed in _seed_list(40):
        if _compiled(seed) is None:
            continue
        xml = to_xml(_compiled(seed)[2])

        def fresh(ticks: int):
            rt = R.Runtime(xml, MODELS, CONDS, {"C1": True, "C2": True},
                           R.RandomChooser(random.Random(seed)),
                           blackboard=R.persistent_entries(xml))
            for _ in range(ticks):
                rt.tick()
            return rt

        for k in range(1, 6):
            rt, same = fresh(k), fresh(k)
            before = rt.key()
            cp = copy.deepcopy(rt)
            assert cp.key() == before and cp is not rt and cp.root is not rt.root
            for other in (cp, same):
                other.chooser = R.RandomChooser(random.Random(seed + k))
            for _ in range(3):
                assert cp.tick() == same.tick(), (seed, to_text(_drawn(seed)[1]))
                assert cp.key() == same.key(), (seed, to_text(_drawn(seed)[1]))
            assert rt.key() == before, (seed, to_text(_drawn(seed)[1]))
            compared += 1
    assert compared >= 100, compared


# -- the reference's BT.CPP half against the real BT.CPP ----------------------------------------

BTCPP_ONLY = set(NAV2_BTCPP_MANY) | set(NAV2_BTCPP_ONE) | {"SequenceWithMemory",
                                                          "RetryUntilSuccessful", "Repeat"}


def _btcpp_only(t) -> bool:
    return not isinstance(t, Node) or (t.kind in BTCPP_ONLY and all(map(_btcpp_only,
                                                                         t.children)))



def _same_in_btcpp_and_reference(xml: str, seed: int, tree) -> None:
    """The real BT.CPP (scripted leaves) and the nav2 reference, run with the same random
    choices: the same events and root statuses, tick by tick."""
    from btcpp_harness import RandomChooser, models_from_mission, run_tree
    init = {"C1": seed % 2 == 0, "C2": True}
    real = run_tree(xml, models_from_mission(MISSION), CONDS, init, VOLATILE,
                    RandomChooser(random.Random(seed)), TICKS)
    ref = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(random.Random(seed)),
                TICKS)
    assert [(t.events, t.status) for t in real.ticks] == \
        [(t.events, t.status) for t in ref], (seed, to_text(tree))


def test_reference_btcpp_nodes_match_real_btcpp():
    """Random trees of the BT.CPP nodes the reference implements, run in the real BT.CPP
    (``btcpp_harness``, scripted leaves) and in the reference with the same random choices:
    the same events and root statuses, tick by tick."""
    pytest.importorskip("behaviortreepy")
    n = 0
    for seed in range(3000):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4), NAV2_LEAVES)
        if not _btcpp_only(tree):
            continue
        xml = to_xml(compile_system(MISSION, tree))
        _same_in_btcpp_and_reference(xml, seed, tree)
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
            assert reference_admits(to_xml(system), bad) is not None, (seed, bad)
            refused += 1
    assert refused >= 20


# -- trace equivalence on small trees ------------------------------------------------------------

def _system_ticks(st, system, state):
    """Every (events of one tick, state after) of the system from a tick-start state."""
    out, stack = [], [(state, ())]
    while stack:
        s, evs = stack.pop()
        for tr, nxt in st.successors(s):
            ev = evs + (system.events[nxt[3]],)
            if tr.ends_tick:
                out.append((ev, nxt))
            else:
                stack.append((nxt, ev))
    return out


def first_difference(system, ticks: int, xml: str | None = None, goal=None):
    """Do the reference and the system make the same sequences of ticks (events per tick),
    up to ``ticks`` ticks? Both sides are nondeterministic: the sets of states each can be
    in after the same ticks are followed together (subset construction). None, or (the
    ticks so far, tick contents only the system makes, only the reference makes)."""
    st = stepper(system)
    xml = xml or to_xml(system)
    conds = list(system.mission.conditions)
    init = {c: system.mission.initial_value(c) for c in conds}
    refs = R.initial_configurations(xml, R.models_from_mission(system.mission), conds, init,
                                    R.persistent_entries(xml), goal=goal)
    layer = [(frozenset(st.initial()), {r.key(): r for r in refs}, ())]
    seen = set()
    for k in range(ticks):
        nxt = []
        for sset, rmap, trace in layer:
            if (sset, frozenset(rmap)) in seen:
                continue
            seen.add((sset, frozenset(rmap)))
            s_out: dict = {}
            for s in sset:
                for ev, n in _system_ticks(st, system, s):
                    s_out.setdefault(ev, set()).add(n)
            r_out: dict = {}
            for r in rmap.values():
                for ev, _, n in R.tick_outcomes(r, list(system.mission.volatile),
                                                first=k == 0):
                    r_out.setdefault(ev or ("idle",), {})[n.key()] = n
            if set(s_out) != set(r_out):
                return trace, sorted(set(s_out) - set(r_out)), sorted(set(r_out) - set(s_out))
            nxt += [(frozenset(s_out[ev]), r_out[ev], trace + (ev,)) for ev in s_out]
        layer = nxt
    return None


@functools.cache
def _small_trees() -> tuple:
    """(tree, system) of the first 60 small random trees with nav2 nodes (seeds from 10,000)
    that compile to at most 40 locations."""
    out, seed = [], 0
    while len(out) < 60:
        rng = random.Random(10_000 + seed)
        seed += 1
        tree = random_tree(rng, rng.randint(1, 3), nav2=True)
        if not any(isinstance(x, Node) and x.kind in R.NAV2 for x in _nodes(tree)):
            continue
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        if len(system.locations) > 40:
            continue
        out.append((tree, system))
    return tuple(out)


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(4))
def test_small_trees_trace_equivalent(chunk: int):
    """60 small random trees with nav2 nodes: every run of 5 ticks of either is one of the
    other (every fourth tree per chunk)."""
    for tree, system in _small_trees()[chunk::4]:
        diff = first_difference(system, 5)
        assert diff is None, (to_text(tree), diff)


def test_trace_equivalence_can_fail():
    """The check can fail: a PipelineSequence's reference against a Sequence's system, and
    a RateController's against a GoalUpdater's (which never gates its child)."""
    from smtbt.syntax.bt import parse_tree

    def system(text):
        return compile_system(MISSION, parse_tree(text))

    pipe = system("(PipelineSequence (GoalUpdater A) E)")
    assert first_difference(pipe, 4) is None
    trace, only_system, only_reference = first_difference(
        system("(Sequence (GoalUpdater A) E)"), 4, xml=to_xml(pipe))
    assert trace and any(ev[0] == "A_r" for ev in only_reference + only_system)
    rate = system("(PipelineSequence (RateController A) E)")
    assert first_difference(rate, 4) is None
    trace, only_system, only_reference = first_difference(
        system("(PipelineSequence (GoalUpdater A) E)"), 4, xml=to_xml(rate))
    assert only_reference and not only_system     # the reference may skip A: we may not


# -- nav2's shipped trees (tests/corpus/nav2, unchanged XML) ------------------------------------

CORPUS = sorted((Path(__file__).parents[1] / "corpus" / "nav2").glob("*.xml"))
NOT_IN_REFERENCE: set[str] = set()      # every node of the 15 trees is in the reference


def _corpus_case(path, sync: bool, root: bool = False):
    """The tree's XML as nav2 ships it, our system for it under the bundled nav2 mission
    (trimmed to the conditions the tree or a leaf model reads: the stepper would otherwise
    choose all twenty volatile conditions at every tick), and the leaf models. ``sync``:
    the running-bound-0 actions are BT::SyncActionNodes, as nav2's selectors and path
    utilities are (SyncActionNode / ActionNodeBase: ticked again, they run again). ``root``:
    keep the mission's root events and stop at completion."""
    import dataclasses
    import xml.etree.ElementTree as ET

    from smtbt.mission_loader import load_mission
    from smtbt.syntax.btcpp_xml import parse_xml
    text = path.read_text()
    tags = {e.tag for e in ET.fromstring(text).iter()}
    if tags & NOT_IN_REFERENCE:
        return None
    full = load_mission("nav2")
    read = {c for a in full.actions for lits in (a.requires, a.results, a.on_running,
                                                  a.on_failure) for c, _ in lits}
    conds = tuple(c for c in full.conditions if c in tags or c in read)
    # root: the mission's root events and stop at completion; else re-ticked forever (longer
    # runs of the node rules)
    mission = dataclasses.replace(full, conditions=conds,
                                  volatile=tuple(c for c in full.volatile if c in conds),
                                  init=tuple((c, v) for c, v in full.init if c in conds),
                                  root_events=full.root_events and root,
                                  stop_on_completion=full.stop_on_completion and root,
                                  _by_name={})
    system = compile_system(mission, parse_xml(text, str(path), mission), str(path))
    models = R.models_from_mission(mission)
    sync_ids = frozenset(a for a, m in models.items() if sync and m.running_bound == 0)
    return text, mission, system, models, sync_ids


def _corpus_lockstep(path, seeds: int, sync: bool, walk: bool = True) -> str | None:
    case = _corpus_case(path, sync)
    if case is None:
        return None
    text, mission, system, models, sync_ids = case
    conds, vol, fixed = list(mission.conditions), list(mission.volatile), dict(mission.init)
    for seed in range(seeds):
        rng = random.Random(seed)
        init = {c: fixed.get(c, rng.random() < 0.5) for c in conds}
        goal = dict(mission.goal) if mission.goal is not None else None
        ticks = R.run(text, models, conds, init, vol, R.RandomChooser(rng), 15, sync=sync_ids,
                      goal=goal, path_writers=mission.path_writers)
        events, ends = tick_events([t.events for t in ticks])
        bad = first_mismatch(system, events, ends)
        if bad is not None:
            return f"{path.name} seed {seed}: the reference's run leaves ours at {events[:bad + 1]}"
        if walk:
            ticks = system_walk(system, rng, 30)
            t = R.admits(text, models, conds, {c: fixed.get(c) for c in conds}, vol, ticks,
                         sync=sync_ids, goal=goal, path_writers=mission.path_writers)
            if t is not None:
                return f"{path.name} seed {seed}: our run is not the reference's: {ticks[:t + 1]}"
    return None


@pytest.mark.slow
@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_shipped_trees_lockstep(path):
    """nav2's 15 shipped trees, both directions, with every action a StatefulActionNode
    (the harness's leaves): the same runs."""
    if _corpus_case(path, False) is None:
        pytest.skip("uses a BT.CPP node the nav2 reference does not implement")
    big = len(_corpus_case(path, False)[2].transitions) > 5000
    assert _corpus_lockstep(path, 2 if big else 6, sync=True) is None


def test_shipped_tree_with_nav2_leaf_classes():
    """navigate_w_replanning_time.xml with nav2's own leaf classes: ControllerSelector and
    PlannerSelector (running bound 0) are SyncActionNodes, re-run at every tick of the
    PipelineSequence; FollowPath and ComputePathToPose are BtActionNodes."""
    path = next(p for p in CORPUS if p.stem == "navigate_w_replanning_time")
    problem = _corpus_lockstep(path, 6, sync=True)
    assert problem is None, problem


# -- the root's events and nav2's stop at completion (docs/semantics.md, btcpp 11 and 12) -------

ROOT_EVENT = {"SUCCESS": "root_s", "FAILURE": "root_f", "SKIPPED": "root_f"}
ROOT_STATUS = {"root_s": "SUCCESS", "root_f": frozenset({"FAILURE", "SKIPPED"})}


def _root_mission(stop: bool):
    import dataclasses
    return dataclasses.replace(MISSION, root_events=True, stop_on_completion=stop, _by_name={})


def reference_root_run(xml: str, rng: random.Random, stop: bool):
    """The reference's run as the system labels it with root events: each tick's events,
    then ``root_s`` / ``root_f`` if the root completed (alone in a tick that ticked no leaf);
    with ``stop`` the navigator's loop ends there and the run stays (the event twice more)."""
    init = {"C1": rng.random() < 0.5, "C2": True}
    ticks = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(rng), TICKS,
                  blackboard=R.persistent_entries(xml), stop=stop)
    return _labelled(ticks, stop)


def system_root_walk(system, rng: random.Random, n: int, stop: bool):
    """A random walk cut into ticks, each with the root status its root event says (RUNNING
    where it has none); with the stop, the walk ends at the first root event, and what
    follows it must be that event again."""
    st = stepper(system)
    state = rng.choice(sorted(st.initial()))
    ticks, statuses, cur = [], [], []
    done = None
    for _ in range(n):
        tr, state = rng.choice(list(st.successors(state)))
        ev = system.events[state[3]]
        if done is not None:
            assert ev == done and not tr.ends_tick, (ev, done)
            continue
        cur.append(ev)
        if ev in ROOT_STATUS:
            if stop:
                assert not tr.ends_tick
                done = ev
            else:
                assert tr.ends_tick
        if tr.ends_tick or done:
            root = cur[-1] if cur[-1] in ROOT_STATUS else None
            ticks.append([e for e in cur if e not in ROOT_STATUS])
            statuses.append(ROOT_STATUS[root] if root else "RUNNING")
            cur = []
    return ticks, statuses


def _root_lockstep(seed: int, stop: bool) -> str | None:
    rng = random.Random(seed)
    tree = random_tree(rng, rng.randint(1, 4), nav2=True)
    try:
        system = compile_system(_root_mission(stop), tree)
    except CompileError:
        return REFUSED
    xml = to_xml(system)
    events, ends = reference_root_run(xml, random.Random(seed * 7 + 1), stop)
    bad = first_mismatch(system, events, ends)
    if bad is not None:
        return f"seed {seed}: {to_text(tree)}: the reference's run leaves ours at {events[:bad + 1]}"
    ticks, statuses = system_root_walk(system, rng, WALK, stop)
    t = R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, ticks, statuses,
                 blackboard=R.persistent_entries(xml))
    if t is not None:
        return f"seed {seed}: {to_text(tree)}: our run is not the reference's at tick {t}: " \
               f"{list(zip(ticks, statuses))[:t + 1]}"
    return None


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(4))
@pytest.mark.parametrize("stop", [False, True], ids=["root_events", "stop"])
def test_root_events_lockstep(stop: bool, chunk: int):
    """120 trees with nav2 nodes, both directions: the root events come exactly where the
    reference's root completes, and with the stop no tick follows (nav2's navigator loop).
    Every fourth tree per chunk."""
    seeds = _seed_list(120)
    _run_chunk(seeds[chunk::4], lambda seed: _root_lockstep(seed, stop))
    assert len(seeds) == 120


def test_root_statuses_can_refuse():
    """The status half can fail: a walk whose completed ticks are said to be RUNNING is
    refused by the reference, and a reference run with a root event dropped leaves ours."""
    refused = dropped = 0
    for seed in _seeds(40):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4), nav2=True)
        try:
            system = compile_system(_root_mission(False), tree)
        except CompileError:
            continue
        xml = to_xml(system)
        ticks, statuses = system_root_walk(system, rng, 20, False)
        done = [i for i, s in enumerate(statuses) if s != "RUNNING"]
        if done:
            # the first completed tick said to be RUNNING: the reference refuses it exactly
            # where our system refuses the same run without that root event
            k = done[0]
            wrong = list(statuses)
            wrong[k] = "RUNNING"
            ref = R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE,
                           ticks[:k + 1], wrong[:k + 1], blackboard=R.persistent_entries(xml))
            # (the ticks before k are RUNNING: no root event to put back)
            events, ends = tick_events([[("", e) for e in t] for t in ticks[:k + 1]])
            ours = first_mismatch(system, events, ends)
            assert (ref is None) == (ours is None), (seed, ticks[:k + 1], wrong[:k + 1])
            refused += ref is not None
        events, ends = reference_root_run(xml, random.Random(seed), False)
        roots = [i for i, e in enumerate(events) if e in ROOT_STATUS]
        if roots and roots[0] > 0:
            i = roots[0]
            cut_e, cut_n = events[:i] + events[i + 1:], ends[:i - 1] + [True] + ends[i + 1:]
            if first_mismatch(system, cut_e, cut_n) is not None:
                dropped += 1
    assert refused >= 10 and dropped >= 10, (refused, dropped)


# -- nav2's goal, read by GoalUpdated, GlobalUpdatedGoal and GoalUpdatedController ([goal]) ----

GOAL_MISSION = parse_mission(
    MISSION_TEXT.replace('conditions = ["C1", "C2"]',
                         'conditions = ["C1", "C2", "GoalUpdated", "GlobalUpdatedGoal"]')
    .replace("C2 = true", "C2 = true\nGoalUpdated = false\nGlobalUpdatedGoal = false")
    + '[goal]\nGoalUpdated = "updated"\nGlobalUpdatedGoal = "globally_updated"\n',
    "goal.toml")
GOAL = dict(GOAL_MISSION.goal)
GOAL_LEAVES = NAV2_LEAVES + ["GoalUpdated", "GlobalUpdatedGoal", "GoalUpdated"]
GOAL_CONDS = list(GOAL_MISSION.conditions)
GOAL_MODELS = R.models_from_mission(GOAL_MISSION)


def _reads_goal(tree) -> bool:
    return any((isinstance(n, Node) and n.kind == "GoalUpdatedController")
               or getattr(n, "name", None) in GOAL for n in _nodes(tree))


@functools.cache
def _goal_drawn(seed: int, depth: int):
    """Seed ``seed``'s tree with a goal reader and the generator's state after it, or None
    if the drawn tree reads no goal."""
    rng = random.Random(50_000 + seed)
    tree = random_tree(rng, rng.randint(1, depth), GOAL_LEAVES, nav2=True)
    if rng.random() < 0.5:
        # WhileDoElse keeps its condition's status while a branch runs: the one BT.CPP
        # node that ticks a GoalUpdated again while it is active (the Reactive nodes
        # reset it when a sibling runs, a decorator when it completes)
        a = random_tree(rng, rng.randint(0, depth - 1), GOAL_LEAVES, nav2=True)
        b = random_tree(rng, rng.randint(0, depth - 1), GOAL_LEAVES, nav2=True)
        cond = Leaf(rng.choice(["GoalUpdated", "GoalUpdated", "GlobalUpdatedGoal", "C1"]))
        w = Node("WhileDoElse", (cond, a, b) if rng.random() < 0.7 else (cond, a))
        tree = w if rng.random() < 0.5 else Node(
            rng.choice(["PipelineSequence", "Sequence", "ReactiveFallback"]), (w, tree))
    if not _reads_goal(tree):
        return None
    return rng.getstate(), tree


@functools.cache
def _goal_compiled(seed: int, depth: int):
    state, tree = _goal_drawn(seed, depth)
    try:
        return compile_system(GOAL_MISSION, tree)
    except CompileError:
        return None


def _goal_seeds(count: int, depth: int, max_locations: int | None = None):
    """The first ``count`` seeds whose tree reads a goal (and, with ``max_locations``,
    compiles to at most that many locations). Without a bound they are chosen from the drawn
    trees, so that a chunk compiles only its own."""
    seed = found = 0
    while found < count:
        if _goal_drawn(seed, depth) is not None and (max_locations is None or (
                _goal_compiled(seed, depth) is not None
                and len(_goal_compiled(seed, depth).locations) <= max_locations)):
            found += 1
            yield seed
        seed += 1


def _goal_case(seed: int, depth: int):
    """A fresh generator in the state after the seed's tree, the tree and its system, or
    None if the compiler refuses the tree."""
    system = _goal_compiled(seed, depth)
    if system is None:
        return None
    state, tree = _goal_drawn(seed, depth)
    rng = random.Random()
    rng.setstate(state)
    return rng, tree, system


def _goal_lockstep(rng, tree, system) -> str | None:
    xml = to_xml(system)
    init = {"C1": rng.random() < 0.5, "C2": True, "GoalUpdated": False,
            "GlobalUpdatedGoal": False}
    ticks = R.run(xml, GOAL_MODELS, GOAL_CONDS, init, VOLATILE, R.RandomChooser(rng), TICKS,
                  blackboard=R.persistent_entries(xml), goal=GOAL)
    events, ends = tick_events([t.events for t in ticks])
    bad = first_mismatch(system, events, ends)
    if bad is not None:
        return f"{to_text(tree)}: the reference's run leaves ours at {events[:bad + 1]}"
    walk = system_walk(system, rng, WALK)
    t = R.admits(xml, GOAL_MODELS, GOAL_CONDS, {c: GOAL_MISSION.initial_value(c)
                                                 for c in GOAL_CONDS}, VOLATILE, walk,
                 blackboard=R.persistent_entries(xml), goal=GOAL)
    if t is not None:
        return f"{to_text(tree)}: our run is not the reference's at tick {t}: {walk[:t + 1]}"
    return None


@pytest.mark.slow
@pytest.mark.parametrize("chunk", range(CHUNKS))
def test_goal_readers_lockstep(chunk: int):
    """150 random trees with goal readers, both directions: the goal readers answer as
    nav2's, against one goal that may change between two ticks (every ``CHUNKS``-th tree per
    chunk)."""
    def check(seed: int) -> str | None:
        case = _goal_case(seed, 4)
        return REFUSED if case is None else _goal_lockstep(*case)
    _run_chunk(list(_goal_seeds(150, 4))[chunk::CHUNKS], check)


@pytest.mark.slow
def test_goal_readers_trace_equivalent():
    """40 small trees with goal readers: every run of 5 ticks of either is one of the other."""
    for seed in _goal_seeds(40, 3, max_locations=30):
        _, tree, system = _goal_case(seed, 3)
        diff = first_difference(system, 5, goal=GOAL)
        assert diff is None, (to_text(tree), diff)


def test_goal_readers_correlated():
    """One goal change is seen by every reader: after GlobalUpdatedGoal's first tick, its
    SUCCESS and a GoalUpdated's (both ticked at every tick, the GoalUpdated kept active by
    its WhileDoElse while A runs) come together; the old, uncorrelated model (two free conditions) allows them apart, and
    the reference refuses that run."""
    from smtbt.syntax.bt import parse_tree
    tree = parse_tree("(ReactiveSequence (ForceSuccess GlobalUpdatedGoal) "
                      "(WhileDoElse GoalUpdated D A))")
    system = compile_system(GOAL_MISSION, tree)
    ok = [["GlobalUpdatedGoal_s", "GoalUpdated_f", "A_r"],
          ["GlobalUpdatedGoal_s", "GoalUpdated_s", "A_h", "D_s"]]
    apart = [["GlobalUpdatedGoal_s", "GoalUpdated_f", "A_r"],
             ["GlobalUpdatedGoal_f", "GoalUpdated_s", "A_h", "D_s"]]
    xml = to_xml(system)
    init = {c: GOAL_MISSION.initial_value(c) for c in GOAL_CONDS}
    for run, fits in ((ok, True), (apart, False)):
        events, ends = tick_events([[("", e) for e in t] for t in run])
        assert (first_mismatch(system, events, ends) is None) == fits, run
        assert (R.admits(xml, GOAL_MODELS, GOAL_CONDS, init, VOLATILE, run,
                         goal=GOAL) is None) == fits, run
    free = compile_system(MISSION_FREE_GOAL, tree)
    events, ends = tick_events([[("", e) for e in t] for t in apart])
    assert first_mismatch(free, events, ends) is None


MISSION_FREE_GOAL = parse_mission(
    MISSION_TEXT.replace('conditions = ["C1", "C2"]',
                         'conditions = ["C1", "C2", "GoalUpdated", "GlobalUpdatedGoal"]')
    .replace('volatile = ["C1"]', 'volatile = ["C1", "GoalUpdated", "GlobalUpdatedGoal"]'),
    "free.toml")


def test_goal_updated_succeeds_only_when_kept_active():
    """GoalUpdated answers SUCCESS only when ticked while active (its status kept since its
    last tick): under WhileDoElse, never under a ReactiveFallback with a running sibling
    (BT.CPP 4.8.2's reactive_fallback.cpp halts every other child when one is RUNNING), as
    in nav2's trees' RecoveryFallback. The reference agrees on both."""
    from smtbt.spec import parse_spec
    from smtbt.syntax.bt import parse_tree
    from smtbt.verify import check
    never = parse_spec("G !GoalUpdated_s", GOAL_MISSION)
    for text, reachable in (("(WhileDoElse GoalUpdated D A)", True),
                            ("(ReactiveFallback GoalUpdated (RoundRobin A B))", False)):
        system = compile_system(GOAL_MISSION, parse_tree(text))
        r = check(system, never, "explicit")
        assert (r.verdict.name == "VIOLATED") == reachable, text
        xml = to_xml(system)
        rt = R.initial_configurations(xml, GOAL_MODELS, GOAL_CONDS,
                                      {c: GOAL_MISSION.initial_value(c) for c in GOAL_CONDS},
                                      goal=GOAL)
        seen, layer = set(), rt
        for k in range(4):        # every reference run of 4 ticks
            nxt = {}
            for cfg in layer:
                for ev, _, n in R.tick_outcomes(cfg, VOLATILE, first=k == 0):
                    seen |= set(ev)
                    nxt[n.key()] = n
            layer = list(nxt.values())
        assert ("GoalUpdated_s" in seen) == reachable, (text, seen)


@pytest.mark.skipif(not __import__("importlib").util.find_spec("behaviortreepy"),
                    reason="needs behaviortreepy")
def test_reference_while_do_else_matches_real_btcpp():
    """The reference's WhileDoElse (added for the goal readers) against the real BT.CPP
    4.8.2: random trees with a WhileDoElse over the BT.CPP nodes, the same events and root
    statuses tick by tick."""
    n = 0
    for seed in range(4000):
        rng = random.Random(seed)
        parts = [random_tree(rng, rng.randint(0, 2), NAV2_LEAVES) for _ in range(3)]
        if not all(map(_btcpp_only, parts)) or not isinstance(parts[0], Leaf):
            continue
        w = Node("WhileDoElse", tuple(parts[:rng.choice([2, 3])]))
        tree = w if rng.random() < 0.5 else Node("Sequence", (w, Leaf("B")))
        try:
            xml = to_xml(compile_system(MISSION, tree))
        except CompileError:
            continue
        _same_in_btcpp_and_reference(xml, seed, tree)
        n += 1
        if n == 300:
            break
    assert n == 300


def _labelled(ticks, stop: bool):
    """Reference ticks as the system labels them with root events: each tick's events, then
    ``root_s`` / ``root_f`` if the root completed (alone in a tick that ticked no leaf); with
    ``stop`` no tick follows the completion and the run stays (the event twice more)."""
    events, ends = [], []
    for t in ticks:
        names = [e for _, e in t.events]
        if t.status in ROOT_EVENT:
            names.append(ROOT_EVENT[t.status])
        names = names or ["idle"]
        events += names
        ends += [False] * (len(names) - 1) + [True]
    if stop and ticks[-1].status != R.RUNNING:
        ends[-1] = False
        events += [events[-1]] * 2
        ends += [False, False]
    return events, ends


@pytest.mark.slow
@pytest.mark.parametrize("path", [p for p in CORPUS if p.stem in (
    "navigate_w_replanning_time", "navigate_w_replanning_only_if_goal_is_updated",
    "navigate_w_replanning_only_if_path_becomes_invalid", "navigate_to_pose_w_bounds_check",
    "navigate_to_pose_w_replanning_and_recovery",
    "navigate_to_pose_w_replanning_goal_patience_and_recovery")], ids=lambda p: p.stem)
def test_shipped_trees_as_nav2_runs_them(path):
    """The bundled mission as it is (root events, stop at completion, the goal): nav2's
    navigator loop in the reference (``run(stop=True)``) and our system make the same runs,
    both directions, with the root events exactly where the reference's root completes."""
    text, mission, system, models, sync_ids = _corpus_case(path, True, root=True)
    assert mission.stop_on_completion and mission.goal is not None
    conds, vol, fixed = list(mission.conditions), list(mission.volatile), dict(mission.init)
    goal = dict(mission.goal)
    for seed in range(6):
        rng = random.Random(seed)
        init = {c: fixed.get(c, rng.random() < 0.5) for c in conds}
        ticks = R.run(text, models, conds, init, vol, R.RandomChooser(rng), 15, sync=sync_ids,
                      goal=goal, stop=True, path_writers=mission.path_writers)
        events, ends = _labelled(ticks, True)
        bad = first_mismatch(system, events, ends)
        assert bad is None, (seed, events[:bad + 1])
        walk, statuses = system_root_walk(system, rng, 30, True)
        t = R.admits(text, models, conds, {c: fixed.get(c) for c in conds}, vol, walk,
                     statuses, sync=sync_ids, goal=goal, path_writers=mission.path_writers)
        assert t is None, (seed, list(zip(walk, statuses))[:t + 1])


# -- the path, written by path_writers and read by PathLongerOnApproach ------------------------

PATH_MISSION = parse_mission(MISSION_TEXT.replace('spec = "G F A_s"',
                                                 'spec = "G F A_s"\npath_writers = ["E"]'),
                             "path.toml")


@pytest.mark.slow
def test_path_reader_lockstep():
    """40 random trees with PathLongerOnApproach where E writes the path, both directions:
    the decorator ticks its child only after a new path, as nav2's isPathUpdated needs."""
    found = seed = 0
    while found < 40:
        rng = random.Random(70_000 + seed)
        seed += 1
        tree = random_tree(rng, rng.randint(2, 3), NAV2_LEAVES + ["E", "E"], nav2=True)
        if not any(isinstance(n, Node) and n.kind == "PathLongerOnApproach"
                   for n in _nodes(tree)) or "E" not in {getattr(n, "name", None)
                                                         for n in _nodes(tree)}:
            continue
        try:
            system = compile_system(PATH_MISSION, tree)
        except CompileError:
            continue
        found += 1
        xml = to_xml(system)
        init = {"C1": rng.random() < 0.5, "C2": True}
        ticks = R.run(xml, MODELS, CONDS, init, VOLATILE, R.RandomChooser(rng), TICKS,
                      blackboard=R.persistent_entries(xml), path_writers=("E",))
        events, ends = tick_events([t.events for t in ticks])
        bad = first_mismatch(system, events, ends)
        assert bad is None, (to_text(tree), events[:bad + 1])
        walk = system_walk(system, rng, WALK)
        t = R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, walk,
                     blackboard=R.persistent_entries(xml), path_writers=("E",))
        assert t is None, (to_text(tree), walk[:t + 1])


def test_path_reader_needs_a_new_path():
    """Without a successful writer since its last tick, PathLongerOnApproach does not tick
    its child (the free model did); the reference agrees on both runs."""
    from smtbt.syntax.bt import parse_tree
    # a tree where the child could be ticked on a tick without a new path
    tree = parse_tree("(ReactiveSequence (PathLongerOnApproach A) E)")
    system, free = compile_system(PATH_MISSION, tree), compile_system(MISSION, tree)
    xml = to_xml(system)
    run = [["E_f"], ["A_s", "E_s"]]          # E failed: no new path before tick 2
    events, ends = tick_events([[("", e) for e in t] for t in run])
    assert first_mismatch(system, events, ends) is not None
    assert first_mismatch(free, events, ends) is None
    assert R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, run,
                    path_writers=("E",)) is not None
    run = [["E_s"], ["A_s", "E_s"]]          # a new path at tick 1: A may be ticked at 2
    events, ends = tick_events([[("", e) for e in t] for t in run])
    assert first_mismatch(system, events, ends) is None
    assert R.admits(xml, MODELS, CONDS, {"C1": None, "C2": True}, VOLATILE, run,
                    path_writers=("E",)) is None
