"""The script steps of a system's transitions (:class:`smtbt.script.effects.Effect`) as Z3
terms, where that is exact, and a clear refusal naming the construct where it is not (the
engine then answers UNKNOWN with it; ``auto`` decides with the explicit engine).

Exact here: variables of type ``bool``, ``int`` and ``enum``; integer and ``true``/``false``
literals, enum names; ``+ - *``, prefix ``-`` and ``!``, comparisons (chains too), ``&& ||``,
``?:``; statements ``name := e``, ``name = e``, ``name += e`` ``-=`` ``*=``; SetBlackboard with
a literal or a copy. BT.CPP computes every operator in double; on integers whose magnitude
stays below 2^53 double arithmetic is integer arithmetic and ``==`` within float's epsilon is
``==``, so 64-bit integer terms are exact once every subterm's interval is within 2^53 (else
refused). The kinds (an int entry's int64, an operator's double) are static, so BT.CPP's casts
become side conditions: ``cast<bool>`` of an int is an error unless 0 or 1, of a double an
error when negative; copying a value into an int entry is exact (it is integral).

Refused, by name: strings (variables, literals, ``..``), doubles (``1.5``), ``/`` and
``/=``, ``& | ^ ~``, an assignment inside an expression, ``code=""``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import z3

from ...script import ast as A
from ...script.domains import Declared
from ...script.effects import (CONDITION, DOMAIN, ERROR, FALSE, MATCH, SET, TRUE, UNSET, UPDATED,
                               Effect)
from ...script.values import Fault, from_string
from ...system import System

W = 64
LIMIT = 2 ** 53 - 1


class Refused(Exception):
    """A construct the symbolic engine does not encode exactly."""


@dataclass(frozen=True)
class V:
    """A value: its kind (``int`` or ``double``), term, interval, and when it throws."""

    kind: str
    term: z3.BitVecRef
    lo: int
    hi: int
    err: z3.BoolRef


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
    spec's data atoms read, ``Effect.tick_end``; None where it is the new one)."""
    steps = _Steps(effect, ctx, start)
    guard, env = steps.run()

    def cut(index):
        return {i: z3.Extract(widths[i] - 1, 0, index[name]) for name, i, _ in effect.vars}
    return guard, cut(env), None if steps.ended is None else cut(steps.ended)


class _Steps:
    def __init__(self, effect: Effect, ctx: z3.Context, start: dict[int, z3.BitVecRef]):
        self.effect, self.ctx = effect, ctx
        self.enums = dict(effect.enums)
        self.decl: dict[str, Declared] = {n: d for n, _, d in effect.vars}
        # the variables' values (not indices), and their intervals
        self.env: dict[str, z3.BitVecRef] = {}
        self.start_index: dict[str, z3.BitVecRef] = {}
        self.strings: set[str] = set()   # encoded by index: a Switch's match reads them
        for name, i, d in effect.vars:
            if d.type == "string":
                self.strings.add(name)
            if d.unset:
                raise Refused(f"the inferred variable {name!r} (it may be unset)")
            if d.type == "queue":
                raise Refused(f"the queue variable {name!r}")
            idx = z3.ZeroExt(W - start[i].size(), start[i])
            self.start_index[name] = idx
            self.env[name] = idx + self.c(self._lo(d))

    def c(self, n: int) -> z3.BitVecRef:
        return z3.BitVecVal(n, W, self.ctx)

    def f(self) -> z3.BoolRef:
        return z3.BoolVal(False, self.ctx)

    @staticmethod
    def _lo(d: Declared) -> int:
        return int(d.values[0]) if d.type == "int" else 0

    def _range(self, d: Declared) -> tuple[int, int]:
        lo = self._lo(d)
        return lo, lo + d.size - 1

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
            if kind == MATCH:
                key, values = payload
                d = self.decl[key]
                err = self.f()
                truth = z3.Or([self.env[key] == self.c(self._lo(d) + d.index(v))
                               for v in values] or [self.f()])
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
            written = [n for n in self.env if not z3.eq(self.env[n], before[n])]
            out_of = z3.Or([self._outside(n) for n in written] or [self.f()])
            for n in written:
                lo, _ = self._range(self.decl[n])
                index[n] = z3.If(self._outside(n), index[n], self.env[n] - self.c(lo))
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

    def _outside(self, name: str) -> z3.BoolRef:
        lo, hi = self._range(self.decl[name])
        v = self.env[name]
        return z3.Or(v < self.c(lo), v > self.c(hi))

    def _script(self, script: A.Script, condition: bool):
        err = self.f()
        last = None
        for st in script.statements:
            before = dict(self.env)
            if isinstance(st, A.Assign):
                new, e = self._assign(st)
                # the value of an assignment is the entry's: an int (every entry here is)
                last = V("int", new.term, new.lo, new.hi, e)
            else:
                last = self.value(st)
                new, e = None, last.err
            stop = z3.Or(err, e)
            if new is not None:     # a throwing statement leaves the entry as it was
                name = st.target.name.lstrip("@")
                self.env[name] = z3.If(stop, before[name], new.term)
                self.wrote[name] = z3.Or(self.wrote.get(name, self.f()), z3.Not(stop))
            err = stop
        truth = None
        if condition:
            truth, e = self._to_bool(last)
            err = z3.Or(err, e)
        return err, truth

    def _assign(self, st: A.Assign) -> tuple[V, z3.BoolRef]:
        if not isinstance(st.target, A.Name):
            raise Refused("an assignment to an expression")
        name = st.target.name.lstrip("@")
        if name not in self.decl:
            raise Refused(f"the variable {name!r}")
        if name in self.strings:
            raise Refused(f"the string variable {name!r}")
        value = self.value(st.value)
        if st.op in (":=", "="):
            return value, value.err
        if st.op == "/=":
            raise Refused("'/='")
        lo, hi = self._range(self.decl[name])
        cur = V("int", self.env[name], lo, hi, self.f())
        return self._arith(st.op[0], cur, value), value.err

    def _set(self, payload: tuple[str, str]) -> z3.BoolRef:
        value, key = payload
        dst = self.decl[key]
        if key in self.strings or value.strip("{}@") in self.strings:
            raise Refused(f"the string variable {key if key in self.strings else value!r}")
        if value.startswith("{") and value.endswith("}"):
            src = value[1:-1].lstrip("@")
            if self.decl[src].cpp_type != dst.cpp_type:
                return z3.BoolVal(True, self.ctx)
            self.env[key] = self.env[src]
            self.wrote[key] = z3.BoolVal(True, self.ctx)
            return self.f()
        try:
            new = from_string(dst.cpp_type, value)
        except Fault:
            return z3.BoolVal(True, self.ctx)
        if abs(int(new)) > LIMIT:
            raise Refused("a value beyond 2^53")
        self.env[key] = self.c(int(new))
        self.wrote[key] = z3.BoolVal(True, self.ctx)
        return self.f()

    # -- expressions --------------------------------------------------------------------------
    def value(self, e: A.Expr) -> V:
        if isinstance(e, A.Literal):
            if isinstance(e.value, str):
                raise Refused(f"the string literal {e.value!r}")
            if isinstance(e.value, float):
                raise Refused(f"the double {e.value!r}")
            if abs(e.value) > LIMIT:
                raise Refused("an integer beyond 2^53")
            return V("int", self.c(e.value), e.value, e.value, self.f())
        if isinstance(e, A.Name):
            if e.name in self.enums:
                n = self.enums[e.name]
                return V("double", self.c(n), n, n, self.f())
            name = e.name.lstrip("@")
            if name not in self.decl:
                raise Refused(f"the variable {name!r}")
            if name in self.strings:
                raise Refused(f"the string variable {name!r}")
            lo, hi = self._range(self.decl[name])
            return V("int", self.env[name], lo, hi, self.f())
        if isinstance(e, A.Unary):
            v = self.value(e.operand)
            if e.op == "-":
                return self._checked(V("double", -v.term, -v.hi, -v.lo, v.err))
            if e.op == "!":
                return V("double", z3.If(v.term == self.c(0), self.c(1), self.c(0)), 0, 1,
                         v.err)
            raise Refused(f"'{e.op}'")
        if isinstance(e, A.Binary):
            a, b = self.value(e.left), self.value(e.right)
            if e.op in ("+", "-", "*"):
                return self._arith(e.op, a, b)
            if e.op in ("&&", "||"):
                ta, ea = self._to_bool(a)
                tb, eb = self._to_bool(b)
                t = z3.And(ta, tb) if e.op == "&&" else z3.Or(ta, tb)
                return V("double", z3.If(t, self.c(1), self.c(0)), 0, 1,
                         z3.Or(a.err, b.err, ea, eb))
            raise Refused(f"'{e.op}'")
        if isinstance(e, A.Compare):
            return self._compare(e)
        if isinstance(e, A.Conditional):
            cond = self.value(e.cond)
            then, other = self.value(e.then), self.value(e.else_)
            if then.kind != other.kind:
                raise Refused("'?:' with branches of two kinds")
            pick = cond.term != self.c(0)
            return V(then.kind, z3.If(pick, then.term, other.term), min(then.lo, other.lo),
                     max(then.hi, other.hi),
                     z3.Or(cond.err, z3.If(pick, then.err, other.err)))
        raise Refused("an assignment inside an expression")

    def _arith(self, op: str, a: V, b: V) -> V:
        if op == "+":
            t, lo, hi = a.term + b.term, a.lo + b.lo, a.hi + b.hi
        elif op == "-":
            t, lo, hi = a.term - b.term, a.lo - b.hi, a.hi - b.lo
        else:
            corners = [a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi]
            t, lo, hi = a.term * b.term, min(corners), max(corners)
        return self._checked(V("double", t, lo, hi, z3.Or(a.err, b.err)))

    @staticmethod
    def _checked(v: V) -> V:
        if v.lo < -LIMIT or v.hi > LIMIT:
            raise Refused("arithmetic that may pass 2^53 (doubles are not exact there)")
        return v

    def _compare(self, e: A.Compare) -> V:
        """A chain stops at the first false pair; its later operands are not evaluated (no
        assignment can hide in them here, so only their errors are skipped)."""
        vals = [self.value(o) for o in e.operands]
        ops = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b,
               "<": lambda a, b: a < b, "<=": lambda a, b: a <= b,
               ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}
        err, holds = vals[0].err, z3.BoolVal(True, self.ctx)
        for op, (a, b) in zip(e.ops, zip(vals, vals[1:])):
            err = z3.Or(err, z3.And(holds, b.err))
            holds = z3.And(holds, ops[op](a.term, b.term))
        return V("double", z3.If(holds, self.c(1), self.c(0)), 0, 1, err)

    def _to_bool(self, v: V) -> tuple[z3.BoolRef, z3.BoolRef]:
        """``cast<bool>``: (truth, error) of an int (0 / 1, else it throws) or a double
        (negative throws)."""
        if v.kind == "int":
            bad = z3.And(v.term != self.c(0), v.term != self.c(1))
            return v.term == self.c(1), z3.Or(v.err, bad)
        return v.term != self.c(0), z3.Or(v.err, v.term < self.c(0))
