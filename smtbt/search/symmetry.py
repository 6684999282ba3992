"""Symmetry: interchangeable parts of a mission, so that the search verifies one tree of each
class of trees that differ only by a renaming of them.

Missions that grow with K repeat a part K times: a position (``GotoP1`` with ``AtP1``), an
object (``Pickup2``, ``Place2``, ``Picked2``, ``Placed2``). A *swap* of two parts renames each
name of one to the name of the same role in the other and back. When the swap maps the mission
(every action's requirement and literals, initial values, volatile conditions, bounds), its
spec (up to the order of ``&`` and ``|`` operands) and the search grammar onto themselves, it
is an *automorphism*: a tree satisfies the spec iff its renaming does, and the grammar derives
one iff it derives the other. The parts are found from the mission's structure, not from its
names (issue 21, item 5: the search must not depend on how a task is written; before, parts
were found by trailing indices, ``GotoP12``, ``GotoA``, so ``DriveNorth``/``DriveSouth`` had
none): for two actions of the same shape, the swap that maps one onto the other is built by
propagation (a literal's condition must map to the matching literal's condition of the image;
a condition's users to the image's users with the same use), everything it does not reach
fixed, and then checked as above. Actions (and conditions no action uses) are grouped into
classes by the swaps that hold with the class's first member; each class's parts (*units*:
the names one swap moves on one side, aligned by role) are interchangeable by the swaps with
the first, which generate every permutation of the units, so a tree's representative is found
without enumerating the group: its canonical text with each class's units renamed in the order
they first occur (:meth:`Symmetry.canonical`).

The search's transposition table keys candidates by that text, so of trees equal up to the
symmetry only the first is expanded and verified; since the others' completions are the
renamings of its completions, exhaustion of a level (and with it the minimality of answers)
is unchanged. Only the paper semantics is handled (its actions are wholly given by the
mission).
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from .. import logic as L
from ..mission import Action, Mission
from ..tree import Hole, Leaf, Node, Tree
from .grammar import Grammar

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
FIELDS = ("requires", "results", "on_running", "on_failure")


@dataclass(frozen=True)
class Symmetry:
    """Classes of interchangeable units: per class, its units (at least two), each the tuple
    of one part's names, aligned by role across the class's units."""

    classes: tuple[tuple[tuple[str, ...], ...], ...]

    def __bool__(self) -> bool:
        return bool(self.classes)

    @functools.cached_property
    def _where(self) -> dict[str, tuple[int, int, int]]:
        return {n: (c, u, r) for c, units in enumerate(self.classes)
                for u, unit in enumerate(units) for r, n in enumerate(unit)}

    def renaming(self, c: int, perm: tuple[int, ...]) -> dict[str, str]:
        """The names of class ``c``'s unit ``u`` to those of unit ``perm[u]``."""
        units = self.classes[c]
        return {n: units[perm[u]][r] for u, unit in enumerate(units) for r, n in enumerate(unit)}

    def canonical(self, text: str) -> str:
        """``text`` (a candidate's canonical form) with each class's units renamed in the
        order they first occur, so that renamings of one tree give one text."""
        if not self.classes:
            return text
        where = self._where
        rename: dict[tuple[int, int], int] = {}
        used: dict[int, int] = {}

        def sub(m: re.Match) -> str:
            name = m.group(0)
            w = where.get(name)
            if w is None:
                return name
            c, u, r = w
            new = rename.get((c, u))
            if new is None:
                new = rename[(c, u)] = used.get(c, 0)
                used[c] = new + 1
            return self.classes[c][new][r]

        return _NAME.sub(sub, text)


NONE = Symmetry(())


def _lits(lits, f) -> frozenset:
    return frozenset((f(c), v) for c, v in lits)


def _mission_key(m: Mission, f) -> tuple:
    acts = frozenset((f(a.name), _lits(a.requires, f), _lits(a.results, f),
                      _lits(a.on_running, f), _lits(a.on_failure, f), a.running_bound,
                      a.may_fail) for a in m.actions)
    return (acts, frozenset(map(f, m.conditions)), _lits(m.init, f),
            frozenset(map(f, m.volatile)), m.running_bound)


def _formula_key(x: L.Formula, f, conditions: frozenset[str]) -> object:
    """A key equal for formulas equal up to renaming by ``f`` and the order of ``&``/``|``."""
    if isinstance(x, L.Atom):
        if x.name in conditions:
            return ("a", f(x.name))
        stem, _, suffix = x.name.rpartition("_")
        return ("a", f(stem) + "_" + suffix)
    if isinstance(x, L.Const):
        return ("c", x.value)
    if isinstance(x, L.Binary) and x.op in ("&", "|"):
        ops: list[object] = []
        stack = [x]
        while stack:
            y = stack.pop()
            if isinstance(y, L.Binary) and y.op == x.op:
                stack += [y.left, y.right]
            else:
                ops.append(_formula_key(y, f, conditions))
        return (x.op, frozenset(ops))
    if isinstance(x, L.Binary):
        return (x.op, _formula_key(x.left, f, conditions), _formula_key(x.right, f, conditions))
    return (type(x).__name__, _formula_key(x.arg, f, conditions))  # Not, Next, Finally, Globally


def _grammar_key(g: Grammar, f) -> frozenset:
    def tree(t: Tree):
        if isinstance(t, Leaf):
            return ("l", f(t.name))
        if isinstance(t, Hole):
            return ("h", t.symbol)
        assert isinstance(t, Node)
        return (t.kind, t.attrs, tuple(tree(c) for c in t.children))
    return frozenset((s, frozenset(tree(p.rhs) for p in prods)) for s, prods in g.rules)


def _mapper(sigma: dict[str, str]):
    return lambda n: sigma.get(n, n)


def _shape(a: Action) -> tuple:
    return tuple(tuple(sorted(v for _, v in getattr(a, f))) for f in FIELDS) + (
        a.running_bound, a.may_fail)


def _uses(m: Mission) -> dict[str, dict[str, frozenset]]:
    """Per condition, per action using it: the (field, value) pairs of that use."""
    out: dict[str, dict[str, set]] = {}
    for a in m.actions:
        for f in FIELDS:
            for c, v in getattr(a, f):
                out.setdefault(c, {}).setdefault(a.name, set()).add((f, v))
    return {c: {a: frozenset(u) for a, u in us.items()} for c, us in out.items()}


def _propagate(m: Mission, x0: str, y0: str, uses) -> dict[str, str] | None:
    """The involution that swaps ``x0`` and ``y0`` (actions, or conditions no action uses)
    and what they force, by propagation; names it does not reach are fixed. None when the
    propagation meets a contradiction or an ambiguity (the caller then finds no swap)."""
    sigma: dict[str, str] = {}
    work: list[str] = []

    def bind(x: str, y: str) -> bool:
        if sigma.get(x, y) != y or sigma.get(y, x) != x:
            return False
        if x not in sigma:
            sigma[x] = y
            sigma[y] = x
            work.append(x)
        return True

    if not bind(x0, y0):
        return None
    while work:
        x = work.pop()
        y = sigma[x]
        ax, ay = m.action(x), m.action(y)
        if ax is not None and ay is not None:
            for f in FIELDS:
                lx, ly = set(getattr(ax, f)), set(getattr(ay, f))
                if len(lx) != len(ly):
                    return None
                free_x = {(c, v) for c, v in lx if c not in sigma}
                free_y = {(c, v) for c, v in ly if c not in sigma}
                for c, v in lx - free_x:
                    if (sigma[c], v) not in ly:
                        return None
                for c, v in free_x & free_y:       # in both: fixed
                    if not bind(c, c):
                        return None
                for value in (False, True):
                    gx = [c for c, v in free_x - free_y if v == value and c not in sigma]
                    gy = [c for c, v in free_y - free_x if v == value and c not in sigma]
                    if len(gx) != len(gy) or len(gx) > 1:
                        return None                 # a mismatch, or ambiguous
                    if gx and not bind(gx[0], gy[0]):
                        return None
        elif ax is None and ay is None:
            if x == y:
                continue
            ux, uy = uses.get(x, {}), uses.get(y, {})
            for a, use in ux.items():
                if a in sigma:
                    if uy.get(sigma[a]) != use:
                        return None
                    continue
                cands = [b for b, u in uy.items() if u == use and (b not in sigma or
                                                                  sigma[b] == a)]
                if not cands:
                    return None
                if len(cands) == 1 and not bind(a, cands[0]):
                    return None
        else:
            return None
    return {k: v for k, v in sigma.items() if k != v}


def _units(first: str, swaps: list[dict[str, str]]) -> tuple[tuple[str, ...], ...] | None:
    """The units of a class from the swaps of its first member with each other member: the
    first unit is what every swap moves (one side of the one swap, for two members), the
    others its images; None unless each swap moves exactly its two units."""
    if len(swaps) == 1:
        sigma = swaps[0]
        side = sorted({first if first in (x, y) else min(x, y)
                       for x, y in sigma.items()})
        unit0 = tuple(side)
    else:
        common = set(swaps[0])
        for sigma in swaps[1:]:
            common &= set(sigma)
        unit0 = tuple(sorted(common))
    if first not in unit0:
        return None
    units = [unit0] + [tuple(sigma[n] for n in unit0) for sigma in swaps]
    names = [n for u in units for n in u]
    if len(names) != len(set(names)):
        return None
    for sigma, u in zip(swaps, units[1:]):
        if set(sigma) != set(unit0) | set(u):
            return None
    return tuple(units)


def find(mission: Mission, formula: L.Formula, grammar: Grammar) -> Symmetry:
    """The classes of interchangeable units of ``mission`` under ``formula`` and ``grammar``
    (module docstring); none outside the paper semantics."""
    if not mission.rules.mission_leaves_only or mission.instances:
        return NONE
    conds = frozenset(mission.conditions)
    uses = _uses(mission)
    ident = _mapper({})
    keys = (_mission_key(mission, ident), _formula_key(formula, ident, conds),
            _grammar_key(grammar, ident))

    def holds(sigma: dict[str, str]) -> bool:
        f = _mapper(sigma)
        return (_mission_key(mission, f), _formula_key(formula, f, conds),
                _grammar_key(grammar, f)) == keys

    shapes: dict[str, tuple] = {a.name: ("a",) + _shape(a) for a in mission.actions}
    for c in mission.conditions:
        if c not in uses:
            shapes[c] = ("c", mission.initial_value(c), c in mission.volatile)
    firsts: list[str] = []
    members: dict[str, list[dict[str, str]]] = {}
    covered: set[str] = set()
    for x in shapes:
        if x in covered:
            continue
        for first in firsts:
            if shapes[first] != shapes[x]:
                continue
            sigma = _propagate(mission, first, x, uses)
            if sigma and holds(sigma):
                members[first].append(sigma)
                covered.update(sigma)
                break
        else:
            firsts.append(x)
            members[x] = []
    classes: list[tuple[tuple[str, ...], ...]] = []
    taken: set[str] = set()
    for first in firsts:
        if not members[first]:
            continue
        units = _units(first, members[first])
        if units is None or any(n in taken for u in units for n in u):
            continue
        taken.update(n for u in units for n in u)
        classes.append(units)
    return Symmetry(tuple(classes))
