"""Lockstep of a mission's ``like`` nodes against the real BehaviorTree.CPP, both directions.

``behaviortreepy`` lets Python define a decorator (``register_simple_decorator``: BT.CPP's
``SimpleDecoratorNode``, which ticks its child once per tick and maps the child's status), so
the custom decorators here are Python nodes registered under their own names that behave as
the library node they are ``like`` (Inverter, ForceSuccess, ForceFailure,
KeepRunningUntilFailure: the library decorators a status map expresses). It has no way to
define a control node in Python, nor to register a library node under another name, so a
custom control ``like = "Sequence"`` is run in BT.CPP as the library node it names (its
element renamed in the XML): what that checks is our model of the custom node, reached
through the mission, against the node it names.

Seeded random trees over the library's nodes, their Inverter/ForceSuccess/ForceFailure/
KeepRunningUntilFailure/Sequence/ReactiveFallback renamed to the custom twins: (1) each
BT.CPP run is a run of the system; (2) random runs of the system replayed in BT.CPP with
scripted leaves give the same events, tick by tick.
"""

from __future__ import annotations

import functools
import random
import re

import pytest

from btcpp_gen import MISSION_TEXT, random_tree, tick_events
from btcpp_harness import RandomChooser, ScriptedChooser, models_from_mission, run_tree
from replay_script import script_of_run
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission_loader import parse_mission
from smtbt.nodes.custom import use_mission_nodes
from smtbt.runs import first_mismatch, random_states
from smtbt.tree import Node, Tree, to_text

bt = pytest.importorskip("behaviortreepy")

TWINS = {"Inverter": "Flipper", "ForceSuccess": "Winner", "ForceFailure": "Loser",
         "KeepRunningUntilFailure": "Keeper", "Sequence": "Chain",
         "ReactiveFallback": "Either"}
KINDS = {"Inverter": "decorator", "ForceSuccess": "decorator", "ForceFailure": "decorator",
         "KeepRunningUntilFailure": "decorator", "Sequence": "control",
         "ReactiveFallback": "control"}
NODES = "".join(f'[nodes.{twin}]\nkind = "{KINDS[lib]}"\nlike = "{lib}"\n'
                for lib, twin in TWINS.items())
MISSION = parse_mission(MISSION_TEXT + NODES, "custom_lockstep.toml")
LEAVES = ["A", "B", "D", "E", "C1", "C2", "AlwaysSuccess", "AlwaysFailure"]
SEEDS = 150
TICKS = 12

S = bt.NodeStatus


@pytest.fixture(autouse=True)
def _nodes():
    """The library has this mission's nodes (another module's may have replaced them)."""
    use_mission_nodes(MISSION.custom_nodes)


def _mapped(table: dict) -> object:
    """A SimpleDecoratorNode's tick: the child's status, mapped (DecoratorNode::executeTick
    resets a child that completed, as the library decorators' resetChild() does)."""
    return lambda status, node: table.get(status, status)


PYTHON_DECORATORS = {
    "Flipper": _mapped({S.SUCCESS: S.FAILURE, S.FAILURE: S.SUCCESS}),
    "Winner": _mapped({S.FAILURE: S.SUCCESS}),
    "Loser": _mapped({S.SUCCESS: S.FAILURE}),
    # SKIPPED: the node's own status, which its tick() set to RUNNING
    "Keeper": _mapped({S.SUCCESS: S.RUNNING, S.SKIPPED: S.RUNNING}),
}


def _factory():
    f = bt.BehaviorTreeFactory()
    for name, tick in PYTHON_DECORATORS.items():
        f.register_simple_decorator(name, tick)
    return f


def _twins(tree: Tree) -> Tree:
    if not isinstance(tree, Node):
        return tree
    kids = tuple(_twins(c) for c in tree.children)
    return Node(TWINS.get(tree.kind, tree.kind), kids, tree.attrs, pos=tree.pos)


def _xml(system) -> str:
    """The export, with the custom controls written as the library node they name."""
    xml = to_xml(system)
    for lib, twin in TWINS.items():
        if KINDS[lib] == "control":
            xml = re.sub(rf"<(/?){twin}\b", rf"<\g<1>{lib}", xml)
    return xml


@functools.cache
def _compiled(seed: int):
    rng = random.Random(seed)
    tree = _twins(random_tree(rng, rng.randint(1, 4), LEAVES))
    try:
        return tree, compile_system(MISSION, tree), rng.getstate()
    except CompileError:
        return None


def _case(seed: int):
    """The seed's tree, its system and the generator after drawing the tree (None: refused);
    the system is compiled once for both directions."""
    got = _compiled(seed)
    if got is None:
        return None
    tree, system, state = got
    rng = random.Random()
    rng.setstate(state)
    return tree, system, rng


def _uses_twins(tree: Tree) -> bool:
    return isinstance(tree, Node) and (tree.kind in TWINS.values()
                                       or any(_uses_twins(c) for c in tree.children))


def test_btcpp_runs_of_like_nodes_are_runs_of_the_system():
    used = 0
    for seed in range(SEEDS):
        case = _case(seed)
        if case is None:
            continue
        tree, system, rng = case
        used += _uses_twins(tree)
        init = {"C1": rng.random() < 0.5, "C2": True}
        run = run_tree(_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                       init, list(MISSION.volatile), RandomChooser(rng), TICKS,
                       factory=_factory)
        events, ends = tick_events(t.events for t in run.ticks)
        bad = first_mismatch(system, events, ends)
        assert bad is None, (seed, to_text(tree), events[:bad + 1])
    assert used >= SEEDS // 3, used


def test_system_runs_with_like_nodes_replay_in_btcpp():
    replayed = 0
    for seed in range(SEEDS):
        case = _case(seed)
        if case is None:
            continue
        tree, system, rng = case
        states = random_states(system, 40, rng)
        ticks = script_of_run(system, states)
        if not ticks:
            continue
        init = {c: bool(states[0][1] >> i & 1) for i, c in enumerate(system.conditions)}
        chooser = ScriptedChooser(ticks)
        run = run_tree(_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                       init, list(MISSION.volatile), chooser, len(ticks), factory=_factory)
        assert chooser.mismatch is None, (seed, to_text(tree), chooser.mismatch)
        assert [t.events for t in run.ticks] == [t.events for t in ticks], to_text(tree)
        replayed += 1
    assert replayed >= SEEDS // 2, replayed


def test_the_lockstep_can_fail():
    """A Python decorator that does not behave as its like node is caught."""
    wrong = dict(PYTHON_DECORATORS, Flipper=_mapped({}))      # passes the status through
    from smtbt.syntax.bt import parse_tree
    tree = parse_tree("(Sequence (Flipper C2) D)")
    system = compile_system(MISSION, tree)

    def factory():
        f = bt.BehaviorTreeFactory()
        for name, tick in wrong.items():
            f.register_simple_decorator(name, tick)
        return f
    run = run_tree(_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                   {"C1": True, "C2": True}, list(MISSION.volatile),
                   RandomChooser(random.Random(0)), 3, factory=factory)
    events, ends = tick_events(t.events for t in run.ticks)
    assert events[:2] == ["C2_s", "D_s"]        # the wrong Flipper let the Sequence go on
    # the system's Flipper fails, so its tick ends at C2_s: the run leaves it there
    assert first_mismatch(system, events, ends) == 0


def test_btcpp_loads_the_placeholder_of_an_opaque_node():
    """An opaque node exports as a library node BT.CPP builds without the project's plugin."""
    from smtbt.syntax.bt import parse_tree
    mission = parse_mission(MISSION_TEXT + '[nodes.Gate]\nkind = "decorator"\nopaque = true\n'
                            '[nodes.Mix]\nkind = "control"\nopaque = true\nticks = 1\n',
                            "opaque.toml")
    system = compile_system(mission, parse_tree("(Sequence (Gate D) (Mix C2))"))
    xml = to_xml(system)
    run = run_tree(xml, models_from_mission(mission), list(mission.conditions),
                   {"C1": True, "C2": True}, list(mission.volatile),
                   RandomChooser(random.Random(0)), 2)
    assert [e for _, e in run.ticks[0].events] == ["D_s", "C2_s"]
