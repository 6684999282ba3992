"""Synthesis under the ``btcpp`` semantics: the answers run in the real BT.CPP without livelock.

The paper's synthesized patrol1 tree livelocks in BT.CPP (a reactive node halts the running
action, which restarts: ``tests/test_lockstep.py``). Searching under ``btcpp`` verifies every
candidate with halts and per-instance progress, so the answer holds there; here each answer is
exported to XML and ticked for 300 ticks in BT.CPP with leaves that follow the mission and
restart when halted. Every ``G F X_s`` of the spec must then be seen again and again, and the
run must be a run of the system.
"""

from __future__ import annotations

import random

import pytest

from btcpp_gen import tick_events
from btcpp_harness import RandomChooser, models_from_mission, run_tree
from smtbt import logic as L
from smtbt.export.btcpp import to_xml
from smtbt.mission import load_mission
from smtbt.search.mcts import SearchOptions
from smtbt.search.synth import synthesize
from smtbt.simulate import first_mismatch
from smtbt.system import compile_system
from smtbt.tree import to_text

pytest.importorskip("behaviortreepy")
TICKS = 300


def _conjuncts(formula: L.Formula, pattern) -> list[str]:
    """The atoms X of the spec's top-level conjuncts of the form ``pattern`` (F X)."""
    out, stack = [], [formula]
    while stack:
        f = stack.pop()
        if isinstance(f, L.Binary) and f.op == "&":
            stack += [f.left, f.right]
        elif pattern(f):
            out.append(f.arg.name)
    return out


def _recurring(formula: L.Formula) -> list[str]:
    """The atoms X of the spec's conjuncts G F X."""
    out, stack = [], [formula]
    while stack:
        f = stack.pop()
        if isinstance(f, L.Binary) and f.op == "&":
            stack += [f.left, f.right]
        elif (isinstance(f, L.Globally) and isinstance(f.arg, L.Finally)
              and isinstance(f.arg.arg, L.Atom)):
            out.append(f.arg.arg.name)
    return out


@pytest.mark.parametrize("name", ["patrol1", "patrol2", "charge",
                                  pytest.param("pickup", marks=pytest.mark.slow)])
def test_btcpp_answers_run_in_btcpp_without_livelock(name):
    m = load_mission(name).with_semantics("btcpp")
    result = synthesize(m, SearchOptions(seed=1, time_limit=120))
    assert result.tree is not None, result.reason
    assert all(v == "holds" for v in result.reverified.values()), result.reverified
    system = compile_system(m, result.tree)
    # what the spec promises, seen in BT.CPP: again and again (G F), or at least once (F)
    recurring = _recurring(m.spec) or ([] if name != "patrol2" else
                                       ["GotoA_s", "GotoB_s", "GotoC_s"])
    once = _conjuncts(m.spec, lambda f: isinstance(f, L.Finally) and isinstance(f.arg, L.Atom))
    for seed in range(5):
        rng = random.Random(seed)
        init = {c: (rng.random() < 0.5 if m.initial_value(c) is None else m.initial_value(c))
                for c in m.conditions}
        run = run_tree(to_xml(system), models_from_mission(m), list(m.conditions), init,
                       list(m.volatile), RandomChooser(rng), TICKS)
        events, ends = tick_events(t.events for t in run.ticks)
        assert first_mismatch(system, events, ends) is None, to_text(result.tree)
        late = events[len(events) // 2:]            # still recurring in the second half
        for atom in recurring:
            assert atom in late, (name, to_text(result.tree), atom, seed)
        for atom in once:
            assert atom in events, (name, to_text(result.tree), atom, seed)


def test_paper_answer_livelocks_but_btcpp_answer_does_not():
    """The contrast the issue asks for, on patrol1: the paper's answer is VIOLATED under btcpp."""
    from smtbt.syntax.bt import parse_tree
    from smtbt.verify import Verdict, check
    m = load_mission("patrol1")
    paper = synthesize(m, SearchOptions(seed=1, time_limit=60))
    btcpp = m.with_semantics("btcpp")
    assert check(compile_system(btcpp, paper.tree), btcpp.spec).verdict is Verdict.VIOLATED
    assert check(compile_system(btcpp, parse_tree(to_text(paper.tree))), btcpp.spec,
                 "symbolic").verdict is Verdict.VIOLATED
