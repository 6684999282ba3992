"""Export a compiled :class:`~smtbt.system.System` as a Promela model for Spin (Holzmann, *The
SPIN Model Checker*, 2003), with LTL specs as ``ltl`` claims.

The model is read from the system only (transitions, guards, sets, counters, targets,
``ends_tick``, ``init``, ``volatile``); no BT semantics is re-derived from the tree. State: one
``bool`` per condition, one ``byte`` per action counter, the program counter ``pc`` and the last
event ``ev`` (an ``mtype``, ``none`` before the first event). One loop iteration of the single
process is one ``atomic`` block = exactly one event, so the never claim sees the state right after
each event and nothing in between (Spin does not interleave the claim inside an atomic sequence
that does not block; ours never blocks, since every leaf has an enabled event in every state).
Nondeterministic choices that are not positions of a run happen inside that same block, before
the event: the initial values of conditions whose ``init`` is unknown (when ``ev == none``), and
the volatile conditions at the start of every tick but the first (when ``pc == 0`` and
``ev != none``; the first leaf is only ever re-entered by an event that ends a tick).

Claims are moved by one position (see :func:`spin_ltl`): Spin judges a claim at the initial
state, before any event, so our position 0 is Spin's position 1.
"""

from __future__ import annotations

import re

from .. import logic as L
from ..errors import SmtbtError
from ..system import System, Transition
from .script_tables import atom_cases, data_system, ended_values, script_table

NONE = "none"
# Promela keywords and predefined names, Spin's LTL operator words, names pan.c takes for
# itself, and C keywords (variables become C struct fields in pan.c): a mission name equal to
# one of these gets a trailing underscore in the model; a leading underscore (Spin's own
# names) gets a "u" in front.
_RESERVED = frozenset("""
    active assert atomic bit bool break byte c_code c_decl c_expr c_state c_track chan d_proctype
    d_step do else empty enabled eval false fi full goto hidden if init inline int len local
    mtype nempty never nfull np_ od of pc_value pid print printf printm priority proctype provided
    run select short show skip timeout trace true typedef unless unsigned xr xs hidden
    always eventually until weakuntil stronguntil release implies equivalent next
    U V W X R M F G
    none pc ev main now state trail Claim
    auto case char const continue default double enum extern float for long register return
    signed sizeof static struct switch union void volatile while
""".split())
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def _ident(name: str) -> str:
    """A variable's name as a C identifier (``Sequence@3.idx`` -> ``Sequence_3_idx``)."""
    out = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return out if out[:1].isalpha() else "v" + out
_MTYPE_LIMIT = 255


class Names:
    """The Promela identifier of every condition, counter and event of a system (deterministic)."""

    def __init__(self, system: System) -> None:
        taken = set(_RESERVED)

        def fresh(name: str) -> str:
            if not _IDENT.match(name):     # a BT.CPP name: bt_demo::Pick_s, arm/close_f
                name = re.sub(r"[^A-Za-z0-9_]", "_", name)
                name = name if name[:1].isalpha() or name[:1] == "_" else "v" + name
            out = "u" + name if name.startswith("_") else name
            while out in taken:
                out += "_"
            taken.add(out)
            return out

        self.events = {e: fresh(e) for e in system.events}
        derived = {c for c, _ in system.derived}
        self.conds = {}
        for c in system.conditions:      # a data atom ({battery} < 20) is a bool data<k>
            self.conds[c] = fresh(f"data{len(self.conds)}" if c in derived else c)
        self.vars = [fresh(_ident(v.name)) for v in system.variables]

    def atom(self, name: str) -> str:
        """The Promela expression of an LTL atom (an event or a condition)."""
        if name in self.events:
            return f"(ev == {self.events[name]})"
        if name in self.conds:
            return self.conds[name]
        raise SmtbtError(f"atom {name!r} is neither an event nor a condition of the mission")


def to_promela(system: System, claims: dict[str, L.Formula],
               spec_source: str | None = None) -> str:
    """The Promela model of ``system`` with one ``ltl NAME { ... }`` claim per entry of ``claims``.

    Pure and deterministic. Raises :class:`SmtbtError` for a claim that uses ``X`` (Debian's
    Spin rejects it), a claim name that is not an identifier, or a data atom over more than
    :data:`.script_tables.MAX_ATOM_ROWS` valuations (at the atom's line and column in ``spec_source``).

    A data atom of a claim (``{battery} < 20``) is a ``bool`` of the model, assigned in every
    event's atomic step from the variables, as the engines recompute it (:func:`_atoms`).
    """
    system = data_system(system, claims, "the promela export", spec_source)
    names = Names(system)
    ltl = []
    for cname, formula in claims.items():
        if not _IDENT.match(cname) or cname in _RESERVED:
            raise SmtbtError(f"claim name {cname!r} is not a usable Promela identifier")
        ltl.append(f"ltl {cname} {{ {spin_ltl(formula, names)} }}")
    if len(system.events) + 1 > _MTYPE_LIMIT:
        raise SmtbtError(f"too many events for a Promela mtype ({len(system.events)})")
    for t in system.transitions:
        if system.locations[t.target].tick_start != t.ends_tick:
            raise SmtbtError("internal: a transition's ends_tick disagrees with its target")
    pc_type = "byte" if len(system.locations) < 256 else "short"
    out = [f"/* smtbt model of mission {system.mission.name}: {_comment(system)} */",
           f"/* one atomic step per event; ev == {NONE} only in the initial state */", ""]
    out.append("mtype = { " + ", ".join([NONE] + [names.events[e] for e in system.events])
               + " };")
    derived = dict(system.derived)
    for c, init in zip(system.conditions, system.init):
        note = "  /* chosen before the first event */" if init is None else ""
        if c in derived:
            note = f"  /* the data atom {c.replace('*/', '* /')}, after each event */"
        out.append(f"bool {names.conds[c]} = {'true' if init else 'false'};{note}")
    first_pc, first_vals = system.initial[0]
    for k, v in enumerate(system.variables):
        out.append(f"{_int_type(v.size)} {names.vars[k]} = {first_vals[k]};   "
                   f"/* {v.name}: 0..{v.size - 1} */")
    out.append(f"{pc_type} pc = {first_pc};")
    out.append(f"mtype ev = {NONE};")
    out += ["", "active proctype bt() {", "  do", "  :: atomic {"]
    free = [names.conds[c] for c, v in zip(system.conditions, system.init) if v is None]
    if free:
        out.append(f"       if :: ev == {NONE} ->")
        out += [f"         {_choose(v)}" for v in free]
        out.append("       :: else -> skip")
        out.append("       fi;")
    if len(system.initial) > 1:    # several ways to start: chosen before the first event
        out.append(f"       if :: ev == {NONE} ->")
        out.append("         if")
        for pc, vals in system.initial:
            sets = [f"{names.vars[k]} = {x}" for k, x in enumerate(vals)] + [f"pc = {pc}"]
            out.append(f"         :: {'; '.join(sets)}")
        out.append("         fi")
        out.append("       :: else -> skip")
        out.append("       fi;")
    vol = [names.conds[c] for c in system.volatile]
    starts = [loc.index for loc in system.locations if loc.tick_start]
    if vol and starts:       # (a tree of script nodes alone may have no leaf a tick starts at)
        at = " || ".join(f"pc == {pc}" for pc in starts)
        out.append(f"       if :: ({at}) && ev != {NONE} ->   /* a tick starts */")
        out += [f"         {_choose(v)}" for v in vol]
        out.append("       :: else -> skip")
        out.append("       fi;")
    out.append("       if")
    cache: dict = {}
    for t in system.transitions:
        for row in script_table(t, system, "the promela export"):
            tests, writes = row
            out.append(f"       :: {_guard(t, system, names, tests)} ->")
            atoms = _atoms(t, system, names, row, cache)
            out.append(f"          {_effect(t, names, writes, atoms)}")
    out.append("       :: else -> assert(false)   /* no event enabled: cannot happen */")
    out += ["       fi", "     }", "  od", "}", ""]
    out += ltl
    return "\n".join(out) + "\n"


def _comment(system: System) -> str:
    from ..tree import to_text
    return to_text(system.tree).replace("*/", "* /")


def _choose(var: str) -> str:
    return f"if :: {var} = true :: {var} = false fi;"


def _int_type(size: int) -> str:
    """The smallest Promela integer type that holds ``0 .. size - 1``."""
    return "byte" if size <= 256 else "short" if size <= 32768 else "int"


def _guard(t: Transition, system: System, names: Names, script: tuple = ()) -> str:
    parts = [f"pc == {t.source}"]
    lits = [names.conds[c] if v else f"!{names.conds[c]}" for c, v in t.guard.literals]
    if t.guard.holds:
        parts += lits
    elif lits:
        parts.append("!(" + " && ".join(lits) + ")")
    else:
        parts.append("false")  # the negation of an empty conjunction
    for k, op, v in t.guard.tests + script:
        parts.append(f"{names.vars[k]} {op} {v}")
    return "(" + " && ".join(parts) + ")"


def _atoms(t: Transition, system: System, names: Names, row,
           cache: dict) -> tuple[list[str], bool]:
    """The assignments of the data atoms after ``t`` (one table row), and whether they come
    before the event's updates. As :meth:`smtbt.explore.Stepper.fire`: an atom reads the
    values after the event; where ``t`` ended a tick whose steps go on into the next
    (``Effect.tick_end``), the values when the tick returned: the ending tick's writes (known
    in the row, so fixed in the expression) over the start values (so assigned before the
    updates). ``cache``: the expressions made so far, by atom and fixed values."""
    if not system.derived:
        return [], False
    fixed = ended_values(t, system, row)
    sets = []
    for c, e in system.derived:
        at = {i: v for i, v in (fixed or {}).items() if i in e.indices}
        key = (c, tuple(sorted(at.items())))
        if key not in cache:
            cache[key] = atom_cases(e, system, at, names.vars.__getitem__)
        sets.append(f"{names.conds[c]} = ({cache[key]})")
    return sets, fixed is not None


def _effect(t: Transition, names: Names, script: tuple = (),
            atoms: tuple[list[str], bool] = ([], False)) -> str:
    out = [f"ev = {names.events[t.event]}"]
    out += [f"{names.conds[c]} = {'true' if v else 'false'}" for c, v in t.sets]
    sets, before = atoms
    if before:
        out += sets
    for k, op, v in t.updates:
        out.append(f"{names.vars[k]} = {names.vars[k]} + {v}" if op == "+" else
                   f"{names.vars[k]} = {v}")
    out += [f"{names.vars[k]} = {v}" for k, v in script]    # after the updates, as in System
    if not before:
        out += sets
    out.append(f"pc = {t.target}")
    end = "   /* the tick ends */" if t.ends_tick else ""
    return "; ".join(out) + end


# --- the LTL translation -------------------------------------------------------------------
#
# Our run is w = w0 w1 ...; Spin's word is w' = s0 w0 w1 ..., where s0 is the initial state, the
# only position where `none` holds. So w'^(i+1) = w^i, and a formula psi without `none` holds at
# w', i+1 iff it holds at w, i. T is defined on the NNF of phi (operators & | U R, negation on
# atoms only), and we show w', 0 |= T(phi) iff w, 0 |= phi:
#  * p propositional: T(p) = none U (!none & p). Position 0 is none and position 1 is not, so
#    this holds iff p holds at w', 1, i.e. at w, 0.
#  * T(a & b) = T(a) & T(b), T(a | b) = T(a) | T(b): pointwise, by induction.
#  * T(a U b) = (none | a) U (!none & b): a witness j must have !none, so j = k+1 with b at
#    w, k; positions m < j are 0 (none holds) or m'+1 with m' < k, where a must hold at w, m'.
#    That is exactly w, 0 |= a U b. F a = true U a gives T(F a) = F(!none & a).
#  * T(a R b) = (!none & a) R (none | b): for every j, none | b holds at j, or !none & a holds at
#    some m < j. j = 0 is covered by none; for j = k+1 this reads: b at w, k, or a at w, m' for
#    some m' < k (m = 0 is excluded by !none). That is w, 0 |= a R b. G a = false R a gives
#    T(G a) = G(none | a).
# a and b inside U/R are unchanged: they are only judged at positions >= 1. X cannot be moved
# this way without X itself (X phi would be T(X phi) = X X phi), and Debian's Spin 6.5.2 is built
# without X (no -DNXT), so a formula with X is refused.


NONE_ATOM = L.Atom("<none>")   # not a mission name: the atom "no event yet" of Spin's position 0
_LIVE = L.Not(NONE_ATOM)


def spin_ltl(formula: L.Formula, names: Names) -> str:
    """Spin's text of T(formula): the claim judged from Spin's initial state (see above)."""
    return spin_text(shift(formula), names)


def shift(formula: L.Formula) -> L.Formula:
    """T(formula) over our atoms and :data:`NONE_ATOM`; raises for a formula with ``X``."""
    if L.has_next(formula):
        raise SmtbtError(f"Spin cannot check X (Debian's Spin is built without it): "
                         f"{L.to_text(formula)}")
    return _top(L.nnf(formula))


def _top(f: L.Formula) -> L.Formula:
    if L.is_propositional(f):
        if isinstance(f, L.Const):
            return f  # the word always has a position 1
        return L.Until(NONE_ATOM, L.And(_LIVE, f))
    assert isinstance(f, L.Binary), f
    if f.op in ("&", "|"):
        return L.Binary(f.op, _top(f.left), _top(f.right))
    if f.op == "U":
        left = L.TRUE if f.left == L.TRUE else L.Or(NONE_ATOM, f.left)
        return L.Until(left, L.And(_LIVE, f.right))
    if f.op == "R":
        left = L.FALSE if f.left == L.FALSE else L.And(_LIVE, f.left)
        return L.Release(left, L.Or(NONE_ATOM, f.right))
    raise SmtbtError(f"internal: unexpected NNF operator {f.op!r}")


def spin_text(f: L.Formula, names: Names) -> str:
    """Spin's spelling of a formula over our atoms and :data:`NONE_ATOM` (``[]`` for
    ``false R``, ``<>`` for ``true U``, ``V`` for ``R``)."""
    if isinstance(f, L.Const):
        return "true" if f.value else "false"
    if isinstance(f, L.Atom):
        return f"(ev == {NONE})" if f == NONE_ATOM else names.atom(f.name)
    if isinstance(f, L.Not):
        return f"!{spin_text(f.arg, names)}"
    if isinstance(f, L.Binary):
        if f.op == "U" and f.left == L.TRUE:
            return f"(<> {spin_text(f.right, names)})"
        if f.op == "R" and f.left == L.FALSE:
            return f"([] {spin_text(f.right, names)})"
        op = {"&": "&&", "|": "||", "U": "U", "R": "V"}.get(f.op)
        if op is None:
            raise SmtbtError(f"internal: unexpected NNF operator {f.op!r}")
        return f"({spin_text(f.left, names)} {op} {spin_text(f.right, names)})"
    raise SmtbtError(f"internal: not an NNF formula: {f!r}")


def export(system: System, formula: L.Formula, spec_source: str | None = None) -> str:
    """The registry's entry point: the model with ``formula`` as the claim ``spec``."""
    return to_promela(system, {"spec": formula}, spec_source)
