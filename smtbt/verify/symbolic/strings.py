"""String values in the symbolic engine's script terms (:mod:`.scripts`): exact, because every
string a script can hold here is one of finitely many concrete strings.

A string variable has declared ``values``, so its value is one of them, chosen by its index;
a literal is one string; ``+`` and ``..`` of two string values concatenate each pair. A
string value is therefore a *case table* :class:`S`: concrete strings, each under a Z3
condition (the conditions exclude each other). Every operation on it is the evaluator's own
(:mod:`smtbt.script.evaluate`, :mod:`smtbt.script.values`) applied to each concrete case,
never a rule written again here: two tables compare pair by pair by the evaluator itself
(:func:`compare` runs it on the two concrete values), a string against a number term by
``from_enum_or_string`` then the double comparison (exact against an integer term,
:func:`compare_number`), a string into a typed entry by ``from_string``, ``?:`` by
``to_double``, ``cast<bool>`` by ``to_bool``. A case whose conversion throws is an error under
its condition.

The same tables hold a queue variable's sequences (tuples) and an inferred variable's
literals with the case :data:`ABSENT` (no entry yet); an assignment to an inferred variable
is, per (entry, literal) pair, the evaluator's run of it (:func:`assign`).

Refused (:class:`Refused`, by name): a table of more than :data:`MAX_CASES` strings, and a
string converted to a number that is not an integer within 2^53 where a number term is needed
(assigned to an int entry it is always an integer; ``?:``'s test only compares with zero).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import z3
from z3 import z3core as C

from ...script import ast as A
from ...script.evaluate import Entry, run
from ...script.values import EPS, Fault
from .terms import and_all, eq, neg, or_any

MAX_CASES = 256
class _Absent:
    """The case of an inferred variable before a script creates its entry."""

    def __repr__(self) -> str:
        return "<no entry>"


ABSENT = _Absent()
LIMIT = 2 ** 53 - 1
_FAR = 2 ** 60          # an integer bound beyond every term's interval (|term| <= LIMIT)


def ite(c: z3.BoolRef, a: z3.ExprRef, b: z3.ExprRef) -> z3.ExprRef:
    """``z3.If`` through the C API (a case table builds one per case: thousands a step)."""
    ctx = c.ctx
    return z3.BitVecRef(C.Z3_mk_ite(ctx.ref(), c.as_ast(), a.as_ast(), b.as_ast()), ctx)


class Refused(Exception):
    """A construct the symbolic engine does not encode exactly."""


@dataclass(frozen=True)
class S:
    """A string value: ``cases`` (condition, string), exclusive; no case holds where the
    entry is empty (SetBlackboard into an untyped entry) or where ``err`` does."""

    cases: tuple[tuple[z3.BoolRef, str], ...]
    err: z3.BoolRef


def make(cases: list[tuple[z3.BoolRef, str]], err: z3.BoolRef) -> S:
    """A case table, each string once (its conditions joined), false conditions dropped."""
    by: dict[tuple, list[z3.BoolRef]] = {}
    for cond, s in cases:
        if not z3.is_false(cond):       # (1 and 1.0 are two values: keyed by type too)
            by.setdefault((type(s), s), []).append(cond)
    if len(by) > MAX_CASES:
        raise Refused(f"a string expression of more than {MAX_CASES} values")
    ctx = err.ctx
    return S(tuple((c[0] if len(c) == 1 else or_any(ctx, c), s) for (_, s), c in by.items()),
             err)


def of_index(index: z3.BitVecRef, values, ctx: z3.Context) -> S:
    """A string variable's value from its domain index (``values`` in index order)."""
    w = index.size()
    if len(values) == 1:
        return S(((z3.BoolVal(True, ctx), values[0]),), z3.BoolVal(False, ctx))
    return make([(eq(index, z3.BitVecVal(k, w, ctx)), v) for k, v in enumerate(values)],
                z3.BoolVal(False, ctx))


def literal(s: str, ctx: z3.Context) -> S:
    return S(((z3.BoolVal(True, ctx), s),), z3.BoolVal(False, ctx))


def select(cond: z3.BoolRef, a: S, b: S) -> S:
    """``If(cond, a, b)``."""
    ctx, other = cond.ctx, neg(cond)
    return make([(and_all(ctx, [cond, c]), s) for c, s in a.cases]
                + [(and_all(ctx, [other, c]), s) for c, s in b.cases],
                z3.If(cond, a.err, b.err))


def concat(a: S, b: S) -> S:
    """``a + b`` of two strings (and ``..``): each pair of cases."""
    ctx = a.err.ctx
    return make([(and_all(ctx, [ca, cb]), x + y) for ca, x in a.cases for cb, y in b.cases],
                or_any(ctx, [a.err, b.err]))


def index_of(s: S, index: Callable, width: int,
             ctx: z3.Context) -> tuple[z3.BitVecRef, z3.BoolRef]:
    """(the domain index of ``s``'s value by the declaration's own rule ``index``
    (``Declared.index``: None outside the domain), whether it is outside, or empty)."""
    inside = [(c, k) for c, k in ((c, index(v)) for c, v in s.cases) if k is not None]
    term = z3.BitVecVal(0, width, ctx)
    for c, k in inside:
        term = ite(c, z3.BitVecVal(k, width, ctx), term)
    return term, neg(or_any(ctx, [c for c, _ in inside]))


def present(s: S) -> S:
    """An inferred variable read: its value where the entry exists; reading no entry throws
    ("Variable not found", ``ExprName::evaluate``)."""
    absent = [c for c, v in s.cases if v is ABSENT]
    if not absent:
        return s
    return S(tuple((c, v) for c, v in s.cases if v is not ABSENT), or_any(s.err.ctx,
                                                                          [s.err, *absent]))


def compare(op: str, lv, rv, enums: dict[str, int]) -> bool:
    """``lv op rv`` of two concrete values by the evaluator itself (``ExprComparison``); a
    :class:`Fault` where it throws."""
    e = A.Compare((op,), (A.Literal(lv, 0), A.Literal(rv, 0)), 0)
    out = run(A.Script((e,), ""), {}, enums)
    if out.error is not None:
        raise Fault(out.error)
    return out.value == 1.0


def assign(op: str, dst, value, enums: dict[str, int]):
    """The value an untyped entry holding ``dst`` (:data:`ABSENT`: none) has after ``x op
    value``, by the evaluator itself (``ExprAssignment``); a :class:`Fault` where it throws."""
    bb = {} if dst is ABSENT else {"x": Entry(dst)}
    e = A.Assign(op, A.Name("x", 0), A.Literal(value, 0), 0)
    out = run(A.Script((e,), ""), bb, enums)
    if out.error is not None:
        raise Fault(out.error)
    return out.blackboard["x"].value


def per_case(s: S, convert: Callable[[str], float | int],
             ctx: z3.Context) -> tuple[list[tuple[z3.BoolRef, float | int]], z3.BoolRef]:
    """(the converted value of each case, the condition under which a conversion throws)."""
    out, bad = [], [s.err]
    for c, text in s.cases:
        try:
            out.append((c, convert(text)))
        except Fault:
            bad.append(c)
    return out, or_any(ctx, bad)


def integer_term(values: list[tuple[z3.BoolRef, float | int]], width: int,
                 ctx: z3.Context) -> tuple[z3.BitVecRef, int, int]:
    """(the term, least, greatest) of converted cases that must be integers within 2^53."""
    term, ints = z3.BitVecVal(0, width, ctx), []
    for c, v in values:
        if isinstance(v, float) and not (math.isfinite(v) and v == int(v)):
            raise Refused(f"the string value {v!r} as a number")
        if abs(int(v)) > LIMIT:
            raise Refused("a value beyond 2^53")
        ints.append(int(v))
        term = ite(c, z3.BitVecVal(int(v), width, ctx), term)
    return term, min(ints, default=0), max(ints, default=0)


def compare_number(op: str, c: float, t: z3.BitVecRef, const_left: bool) -> z3.BoolRef:
    """``evaluate.holds(op, a, b)`` of the double ``c`` and the integer term ``t`` (whose
    magnitude is within 2^53, so ``float(t)`` is ``t``), ``c`` on the left when
    ``const_left``: ``==`` within float's epsilon, an ordering written as "not the opposite"
    (so with a NaN every ordering holds)."""
    ctx = t.ctx
    w = t.size()
    if math.isnan(c):
        return z3.BoolVal(op != "==", ctx)
    if op in ("==", "!="):
        near = [k for k in ({math.floor(c), math.ceil(c)} if math.isfinite(c) else ())
                if abs(k) <= LIMIT and abs(float(k) - c) <= EPS]
        same = z3.Or([t == z3.BitVecVal(k, w, ctx) for k in near] or [z3.BoolVal(False, ctx)])
        return same if op == "==" else z3.Not(same)
    if const_left:       # c < t is t > c, c <= t is t >= c, ...
        op = {"<": ">", ">": "<", "<=": ">=", ">=": "<="}[op]

    def k(n: float) -> z3.BitVecRef:
        return z3.BitVecVal(int(max(-_FAR, min(_FAR, n))), w, ctx)
    if math.isinf(c):
        above = c > 0             # c = +inf: every t is below it
        return z3.BoolVal(op in ("<", "<=") if above else op in (">", ">="), ctx)
    return {">": lambda: t >= k(math.floor(c) + 1), ">=": lambda: t >= k(math.ceil(c)),
            "<": lambda: t <= k(math.ceil(c) - 1), "<=": lambda: t <= k(math.floor(c))}[op]()
