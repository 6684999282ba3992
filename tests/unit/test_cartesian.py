"""The per-location invariant (verify/symbolic/cartesian.py) contains every reachable product
position: checked against an exhaustive walk of the product (the concrete stepper of
smtbt.explore x the automaton of the negated spec) on nav2 trees and on random paper trees with
random specs, and the proofs that use it agree with the explicit engine."""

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
from smtbt.verify import Options, Verdict, check
from smtbt.verify.symbolic import cartesian
from smtbt.verify.symbolic.encode import encoding


def _outside(system, formula: L.Formula) -> tuple[int, int]:
    """(product positions walked, those the abstraction misses)."""
    enc = encoding(system)
    aut = translate(L.Not(formula), frozenset(enc.events))
    abstract = cartesian.reachable(enc, aut, frozenset())
    assert abstract is not None
    sh = len(system.conditions)
    walked = missed = 0
    for before, (t, r), new in product_steps(system, enc, aut):
        if not new:
            continue
        walked += 1
        if before is None:
            continue
        got = abstract.get((t[0], r))
        unknown = t[1] >> sh
        if got is None or not (
                all(unknown >> i & 1 or got[0][i] & (2 if t[1] >> i & 1 else 1)
                    for i in range(sh))
                and all(m == -1 or m >> v & 1 for m, v in zip(got[1], t[2]))
                and got[2] >> t[3] & 1):
            missed += 1
    return walked, missed

@pytest.mark.parametrize("tree", ["navigate_w_replanning_only_if_path_becomes_invalid",
                                  "odometry_calibration"])
def test_nav2_positions_are_inside(tree):
    mission = load_mission("nav2")
    system = nav2_system(mission, tree)
    for name, text in mission.specs:
        walked, missed = _outside(system, parse_spec(text, mission))
        assert walked > 0 and missed == 0, name

def test_volatile_inputs_are_chosen_again_each_tick():
    """A volatile condition with a fixed first value (IsWithinPathTrackingBounds, which this
    tree's guards read) takes any value from the second tick on: the abstraction must not
    keep the first one."""
    nav2 = load_mission("nav2")
    mission = dataclasses.replace(nav2, init=(*nav2.init, ("IsWithinPathTrackingBounds", True)))
    system = nav2_system(mission, "navigate_to_pose_w_bounds_check")
    for name, text in mission.specs:
        walked, missed = _outside(system, parse_spec(text, mission))
        assert walked > 0 and missed == 0, name

def test_random_paper_positions_are_inside_and_proofs_agree():
    rng = random.Random(21)
    for mission_name in ("pickup", "alarm", "charge"):
        mission = load_mission(mission_name)
        for _ in range(6):
            system = compile_system(mission, random_tree(rng, mission, holes=False))
            formula = random_spec(rng, mission)
            walked, missed = _outside(system, formula)
            assert walked > 0 and missed == 0
            sym = check(system, formula, "symbolic", Options(time_limit=20))
            exp = check(system, formula, "explicit")
            assert sym.verdict in (exp.verdict, Verdict.UNKNOWN)
