"""Concrete execution of a :class:`~smtbt.system.System`: initial states and successors.

The explicit engine, the simulator and the counterexample replay all step the system through
this module, so the meaning of a transition is written once. A state is the tuple
``(pc, conds, values, event)``: ``conds`` a bit mask over ``System.conditions``, ``values`` a
tuple over ``System.variables``, ``event`` an index into ``System.events`` (-1 before the first
event). Volatile conditions take any value before the event of a location that starts a tick,
except before the very first event.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

from .system import TEST_OPS, System, Transition

State = tuple[int, int, tuple[int, ...], int]


@dataclass(frozen=True, slots=True)
class _Fast:
    """A transition with bit masks and variable tests precomputed."""

    tr: Transition
    mask: int
    want: int
    holds: bool
    tests: tuple          # (index, function, value)
    updates: tuple        # (index, is_add, value)
    clear: int
    set_: int
    event: int


@dataclass(frozen=True, slots=True)
class Stepper:
    system: System
    table: tuple[tuple[_Fast, ...], ...]
    volatile_mask: int
    volatile_bits: tuple[int, ...]
    starts: tuple[bool, ...]             # per location: volatiles change before its event

    def initial(self) -> Iterator[State]:
        for conds in self.system.initial_conditions():
            for pc, values in self.system.initial:
                yield (pc, self.mask(conds), values, -1)

    def mask(self, conds: frozenset[str] | set[str]) -> int:
        return sum(1 << i for i, c in enumerate(self.system.conditions) if c in conds)

    def conds(self, mask: int) -> frozenset[str]:
        return frozenset(c for i, c in enumerate(self.system.conditions) if mask >> i & 1)

    def _havoc(self, base: int) -> Iterator[int]:
        """Every way the volatile bits may be set on top of ``base`` (lazily: may be many)."""
        bits = self.volatile_bits
        for sub in range(1 << len(bits)):
            yield base | sum(b for i, b in enumerate(bits) if sub >> i & 1)

    def successors(self, state: State) -> Iterator[tuple[Transition, State]]:
        pc, conds, vals, ev = state
        if self.starts[pc] and ev != -1 and self.volatile_mask:
            options: Iterator[int] | list[int] = self._havoc(conds & ~self.volatile_mask)
        else:
            options = [conds]
        for c in options:
            for f in self.table[pc]:
                if ((c & f.mask) == f.want) != f.holds:
                    continue
                if f.tests and not all(fn(vals[i], k) for i, fn, k in f.tests):
                    continue
                if f.updates:
                    lst = list(vals)
                    for i, add, k in f.updates:
                        lst[i] = lst[i] + k if add else k
                    vals2 = tuple(lst)
                else:
                    vals2 = vals
                yield f.tr, (f.tr.target, (c & ~f.clear) | f.set_, vals2, f.event)


def stepper(system: System) -> Stepper:
    """The (cached) stepper of a system."""
    cached = system.__dict__.get("_stepper")
    if cached is not None:
        return cached
    idx = {c: i for i, c in enumerate(system.conditions)}
    eidx = {e: i for i, e in enumerate(system.events)}
    table = []
    for pc in range(len(system.locations)):
        row = []
        for t in system.outgoing(pc):
            mask = sum(1 << idx[c] for c, _ in t.guard.literals)
            want = sum(1 << idx[c] for c, v in t.guard.literals if v)
            clear = sum(1 << idx[c] for c, _ in t.sets)
            set_ = sum(1 << idx[c] for c, v in t.sets if v)
            tests = tuple((i, TEST_OPS[op], k) for i, op, k in t.guard.tests)
            updates = tuple((i, op == "+", k) for i, op, k in t.updates)
            row.append(_Fast(t, mask, want, t.guard.holds, tests, updates, clear, set_,
                             eidx[t.event]))
        table.append(tuple(row))
    vbits = tuple(1 << idx[c] for c in system.volatile)
    starts = tuple(loc.tick_start for loc in system.locations)
    st = Stepper(system, tuple(table), sum(vbits), vbits, starts)
    object.__setattr__(system, "_stepper", st)
    return st
