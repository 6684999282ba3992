"""The two engines agree on systems with script steps: the explicit engine (held to BT.CPP by
``test_blackboard_btcpp.py``) and the symbolic engine's Z3 terms for the same guard and update
expressions, on the random blackboard cases it encodes, two random specs each (events of the
tree's leaves, and "no script node ever stops")."""

from __future__ import annotations

import random

import pytest

from blackboard_gen import random_case
from btcpp_gen import random_spec
from smtbt import logic as L
from smtbt.compiler import compile_system
from smtbt.errors import CompileError
from smtbt.mission import ERROR_EVENTS
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.result import Options
from smtbt.verify.symbolic.scripts import refusal

SEEDS = 60
# beyond this the symbolic engine's 10 s mostly end UNKNOWN (no comparison): seed 14 (5046
# transitions) costs 100 s of CPU for two UNKNOWNs, seed 37 (549) 22 s for two
MAX_TRANSITIONS = 500


@pytest.mark.parametrize("chunk", range(2))
def test_explicit_and_symbolic_agree(chunk: int):
    same = 0
    for seed in range(chunk, SEEDS, 2):
        _, mission, tree = random_case(seed)
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if refusal(system) is not None or len(system.transitions) > MAX_TRANSITIONS:
            continue
        rng = random.Random(seed)
        for _ in range(2):
            f = random_spec(rng, tree)
            if rng.random() < 0.3:
                f = L.Globally(L.Not(L.Atom(rng.choice(ERROR_EVENTS))))
            a = check(system, f, "explicit")
            b = check(system, f, "symbolic", Options(time_limit=10))
            if b.verdict is Verdict.UNKNOWN:
                continue
            assert a.verdict is b.verdict, (seed, to_text(tree), L.to_text(f))
            same += 1
    assert same >= SEEDS // 2
