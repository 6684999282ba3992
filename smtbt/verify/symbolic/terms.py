"""Z3 terms built through the C API, for the few operators the transition relation uses.

The step of a nav2 tree names 2,000-4,000 transitions with about ten variable tests and ten
updates each; through ``z3``'s Python operators (sort checks and coercions on every call) one
step cost 1.7 s, paid five times per check (the BMC's templates, SCC induction's, the
invariants'). The same terms through the C calls, each distinct atom made once (:class:`Atoms`),
cost a tenth of that. Z3 hash-conses terms, so the result is the very same term either way.
"""

from __future__ import annotations

from typing import Callable

import z3
from z3 import z3core as C


def const_bool(ctx: z3.Context, name: str) -> z3.BoolRef:
    """``z3.Bool(name, ctx)`` without the per-call sort object."""
    r = ctx.ref()
    return z3.BoolRef(C.Z3_mk_const(r, C.Z3_mk_string_symbol(r, name),
                                    C.Z3_mk_bool_sort(r)), ctx)


def eq(a: z3.ExprRef, b: z3.ExprRef) -> z3.BoolRef:
    ctx = a.ctx
    return z3.BoolRef(C.Z3_mk_eq(ctx.ref(), a.as_ast(), b.as_ast()), ctx)


def neg(a: z3.BoolRef) -> z3.BoolRef:
    ctx = a.ctx
    return z3.BoolRef(C.Z3_mk_not(ctx.ref(), a.as_ast()), ctx)


def ite(c: z3.BoolRef, a: z3.ExprRef, b: z3.ExprRef) -> z3.ExprRef:
    ctx = c.ctx
    return z3.BoolRef(C.Z3_mk_ite(ctx.ref(), c.as_ast(), a.as_ast(), b.as_ast()), ctx) \
        if z3.is_bool(a) else z3.If(c, a, b)


def bvadd(a: z3.BitVecRef, b: z3.BitVecRef) -> z3.BitVecRef:
    ctx = a.ctx
    return z3.BitVecRef(C.Z3_mk_bvadd(ctx.ref(), a.as_ast(), b.as_ast()), ctx)


_BV_COMPARE: dict[str, Callable] = {"<": C.Z3_mk_bvult, "<=": C.Z3_mk_bvule,
                                    ">": C.Z3_mk_bvugt, ">=": C.Z3_mk_bvuge}


def compare(a: z3.BitVecRef, op: str, b: z3.BitVecRef) -> z3.BoolRef:
    """A test over unsigned bit-vectors (``==``, ``!=``, ``<``, ``<=``, ``>``, ``>=``)."""
    if op == "==":
        return eq(a, b)
    if op == "!=":
        return neg(eq(a, b))
    ctx = a.ctx
    return z3.BoolRef(_BV_COMPARE[op](ctx.ref(), a.as_ast(), b.as_ast()), ctx)


class Atoms:
    """Each distinct atom of one step made once: keyed by what it says, built on first use."""

    __slots__ = ("_made", )

    def __init__(self) -> None:
        self._made: dict[tuple, z3.BoolRef] = {}

    def get(self, key: tuple, make: Callable[[], z3.BoolRef]) -> z3.BoolRef:
        got = self._made.get(key)
        if got is None:
            got = self._made[key] = make()
        return got
