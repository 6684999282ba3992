"""Inferred variables and unset entries (issue 18, items 1 and 3) held to the real BT.CPP.

Each tree below uses blackboard variables its mission does not declare, only assigning them
literals and comparing them, so smtbt infers them (the literals plus *unset*, starting
unset). The same XML runs in BT.CPP 4.8.2 (behaviortreepy) on an empty blackboard, tick by
tick: each tick's root status, or the exception its tick threw (reading an entry that does
not exist: "Variable not found"; ``=`` on one: "doesn't exist, yet"), and the entries after
it. Library leaves only, so both runs are deterministic: the system's one run must show the
same: ``root_s`` / ``root_f`` (``idle`` for RUNNING) per tick, a ``*_error`` stop where BT.CPP
threw, and the same values (unset where BT.CPP has no entry). Besides the hand-written trees,
160 seeded random ones (library controls and decorators, Precondition, post attributes). The expectations are BT.CPP's, read from BT.CPP."""

from __future__ import annotations

import random
from xml.sax.saxutils import quoteattr

import behaviortreepy as bt
import pytest

from btcpp_script import _probe
from smtbt.compiler import compile_system
from smtbt.explore import stepper
from smtbt.mission_loader import parse_mission
from smtbt.syntax.btcpp_xml import parse_xml

MISSION = parse_mission('''name = "unset"
conditions = []
spec = "G !root_f"
root_events = true
[actions.Act]
[blackboard]
''')
TICKS = 3

TREES = [
    '<ScriptCondition code="mode == 1"/>',
    '<Sequence><Script code="mode := 1"/><ScriptCondition code="mode == 1"/></Sequence>',
    '<Sequence><Script code="door := \'open\'"/><ScriptCondition code="door == \'closed\'"/>'
    '</Sequence>',
    '<Fallback><Sequence><Script code="s := \'a\'"/><ScriptCondition code="s == \'b\'"/>'
    '</Sequence><Script code="s := \'b\'"/></Fallback>',
    '<Fallback><Script code="x = 3"/><AlwaysSuccess/></Fallback>',
    '<Sequence><AlwaysSuccess _onSuccess="z := 5"/><ScriptCondition code="z == 5"/></Sequence>',
    '<Precondition if="flag == 1" else="FAILURE"><Script code="flag := 1"/></Precondition>',
    '<Sequence><Script code="k := 2"/><ScriptCondition code="k &lt; 3 &amp;&amp; k != 0"/>'
    '<Script code="k := 7"/></Sequence>',
    '<Fallback><ScriptCondition code="n != 0"/><Script code="n := 0"/></Fallback>',
    '<Sequence><Script code="v := 0.5"/><ScriptCondition code="v &lt; 1 &amp;&amp; v != 2"/>'
    '<Script code="v := 1.25"/></Sequence>',
    '<Fallback><Sequence><Script code="v := 0.5"/><ScriptCondition code="v == 1.25"/>'
    '</Sequence><Script code="v = 2.0"/></Fallback>',
]


def _xml(body: str) -> str:
    return f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>'


def _btcpp(body: str) -> list[tuple[str, dict]]:
    """Per tick: SUCCESS / FAILURE / "throw", and the entries after it (string values)."""
    board = bt.Blackboard.create()
    tree = bt.BehaviorTreeFactory().create_tree_from_text(_xml(body), board)
    out = []
    for _ in range(TICKS):
        try:
            status = str(tree.tick_exactly_once()).split(".")[-1]
        except Exception:  # noqa: BLE001 - the exception is the observation
            status = "throw"
        values = {k: v for k, (kind, v) in _probe(board).items()}
        # a root that returns SKIPPED is root_f (docs/semantics.md, reading 11)
        out.append(("FAILURE" if status == "SKIPPED" else status, values))
        if status == "throw":
            break
    return out


def _ours(body: str) -> list[tuple[str, dict]]:
    """The system's one run, per tick: its status, and the values in the state at the tick's
    end, the location whose event ends it (a transition's values are those the control flow
    leaves at the *next* event, so the tick-ending event's own state has already run the next
    tick's scripts up to its first event: docs/semantics.md, reading 14)."""
    system = compile_system(MISSION, parse_xml(_xml(body), "t.xml", MISSION))
    st = stepper(system)
    board = [d for d in system.mission.blackboard]
    index = {v.name: i for i, v in enumerate(system.variables)}
    starts = list(st.initial())
    assert len(starts) == 1
    state, out = starts[0], []
    while len(out) < TICKS:
        nxt = list(st.successors(state))
        assert len(nxt) == 1, [t.event for t, _ in nxt]
        tr, after = nxt[0]
        ev = tr.event
        if ev in ("root_s", "root_f", "idle") or ev.endswith("_error"):
            values = {}
            for d in board:
                i = state[2][index[d.name]]
                if i != d.unset_index:
                    values[d.name] = d.values[i]
            # idle: a tick that ticked no mission leaf and returned RUNNING (reading 7)
            status = {"root_s": "SUCCESS", "root_f": "FAILURE", "idle": "RUNNING"}.get(
                ev, "throw")
            out.append((status, values))
            if status == "throw":
                break
        state = after
    return out


@pytest.mark.parametrize("body", TREES)
def test_the_system_runs_as_btcpp_on_an_empty_blackboard(body):
    theirs, ours = _btcpp(body), _ours(body)
    assert [s for s, _ in ours] == [s for s, _ in theirs]
    for (_, a), (_, b) in zip(ours, theirs):
        assert {k: str(v) for k, v in a.items()} == {k: str(v) for k, v in b.items()}, body


# random trees: library nodes only (deterministic in BT.CPP and in the system), scripts over
# two int variables and a string one that they only assign literals and compare
CONTROLS = ["Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback", "SequenceWithMemory"]
DECORATORS = ["Inverter", "ForceSuccess", "ForceFailure", "RunOnce"]
INTS, STRINGS = ["p", "q"], ["a", "b"]


def _lit(rng: random.Random, var: str) -> str:
    return repr(rng.choice(STRINGS)) if var == "s" else str(rng.randint(0, 3))


def _assign(rng: random.Random) -> str:
    var = rng.choice(INTS + ["s"])
    return f"{var} {':=' if rng.random() < 0.85 else '='} {_lit(rng, var)}"


def _compare(rng: random.Random) -> str:
    var = rng.choice(INTS + ["s"])
    op = rng.choice(["==", "!="] if var == "s" else ["==", "!=", "<", ">=", "<="])
    one = f"{var} {op} {_lit(rng, var)}"
    if rng.random() < 0.25:
        other = rng.choice(INTS)
        return f"{one} {rng.choice(['&&', '||'])} {other} == {_lit(rng, other)}"
    return one


def _node(rng: random.Random, depth: int) -> str:
    r = rng.random()
    post = (f" _onSuccess={quoteattr(_assign(rng))}" if rng.random() < 0.1 else "")
    if depth == 0 or r < 0.35:
        leaf = rng.random()
        if leaf < 0.4:
            code = "; ".join(_assign(rng) for _ in range(rng.randint(1, 2)))
            return f"<Script code={quoteattr(code)}{post}/>"
        if leaf < 0.8:
            return f"<ScriptCondition code={quoteattr(_compare(rng))}{post}/>"
        return f"<{rng.choice(['AlwaysSuccess', 'AlwaysFailure'])}{post}/>"
    if r < 0.75:
        kind = rng.choice(CONTROLS)
        kids = "".join(_node(rng, depth - 1) for _ in range(rng.randint(1, 3)))
        return f"<{kind}{post}>{kids}</{kind}>"
    if r < 0.9:
        kind = rng.choice(DECORATORS)
        return f"<{kind}{post}>{_node(rng, depth - 1)}</{kind}>"
    return (f"<Precondition if={quoteattr(_compare(rng))} "
            f"else=\"{rng.choice(['SUCCESS', 'FAILURE'])}\"{post}>{_node(rng, depth - 1)}"
            f"</Precondition>")


@pytest.mark.parametrize("chunk", range(2))
def test_random_trees_over_inferred_variables_run_as_in_btcpp(chunk: int):
    seen: dict[str, int] = {}
    for seed in range(chunk, 160, 2):
        body = _node(random.Random(seed), 3)
        theirs, ours = _btcpp(body), _ours(body)
        assert [s for s, _ in ours] == [s for s, _ in theirs], (seed, body)
        for (_, a), (_, b) in zip(ours, theirs):
            assert {k: str(v) for k, v in a.items()} == {k: str(v) for k, v in b.items()}, \
                (seed, body)
        for status, _ in theirs:
            seen[status] = seen.get(status, 0) + 1
    print(f"random trees over inferred variables: BT.CPP ticks {seen}")
    assert set(seen) >= {"SUCCESS", "FAILURE", "throw"}


def test_the_cases_cover_throws_and_both_statuses():
    statuses = {s for body in TREES for s, _ in _btcpp(body)}
    assert statuses == {"SUCCESS", "FAILURE", "throw"}
