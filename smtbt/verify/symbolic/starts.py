"""The initial states of a system with a blackboard as one Z3 predicate over the state vector
(issue 18, item 1), read from ``System.start`` rather than from the list ``System.initial``:
a free variable of 2^32 values (``int`` over BT.CPP's int32 range, no ``init``) costs 32 bits,
not 2^32 disjuncts, and a system whose start valuations are too many to list is still checked.

A start valuation is ``Start.base`` with each free variable at any value of its domain; an
initial state is a start path's location, with the values the path's node-variable updates and
script steps (:func:`.scripts.encode`, the same terms as a step's) leave on a start valuation
where the steps' guard holds. This is :meth:`smtbt.compiler.library.Compiler.build`'s listing,
written as a formula: a free variable's start value is a fresh constant ``start<k>@<tag>``,
except where the path leaves it unchanged, where it is the state's own variable. So a
predicate without fresh constants (:attr:`Predicate.closed`) is over the state alone, as
Spacer's initial rule needs (:mod:`.kliveness`); the bounded and inductive solvers take the
fresh constants as existential.
"""

from __future__ import annotations

from dataclasses import dataclass

import z3

from ...system import Start
from . import scripts, terms


@dataclass(frozen=True)
class Predicate:
    """The initial condition's constraints over one state copy, and whether it is closed (no
    fresh start constant)."""

    constraints: list[z3.BoolRef]
    closed: bool


def initial(start: Start, ctx: z3.Context, pc: z3.BitVecRef, ctrs: tuple[z3.BitVecRef, ...],
            pc_val, var_bits: tuple[int, ...], tag: str) -> Predicate:
    """The initial states of ``start`` over the program counter ``pc`` and the variables
    ``ctrs`` (``pc_val``: the encoding's location constants; ``tag``: the state copy's name,
    for the fresh constants)."""
    free = dict(start.free)
    options, closed = [], True
    for n, path in enumerate(start.paths):
        # the start values: a placeholder per free variable, the base constant otherwise
        holder = {i: z3.BitVec(f"?start{i}", var_bits[i], ctx) for i in free}
        begin = {i: holder[i] if i in free else z3.BitVecVal(v, var_bits[i], ctx)
                 for i, v in enumerate(start.base)}
        final = dict(begin)
        for var, op, k in path.updates:
            final[var] = z3.BitVecVal(k, var_bits[var], ctx) if op == "=" else \
                begin[var] + z3.BitVecVal(k, var_bits[var], ctx)
        guard = z3.BoolVal(True, ctx)
        if path.script is not None:
            effect = path.script
            guard, out = scripts.encode(effect, ctx, {i: begin[i] for i in effect.indices},
                                        dict(enumerate(var_bits)))
            for i, term in out.items():       # (an unchanged one simplifies to its start)
                if not z3.eq(z3.simplify(term), begin[i]):
                    final[i] = term
        # a free variable the path leaves as it was starts at the state's own value; any
        # other is a fresh constant, existential in the solvers that read this
        subst = []
        for i in free:
            own = z3.eq(final[i], holder[i])
            to = ctrs[i] if own else z3.BitVec(f"start{i}.{n}@{tag}", var_bits[i], ctx)
            closed = closed and own
            subst.append((holder[i], to))
        limits = [z3.ULE(holder[i], z3.BitVecVal(size - 1, var_bits[i], ctx))
                  for i, size in free.items() if size < 1 << var_bits[i]]
        body = terms.and_all(ctx, [pc == pc_val(path.location), guard, *limits]
                             + [x == final[i] for i, x in enumerate(ctrs)
                                if i not in holder or not z3.eq(final[i], holder[i])])
        options.append(z3.substitute(body, *subst) if subst else body)
    return Predicate([terms.or_any(ctx, options)], closed)
