"""Which outcomes a script node can have at all, found statically over kinds and intervals
(an abstract interpretation of :mod:`.evaluate`), so that the compiler forks a path only on
the outcomes that may happen: ``b := x > 1`` cannot throw and cannot leave a bool's domain,
``ScriptCondition code="x < 3"`` cannot throw. Conservative: where it is not sure, every
outcome stays possible (a branch no state takes costs a transition, never a wrong answer).

An abstract value is its kind (``int``, ``double``, ``string``, or None: unknown), an
interval for numbers (None: unknown), whether it is surely integral, the strings it may be,
and whether computing it may throw.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from . import ast as A
from .domains import Declared
from .effects import CONDITION, DOMAIN, ERROR, FALSE, OK, SET, TRUE
from .values import Fault, from_string

LIMIT = 2.0 ** 53


@dataclass(frozen=True)
class _V:
    kind: Optional[str]
    lo: Optional[float] = None
    hi: Optional[float] = None
    integral: bool = False
    strings: Optional[frozenset] = None
    throws: bool = False


_ANY = _V(None, throws=True)


def _num(lo, hi, integral, throws) -> _V:
    if lo is None or hi is None or lo < -LIMIT or hi > LIMIT:
        return _V("double", None, None, False, None, True)
    return _V("double", lo, hi, integral, None, throws)


def _castable(v: _V) -> bool:
    """``cast<bool>`` surely succeeds."""
    if v.kind == "int":
        return v.lo is not None and v.lo >= 0 and v.hi <= 1
    if v.kind == "double":
        return v.lo is not None and v.lo >= 0
    return False


class _Env:
    def __init__(self, decl: dict[str, Declared], enums: dict[str, int]) -> None:
        self.decl, self.enums = decl, enums
        self.vals: dict[str, _V] = {n: self.start(d) for n, d in decl.items()}
        self.initial = dict(self.vals)       # a variable no step wrote keeps its domain

    @staticmethod
    def start(d: Declared) -> _V:
        if d.type == "string":
            return _V("string", strings=frozenset(d.values))
        if d.type == "double":       # its values, not its indices
            return _V("double", min(d.values), max(d.values),
                      all(float(x).is_integer() for x in d.values))
        lo = int(d.values[0]) if d.type == "int" else 0
        return _V("int", lo, lo + d.size - 1, True)

    def value(self, e: A.Expr) -> _V:
        if isinstance(e, A.Literal):
            v = e.value
            if isinstance(v, str):
                return _V("string", strings=frozenset((v,)))
            if abs(v) > LIMIT:
                return _ANY
            return _V("int" if isinstance(v, int) else "double", v, v,
                      float(v).is_integer())
        if isinstance(e, A.Name):
            if e.name in self.enums:
                n = self.enums[e.name]
                return _V("double", n, n, True)
            return self.vals.get(e.name.lstrip("@"), _ANY)
        if isinstance(e, A.Unary):
            v = self.value(e.operand)
            if v.kind not in ("int", "double"):
                return _ANY
            if e.op == "-":
                return _num(None if v.hi is None else -v.hi, None if v.lo is None else -v.lo,
                            v.integral, v.throws)
            if e.op == "!":
                return _V("double", 0, 1, True, None, v.throws)
            return _ANY
        if isinstance(e, A.Binary):
            a, b = self.value(e.left), self.value(e.right)
            throws = a.throws or b.throws
            numbers = a.kind in ("int", "double") and b.kind in ("int", "double")
            if e.op in ("+", "-", "*") and numbers:
                if None in (a.lo, b.lo):
                    return _num(None, None, False, True)
                if e.op == "+":
                    lo, hi = a.lo + b.lo, a.hi + b.hi
                elif e.op == "-":
                    lo, hi = a.lo - b.hi, a.hi - b.lo
                else:
                    c = [a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi]
                    lo, hi = min(c), max(c)
                return _num(lo, hi, a.integral and b.integral, throws)
            if e.op in ("&&", "||") and numbers:
                return _V("double", 0, 1, True, None,
                          throws or not (_castable(a) and _castable(b)))
            if e.op == "+" and a.kind == b.kind == "string" and a.strings and b.strings \
                    and len(a.strings) * len(b.strings) <= 64:
                return _V("string", strings=frozenset(x + y for x in a.strings
                                                      for y in b.strings), throws=throws)
            return _ANY
        if isinstance(e, A.Compare):
            vals = [self.value(o) for o in e.operands]
            kinds = {v.kind for v in vals}
            mixed = None in kinds or ("string" in kinds and len(kinds) > 1)
            return _V("double", 0, 1, True, None, mixed or any(v.throws for v in vals))
        if isinstance(e, A.Conditional):
            c, t, f = self.value(e.cond), self.value(e.then), self.value(e.else_)
            throws = c.throws or c.kind not in ("int", "double") or t.throws or f.throws
            if t.kind != f.kind or t.kind is None:
                return _ANY
            if t.kind == "string":
                s = None if t.strings is None or f.strings is None else t.strings | f.strings
                return _V("string", strings=s, throws=throws)
            if None in (t.lo, f.lo):
                return _num(None, None, False, True)
            return _V(t.kind, min(t.lo, f.lo), max(t.hi, f.hi), t.integral and f.integral,
                      None, throws)
        return self.assign(e)

    def assign(self, e: A.Assign) -> _V:
        if not isinstance(e.target, A.Name) or e.target.name.lstrip("@") not in self.decl:
            return _ANY
        name = e.target.name.lstrip("@")
        d, v = self.decl[name], self.value(e.value)
        if e.op in ("+=", "-=", "*="):
            v = self.value(A.Binary(e.op[0], A.Name(name, 0), e.value, 0)) \
                if v.kind in ("int", "double") else _ANY
        elif e.op == "/=":
            v = _ANY
        if d.type == "string":
            new = v if v.kind == "string" else _ANY
        elif d.type == "double":     # copyInto keeps the entry a double; a string: stod
            new = _V("double", v.lo, v.hi, v.integral, None, v.throws) \
                if v.kind in ("int", "double") else _V("double", None, None, False, None, True)
        elif v.kind in ("int", "double") and v.integral and v.lo is not None:
            new = _V("int", v.lo, v.hi, True, None, v.throws)
        else:
            new = _V("int", None, None, False, None, True)   # a string, a fraction: may throw
        self.vals[name] = new
        return new


def _has_assign(e) -> bool:
    if isinstance(e, A.Assign):
        return True
    kids = [getattr(e, f) for f in ("operand", "left", "right", "cond", "then", "else_")
            if hasattr(e, f)] + list(getattr(e, "operands", ()))
    return any(_has_assign(k) for k in kids)


def _nested(st: A.Expr) -> bool:
    """An assignment inside an expression (its value would be computed twice here)."""
    if isinstance(st, A.Assign):
        return _has_assign(st.target) or _has_assign(st.value)
    return _has_assign(st)


def _inside(d: Declared, v: _V) -> bool:
    if d.type == "string":
        return v.strings is not None and v.strings <= set(d.values)
    if d.type == "double":           # surely inside: one value, and a declared one
        return v.lo is not None and v.lo == v.hi and float(v.lo) in d.values
    lo = int(d.values[0]) if d.type == "int" else 0
    return v.lo is not None and lo <= v.lo and v.hi <= lo + d.size - 1


def possible(kind: str, payload, decl: dict[str, Declared], enums: dict[str, int],
             outcomes: tuple[str, ...]) -> tuple[str, ...]:
    """The subset of ``outcomes`` a step may have, from any start state in the domains."""
    if kind == SET:
        value, key = payload
        d = decl[key]
        if value.startswith("{"):
            return outcomes
        if d.cpp_type is None:
            return tuple(o for o in outcomes if o == DOMAIN)     # the entry is emptied
        try:
            new = from_string(d.cpp_type, value)
        except Fault:
            return tuple(o for o in outcomes if o == ERROR)
        ok = d.index(new) is not None
        return tuple(o for o in outcomes if o == (OK if ok else DOMAIN))
    if any(_nested(st) for st in payload.statements):
        return outcomes
    if any(decl[k].unset for k in (n.lstrip("@") for n in A.names(payload)) if k in decl):
        return outcomes       # an inferred variable may be unset: a read may throw

    env = _Env(decl, enums)
    last = None
    throws = False
    for st in payload.statements:
        last = env.value(st)
        throws = throws or last.throws
    if kind == CONDITION and not _castable(last):
        throws = True
    leaves = any(env.vals[n] is not env.initial[n] and not _inside(d, env.vals[n])
                 for n, d in decl.items())
    keep = {ERROR: throws, DOMAIN: leaves, OK: True, TRUE: True, FALSE: True}
    return tuple(o for o in outcomes if keep[o])
