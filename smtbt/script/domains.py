"""The blackboard variables a mission declares (``[blackboard]``): their types, finite domains
and initial values, and how a domain index maps to BehaviorTree.CPP's entry and back.

A variable is a finite-domain state variable of the compiled system whose values are domain
indices; :meth:`Declared.entry` decodes an index into the :class:`~.evaluate.Entry` the
application would have created with ``Blackboard::set<T>`` (so it has T's string converter),
and :meth:`Declared.index` encodes a script's result back (None: outside the domain).

| type | values | index of value v | the entry |
|---|---|---|---|
| ``bool`` | false, true | 0, 1 | ``set<bool>``: int64 0 / 1, converter ``bool`` |
| ``int`` {min, max} | min .. max | v - min | ``set<int>``: int64, converter ``int`` |
| ``enum`` {values} | the names | position | ``set<int>`` of the position; each name a scripting enum |
| ``string`` {values} | the strings | position | ``set<std::string>``: a string in an *untyped* entry (BT.CPP's ``AnyTypeAllowed``) |
| ``double`` {values} | the numbers, as doubles | position | ``set<double>``: a double, converter ``double`` (``std::stod``) |

``docs/blackboard.md`` ("Variables") is the description.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Optional

from .evaluate import Entry
from .values import INT32_MAX, INT32_MIN, Value

TYPES = ("bool", "int", "enum", "string", "double", "queue")
KEYS = {"bool": {"type", "init"}, "int": {"type", "min", "max", "init"},
        "enum": {"type", "values", "init"}, "string": {"type", "values", "init"},
        "double": {"type", "values", "init"},
        "queue": {"type", "of", "min", "max", "max_length", "init"}}
MAX_DOMAIN = 1 << 16       # values of one listed variable (enum, string, queue, inferred)


class DeclarationError(ValueError):
    """A malformed declaration; ``key`` is the TOML key to locate (the variable's, or one of
    its table's keys)."""

    def __init__(self, message: str, key: str) -> None:
        super().__init__(message)
        self.message, self.key = message, key


@dataclass(frozen=True)
class Declared:
    """One blackboard variable: ``values`` in index order (bool: 0, 1; int: min .. max as
    ints, a ``range``; enum: the names; string: the strings), ``init`` an index or None (any
    value)."""

    name: str
    type: str
    values: tuple[Value, ...]
    init: Optional[int] = None
    # inferred from the tree (issue 18, item 1; :mod:`.infer`): the entry does not exist until
    # a script creates it with ``:=``, so "unset" is one more value, the index ``len(values)``,
    # and the entry a script makes is untyped (no converter)
    unset: bool = False
    of: str = ""            # a queue's element type: "int" or "bool"

    @property
    def size(self) -> int:
        return len(self.values) + self.unset

    @property
    def unset_index(self) -> Optional[int]:
        """The index of "no entry" (an inferred variable before its first write), or None."""
        return len(self.values) if self.unset else None

    @property
    def cpp_type(self) -> str | None:
        if self.unset:          # made by a script's ':=': untyped
            return None
        if self.type == "queue":   # SharedQueue<T>: its converter parses "1;2;3"
            return "queue:" + self.of
        # set<std::string> creates an AnyTypeAllowed entry (blackboard.h, Blackboard::set)
        return {"bool": "bool", "int": "int", "enum": "int", "string": None,
                "double": "double"}[self.type]


    def entry(self, index: int) -> Entry:
        """The blackboard entry holding the value of ``index`` (None: no entry, unset)."""
        if index == self.unset_index:
            return None
        if self.type == "bool":
            return Entry(index, "bool")
        if self.type == "queue":
            return Entry(self.values[index], self.cpp_type)
        if self.type == "enum":
            return Entry(index, "int")
        return Entry(self.values[index], self.cpp_type)

    def index(self, value: Optional[Value]) -> Optional[int]:
        """The index of a value an entry of this variable holds after a script, or None when
        it is outside the declared domain (an error outcome of smtbt's, see docs)."""
        if self.type == "queue":
            if not isinstance(value, tuple):
                return None
            return _queue_index(self.values).get(value)
        if self.type == "string":
            if isinstance(value, str) and value in self.values:
                return self.values.index(value)
            return None
        if self.type == "double":      # declared, or inferred (script.infer): its literals
            if isinstance(value, float) and value in self.values:
                return self.values.index(value)
            return None
        if not isinstance(value, int) or isinstance(value, bool):
            return None
        if self.type == "int":
            lo = int(self.values[0])
            return value - lo if lo <= value <= lo + len(self.values) - 1 else None
        return value if 0 <= value < len(self.values) else None

    def show(self, index: int) -> str:
        """The value of ``index`` as a user reads it (counterexamples, reports)."""
        if index == self.unset_index:
            return "unset"
        v = self.values[index]
        if self.type == "bool":
            return "true" if index else "false"
        if self.type == "queue":
            return "[" + ", ".join(("true" if x else "false") if self.of == "bool" else str(x)
                                   for x in v) + "]"
        return repr(v) if self.type == "string" else str(v)


def enums(declared: tuple[Declared, ...]) -> dict[str, int]:
    """The scripting enums (``registerScriptingEnum``) the enum variables' names define."""
    out: dict[str, int] = {}
    for d in declared:
        if d.type == "enum":
            for i, name in enumerate(d.values):
                out[str(name)] = i
    return out


def declare_all(table: Mapping[str, Any], names: tuple[str, ...]) -> tuple[Declared, ...]:
    """Every declaration of a ``[blackboard]`` table; ``names``: the mission's nodes, which a
    variable may not be named after. No enum value may name a variable or another enum's
    value (a scripting enum is read before an entry)."""
    out = []
    for var, v in table.items():
        if var in names:
            raise DeclarationError(f"blackboard: {var!r} is also a node of the mission", var)
        out.append(declare(var, v))
    seen: set[str] = set()
    for d in out:
        for value in d.values if d.type == "enum" else ():
            if value in table or value in seen:
                raise DeclarationError(f"blackboard: {d.name!r}: the enum value {value!r} is "
                                       f"also a variable or another enum's value", d.name)
            seen.add(str(value))
    return tuple(out)


def _int(v: Any, what: str, key: str) -> int:
    if not isinstance(v, int) or isinstance(v, bool):
        raise DeclarationError(f"{what} must be an integer", key)
    return v


def declare(name: str, raw: Any) -> Declared:
    """A declaration from its TOML value: a type name, or a table ``{type = ..., ...}``."""
    table = {"type": raw} if isinstance(raw, str) else raw
    if not isinstance(table, Mapping) or not isinstance(table.get("type"), str):
        raise DeclarationError(f"blackboard: {name!r} must be a type name "
                               f"({', '.join(TYPES)}) or a table with a 'type'", name)
    t = table["type"]
    if t not in TYPES:
        raise DeclarationError(f"blackboard: {name!r}: unknown type {t!r} (known: "
                               f"{', '.join(TYPES)})", name)
    unknown = sorted(set(table) - KEYS[t])
    if unknown:
        raise DeclarationError(f"blackboard: {name!r}: unknown key {unknown[0]!r} for type "
                               f"{t} (known: {', '.join(sorted(KEYS[t]))})", name)
    if t == "bool":
        values: tuple[Value, ...] = (0, 1)
    elif t == "int":
        for k in ("min", "max"):
            if k not in table:
                raise DeclarationError(f"blackboard: {name!r}: an int needs 'min' and 'max'",
                                       name)
        lo = _int(table["min"], f"blackboard: {name!r}: 'min'", name)
        hi = _int(table["max"], f"blackboard: {name!r}: 'max'", name)
        if lo > hi:
            raise DeclarationError(f"blackboard: {name!r}: 'min' {lo} is above 'max' {hi}", name)
        if lo < INT32_MIN or hi > INT32_MAX:
            raise DeclarationError(f"blackboard: {name!r}: an int is BT.CPP's int (32 bits): "
                                   f"min and max within {INT32_MIN} .. {INT32_MAX}", name)
        # a range, not a tuple: an int of BT.CPP's whole int32 range is 2^32 values, which
        # the symbolic engine checks without listing them (docs/blackboard.md, "Initial states")
        values = range(lo, hi + 1)
    elif t == "queue":
        return _queue(name, table)
    elif t == "double":
        values = _doubles(name, table.get("values"))
    else:
        vs = table.get("values")
        if not isinstance(vs, list) or not vs or not all(isinstance(x, str) for x in vs):
            raise DeclarationError(f"blackboard: {name!r}: a{'n' if t == 'enum' else ''} {t} "
                                   f"needs 'values', a non-empty list of strings", name)
        if len(set(vs)) != len(vs):
            raise DeclarationError(f"blackboard: {name!r}: a value is listed twice", name)
        if len(vs) > MAX_DOMAIN:
            raise DeclarationError(f"blackboard: {name!r}: more than {MAX_DOMAIN} values", name)
        values = tuple(vs)
    init = None
    if "init" in table:
        init = _init(name, t, values, table["init"])
    return Declared(name, t, values, init)


_INDEX: dict[tuple, dict] = {}


def _queue_index(values: tuple) -> dict:
    """Index of each queue value (the domains are tuples of tuples; built once per domain)."""
    got = _INDEX.get(values)
    if got is None:
        got = _INDEX[values] = {v: i for i, v in enumerate(values)}
    return got


def _queue(name: str, table: Mapping[str, Any]) -> Declared:
    """A ``SharedQueue<T>`` entry that a ``Loop*`` pops (``decorators/loop_node.h``):
    ``of`` int (with ``min`` and ``max``) or bool; every sequence of at most ``max_length``
    elements, shortest first; ``init`` a list."""
    of = table.get("of")
    if of not in ("int", "bool"):
        raise DeclarationError(f"blackboard: {name!r}: a queue needs 'of', \"int\" or "
                               f"\"bool\"", name)
    if "max_length" not in table:
        raise DeclarationError(f"blackboard: {name!r}: a queue needs 'max_length'", name)
    length = _int(table["max_length"], f"blackboard: {name!r}: 'max_length'", name)
    if of == "int":
        elements = declare(name, {"type": "int", "min": table.get("min"),
                                  "max": table.get("max")}).values \
            if "min" in table and "max" in table else None
        if elements is None:
            raise DeclarationError(f"blackboard: {name!r}: a queue of int needs 'min' and "
                                   f"'max'", name)
    else:
        if "min" in table or "max" in table:
            raise DeclarationError(f"blackboard: {name!r}: a queue of bool has no 'min' or "
                                   f"'max'", name)
        elements = (0, 1)
    total = sum(len(elements) ** k for k in range(length + 1)) if length >= 0 else 0
    if length < 0 or total > MAX_DOMAIN:
        raise DeclarationError(f"blackboard: {name!r}: {total} queues is more than the "
                               f"{MAX_DOMAIN} smtbt enumerates (lower max_length)", name)
    values: list[tuple] = [()]
    layer: list[tuple] = [()]
    for _ in range(length):
        layer = [q + (e,) for q in layer for e in elements]
        values += layer
    init = None
    if "init" in table:
        v = table["init"]
        if not isinstance(v, list) or any(isinstance(x, bool) != (of == "bool") or
                                          not isinstance(x, int) for x in v):
            raise DeclarationError(f"blackboard: {name!r}: 'init' must be a list of {of}s",
                                   name)
        init = _queue_index(tuple(values)).get(tuple(int(x) for x in v))
        if init is None:
            raise DeclarationError(f"blackboard: {name!r}: 'init' must be one of its values "
                                   f"(at most max_length elements within min .. max)", name)
    return Declared(name, "queue", tuple(values), init, of=of)


def _doubles(name: str, vs: Any) -> tuple[float, ...]:
    """A double's declared values (issue 18: a double is allowed where its values are a
    declared finite set): numbers, each once; the value is the double, so 1 and 1.0 are one."""
    if not isinstance(vs, list) or not vs or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) for x in vs):
        raise DeclarationError(f"blackboard: {name!r}: a double needs 'values', a non-empty "
                               f"list of numbers (its finite domain)", name)
    values = tuple(float(x) for x in vs)
    if any(x != x or x in (float("inf"), float("-inf")) for x in values):
        raise DeclarationError(f"blackboard: {name!r}: a double's values are finite numbers "
                               f"(NaN equals nothing; no script literal writes inf)", name)
    if len(set(values)) != len(values):
        raise DeclarationError(f"blackboard: {name!r}: a value is listed twice", name)
    if len(values) > MAX_DOMAIN:
        raise DeclarationError(f"blackboard: {name!r}: more than {MAX_DOMAIN} values", name)
    return values


def _init(name: str, t: str, values: tuple[Value, ...], v: Any) -> int:
    bad = DeclarationError(f"blackboard: {name!r}: 'init' must be one of its values", name)
    if t == "bool":
        if not isinstance(v, bool):
            raise DeclarationError(f"blackboard: {name!r}: 'init' must be true or false", name)
        return int(v)
    if t == "int":
        if isinstance(v, bool) or not isinstance(v, int) or v not in values:
            raise bad
        return v - int(values[0])
    if t == "double":
        if isinstance(v, bool) or not isinstance(v, (int, float)) or float(v) not in values:
            raise bad
        return values.index(float(v))
    if not isinstance(v, str) or v not in values:
        raise bad
    return values.index(v)
