"""Running a parsed script on a blackboard, exactly as BehaviorTree.CPP 4.8.2 does
(``include/behaviortree_cpp/scripting/operators.hpp``, the ``evaluate`` of each ``Expr*``).

The blackboard is a mapping from key to :class:`Entry`; :func:`run` never changes it and
returns an :class:`Outcome`: the new blackboard, the value of the last statement, and
``error``, the message of the exception BT.CPP would throw (``None`` when it runs through).
An error is a value of the outcome, as in BT.CPP, where the tick throws and every assignment
made before it stays made.

Names: ``@key`` is the root blackboard's ``key`` (blackboard.cpp, ``getEntry``); a scripting
enum of the name (``registerScriptingEnum``) is read before any entry (operators.hpp 87-97).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping, Optional

from . import ast as A
from .values import (Fault, Value, complement, copy_into, divide, from_enum_or_string,
                     from_string, is_number, same, to_bool, to_double, to_int64, to_string)


@dataclass(frozen=True)
class Entry:
    """One blackboard entry.

    ``value`` is ``None`` for an entry that exists but holds nothing (``:=`` creates the
    entry before it evaluates its right side, so a failing right side leaves one).
    ``cpp_type`` is the type the application gave the entry (``int``, ``int64``, ``bool``,
    ``double``, ``string``) when it created it from C++ (``Blackboard::set<T>``): its string
    converter then parses a string assigned to it. ``None`` is an entry a script created, or
    one set first as ``std::string`` (BT.CPP's ``AnyTypeAllowed``). ``writes`` counts the
    assignments (BT.CPP's ``sequence_id``)."""

    value: Optional[Value]
    cpp_type: Optional[str] = None
    writes: int = 0


Blackboard = Mapping[str, Entry]


@dataclass(frozen=True)
class Outcome:
    """What one run of a script did."""

    blackboard: dict[str, Entry]
    value: Optional[Value] = None       # the last statement's value (None: empty)
    error: Optional[str] = None         # BT.CPP's exception message, or None
    error_pos: Optional[int] = None     # offset in the script of the failing expression
    written: tuple[str, ...] = ()       # keys assigned, in order

    @property
    def ok(self) -> bool:
        return self.error is None


def key_of(name: str) -> str:
    """The blackboard key of a name: '@' names the root blackboard, the only one here."""
    return name[1:] if name.startswith("@") else name


class _Failed(Exception):
    def __init__(self, message: str, pos: int) -> None:
        super().__init__(message)
        self.message, self.pos = message, pos


class _Run:
    def __init__(self, blackboard: Blackboard, enums: Mapping[str, int] | None) -> None:
        self.bb = dict(blackboard)
        self.enums = dict(enums or {})
        self.written: list[str] = []

    def eval(self, e: A.Expr) -> Optional[Value]:
        try:
            return getattr(self, type(e).__name__)(e)
        except Fault as f:
            raise _Failed(str(f), e.pos) from None

    def Literal(self, e: A.Literal) -> Value:
        return e.value

    def Name(self, e: A.Name) -> Optional[Value]:
        if e.name in self.enums:
            return float(self.enums[e.name])
        entry = self.bb.get(key_of(e.name))
        if entry is None:
            raise Fault(f"Variable not found: {e.name}")
        return entry.value

    def Unary(self, e: A.Unary) -> float:
        v = self.eval(e.operand)
        if is_number(v):
            rv = to_double(v)
            if e.op == "-":
                return -rv
            if e.op == "~":
                return complement(rv)
            return 0.0 if rv != 0.0 else 1.0
        if isinstance(v, str):
            raise Fault("Invalid operator for std::string")
        raise Fault("ExprUnaryArithmetic: undefined")

    def Binary(self, e: A.Binary) -> Optional[Value]:
        lv, rv = self.eval(e.left), self.eval(e.right)   # both sides, always (no short cut)
        if lv is None:
            raise Fault(f"The left operand of the operator [{e.op}] is not initialized")
        if rv is None:
            raise Fault(f"The right operand of the operator [{e.op}] is not initialized")
        op = e.op
        if is_number(lv) and is_number(rv):
            a, b = to_double(lv), to_double(rv)
            if op == "+":
                return a + b
            if op == "-":
                return a - b
            if op == "*":
                return a * b
            if op == "/":
                return divide(a, b)
            if op in ("&", "|", "^"):
                try:
                    li, ri = to_int64(lv), to_int64(rv)
                except Fault:
                    raise Fault("Binary operators are not allowed if one of the operands is "
                                "not an integer") from None
                return float(li & ri if op == "&" else li | ri if op == "|" else li ^ ri)
            if op in ("&&", "||"):
                try:
                    lb, rb = to_bool(lv), to_bool(rv)
                except Fault:
                    raise Fault("Logic operators are not allowed if one of the operands is "
                                "not castable to bool") from None
                return float(lb and rb if op == "&&" else lb or rb)
            return None       # `..` of two numbers: operators.hpp 298, an empty value
        if isinstance(lv, str) and isinstance(rv, str) and op == "+":
            return lv + rv
        if op == ".." and (isinstance(lv, str) or isinstance(rv, str)):
            return to_string(lv) + to_string(rv)
        raise Fault("Operation not permitted")

    def Compare(self, e: A.Compare) -> float:
        lv = self.eval(e.operands[0])
        for op, operand in zip(e.ops, e.operands[1:]):
            rv = self.eval(operand)
            if lv is None:
                raise Fault(f"The left operand of the operator [{op}] is not initialized")
            if rv is None:
                raise Fault(f"The right operand of the operator [{op}] is not initialized")
            if is_number(lv) and is_number(rv):
                a, b = to_double(lv), to_double(rv)
            elif isinstance(lv, str) and isinstance(rv, str):
                a, b = lv, rv
            elif isinstance(lv, str):
                a = from_enum_or_string(lv, self.enums)
                b = to_double(rv)
            else:
                a = to_double(lv)
                b = from_enum_or_string(rv, self.enums)
            if not holds(op, a, b):
                return 0.0
            lv = rv
        return 1.0

    def Conditional(self, e: A.Conditional) -> Optional[Value]:
        # operators.hpp 456-469: isType<SimpleString>() is never true (a string's original
        # type is std::string), so every condition goes through cast<double>
        if to_double(self.eval(e.cond)) != 0.0:
            return self.eval(e.then)
        return self.eval(e.else_)

    def Assign(self, e: A.Assign) -> Value:
        if not isinstance(e.target, A.Name):
            raise Fault("Assignment left operand not a blackboard entry")
        name = e.target.name
        key = key_of(name)
        if key not in self.bb:
            if e.op != ":=":
                raise Fault(f"The blackboard entry [{name}] doesn't exist, yet.\nIf you want "
                            "to create a new one, use the operator [:=] instead of [=]")
            self.bb[key] = Entry(None)
        value = self.eval(e.value)
        entry = self.bb[key]            # the right side may have written it meanwhile
        dst = entry.value
        if value is None:
            raise Fault(f"The right operand of the operator [{e.op}] is not initialized")
        if e.op in (":=", "="):
            new = self._assigned(key, entry, value)
        else:
            new = self._updated(e.op, dst, value)
        self.bb[key] = replace(entry, value=new, writes=entry.writes + 1)
        self.written.append(key)
        return new

    def _assigned(self, key: str, entry: Entry, value: Value) -> Value:
        """operators.hpp 558-607: the first value of an untyped entry is taken as it is; a
        string into a non-string goes through the entry's converter, else stod (the entry
        becomes a double!); anything else is copyInto (the entry keeps its kind)."""
        dst = entry.value
        if dst is None and entry.cpp_type is None:
            return value
        if isinstance(value, str) and not isinstance(dst, str):
            if entry.cpp_type is not None:
                return from_string(entry.cpp_type, value)
            if is_number(dst):
                return from_enum_or_string(value, self.enums)
            raise Fault(f"Error assigning a value to entry [{key}]. The right operand is a "
                        "string, can't convert")
        try:
            return copy_into(value, dst)
        except Fault:
            raise Fault(f"Error assigning a value to entry [{key}]. The right operand has "
                        "another type and can't be converted") from None

    @staticmethod
    def _updated(op: str, dst: Optional[Value], value: Value) -> Value:
        """operators.hpp 610-663: += -= *= /= compute in double (or concatenate for += of a
        string), then copyInto the entry."""
        if dst is None:
            raise Fault(f"The left operand of the operator [{op}] is not initialized")
        if is_number(value):
            if not is_number(dst):
                raise Fault("This Assignment operator can't be used with a non-numeric type")
            a, b = to_double(dst), to_double(value)
            temp: Value = (a + b if op == "+=" else a - b if op == "-=" else
                           a * b if op == "*=" else divide(a, b))
        elif op == "+=":
            temp = to_string(dst) + value
        else:
            raise Fault("Operator not supported for strings")
        return copy_into(temp, dst)


def holds(op: str, a, b) -> bool:
    """operators.hpp 353-382: == and != within epsilon for doubles; the orderings written as
    'not the opposite' (lv >= rv fails <), so with a NaN every ordering holds."""
    if op == "==":
        return same(a, b) if isinstance(a, float) else a == b
    if op == "!=":
        return not (same(a, b) if isinstance(a, float) else a == b)
    if op == "<":
        return not a >= b
    if op == ">":
        return not a <= b
    if op == "<=":
        return not a > b
    return not a < b


def run(script: A.Script, blackboard: Blackboard,
        enums: Mapping[str, int] | None = None) -> Outcome:
    """Run every statement of ``script`` in order on a copy of ``blackboard``."""
    r = _Run(blackboard, enums)
    value: Optional[Value] = None
    try:
        for statement in script.statements:
            value = r.eval(statement)
    except _Failed as f:
        return Outcome(r.bb, None, f.message, f.pos, tuple(r.written))
    return Outcome(r.bb, value, None, None, tuple(r.written))


def condition(outcome: Outcome) -> bool | str:
    """What ScriptCondition (and Precondition, ``_skipIf`` ...) makes of a run: the value's
    ``cast<bool>()`` (script_condition.h 42-49), or the message of the exception: the run's
    own error, or the cast's."""
    if outcome.error is not None:
        return outcome.error
    try:
        return to_bool(outcome.value)
    except Fault as f:
        return str(f)
