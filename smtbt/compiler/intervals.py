"""Finite sets of integers as sorted tuples of disjoint closed intervals.

The BT.CPP compiler keeps, per variable, the start values a control path allows. A counter of
range 10^8 (``RecoveryNode number_of_retries``, ``RetryUntilSuccessful num_attempts``) is one
interval here, so a test, an addition or a guard costs O(number of intervals), not O(range):
the tests a path makes are comparisons with constants, which cut an interval in at most two.

A set is a tuple ``((lo, hi), ...)`` with ``lo <= hi``, sorted, no two intervals touching
(``hi + 1 < next lo``), so equal sets are equal tuples.
"""

from __future__ import annotations

from typing import Iterator

Intervals = tuple[tuple[int, int], ...]

EMPTY: Intervals = ()


def full(size: int) -> Intervals:
    """The values ``0 .. size - 1``."""
    return ((0, size - 1),) if size > 0 else EMPTY


def point(v: int) -> Intervals:
    return ((v, v),)


def count(s: Intervals) -> int:
    """How many values."""
    if len(s) == 1:                      # the common case, kept off the generator
        return s[0][1] - s[0][0] + 1
    return sum(hi - lo + 1 for lo, hi in s)


def values(s: Intervals) -> Iterator[int]:
    """The values in increasing order (enumerates: only for small sets)."""
    for lo, hi in s:
        yield from range(lo, hi + 1)


def contains(s: Intervals, v: int) -> bool:
    return any(lo <= v <= hi for lo, hi in s)


def clip(s: Intervals, lo: int, hi: int) -> Intervals:
    """The values of ``s`` in ``[lo, hi]`` (``s`` itself when it has no other)."""
    if len(s) == 1:                      # the common case: one interval
        a, b = s[0]
        if a >= lo and b <= hi:
            return s
        if a < lo:                       # (not max/min: the compiler's hottest line)
            a = lo
        if b > hi:
            b = hi
        return ((a, b),) if a <= b else EMPTY
    out = []
    for a, b in s:
        if a < lo:
            a = lo
        if b > hi:
            b = hi
        if a <= b:
            out.append((a, b))
    return tuple(out)


def minus(s: Intervals, t: Intervals) -> Intervals:
    """The values of ``s`` not in ``t``."""
    out = list(s)
    for lo, hi in t:
        nxt = []
        for a, b in out:
            if b < lo or a > hi:
                nxt.append((a, b))
                continue
            if a < lo:
                nxt.append((a, lo - 1))
            if b > hi:
                nxt.append((hi + 1, b))
        out = nxt
    return tuple(out)


def intersect(s: Intervals, t: Intervals) -> Intervals:
    out = []
    for lo, hi in t:
        out += clip(s, lo, hi)
    return tuple(sorted(out))


def restrict(s: Intervals, op: str, c: int) -> Intervals:
    """The values ``v`` of ``s`` with ``v op c`` (``op`` one of ``== != < <= > >=``)."""
    if op == "==":
        return clip(s, c, c)
    if op == "!=":
        return minus(s, point(c))
    if not s:
        return s
    lo, hi = s[0][0], s[-1][1]
    if op == "<":
        return clip(s, lo, c - 1)
    if op == "<=":
        return clip(s, lo, c)
    if op == ">":
        return clip(s, c + 1, hi)
    if op == ">=":
        return clip(s, c, hi)
    raise ValueError(f"unknown test {op!r}")


def shift(s: Intervals, d: int) -> Intervals:
    """``{v + d : v in s}``."""
    return tuple((lo + d, hi + d) for lo, hi in s)


def nth(s: Intervals, i: int) -> int:
    """The ``i``-th smallest value (from 0)."""
    for lo, hi in s:
        if i <= hi - lo:
            return lo + i
        i -= hi - lo + 1
    raise IndexError(i)
