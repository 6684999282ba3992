"""The abstract product of verify/symbolic/relational.py contains every reachable product
position and every step between two of them: checked against an exhaustive walk of the
product (the concrete stepper of smtbt.explore x the automaton of the negated spec) on nav2
trees and random paper trees with random specs; where it proves a spec, the explicit engine
agrees (test_cartesian checks the symbolic engine's verdicts on the same random systems)."""

from __future__ import annotations

import dataclasses
import random

import pytest

from product_walk import nav2_system, product_steps
from randgen import random_spec, random_tree
from smtbt import logic as L
from smtbt.compiler import compile_system
from smtbt.ltl.buchi import translate
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.verify import Verdict, check
from smtbt.verify.symbolic import relational
from smtbt.verify.symbolic.encode import encoding
from smtbt.verify.symbolic.scc_induction import fair_sccs


def _outside(system, formula: L.Formula) -> tuple[int, int, int]:
    """(product positions walked, those no key covers, steps that are no edge of the graph)."""
    enc = encoding(system)
    aut = translate(L.Not(formula), frozenset(enc.events))
    got = relational.key_graph(enc, aut, frozenset())
    assert got is not None
    masks, edges, hit = got
    assert hit is None
    sh, pack = len(system.conditions), relational.packer(system)[0]

    def key(s: tuple, q: int) -> tuple:
        return (s[0], q, pack(s[2]))

    def covered(s: tuple, q: int) -> bool:
        m = masks.get(key(s, q))
        unknown = s[1] >> sh
        return m is not None and all(
            unknown >> i & 1 or (m[0] if s[1] >> i & 1 else m[1]) >> i & 1 for i in range(sh))

    walked = missed = lost = 0
    for before, after, new in product_steps(system, enc, aut):
        if before is not None:
            lost += key(*after) not in edges.get(key(*before), ())
        if new:
            walked += 1
            missed += not covered(*after)
    return walked, missed, lost

@pytest.mark.parametrize("tree", ["navigate_w_replanning_only_if_path_becomes_invalid",
                                  "odometry_calibration"])
def test_nav2_positions_and_steps_are_inside(tree):
    mission = load_mission("nav2")
    system = nav2_system(mission, tree)
    for name, text in mission.specs:
        walked, missed, lost = _outside(system, parse_spec(text, mission))
        assert walked > 0 and missed == 0 and lost == 0, name

@pytest.mark.parametrize("first", [True, False])
def test_volatile_inputs_are_chosen_again_each_tick(first):
    """A volatile condition with a fixed first value takes either value from the second tick
    on (as in test_cartesian)."""
    nav2 = load_mission("nav2")
    mission = dataclasses.replace(nav2, init=(*nav2.init, ("IsWithinPathTrackingBounds", first)))
    system = nav2_system(mission, "navigate_to_pose_w_bounds_check")
    for name, text in mission.specs:
        walked, missed, lost = _outside(system, parse_spec(text, mission))
        assert walked > 0 and missed == 0 and lost == 0, name

def _proves(system, formula) -> bool | None:
    enc = encoding(system)
    aut = translate(L.Not(formula), frozenset(enc.events))
    return relational.fair_cycle_free(enc, aut, fair_sccs(aut), frozenset())

def test_nav2_proofs_agree_with_the_explicit_engine():
    """On the small nav2 trees, every spec the abstract product proves holds for the explicit
    engine; it proves the liveness specs there that SCC induction could not (the doc's
    "not decided" pairs: navigation-ends, follow-under-fairness)."""
    mission = load_mission("nav2")
    proved = 0
    for tree in ("navigate_w_replanning_distance", "follow_point",
                 "navigate_w_replanning_only_if_path_becomes_invalid"):
        system = nav2_system(mission, tree)
        for name, text in mission.specs:
            formula = parse_spec(text, mission)
            exp = check(system, formula, "explicit")
            if _proves(system, formula):
                proved += 1
                assert exp.verdict is Verdict.HOLDS, (tree, name)
    assert proved >= 20

def test_random_paper_positions_are_inside_and_proofs_agree():
    rng = random.Random(21)
    proved = 0
    for mission_name in ("pickup", "alarm", "charge"):
        mission = load_mission(mission_name)
        for _ in range(6):
            system = compile_system(mission, random_tree(rng, mission, holes=False))
            formula = random_spec(rng, mission)
            walked, missed, lost = _outside(system, formula)
            assert walked > 0 and missed == 0 and lost == 0
            exp = check(system, formula, "explicit")
            if _proves(system, formula):
                proved += 1
                assert exp.verdict is Verdict.HOLDS
    assert proved > 0
