"""The symbolic transition relation of a :class:`~smtbt.system.System`, as Z3 terms.

This module reads the one compiled system (its guarded transitions, sets, counters, targets,
``ends_tick``, ``init`` and ``volatile``) and writes it as constraints between two copies of
the state vector; it never looks at the tree. The state is the tuple of
:mod:`smtbt.explore`: the program counter, the conditions, the finite-domain variables and the
last event, here a small bit-vector each (conditions are Booleans), so Z3's finite-domain
solver (``QF_FD``) bit-blasts the whole model to SAT.

One step ``s -> s'`` chooses one transition ``t`` (a Boolean ``x_t`` per transition, exactly one
true: transitions of different sources or events exclude each other by the values they fix,
those sharing both by an explicit at-most-one); :mod:`.relation` writes it, each distinct atom,
guard and effect once. Exactly as in
:meth:`smtbt.explore.Stepper.successors`, the volatile conditions take
fresh input values first when the step starts a tick that is not the first (the location
starts a tick and some event has happened), and the guard of ``t`` reads those values.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import z3

# Ctrl-C is the caller's: with Z3's own handler (``ctrl_c``, on by default) a SIGINT during a
# query cancels it and the query returns ``unknown``, so Python never sees the interrupt and
# the engine goes on with its next method (a lost Ctrl-C, found by tests/unit/test_limits.py). Off,
# the interrupt is raised as KeyboardInterrupt when the query returns; every query is short or
# bounded by the time left.
z3.set_param("ctrl_c", False)

from ...memo import Memo
from ...system import System, Transition
from . import relation, scripts, starts, terms

NO_EVENT_NAME = "<none>"
# listed initial states beyond which their disjunction costs more than the predicate's fresh
# constants (65,536 of them: 21 s where the predicate takes 0.5 s, scripts/bench_blackboard.py)
LISTED_INIT = 256


class Template:
    """A term over placeholder constants, instantiated by one ``Z3_substitute`` call.

    ``z3.substitute`` checks the sort of every pair in Python; the placeholders and their
    replacements are built to match, so this calls the C API directly.
    """

    __slots__ = ("body", "params", "_from", "ctx")

    def __init__(self, params: list[z3.ExprRef], body: z3.ExprRef) -> None:
        self.body = body
        self.params = params
        self.ctx = body.ctx
        self._from = (z3.Ast * len(params))(*[p.as_ast() for p in params])

    def __call__(self, args: list[z3.ExprRef]) -> z3.BoolRef:
        n = len(self.params)
        if len(args) != n:
            raise ValueError(f"template of {n} parameters applied to {len(args)}")
        to = (z3.Ast * n)(*[a.as_ast() for a in args])
        ast = z3.Z3_substitute(self.ctx.ref(), self.body.as_ast(), n, self._from, to)
        return z3.BoolRef(ast, self.ctx)


and_all, or_any, at_most_one = terms.and_all, terms.or_any, terms.at_most_one


def width(values: int) -> int:
    """Bits for a bit-vector holding ``0 .. values-1`` (at least one)."""
    return max(1, (values - 1).bit_length())


@dataclass(frozen=True)
class StateVars:
    """One copy of the state vector."""

    pc: z3.BitVecRef
    conds: tuple[z3.BoolRef, ...]
    ctrs: tuple[z3.BitVecRef, ...]
    ev: z3.BitVecRef

    def all(self) -> list[z3.ExprRef]:
        return [self.pc, *self.conds, *self.ctrs, self.ev]


@dataclass(frozen=True)
class StepVars:
    """The choices one step makes: which transition, and the volatile inputs."""

    choice: tuple[z3.BoolRef, ...]     # per ``System.transitions``
    inputs: tuple[z3.BoolRef, ...]     # per ``System.volatile``
    aux: tuple[z3.BoolRef, ...] = ()   # the step's indicators (:class:`.relation.Plan`)

    def all(self) -> list[z3.BoolRef]:
        return [*self.choice, *self.inputs, *self.aux]


_COMPARE = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": z3.ULT, "<=": z3.ULE,
            ">": z3.UGT, ">=": z3.UGE}     # a test over a variable (unsigned bit-vectors)


class Encoding:
    """Z3 terms for the state, the initial condition, one step, and the LTL atoms."""

    def __init__(self, system: System, ctx: z3.Context | None = None) -> None:
        self.system = system
        self.ctx = ctx or z3.main_ctx()
        self.memo = Memo()     # invariants proved on this encoding (:mod:`.invariants`)
        self.events = system.events
        self.emitted = system.emitted    # a property over every transition: read it once
        self.emitted_sorted = tuple(sorted(self.emitted))
        self.event_index = {e: i for i, e in enumerate(self.events)}
        self.no_event = len(self.events)           # the event value of the initial state
        self.pc_bits = width(len(system.locations))
        self.var_bits = tuple(width(v.size) for v in system.variables)
        self.ev_bits = width(len(self.events) + 1)
        self.cond_index = {c: i for i, c in enumerate(system.conditions)}
        self.volatile_index = tuple(self.cond_index[c] for c in system.volatile)
        self.transitions: tuple[Transition, ...] = system.transitions
        self.starts = tuple(loc.index for loc in system.locations if loc.tick_start)
        # Two transitions that differ in source or event exclude each other through pc and the
        # event of the next state; those that share both (btcpp: guards on node variables,
        # environment choices) need an explicit at-most-one, or their updates would combine.
        groups: dict[tuple[int, str], list[int]] = {}
        for i, t in enumerate(self.transitions):
            groups.setdefault((t.source, t.event), []).append(i)
        self.shared = tuple(tuple(g) for g in groups.values() if len(g) > 1)
        self._templates: dict[object, Template] = {}
        self._pcs: dict[int, z3.ExprRef] = {}
        self._evs: dict[int, z3.ExprRef] = {}
        self._vals: dict[tuple[int, int], z3.ExprRef] = {}
        # the check under way's time limit (:func:`.proof.deadline_check`), called while the
        # step is built: Z3's Python API costs tens of microseconds an operator, and a step
        # over 549 transitions with scripts took 5.6 s, where no solver call can interrupt it
        self.check: Callable[[], None] | None = None
        # whether :meth:`init` has fresh start constants (an existential initial condition,
        # which Spacer refuses: k-liveness is then not tried); known once init was built
        self.open_init = False

    # -- variables -------------------------------------------------------------------------
    def state(self, tag: str) -> StateVars:
        c = self.ctx
        return StateVars(
            z3.BitVec(f"pc@{tag}", self.pc_bits, c),
            tuple(z3.Bool(f"{n}@{tag}", c) for n in self.system.conditions),
            tuple(z3.BitVec(f"{v.name}@{tag}", w, c)
                  for v, w in zip(self.system.variables, self.var_bits)),
            z3.BitVec(f"ev@{tag}", self.ev_bits, c))

    def step_vars(self, tag: str) -> StepVars:
        c = self.ctx
        return StepVars(tuple(terms.const_bool(c, f"x{i}@{tag}")
                              for i in range(len(self.transitions))),
                        tuple(terms.const_bool(c, f"in_{v}@{tag}") for v in self.system.volatile),
                        tuple(terms.const_bool(c, f"a{i}@{tag}")
                              for i in range(relation.plan(self).size))
                        if len(self.transitions) >= relation.INDICATORS_FROM else ())

    # The constants are made once per encoding: a step's terms name the same few values
    # thousands of times, and each z3 constant is a call into Z3 and a Python object.
    def pc_val(self, pc: int) -> z3.ExprRef:
        got = self._pcs.get(pc)
        if got is None:
            got = self._pcs[pc] = z3.BitVecVal(pc, self.pc_bits, self.ctx)
        return got

    def ev_val(self, ev: int) -> z3.ExprRef:
        got = self._evs.get(ev)
        if got is None:
            got = self._evs[ev] = z3.BitVecVal(ev, self.ev_bits, self.ctx)
        return got

    def var_val(self, k: int, n: int) -> z3.ExprRef:
        got = self._vals.get((k, n))
        if got is None:
            got = self._vals[k, n] = z3.BitVecVal(n, self.var_bits[k], self.ctx)
        return got

    def lt(self, a: z3.ExprRef, b: z3.ExprRef) -> z3.BoolRef:
        return z3.ULT(a, b)

    def compare(self, a: z3.ExprRef, op: str, b: z3.ExprRef) -> z3.BoolRef:
        return _COMPARE[op](a, b)

    def le(self, a: z3.ExprRef, b: z3.ExprRef) -> z3.BoolRef:
        return z3.ULE(a, b)

    # -- constraints -----------------------------------------------------------------------
    def init(self, s: StateVars) -> list[z3.BoolRef]:
        """The initial states: a start location and values, no event, conditions as ``init``.

        With a blackboard they are the predicate of :mod:`.starts` (``System.start``) where
        it is closed (over the state alone, as Spacer needs), where the list
        ``System.initial`` is not made (too many start valuations) or is longer than
        :data:`LISTED_INIT`; else the list's disjunction (a predicate with fresh start
        constants leaves k-liveness out: Spacer refuses them)."""
        out = [s.ev == self.ev_val(self.no_event)]
        pred = None
        if self.system.start is not None:
            tag = str(s.pc).partition("@")[2]
            try:
                pred = starts.initial(self.system.start, self.ctx, s.pc, s.ctrs, self.pc_val,
                                      self.var_bits, tag)
            except scripts.Refused:         # (only where listed: :func:`.scripts.refusal`)
                pred = None
            if pred is not None and self.system.listed and not pred.closed and \
                    len(self.system.initial) <= LISTED_INIT:
                pred = None
        self.open_init = pred is not None and not pred.closed
        if pred is not None:
            out += pred.constraints
        else:
            options = [and_all(self.ctx, [s.pc == self.pc_val(pc)]
                               + [x == self.var_val(k, v)
                                  for k, (x, v) in enumerate(zip(s.ctrs, vals))])
                       for pc, vals in self.system.initial]
            out.append(or_any(self.ctx, options))
        for var, value in zip(s.conds, self.system.init):
            if value is not None:
                out.append(var if value else z3.Not(var))
        return out

    def domain(self, s: StateVars) -> list[z3.BoolRef]:
        """Range constraints every reachable state meets (for induction, not needed in BMC)."""
        out = [self.le(s.pc, self.pc_val(len(self.system.locations) - 1)),
               self.le(s.ev, self.ev_val(self.no_event))]
        out += [self.le(n, self.var_val(k, v.size - 1))
                for k, (n, v) in enumerate(zip(s.ctrs, self.system.variables))]
        return out

    def started(self, s: StateVars) -> z3.BoolRef:
        """``s`` is a position: some event has happened."""
        return s.ev != self.ev_val(self.no_event)

    def step(self, s: StateVars, t: StateVars, v: StepVars,
             first: bool | None = None) -> list[z3.BoolRef]:
        """Constraints for one step ``s -> t`` with choices ``v`` (:func:`.relation.step`).

        ``first`` is True when ``s`` is known to be the initial state (no volatile re-choice),
        False when it is known not to be, None when the step must decide it from ``s``.
        """
        return relation.step(self, s, t, v, first)

    # -- templates: build a constraint once, instantiate it per step by substitution --------
    def step_at(self, s: StateVars, t: StateVars, v: StepVars,
                first: bool | None = None) -> z3.BoolRef:
        """:meth:`step` as one term, instantiated from a cached template.

        Building terms through Z3's Python API costs tens of microseconds per operator; one
        ``substitute`` call per step is an order of magnitude cheaper than rebuilding the step.
        """
        key = first if self.volatile_index else "any"   # without volatiles all steps agree
        tpl = self._templates.get(key)
        if tpl is None:
            a, b, x = self.state("?a"), self.state("?b"), self.step_vars("?x")
            body = and_all(self.ctx, self.step(a, b, x, first))
            tpl = self._templates[key] = Template(a.all() + b.all() + x.all(), body)
        return tpl(s.all() + t.all() + v.all())

    def equal(self, s: StateVars, t: StateVars) -> z3.BoolRef:
        return z3.And(*[a == b for a, b in zip(s.all(), t.all())])

    def equal_at(self, s: StateVars, t: StateVars) -> z3.BoolRef:
        """:meth:`equal`, instantiated from a cached template."""
        tpl = self._templates.get("eq")
        if tpl is None:
            a, b = self.state("?a"), self.state("?b")
            tpl = self._templates["eq"] = Template(a.all() + b.all(), self.equal(a, b))
        return tpl(s.all() + t.all())

    def atom(self, name: str, s: StateVars) -> z3.BoolRef:
        """An LTL atom at the position whose state is ``s``: the event, or a condition after it."""
        if name in self.cond_index:
            return s.conds[self.cond_index[name]]
        if name in self.event_index and name in self.emitted:
            return s.ev == self.ev_val(self.event_index[name])
        return z3.BoolVal(False, self.ctx)   # an event no transition emits

    def avoid(self, s: StateVars, events: frozenset[str]) -> list[z3.BoolRef]:
        return [s.ev != self.ev_val(self.event_index[e]) for e in sorted(events)
                if e in self.event_index and e in self.emitted]


def encoding(system: System) -> Encoding:
    """The (cached) encoding of a system: the synthesizer checks one system many times."""
    return system.memo.get("z3_encoding", lambda: Encoding(system))
