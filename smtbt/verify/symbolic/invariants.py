"""Inductive invariants of a system, mined and then proved: the strengthening of the provers.

The induction-based proofs (:mod:`.kinduction`, :mod:`.scc_induction`) reason from
*arbitrary* states, and unreachable states (say, a robot holding a cube it never picked up) can loop where no reachable state
does. Conjoining an inductive invariant removes many of them. The candidates are the clauses
of one or two literals over the state (a condition, ``pc = v``, ``n_a = v``, the last event)
that hold in every state of a few seeded random runs (simulation only proposes; nothing
unproved is used); the Houdini algorithm (Flanagan and Leino, FME 2001) then drops every
candidate that fails the initiation or the consecution check, until the rest is inductive.
"""

from __future__ import annotations

import itertools
import random
import time

import z3

from ...explore import stepper
from ...ltl.buchi import Buchi
from ...system import System
from . import terms
from .encode import Encoding, StateVars, Template
from .terms import eq, neg, or_any

Literal = tuple[int, bool]          # (atom index, polarity)

# Product samples: up to PRODUCT_RUNS runs of PRODUCT_LENGTH steps, until SATURATED runs in a row
# meet no new (state, automaton state). A candidate false in a reachable state is in no
# inductive invariant, so more samples leave Houdini's answer as it is and save it queries: on a
# nav2 tree 60 x 60 samples left 2,957 candidates and 84 queries, 300 x 100 left 2,738 and 23.
PRODUCT_RUNS, PRODUCT_LENGTH, SATURATED = 300, 100, 20
ATOM_VALUES = 64   # a variable of more values (a counter's range) gets atoms for its bounds only


def atom_values(size: int) -> range | tuple[int, int]:
    """The values ``v`` of a variable of ``size`` values with an atom ``n == v``: all of them
    for small ranges; for a counter of range 10^8, its two ends (10^8 atoms, each a unit
    candidate the Houdini loop must check, would be the cost the bit-vectors avoid)."""
    return range(size) if size <= ATOM_VALUES else (0, size - 1)


def _atoms(enc: Encoding, s: StateVars) -> list[z3.BoolRef]:
    sysm = enc.system
    out: list[z3.BoolRef] = list(s.conds)
    out += [s.pc == enc.pc_val(v) for v in range(len(sysm.locations))]
    for k, var in enumerate(sysm.variables):
        out += [s.ctrs[k] == enc.var_val(k, v) for v in atom_values(var.size)]
    out += [s.ev == enc.ev_val(enc.event_index[e]) for e in enc.emitted_sorted]
    return out


def _valuation(enc: Encoding, state: tuple) -> list[bool]:
    """The atoms of :func:`_atoms` on a concrete :mod:`smtbt.explore` state."""
    sysm = enc.system
    pc, conds, ctr, ev = state
    out = [bool(conds >> i & 1) for i in range(len(sysm.conditions))]
    out += [pc == v for v in range(len(sysm.locations))]
    for k, var in enumerate(sysm.variables):
        out += [ctr[k] == v for v in atom_values(var.size)]
    out += [ev == enc.event_index[e] for e in enc.emitted_sorted]
    return out


class _Late(Exception):
    """The deadline passed while sampling runs (a state may have 2^volatile successors)."""


def _listed(states, deadline: float | None, banned: frozenset[int] | set[int] = frozenset()
            ) -> list[tuple]:
    """``states`` as a list, checking the deadline every 4096 (they may be very many)."""
    out = []
    for n, t in enumerate(states):
        if deadline is not None and n & 4095 == 4095 and time.perf_counter() > deadline:
            raise _Late
        if t[3] not in banned:
            out.append(t)
    return out


def _sampler(system: System):
    """A lazy stepper (volatile conditions chosen when read, so a state has no 2^volatile
    successors to list) and a function that gives the conditions a lazy state leaves unchosen
    random values: each such state stands for all of those valuations, all reachable."""
    st = stepper(system, frozenset())
    sh = len(system.conditions)
    low = (1 << sh) - 1

    def concrete(state: tuple, rng: random.Random) -> tuple:
        unknown = state[1] >> sh
        if not unknown:
            return state
        return (state[0], (state[1] & low) | (rng.getrandbits(sh) & unknown), state[2],
                state[3])
    return st, concrete


def _samples(system: System, runs: int, length: int, seed: int,
             deadline: float | None = None) -> list[tuple]:
    st, concrete = _sampler(system)
    rng = random.Random(seed)
    starts = _listed(st.initial(), deadline)
    out = []
    for _ in range(runs):
        s = rng.choice(starts)
        for _ in range(length):
            nxt = _listed((t for _, t in st.successors(s)), deadline)
            if not nxt:
                break
            s = rng.choice(nxt)
            out.append(concrete(s, rng))
    return list(dict.fromkeys(out))           # runs revisit states: each one once


def _candidates(vals: list[list[bool]], paired: int) -> list[tuple[Literal, ...]]:
    """1- and 2-literal clauses true in every sample (pairs among the first ``paired``).

    Each literal's truth over the samples is one integer bit mask, so a clause holds in every
    sample iff the OR of its literals' masks is all ones.
    """
    if not vals:
        return []
    n = len(vals[0])
    full = (1 << len(vals)) - 1
    pos = [sum(1 << k for k, v in enumerate(vals) if v[i]) for i in range(n)]
    mask = {(i, True): pos[i] for i in range(n)}
    mask.update({(i, False): full & ~pos[i] for i in range(n)})
    units = {lit for lit, m in mask.items() if m == full}
    cands: list[tuple[Literal, ...]] = sorted((lit,) for lit in units)
    for i, j in itertools.combinations(range(paired), 2):
        for pi in (True, False):
            if (i, pi) in units or (i, not pi) in units:
                continue                   # implied by, or reduces to, a unit clause
            for pj in (True, False):
                if (j, pj) in units or (j, not pj) in units:
                    continue
                if mask[(i, pi)] | mask[(j, pj)] == full:
                    cands.append(((i, pi), (j, pj)))
    return cands


def invariant(enc: Encoding, runs: int = 60, length: int = 60, seed: int = 0,
              timeout: float | None = None, deadline: float | None = None) -> list[z3.BoolRef]:
    """Clauses over the state ``?h1`` that hold in every position of every run.

    Instantiate them with :func:`holds_at`. The result is cached on the encoding.
    """
    cached = enc.memo.peek("invariant")
    if cached is not None:
        return cached
    try:
        samples = _samples(enc.system, runs, length, seed, deadline)
    except _Late:
        return []                                # out of time: nothing proved, not cached
    vals = [_valuation(enc, s) for s in samples]
    # Pairs over the conditions, pc and counters only: clauses that name the last event are
    # many, cost the most to refute, and are rarely what the induction is missing.
    cands = _candidates(vals, len(vals[0]) - len(enc.emitted) if vals else 0)
    s0, s1, s2 = enc.state("?h0"), enc.state("?h1"), enc.state("?h2")
    init = [*enc.init(s0), enc.step_at(s0, s1, enc.step_vars("?hx0"), True)]
    step = [*enc.domain(s1), enc.started(s1), enc.step_at(s1, s2, enc.step_vars("?hx1"), None)]
    clauses = _houdini(enc.ctx, cands, _atoms(enc, s1), _atoms(enc, s2), init, step, timeout,
                       deadline)
    if clauses is None:
        return []                                # out of time: nothing proved, not cached
    enc.memo.put("invariant", clauses)
    return clauses


def _houdini(ctx: z3.Context, cands: list[tuple[Literal, ...]], a1: list[z3.BoolRef],
             a2: list[z3.BoolRef], init: list[z3.BoolRef], step: list[z3.BoolRef],
             timeout: float | None, deadline: float | None = None) -> list[z3.BoolRef] | None:
    """The candidates (over atoms ``a1``) that survive initiation (``init`` constrains the
    state of ``a1``) and consecution (``step`` leads from ``a1``'s state to ``a2``'s).

    One solver per phase, kept for the whole fixpoint: each candidate ``c`` gets a literal
    ``p_c -> c(a1)`` (assumed while ``c`` is live) and ``n_c = c(a2)``; a query asks for a step
    from the live candidates to a state where one of them is false, and a model drops every
    candidate it falsifies. The step is internalized once (0.1-0.3 s on a nav2 tree, where
    the fixpoint took ten rounds), and the learnt clauses carry over from query to query.
    Candidate values come from the model's atom values, read once per model.

    A solver that gives up leaves no invariant (``[]``); running past ``deadline`` gives None.
    """
    def clause(atoms: list[z3.BoolRef], c: tuple[Literal, ...]) -> z3.BoolRef:
        return or_any(ctx, [atoms[i] if p else neg(atoms[i]) for i, p in c])

    def fresh_solver() -> z3.Solver:
        s = z3.SolverFor("QF_FD", ctx=ctx)
        if timeout:
            s.set(timeout=max(1, int(timeout * 1000)))
        return s

    def drop(solver: z3.Solver, atoms: list[z3.BoolRef], live: list[int],
             assume: list[z3.BoolRef] | None) -> bool | None:
        """Drop from ``live`` the candidates false at ``atoms`` in some model; False if the
        solver gave up, None past the deadline."""
        now = [terms.const_bool(ctx, f"?now{k}") for k in range(len(cands))]
        for k in live:
            solver.add(eq(now[k], clause(atoms, cands[k])))
        used = sorted({i for k in live for i, _ in cands[k]})
        nots = {k: neg(now[k]) for k in live}
        rounds = 0
        while live:
            if deadline is not None and time.perf_counter() > deadline:
                return None
            rounds += 1
            act = terms.const_bool(ctx, f"?query{rounds}")
            solver.add(or_any(ctx, [neg(act), *[nots[k] for k in live]]))
            r = terms.check(solver, [act, *([assume[k] for k in live] if assume else [])])
            if r != z3.sat:
                solver.add(neg(act))
                return r == z3.unsat
            m = solver.model()
            solver.add(neg(act))
            val = {i: z3.is_true(m.eval(atoms[i], model_completion=True)) for i in used}
            live[:] = [k for k in live if any(val[i] == p for i, p in cands[k])]
        return True

    live = list(range(len(cands)))
    first = fresh_solver()                       # initiation: every first position
    first.add(*init)
    done = drop(first, a1, live, None)
    if not done:
        return None if done is None else []
    if live:                                     # consecution, to the fixpoint
        solver = fresh_solver()
        solver.add(*step)
        assume = [terms.const_bool(ctx, f"?live{k}") for k in range(len(cands))]
        for k in live:
            solver.add(or_any(ctx, [neg(assume[k]), clause(a1, cands[k])]))
        done = drop(solver, a2, live, assume)
        if not done:
            return None if done is None else []
    return [clause(a1, cands[k]) for k in live]


def holds_at(enc: Encoding, clauses: list[z3.BoolRef], s: StateVars,
             q: z3.ExprRef | None = None) -> list[z3.BoolRef]:
    """Invariant clauses instantiated at state ``s`` (and automaton state ``q``).

    The conjunction is built once per clause list and instantiated by one C-level
    substitution (:class:`.encode.Template`): SCC induction does this at every depth.
    """
    if not clauses:
        return []
    cache = enc.memo.table("holds_at")
    hit = cache.get((id(clauses), q is not None))
    if hit is None or hit[0] is not clauses:
        params: list[z3.ExprRef] = enc.state("?h1").all()
        if q is not None:
            params.append(z3.BitVec("?hq1", q.size(), enc.ctx))
        hit = cache[(id(clauses), q is not None)] = (clauses,
                                                     Template(params, z3.And(*clauses)))
    args = s.all() + ([q] if q is not None else [])
    return [hit[1](args)]


def product_invariant(enc: Encoding, aut: Buchi, avoid: frozenset[str], qbits: int,
                      runs: int = PRODUCT_RUNS, length: int = PRODUCT_LENGTH, seed: int = 0,
                      timeout: float | None = None, deadline: float | None = None,
                      assume: list[z3.BoolRef] = ()) -> list[z3.BoolRef]:
    """Inductive clauses over (state ``?h1``, automaton state ``?hq1``) of the product of the
    system (runs avoiding ``avoid``) with ``aut``: e.g. "while the automaton is still in its
    ``G !a`` state, the effect of ``a`` has not happened". ``assume``: an inductive invariant
    over the same names, taken as given in the consecution checks (the clauses are then
    inductive together with it, which is how the caller uses them)."""
    key = ("product_invariant", aut, avoid, qbits, tuple(a.get_id() for a in assume))
    cached = enc.memo.peek(key)
    if cached is not None:
        return cached
    sysm = enc.system
    names = {e: i for i, e in enumerate(sysm.events)}

    def label(q: int, state: tuple) -> bool:
        ev, conds = state[3], state[1]
        def atom(x: str) -> bool:
            if x in enc.cond_index:
                return bool(conds >> enc.cond_index[x] & 1)
            return names.get(x) == ev
        return all(atom(x) for x in aut.pos[q]) and not any(atom(x) for x in aut.neg[q])

    vals = []
    seen_pairs: set[tuple] = set()
    st, concrete = _sampler(sysm)
    rng = random.Random(seed)
    banned = {names[e] for e in avoid if e in names}
    try:
        starts = _listed(st.initial(), deadline)
    except _Late:
        return []                                # out of time: nothing proved, not cached
    idle = 0                                     # runs in a row that found nothing new
    for _ in range(runs):
        if deadline is not None and time.perf_counter() > deadline:
            return []                            # out of time: nothing proved, not cached
        if idle >= SATURATED:
            break
        idle += 1
        s = rng.choice(starts)
        qs: set[int] | None = None
        for _ in range(length):
            try:
                nxt = _listed((t for _, t in st.successors(s)), deadline, banned)
            except _Late:
                return []
            if not nxt:
                break
            s = rng.choice(nxt)
            c = concrete(s, rng)
            reach = aut.initial if qs is None else {r for q in qs for r in aut.succ[q]}
            qs = {r for r in reach if label(r, c)}
            # runs revisit states: each (lazy state, automaton state) once, with the first
            # values drawn for its unchosen conditions
            new = [q for q in qs if (s, q) not in seen_pairs]
            if new:
                idle = 0
                seen_pairs.update((s, q) for q in new)
                base = _valuation(enc, c)
                vals += [base + [q == v for v in range(aut.size)] for q in new]
    if deadline is not None and time.perf_counter() > deadline:
        return []                                # out of time: nothing proved, not cached
    n_sys = len(_valuation(enc, next(iter(st.initial()))))
    # Pairs among the state atoms, and of a state atom with an automaton atom: reorder the
    # automaton atoms to come right after the paired state atoms.
    paired = n_sys - len(enc.emitted)
    order = list(range(paired)) + list(range(n_sys, n_sys + aut.size)) + \
        list(range(paired, n_sys))
    cands = [tuple((order[i], p) for i, p in c)
             for c in _candidates([[v[i] for i in order] for v in vals], paired + aut.size)]
    if any(v.size > ATOM_VALUES for v in sysm.variables):
        # A counter of large range keeps the runs from automaton states that only its end
        # reaches (the root fails after 10^8 retries): "never in q" is a candidate, and then
        # no "in q -> l" is; were the first refuted, the second is what the induction needs.
        seen = {q for v in vals for q in range(aut.size) if v[n_sys + q]}
        cands += [((n_sys + q, False), (i, p)) for q in range(aut.size) if q not in seen
                  for i in range(paired) for p in (True, False)]
    s0, s1, s2 = enc.state("?h0"), enc.state("?h1"), enc.state("?h2")
    q1, q2 = z3.BitVec("?hq1", qbits, enc.ctx), z3.BitVec("?hq2", qbits, enc.ctx)
    qv = lambda n: z3.BitVecVal(n, qbits, enc.ctx)   # noqa: E731

    def lab(q: int, s: StateVars) -> z3.BoolRef:
        return z3.And(*[enc.atom(x, s) for x in sorted(aut.pos[q])],
                      *[z3.Not(enc.atom(x, s)) for x in sorted(aut.neg[q])])

    a1 = _atoms(enc, s1) + [q1 == qv(v) for v in range(aut.size)]
    a2 = _atoms(enc, s2) + [q2 == qv(v) for v in range(aut.size)]
    init = [*enc.init(s0), enc.step_at(s0, s1, enc.step_vars("?hx0"), True),
            *enc.avoid(s1, avoid),
            z3.Or(*[z3.And(q1 == qv(r), lab(r, s1)) for r in sorted(aut.initial)])]
    moves = [z3.And(q1 == qv(q), z3.Or(*[z3.And(q2 == qv(r), lab(r, s2))
                                          for r in sorted(aut.succ[q])]))
             for q in range(aut.size) if aut.succ[q]]
    step = [*enc.domain(s1), enc.started(s1), *assume,
            enc.step_at(s1, s2, enc.step_vars("?hx1"), None),
            *enc.avoid(s2, avoid), z3.Or(*moves) if moves else z3.BoolVal(False, enc.ctx)]
    clauses = _houdini(enc.ctx, cands, a1, a2, init, step, timeout, deadline)
    if clauses is None:
        return []
    enc.memo.put(key, clauses)
    return clauses
