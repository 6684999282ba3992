"""Synthesis under the ``btcpp`` semantics: the answers run in the real BT.CPP without livelock.

The paper's synthesized patrol1 tree livelocks in BT.CPP (a reactive node halts the running
action, which restarts: ``tests/reference/test_lockstep.py``). Searching under ``btcpp`` verifies every
candidate with halts and per-instance progress, so the answer holds there; here each answer is
exported to XML and ticked for 300 ticks in BT.CPP with leaves that follow the mission and
restart when halted. Every ``G F X_s`` of the spec must then be seen again and again, and the
run must be a run of the system (lockstep); Spin confirms each answer on the exported Promela.
The search grammar of a ``btcpp`` mission is ``grammars/btcpp.grammar`` (memory and reactive
Sequence/Fallback, Parallel, decorators); the two bundled missions ``measure`` and ``grasp``
need a memory node or a decorator, which the paper's grammar does not have.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from btcpp_gen import tick_events
from btcpp_harness import RandomChooser, models_from_mission, run_tree
from smtbt import logic as L
from smtbt.export.btcpp_xml import to_xml
from smtbt.mission_loader import load_mission
from smtbt.search.mcts import SearchOptions
from smtbt.search.synthesis import synthesize
from smtbt.runs import first_mismatch
from smtbt.compiler import compile_system
from smtbt.tree import Node, leaves, to_text

from spin_oracle import spin_available, spin_verdicts

pytest.importorskip("behaviortreepy")
# what each spec promises again and again where it is not a top-level G F X conjunct
RECURRING = {"patrol2": ["GotoA_s", "GotoB_s", "GotoC_s"], "grasp": ["Place_s"]}
TICKS = 300
ROOT = Path(__file__).resolve().parents[2]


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


@pytest.mark.parametrize("name", ["patrol1", "patrol2", "charge", "measure", "grasp", "alarm",
                                  pytest.param("pickup", marks=pytest.mark.slow)])
def test_btcpp_answers_run_in_btcpp_without_livelock(name):
    """alarm too (issue 21 item 5: not solved over btcpp.grammar before, a 5-leaf answer in
    about 4 s now): a smallest answer, every tree of 4 leaves ruled out (the cover rule's
    split on Alarm proves it without search)."""
    m = load_mission(name).with_semantics("btcpp")
    result = synthesize(m, SearchOptions(seed=1, time_limit=120 if name != "alarm" else 60),
                        reverify_with="both" if name != "alarm" else "explicit")
    assert result.tree is not None, result.reason
    assert result.grammar.startswith("grammars/btcpp.grammar")
    n = sum(1 for _ in leaves(result.tree))
    assert result.bound["proved_up_to"] == n - 1, (result.bound, to_text(result.tree))
    if name == "alarm":
        assert n == 5 and result.search_seconds < 60
    # explicit proves it; the symbolic re-verification has a time budget, and on a loaded
    # machine it may only run out (grasp: unknown), never refute
    assert result.reverified.get("explicit") == "holds", result.reverified
    assert set(result.reverified.values()) <= {"holds", "unknown"}, result.reverified
    system = compile_system(m, result.tree)
    if spin_available():
        assert spin_verdicts(system, {"p": m.spec}) == {"p": True}, to_text(result.tree)
    # what the spec promises, seen in BT.CPP: again and again (G F), or at least once (F)
    recurring = _recurring(m.spec) or RECURRING.get(name, [])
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


MEMORY = {"Sequence", "Fallback"}          # BT.CPP's Sequence and Fallback resume where they were


def _kinds(t) -> set[str]:
    if isinstance(t, Node):
        return {t.kind}.union(*(_kinds(c) for c in t.children))
    return set()


@pytest.mark.parametrize("name, needs", [
    ("measure", MEMORY),
    pytest.param("grasp", {"RetryUntilSuccessful"}, marks=pytest.mark.slow)])
def test_the_two_btcpp_missions_need_memory_or_a_decorator(name, needs):
    """The paper's grammar (under btcpp: ReactiveSequence and ReactiveFallback only) has no
    answer of up to 4 leaves; btcpp.grammar has one of at most 3, with what the mission needs
    (every seed's answer)."""
    m = load_mission(name)
    paper = synthesize(m, SearchOptions(seed=1, time_limit=120, max_leaves=4),
                       grammar_path=str(ROOT / "grammars" / "paper.grammar"))
    assert not paper.found and paper.reason == "exhausted" and \
        paper.bound["proved_up_to"] == 4
    for seed in (1, 2, 3):
        r = synthesize(m, SearchOptions(seed=seed, time_limit=120))
        assert r.found and sum(1 for _ in leaves(r.tree)) <= 3
        assert _kinds(r.tree) & needs, to_text(r.tree)
