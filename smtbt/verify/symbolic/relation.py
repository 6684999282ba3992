"""One step of a system's symbolic transition relation, in the size the SAT solver pays for.

The step ``s -> t`` chooses one transition (a Boolean ``x`` each). Written as ``x -> (pc = src
& tests & updates & ...)`` per transition, Z3 bit-blasts every atom of every transition into
its bits: a 3-bit update ``n' = 5`` is three clauses, a 9-bit ``pc = 41`` nine, and a nav2 tree
of 2,237 transitions, each testing ~7 and updating ~12 node variables, gave 123,000 binary
clauses a step. Z3 internalizes those at every new step of every unrolling (0.3 s a step on
that tree: the BMC, SCC induction and the invariants each pay it again).

So the step names each distinct piece once, with a fresh Boolean per step (:class:`Plan`):

* an *atom* indicator per distinct multi-bit atom (``pc = v``, ``pc' = v``, ``ev' = e``, a test,
  an update): ``a -> atom``;
* a *guard* indicator per distinct guard (its literals and tests): ``g -> guard``;
* an *effect* indicator per distinct effect (its updates and condition sets): ``e -> effect``;
* per transition ``x -> src, x -> tgt, x -> ev, x -> g, x -> e``.

Every indicator is only implied (one-way), never a choice of its own: one set true without its
transition only constrains the state further, and the frames (a variable no chosen transition
writes keeps its value) still name the transitions, so no new behaviour appears; each
transition's indicators force exactly its old conjunction, so none is lost. The step is the same
relation over ``s``, ``t`` and the ``x``; the indicators are existential, like the ``x``.
On that tree the step is now 5 clauses a transition plus each distinct piece once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import z3

from . import scripts, terms

# The encoding and its state copies (:mod:`.encode`, which imports this module) are passed in;
# ``Any`` here keeps the import one way.
Encoding = StateVars = StepVars = Any


# Below this many transitions the step has no indicators (each piece is its term, as in
# :mod:`.kliveness`): the pieces are few and rarely shared, and the deep SCC induction on
# pickup (156 steps of 21 transitions) took 2.7-3.3 s with them, 2.0-2.6 s without.
INDICATORS_FROM = 200


@dataclass(frozen=True)
class Plan:
    """The distinct pieces of a system's transitions, each with its index among the step's
    indicators (:attr:`StepVars.aux`): atoms first, then guards, then effects."""

    atoms: tuple[tuple, ...]          # ("src", pc) ("tgt", pc) ("ev", e) ("test", k, op, v)
    #                                   ("upd", k, op, v)
    guards: tuple[object, ...]        # Guard
    effects: tuple[tuple, ...]        # (updates, sets)
    index: dict

    @property
    def size(self) -> int:
        return len(self.atoms) + len(self.guards) + len(self.effects)


def plan(enc: Encoding) -> Plan:
    """The pieces of ``enc``'s transitions (cached on the encoding)."""
    got = enc.memo.peek("relation_plan")
    if got is not None:
        return got
    atoms: dict[tuple, None] = {}
    guards: dict[object, None] = {}
    effects: dict[tuple, None] = {}
    for tr in enc.transitions:
        atoms[("src", tr.source)] = atoms[("tgt", tr.target)] = atoms[("ev", tr.event)] = None
        for k, op, val in tr.guard.tests:
            atoms[("test", k, op, val)] = None
        for k, op, val in tr.updates:
            atoms[("upd", k, op, val)] = None
        guards[tr.guard] = None
        effects[(tr.updates, tr.sets)] = None
    index: dict = {}
    for n, key in enumerate([*atoms, *(("g", g) for g in guards), *(("e", e) for e in effects)]):
        index[key] = n
    got = Plan(tuple(atoms), tuple(guards), tuple(effects), index)
    enc.memo.put("relation_plan", got)
    return got


def step(enc: Encoding, s: StateVars, t: StateVars, v: StepVars,
         first: bool | None = None) -> list[z3.BoolRef]:
    """The constraints of :meth:`.encode.Encoding.step` (see there and the module docstring)."""
    sysm, ctx = enc.system, enc.ctx
    p = plan(enc)
    aux, index = v.aux, p.index
    and_all, or_any = terms.and_all, terms.or_any
    eff = list(s.conds)
    if enc.volatile_index and first is not True:
        rechoice = or_any(ctx, [terms.eq(s.pc, enc.pc_val(pc)) for pc in enc.starts])
        if first is None:
            rechoice = and_all(ctx, [rechoice, enc.started(s)])
        for j, i in enumerate(enc.volatile_index):
            eff[i] = terms.ite(rechoice, v.inputs[j], s.conds[i])
    out: list[z3.BoolRef] = [or_any(ctx, list(v.choice))]
    check = enc.check

    def imply(a: z3.BoolRef, parts: list[z3.BoolRef]) -> z3.BoolRef:
        return or_any(ctx, [terms.neg(a), and_all(ctx, parts)])

    def atom_term(key: tuple) -> z3.BoolRef:
        kind = key[0]
        if kind == "src":
            return terms.eq(s.pc, enc.pc_val(key[1]))
        if kind == "tgt":
            return terms.eq(t.pc, enc.pc_val(key[1]))
        if kind == "ev":
            return terms.eq(t.ev, enc.ev_val(enc.event_index[key[1]]))
        _, k, op, val = key
        if kind == "test":
            return terms.compare(s.ctrs[k], op, enc.var_val(k, val))
        new = terms.bvadd(s.ctrs[k], enc.var_val(k, val)) if op == "+" else enc.var_val(k, val)
        return terms.eq(t.ctrs[k], new)

    # Without indicators (``v.aux`` empty: :mod:`.kliveness`, whose Horn clauses Spacer solves
    # slower with 4,000 more existential variables a step), each piece is its term.
    flat = not aux
    named: dict = {}

    def piece(key) -> z3.BoolRef:
        return named[key] if flat else aux[index[key]]

    for key in p.atoms:
        if flat:
            named[key] = atom_term(key)
        else:
            out.append(imply(aux[index[key]], [atom_term(key)]))
    for n, g in enumerate(p.guards):
        if check is not None and n % 64 == 0:
            check()
        lits = [eff[enc.cond_index[c]] if val else terms.neg(eff[enc.cond_index[c]])
                for c, val in g.literals]
        parts = lits if g.holds else [terms.neg(and_all(ctx, lits))]
        parts += [piece(("test", k, op, val)) for k, op, val in g.tests]
        if flat:
            named[("g", g)] = and_all(ctx, parts)
        else:
            out.append(imply(aux[index[("g", g)]], parts))
    for updates, sets in p.effects:
        parts = [piece(("upd", k, op, val)) for k, op, val in updates]
        parts += [t.conds[enc.cond_index[c]] if val else terms.neg(t.conds[enc.cond_index[c]])
                  for c, val in sets]
        if flat:
            named[("e", (updates, sets))] = and_all(ctx, parts)
        else:
            out.append(imply(aux[index[("e", (updates, sets))]], parts))
    setters: list[list[z3.BoolRef]] = [[] for _ in sysm.conditions]
    touchers: list[list[z3.BoolRef]] = [[] for _ in sysm.variables]
    ended: list[tuple[z3.BoolRef, dict]] = []   # (choice, indices at its tick's end)
    for n, (x, tr) in enumerate(zip(v.choice, enc.transitions)):
        if check is not None and n % 64 == 0:
            check()
        parts = [piece(("src", tr.source)), piece(("tgt", tr.target)), piece(("ev", tr.event)),
                 piece(("g", tr.guard)), piece(("e", (tr.updates, tr.sets)))]
        for k, _, _ in tr.updates:
            touchers[k].append(x)
        for c, _ in tr.sets:
            setters[enc.cond_index[c]].append(x)
        if tr.script is not None:
            # guard and update expressions over the blackboard variables (.scripts)
            g, new, end = scripts.encode_ended(tr.script, ctx, dict(enumerate(s.ctrs)),
                                               dict(enumerate(enc.var_bits)))
            if end is not None and sysm.derived:
                ended.append((x, end))
            parts.append(g)
            for k, term in new.items():
                touchers[k].append(x)
                parts.append(t.ctrs[k] == term)
        out.append(imply(x, parts))
    # data atoms: a function of the new values, or, where the event ended a tick and the next
    # one's scripts ran before its first event, of the values when the tick ended
    read = list(t.ctrs)
    for x, end in reversed(ended):
        for k, term in end.items():
            read[k] = z3.If(x, term, read[k])
    for name, effect in sysm.derived:
        i = enc.cond_index[name]
        g, _ = scripts.encode(effect, ctx, dict(enumerate(read)), dict(enumerate(enc.var_bits)))
        out.append(t.conds[i] == g)
        setters[i].append(z3.BoolVal(True, ctx))
    for i, xs in enumerate(setters):        # frame: conditions no chosen event writes
        out.append(or_any(ctx, [*xs, terms.eq(t.conds[i], eff[i])]))
    for group in enc.shared:     # transitions alike in source and event: one at a time
        out.append(terms.at_most_one(ctx, [v.choice[i] for i in group]))
    for k, xs in enumerate(touchers):       # frame: variables no chosen event changes
        out.append(or_any(ctx, [*xs, terms.eq(t.ctrs[k], s.ctrs[k])]))
    return out
