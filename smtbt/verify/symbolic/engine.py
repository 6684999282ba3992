"""The symbolic engine: lasso-shaped bounded model checking in Z3, and proofs for HOLDS.

It reads the one :class:`~smtbt.system.System` through :mod:`.encode` (conditions as Booleans,
pc, counters and the last event as small bit-vectors, ``SolverFor('QF_FD')``) and works in two
halves that never mix:

* refutation — :mod:`.bmc`, the linear encoding of Latvala, Biere, Heljanko and Junttila
  (FMCAD 2004 / LMCS 2006), incremental in the bound on one solver with an activation literal
  per bound. The first satisfiable bound is the length of a shortest violating lasso, which is
  returned as a :class:`~smtbt.verify.result.Lasso` of full states (``lasso.replay`` accepts it);
* proof — :mod:`.kinduction`: k-induction with simple paths for invariants ``G p``, then the
  product with the Büchi automaton of the negated spec, by "SCC induction"
  (:mod:`.scc_induction`; strengthened by the per-location invariant of :mod:`.cartesian`, then
  by Houdini's clauses of :mod:`.invariants`) and k-liveness (:mod:`.kliveness`; Claessen and Sörensson, FMCAD
  2012) discharged by Spacer; and, solver-free, the abstract product of :mod:`.relational`
  (node variables exact, conditions Cartesian) without a fair cycle. ``docs/engines.md`` says
  why this order, with measurements.

A bound without a proof is UNKNOWN, never HOLDS; so is a solver ``unknown`` (time-out). With
``options.avoid`` the engine looks for a violating lasso that never emits those events, and
HOLDS means that no such lasso exists.
"""

from __future__ import annotations

import time
from dataclasses import replace

import z3

from ... import logic as L
from ...spec import with_data_atoms
from ...system import System
from ..result import Options, Result, Verdict
from .bmc import LassoBMC
from .encode import encoding
from .kinduction import is_invariant, k_induction
from .kliveness import k_liveness
from .proof import Late, Proof, deadline_check, within
from . import relational
from .scripts import refusal
from .scc_induction import SccInduction
from .watchdog import interrupt_after

ENGINE = "symbolic"
PROBE = 12            # BMC depth explored before the first proof attempt
EARLY_FROM = 1000     # on systems of this many transitions, SCC induction with the
CARTESIAN_DEPTH = 8   # per-location invariant alone, this deep, before any BMC (nav2's safety
#                       proofs die at depth 1, follow-failure-handled's second SCC at 8; a
#                       step costs 0.1-0.3 s there). Smaller systems have it only in the
#                       strengthened round, with Houdini's clauses (cheap there)
DEEP_SCC = 1024       # the last strengthened SCC induction goes this deep, within ...
SCC_BUDGET = 5.0      # ... these seconds (half the time left when the caller sets a limit)
LIVENESS_K = 12       # largest K tried by k-liveness (within LIVENESS_BUDGET)
LIVENESS_BUDGET = 3.0  # seconds for k-liveness (within the caller's time limit) ...
EARLY_K = 4            # ... and, up to this K, when SCC induction cannot work:
STUCK_BUDGET = 60.0    # it is the last hope then (sensors-14 takes Spacer 37 s)
RELATIONAL_FROM = 200   # on systems of this many transitions, the abstract product before
#                         the BMC; smaller ones have it after the deep SCC induction
RELATIONAL_BUDGET = 6.0   # seconds for the abstract product's graph (half the time left at
#                           most): 0.2-3.6 s on nav2's large trees, milliseconds on small ones
EARLY_SHARE = 0.6         # before the BMC, this share of the time left at most


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    """Decide ``system |= formula``: VIOLATED with a shortest lasso, HOLDS with a proof, or
    UNKNOWN with the reason."""
    t0 = time.perf_counter()
    system = with_data_atoms(system, formula)     # the spec's data atoms: derived conditions
    key = (formula, options.avoid, options.bound, options.solver_timeout)
    cache = system.memo.table("symbolic")
    if key in cache:
        return replace(cache[key], seconds=time.perf_counter() - t0)
    deadline = t0 + options.time_limit if options.time_limit else None
    try:
        refused = refusal(system, deadline_check(deadline, "reading the tree's scripts"))
    except Late as e:
        return Result(Verdict.UNKNOWN, ENGINE, reason=str(e), seconds=time.perf_counter() - t0)
    if refused is not None:
        return Result(Verdict.UNKNOWN, ENGINE, reason=refused, seconds=time.perf_counter() - t0)
    enc = encoding(system)
    try:
        # building the step's terms is Python work no solver interrupt reaches
        enc.check = deadline_check(deadline, "encoding the transition relation")
        with interrupt_after(deadline):
            result = _check(system, formula, options, t0)
    except z3.Z3Exception:
        if deadline is None or time.perf_counter() < deadline:
            raise
        result = Result(Verdict.UNKNOWN, ENGINE, reason="time limit reached")  # interrupted
    except Late as e:                  # in Python code between two solver calls
        result = Result(Verdict.UNKNOWN, ENGINE, reason=str(e))
    finally:
        enc.check = None
    result.seconds = time.perf_counter() - t0
    if result.verdict is not Verdict.UNKNOWN:    # an UNKNOWN may depend on the time limit
        cache[key] = result
    return result


def _check(system: System, formula: L.Formula, options: Options, t0: float) -> Result:
    """The schedule: cheap attempts first (no mined invariant), deeper BMC, the
    invariant-strengthened attempts, a deep one, the whole BMC, then k-liveness: a violated spec
    with a long shortest lasso pays little for proofs, and a true spec does not wait for the
    full BMC. Each step returns the verdict or None (go on)."""
    run = _Run(system, formula, options, t0)
    steps = (run.early, lambda: run.search(min(options.bound, PROBE)), run.first_attempts,
             run.deep_attempt, run.early_liveness,
             lambda: run.search(options.bound), lambda: run.liveness(LIVENESS_BUDGET))
    for step in steps:
        done = step()
        if done is not None:
            return done
    return run.undecided()


class _Run:
    """One check: the solver and its lasso BMC, the proof attempts so far, the deadline."""

    def __init__(self, system: System, formula: L.Formula, options: Options, t0: float) -> None:
        self.formula, self.options = formula, options
        self.deadline = t0 + options.time_limit if options.time_limit else None
        self.enc = encoding(system)
        self.solver = z3.SolverFor("QF_FD", ctx=self.enc.ctx)
        if options.solver_timeout:
            self.solver.set(timeout=max(1, int(options.solver_timeout * 1000)))
        self.bmc = LassoBMC(self.enc, L.nnf(formula, negate=True), options.avoid, self.solver)
        self.attempts: list[Proof] = []
        self.say = options.progress or (lambda text: None)
        self.strong: SccInduction | None = None   # the strengthened attempt, resumed deeper
        self.stuck = False                         # an attempt found a pumpable cycle
        self.tried_relational = False

    def late(self) -> bool:
        return self.deadline is not None and time.perf_counter() > self.deadline

    def unknown(self, reason: str) -> Result:
        return Result(Verdict.UNKNOWN, ENGINE, method="bmc", bound=self.bmc.k,
                      stats=_stats(self.solver, self.bmc.k, self.late()), reason=reason)

    def undecided(self) -> Result:
        """UNKNOWN, with the reason of every proof attempt."""
        why = "; ".join(dict.fromkeys(f"{p.method}: {p.reason}" for p in self.attempts))
        return self.unknown(f"no counterexample up to bound {self.bmc.k} and no proof ({why})")

    def search(self, upto: int) -> Result | None:
        """The lasso BMC up to bound ``upto``: VIOLATED at the first satisfiable bound."""
        bmc, solver, deadline = self.bmc, self.solver, self.deadline
        while bmc.k < upto:
            if self.late():
                return self.unknown(f"time limit reached at bound {bmc.k}")
            act = bmc.grow()
            within(solver, self.options.solver_timeout, deadline)
            r = solver.check(act)
            if r == z3.sat:
                return Result(Verdict.VIOLATED, ENGINE, bmc.lasso(solver.model()),
                              method="bmc", bound=bmc.k, stats=_stats(solver, bmc.k))
            if r == z3.unknown:
                if deadline is not None and time.perf_counter() >= deadline:
                    return self.unknown(f"time limit reached at bound {bmc.k}")
                return self.unknown(f"solver returned unknown at bound {bmc.k}: "
                                    f"{solver.reason_unknown()}")
            self.say(f"bmc: no lasso up to bound {bmc.k}")
        return None

    def proved(self, p: Proof) -> Result | None:
        """HOLDS if ``p`` proves the spec; the attempt is remembered either way."""
        self.attempts.append(p)
        self.say(f"{p.method}: {'proved' if p.proved else p.reason or 'undecided'}")
        if p.proved:
            return Result(Verdict.HOLDS, ENGINE, method=p.method, bound=self.bmc.k,
                          stats={**_stats(self.solver, self.bmc.k), "proof_depth": p.depth})
        return None

    def liveness(self, budget: float, max_k: int = LIVENESS_K) -> Result | None:
        """k-liveness up to ``max_k`` for ``budget`` seconds, not past the caller's deadline."""
        now = time.perf_counter()
        deadline, timeout = self.deadline, self.options.solver_timeout
        end = now + budget if deadline is None else min(deadline, now + budget)
        if now >= end:
            return None
        if self.enc.open_init:         # (the BMC built init before any liveness attempt)
            return self.proved(Proof(None, "kliveness", 0, "the initial states have start "
                                     "values no listed state fixes (Spacer takes no "
                                     "existential initial condition)"))
        self.say(f"kliveness: K up to {max_k}")
        spacer = end - now if timeout is None else min(timeout, end - now)
        return self.proved(k_liveness(self.enc, self.formula, self.options.avoid, max_k,
                                      max(0.001, spacer), end))

    def first_attempts(self) -> Result | None:
        """k-induction (for an invariant) and SCC induction, plain then strengthened by mined
        invariants, each followed by a deeper BMC."""
        options, deadline = self.options, self.deadline
        inv = is_invariant(self.formula)
        depth = max(options.bound, PROBE)
        # (strengthened?, SCC induction depth, BMC depth afterwards); the strengthened round
        # has the per-location invariant and Houdini's clauses (on a large system the first
        # alone was tried before the BMC: early_cartesian)
        # the strengthened round samples runs from the listed initial states: none where
        # they are too many to list (System.listed)
        rounds = ((False, 2 * PROBE, PROBE), (True, 64, 2 * PROBE))
        for strengthen, scc_depth, upto in rounds[:2 if self.enc.system.listed else 1]:
            if self.late():
                # before mining invariants for the strengthened attempt (seconds on wide trees)
                return self.unknown(f"time limit reached at bound {self.bmc.k}")
            if strengthen:
                done = self.relational()     # once; on a large system it ran before the BMC
                if done is not None:
                    return done
            if inv is not None:
                done = self.proved(k_induction(self.enc, inv, options.avoid, depth,
                                               options.solver_timeout, deadline, strengthen))
                if done is not None:
                    return done
                if self.attempts[-1].proved is False:     # refuted: only the lasso is missing
                    return self.search(options.bound) or self.unknown(
                        f"the invariant is violated by a path, but no lasso up to bound "
                        f"{self.bmc.k}")
            attempt = SccInduction(self.enc, self.formula, options.avoid, strengthen,
                                   options.solver_timeout, deadline)
            if strengthen is True:
                self.strong = attempt
            done = self.proved(attempt.attempt(scc_depth, deadline, self.say))
            if done is not None:
                return done
            self.stuck = self.stuck or not attempt.can_go_deeper
            found = self.search(min(options.bound, upto))
            if found is not None:
                return found
        return None

    def early_cartesian(self) -> Result | None:
        """On a large system, SCC induction with the per-location invariant before any BMC:
        the BMC to the probe depth costs 3-4 s on nav2's trees of 2,000-4,000 transitions
        (0.1-0.3 s for Z3 to take in each step), where this attempt proves their safety specs
        at depth 1 in about a second (and follow-failure-handled at depth 8). It only ever says
        HOLDS; a violated spec pays for the (solver-free) invariant and up to 8 steps (1.5-2.5
        s there), and the BMC then finds the same shortest lasso."""
        if len(self.enc.transitions) < EARLY_FROM or not self.enc.system.listed:
            return None
        attempt = SccInduction(self.enc, self.formula, self.options.avoid, "cartesian",
                               self.options.solver_timeout, self.deadline)
        return self.proved(attempt.attempt(CARTESIAN_DEPTH, self.deadline, self.say,
                                           freeze=False))

    def early(self) -> Result | None:
        """On a system of RELATIONAL_FROM transitions or more, the solver-light proofs before
        any BMC (whose bounds 10-12 cost 1-3 s each on odometry_calibration's 480 transitions):
        the abstract product (nav2's liveness specs, which no SCC induction depth and no
        affordable k-liveness proves; its safety specs in 0.1-2.3 s; not for an invariant
        ``G p``, which k-induction proves where the product has millions of positions, as 4 x
        3 nested ParallelAll nodes do: the graph spent its 6 s there first), then, on EARLY_FROM
        transitions or more and only when the abstract product could not be built in time,
        the per-location SCC induction. When the abstract product has a fair cycle, the
        per-location invariant (coarser: every abstract position is in it) would admit it too:
        that attempt would only cost a violated spec 1.5-2.5 s before its BMC."""
        if len(self.enc.transitions) < RELATIONAL_FROM:
            return None
        if is_invariant(self.formula) is not None:
            return self.early_cartesian()      # as before: the abstract product comes later
        done = self.relational(EARLY_SHARE)
        if done is not None or self.attempts[-1].reason == relational.CYCLE:
            return done
        return self.early_cartesian()

    def relational(self, share: float = 0.5) -> Result | None:
        """The abstract product without a fair cycle (:mod:`.relational`), once: on a system of
        RELATIONAL_FROM transitions or more before the BMC (:meth:`early`), on a smaller one
        after the plain SCC induction round (which proves the usual trees as before) and
        before the strengthened ones (Houdini's mining, the deep attempt: on patrol over 4-8
        positions the graph takes 0.01-4 s, where those spent the whole time and failed),
        within
        RELATIONAL_BUDGET seconds and ``share`` of the time left. A violated safety spec pays
        little: the graph stops at the first position past the violation."""
        if self.tried_relational:
            return None
        self.tried_relational = True
        now = time.perf_counter()
        end = now + (RELATIONAL_BUDGET if self.deadline is None else
                     min(RELATIONAL_BUDGET, max(0.0, self.deadline - now) * share))
        return self.proved(relational.attempt(self.enc, self.formula, self.options.avoid, end))

    def deep_attempt(self) -> Result | None:
        """The strengthened SCC induction resumed, deep.

        Paths inside a fair SCC can be long (150 events and more on the bundled missions): the
        last attempt goes deep, before the rest of the BMC, whose unsatisfiable bounds cost more
        (10 s of 15 on patrol over 4 positions). It gives up by itself on a pumpable cycle (a
        violated spec has a reachable one), and it has a budget, so the BMC after it still
        runs."""
        strong = self.strong
        if strong is None or not strong.can_go_deeper:
            return None
        now = time.perf_counter()
        end = now + (SCC_BUDGET if self.deadline is None else max(0.0, self.deadline - now) / 2)
        done = self.proved(strong.attempt(DEEP_SCC, end, self.say))
        if done is not None:
            return done
        self.stuck = self.stuck or not strong.can_go_deeper
        return None

    def early_liveness(self) -> Result | None:
        """k-liveness with a small K when an attempt found a pumpable cycle.

        An SCC induction attempt that gave up on a pumpable cycle (runs that stay in a fair SCC
        without being accepted, as under a fairness assumption) means that likely no depth
        proves the spec. k-liveness with a small K then runs before the BMC to the full bound
        (its deep unsatisfiable bounds cost seconds on many volatile inputs: 52 s on
        sensors-14). A violated spec has such a cycle too: K <= 4 costs it 0.24 s (median;
        1.9 s at most on 52 random violated pairs) where K <= 12 costs 3 s (35 s at most)."""
        if not self.stuck:
            return None
        return self.liveness(STUCK_BUDGET, EARLY_K)


def _stats(solver: z3.Solver, bound: int, late: bool = False) -> dict[str, int]:
    """Size of the SAT problem Z3 built (after its preprocessing), and the bound.

    Where Z3 kept no statistics, the number of assertions stands in for the clauses; not past
    the deadline (``late``): after an interrupted query, reading the assertions back took
    1.3 s on wide18 (tests/unit/test_limits.py)."""
    out = {"bound": bound}
    try:
        st = solver.statistics()
        keys = set(st.keys())
        if "sat mk var" in keys:
            out["variables"] = int(st.get_key_value("sat mk var"))
        clauses = sum(int(st.get_key_value(k)) for k in ("sat mk clause 2ary",
                                                          "sat mk clause nary") if k in keys)
        if clauses:
            out["clauses"] = clauses
    except z3.Z3Exception:  # pragma: no cover - statistics are best effort
        pass
    out.setdefault("variables", 0)
    out.setdefault("clauses", 0 if late else len(solver.assertions()))
    return out
