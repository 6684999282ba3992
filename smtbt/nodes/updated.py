"""BehaviorTree.CPP 4.8.2's nodes that ask whether a blackboard entry was written since they
last looked: the leaf ``WasEntryUpdated`` (``actions/updated_action.h``,
``src/actions/updated_action.cpp`` 39-67) and the decorators ``SkipUnlessUpdated`` and
``WaitValueUpdate`` (``decorators/updated_decorator.h``, ``src/decorators/
updated_decorator.cpp`` 41-76; ``src/bt_factory.cpp`` registers them with ``if_not_updated``
SKIPPED and RUNNING).

Each keeps ``sequence_id_`` (0 at creation): the entry's sequence id when it last looked.
The leaf looks at every tick: SUCCESS if the id changed (it takes the new one), FAILURE if
not or if the entry does not exist. The decorator looks only while it is not executing its
child (``still_executing_child_``): not updated (or no entry) returns ``if_not_updated``
without ticking the child; updated ticks the child, and a RUNNING child is ticked again at
the next tick without looking. Its ``halt()`` only clears ``still_executing_child_``: it does
**not** halt the child (``halts_child``). The look is ``Ctx.script("updated")``: with a
``[blackboard]`` a step over the node's "updated" bit (:mod:`smtbt.compiler.entries`),
without one the environment's choice.
"""

from __future__ import annotations

from .base import (COMPLETED, FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, NodeType, Port,
                   Return, Tick, Var, Without)

_PY = Without("it reads a blackboard entry's sequence id, which py_trees' blackboard does not "
              "have")
_GEN = Without("its entry is a blackboard entry: drawn by tests/blackboard_gen.py")


def _entry_check(n: int, p: dict, kids: list[bool]) -> str | None:
    if not p["entry"]:      # the constructor: LogicError("Missing port 'entry' in ", name)
        return "needs a non-empty attribute 'entry' (BT.CPP: \"Missing port 'entry'\")"
    return None


def _was_updated(c: Ctx) -> str:
    return SUCCESS if c.script("updated") else FAILURE


SINCE = "4.6.0"        # registered from ecd41b1c (4.6.0), src/bt_factory.cpp

WAS_ENTRY_UPDATED = NodeType(
    "WasEntryUpdated", "leaf", "src/actions/updated_action.cpp", leaf=_was_updated,
    ports=(Port("entry", "text"),), check=_entry_check, synthesis=False, since=SINCE,
    description="SUCCESS if the entry was written since the node last looked (the first "
                "time: if it exists), else FAILURE", pytrees=_PY, generate=_GEN)


def _decorator(name: str, if_not: str) -> NodeType:
    def enter(c: Ctx) -> Action:
        if c.test("executing", "==", 1):         # continue an asynchronous child
            return Tick(0)
        if not c.script("updated"):
            return Return(if_not)
        return Tick(0)

    def resume(c: Ctx, i: int, status: str) -> Action:
        c.set("executing", 1 if status == RUNNING else 0)
        if status in COMPLETED:                  # DecoratorNode::executeTick resets it
            c.reset_children()
        return Return(status)

    return NodeType(
        name, "decorator", "src/decorators/updated_decorator.cpp",
        ports=(Port("entry", "text"),), min_children=1, max_children=1,
        variables=lambda n, p, kids: [Var("executing", 2)], enter=enter, resume=resume,
        can_skip=lambda p, kids: if_not == SKIPPED or kids[0], check=_entry_check,
        halts_child=False, synthesis=False, since=SINCE,
        description=f"ticks its child when the entry was written since it last looked, else "
                    f"returns {if_not.upper()}; a RUNNING child is ticked again without "
                    f"looking; its halt() does not halt the child",
        pytrees=_PY, generate=_GEN)


SKIP_UNLESS_UPDATED = _decorator("SkipUnlessUpdated", SKIPPED)
WAIT_VALUE_UPDATE = _decorator("WaitValueUpdate", RUNNING)

UPDATED_LEAVES = (WAS_ENTRY_UPDATED,)
UPDATED_DECORATORS = (SKIP_UNLESS_UPDATED, WAIT_VALUE_UPDATE)
