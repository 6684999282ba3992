"""LTL formulas as immutable, hashable values, and the rewrites every engine shares.

Atoms are names: an event (``GotoA_s``, ``unknown``) or a condition (a state atom). Which is
which is decided against a mission by :mod:`smtbt.spec`. Positions of atoms are kept for error
messages and take no part in equality. A *data atom* (issue 18) is a name that starts with
``{``: a BT.CPP script expression over the blackboard, ``{battery < 20}`` or
``{battery} < 20`` (:func:`is_data`, :func:`data_script`), a state proposition.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Iterator, Union

from .tree import Pos


@dataclass(frozen=True, slots=True)
class Const:
    value: bool


@dataclass(frozen=True, slots=True)
class Atom:
    name: str
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)


@dataclass(frozen=True, slots=True)
class Not:
    arg: "Formula"


@dataclass(frozen=True, slots=True)
class Next:
    arg: "Formula"


@dataclass(frozen=True, slots=True)
class Finally:
    arg: "Formula"


@dataclass(frozen=True, slots=True)
class Globally:
    arg: "Formula"


@dataclass(frozen=True, slots=True)
class Binary:
    """``op`` is one of ``& | -> <-> U R W``."""

    op: str
    left: "Formula"
    right: "Formula"

    def __post_init__(self) -> None:
        if self.op not in BINARY_OPS:
            raise ValueError(f"unknown binary operator {self.op!r}")


Formula = Union[Const, Atom, Not, Next, Finally, Globally, Binary]
UNARY = (Not, Next, Finally, Globally)
BINARY_OPS = ("&", "|", "->", "<->", "U", "R", "W")
RIGHT_ASSOC = ("U", "R", "W", "->")
TRUE = Const(True)
FALSE = Const(False)

# Binding strength for printing: larger binds tighter.
_PREC = {"<->": 1, "->": 2, "|": 3, "&": 4, "U": 5, "R": 5, "W": 5}
_UNARY_TEXT = {Not: "!", Next: "X ", Finally: "F ", Globally: "G "}


def And(a: Formula, b: Formula) -> Binary:
    return Binary("&", a, b)


def Or(a: Formula, b: Formula) -> Binary:
    return Binary("|", a, b)


def Implies(a: Formula, b: Formula) -> Binary:
    return Binary("->", a, b)


def Until(a: Formula, b: Formula) -> Binary:
    return Binary("U", a, b)


def Release(a: Formula, b: Formula) -> Binary:
    return Binary("R", a, b)


_PIECES = re.compile(r"""'[^']*'|"[^"]*"|\s+|[^\s'"]+|['"]""")


def is_data(name: str) -> bool:
    """Whether an atom's name is a data atom (a script expression in braces)."""
    return name.startswith("{")


def data_name(text: str) -> str:
    """The atom name of a data atom's source text: white space outside quotes made one blank,
    the ends stripped (so that printing and parsing again gives the same atom)."""
    return "".join(" " if p.isspace() else p for p in _PIECES.findall(text.strip()))


def data_script(text: str) -> str:
    """The script a data atom's text stands for: its braces (outside quotes) made parentheses,
    so ``{battery} < 20`` is ``(battery) < 20``; the same length, so an offset in the script is
    one in the text."""
    return "".join(p if p[:1] in "'\"" else p.replace("{", "(").replace("}", ")")
                   for p in _PIECES.findall(text))


def subformulas(f: Formula) -> Iterator[Formula]:
    """Every subformula occurrence, ``f`` first, left before right (iteratively)."""
    stack = [f]
    while stack:
        g = stack.pop()
        yield g
        if isinstance(g, UNARY):
            stack.append(g.arg)
        elif isinstance(g, Binary):
            stack.extend((g.right, g.left))


def atoms(f: Formula) -> Iterator[Atom]:
    return (g for g in subformulas(f) if isinstance(g, Atom))


def has_next(f: Formula) -> bool:
    """Whether ``X`` occurs: LTL without it is stutter-invariant (and Spin-checkable)."""
    return any(isinstance(g, Next) for g in subformulas(f))


def is_literal(f: Formula) -> bool:
    """A constant, an atom or a negated atom."""
    return isinstance(f, (Const, Atom)) or (isinstance(f, Not) and isinstance(f.arg, Atom))


def is_propositional(f: Formula) -> bool:
    """No temporal operator: the formula speaks of one position only."""
    return not any(isinstance(g, (Next, Finally, Globally))
                   or (isinstance(g, Binary) and g.op in ("U", "R", "W"))
                   for g in subformulas(f))


def depth(f: Formula) -> int:
    """Height of the formula's syntax tree (iteratively: it may be deep)."""
    best, stack = 0, [(f, 1)]
    while stack:
        g, d = stack.pop()
        best = max(best, d)
        if isinstance(g, UNARY):
            stack.append((g.arg, d + 1))
        elif isinstance(g, Binary):
            stack.extend(((g.left, d + 1), (g.right, d + 1)))
    return best


_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def _quoted(name: str) -> str:
    """An atom that is not an identifier (a BT.CPP name such as ``bt_demo::Pick_s``), quoted
    as grammars/ltl.lark reads it back."""
    return f"'{name}'" if '"' in name else f'"{name}"'


def to_text(f: Formula) -> str:
    """Fully parseable text with minimal parentheses; parse(to_text(f)) == f."""
    return _text(f, 0)


def _text(f: Formula, ctx: int) -> str:
    if isinstance(f, Const):
        return "true" if f.value else "false"
    if isinstance(f, Atom):
        return f.name if _PLAIN.match(f.name) or f.name.startswith("{") else _quoted(f.name)
    if isinstance(f, UNARY):
        return _UNARY_TEXT[type(f)] + _text(f.arg, 9)
    if isinstance(f, Binary):
        p = _PREC[f.op]
        right_assoc = f.op in RIGHT_ASSOC
        left = _text(f.left, p + 1 if right_assoc else p)
        right = _text(f.right, p if right_assoc else p + 1)
        s = f"{left} {f.op} {right}"
        return f"({s})" if p < ctx else s
    raise TypeError(f"not a formula: {f!r}")


def nnf(f: Formula, negate: bool = False) -> Formula:
    """Negation normal form over ``true false atom !atom & | X U R``.

    ``F a = true U a``, ``G a = false R a``, ``a W b = b R (a | b)``; implications and
    equivalences are expanded. Negations remain only on atoms.
    """
    if isinstance(f, Const):
        return Const(f.value != negate)
    if isinstance(f, Atom):
        return Not(f) if negate else f
    if isinstance(f, Not):
        return nnf(f.arg, not negate)
    if isinstance(f, Next):
        return Next(nnf(f.arg, negate))
    if isinstance(f, Finally):
        return nnf(Until(TRUE, f.arg), negate)
    if isinstance(f, Globally):
        return nnf(Release(FALSE, f.arg), negate)
    if isinstance(f, Binary):
        a, b = f.left, f.right
        if f.op == "&":
            return Binary("|" if negate else "&", nnf(a, negate), nnf(b, negate))
        if f.op == "|":
            return Binary("&" if negate else "|", nnf(a, negate), nnf(b, negate))
        if f.op == "->":
            return nnf(Or(Not(a), b), negate)
        if f.op == "<->":
            return nnf(Or(And(a, b), And(Not(a), Not(b))), negate)
        if f.op == "U":
            return Binary("R" if negate else "U", nnf(a, negate), nnf(b, negate))
        if f.op == "R":
            return Binary("U" if negate else "R", nnf(a, negate), nnf(b, negate))
        if f.op == "W":
            return nnf(Release(b, Or(a, b)), negate)
    raise TypeError(f"not a formula: {f!r}")
