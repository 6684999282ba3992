"""BehaviorTree.CPP's ``BT::Any`` as the script language sees it: the three kinds a value can
hold, and the conversions between them, with the failures BT.CPP raises.

A script value is a Python ``int`` (BT.CPP's ``int64_t``: integer literals, ``true``/``false``,
entries an application set as ``int`` or ``bool``), a ``float`` (``double``: the result of
every arithmetic operator, comparison and logical operator, and of every enum name) or a
``str``. ``None`` is an entry that exists but holds nothing (an empty ``Any``).

Every conversion follows ``include/behaviortree_cpp/utils/safe_any.hpp`` (``Any::cast``,
``Any::copyInto``) and ``utils/convert_impl.hpp`` (``convertNumber``, ``checkTruncation``) of
BT.CPP 4.8.2, and raises :class:`Fault` where BT.CPP throws. ``Fault`` is the evaluator's own
signal: :func:`smtbt.script.evaluate.run` turns it into an error outcome, it never leaves the
package.
"""

from __future__ import annotations

import math
import re
from typing import Mapping, Optional, Union

Value = Union[int, float, str]

INT64_MIN, INT64_MAX = -2 ** 63, 2 ** 63 - 1
INT32_MIN, INT32_MAX = -2 ** 31, 2 ** 31 - 1
MAX_EXACT = 2 ** 53 - 1           # convert_impl.hpp 96: the largest int a double holds exactly
EPS = 1.1920928955078125e-07      # operators.hpp 307: std::numeric_limits<float>::epsilon()
_TWO63 = float(2 ** 63)           # static_cast<double>(INT64_MAX) rounds up to 2^63
_X86_DEFAULT_NAN = -math.nan if math.copysign(1.0, math.nan) > 0 else math.nan  # 0.0/0.0


class Fault(Exception):
    """An exception BT.CPP throws while a script runs (its message, as near as we can)."""


def kind(v: Optional[Value]) -> str:
    """``int``, ``double``, ``string`` or ``empty``: BT.CPP's casted type of ``v``."""
    if v is None:
        return "empty"
    if isinstance(v, str):
        return "string"
    return "double" if isinstance(v, float) else "int"


def is_number(v: Optional[Value]) -> bool:
    """``Any::isNumber``: int64, uint64 or double."""
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _empty() -> Fault:
    return Fault("Any::cast failed because it is empty")


def to_double(v: Optional[Value]) -> float:
    """``Any::cast<double>()``. An int beyond 2^53-1 in magnitude is refused (loss of
    precision, convert_impl.hpp 93-111); a string goes through ``std::stod`` (safe_any.hpp
    419-421: the build behind behaviortreepy 4.8.2 has no floating ``from_chars``)."""
    if v is None:
        raise _empty()
    if isinstance(v, str):
        return stod(v, "Any failed string to number conversion")
    if isinstance(v, float):
        return v
    if abs(v) > MAX_EXACT:
        raise Fault("Loss of precision when converting a large integer number to floating "
                    f"point:{v}")
    return float(v)


def to_int64(v: Optional[Value]) -> int:
    """``Any::cast<int64_t>()`` of a number: a double must be integral and in range
    (convert_impl.hpp 114-121)."""
    if v is None:
        raise _empty()
    if isinstance(v, str):
        raise Fault("Any failed string to number conversion")
    if isinstance(v, int):
        return v
    if math.isnan(v) or v > _TWO63 or v < -_TWO63 or v != math.floor(v):
        raise Fault("Invalid floating point to integer conversion")
    return INT64_MIN if v == _TWO63 else int(v)     # x86's cvttsd2si at exactly 2^63


def to_bool(v: Optional[Value]) -> bool:
    """``Any::cast<bool>()``, what ScriptCondition, Precondition and the ``_skipIf`` ...
    attributes do with a script's value (convert_impl.hpp 150-186): a negative number is
    refused; an int must be 0 or 1; a double is true when non-zero (NaN is true); a string is
    refused."""
    if v is None:
        raise _empty()
    if isinstance(v, str):
        raise Fault("[Any::convert]: no known safe conversion between [std::string] and [bool]")
    if v < 0:
        raise Fault("Value is negative and can't be converted to unsigned")
    if isinstance(v, int):
        if v not in (0, 1):
            raise Fault("Implicit casting to bool is not allowed")
        return v == 1
    return v != 0.0


def to_string(v: Optional[Value]) -> str:
    """``Any::cast<std::string>()``: an int in decimal, a double with ``std::to_string``'s
    ``%f`` (six decimals: 1.5 is "1.500000")."""
    if v is None:
        raise _empty()
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    if math.isnan(v):
        return "-nan" if math.copysign(1.0, v) < 0 else "nan"
    return "%f" % v


def from_enum_or_string(s: str, enums: Mapping[str, int] | None) -> float:
    """``StringToDouble`` (operators.hpp 31-51), a string compared with a number or assigned
    to a number entry: "true" is 1, "false" 0, an enum's name its value, else ``std::stod``."""
    if s == "true":
        return 1.0
    if s == "false":
        return 0.0
    if enums and s in enums:
        return float(enums[s])
    return to_double(s)


_HEX = re.compile(r"[+-]?0[xX](?:[0-9a-fA-F]+(?:\.[0-9a-fA-F]*)?|\.[0-9a-fA-F]+)"
                  r"(?:[pP][+-]?[0-9]+)?")
_DEC = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_SPECIAL = re.compile(r"([+-]?)(inf(?:inity)?|nan(?:\([0-9A-Za-z_]*\))?)", re.IGNORECASE)
_MIN_NORMAL = 2.2250738585072014e-308


def stod(text: str, message: str = "stod") -> float:
    """``std::stod`` with glibc's ``strtod``: leading white space, the longest prefix that is
    a number (decimal, hexadecimal, inf, nan); nothing parsed, overflow or underflow
    (``ERANGE``) is refused."""
    s = text.lstrip(" \t\n\v\f\r")
    m = _SPECIAL.match(s)
    if m:
        value = math.inf if m.group(2)[0] in "iI" else math.nan
        return -value if m.group(1) == "-" else value
    m = _HEX.match(s)
    if m:
        body = m.group(0)
        if not re.search(r"[pP]", body):
            body += "p0"
        value = float.fromhex(body.replace("0x.", "0x0.").replace("0X.", "0X0."))
    else:
        m = _DEC.match(s)
        if not m:
            raise Fault(message)
        value = float(m.group(0))
    digits = re.sub(r"[pP].*|[eE].*|0[xX]", "", m.group(0))
    if math.isinf(value) or (value == 0.0 and re.search(r"[1-9a-fA-F]", digits)) \
            or (0.0 < abs(value) < _MIN_NORMAL):
        raise Fault(message)
    return value


def split_queue(text: str) -> list[str]:
    """BT.CPP's ``splitString(str, ';')`` (``src/basic_types.cpp`` 362-380): the parts
    between semicolons; a trailing ``;`` ends the last part, an empty text has none."""
    parts, pos = [], 0
    while pos < len(text):
        end = text.find(";", pos)
        end = len(text) if end < 0 else end
        parts.append(text[pos:end])
        pos = end + 1
    return parts


def from_string(cpp_type: str, s: str) -> Value:
    """The entry's string converter (``convertFromString<T>``, src/basic_types.cpp 113-296),
    for an entry the application created with type ``cpp_type``; ``queue:T`` is a
    ``SharedQueue<T>`` (``decorators/loop_node.h`` 125-200: each ``;``-part converted), a
    tuple here."""
    if cpp_type.startswith("queue:"):
        return tuple(from_string(cpp_type[6:], part) for part in split_queue(s))
    if cpp_type == "string":
        return s
    if cpp_type == "bool":
        if s in ("1", "true", "TRUE", "True"):
            return 1
        if s in ("0", "false", "FALSE", "False"):
            return 0
        raise Fault("convertFromString(): invalid bool conversion")
    if cpp_type == "double":
        return stod(s)
    m = re.match(r"(-?)0*([0-9]+)", s)      # std::from_chars(long): a prefix, no '+', no space
    if not m or len(m.group(2)) > 19 or not (INT64_MIN <= int(m.group(1) + m.group(2))
                                             <= INT64_MAX):
        raise Fault(f"Can't convert string [{s}] to integer")
    n = int(m.group(1) + m.group(2))
    if cpp_type == "int" and not (INT32_MIN <= n <= INT32_MAX):
        raise Fault(f"Value out of bound when converting [{s}] to integer")
    return n


def copy_into(value: Value, dst: Optional[Value]) -> Value:
    """``Any::copyInto`` (safe_any.hpp 324-361): the destination keeps its kind; a number
    converts to the destination's number kind, anything else must be of the same kind."""
    if dst is None or kind(value) == kind(dst):
        return value
    if is_number(value) and is_number(dst):
        return to_int64(value) if isinstance(dst, int) else to_double(value)
    raise Fault("Any::copyInto fails")


def divide(a: float, b: float) -> float:
    """IEEE division, as C++ does it (Python raises on a zero divisor)."""
    if b != 0.0:
        return a / b
    if math.isnan(a) or a == 0.0:
        return a if math.isnan(a) else _X86_DEFAULT_NAN
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def same(a: float, b: float) -> bool:
    """``IsSame`` of two doubles (operators.hpp 302-314): within float's epsilon, absolutely.
    inf == inf is false (inf - inf is NaN)."""
    return abs(a - b) <= EPS


def complement(rv: float) -> float:
    """Prefix ``~`` of a double (operators.hpp 131-137): range-checked, truncated."""
    if rv > _TWO63 or rv < -_TWO63:
        raise Fault("Number out of range for bitwise operation")
    n = INT64_MIN if (math.isnan(rv) or rv == _TWO63) else int(rv)
    return float(~n)


def _stoi(s: str) -> int | None:
    """``std::stoi``: leading white space, a sign, decimal digits (a prefix); None where it
    throws (no digit, beyond int)."""
    m = re.match(r"[ \t\n\v\f\r]*([+-]?[0-9]+)", s)
    if not m:
        return None
    n = int(m.group(1))
    return n if INT32_MIN <= n <= INT32_MAX else None


def switch_equal(variable: str, case: str, enums: Mapping[str, int] | None) -> bool:
    """``details::CheckStringEquality`` (src/controls/switch_node.cpp 22-87), a Switch's test
    of its variable against a case, both strings: the same string; else both integers (an
    enum's name, else ``std::stoi``: the build has no ``from_chars``, as for StringToDouble)
    and equal; else both reals by ``std::stod`` within float's epsilon."""
    if variable == case:
        return True
    a = enums[variable] if enums and variable in enums else _stoi(variable)
    b = enums[case] if enums and case in enums else _stoi(case)
    if a is not None and b is not None and a == b:
        return True
    try:
        return abs(stod(variable) - stod(case)) <= EPS
    except Fault:
        return False
