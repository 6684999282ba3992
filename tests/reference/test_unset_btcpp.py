"""Inferred variables and unset entries (issue 18, items 1 and 3) held to the real BT.CPP.

Each tree below uses blackboard variables its mission does not declare, only assigning them
literals and comparing them, so smtbt infers them (the literals plus *unset*, starting
unset). The same XML runs in BT.CPP 4.8.2 (behaviortreepy) on an empty blackboard, tick by
tick: each tick's root status, or the exception its tick threw (reading an entry that does
not exist: "Variable not found"; ``=`` on one: "doesn't exist, yet"), and the entries after
it. Library leaves only, so both runs are deterministic: the system's one run must show the
same: ``root_s`` / ``root_f`` per tick, a ``*_error`` stop where BT.CPP threw, and the same
values (unset where BT.CPP has no entry). The expectations are BT.CPP's, read from BT.CPP."""

from __future__ import annotations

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
        out.append((status, values))
        if status == "throw":
            break
    return out


def _ours(body: str) -> list[tuple[str, dict]]:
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
        tr, state = nxt[0]
        ev = tr.event
        if ev in ("root_s", "root_f") or ev.endswith("_error"):
            values = {}
            for d in board:
                i = state[2][index[d.name]]
                if i != d.unset_index:
                    values[d.name] = d.values[i]
            status = {"root_s": "SUCCESS", "root_f": "FAILURE"}.get(ev, "throw")
            out.append((status, values))
            if status == "throw":
                break
    return out


@pytest.mark.parametrize("body", TREES)
def test_the_system_runs_as_btcpp_on_an_empty_blackboard(body):
    theirs, ours = _btcpp(body), _ours(body)
    assert [s for s, _ in ours] == [s for s, _ in theirs]
    for (_, a), (_, b) in zip(ours, theirs):
        assert {k: str(v) for k, v in a.items()} == {k: str(v) for k, v in b.items()}, body


def test_the_cases_cover_throws_and_both_statuses():
    statuses = {s for body in TREES for s, _ in _btcpp(body)}
    assert statuses == {"SUCCESS", "FAILURE", "throw"}
