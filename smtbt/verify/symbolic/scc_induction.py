"""SCC induction: the spec holds when no run can stay forever in a fair SCC of the automaton.

An accepting run of the system x automaton-of-the-negated-spec product ends inside one fair
SCC ``C`` of the automaton (:func:`fair_sccs`) and stays there forever. If, from *any* product
state that satisfies an inductive invariant of the product
(:func:`.invariants.product_invariant` when strengthened; reachable or not), no path of ``D``
steps keeps the automaton inside ``C``, no run stays there: ``C`` is dead. When every fair SCC
is dead, no run is accepted and the spec holds. This is the step case of k-induction applied to
the bounded-liveness property "fewer than ``D`` consecutive steps in ``C``", whose base case is
trivial.

It is sound. It is complete when the invariant states of ``C`` have no cycle (then ``D`` is the
longest path among them, 150 events and more on the bundled missions); when they have one, no
``D`` works. :class:`SccInduction` therefore (a) keeps each SCC's unrolling between calls, so a
caller can ask for more depth without redoing the work, (b) queries the solver at every depth
up to :data:`DENSE` and then every :data:`STRIDE` depths (unsat at ``D`` implies unsat at every
larger depth, so the answer only overshoots the least ``D`` by less than the stride), and (c)
gives up at once when a path it is shown repeats a product state: that cycle can be pumped,
so no depth would ever do.

Counters (``RecoveryNode number_of_retries="99999999"``) make paths in ``C`` as long as their
range without any cycle, so no affordable ``D`` works. Then (d) :func:`frozen_counters` looks for
variables that never decrease (or never increase) on a run that stays in ``C``: a step that
changes one the wrong way is followed by fewer than :data:`MONOTONE_AFTER` further steps in
``C``. Such a variable, bounded, is constant from some point of every run that stays in ``C``
forever; so it suffices that no path of ``D`` steps stays in ``C`` *with it constant*. With
some frozen, others may become monotone (an inner retry counter resets only when its parent's,
now constant, would have to grow): the search repeats until nothing more freezes. This is a
lexicographic ranking argument; each freeze is checked by the solver, so it stays sound. Only
variables of more than :data:`FREEZE_ABOVE` values are candidates (counts, not child indices or
an action's progress), so that the usual trees are proved as before.
"""

from __future__ import annotations

import time
from typing import Callable

import z3

from ... import logic as L
from ...ltl.buchi import Buchi, translate
from ...ltl.sccs import sccs
from . import cartesian
from .encode import Encoding
from .invariants import holds_at, product_invariant
from .proof import Proof, deadline_check
from .unroll import Unrolling

DENSE = 16        # query the solver at every depth up to this one ...
STRIDE = 4        # ... and then every STRIDE depths: measured 1.3-2x faster on deep proofs
CYCLE_CHECK = 8   # look for a repeated state in the model at depths 8, 16, 32, ...
MONOTONE_AFTER = 3   # a wrong-way change of a frozen counter is followed by fewer steps in C
FREEZE_ABOVE = 8     # only variables of a larger range are frozen: a child index, an action's
#                      progress leave paths short enough for the deep attempt, as before


def fair_sccs(aut: Buchi) -> list[frozenset[int]]:
    """The automaton SCCs an accepting run can end in: a cycle that meets every acceptance set."""
    out = []
    for comp in map(frozenset, sccs(range(aut.size), lambda q: aut.succ[q])):
        if not any(w in comp for v in comp for w in aut.succ[v]):
            continue
        if all(comp & acc for acc in aut.acceptance):
            out.append(comp)
    return out


def universal(aut: Buchi, comp: frozenset[int]) -> bool:
    """Some state of ``comp`` reads every letter, loops on itself and is in every acceptance
    set (the ``true`` sink after a safety violation): every system state with the automaton
    there has a path that stays forever (a system always has a next event), so SCC induction
    from arbitrary states cannot kill ``comp``; only an invariant that excludes those states
    can. The plain attempt is then skipped (it found the cycle after 8 steps, 2 s of unrolling
    on a nav2 tree)."""
    return any(not aut.pos[q] and not aut.neg[q] and q in aut.succ[q]
               and all(q in acc for acc in aut.acceptance) for q in comp)


class _Kill:
    """One fair SCC: an incremental unrolling of paths that stay in it."""

    def __init__(self, enc: Encoding, aut: Buchi, comp: frozenset[int], avoid: frozenset[str],
                 inv: list[z3.BoolRef], timeout: float | None,
                 frozen: frozenset[int] = frozenset()) -> None:
        self.enc, self.aut, self.avoid, self.inv = enc, aut, avoid, inv
        self.frozen = frozen                 # variables constant on the paths (see frozen_counters)
        self.tried_freezing = bool(frozen)
        self.members = sorted(comp)
        self.comp = comp
        self.qbits = max(1, aut.size.bit_length())
        self.solver = z3.SolverFor("QF_FD", ctx=enc.ctx)
        self.timeout = timeout
        self.path = Unrolling(enc, self.solver, f"c{self.members[0]}_", from_init=False)
        self.qs: list[z3.BitVecRef] = []
        self.dead_at: int | None = None
        self.failed: str | None = None
        self.next_cycle_check = CYCLE_CHECK
        self._position(0)

    def _q(self, n: int) -> z3.BitVecRef:
        return z3.BitVecVal(n, self.qbits, self.enc.ctx)

    def _position(self, i: int) -> None:
        enc, aut, s = self.enc, self.aut, self.path.states[i]
        q = z3.BitVec(f"q{self.members[0]}@{i}", self.qbits, enc.ctx)
        self.qs.append(q)
        cases = []
        for r in self.members:
            label = [enc.atom(x, s) for x in sorted(aut.pos[r])]
            label += [z3.Not(enc.atom(x, s)) for x in sorted(aut.neg[r])]
            cases.append(z3.And(q == self._q(r), *label))
        self.solver.add(z3.Or(*cases), enc.started(s), *enc.avoid(s, self.avoid),
                        *holds_at(enc, self.inv, s, q))
        if i > 0:
            before = self.path.states[i - 1]
            self.solver.add(*[s.ctrs[k] == before.ctrs[k] for k in sorted(self.frozen)])
            prev = self.qs[i - 1]
            self.solver.add(z3.Or(*[
                z3.And(prev == self._q(r),
                       z3.Or(*[q == self._q(w) for w in aut.succ[r] if w in self.comp]))
                for r in self.members]))

    def _repeats(self, model: z3.ModelRef) -> bool:
        """Does the model's path visit some product state twice?"""
        seen = set()
        for s, q in zip(self.path.states, self.qs):
            key = tuple(model.eval(e, model_completion=True).sexpr() for e in [*s.all(), q])
            if key in seen:
                return True
            seen.add(key)
        return False

    def advance(self, max_depth: int, deadline: float | None,
                progress: Callable[[str], None] | None = None) -> None:
        """Unroll towards ``max_depth``; sets ``dead_at`` or ``failed``, or stops at the cap."""
        while self.dead_at is None and self.failed is None and self.path.length < max_depth:
            if deadline is not None and time.perf_counter() > deadline:
                return
            d = self.path.length + 1
            self.path.extend_to(d)
            self._position(d)
            if d > DENSE and d % STRIDE and d != max_depth:
                continue
            # One query can take seconds this deep: it gets the time left, not more.
            limits = [] if self.timeout is None else [self.timeout]
            if deadline is not None:
                limits.append(deadline - time.perf_counter())
            if limits:
                self.solver.set(timeout=max(1, int(min(limits) * 1000)))
            r = self.solver.check()
            if progress is not None:
                progress(f"scc-induction: paths of {d} steps checked")
            if r == z3.unsat:
                self.dead_at = d
            elif r == z3.unknown:
                if deadline is not None and time.perf_counter() >= deadline:
                    return                    # out of time, not stuck: may be resumed
                self.failed = f"solver: {self.solver.reason_unknown()}"
            elif d >= self.next_cycle_check:
                self.next_cycle_check = 2 * d
                if self._repeats(self.solver.model()):
                    self.failed = ("a fair automaton SCC has a cycle through states that "
                                   "satisfy the invariant")


def frozen_counters(kill: _Kill, deadline: float | None) -> frozenset[int]:
    """Variables that are constant from some point of every run staying in ``kill``'s SCC
    (module docstring, (d)): each never changes one way on a path of ``1 + MONOTONE_AFTER``
    steps in the SCC, given the ones found before it constant."""
    enc = kill.enc
    frozen: frozenset[int] = frozenset()
    candidates = [k for k, v in enumerate(enc.system.variables) if v.size > FREEZE_ABOVE]
    if not candidates:
        return frozen                   # no probe to build (four steps of the product)
    while True:
        probe = _Kill(enc, kill.aut, kill.comp, kill.avoid, kill.inv, kill.timeout, frozen)
        probe.path.extend_to(1 + MONOTONE_AFTER)
        for i in range(1, 2 + MONOTONE_AFTER):
            probe._position(i)
        s0, s1 = probe.path.states[0], probe.path.states[1]
        found = set()
        for k in candidates:
            if k in frozen:
                continue
            if deadline is not None and time.perf_counter() > deadline:
                return frozen
            a, b = s0.ctrs[k], s1.ctrs[k]
            if any(probe.solver.check(wrong) == z3.unsat
                   for wrong in (z3.ULT(b, a), z3.ULT(a, b))):
                found.add(k)
        if not found:
            return frozen
        frozen |= found


class SccInduction:
    """SCC induction for one (encoding, formula, avoid), resumable with more depth."""

    def __init__(self, enc: Encoding, formula: L.Formula, avoid: frozenset[str],
                 strengthen: bool | str, timeout: float | None = None,
                 deadline: float | None = None) -> None:
        """``strengthen``: False (no invariant), ``"cartesian"`` (the per-location invariant
        of :mod:`.cartesian` alone), True (that and Houdini's clauses)."""
        aut = translate(L.Not(formula), frozenset(enc.events),
                        deadline_check(deadline, "translating the spec into an automaton"))
        fair = fair_sccs(aut)
        qbits = max(1, aut.size.bit_length())
        # without an invariant and without avoided events (which may leave a state no next
        # event), a universal SCC cannot die: say so at once
        self.hopeless = not strengthen and not avoid and any(universal(aut, c) for c in fair)
        inv: list[z3.BoolRef] = []
        self.without = ""          # why this attempt has nothing to try
        if self.hopeless:
            self.without = "a fair automaton SCC accepts every continuation: only an " \
                "invariant can exclude it"
        if strengthen and fair:
            got = cartesian.invariant(enc, aut, avoid, enc.state("?h1"),
                                      z3.BitVec("?hq1", qbits, enc.ctx), deadline)
            inv = got or []
            if got is None and strengthen == "cartesian":
                self.without = "no per-location invariant (scripts, data atoms or time)"
            if strengthen is True:
                inv = inv + product_invariant(enc, aut, avoid, qbits, timeout=timeout,
                                              deadline=deadline, assume=inv)
        self.kills = [] if self.without else [_Kill(enc, aut, comp, avoid, inv, timeout)
                                              for comp in fair]

    @property
    def can_go_deeper(self) -> bool:
        """No SCC has failed for good (a pumpable cycle, a solver unknown): more depth or more
        time may still prove the spec."""
        return not any(k.failed for k in self.kills)

    def attempt(self, max_depth: int, deadline: float | None = None,
                progress: Callable[[str], None] | None = None, freeze: bool = True) -> Proof:
        """Proved when every fair SCC dies within ``max_depth`` steps; else why not (yet).
        ``freeze``: at ``max_depth`` without a cycle, look for counters to freeze (not for a
        shallow first look, which is not evidence of long paths)."""
        if self.without:
            return Proof(None, "scc-induction", 0, self.without)
        for n, k in enumerate(self.kills):
            k.advance(max_depth, deadline, progress)
            if freeze and k.dead_at is None and k.failed is None \
                    and k.path.length >= max_depth and not k.tried_freezing:
                # long paths, no cycle: a counter's range? run on with counters frozen
                k.tried_freezing = True
                frozen = frozen_counters(k, deadline)
                if frozen:
                    if progress is not None:
                        names = [k.enc.system.variables[v].name for v in sorted(frozen)]
                        progress(f"scc-induction: eventually constant: {', '.join(names)}")
                    k = self.kills[n] = _Kill(k.enc, k.aut, k.comp, k.avoid, k.inv,
                                              k.timeout, frozen)
                    k.advance(max_depth, deadline, progress)
            if k.failed is not None:
                return Proof(None, "scc-induction", k.path.length, k.failed)
            if k.dead_at is None:
                why = ("time limit reached" if k.path.length < max_depth else
                       f"a fair automaton SCC admits paths of {max_depth} steps")
                return Proof(None, "scc-induction", k.path.length, why)
        return Proof(True, "scc-induction", max((k.dead_at for k in self.kills), default=0))
