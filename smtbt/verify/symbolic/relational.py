"""A liveness proof by abstract interpretation: the product with the node variables exact and
the conditions Cartesian, and no fair cycle in its graph.

An abstract position is a key (location, automaton state, the node variables' values) with,
per condition, the values it may have there (two bit masks: may be true, may be false),
joined over every way in. The transfer of a transition is :mod:`.cartesian`'s (filter by guard
and tests, apply updates and sets, re-choose the volatile inputs at a tick's start, move the
automaton by the labels that can hold), but the variables stay one tuple of values per key
instead of a set of values each: the key keeps every relation between them ("the
PipelineSequence is at its third child only while the DistanceController's child runs", "the
outer RecoveryNode's count is at least the inner one's"), which the Cartesian invariant loses.
A variable of more than :data:`TRACKED` values (a counter's range) is not kept: any value.

Why it proves: every reachable product position is in some key (the keys over-approximate the
product: induction on the run, each concrete step is one of the key's transitions from a
state its masks allow), and each concrete step is an edge between the keys of its two
positions. So an accepting run of the product (a lasso that stays in a fair automaton SCC and
meets every acceptance set infinitely often) is an abstract cycle inside one SCC of the key
graph whose automaton states meet every acceptance set. When no SCC of the graph restricted
to a fair automaton SCC does, no run is accepted and the spec holds. The converse does not
hold (a key's masks join several ways in, and a cycle of keys need not be a run), so a fair
cycle found says nothing: the other methods go on.

Why here: on nav2's trees the liveness specs (``G F a -> G F b``, ``F (root_s | root_f)``)
hold because retry counts and child indices move in one direction while the automaton waits;
SCC induction with the Cartesian invariant finds cycles through states that no run reaches
(``docs/engines.md``, "nav2's shipped trees"), and k-liveness through Spacer runs out of time.
Here, no solver is needed. The keys are never the explicit engine's states (conditions are
joined per key) and nothing is read from that engine. Not for systems with scripts or data
atoms (their updates are expressions), and not past :data:`MAX_KEYS` keys or the deadline: then
``None``, no verdict.
"""

from __future__ import annotations

import time
from typing import Callable

from ... import logic as L
from ...ltl.buchi import Buchi, translate
from ...ltl.sccs import sccs
from .encode import Encoding
from .proof import Proof, deadline_check
from .scc_induction import fair_sccs, universal

METHOD = "relational"
CYCLE = "the abstract product has a fair cycle"

TRACKED = 64          # a variable of more values is not kept (any value), as in .cartesian
MAX_KEYS = 200_000    # more abstract positions than this: give up (memory and time)

_Key = tuple[int, int, int]     # (location, automaton state, the variable values packed)


def packer(system) -> tuple[Callable[[tuple[int, ...]], int], list[tuple[int, int]]]:
    """The node variables' values as one int (each tracked variable its bits, a wide one
    none: any value), for hashing keys fast; and per variable (offset, value mask)."""
    fields, off = [], 0
    for v in system.variables:
        if v.size > TRACKED:
            fields.append((0, 0))
            continue
        width = max(1, (v.size - 1).bit_length())
        fields.append((off, (1 << width) - 1))
        off += width

    def pack(vals: tuple[int, ...]) -> int:
        return sum(x << o for (o, m), x in zip(fields, vals) if m)
    return pack, fields


def _transfer_tables(enc: Encoding, aut: Buchi, avoid: frozenset[str]):
    """Per transition: its condition masks; per automaton state: its label's masks."""
    sysm, ci = enc.system, enc.cond_index
    trans = []
    for t in sysm.transitions:
        if t.event in avoid:
            continue
        pos = sum(1 << ci[c] for c, v in t.guard.literals if v)
        neg = sum(1 << ci[c] for c, v in t.guard.literals if not v)
        st = sum(1 << ci[c] for c, v in t.sets if v)
        sf = sum(1 << ci[c] for c, v in t.sets if not v)
        trans.append((t, pos, neg, st, sf))
    labels = []
    for r in range(aut.size):
        lp = sum(1 << ci[x] for x in aut.pos[r] if x in ci)
        ln = sum(1 << ci[x] for x in aut.neg[r] if x in ci)
        ev_pos = frozenset(x for x in aut.pos[r] if x not in ci)
        ev_neg = frozenset(x for x in aut.neg[r] if x not in ci)
        labels.append((lp, ln, ev_pos, ev_neg))
    return trans, labels


def key_graph(enc: Encoding, aut: Buchi, avoid: frozenset[str],
              deadline: float | None = None, stop: frozenset[int] = frozenset()):
    """The abstract positions (key -> (may-be-true mask, may-be-false mask) of the
    conditions), the edges between them, and None; or, as soon as a key's automaton state is
    in ``stop``, the graph so far and that key. None: not built (scripts, data atoms, more
    than :data:`MAX_KEYS` keys, the deadline)."""
    sysm = enc.system
    if sysm.derived or any(t.script is not None for t in sysm.transitions):
        return None
    sizes = [v.size for v in sysm.variables]
    wide = [s > TRACKED for s in sizes]
    pack, fields = packer(sysm)
    vol = sum(1 << i for i in enc.volatile_index)
    pre = aut.size                                  # the automaton before the first event
    t0 = f0 = 0
    for i, v in enumerate(sysm.init):
        if v is None or v:
            t0 |= 1 << i
        if v is None or not v:
            f0 |= 1 << i
    trans, labels = _transfer_tables(enc, aut, avoid)
    out_of: dict[int, list] = {}
    for row in trans:
        out_of.setdefault(row[0].source, []).append(row)
    starts = [loc.tick_start for loc in sysm.locations]
    succ = [sorted(aut.succ[q]) for q in range(aut.size)] + [sorted(aut.initial)]
    ops = {"==": int.__eq__, "!=": int.__ne__, "<": int.__lt__, "<=": int.__le__,
           ">": int.__gt__, ">=": int.__ge__}

    moves: dict[tuple, list] = {}      # (pc, values, masks) -> the system's steps: the
    #                                    automaton state does not change them (shared by all)

    tmask = {pc: sum(fields[k][1] << fields[k][0] for k in {
        k for row in rows for k, _, _ in row[0].guard.tests if not wide[k]})
        for pc, rows in out_of.items()}        # the bits of the variables its tests read
    passing: dict[tuple, list] = {}    # (pc, the values its tests read) -> transitions
    # per transition, its updates on the packed values: (offset, field mask, value mask,
    # value, size, adds?)
    bits = {id(row[0]): [(fields[k][0], fields[k][1] << fields[k][0], fields[k][1], val,
                          sizes[k], op == "+")
                         for k, op, val in row[0].updates if not wide[k]] for row in trans}

    def passes(t, vals: int) -> bool:
        return all(wide[k] or ops[op](vals >> fields[k][0] & fields[k][1], val)
                   for k, op, val in t.guard.tests)

    def system_steps(pc: int, vals: int, T: int, F: int) -> list:
        """(target, values, masks, event) after each transition out of ``pc``."""
        got = []
        pk = (pc, vals & tmask.get(pc, 0))
        rows = passing.get(pk)
        if rows is None:
            rows = passing[pk] = [row for row in out_of.get(pc, ()) if passes(row[0], vals)]
        for t, pos, neg, st, sf in rows:
            g = t.guard
            tt, ff = T, F
            if g.holds:
                if (tt & pos) != pos or (ff & neg) != neg:
                    continue
                tt &= ~neg
                ff &= ~pos
            elif (pos or neg) and (pos & tt & ~ff) == pos and (neg & ff & ~tt) == neg:
                continue                             # every literal surely true: no failure
            nv = vals
            for off, fmask, vmask, val, size, adds in bits[id(t)]:
                if adds:
                    x = (nv >> off & vmask) + val
                    if x >= size:
                        break
                else:
                    x = val
                nv = nv & ~fmask | x << off
            else:
                got.append((t.target, nv, (tt | st) & ~sf, (ff | sf) & ~st, t.event))
        return got

    aut_moves: dict[tuple[int, str], list] = {}   # (q, event) -> the states it may move to

    def fire(pc: int, q: int, vals: int, T: int, F: int):
        """The (key, masks) after each transition out of ``pc`` and automaton move."""
        if starts[pc] and q != pre:                  # a new tick re-chooses the inputs
            T |= vol
            F |= vol
        mk = (pc, vals, T, F)
        steps = moves.get(mk)
        if steps is None:
            steps = moves[mk] = system_steps(pc, vals, T, F)
        for target, nvals, tt, ff, ev in steps:
            rs = aut_moves.get((q, ev))
            if rs is None:
                rs = aut_moves[(q, ev)] = [
                    (r, lp, ln) for r in succ[q]
                    for lp, ln, ep, en in [labels[r]]
                    if not (ep and (len(ep) > 1 or ev not in ep)) and ev not in en]
            for r, lp, ln in rs:
                if (tt & lp) == lp and (ff & ln) == ln:
                    yield (target, r, nvals), (tt & ~ln), (ff & ~lp)

    masks: dict[_Key, tuple[int, int]] = {}
    edges: dict[_Key, set[_Key]] = {}
    work: list[_Key] = []
    for pc, vals in sysm.initial:
        key = (pc, pre, pack(vals))
        if key not in masks:
            masks[key] = (t0, f0)
            work.append(key)
    steps = 0
    while work:
        steps += 1
        if steps % 512 == 0 and (len(masks) > MAX_KEYS or (
                deadline is not None and time.perf_counter() > deadline)):
            return None
        key = work.pop()
        T, F = masks[key]
        # the masks only grow, and a key is fired again whenever its masks change: its last
        # firing, from its final masks, gives its edges
        out = edges[key] = set()
        for nkey, nt, nf in fire(key[0], key[1], key[2], T, F):
            out.add(nkey)
            if stop and nkey[1] in stop:
                return masks, edges, nkey
            old = masks.get(nkey)
            if old is None:
                masks[nkey] = (nt, nf)
                work.append(nkey)
            elif (old[0] | nt, old[1] | nf) != old:
                masks[nkey] = (old[0] | nt, old[1] | nf)
                work.append(nkey)
    return masks, edges, None


def fair_cycle_free(enc: Encoding, aut: Buchi, fair: list[frozenset[int]],
                    avoid: frozenset[str], deadline: float | None = None) -> bool | None:
    """True when the key graph has no cycle inside a fair automaton SCC ``C`` whose automaton
    states meet every acceptance set (then no run of the product is accepted: the spec holds);
    False when it has one (no verdict); None when the graph was not built."""
    # a universal state (the ``true`` sink after a safety violation) loops on every letter:
    # a key there has a successor there (every location has a next event when none is
    # avoided), so reaching one is a fair cycle, and the graph need not be finished
    stop = frozenset() if avoid else frozenset(
        q for c in fair for q in c if universal(aut, frozenset([q])))
    got = key_graph(enc, aut, avoid, deadline, stop)
    if got is None:
        return None
    _, edges, hit = got
    if hit is not None:
        return False
    for comp in fair:
        nodes = [k for k in edges if k[1] in comp]
        inside = set(nodes)

        def succ(v: _Key, inside=inside) -> list[_Key]:
            return [w for w in edges[v] if w in inside]

        for scc in sccs(nodes, succ):
            if len(scc) == 1 and scc[0] not in edges[scc[0]]:
                continue                             # no cycle through it
            qs = {k[1] for k in scc}
            if all(qs & acc for acc in aut.acceptance):
                return False
        if deadline is not None and time.perf_counter() > deadline:
            return None
    return True


def attempt(enc: Encoding, formula: L.Formula, avoid: frozenset[str],
            deadline: float | None = None) -> Proof:
    """The proof, as the engine's other methods report one: proved (depth: the abstract
    positions), or undecided with the reason."""
    aut = translate(L.Not(formula), frozenset(enc.events),
                    deadline_check(deadline, "translating the spec into an automaton"))
    fair = fair_sccs(aut)
    if not fair:
        return Proof(True, METHOD, 0)
    got = fair_cycle_free(enc, aut, fair, avoid, deadline)
    if got is None:
        return Proof(None, METHOD, 0, "no abstract product (scripts, data atoms, more than "
                     f"{MAX_KEYS} positions or time)")
    if not got:
        return Proof(None, METHOD, 0, CYCLE)
    return Proof(True, METHOD, 0)

