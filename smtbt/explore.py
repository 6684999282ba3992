"""Concrete execution of a :class:`~smtbt.system.System`: initial states and successors.

The explicit engine, the simulator and the counterexample replay all step the system through
this module, so the meaning of a transition is written once. A state is the tuple
``(pc, conds, values, event)``: ``conds`` a bit mask over ``System.conditions``, ``values`` a
tuple over ``System.variables``, ``event`` an index into ``System.events`` (-1 before the first
event). Volatile conditions take any value before the event of a location that starts a tick,
except before the very first event.

A checker that observes only some conditions may ask for a *lazy* stepper
(``stepper(system, observe)``). At a tick start it leaves the volatile conditions it does not
observe unchosen (a flag per condition, kept in the bits above the conditions' own), and
chooses each one at the first event of the tick that reads it. Choosing a value when it is
first read, instead of when the tick starts, gives the same runs up to the values nobody reads,
so every verdict on formulas over ``observe`` and events is the same; :meth:`Stepper.settle`
turns a lazy run back into a run of the system by giving each condition, from the tick start
on, the value it was first read with. A condition that an event both reads and sets is always
chosen at the tick start (the read value would be lost).
"""

from __future__ import annotations

from dataclasses import dataclass, field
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
    script: object = None  # the transition's Effect (smtbt.script.effects), evaluated in fire
    # the system's data atoms (System.derived): (bit, Effect) and their mask, recomputed in
    # fire from the values after the event
    derive: tuple = ()
    dmask: int = 0


@dataclass(frozen=True, slots=True)
class Stepper:
    system: System
    table: tuple[tuple[_Fast, ...], ...]
    volatile_mask: int
    volatile_bits: tuple[int, ...]
    starts: tuple[bool, ...]             # per location: volatiles change before its event
    eager: tuple[int, ...] = ()          # lazy steppers: the volatile bits chosen at tick start
    lazy: int = 0                        # lazy steppers: the volatile bits chosen when read
    rel: tuple[tuple[int, ...], ...] = ()    # per location: the variables its guards test
    index: dict = field(default_factory=dict)  # (pc, their values) -> transitions they allow
    # (pc, variable, value) -> bit mask (_passing); pc -> its transitions by tests (_by_tests)
    masks: dict = field(default_factory=dict)

    def _enabled(self, pc: int, vals: tuple[int, ...]) -> tuple[_Fast, ...]:
        """The transitions from ``pc`` whose variable tests ``vals`` pass (cached).

        A location of a big tree has hundreds of transitions whose tests read dozens of
        variables, and nearly every state is a new key: filtering them one by one was the
        explicit engine's hot spot (bt_ball_picker1: 786 transitions at one location, 33
        variables tested, 5139 keys missed of 5139 in 10 s). Instead, per (location,
        variable, value), the bit mask of the transitions whose tests on that variable pass
        is computed once; a key's transitions are the AND of its variables' masks, in table
        order as before."""
        rel = self.rel[pc]
        key = (pc, tuple(vals[i] for i in rel))
        got = self.index.get(key)
        if got is None:
            row = self.table[pc]
            if len(row) < MASK_FROM:
                got = tuple(f for f in row
                            if not f.tests or all(fn(vals[i], k) for i, fn, k in f.tests))
            else:
                masks = self.masks
                m = (1 << len(row)) - 1
                for i in rel:
                    mk = masks.get((pc, i, vals[i]))
                    if mk is None:
                        mk = masks[(pc, i, vals[i])] = _passing(masks, pc, row, i, vals[i])
                    m &= mk
                    if not m:
                        break
                got = tuple(row[j] for j in _bits(m))
            self.index[key] = got
        return got

    def initial(self) -> Iterator[State]:
        if self.lazy:               # a lazy condition free at the start is chosen when read
            yield from self._lazy_initial()
            return
        for conds in self.system.initial_conditions():
            for pc, values in self.system.initial:
                yield (pc, self.mask(conds), values, -1)

    def _lazy_initial(self) -> Iterator[State]:
        sys_, sh = self.system, len(self.system.conditions)
        free = [1 << i for i, v in enumerate(sys_.init) if v is None]
        unknown = sum(b for b in free if b & self.lazy)
        chosen = tuple(b for b in free if not b & self.lazy)
        fixed = sum(1 << i for i, v in enumerate(sys_.init) if v)
        for conds in self.havoc(fixed | unknown << sh, chosen):
            for pc, values in sys_.initial:
                yield (pc, conds, values, -1)

    def mask(self, conds: frozenset[str] | set[str]) -> int:
        return sum(1 << i for i, c in enumerate(self.system.conditions) if c in conds)

    def conds(self, mask: int) -> frozenset[str]:
        return frozenset(c for i, c in enumerate(self.system.conditions) if mask >> i & 1)

    def havoc(self, base: int, bits: tuple[int, ...] | None = None) -> Iterator[int]:
        """Every way the ``bits`` (default: the volatile ones) may be set on top of ``base``
        (lazily: may be many)."""
        bits = self.volatile_bits if bits is None else bits
        for sub in range(1 << len(bits)):
            yield base | sum(b for i, b in enumerate(bits) if sub >> i & 1)

    _havoc = havoc      # the old name, still called by tests/reference/test_lockstep.py and test_lint.py

    def successors(self, state: State) -> Iterator[tuple[Transition, State]]:
        if self.lazy:
            yield from self._lazy_successors(state)
            return
        pc, conds, vals, ev = state
        if self.starts[pc] and ev != -1 and self.volatile_mask:
            options: Iterator[int] | list[int] = self.havoc(conds & ~self.volatile_mask,
                                                             self.volatile_bits)
        else:
            options = [conds]
        enabled = self._enabled(pc, vals)
        for c in options:
            for f in enabled:
                t = self.fire(f, c, vals, False)
                if t is not None:
                    yield f.tr, t

    @staticmethod
    def fire(f: _Fast, c: int, vals: tuple[int, ...], test: bool = True) -> State | None:
        """The state ``f`` leads to from conditions ``c`` and values ``vals``, or None when its
        guard is false (``test``: its counter tests too, else the caller has checked them)."""
        if ((c & f.mask) == f.want) != f.holds:
            return None
        if test and f.tests and not all(fn(vals[i], k) for i, fn, k in f.tests):
            return None
        read = None         # the values the data atoms read, where not the new ones
        if f.script is not None:
            if f.derive and f.script.tick_end is not None:
                read = vals           # the start values: ended() runs the steps from them
            # guard and update expressions over the start values (cached per valuation)
            got = f.script.apply(vals)
            if got is None:
                return None
            if got or f.updates:
                lst = list(vals)
                for i, add, k in f.updates:
                    lst[i] = lst[i] + k if add else k
                for i, k in got:
                    lst[i] = k
                vals = tuple(lst)
        elif f.updates:
            lst = list(vals)
            for i, add, k in f.updates:
                lst[i] = lst[i] + k if add else k
            vals = tuple(lst)
        c = (c & ~f.clear) | f.set_
        if f.derive:
            # the blackboard after the event; at a tick's end, when tickOnce returned
            read = vals if read is None else f.script.ended(read)
            c = (c & ~f.dmask) | sum(b for b, e in f.derive if e.apply(read) is not None)
        return (f.tr.target, c, vals, f.event)

    def _lazy_successors(self, state: State) -> Iterator[tuple[Transition, State]]:
        pc, conds, vals, ev = state
        sh = len(self.system.conditions)
        if self.starts[pc] and ev != -1:
            base = (conds & ((1 << sh) - 1) & ~self.volatile_mask) | (self.lazy << sh)
            options: Iterator[int] | list[int] = self.havoc(base, self.eager)
        else:
            options = [conds]
        enabled = self._enabled(pc, vals)
        for c in options:
            unknown = c >> sh
            for f in enabled:
                need = f.mask & unknown
                if not need:
                    t = self.fire(f, c, vals, False)
                    if t is not None:
                        yield f.tr, (t[0], t[1] & ~(f.clear << sh), t[2], t[3])
                    continue
                bits = tuple(b for b in self.volatile_bits if b & need)
                for c2 in self.havoc(c & ~(need << sh), bits):
                    t = self.fire(f, c2, vals, False)
                    if t is not None:
                        yield f.tr, (t[0], t[1] & ~(f.clear << sh), t[2], t[3])

    def settle(self, states: list[State], loop: int) -> list[int]:
        """The conditions of each state of a lasso (loop from index ``loop``), lazy choices
        moved back to the start of their tick: the conditions of a run of the system."""
        sh = len(self.system.conditions)
        low = (1 << sh) - 1
        n = len(states)
        word = states + states[loop:]         # a tick may run past the end of the loop
        out = [s[1] & low for s in word]
        if not self.lazy:
            return out[:n]
        begin = 0
        for i in range(1, len(word) + 1):
            # a tick boundary where word[i] was chosen afresh: after a tick start, but not
            # after an initial state (the first event keeps the initial values)
            if i < len(word) and not (self.starts[word[i - 1][0]] and word[i - 1][3] != -1):
                continue
            for b in self.volatile_bits:       # settle the tick word[begin:i]
                if not b & self.lazy:
                    continue
                pending = []
                for j in range(begin, i):
                    if word[j][1] >> sh & b:
                        pending.append(j)
                    else:
                        if word[j][1] & b:
                            for k in pending:
                                out[k] |= b
                        break
            begin = i
        return out[:n]


def tick_end_values(system: System, before: tuple[int, tuple[int, ...]] | None, event: str,
                    target: int, after: tuple[int, ...]) -> tuple[int, ...]:
    """The variables' values when the tick that ``event`` ended returned (BT.CPP's blackboard
    after ``tickOnce``; what a spec's data atoms read, ``Effect.tick_end``), for a
    counterexample's display: the transition from ``before`` (location, values; None: the
    run's first event, from an initial state) that emits ``event`` into ``target`` with the
    values ``after``, read up to its tick's end. ``after`` where that transition runs no
    script step after the tick's end (or none is found)."""
    if before is None and not system.listed:    # the start values are not listed: the
        return tuple(after)                        # display shows the values after the event
    starts = [before] if before is not None else list(system.initial)
    for pc, vals in starts:
        for tr in system.outgoing(pc):
            if tr.event != event or tr.target != target or \
                    not all(TEST_OPS[op](vals[i], k) for i, op, k in tr.guard.tests):
                continue
            got = tr.script.apply(vals) if tr.script is not None else ()
            if got is None:
                continue
            new = list(vals)
            for i, op, k in tr.updates:
                new[i] = new[i] + k if op == "+" else k
            for i, k in got:
                new[i] = k
            if tuple(new) != tuple(after):
                continue
            if tr.script is None or tr.script.tick_end is None:
                return tuple(after)
            return tr.script.ended(tuple(vals))
    return tuple(after)


MASK_FROM = 16       # locations with this many transitions are filtered by bit masks


def _passing(masks: dict, pc: int, row: tuple[_Fast, ...], var: int, value: int) -> int:
    """The bit mask of the transitions of ``row`` whose tests on ``var`` pass at ``value``
    (those without a test on it included), from ``row``'s transitions grouped by their
    tests on each variable (:func:`_by_tests`, kept in ``masks`` under ``pc``)."""
    split = masks.get(pc)
    if split is None:
        split = masks[pc] = _by_tests(row)
    m, groups = split[var]
    for tests, mk in groups:
        if all(fn(value, k) for fn, k in tests):
            m |= mk
    return m


def _by_tests(row: tuple[_Fast, ...]) -> dict[int, tuple[int, tuple]]:
    """Per variable a location's transitions test: (mask of the transitions that do not
    test it, ((their tests on it, mask), ...) for the others), in one pass over the row: the
    transitions of a location share few distinct tests on one variable."""
    by: dict[int, dict[tuple, int]] = {}
    for j, f in enumerate(row):
        mine: dict[int, list] = {}
        for i, fn, k in f.tests:
            mine.setdefault(i, []).append((fn, k))
        for i, tests in mine.items():
            groups = by.setdefault(i, {})
            key = tuple(tests)
            groups[key] = groups.get(key, 0) | 1 << j
    every = (1 << len(row)) - 1
    out = {}
    for i, groups in by.items():
        tested = 0
        for mk in groups.values():
            tested |= mk
        out[i] = (every & ~tested, tuple(groups.items()))
    return out


def _bits(m: int) -> list[int]:
    """The positions of the set bits of ``m``, lowest first."""
    out = []
    while m:
        low = m & -m
        out.append(low.bit_length() - 1)
        m ^= low
    return out


def stepper(system: System, observe: frozenset[str] | None = None) -> Stepper:
    """The (cached) stepper of a system; reduced for a checker that observes only ``observe``."""
    if observe is not None:
        return _lazy(system, observe & frozenset(system.volatile))
    return system.memo.get("stepper", lambda: _full(system))


def _full(system: System) -> Stepper:
    idx = {c: i for i, c in enumerate(system.conditions)}
    eidx = {e: i for i, e in enumerate(system.events)}
    table = []
    derive = tuple((1 << idx[c], e) for c, e in system.derived)
    dmask = sum(b for b, _ in derive)
    for pc in range(len(system.locations)):
        row = []
        for t in system.outgoing(pc):
            mask = want = clear = set_ = 0     # (loops, not sum(): a tenth of a lockstep test)
            for c, v in t.guard.literals:
                b = 1 << idx[c]
                mask |= b
                if v:
                    want |= b
            for c, v in t.sets:
                b = 1 << idx[c]
                clear |= b
                if v:
                    set_ |= b
            tests = tuple((i, TEST_OPS[op], k) for i, op, k in t.guard.tests)
            updates = tuple((i, op == "+", k) for i, op, k in t.updates)
            row.append(_Fast(t, mask, want, t.guard.holds, tests, updates, clear, set_,
                             eidx[t.event], t.script, derive, dmask))
        table.append(tuple(row))
    vbits = tuple(1 << idx[c] for c in system.volatile)
    starts = tuple(loc.tick_start for loc in system.locations)
    rel = tuple(tuple(sorted({i for f in row for i, _, _ in f.tests})) for row in table)
    return Stepper(system, tuple(table), sum(vbits), vbits, starts, rel=rel)


def _lazy(system: System, observe: frozenset[str]) -> Stepper:
    cache = system.memo.table("lazy_steppers")
    st = cache.get(observe)
    if st is None:
        full = stepper(system)
        idx = {c: i for i, c in enumerate(system.conditions)}
        eager = sum(1 << idx[c] for c in observe)
        for row in full.table:
            for f in row:
                eager |= f.mask & f.clear & full.volatile_mask
        lazy = full.volatile_mask & ~eager
        st = cache[observe] = Stepper(system, full.table, full.volatile_mask,
                                      full.volatile_bits, full.starts,
                                      tuple(b for b in full.volatile_bits if b & eager), lazy,
                                      full.rel, full.index, full.masks)
        if not lazy:
            st = cache[observe] = full
    return st
