"""The symbolic engine for a search: one Z3 solver shared by every candidate of a mission.

The synthesizer asks the same three questions (the spec avoiding ``unknown``, ``G !unknown``,
the spec) of thousands of candidate trees of one mission. :mod:`.engine` builds a solver,
the LTL unrolling and the proofs afresh for each; here a :class:`Session` per (mission names,
formula, avoided events) keeps, once and for all, the part that does not depend on the tree:

* the positions of the linear LTL encoding (:mod:`.bmc`, the step both drivers share; Latvala, Biere, Heljanko and
  Junttila, LMCS 2006): the subformula values, loop selectors, ``InLoop``, the eventuality
  auxiliaries and the closing constraints of every bound, each behind its activation literal;
* the state copies that every candidate shares: the program counter (one width for all, a
  pool of :data:`PC_BITS` bits), the mission's conditions and volatile inputs, the last event,
  and a pool of finite-domain variables keyed by (name, size), created the first time a
  candidate has one;
* the loop-state equalities ``l_i -> s_i = E`` over all of them, and (:mod:`.atoms`) the
  value atoms ``pc@i=v`` and the transition definitions that candidates have in common.

A candidate adds only its initial states and, per position, "one of my transitions fires"
plus the frame of its variables, under an activation literal of its own (Eén and Sörensson,
"Temporal induction by incremental SAT solving", BMC 2003); afterwards the literal is asserted
false, so its clauses are satisfied, and the session is rebuilt after :data:`POOL` candidates
(the model and the queries of a session slow down as retired clauses pile up). A candidate
is unrolled only as deep as it is asked, whatever depth the session has reached.

Per candidate, at depths 4, 8 and 12 (and, when events are avoided, 16, 24, 32 and the bound,
see :func:`_stages`): (1) is there a path of that many positions on which the negated spec's
encoding is not yet contradicted? If not, no run violates the spec (every violating run has
such a prefix): HOLDS, method ``bmc-prefix``. (2) Else is there a lasso closing at some bound
up to the depth? One query over the disjunction of the bounds' activation literals, bisection
without models, one model at the least bound: a shortest violating lasso, as
:mod:`.engine` returns. If no stage decides, the candidate goes to :func:`.engine.check`
itself, so the verdict is the non-incremental engine's whenever that one decides (the prefix
proof may decide where the fresh engine runs out of its bounds; both are sound).
``docs/engines.md`` has the measurements (``scripts/bench_symbolic_loop.py``).
"""

from __future__ import annotations

import time
from dataclasses import replace

import z3

from ... import logic as L
from ...system import System
from ..result import Lasso, Options, Result, Step, Verdict
from . import engine
from .atoms import Atoms, transition_key
from .bmc import LassoSteps, ltl_template
from .encode import and_all, at_most_one, or_any, width
from .watchdog import interrupt_after

ENGINE = engine.ENGINE
PC_BITS = 6            # program counter width shared by a session's candidates (grown if needed)
POOL = 50              # candidates per session before it is rebuilt (retired clauses pile up)
STAGES = (4, 8, engine.PROBE)   # the depths asked here; deeper, the fresh engine decides ...
DEEP = (16, 24, 32)               # ... but with avoided events (see _stages)
SESSIONS = 8           # sessions kept (the search uses three questions per mission)


class Session:
    """The tree-independent half of the lasso BMC for one formula over one mission's names."""

    def __init__(self, events: tuple[str, ...], conditions: tuple[str, ...],
                 volatile: tuple[str, ...], formula: L.Formula, avoid: frozenset[str],
                 pc_bits: int = PC_BITS) -> None:
        self.events, self.conditions, self.volatile = events, conditions, volatile
        self.formula, self.avoid = formula, avoid
        self.pc_bits = pc_bits
        self.ev_bits = width(len(events) + 1)
        self.solver = z3.SolverFor("QF_FD")
        self.tpl = ltl_template(formula, avoid, events, conditions, self.ev_bits)
        self.pcs: list[z3.BitVecRef] = []
        self.conds: list[tuple[z3.BoolRef, ...]] = []
        self.evs: list[z3.BitVecRef] = []
        self.pool: dict[tuple[str, int], list[z3.BitVecRef]] = {}
        self.end_pool: dict[tuple[str, int], z3.BitVecRef] = {}
        self.end = (z3.BitVec("pc@E", pc_bits), tuple(z3.Bool(f"{c}@E") for c in conditions),
                    z3.BitVec("ev@E", self.ev_bits))
        self.upto: dict[int, z3.BoolRef] = {}
        self.steps = LassoSteps(self.tpl, self.solver)     # the formula's positions
        self.candidates = 0
        self.timeout: int | None = None
        self.inputs: list[tuple[z3.BoolRef, ...]] = []     # the volatile inputs, per step
        self.atoms = Atoms(self.solver, conditions, volatile, events, self.term)
        self.steps.start(self)

    @property
    def k(self) -> int:
        """The positions of the LTL encoding added so far."""
        return self.steps.k

    @property
    def acts(self) -> list[z3.BoolRef]:
        """The activation literal of each bound (index 0 unused)."""
        return self.steps.acts

    # -- the shared part ------------------------------------------------------------------------
    def extend_to(self, i: int) -> None:
        """The state copies ``s_0 .. s_i`` exist (the candidates add their steps)."""
        while len(self.pcs) <= i:
            j = len(self.pcs)
            self.pcs.append(z3.BitVec(f"pc@{j}", self.pc_bits))
            self.conds.append(tuple(z3.Bool(f"{c}@{j}") for c in self.conditions))
            self.evs.append(z3.BitVec(f"ev@{j}", self.ev_bits))
            self.inputs.append(tuple(z3.Bool(f"in_{v}@{j}") for v in self.volatile))
            for (name, size), col in self.pool.items():
                col.append(z3.BitVec(f"{name}#{size}@{j}", width(size)))

    def letter(self, i: int) -> tuple[z3.BitVecRef, tuple[z3.BoolRef, ...]]:
        """The event and conditions of ``s_i``."""
        return self.evs[i], self.conds[i]

    def column(self, name: str, size: int) -> list[z3.BitVecRef]:
        """The copies of the finite-domain variable (name, size), made the first time a
        candidate has it (with the loop equalities of the positions so far)."""
        key = (name, size)
        col = self.pool.get(key)
        if col is None:
            w = width(size)
            col = self.pool[key] = [z3.BitVec(f"{name}#{size}@{j}", w)
                                    for j in range(len(self.pcs))]
            e = self.end_pool[key] = z3.BitVec(f"{name}#{size}@E", w)
            for i in range(1, self.k + 1):          # the loop equalities of the positions so far
                self.solver.add(z3.Implies(self.steps.places[i].sel, col[i] == e))
                self.solver.add(z3.Implies(self.acts[i], col[i + 1] == e))
        return col

    def equal_end(self, i: int) -> z3.BoolRef:
        """``s_i`` equals the loop state ``E``, over every copy the session has."""
        pc, conds, ev = self.end
        eqs = [self.pcs[i] == pc, self.evs[i] == ev]
        eqs += [a == b for a, b in zip(self.conds[i], conds)]
        eqs += [col[i] == self.end_pool[key] for key, col in self.pool.items()]
        return and_all(z3.main_ctx(), eqs)

    def grow(self) -> None:
        """Add position ``k + 1`` of the LTL encoding (and the state ``s_{k+2}``)."""
        self.steps.grow(self)

    def up_to(self, k: int) -> z3.BoolRef:
        """A literal that, assumed, asks for a lasso closing at some bound ``1 .. k``."""
        lit = self.upto.get(k)
        if lit is None:
            lit = self.upto[k] = z3.Bool(f"upto@{k}")
            self.solver.add(z3.Implies(lit, z3.Or(*self.acts[1:k + 1])))
        return lit

    def term(self, kind, i: int) -> z3.BitVecRef:
        if kind == "pc":
            return self.pcs[i]
        if kind == "ev":
            return self.evs[i]
        return self.pool[kind][i]

    def fits(self, system: System) -> bool:
        return (system.events == self.events and system.conditions == self.conditions
                and system.volatile == self.volatile
                and len(system.locations) <= 1 << self.pc_bits)


class _Candidate:
    """One tree's transition relation on a session's positions, under its own literal."""

    def __init__(self, session: Session, system: System) -> None:
        self.session = session
        self.system = system
        session.candidates += 1
        self.lit = z3.Bool(f"cand{session.candidates}")
        self.columns = [session.column(v.name, v.size) for v in system.variables]
        self.keys = [(v.name, v.size) for v in system.variables]
        # identical transitions (BT.CPP may compile two) are one Boolean, not two that
        # at-most-one would both forbid
        self.trans = {first: list(dict.fromkeys(transition_key(system, t, first)
                                                for t in system.transitions))
                      for first in (True, False)}
        self.shared = {first: _groups(keys) for first, keys in self.trans.items()}
        self.touchers = {first: [[j for j, key in enumerate(keys)
                                  if any(u[0] == var for u in key[6])] for var in self.keys]
                         for first, keys in self.trans.items()}
        self.depth = 0            # steps s_0 -> s_1 .. s_{depth-1} -> s_depth are asserted
        session.solver.add(z3.Implies(self.lit, and_all(z3.main_ctx(), self._init())))

    def _init(self) -> list[z3.BoolRef]:
        s, sysm = self.session, self.system
        out = [s.evs[0] == z3.BitVecVal(len(s.events), s.ev_bits)]
        out.append(or_any(z3.main_ctx(), [
            and_all(z3.main_ctx(), [s.pcs[0] == z3.BitVecVal(pc, s.pc_bits)]
                 + [col[0] == z3.BitVecVal(v, col[0].size()) for col, v in zip(self.columns, vals)])
            for pc, vals in sysm.initial]))
        for var, value in zip(s.conds[0], sysm.init):
            if value is not None:
                out.append(var if value else z3.Not(var))
        return out

    def extend_to(self, n: int) -> None:
        """Assert the steps up to ``s_n``."""
        s, ctx = self.session, z3.main_ctx()
        while self.depth < n:
            i = self.depth
            first = i == 0
            ts = [s.atoms.transition(key, i, s.conds[i], s.conds[i + 1], s.inputs[i])
                  for key in self.trans[first]]
            out = [or_any(ctx, ts)]
            out += [at_most_one(ctx, [ts[j] for j in g]) for g in self.shared[first]]
            out += [or_any(ctx, [s.atoms.keep(key, i), *[ts[j] for j in js]])
                    for key, js in zip(self.keys, self.touchers[first])]
            s.solver.add(z3.Implies(self.lit, and_all(ctx, out)))
            self.depth += 1

    def retire(self) -> None:
        self.session.solver.add(z3.Not(self.lit))

    def read(self, model: z3.ModelRef, i: int) -> Step:
        s = self.session

        def num(e: z3.ExprRef) -> int:
            return model.eval(e, model_completion=True).as_long()

        conds = frozenset(c for c, var in zip(s.conditions, s.conds[i])
                          if z3.is_true(model.eval(var, model_completion=True)))
        pc = num(s.pcs[i])
        return Step(s.events[num(s.evs[i])], conds, tuple(num(col[i]) for col in self.columns),
                    pc, self.system.locations[pc].tick_start)

    def lasso(self, model: z3.ModelRef, k: int) -> Lasso:
        return self.session.steps.lasso(model, k, self.read)


def _groups(keys: list[tuple]) -> list[list[int]]:
    """The transitions alike in source and event (at most one of them fires)."""
    groups: dict[tuple, list[int]] = {}
    for j, key in enumerate(keys):
        groups.setdefault((key[0], key[2]), []).append(j)
    return [g for g in groups.values() if len(g) > 1]


_sessions: dict[tuple, Session] = {}


def session_for(system: System, nnf: L.Formula, avoid: frozenset[str]) -> Session:
    """The session of this question, new or rebuilt when the candidate does not fit it."""
    key = (system.events, system.conditions, system.volatile, nnf, avoid)
    s = _sessions.get(key)
    if s is None or not s.fits(system) or s.candidates >= POOL:
        bits = max(PC_BITS if s is None else s.pc_bits, width(len(system.locations)))
        _sessions.pop(key, None)
        while len(_sessions) >= SESSIONS:
            _sessions.pop(next(iter(_sessions)))
        s = _sessions[key] = Session(system.events, system.conditions, system.volatile, nnf, avoid,
                                       bits)
    return s


def reset() -> int:
    """Forget every session (tests; a long-lived process between missions); how many there
    were."""
    n = len(_sessions)
    _sessions.clear()
    return n


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    """:func:`.engine.check` on a shared solver: the same verdict, a shortest lasso. A spec
    with data atoms goes to the fresh engine (the shared templates know no derived
    conditions)."""
    if any(L.is_data(a.name) for a in L.atoms(formula)):
        return engine.check(system, formula, options)
    t0 = time.perf_counter()
    key = (formula, options.avoid, options.bound, options.solver_timeout)
    cache = system.memo.table("incremental")
    if key in cache:
        return replace(cache[key], seconds=time.perf_counter() - t0)
    deadline = t0 + options.time_limit if options.time_limit else None
    try:
        with interrupt_after(deadline):
            result = _decide(system, formula, options, t0)
    except z3.Z3Exception:
        if deadline is None or time.perf_counter() < deadline:
            raise
        result = Result(Verdict.UNKNOWN, ENGINE, method="bmc", reason="time limit reached")
    if result is None:                       # undecided here: the whole fresh engine ...
        left = None if options.time_limit is None else options.time_limit - (
            time.perf_counter() - t0)        # ... within what is left of the time limit
        if left is not None and left <= 0:
            result = Result(Verdict.UNKNOWN, ENGINE, method="bmc", reason="time limit reached")
        else:
            result = engine.check(system, formula, replace(options, time_limit=left))
    result.seconds = time.perf_counter() - t0
    if result.verdict is not Verdict.UNKNOWN:
        cache[key] = result
    return result


def _decide(system: System, formula: L.Formula, options: Options, t0: float) -> Result | None:
    if len({v.name for v in system.variables}) != len(system.variables):
        return None                 # the pool names variables: leave such a system to the fresh engine
    deadline = t0 + options.time_limit if options.time_limit else None
    session = session_for(system, L.nnf(formula, negate=True), frozenset(options.avoid))
    solver = session.solver
    timeout = int(options.solver_timeout * 1000) if options.solver_timeout else None
    if timeout != session.timeout:
        solver.set(timeout=timeout or 4294967295)
        session.timeout = timeout
    cand = _Candidate(session, system)
    done = 0                                 # no lasso of at most this many positions
    try:
        for depth in _stages(session, options.bound):
            while session.k < depth:
                session.grow()
            cand.extend_to(depth + 1)
            if deadline is not None and time.perf_counter() > deadline:
                return None
            r = solver.check(cand.lit)
            if r == z3.unsat:
                return Result(Verdict.HOLDS, ENGINE, method="bmc-prefix", bound=depth,
                              stats={"bound": depth, "proof_depth": depth})
            if r != z3.sat:
                return None
            found = _shortest(session, cand, done + 1, depth)
            if found is not None:
                return found
            done = depth
        return None
    except _Undecided:                      # a solver unknown (--solver-timeout)
        return None
    finally:
        cand.retire()


class _Undecided(Exception):
    """A query came back unknown: the fresh engine decides."""


def _stages(session: Session, bound: int) -> list[int]:
    """The depths to ask. With avoided events (a search's candidate with holes: most runs soon
    tick one, and their prefixes die) deeper stages up to the bound pay: on the refutations of
    alarm's search that need depth 16-24 they are 5-10x faster than the fresh engine's proofs.
    Without, a spec that holds usually has runs whose prefixes never die (or die deep: the
    pickup answer's proof needs 156 events), and beyond :data:`STAGES` the fresh engine's
    proofs are the better bet (replaying the searches' calls: pickup 2.5 s -> 6.2 s with deep
    stages for its safety-shaped negated spec, patrol2 2.9 s -> 1.9 s with them on avoid)."""
    deep = DEEP + (bound,) if session.avoid else ()
    return sorted({min(d, bound) for d in (*STAGES, *deep)})


def _shortest(session: Session, cand: _Candidate, lo: int, hi: int) -> Result | None:
    """A shortest violating lasso of ``lo .. hi`` positions (none shorter exists), if any:
    one query for all of them, bisection on the bound without models (a model costs more than
    a query on a grown session), and one model at the least satisfiable bound."""
    solver = session.solver
    r = solver.check(cand.lit, session.up_to(hi))
    if r == z3.unknown:
        raise _Undecided
    if r == z3.unsat:
        return None
    while lo < hi:
        mid = (lo + hi) // 2
        r = solver.check(cand.lit, session.up_to(mid))
        if r == z3.unknown:
            raise _Undecided
        if r == z3.sat:
            hi = mid
        else:
            lo = mid + 1
    if solver.check(cand.lit, session.acts[hi]) != z3.sat:
        raise _Undecided
    return Result(Verdict.VIOLATED, ENGINE, cand.lasso(solver.model(), hi), method="bmc",
                  bound=hi, stats={"bound": hi})
