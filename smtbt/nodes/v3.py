"""The nodes only BehaviorTree.CPP 3 registers: BlackboardCheckInt/Double/String/Bool and
SubTreePlus (3.8.7 ``src/bt_factory.cpp``; removed in 4.0.1 by 84422ffe). SequenceStar, 3.8's
SequenceWithMemory, is in :mod:`.controls` beside it.

Each entry has ``until="3.8.8"`` (the last 3.x tag): :func:`smtbt.nodes.use_release` puts it
in the library only while a 3.x release is used; under 4.x the name is unknown and gets the
hint of :mod:`.old_names`.

* ``BlackboardCheck<T>`` (``include/behaviortree_cpp_v3/decorators/blackboard_precondition.h``
  at 3.8.7): ticks its child while ``value_A`` and ``value_B``, read as ``T``, are equal
  (doubles within float epsilon); else halts a RUNNING child and returns
  ``return_on_mismatch`` (default FAILURE). A value that does not convert (``getInput``
  fails) is a mismatch. Two literals compare once, here; a ``{key}`` entry is read at every
  tick from a blackboard smtbt does not model, so the comparison is the environment's choice.
* ``SubTreePlus``: a ``<SubTree>`` whose blackboard remaps ``{key}`` values, sets literal
  ones, and ``__autoremap`` (:mod:`smtbt.compiler.scopes`); its tick passes its child's
  status, as SubTree's.
"""

from __future__ import annotations

import re

from .base import (COMPLETED, FAILURE, RUNNING, SUCCESS, Action, Ctx, Generate, NodeType, Port,
                   Return, Tick, Without)

__all__ = ["BLACKBOARD_CHECKS", "SUBTREE_PLUS", "V3_ONLY", "values_match"]

UNTIL = "3.8.8"          # the last 3.x tag: what these entries' ``until`` says
_HEADER = "include/behaviortree_cpp_v3/decorators/blackboard_precondition.h"
_INT = re.compile(r"\s*[+-]?\d+")                       # std::stoi's prefix
_FLOAT = re.compile(r"\s*[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?|inf|nan)",
                    re.IGNORECASE)                      # std::stod's (decimal) prefix
_BOOL = {"0": False, "1": True, "true": True, "TRUE": True, "True": True, "false": False,
         "FALSE": False, "False": False}                # convertFromString<bool>, 3.8.7
_EPS = 1.1920928955078125e-07                            # numeric_limits<float>::epsilon()


def _entry(text: str) -> bool:
    return text.startswith("{") and text.endswith("}") and len(text) > 2


def _convert(kind: str, text: str) -> object:
    """``text`` as ``convertFromString<T>`` reads it at 3.8.7 (``src/basic_types.cpp``);
    None where it throws (``getInput`` then fails)."""
    if kind == "String":
        return text
    if kind == "Bool":
        return _BOOL.get(text)
    m = (_INT if kind == "Int" else _FLOAT).match(text)
    if m is None:
        return None
    return int(m.group(0)) if kind == "Int" else float(m.group(0))


def values_match(kind: str, a: str, b: str) -> bool | None:
    """Do two literal values compare equal as ``BlackboardCheck<kind>`` reads them? None:
    one is a blackboard entry (read at every tick)."""
    if _entry(a) or _entry(b):
        return None
    x, y = _convert(kind, a), _convert(kind, b)
    if x is None or y is None:
        return False
    if kind == "Double":
        return abs(x - y) <= _EPS       # type: ignore[operator]
    return x == y


_STATUS = {"SUCCESS": SUCCESS, "FAILURE": FAILURE, "RUNNING": RUNNING}


def _check_enter(kind: str):
    def enter(c: Ctx) -> Action:
        same = values_match(kind, c.param("value_A"), c.param("value_B"))
        if same is None:
            same = c.choose(f"BlackboardCheck{kind}: value_A == value_B")
        if same:
            return Tick(0)
        c.halt_child(0)                      # haltChild() of a RUNNING child
        return Return(_STATUS.get(c.param("return_on_mismatch"), FAILURE))
    return enter


def _check_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.reset_children()                   # DecoratorNode::executeTick resets it
    return Return(status)


def _mismatch_check(n: int, p: dict, kids: list[bool]) -> str | None:
    if p["return_on_mismatch"] == "IDLE":
        return ("return_on_mismatch=\"IDLE\": BT.CPP's parent then throws 'A child node must "
                "never return IDLE'")
    return None


def _check_attrs(rng, n: int) -> tuple:
    return (("value_A", rng.choice(["1", "2"])), ("value_B", rng.choice(["1", "2"])),
            ("return_on_mismatch", rng.choice(["SUCCESS", "FAILURE"])))


def _blackboard_check(kind: str) -> NodeType:
    return NodeType(
        f"BlackboardCheck{kind}", "decorator", _HEADER + " (3.8)",
        ports=(Port("value_A", "text"), Port("value_B", "text"),
               Port("return_on_mismatch", "str", "FAILURE")),
        min_children=1, max_children=1, enter=_check_enter(kind), resume=_check_resume,
        check=_mismatch_check,
        description=f"ticks its child while value_A == value_B (as {kind.lower()}s), else "
                    f"returns return_on_mismatch",
        pytrees=Without("BT.CPP 3 only: py_trees has no such decorator"), synthesis=False,
        generate=Generate(attrs=_check_attrs) if kind in ("Int", "String") else
        Without("drawn as BlackboardCheckInt and BlackboardCheckString, the same class"),
        until=UNTIL)


BLACKBOARD_CHECKS = tuple(_blackboard_check(k) for k in ("Int", "Double", "String", "Bool"))


def _subtree_resume(c: Ctx, i: int, status: str) -> Action:
    if status in COMPLETED:
        c.reset_children()
    return Return(status)


SUBTREE_PLUS = NodeType(
    "SubTreePlus", "decorator", "src/decorators/subtree_node.cpp (3.8)",
    ports=(Port("ID", "str", None),), open_ports=True, min_children=1, max_children=1,
    enter=lambda c: Tick(0), resume=_subtree_resume, can_skip=lambda p, kids: kids[0],
    description="BT.CPP 3's SubTree whose blackboard remaps {key} values, sets literal ones "
                "and __autoremap; passes its status through",
    pytrees=Without("BT.CPP 3 only: export under a 3.8 release"), synthesis=False,
    generate=Without("the root of another <BehaviorTree>: the generator writes one tree"),
    blackboard="3+", until=UNTIL,
    other_ports=(("_autoremap", "BT.CPP 4's attribute; 3.8's SubTreePlus reads "
                                "__autoremap"),))

V3_ONLY = BLACKBOARD_CHECKS + (SUBTREE_PLUS,)
