"""Z3 terms built through the C API, for the few operators the transition relation uses.

The step of a nav2 tree names 2,000-4,000 transitions with about ten variable tests and ten
updates each; through ``z3``'s Python operators (sort checks and coercions on every call) one
step cost 1.7 s, paid five times per check (the BMC's templates, SCC induction's, the
invariants'). The same terms through the C calls cost a fraction of that (and
:mod:`.relation` names each distinct atom once). Z3 hash-conses terms, so a term is the same
whichever way it was made.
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


def and_all(ctx: z3.Context, args: list[z3.BoolRef]) -> z3.BoolRef:
    """``z3.And`` without the Python-side coercion of every argument (all are Booleans)."""
    if not args:
        return z3.BoolVal(True, ctx)
    arr = (z3.Ast * len(args))(*[a.as_ast() for a in args])
    return z3.BoolRef(z3.Z3_mk_and(ctx.ref(), len(args), arr), ctx)


def or_any(ctx: z3.Context, args: list[z3.BoolRef]) -> z3.BoolRef:
    """``z3.Or`` without the Python-side coercion of every argument (all are Booleans)."""
    if not args:
        return z3.BoolVal(False, ctx)
    arr = (z3.Ast * len(args))(*[a.as_ast() for a in args])
    return z3.BoolRef(z3.Z3_mk_or(ctx.ref(), len(args), arr), ctx)


def at_most_one(ctx: z3.Context, xs: list[z3.BoolRef]) -> z3.BoolRef:
    """At most one choice holds (transitions may share a source and an event)."""
    if len(xs) <= 1:
        return z3.BoolVal(True, ctx)
    return z3.PbLe([(x, 1) for x in xs], 1)



def check(solver: z3.Solver, assumptions: list[z3.BoolRef]) -> z3.CheckSatResult:
    """``solver.check(*assumptions)`` without the Python cast of every assumption (Houdini
    assumes 15,000 candidates a query on a nav2 tree: 30 us each through ``check``)."""
    ctx = solver.ctx
    arr = (z3.Ast * len(assumptions))(*[a.as_ast() for a in assumptions])
    r = C.Z3_solver_check_assumptions(ctx.ref(), solver.solver, len(assumptions), arr)
    return z3.CheckSatResult(r)
