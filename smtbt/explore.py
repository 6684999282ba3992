"""Concrete execution of a :class:`~smtbt.system.System`: initial states and successors.

The explicit engine, the simulator and the counterexample replay all step the system through
this module, so the meaning of a transition is written once. A state is the tuple
``(pc, conds, counters, event)``: ``conds`` a bit mask over ``System.conditions``, ``counters``
a tuple over ``System.counters``, ``event`` an index into ``System.events`` (-1 before the first
event).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

from .system import System, Transition

State = tuple[int, int, tuple[int, ...], int]


@dataclass(frozen=True, slots=True)
class _Fast:
    """A transition with bit masks precomputed."""

    tr: Transition
    mask: int
    want: int
    holds: bool
    below: bool
    counter: int            # index into counters, or -1
    op: int                 # 0 none, 1 inc, 2 reset
    clear: int
    set_: int
    event: int


@dataclass(frozen=True, slots=True)
class Stepper:
    system: System
    table: tuple[tuple[_Fast, ...], ...]
    volatile_mask: int
    volatile_bits: tuple[int, ...]

    def initial(self) -> Iterator[State]:
        zero = tuple(0 for _ in self.system.counters)
        for conds in self.system.initial_conditions():
            yield (0, self.mask(conds), zero, -1)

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
        pc, conds, ctr, ev = state
        if pc == 0 and ev != -1 and self.volatile_mask:
            options: Iterator[int] | list[int] = self._havoc(conds & ~self.volatile_mask)
        else:
            options = [conds]
        bound = self.system.bound
        for c in options:
            for f in self.table[pc]:
                if ((c & f.mask) == f.want) != f.holds:
                    continue
                if f.below and ctr[f.counter] >= bound:
                    continue
                if f.op == 0:
                    ctr2 = ctr
                else:
                    lst = list(ctr)
                    lst[f.counter] = lst[f.counter] + 1 if f.op == 1 else 0
                    ctr2 = tuple(lst)
                yield f.tr, (f.tr.target, (c & ~f.clear) | f.set_, ctr2, f.event)


def stepper(system: System) -> Stepper:
    """The (cached) stepper of a system."""
    cached = system.__dict__.get("_stepper")
    if cached is not None:
        return cached
    idx = {c: i for i, c in enumerate(system.conditions)}
    cidx = {a: i for i, a in enumerate(system.counters)}
    eidx = {e: i for i, e in enumerate(system.events)}
    table = []
    for pc in range(len(system.locations)):
        row = []
        for t in system.outgoing(pc):
            mask = sum(1 << idx[c] for c, _ in t.guard.literals)
            want = sum(1 << idx[c] for c, v in t.guard.literals if v)
            clear = sum(1 << idx[c] for c, _ in t.sets)
            set_ = sum(1 << idx[c] for c, v in t.sets if v)
            op = {None: 0, "inc": 1, "reset": 2}[t.counter_op]
            row.append(_Fast(t, mask, want, t.guard.holds, t.guard.below_bound,
                             cidx[t.counter] if t.counter else -1, op, clear, set_,
                             eidx[t.event]))
        table.append(tuple(row))
    vbits = tuple(1 << idx[c] for c in system.volatile)
    st = Stepper(system, tuple(table), sum(vbits), vbits)
    object.__setattr__(system, "_stepper", st)
    return st
