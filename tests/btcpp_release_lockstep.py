"""Lockstep of a BehaviorTree.CPP release built from source with the system compiled at it.

What it is for: issue 19's versioned node rules must be right release by release. For a
release V, a seeded random tree (``btcpp_gen``'s, as ``tests/reference/test_lockstep.py``
draws them) is compiled under the mission at ``btcpp_version = V`` (the node rules of V) and
checked both ways against V's build (``btcpp_versions``'s pipe driver):

* :func:`btcpp_mismatch`: BT.CPP's run, with leaves choosing at random, is a run of the
  system; a run BT.CPP ends by throwing (4.3.5's ReactiveSequence ``LogicError``) must end
  with the system's error event of that node;
* :func:`replay_mismatch`: a random run of the system, replayed in BT.CPP with leaves
  scripted to the same choices, is made event for event (a run that ends in an error event
  must make BT.CPP throw there).

Each returns (None or a one-line description of the difference, whether the run ended in an
error), so one process checks many trees and a test asserts the list is empty.
The replay's script is :func:`replay_script.script_and_error` (a run that ends in an error
event keeps its last, partial tick).
"""

from __future__ import annotations

import random
import re
from typing import Any

from btcpp_gen import MISSION, random_tree, tick_events
from btcpp_versions import (ENDLESS, BTCPPError, RandomChooser, ScriptedChooser,
                            models_from_mission, run_tree)
from replay_script import script_and_error
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission import Mission
from smtbt.nodes import LIBRARY, use_release
from smtbt.runs import match_run, random_states
from smtbt.system import System
from smtbt.tree import Node, Tree, to_text

TICKS = 12                 # as test_lockstep
RUN_STEPS = 40             # the length of a replayed random run, as test_lockstep
_THROWER = re.compile(r"\[(\w+)\]: only a single child can return RUNNING")


def mission_at(version: str) -> Mission:
    """test_lockstep's mission at BT.CPP ``version``."""
    return MISSION.with_btcpp_version(version)


# the leaves of test_lockstep's replayed trees: no script node, whose outcome a scripted
# leaf cannot choose
REPLAY_LEAVES = ["A", "B", "D", "E", "C1", "C2", "AlwaysSuccess", "AlwaysFailure"]


# the kinds whose rules differ between the modelled releases (smtbt.semantics.NodeFacts):
# SequenceWithMemory under 4.x, SequenceStar (its 3.8 name) under 3.8
VERSIONED_KINDS = ("ReactiveSequence", "ReactiveFallback", "SequenceWithMemory", "SequenceStar")


def versioned_kinds() -> list[str]:
    """:data:`VERSIONED_KINDS` the library in use registers."""
    return [k for k in VERSIONED_KINDS if k in LIBRARY and not LIBRARY[k].refused]


def versioned_tree(rng: random.Random, depth: int, leaves: list[str] | None = None) -> Tree:
    """A tree of at most ``depth`` levels whose inner nodes are mostly :data:`VERSIONED_KINDS`
    nested in one another, with two or three children (where the releases differ: a second
    child RUNNING, a failed child before a RUNNING one); the rest as :func:`random_tree`."""
    if depth == 0 or rng.random() < 0.15:
        return random_tree(rng, 0, leaves)
    kids = tuple(versioned_tree(rng, depth - 1, leaves) if rng.random() < 0.6
                 else random_tree(rng, depth - 1, leaves) for _ in range(rng.randint(2, 3)))
    return Node(rng.choice(versioned_kinds()), kids)


def case(version: str, seed: int, leaves: list[str] | None = None, versioned: bool = False,
         depth: int = 2) -> tuple[Tree, System] | None:
    """(tree, system at ``version``) of test_lockstep's seed (its replayed trees with
    ``leaves``; ``versioned``: :func:`versioned_tree`'s of ``depth`` levels), None if it does
    not compile."""
    use_release(mission_at(version).rules.node_facts)    # draw over that release's library
    rng = random.Random(seed)
    draw = versioned_tree if versioned else random_tree
    tree = draw(rng, rng.randint(1, 4) if not versioned else depth,
                *([leaves] if leaves else []))
    try:
        return tree, compile_system(mission_at(version), tree)
    except CompileError:
        return None


def btcpp_mismatch(version: str, seed: int, tree: Tree, system: System
                   ) -> tuple[str | None, bool]:
    """Where BT.CPP ``version``'s run of the tree (test_lockstep's seed and chooser) leaves
    the system (None if it is a run of it), and whether BT.CPP threw."""
    rng = random.Random(seed)
    init = {"C1": rng.random() < 0.5, "C2": True}
    try:
        run = run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                       init, list(MISSION.volatile), RandomChooser(rng), TICKS,
                       version=version, stop_on_error=True)
    except BTCPPError as err:
        return f"seed {seed}: {to_text(tree)}: BT.CPP refused it: {err}", False
    ticks = [t.events for t in run.ticks]
    last = ticks.pop() if run.error is not None else None
    events: list[Any]
    ends: list[Any]
    events, ends = map(list, tick_events(ticks)) if ticks else ([], [])
    endless = ENDLESS in (run.error or "")
    if last is not None:                   # the tick BT.CPP's exception ended
        thrower = _THROWER.search(run.error or "")
        names = [e for _, e in last]
        events += names + ([] if endless else [f"{thrower.group(1)}_error" if thrower
                                               else f"raised {run.error}"])
        ends += [False] * len(names) + ([] if endless else [None])
    m = match_run(system, events, ends)
    if m.mismatch is None:
        return None, last is not None and not endless
    return (f"seed {seed}: {to_text(tree)}: BT.CPP {version}'s run leaves the system at event "
            f"{m.mismatch}: {events[:m.mismatch + 1]}"), last is not None


def replay_mismatch(version: str, seed: int, tree: Tree, system: System
                    ) -> tuple[str | None, bool]:
    """Where BT.CPP ``version``, its leaves scripted to a random run of the system, makes
    other events (or throws, or does not; None if it makes the same), and whether the
    system's run ends in an error."""
    rng = random.Random(seed)
    states = random_states(system, RUN_STEPS, rng)
    ticks, stops = script_and_error(system, states)
    if not ticks:
        return None, False
    init = {c: bool(states[0][1] >> i & 1) for i, c in enumerate(system.conditions)}
    chooser = ScriptedChooser(ticks)
    run = run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                   init, list(MISSION.volatile), chooser, len(ticks), version=version,
                   stop_on_error=True)
    made, want = [t.events for t in run.ticks], [t.events for t in ticks]
    if chooser.mismatch is None and made == want and (run.error is not None) == stops:
        return None, stops
    return (f"seed {seed}: {to_text(tree)}: BT.CPP {version} replays {made} "
            f"(error {run.error}) for the system's {want} (error: {stops}); "
            f"{chooser.mismatch}"), stops


def both_directions(build: str, plan: tuple[tuple[bool, int], ...], rules: str | None = None):
    """The lockstep of ``build`` in both directions on each seed of ``plan`` ((versioned,
    seeds), ...), the system compiled at ``rules`` (default: the build's own release): per
    tree and direction (0: BT.CPP's runs are the system's, 1: the system's replay in BT.CPP),
    ``(direction, (tree, system), problem or None, whether the run stopped on an error)``."""
    for versioned, count in plan:
        for seed in range(count):
            for k, (differs, leaves) in enumerate(((btcpp_mismatch, None),
                                                   (replay_mismatch, REPLAY_LEAVES))):
                got = case(rules or build, seed, leaves, versioned)
                if got is not None:
                    yield (k, got, *differs(build, seed, *got))
