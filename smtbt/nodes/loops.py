"""BehaviorTree.CPP 4.8.2's ``LoopInt``, ``LoopBool``, ``LoopDouble`` and ``LoopString``
(``include/behaviortree_cpp/decorators/loop_node.h`` 36-123, ``LoopNode<T>``; registered in
``src/bt_factory.cpp``).

At a tick from IDLE the node copies its literal queue (``queue="1;2;3"``, parsed when the tree
is created: ``splitString`` on ``;`` and ``convertFromString<T>`` of each part, 125-200); while
its child is not RUNNING it pops the front element into its ``value`` output port and ticks
the child; with nothing to pop it returns ``if_empty``. A child's SUCCESS (and SKIPPED)
gives RUNNING: one element per tick; FAILURE gives FAILURE. Its ``halt()`` is
DecoratorNode's (the child halted, the copy made again at the next tick from IDLE).

A literal queue is a position counter (``pos``, the elements popped) and BT.CPP's
``child_running_``. The element written to ``value`` is a step (``Ctx.script("loop", k)``,
:mod:`smtbt.compiler.entries`) with a ``[blackboard]``; without one it is not modelled.
"""

from __future__ import annotations

from .base import (COMPLETED, FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, NodeType, Port,
                   Return, Tick, Var, Without)

IF_EMPTY = {"SUCCESS": SUCCESS, "FAILURE": FAILURE, "SKIPPED": SKIPPED}
# the C++ type of each node's elements (convertFromString<T>, the value port's type)
ELEMENT = {"LoopInt": "int", "LoopBool": "bool", "LoopDouble": "double", "LoopString": "string"}


def _size(queue: str) -> int:
    """The number of elements of a literal queue (a ``{key}`` queue is refused by the
    compiler before a rule runs)."""
    if queue.startswith("{") or not queue:     # splitString: the parts between ';'
        return 0
    return queue.count(";") + (0 if queue.endswith(";") else 1)


def _enter(c: Ctx) -> Action:
    if c.test("child_running", "==", 1):           # no pop while the child is RUNNING
        return Tick(0)
    if c.param("queue").startswith("{"):             # the entry's queue, popped in place
        if c.script("pop"):
            return Tick(0)
        return Return(IF_EMPTY[c.param("if_empty")])
    n = _size(c.param("queue"))
    for k in range(n):
        if c.test("pos", "==", k):
            c.set("pos", k + 1)
            c.script("loop", k)                      # setOutput("value", element k)
            return Tick(0)
    c.set("pos", 0)                                  # completed: the next tick is from IDLE
    return Return(IF_EMPTY[c.param("if_empty")])


def _resume(c: Ctx, i: int, status: str) -> Action:
    c.set("child_running", 1 if status == RUNNING else 0)
    if status in COMPLETED:
        c.reset_children()
    if status == FAILURE:
        c.set("pos", 0)
        return Return(FAILURE)
    return Return(RUNNING)


def _check(n: int, p: dict, kids: list[bool]) -> str | None:
    if p["if_empty"] not in IF_EMPTY:
        return (f"if_empty={p['if_empty']!r}: one of SUCCESS, FAILURE, SKIPPED (RUNNING and "
                f"IDLE are not modelled)")
    return None


def _loop(name: str) -> NodeType:
    return NodeType(
        name, "decorator", "include/behaviortree_cpp/decorators/loop_node.h",
        ports=(Port("queue", "text"), Port("if_empty", "str", "SUCCESS"),
               Port("value", "text", "")),
        min_children=1, max_children=1,
        variables=lambda n, p, kids: [Var("pos", _size(p["queue"]) + 1),
                                      Var("child_running", 2)],
        enter=_enter, resume=_resume, check=_check,
        can_skip=lambda p, kids: p["if_empty"] == "SKIPPED",
        synthesis=False,
        description=f"pops the elements of its queue ({ELEMENT[name]}s) into `value`, one "
                    f"per tick, ticking its child for each (RUNNING while any remain, FAILURE "
                    f"when the child fails), then returns if_empty",
        pytrees=Without("it pops a queue into a blackboard entry, which the py_trees export does "
                         "not model"),
        generate=Without("its value port writes the blackboard: drawn by "
                         "tests/blackboard_gen.py"),
        since=SINCE[name])


# the first release registering each (src/bt_factory.cpp): 8e9a77e2 (4.2.0), 2341397e (4.3.5)
SINCE = {"LoopInt": "4.3.5", "LoopBool": "4.3.5", "LoopDouble": "4.2.0", "LoopString": "4.2.0"}


LOOPS = tuple(_loop(n) for n in ELEMENT)
