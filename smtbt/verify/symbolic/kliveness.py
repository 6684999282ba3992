"""k-liveness on the product of the system with the Büchi automaton of the negated spec.

k-liveness (Claessen and Sörensson, "A Liveness Checking Algorithm that Counts", FMCAD 2012) on
the product of the system with the generalized Büchi automaton of the negated spec
(:func:`smtbt.ltl.buchi.translate`, GPVW). A counter of completed acceptance rounds (every
acceptance set visited since the last round) is added to the state; if ``count < K`` is an
invariant for some ``K``, no run is accepted, so the spec holds. Each invariant is discharged
by Z3's Spacer (Komuravelli, Gurfinkel and Chaki, "SMT-Based Model Checking for Recursive
Programs", CAV 2014) on constrained Horn clauses. On a finite system it is complete: without an
accepting lasso a run completes at most as many rounds as there are product states (the engine
caps ``K`` for time, so in practice it is a sound but incomplete attempt).

When every tick ends (:func:`ticks_are_finite`: always, for the compiled BTs), the counter
counts *ticks* in which a round completed, not rounds: a run has infinitely many rounds iff it
has infinitely many such ticks, and the ``K`` needed no longer grows with the events of a
tick. Under a fairness assumption on K volatile sensors (the ``sensors-K`` family of
``tests/reference/test_kliveness.py``) K = 2 then proves every member, where counting rounds needs K + 1
or more, and Spacer's time grows with it. Honours ``avoid``; returns a :class:`~.proof.Proof`.
"""

from __future__ import annotations

import time

import z3

from ... import logic as L
from ...ltl.buchi import Buchi, translate
from ...system import System
from .encode import Encoding, StepVars
from .proof import Proof, deadline_check


def _qvar(enc: Encoding, name: str, bits: int) -> z3.ExprRef:
    return z3.BitVec(name, bits, enc.ctx)


def _product(enc: Encoding, aut: Buchi, avoid: frozenset[str], per_tick: bool):
    """Horn clauses of the system x automaton x round counter (see the module docstring);
    ``per_tick``: the counter counts ticks in which some round completed."""
    ctx = enc.ctx
    qbits = max(1, aut.size.bit_length())
    m = len(aut.acceptance)

    def vec(tag: str):
        s = enc.state(tag)
        q = _qvar(enc, f"q@{tag}", qbits)
        seen = tuple(z3.Bool(f"seen{j}@{tag}", ctx) for j in range(m))
        pend = z3.Bool(f"pend@{tag}", ctx)
        cnt = z3.Int(f"cnt@{tag}", ctx)
        return s, q, seen, pend, cnt, s.all() + [q, *seen, pend, cnt]

    a, qa, seen_a, pend_a, cnt_a, xa = vec("a")
    b, qb, seen_b, pend_b, cnt_b, xb = vec("b")
    v = enc.step_vars("x")
    v = StepVars(v.choice, v.inputs)     # no indicators: Spacer is faster without them
    sorts = [e.sort() for e in xa] + [z3.BoolSort(ctx)]
    inv = z3.Function("Inv", *sorts)
    qv = lambda n: z3.BitVecVal(n, qbits, ctx)  # noqa: E731
    init_q = qv(aut.size)
    init = z3.And(*enc.init(a), qa == init_q, *[z3.Not(x) for x in seen_a], z3.Not(pend_a),
                  cnt_a == 0)
    pred: list[list[int]] = [[] for _ in range(aut.size)]
    for q, succ in enumerate(aut.succ):
        for r in succ:
            pred[r].append(q)
    moves = []
    for r in range(aut.size):
        froms = [qa == qv(q) for q in pred[r]] + ([qa == init_q] if r in aut.initial else [])
        if not froms:
            continue
        label = [enc.atom(x, b) for x in sorted(aut.pos[r])]
        label += [z3.Not(enc.atom(x, b)) for x in sorted(aut.neg[r])]
        moves.append(z3.And(qb == qv(r), z3.Or(*froms), *label))
    trans = [*enc.step(a, b, v, None), z3.Or(*moves) if moves else z3.BoolVal(False, ctx),
             *enc.avoid(b, avoid)]
    hit = [z3.Or(*[qb == qv(q) for q in sorted(acc)]) if acc else z3.BoolVal(False, ctx)
           for acc in aut.acceptance]
    full = z3.And(*[z3.Or(s, h) for s, h in zip(seen_a, hit)]) if m else z3.BoolVal(True, ctx)
    trans += [sb == z3.And(z3.Not(full), z3.Or(sa, h)) for sa, sb, h in zip(seen_a, seen_b, hit)]
    if per_tick:
        # one count per tick in which a round completed: ``pend`` says one did in this tick
        ends = z3.Or(*[b.pc == enc.pc_val(pc) for pc in enc.starts])
        done = z3.Or(pend_a, full)
        trans += [pend_b == z3.And(done, z3.Not(ends)),
                  cnt_b == z3.If(z3.And(done, ends), cnt_a + 1, cnt_a)]
    else:
        trans.append(cnt_b == z3.If(full, cnt_a + 1, cnt_a))
    extra = [*b.all(), qb, *seen_b, pend_b, cnt_b, *v.all()]
    return inv, xa, xb, init, z3.And(*trans), cnt_a, extra


def ticks_are_finite(system: System) -> bool:
    """Every tick ends: the transitions that do not end a tick (their target is not a tick
    start) form no cycle, so an infinite run has infinitely many ticks."""
    import networkx as nx                # only here: the package starts without it
    inner = nx.DiGraph((t.source, t.target) for t in system.transitions
                       if not system.locations[t.target].tick_start)
    return nx.is_directed_acyclic_graph(inner)


def k_liveness(enc: Encoding, formula: L.Formula, avoid: frozenset[str], max_k: int = 8,
               timeout: float | None = None, deadline: float | None = None) -> Proof:
    """Prove that no run (avoiding ``avoid``) satisfies ``!formula``: k-liveness + Spacer."""
    aut = translate(L.Not(formula), frozenset(enc.events),
                    deadline_check(deadline, "translating the spec into an automaton"))
    if not aut.initial:
        return Proof(True, "kliveness", 0)
    inv, xa, xb, init, trans, cnt, extra = _product(enc, aut, avoid, ticks_are_finite(enc.system))
    fp = z3.Fixedpoint(ctx=enc.ctx)
    fp.set(engine="spacer")
    fp.set("xform.inline_linear", False)
    fp.set("xform.inline_eager", False)
    if timeout:
        fp.set(timeout=max(1, int(timeout * 1000)))
    fp.register_relation(inv)
    fp.declare_var(*xa, *extra)
    fp.rule(inv(*xa), init)
    fp.rule(inv(*xb), [inv(*xa), trans])
    for k in range(1, max_k + 1):
        if deadline is not None and time.perf_counter() > deadline:
            return Proof(None, "kliveness", k, "time limit reached")
        try:
            r = fp.query(z3.And(inv(*xa), cnt >= k))
        except z3.Z3Exception as e:   # Spacer reports its time-out as an exception
            return Proof(None, "kliveness", k, f"spacer: {e}")
        if r == z3.unsat:
            return Proof(True, "kliveness", k)
        if r == z3.unknown:
            return Proof(None, "kliveness", k, f"spacer: {fp.reason_unknown()}")
    return Proof(None, "kliveness", max_k, f"no invariant count < K for K <= {max_k}")
