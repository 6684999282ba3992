"""The expressions of a script as Z3 terms (:mod:`.scripts` runs the statements and steps):
64-bit integer terms for numbers (:class:`V`, with the interval that keeps doubles exact) and
case tables for strings (:class:`.strings.S`), with BT.CPP's operators, comparisons and casts
as ``smtbt/script/evaluate.py`` has them (``docs/blackboard.md``, "Expressions, not values").
"""

from __future__ import annotations

from dataclasses import dataclass

import z3

from ...script import ast as A
from ...script.domains import Declared
from ...script.values import Fault, from_enum_or_string, to_bool, to_double
from . import strings as T
from .strings import Refused, S

W = 64
LIMIT = 2 ** 53 - 1


@dataclass(frozen=True)
class V:
    """A value: its kind (``int`` or ``double``), term, interval, and when it throws."""

    kind: str
    term: z3.BitVecRef
    lo: int
    hi: int
    err: z3.BoolRef


class Expressions:
    """What a step's expressions read: ``env`` (a variable's value: a term, or a case table
    for a string or queue variable), ``decl``, ``enums``, ``strings`` (the variables held as
    case tables) and ``ctx``, set by the subclass."""

    env: dict
    decl: dict[str, Declared]
    enums: dict[str, int]
    strings: set[str]
    ctx: z3.Context

    def c(self, n: int) -> z3.BitVecRef:
        return z3.BitVecVal(n, W, self.ctx)

    def f(self) -> z3.BoolRef:
        return z3.BoolVal(False, self.ctx)

    def t(self) -> z3.BoolRef:
        return z3.BoolVal(True, self.ctx)

    @staticmethod
    def _lo(d: Declared) -> int:
        return int(d.values[0]) if d.type == "int" else 0

    def _range(self, d: Declared) -> tuple[int, int]:
        lo = self._lo(d)
        return lo, lo + d.size - 1

    def _number(self, name: str) -> V:
        lo, hi = self._range(self.decl[name])
        return V("int", self.env[name], lo, hi, self.f())

    # -- expressions --------------------------------------------------------------------------
    def value(self, e: A.Expr) -> V | S:
        if isinstance(e, A.Literal):
            if isinstance(e.value, str):
                return T.literal(e.value, self.ctx)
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
            if self.decl[name].type == "queue":      # (the compiler refuses it)
                raise Refused(f"the queue variable {name!r} in an expression")
            if name in self.strings:         # (an inferred one may have no entry)
                return T.present(self.env[name])
            return self._number(name)
        if isinstance(e, A.Unary):
            v = self.value(e.operand)
            if isinstance(v, S):         # "Invalid operator for std::string"
                self._strings_only(v, f"prefix '{e.op}'")
                return V("double", self.c(0), 0, 0, self.t())
            if e.op == "-":
                return self._checked(V("double", -v.term, -v.hi, -v.lo, v.err))
            if e.op == "!":
                return V("double", z3.If(v.term == self.c(0), self.c(1), self.c(0)), 0, 1,
                         v.err)
            raise Refused(f"'{e.op}'")
        if isinstance(e, A.Binary):
            a, b = self.value(e.left), self.value(e.right)
            if isinstance(a, S) or isinstance(b, S):
                return self._string_binary(e.op, a, b)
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
            if isinstance(cond, S):      # cast<double>: std::stod of a string
                cases, bad = T.per_case(cond, to_double, self.ctx)
                pick = z3.Or([c for c, x in cases if x != 0.0] or [self.f()])
                cerr = bad
            else:
                pick, cerr = cond.term != self.c(0), cond.err
            if isinstance(then, S) and isinstance(other, S):
                got = T.select(pick, then, other)
                return S(got.cases, z3.Or(cerr, got.err))
            if isinstance(then, S) or isinstance(other, S) or then.kind != other.kind:
                raise Refused("'?:' with branches of two kinds")
            return V(then.kind, z3.If(pick, then.term, other.term), min(then.lo, other.lo),
                     max(then.hi, other.hi),
                     z3.Or(cerr, z3.If(pick, then.err, other.err)))
        raise Refused("an assignment inside an expression")

    def _string_binary(self, op: str, a: V | S, b: V | S) -> V | S:
        """``ExprBinaryArithmetic`` with a string side: ``+`` of two strings and ``..``
        concatenate; ``..`` with a number side is refused (``std::to_string`` of a term);
        anything else throws "Operation not permitted"."""
        for v in (a, b):
            if isinstance(v, S):
                self._strings_only(v, f"'{op}'")
        if isinstance(a, S) and isinstance(b, S) and op in ("+", ".."):
            return T.concat(a, b)
        if op == "..":
            raise Refused("'..' with a number side")
        return V("double", self.c(0), 0, 0, self.t())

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
        err, holds = vals[0].err, self.t()
        for op, (a, b) in zip(e.ops, zip(vals, vals[1:])):
            err = z3.Or(err, z3.And(holds, b.err))
            if isinstance(a, V) and isinstance(b, V):
                pair, bad = ops[op](a.term, b.term), self.f()
            else:
                pair, bad = self._compare_string(op, a, b)
            err = z3.Or(err, z3.And(holds, bad))
            holds = z3.And(holds, pair)
        return V("double", z3.If(holds, self.c(1), self.c(0)), 0, 1, err)

    def _compare_string(self, op: str, a: V | S, b: V | S) -> tuple[z3.BoolRef, z3.BoolRef]:
        """(holds, throws) of a pair with a case table (``ExprComparison``): two tables pair
        by pair by the evaluator itself; a table and a number term by the table's value as a
        double (``StringToDouble`` of a string) against the term."""
        if isinstance(a, S) and isinstance(b, S):
            holds, bad = [], [a.err, b.err]
            for ca, x in a.cases:
                for cb, y in b.cases:
                    try:
                        if T.compare(op, x, y, self.enums):
                            holds.append(z3.And(ca, cb))
                    except Fault:
                        bad.append(z3.And(ca, cb))
            return z3.Or(holds or [self.f()]), z3.Or(bad)
        text, num = (a, b) if isinstance(a, S) else (b, a)
        cases, bad = T.per_case(text, lambda x: from_enum_or_string(x, self.enums)
                                if isinstance(x, str) else to_double(x), self.ctx)
        holds = z3.Or([z3.And(c, T.compare_number(op, x, num.term, text is a))
                       for c, x in cases] or [self.f()])
        return holds, bad

    def _to_bool(self, v: V | S) -> tuple[z3.BoolRef, z3.BoolRef]:
        """``cast<bool>``: (truth, error) of an int (0 / 1, else it throws), a double
        (negative throws), a string (always throws) or a table (each case's ``to_bool``)."""
        if isinstance(v, S):
            truth, bad = [], [v.err]
            for c, x in v.cases:
                try:
                    if to_bool(x):
                        truth.append(c)
                except Fault:
                    bad.append(c)
            return z3.Or(truth or [self.f()]), z3.Or(bad)
        if v.kind == "int":
            bad = z3.And(v.term != self.c(0), v.term != self.c(1))
            return v.term == self.c(1), z3.Or(v.err, bad)
        return v.term != self.c(0), z3.Or(v.err, v.term < self.c(0))

    @staticmethod
    def _strings_only(v: S, what: str) -> None:
        """An operator on a table is the string rule; on an inferred number it is refused
        (inference admits no arithmetic on one; not encoded)."""
        if not all(isinstance(x, str) for _, x in v.cases):
            raise Refused(f"{what} on an inferred variable")
