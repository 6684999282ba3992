"""Nested Parallel nodes compile without enumerating configurations no run reaches (issue 21).

The compiler drops a control path whose start no run reaches: a Parallel or ParallelAll
entered with every child done, or with counts that completed it at its last tick
(``Ctx.unreachable``), and, at a leaf, an ancestor Parallel whose branch to the leaf is done
(``NodeType.ticking``). Those are claims about every reachable configuration of the node; the
outcome analysis (:mod:`smtbt.nodes.outcomes`) visits exactly those and fails on a claim that
one of them breaks. Here: every threshold of both nodes passes it, a wrong claim fails it,
and the compiled systems stay small (the lockstep tests check them against BT.CPP).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import replace

import pytest

import bench_scripts
from smtbt.compiler import compile_system
from smtbt.mission_loader import parse_mission
from smtbt.nodes import LIBRARY
from smtbt.nodes.base import FAILURE, RUNNING, SKIPPED, SUCCESS
from smtbt.nodes.outcomes import may_return
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.verify import Verdict, check
from smtbt.spec import parse_spec

B = bench_scripts.load("bench_parallel_nodes")
KID_SETS = [frozenset(s) for r in range(1, 5)
            for s in itertools.combinations((SUCCESS, FAILURE, RUNNING, SKIPPED), r)]
THREE = [frozenset({SUCCESS, FAILURE, RUNNING}), frozenset({SUCCESS, FAILURE, RUNNING, SKIPPED}),
         frozenset({SUCCESS, RUNNING}), frozenset({FAILURE, SKIPPED})]   # for 3 children


def _ports(kind: str, n: int):
    if kind == "ParallelAll":
        return [{"max_failures": f} for f in range(-n - 1, n + 1)
                if (f if f >= 0 else max(n + f + 1, 0)) <= n]
    th = [v for v in range(-n - 1, n + 1) if (v if v >= 0 else max(n + v + 1, 0)) <= n]
    return [{"success_count": s, "failure_count": f} for s in th for f in th]


@pytest.mark.parametrize("kind", ["Parallel", "ParallelAll"])
def test_the_claims_hold_on_every_reachable_configuration(kind: str) -> None:
    """The outcome analysis runs the rule from every configuration a run reaches (any child
    outcomes, halts, resets): no claim of unreachability and no ticking fact fails there."""
    ntype = LIBRARY[kind]
    runs = 0
    for n in (1, 2, 3):
        sets = KID_SETS if n < 3 else THREE
        for ports in _ports(kind, n):
            for kids in itertools.product(sets, repeat=n):
                out = may_return(ntype, ports, kids)
                assert out <= {SUCCESS, FAILURE, RUNNING, SKIPPED}
                runs += 1
    assert runs > 300


def test_a_wrong_claim_fails_the_analysis() -> None:
    """A ticking fact that is false (ParallelAll ticks child i with done_i == 1) is found."""
    wrong = replace(LIBRARY["ParallelAll"], ticking=lambda n, i: ((f"done{i}", "==", 1),))
    with pytest.raises(AssertionError, match="ticks child 0 with not done0 == 1"):
        may_return(wrong, {"max_failures": 1}, (frozenset({SUCCESS, RUNNING}),) * 2)


def _system(kind: str, outer: int, inner: int):
    m = parse_mission(B.mission(outer * inner), "parallel.toml")
    return m, compile_system(m, parse_xml(B.xml(kind, outer, inner), "parallel.xml", m))


def test_nested_parallel_all_has_a_location_per_leaf() -> None:
    """No halt location: every completion finds its children done (reset, not halted), and
    the leaves' paths assume their branch is not done."""
    _, system = _system("ParallelAll", 3, 3)
    assert len(system.locations) == 18 + 17    # 9 actions and 9 conditions; no idle tick
    assert {loc.kind for loc in system.locations} == {"action", "condition"}
    assert len(system.transitions) < 4000      # 8718 with the configurations no run reaches


@pytest.mark.slow
def test_nested_parallel_is_decided_by_both_engines() -> None:
    """3 x 2 nested ParallelAll (6 s and 37,242 transitions before): both engines agree."""
    m, system = _system("ParallelAll", 3, 2)
    assert len(system.transitions) < 2000
    for engine in ("explicit", "symbolic"):
        assert check(system, parse_spec("G (A0_s -> C0)", m), engine).verdict is Verdict.HOLDS
        assert check(system, parse_spec("G !A5_f", m), engine).verdict is Verdict.VIOLATED


@pytest.mark.slow
def test_a_tree_once_too_large_is_decided() -> None:
    """4 x 3 nested ParallelAll was "too large for the btcpp compiler" (over 100,000
    transitions); it compiles in seconds, and the symbolic engine proves an invariant over its
    more than 2 million reachable states (k-induction, about 20 s)."""
    t0 = time.perf_counter()
    m, system = _system("ParallelAll", 4, 3)
    assert time.perf_counter() - t0 < 30 and len(system.transitions) < 15_000
    r = check(system, parse_spec("G (A0_s -> C0)", m), "symbolic")
    assert r.verdict is Verdict.HOLDS, r.reason


def test_a_wrong_count_claim_fails_the_analysis(monkeypatch) -> None:
    """The kept-counts claim without its one exception (``success_count="0"``: child 0 is
    ticked before the first test, so it returns while the cleared counts decide) is found."""
    from smtbt.nodes import outcomes, parallel

    def wrong(c, i):
        if parallel._parallel_decides(c):
            c.unreachable("Parallel's child returned while the counts had completed the node")
    kids = (frozenset({SUCCESS, RUNNING}),) * 2
    ports = {"success_count": 0, "failure_count": 1}
    outcomes._may_return.cache_clear()
    monkeypatch.setattr(parallel, "_kept_counts", wrong)
    try:
        with pytest.raises(AssertionError, match="declared unreachable: Parallel's child"):
            may_return(LIBRARY["Parallel"], ports, kids)
    finally:
        outcomes._may_return.cache_clear()
    monkeypatch.undo()
    assert may_return(LIBRARY["Parallel"], ports, kids) == {SUCCESS}


def test_a_completed_parallel_with_every_child_done_halts_nothing() -> None:
    """3 x 3 nested Parallel (default thresholds): a success completes a Parallel only with
    every child done, so no condition's success leads to a halt, and the system is a third
    of what it was (6,760 transitions when every completion halted every child)."""
    _, system = _system("Parallel", 3, 3)
    halts = {loc.index for loc in system.locations if loc.kind == "halt"}
    assert halts, "a failure still halts the running siblings"
    into = [t for t in system.transitions if t.target in halts]
    assert into and all(t.event.endswith(("_f", "_h")) for t in into), \
        sorted({t.event for t in into})
    assert len(system.transitions) < 2500


def test_a_decorator_does_not_halt_a_completed_child() -> None:
    """DecoratorNode::resetChild halts only a RUNNING child: after the Sequence under a
    Repeat (or ForceSuccess) completed, nothing below it is halted, so no completion of the
    Sequence leads to a halt location; only the Repeat's own halt from above could (none
    here), and the running actions are halted by nobody else."""
    m = parse_mission(B.mission(3), "decorated.toml")
    for wrap in ('<Repeat num_cycles="5">{}</Repeat>', "<ForceSuccess>{}</ForceSuccess>",
                 '<RetryUntilSuccessful num_attempts="4">{}</RetryUntilSuccessful>'):
        body = wrap.format("<Sequence>" + "".join(f'<Action ID="A{i}"/>' for i in range(3))
                           + "</Sequence>")
        xml = (f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">{body}'
               f'</BehaviorTree></root>')
        system = compile_system(m, parse_xml(xml, "decorated.xml", m))
        kinds = {loc.kind for loc in system.locations}
        assert "halt" not in kinds, (wrap, len(system.transitions))
