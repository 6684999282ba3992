"""The script language's syntax tree: frozen, hashable values, each with its offset in the
script text (0-based), so that a later error can point into the attribute.

A literal's value has BehaviorTree.CPP's own type already: ``int`` is its ``int64_t``
(integer literals, ``true`` and ``false``), ``float`` its ``double``, ``str`` its string.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

Value = Union[int, float, str]


@dataclass(frozen=True)
class Literal:
    value: Value
    pos: int


@dataclass(frozen=True)
class Name:
    """A blackboard entry or a scripting enum (an enum of that name wins when reading)."""

    name: str
    pos: int


@dataclass(frozen=True)
class Unary:
    op: str            # "-", "~", "!"
    operand: "Expr"
    pos: int


@dataclass(frozen=True)
class Binary:
    op: str            # "+", "-", "*", "/", "..", "&", "|", "^", "&&", "||"
    left: "Expr"
    right: "Expr"
    pos: int           # the operator's offset


@dataclass(frozen=True)
class Compare:
    """A comparison chain ``a < b <= c``: true when every adjacent pair holds; it stops at
    the first pair that does not (later operands are not evaluated)."""

    ops: tuple[str, ...]          # "==", "!=", "<", ">", "<=", ">="
    operands: tuple["Expr", ...]  # one more than ops
    pos: int


@dataclass(frozen=True)
class Conditional:
    cond: "Expr"
    then: "Expr"
    else_: "Expr"
    pos: int           # the offset of '?'


@dataclass(frozen=True)
class Assign:
    """``target op value``; the target is any expression syntactically (BT.CPP checks that
    it is a name only when it runs, operators.hpp 512-516)."""

    op: str            # ":=", "=", "+=", "-=", "*=", "/="
    target: "Expr"
    value: "Expr"
    pos: int           # the operator's offset


Expr = Union[Literal, Name, Unary, Binary, Compare, Conditional, Assign]


@dataclass(frozen=True)
class Script:
    """The statements separated by ';' (at least one), and the text they came from."""

    statements: tuple[Expr, ...]
    text: str


def names(expr: "Expr | Script") -> frozenset[str]:
    """Every name that occurs in ``expr`` (read or assigned), as written (with any '@')."""
    if isinstance(expr, Script):
        return frozenset().union(*(names(s) for s in expr.statements))
    if isinstance(expr, Name):
        return frozenset((expr.name,))
    if isinstance(expr, Literal):
        return frozenset()
    if isinstance(expr, Unary):
        return names(expr.operand)
    if isinstance(expr, Binary):
        return names(expr.left) | names(expr.right)
    if isinstance(expr, Compare):
        return frozenset().union(*(names(o) for o in expr.operands))
    if isinstance(expr, Conditional):
        return names(expr.cond) | names(expr.then) | names(expr.else_)
    return names(expr.target) | names(expr.value)


def assigns(expr: "Expr | Script") -> bool:
    """Whether an assignment occurs anywhere in ``expr``."""
    if isinstance(expr, Script):
        return any(assigns(s) for s in expr.statements)
    if isinstance(expr, Assign):
        return True
    return any(assigns(getattr(expr, f)) for f in ("operand", "left", "right", "cond", "then",
                                                     "else_") if hasattr(expr, f)) or \
        any(assigns(o) for o in getattr(expr, "operands", ()))
