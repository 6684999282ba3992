"""A per-location invariant of the product, by abstract interpretation: for each program counter
and automaton state, the values each variable and condition may have there.

An abstract state is a set of values per condition, per variable and for the last event, one
per (location, automaton state); the transfer of a transition filters by its guard and tests,
applies its updates and sets, and moves the automaton by the labels it may satisfy; states are
joined (union per component) until nothing changes (Cousot and Cousot's Cartesian
abstraction). Every reachable product position is in the result, so the clauses it gives
("``pc = L`` and ``q = r`` -> ``n`` in {0, 2}", and "never ``pc = L`` with ``q = r``") are
inductive invariants that need no solver and no sampling.

Why: Houdini's clauses come from sampled runs and are checked one query at a time; on the
large nav2 trees they are often not inductive (on one spec 3,500 of 4,800 candidates went, one
or two a query, 48 s), and SCC induction then has no invariant in time. This one costs a pass
over the transitions per change (Python; under a second for 2,000-4,000 transitions), and it
is what the BT's control flow makes true: which child a Sequence is at when a leaf runs.

Not for systems with scripts or data atoms (their updates are expressions): :func:`invariant`
returns None there, as it does past the deadline.
"""

from __future__ import annotations

import time

import z3

from ...ltl.buchi import Buchi
from .encode import Encoding, StateVars

TRACKED = 64      # a variable of more values (a counter's range) is not tracked: any value

_Abs = tuple[tuple[int, ...], tuple[int, ...], int]   # per condition, per variable: value
#                                                    bit masks; the last events' bit mask


def _join(a: _Abs, b: _Abs) -> _Abs:
    return (tuple(x | y for x, y in zip(a[0], b[0])), tuple(x | y for x, y in zip(a[1], b[1])),
            a[2] | b[2])


def _values(mask: int) -> list[int]:
    out, n = [], 0
    while mask:
        if mask & 1:
            out.append(n)
        mask >>= 1
        n += 1
    return out


_OPS = {"==": int.__eq__, "!=": int.__ne__, "<": int.__lt__, "<=": int.__le__,
        ">": int.__gt__, ">=": int.__ge__}


def reachable(enc: Encoding, aut: Buchi, avoid: frozenset[str],
              deadline: float | None = None) -> dict[tuple[int, int], _Abs] | None:
    """The abstract product positions: (location, automaton state) -> abstract values."""
    sysm = enc.system
    if sysm.derived or any(t.script is not None for t in sysm.transitions):
        return None
    nc, sizes = len(sysm.conditions), [v.size for v in sysm.variables]
    full = [(1 << s) - 1 if s <= TRACKED else -1 for s in sizes]       # -1: any value
    ev_of = {e: i for i, e in enumerate(enc.events)}
    volatile = set(enc.volatile_index)
    pre = aut.size                                  # the automaton before the first event
    start: dict[int, _Abs] = {}
    conds0 = tuple(3 if v is None else (2 if v else 1) for v in sysm.init)
    for pc, vals in sysm.initial:
        a = (conds0, tuple(-1 if f == -1 else 1 << x for f, x in zip(full, vals)),
             1 << enc.no_event)
        start[pc] = _join(start[pc], a) if pc in start else a
    out_of: dict[int, list] = {}
    for t in sysm.transitions:
        if t.event not in avoid:
            out_of.setdefault(t.source, []).append(t)
    cond_i = enc.cond_index

    def label_ok(r: int, ev: str, conds: list[int]) -> list[int] | None:
        """The conditions refined by automaton state ``r``'s label, or None if it cannot
        hold after event ``ev``."""
        conds = list(conds)
        for x, want in [(x, True) for x in aut.pos[r]] + [(x, False) for x in aut.neg[r]]:
            if x in cond_i:
                i = cond_i[x]
                bit = 2 if want else 1
                if not conds[i] & bit:
                    return None
                conds[i] = bit
            elif (x == ev) != want:
                return None
        return conds

    def fire(t, a: _Abs) -> tuple[list[int], list[int]] | None:
        conds, ctrs, evs = list(a[0]), list(a[1]), a[2]
        loc = sysm.locations[t.source]
        if loc.tick_start and evs & ~(1 << enc.no_event):
            for i in volatile:                       # a new tick re-chooses the inputs
                conds[i] = 3
        lits = [(cond_i[c], val) for c, val in t.guard.literals]
        if t.guard.holds:
            for i, val in lits:
                bit = 2 if val else 1
                if not conds[i] & bit:
                    return None
                conds[i] = bit
        elif lits and all(conds[i] == (2 if val else 1) for i, val in lits):
            return None                              # every literal surely true: no failure
        for k, op, val in t.guard.tests:
            if ctrs[k] == -1:
                continue
            keep = 0
            for x in _values(ctrs[k]):
                if _OPS[op](x, val):
                    keep |= 1 << x
            if not keep:
                return None
            ctrs[k] = keep
        for k, op, val in t.updates:
            if ctrs[k] == -1:
                continue
            if op == "+":
                ctrs[k] = sum(1 << (x + val) for x in _values(ctrs[k]) if x + val < sizes[k])
                if not ctrs[k]:
                    return None
            else:
                ctrs[k] = 1 << val
        for c, val in t.sets:
            conds[cond_i[c]] = 2 if val else 1
        return conds, ctrs

    states: dict[tuple[int, int], _Abs] = {}
    work: list[tuple[int, int]] = []
    for pc, a in start.items():
        states[(pc, pre)] = a
        work.append((pc, pre))
    steps = 0
    while work:
        steps += 1
        if deadline is not None and steps % 256 == 0 and time.perf_counter() > deadline:
            return None
        pc, q = work.pop()
        a = states[(pc, q)]
        nexts = sorted(aut.initial) if q == pre else sorted(aut.succ[q])
        for t in out_of.get(pc, ()):
            got = fire(t, a)
            if got is None:
                continue
            conds, ctrs = got
            for r in nexts:
                refined = label_ok(r, t.event, conds)
                if refined is None:
                    continue
                new = (tuple(refined), tuple(ctrs), 1 << ev_of[t.event])
                key = (t.target, r)
                old = states.get(key)
                joined = new if old is None else _join(old, new)
                if joined != old:
                    states[key] = joined
                    work.append(key)
    return {k: v for k, v in states.items() if k[1] != pre}


def invariant(enc: Encoding, aut: Buchi, avoid: frozenset[str], s: StateVars,
              q: z3.BitVecRef, deadline: float | None = None) -> list[z3.BoolRef] | None:
    """The abstract positions as constraints over state ``s`` and automaton state ``q``: one
    disjunct per (location, automaton state), each pinning the values it allows."""
    got = reachable(enc, aut, avoid, deadline)
    if got is None:
        return None
    ctx = enc.ctx
    qbits = q.size()
    cases = []
    for (pc, r), (conds, ctrs, evs) in sorted(got.items()):
        parts = [s.pc == enc.pc_val(pc), q == z3.BitVecVal(r, qbits, ctx)]
        for var, m in zip(s.conds, conds):
            if m == 1:
                parts.append(z3.Not(var))
            elif m == 2:
                parts.append(var)
        for k, (x, m) in enumerate(zip(s.ctrs, ctrs)):
            if m == -1 or m == (1 << enc.system.variables[k].size) - 1:
                continue
            parts.append(z3.Or(*[x == enc.var_val(k, v) for v in _values(m)]))
        parts.append(z3.Or(*[s.ev == enc.ev_val(e) for e in _values(evs)]))
        cases.append(z3.And(*parts))
    return [z3.Or(*cases)] if cases else [z3.BoolVal(False, ctx)]
