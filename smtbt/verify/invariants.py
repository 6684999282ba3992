"""Inductive invariants of a system, mined and then proved: the strengthening of the provers.

The induction-based proofs of :mod:`.prove` reason from *arbitrary* states, and unreachable
states (say, a robot holding a cube it never picked up) can loop where no reachable state
does. Conjoining an inductive invariant removes many of them. The candidates are the clauses
of one or two literals over the state (a condition, ``pc = v``, ``n_a = v``, the last event)
that hold in every state of a few seeded random runs (simulation only proposes; nothing
unproved is used); the Houdini algorithm (Flanagan and Leino, FME 2001) then drops every
candidate that fails the initiation or the consecution check, until the rest is inductive.
"""

from __future__ import annotations

import itertools
import random

import z3

from ..explore import stepper
from ..system import System
from .encode import Encoding, StateVars

Literal = tuple[int, bool]          # (atom index, polarity)


def _atoms(enc: Encoding, s: StateVars) -> list[z3.BoolRef]:
    sysm = enc.system
    out: list[z3.BoolRef] = list(s.conds)
    out += [s.pc == enc.pc_val(v) for v in range(len(sysm.locations))]
    for k in range(len(sysm.counters)):
        out += [s.ctrs[k] == enc.ctr_val(v) for v in range(sysm.bound + 1)]
    out += [s.ev == enc.ev_val(enc.event_index[e]) for e in sorted(sysm.emitted)]
    return out


def _valuation(enc: Encoding, state: tuple) -> list[bool]:
    """The atoms of :func:`_atoms` on a concrete :mod:`smtbt.explore` state."""
    sysm = enc.system
    pc, conds, ctr, ev = state
    out = [bool(conds >> i & 1) for i in range(len(sysm.conditions))]
    out += [pc == v for v in range(len(sysm.locations))]
    for k in range(len(sysm.counters)):
        out += [ctr[k] == v for v in range(sysm.bound + 1)]
    out += [ev == enc.event_index[e] for e in sorted(sysm.emitted)]
    return out


def _samples(system: System, runs: int, length: int, seed: int) -> list[tuple]:
    st = stepper(system)
    rng = random.Random(seed)
    starts = list(st.initial())
    out = []
    for _ in range(runs):
        s = rng.choice(starts)
        for _ in range(length):
            nxt = [t for _, t in st.successors(s)]
            if not nxt:
                break
            s = rng.choice(nxt)
            out.append(s)
    return out


def invariant(enc: Encoding, runs: int = 60, length: int = 60, seed: int = 0,
              timeout: float | None = None) -> list[z3.BoolRef]:
    """Clauses over a fresh state ``?inv`` that hold in every position of every run.

    Returns them as terms over :meth:`Encoding.state` ``("?inv")``; instantiate with
    :func:`holds_at`. The result is cached on the encoding.
    """
    cached = enc.__dict__.get("_invariant")
    if cached is not None:
        return cached
    vals = [_valuation(enc, s) for s in _samples(enc.system, runs, length, seed)]
    n = len(vals[0]) if vals else 0
    true_in = [all(v[i] for v in vals) for i in range(n)]
    false_in = [all(not v[i] for v in vals) for i in range(n)]
    cands: set[tuple[Literal, ...]] = set()
    for i in range(n):
        if true_in[i]:
            cands.add(((i, True),))
        if false_in[i]:
            cands.add(((i, False),))
    # Pairs over the conditions, pc and counters only: clauses that name the last event are
    # many, cost the most to refute, and are rarely what the induction is missing.
    paired = n - len(enc.system.emitted)
    for i, j in itertools.combinations(range(paired), 2):
        for pi in (True, False):
            if (true_in[i] and pi) or (false_in[i] and not pi):
                continue
            for pj in (True, False):
                if (true_in[j] and pj) or (false_in[j] and not pj):
                    continue
                if all(v[i] == pi or v[j] == pj for v in vals):
                    cands.add(((i, pi), (j, pj)))
    clauses = _houdini(enc, sorted(cands), timeout)
    enc.__dict__["_invariant"] = clauses
    return clauses


def _houdini(enc: Encoding, cands: list[tuple[Literal, ...]],
             timeout: float | None) -> list[z3.BoolRef]:
    ctx = enc.ctx
    s0, s1, s2 = enc.state("?h0"), enc.state("?h1"), enc.state("?h2")
    a1, a2 = _atoms(enc, s1), _atoms(enc, s2)

    def clause(atoms: list[z3.BoolRef], c: tuple[Literal, ...]) -> z3.BoolRef:
        return z3.Or(*[atoms[i] if p else z3.Not(atoms[i]) for i, p in c])

    def drop(solver: z3.Solver, atoms: list[z3.BoolRef], live: list) -> bool:
        """Drop the candidates false in a model of ``solver``; False when there is none."""
        lits = [z3.Bool(f"?cand{k}", ctx) for k in range(len(live))]
        for lit, c in zip(lits, live):
            solver.add(lit == clause(atoms, c))
        changed = True
        while changed and live:
            changed = False
            r = solver.check(z3.Not(z3.And(*[lits[k] for k in range(len(live))])))
            if r != z3.sat:
                return r == z3.unsat
            m = solver.model()
            keep = [k for k in range(len(live))
                    if z3.is_true(m.eval(lits[k], model_completion=True))]
            if len(keep) == len(live):
                return True
            live[:] = [live[k] for k in keep]
            lits = [lits[k] for k in keep]
            changed = True
        return True

    def fresh_solver() -> z3.Solver:
        s = z3.SolverFor("QF_FD", ctx=ctx)
        if timeout:
            s.set(timeout=max(1, int(timeout * 1000)))
        return s

    live = list(cands)
    init = fresh_solver()                        # initiation: every first position
    init.add(*enc.init(s0), *enc.step(s0, s1, enc.step_vars("?hx0"), True))
    if not drop(init, a1, live):
        return []
    while live:                                  # consecution, until a fixpoint
        step = fresh_solver()
        step.add(*enc.domain(s1), enc.started(s1),
                 *enc.step(s1, s2, enc.step_vars("?hx1"), None))
        step.add(*[clause(a1, c) for c in live])
        before = len(live)
        if not drop(step, a2, live):
            return []
        if len(live) == before:
            break
    return [clause(a1, c) for c in live] if live else []


def holds_at(enc: Encoding, clauses: list[z3.BoolRef], s: StateVars) -> list[z3.BoolRef]:
    """The invariant's clauses instantiated at state ``s``."""
    if not clauses:
        return []
    tpl = enc.state("?h1")
    return [z3.substitute(z3.And(*clauses), *zip(tpl.all(), s.all()))]
