"""Bounded search for a lasso satisfying an LTL formula: the linear encoding of Latvala,
Biere, Heljanko and Junttila ("Simple Bounded LTL Model Checking", FMCAD 2004; "Linear
Encodings of Bounded LTL Model Checking", LMCS 2(5), 2006), made incremental in the bound with
one activation literal per bound.

Positions are the states ``s_1 .. s_k`` of an :class:`~.unroll.Unrolling` (``s_0`` is the
initial state, not a position). A *k-lasso* is closed by the state ``s_{k+1}`` (the successor
of position ``k``) being equal to a loop target ``s_l``, ``1 <= l <= k``. As in the paper:

* loop selectors ``l_i`` and ``InLoop_i``: ``l_i -> s_i = E`` with one shared copy ``E`` of the
  state, at most one selector (``InLoop_{i-1} -> !l_i``), and, under bound ``k``'s activation
  literal, ``s_{k+1} = E`` and ``InLoop_k`` (a loop exists);
* the value of every subformula ``<<psi>>_i`` at each position; the virtual position ``k+1``
  takes the value at the loop target through a shared ``<<psi>>_L`` (``l_i -> (<<psi>>_L ->
  <<psi>>_i)``), and under the activation literal ``<<psi>>_{k+1} -> <<psi>>_L``;
* the eventuality auxiliaries ``<<F b>>_i`` (``b`` seen inside the loop up to ``i``) so that an
  ``a U b`` that is still pending at ``k+1`` must be fulfilled somewhere on the loop.

The formula is in negation normal form and every subformula occurs positively, so only the
"implies" half of each definition is needed (the polarity reduction of the LMCS paper, section
5): a model gives a real lasso satisfying the formula, and every such lasso gives a model.
Everything that does not depend on ``k`` is added permanently, so bound ``k + 1`` reuses all the
clauses (and learnt clauses) of bound ``k``; the first satisfiable bound is the length of a
shortest lasso (prefix plus loop) satisfying the formula.
"""

from __future__ import annotations

import z3

from .. import logic as L
from .encode import Encoding
from .result import Lasso
from .unroll import Unrolling


def _is_literal(f: L.Formula) -> bool:
    return isinstance(f, (L.Const, L.Atom)) or (isinstance(f, L.Not) and isinstance(f.arg, L.Atom))


def _subformulas(f: L.Formula) -> list[L.Formula]:
    """Non-literal subformulas, every formula before its arguments (no duplicates)."""
    seen: dict[L.Formula, None] = {}
    order: list[L.Formula] = []

    def visit(g: L.Formula) -> None:
        if _is_literal(g) or g in seen:
            return
        seen[g] = None
        order.append(g)
        if isinstance(g, L.Next):
            visit(g.arg)
        elif isinstance(g, L.Binary) and g.op in ("&", "|", "U", "R"):
            visit(g.left)
            visit(g.right)
        else:
            raise TypeError(f"not in negation normal form: {g!r}")

    visit(f)
    # Parents first: a breadth-like order where each formula precedes its arguments.
    depth: dict[L.Formula, int] = {}
    for g in order:
        depth.setdefault(g, 0)
        kids = [g.arg] if isinstance(g, L.Next) else [g.left, g.right]
        for h in kids:
            if not _is_literal(h):
                depth[h] = max(depth.get(h, 0), depth[g] + 1)
    return sorted(order, key=lambda g: depth[g])


class LassoBMC:
    """Incremental search for a lasso of the system that satisfies ``formula`` (in NNF)."""

    def __init__(self, enc: Encoding, formula: L.Formula, avoid: frozenset[str],
                 solver: z3.Solver) -> None:
        self.enc = enc
        self.solver = solver
        self.formula = formula
        self.avoid = avoid
        self.path = Unrolling(enc, solver, "s")
        self.end = enc.state("E")
        self.subs = _subformulas(formula)
        self.nextrefs = [g for g in self.subs if isinstance(g, L.Binary) and g.op in ("U", "R")]
        self.nextrefs += [g.arg for g in self.subs
                          if isinstance(g, L.Next) and not _is_literal(g.arg)
                          and g.arg not in self.nextrefs]
        self.untils = [g for g in self.subs if isinstance(g, L.Binary) and g.op == "U"]
        ctx = enc.ctx
        self.val: dict[tuple[L.Formula, int], z3.BoolRef] = {}
        self.loopval = {g: z3.Bool(f"L[{i}]", ctx) for i, g in enumerate(self.nextrefs)}
        self.sel: list[z3.BoolRef] = [z3.BoolVal(False, ctx)]        # index 0: never a target
        self.inloop: list[z3.BoolRef] = [z3.BoolVal(False, ctx)]
        self.ff: dict[tuple[L.Formula, int], z3.BoolRef] = {
            (u, 0): z3.BoolVal(False, ctx) for u in self.untils}
        self.ids = {g: i for i, g in enumerate(self.subs)}
        self.k = 0
        self.path.extend_to(1)
        solver.add(self.value(formula, 1))

    def value(self, g: L.Formula, i: int) -> z3.BoolRef:
        """``<<g>>_i``: a literal is read off ``s_i``, anything else is a variable."""
        enc = self.enc
        if isinstance(g, L.Const):
            return z3.BoolVal(g.value, enc.ctx)
        if isinstance(g, L.Atom):
            return enc.atom(g.name, self.path.states[i])
        if isinstance(g, L.Not) and isinstance(g.arg, L.Atom):
            return z3.Not(enc.atom(g.arg.name, self.path.states[i]))
        v = self.val.get((g, i))
        if v is None:
            v = self.val[(g, i)] = z3.Bool(f"f{self.ids[g]}@{i}", enc.ctx)
        return v

    def _define(self, g: L.Formula, i: int) -> z3.BoolRef:
        v = self.value
        if isinstance(g, L.Next):
            return v(g.arg, i + 1)
        assert isinstance(g, L.Binary)
        if g.op == "&":
            return z3.And(v(g.left, i), v(g.right, i))
        if g.op == "|":
            return z3.Or(v(g.left, i), v(g.right, i))
        if g.op == "U":
            return z3.Or(v(g.right, i), z3.And(v(g.left, i), v(g, i + 1)))
        if g.op == "R":
            return z3.And(v(g.right, i), z3.Or(v(g.left, i), v(g, i + 1)))
        raise TypeError(f"not in negation normal form: {g!r}")

    def grow(self) -> z3.BoolRef:
        """Add position ``k + 1`` and return the activation literal of bound ``k + 1``."""
        self.k += 1
        k, enc, add, ctx = self.k, self.enc, self.solver.add, self.enc.ctx
        self.path.extend_to(k + 1)
        s = self.path.states[k]
        add(*enc.avoid(s, self.avoid))
        sel = z3.Bool(f"l@{k}", ctx)
        inloop = z3.Bool(f"inloop@{k}", ctx)
        self.sel.append(sel)
        self.inloop.append(inloop)
        add(z3.Implies(sel, enc.equal(s, self.end)))
        add(inloop == z3.Or(self.inloop[k - 1], sel), z3.Implies(self.inloop[k - 1], z3.Not(sel)))
        for g in self.nextrefs:
            add(z3.Implies(z3.And(sel, self.loopval[g]), self.value(g, k)))
        for u in self.untils:
            f = self.ff[(u, k)] = z3.Bool(f"ff{self.ids[u]}@{k}", ctx)
            add(z3.Implies(f, z3.Or(self.ff[(u, k - 1)], z3.And(inloop, self.value(u.right, k)))))
        for g in self.subs:                       # parents first: children get defined too
            var = self.val.get((g, k))
            if var is not None:
                add(z3.Implies(var, self._define(g, k)))
        act = z3.Bool(f"bound@{k}", ctx)
        last = self.path.states[k + 1]
        guarded = [enc.equal(last, self.end), inloop]
        for g in self.nextrefs:
            if (g, k + 1) in self.val:
                guarded.append(z3.Implies(self.val[(g, k + 1)], self.loopval[g]))
        for u in self.untils:
            if (u, k + 1) in self.val:
                guarded.append(z3.Implies(self.val[(u, k + 1)], self.ff[(u, k)]))
        add(z3.Implies(act, z3.And(*guarded)))
        return act

    def lasso(self, model: z3.ModelRef) -> Lasso:
        """The k-lasso of a model of bound ``k``."""
        k = self.k
        steps = [self.path.read(model, i) for i in range(1, k + 1)]
        targets = [i for i in range(1, k + 1)
                   if z3.is_true(model.eval(self.sel[i], model_completion=True))]
        if len(targets) != 1:
            raise AssertionError(f"the model selects {len(targets)} loop targets")
        l = targets[0]
        return Lasso(tuple(steps[:l - 1]), tuple(steps[l - 1:]))
