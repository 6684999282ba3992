"""BehaviorTree.CPP 4.8.2's ``ManualSelector`` (``include/behaviortree_cpp/controls/
manual_node.h``, ``src/controls/manual_node.cpp`` 20-82).

BT.CPP 4.8.2 neither builds nor registers it: ``manual_node.cpp`` is in no ``CMakeLists.txt``
target and ``src/bt_factory.cpp``'s constructor does not name it (it needs ncurses); an
application that compiles the file registers it itself. smtbt models what the source does.
At every tick an operator picks, in a terminal, one child or a status (``selectChild``: the
children's names and SUCCESS, FAILURE, RUNNING): here the environment's choice. A child
picked is ticked and its status returned, as it is: the node never resets a completed child
(it is ticked again from its SUCCESS or FAILURE: ``keeps_child_status``) and never halts a
RUNNING child when another is picked; its ``halt()`` halts the running children
(``ControlNode::halt``). With no children its ``tick()`` would ask for a status
(``selectStatus``, 40-45), but no tree reaches it: ``VerifyXML`` refuses any control node
without children when the XML is loaded ("The node 'ManualSelector' must have 1 or more
children", ``src/xml_parsing.cpp`` 505-511), so smtbt refuses it at its line too
(``min_children=1``; behaviortreepy: ``tests/reference/test_childless_btcpp.py``).

``repeat_last_selection="true"`` ticks the child picked last without asking, and after a
status was picked indexes ``children_nodes_[253]`` (``NUM_SUCCESS``): undefined behaviour, a
located refusal here.
"""

from __future__ import annotations

from .base import FAILURE, RUNNING, SUCCESS, Action, Ctx, NodeType, Port, Return, Tick, Without


def _enter(c: Ctx) -> Action:
    for i in range(c.children):
        if c.choose(f"the operator picks child {i}"):
            return Tick(i)
    if c.choose("the operator picks SUCCESS"):
        return Return(SUCCESS)
    if c.choose("the operator picks FAILURE"):
        return Return(FAILURE)
    return Return(RUNNING)


def _resume(c: Ctx, i: int, status: str) -> Action:
    return Return(status)


def _check(n: int, p: dict, kids: list[bool]) -> str | None:
    if p["repeat_last_selection"]:
        return ("ManualSelector repeat_last_selection=true is not modelled: after the operator "
                "picked a status, BT.CPP 4.8.2 ticks children_nodes_[253] (manual_node.cpp "
                "49-52), undefined behaviour; write repeat_last_selection=false")
    return None


MANUAL_SELECTOR = NodeType(
    "ManualSelector", "control", "src/controls/manual_node.cpp",
    ports=(Port("repeat_last_selection", "bool", False),), min_children=1, max_children=None,
    enter=_enter, resume=_resume, check=_check, keeps_child_status=lambda n, i: True,
    can_skip=lambda p, kids: any(kids), synthesis=False,
    description="ticks the child an operator picks at each tick (or returns the status they "
                "pick); not built nor registered by BT.CPP 4.8.2 (ncurses)",
    pytrees=Without("an operator's choice in a terminal: py_trees has no such node"),
    generate=Without("BT.CPP 4.8.2 does not register it (it needs ncurses), so no lockstep"))
