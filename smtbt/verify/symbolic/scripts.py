"""The script steps of a system's transitions (:class:`smtbt.script.effects.Effect`) as Z3
terms, where that is exact, and a clear refusal naming the construct where it is not (the
engine then answers UNKNOWN with it; ``auto`` decides with the explicit engine).

Exact here: variables of type ``bool``, ``int``, ``enum``, ``string`` (a declared set of
strings: :mod:`.strings`, a table of concrete cases) and ``queue`` (a table of sequences; a
Loop's pop); integer, ``true``/``false`` and string
literals, enum names; ``+ - *``, prefix ``-`` and ``!``, comparisons (chains too), ``&& ||``,
``?:``, ``+`` and ``..`` of two strings; statements ``name := e``, ``name = e``, ``name += e``
``-=`` ``*=``; SetBlackboard with a literal or a copy; a Switch's case. BT.CPP computes every
operator in double; on integers whose magnitude stays below 2^53 double arithmetic is integer
arithmetic and ``==`` within float's epsilon is ``==``, so 64-bit integer terms are exact once
every subterm's interval is within 2^53 (else refused). The kinds (an int entry's int64, an
operator's double, a string) are static, so BT.CPP's casts and throws become side conditions:
``cast<bool>`` of an int is an error unless 0 or 1, of a double an error when negative, of a
string always; an operator other than ``+``/``..`` on a string throws; copying a value into an
int entry is exact (it is integral).

Refused, by name: doubles (``1.5``), ``/`` and ``/=``, ``& | ^ ~``, ``..`` with a number
side, an assignment inside an expression, ``code=""``, arithmetic on an inferred number.
An inferred variable (maybe no entry yet) is a case table with the no-entry case
(:data:`.strings.ABSENT`).
"""

from __future__ import annotations

from typing import Callable

import z3

from ...script import ast as A
from ...script.domains import Declared
from ...script.effects import (CONDITION, DOMAIN, ERROR, MATCH, POP, SET, TRUE, UNSET, UPDATED,
                               Effect)
from ...script.values import Fault, from_string
from ...system import System
from . import strings as T
from .expressions import LIMIT, W, Expressions, V
from .strings import Refused, S

__all__ = ["LIMIT", "W", "Refused", "V", "encode", "encode_ended", "refusal"]


def refusal(system: System, check: Callable[[], None] | None = None) -> str | None:
    """Why the symbolic engine cannot encode the system's scripts, or None. ``check`` (the
    caller's time limit) is called before each distinct script: encoding them is Python work
    (2.7 s on 549 script transitions) that stops only by raising."""
    effects = [(tr.script, "a script") for tr in system.transitions if tr.script is not None]
    effects += [(e, f"the data atom {name}") for name, e in system.derived]
    if system.start is not None and not system.listed:   # the initial states' predicate
        effects += [(p.script, "a script before the first event") for p in system.start.paths
                    if p.script is not None]
    if not effects:                  # a Z3 context costs milliseconds: none without scripts
        return None
    ctx = z3.Context()
    seen: set = set()
    for effect, where in effects:
        key = (_encoded_steps(effect), effect.vars, effect.enums)
        if key in seen:
            continue
        seen.add(key)
        if check is not None:
            check()
        try:
            _Steps(effect, ctx, {i: z3.BitVec(f"v{i}", 32, ctx) for _, i, _ in effect.vars}).run()
        except Refused as e:
            return (f"the symbolic engine does not encode {e} in {where} exactly: use "
                    f"--engine explicit")
    return None


def _encoded_steps(effect: Effect) -> tuple:
    """The (kind, payload) of the steps :class:`_Steps` reads, up to the one it stops at:
    what a refusal can name. Many transitions share them (the outcomes of one path's steps),
    so :func:`refusal` reads each once."""
    read = []
    for kind, payload, want in effect.steps:
        read.append((kind, payload))
        if kind == UNSET or want in (ERROR, DOMAIN):
            break
    return tuple(read)


def encode(effect: Effect, ctx: z3.Context, start: dict[int, z3.BitVecRef],
           widths: dict[int, int]) -> tuple[z3.BoolRef, dict[int, z3.BitVecRef]]:
    """(guard, new index per variable) of ``effect`` over the start indices ``start``."""
    guard, out, _ = encode_ended(effect, ctx, start, widths)
    return guard, out


def encode_ended(effect: Effect, ctx: z3.Context, start: dict[int, z3.BitVecRef],
                 widths: dict[int, int]) -> tuple[z3.BoolRef, dict[int, z3.BitVecRef],
                                                  dict[int, z3.BitVecRef] | None]:
    """:func:`encode`, and the index per variable at the end of the event's tick (what a
    spec's data atoms read, ``Effect.tick_end``; None where it is the new one).

    Cached per start terms, in a table shared by equal effects: the step is built twice (the
    first step's and the others'), and many transitions share one path's steps; a string or
    queue variable's case tables make building them cost (2 s for 160 transitions over a
    queue of 85 values, built once now)."""
    key = (effect, id(ctx), tuple((i, start[i].get_id()) for i in effect.indices),
           tuple(widths[i] for i in effect.indices))
    got = _ENCODED.get(key)
    if got is None:
        steps = _Steps(effect, ctx, start)
        guard, env = steps.run()

        def cut(index):
            return {i: z3.Extract(widths[i] - 1, 0, index[name]) for name, i, _ in effect.vars}
        got = guard, cut(env), None if steps.ended is None else cut(steps.ended)
        if len(_ENCODED) >= _ENCODED_MAX:
            _ENCODED.clear()
        _ENCODED[key] = (got, ctx)      # (the context kept alive with its terms)
        return got
    return got[0]


_ENCODED: dict = {}
_ENCODED_MAX = 20_000


class _Steps(Expressions):
    """The steps of one effect, in order: the guard and the values they leave."""

    def __init__(self, effect: Effect, ctx: z3.Context, start: dict[int, z3.BitVecRef]):
        self.effect, self.ctx = effect, ctx
        self.enums = dict(effect.enums)
        self.decl: dict[str, Declared] = {n: d for n, _, d in effect.vars}
        # the variables' values (not indices): a term (numbers) or a case table (strings)
        self.env: dict[str, z3.BitVecRef | S] = {}
        self.start_index: dict[str, z3.BitVecRef] = {}
        self.strings: set[str] = set()
        self.inferred: set[str] = set()   # maybe no entry: a table with ABSENT, untyped
        for name, i, d in effect.vars:
            idx = z3.ZeroExt(W - start[i].size(), start[i])
            self.start_index[name] = idx
            if d.unset:                          # index len(values): no entry yet
                self.strings.add(name)
                self.inferred.add(name)
                self.env[name] = T.of_index(start[i], tuple(d.values) + (T.ABSENT,), ctx)
            elif d.type == "double":             # declared doubles: not encoded (yet)
                raise Refused(f"the double variable {name!r}")
            elif d.type in ("string", "queue"):  # a queue's cases are tuples
                self.strings.add(name)
                self.env[name] = T.of_index(start[i], d.values, ctx)
            else:
                self.env[name] = idx + self.c(self._lo(d))

    # -- the steps ----------------------------------------------------------------------------
    def run(self) -> tuple[z3.BoolRef, dict[str, z3.BitVecRef]]:
        """The guard (every step has the outcome the path took) and the final values, as
        domain indices of width W (a value outside the domain keeps its old index)."""
        guard = []
        index = dict(self.start_index)
        kept = None                 # the indices after the first ``upto`` steps
        self.ended = None           # ... after the first ``tick_end`` steps
        for n, (kind, payload, want) in enumerate(self.effect.steps):
            if n == self.effect.upto:
                kept = dict(index)
            if n == self.effect.tick_end:
                self.ended = dict(index)
            if payload is None:
                raise Refused('code=""')
            before = dict(self.env)
            self.wrote: dict[str, z3.BoolRef] = {}     # entries the step writes, and when
            if kind == UNSET:          # always leaves the domain: the step's one outcome
                guard.append(z3.BoolVal(want == DOMAIN, self.ctx))
                break
            if kind == MATCH:          # the Switch's variable is a string variable
                key, values = payload
                self._declared(key)
                err = self.f()
                truth = z3.Or([c for c, v in self.env[key].cases if v in values]
                              or [self.f()])
            elif kind == POP:
                err, truth = self.f(), self._pop(*payload)
            elif kind == UPDATED:          # the node's bit, which it clears
                bit, _ = payload
                err, truth = self.f(), self.env[bit] == self.c(1)
                self.env[bit] = self.c(0)
            elif kind == SET:
                err, truth = self._set(payload), None
            else:
                err, truth = self._script(payload, kind == CONDITION)
            for bit, key in self.effect.watch:   # a write bumps the entry's sequence_id
                if key in self.wrote and bit in self.env:
                    self.env[bit] = z3.If(self.wrote[key], self.c(1), self.env[bit])
            written = [n for n in self.env if not _same(self.env[n], before[n])]
            outside = {n: self._index(n) for n in written}
            out_of = z3.Or([o for _, o in outside.values()] or [self.f()])
            for n, (new, o) in outside.items():
                index[n] = z3.If(o, index[n], new)
            if want == ERROR:
                guard.append(err)
            elif want == DOMAIN:
                guard.append(z3.And(z3.Not(err), out_of))
            else:
                ok = [z3.Not(err), z3.Not(out_of)]
                if truth is not None:
                    ok.append(truth if want == TRUE else z3.Not(truth))
                guard.append(z3.And(ok))
            if want in (ERROR, DOMAIN):
                break
        return z3.And(guard), kept if kept is not None else index

    def _index(self, name: str) -> tuple[z3.BitVecRef, z3.BoolRef]:
        """(the domain index of the variable's value, whether it is outside the domain)."""
        d, v = self.decl[name], self.env[name]
        if isinstance(v, S):
            return T.index_of(v, lambda x: d.unset_index if x is T.ABSENT else d.index(x), W,
                              self.ctx)
        lo, hi = self._range(d)
        return v - self.c(lo), z3.Or(v < self.c(lo), v > self.c(hi))

    def _script(self, script: A.Script, condition: bool):
        err = self.f()
        last = None
        for st in script.statements:
            before = dict(self.env)
            if isinstance(st, A.Assign):
                new, e = self._assign(st)
                if isinstance(new, S):
                    last = S(new.cases, e)
                else:   # the value of an assignment is the entry's: an int (every one here)
                    last = V("int", new.term, new.lo, new.hi, e)
            else:
                last = self.value(st)
                new, e = None, last.err
            stop = z3.Or(err, e)
            if new is not None:     # a throwing statement leaves the entry as it was
                name = st.target.name.lstrip("@")
                self.env[name] = _pick(stop, before[name], new)
                self.wrote[name] = z3.Or(self.wrote.get(name, self.f()), z3.Not(stop))
            err = stop
        truth = None
        if condition:
            truth, e = self._to_bool(last)
            err = z3.Or(err, e)
        return err, truth

    def _assign(self, st: A.Assign) -> tuple[V | S, z3.BoolRef]:
        """(the entry's new value, when the statement throws): ``ExprAssignment::evaluate``
        as :meth:`smtbt.script.evaluate._Run._assigned` and ``_updated`` do it, on entries
        that exist and hold a value of their declared kind."""
        if not isinstance(st.target, A.Name):
            raise Refused("an assignment to an expression")
        name = st.target.name.lstrip("@")
        if name not in self.decl:
            raise Refused(f"the variable {name!r}")
        d = self.decl[name]
        value = self.value(st.value)
        cur = self.env[name]
        if name in self.inferred:
            return self._assign_inferred(st.op, cur, value)
        if d.type == "queue" and not isinstance(value, S):    # (the compiler refuses it)
            raise Refused(f"the queue variable {name!r} assigned a number")
        if d.type == "string":              # an untyped entry holding a string
            if not isinstance(value, S):    # copyInto of a number into a string, or +=
                return cur, self.t()        # of a number to a string: both throw
            if st.op in (":=", "="):
                return value, value.err
            if st.op == "+=":               # to_string(dst) + value
                return T.concat(cur, value), value.err
            return cur, self.t()            # "Operator not supported for strings"
        if isinstance(value, S):            # into a typed entry (int, bool, enum)
            if st.op not in (":=", "="):    # += concatenates and cannot copy back; the
                return self._number(name), self.t()       # rest are not for strings
            cases, bad = T.per_case(value, lambda x: from_string(d.cpp_type, x), self.ctx)
            if d.type == "queue":           # SharedQueue<T>'s converter: a tuple
                return T.make(cases, self.f()), bad
            term, lo, hi = T.integer_term(cases, W, self.ctx)
            return V("int", term, lo, hi, self.f()), bad
        if st.op in (":=", "="):
            return value, value.err
        if st.op == "/=":
            raise Refused("'/='")
        return self._arith(st.op[0], self._number(name), value), value.err

    def _declared(self, name: str | None) -> None:
        if name in self.inferred:      # (inference admits scripts' literals and comparisons)
            raise Refused(f"the inferred variable {name!r} outside a script")

    def _assign_inferred(self, op: str, cur: S, value: V | S) -> tuple[S, z3.BoolRef]:
        """An assignment to an inferred variable (an untyped entry, maybe none yet) of a
        literal: each (entry, literal) pair by the evaluator itself (``:=`` creates the
        entry, ``=`` on none throws, a second kind converts or throws)."""
        if isinstance(value, S):
            literals = list(value.cases)
        else:
            term = z3.simplify(value.term)
            if not z3.is_bv_value(term):
                raise Refused("an inferred variable assigned an expression")
            literals = [(self.t(), term.as_signed_long())]
        out, bad = [], [value.err]
        for cc, dst in cur.cases:
            for vc, v in literals:
                both = z3.And(cc, vc)
                try:
                    out.append((both, T.assign(op, dst, v, self.enums)))
                except Fault:
                    bad.append(both)
        return T.make(out, self.f()), z3.Or(bad)

    def _pop(self, queue: str, value_key: str | None) -> z3.BoolRef:
        """A Loop's pop of a ``{q}`` queue (:func:`smtbt.script.effects.outcome_of`'s POP):
        whether the queue had an element; the queue loses its front in place (no write), and
        the element is written to ``value_key``."""
        self._declared(value_key)
        q = self.env[queue]
        full = [(c, v) for c, v in q.cases if v]
        popped = z3.Or([c for c, _ in full] or [self.f()])
        self.env[queue] = T.make([(c, v[1:]) for c, v in full]
                                 + [(c, v) for c, v in q.cases if not v], q.err)
        if value_key is not None:
            term = self.env[value_key]
            for c, v in full:
                term = T.ite(c, self.c(int(v[0])), term)
            self.env[value_key] = term
            self.wrote[value_key] = popped
        return popped

    def _set(self, payload: tuple[str, str]) -> z3.BoolRef:
        """SetBlackboard (:func:`smtbt.script.effects._set`): when it throws."""
        value, key = payload
        dst = self.decl[key]
        self._declared(key)
        if value.startswith("{") and value.endswith("}"):
            self._declared(value[1:-1].lstrip("@"))
        self.wrote[key] = self.t()
        if value.startswith("{") and value.endswith("}"):
            src = value[1:-1].lstrip("@")
            if key in self.strings:     # an untyped entry: a string empties it (AnyTypeAllowed's
                # converter), a number is stored as it is; either way outside the domain
                self.env[key] = T.make([], self.f())
                return self.f()
            if src in self.strings:     # a string into a typed entry: its converter
                cases, bad = T.per_case(self.env[src], lambda x: from_string(dst.cpp_type, x),
                                        self.ctx)
                self.env[key] = z3.If(bad, self.env[key], T.integer_term(cases, W, self.ctx)[0])
                return bad
            if self.decl[src].cpp_type != dst.cpp_type:
                del self.wrote[key]
                return self.t()
            self.env[key] = self.env[src]
            return self.f()
        if key in self.strings:
            self.env[key] = T.make([], self.f())
            return self.f()
        try:
            new = from_string(dst.cpp_type, value)
        except Fault:
            del self.wrote[key]
            return self.t()
        if abs(int(new)) > LIMIT:
            raise Refused("a value beyond 2^53")
        self.env[key] = self.c(int(new))
        return self.f()

def _same(a, b) -> bool:
    """Whether a step left a value as it was (the same term, or the same case table)."""
    if isinstance(a, S) or isinstance(b, S):
        return a is b
    return z3.eq(a, b)


def _pick(cond: z3.BoolRef, a, b):
    """``If(cond, a, b)`` of two values of one variable (terms, or case tables)."""
    if isinstance(a, S):
        return T.select(cond, a, b)
    return z3.If(cond, a, b.term)
