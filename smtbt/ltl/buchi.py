"""LTL to generalised Büchi automata by the tableau of Gerth, Peled, Vardi and Wolper
("Simple On-the-fly Automatic Verification of Linear Temporal Logic", PSTV 1995).

The automaton is state-labelled: a run ``q0 q1 ...`` reads position ``i`` in state ``qi``, and
position ``i`` must satisfy every literal of ``qi`` (``pos`` atoms true, ``neg`` atoms false).
It accepts when it visits every set of ``acceptance`` infinitely often (one set per ``U``
subformula: states that do not promise it, or fulfil it now). The explicit engine and the
symbolic provers read this one construction.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .. import logic as L


@dataclass(frozen=True, slots=True)
class Buchi:
    size: int
    initial: frozenset[int]
    succ: tuple[frozenset[int], ...]
    pos: tuple[frozenset[str], ...]        # atoms that must hold at the position read
    neg: tuple[frozenset[str], ...]        # atoms that must not hold there
    acceptance: tuple[frozenset[int], ...]

    def accepts_all(self) -> bool:
        return not self.acceptance


_INIT = -1
# Kinds of interned subformulas.
_TRUE, _FALSE, _POS, _NEG, _AND, _OR, _NEXT, _UNTIL, _RELEASE = range(9)


class _Table:
    """Subformulas of an NNF formula interned as integers, so the tableau's sets hash cheaply
    (frozen dataclasses recompute their hash on every lookup)."""

    def __init__(self) -> None:
        self.ids: dict[L.Formula, int] = {}
        self.kind: list[int] = []
        self.args: list[tuple[int, ...]] = []
        self.atom: list[str | None] = []
        self.negation: dict[int, int] = {}       # literal id -> id of the opposite literal

    def intern(self, f: L.Formula) -> int:
        # Iterative post-order: children first.
        stack = [(f, False)]
        while stack:
            g, ready = stack.pop()
            if g in self.ids:
                continue
            kids = _children(g)
            if not ready and kids:
                stack.append((g, True))
                stack.extend((k, False) for k in kids)
                continue
            self._add(g, tuple(self.ids[k] for k in kids))
        return self.ids[f]

    def _add(self, g: L.Formula, args: tuple[int, ...]) -> None:
        if isinstance(g, L.Const):
            kind, atom = (_TRUE if g.value else _FALSE), None
        elif isinstance(g, L.Atom):
            kind, atom = _POS, g.name
        elif isinstance(g, L.Not) and isinstance(g.arg, L.Atom):
            kind, atom, args = _NEG, g.arg.name, ()
        elif isinstance(g, L.Next):
            kind, atom = _NEXT, None
        elif isinstance(g, L.Binary) and g.op in _BINARY_KIND:
            kind, atom = _BINARY_KIND[g.op], None
        else:
            raise TypeError(f"not in negation normal form: {g!r}")
        i = self.ids[g] = len(self.kind)
        self.kind.append(kind)
        self.args.append(args)
        self.atom.append(atom)
        if kind in (_POS, _NEG):
            other = L.Not(g) if kind == _POS else g.arg
            if other in self.ids:
                self.negation[i] = self.ids[other]
                self.negation[self.ids[other]] = i


_BINARY_KIND = {"&": _AND, "|": _OR, "U": _UNTIL, "R": _RELEASE}


def _children(g: L.Formula) -> tuple[L.Formula, ...]:
    if isinstance(g, L.Not) and isinstance(g.arg, L.Atom):
        return ()
    if isinstance(g, L.UNARY):
        return (g.arg,)
    if isinstance(g, L.Binary):
        return (g.left, g.right)
    return ()


CHECK_EVERY = 256          # tableau nodes between two calls of ``check`` (a clock read)
_TRANSLATED: dict[tuple, Buchi] = {}
CACHE_SIZE = 4096


def translate(formula: L.Formula, exclusive: frozenset[str] = frozenset(),
              check: Callable[[], None] | None = None) -> Buchi:
    """A generalised Büchi automaton accepting exactly the words that satisfy ``formula``.

    ``exclusive`` names atoms of which at most one holds at any position (the events: one per
    position). The tableau drops nodes that promise two of them, which keeps automata of
    specs over many events small; the language over words that respect exclusivity is unchanged.

    The tableau may be exponential in the formula: ``check`` (a caller's time limit) is called
    every :data:`CHECK_EVERY` tableau nodes and stops the construction by raising. Cached by
    (formula, exclusive); a construction stopped so leaves nothing in the cache.
    """
    key = (formula, exclusive)
    got = _TRANSLATED.get(key)
    if got is None:
        got = _translate(formula, exclusive, check)
        if len(_TRANSLATED) >= CACHE_SIZE:
            _TRANSLATED.clear()
        _TRANSLATED[key] = got
    return got


def _translate(formula: L.Formula, exclusive: frozenset[str],
               check: Callable[[], None] | None) -> Buchi:
    t = _Table()
    root = t.intern(L.nnf(formula))
    kind, args, atom = t.kind, t.args, t.atom
    untils = [i for i in range(len(kind)) if kind[i] == _UNTIL]
    literal = {_TRUE, _FALSE, _POS, _NEG}
    done: list[tuple[set[int], frozenset[int], frozenset[int]]] = []  # incoming, old, next
    index: dict[tuple, int] = {}
    # A node under construction: (incoming, new, old, next).
    stack: list[tuple[set[int], set[int], set[int], set[int]]] = [({_INIT}, {root}, set(), set())]
    steps = 0
    while stack:
        steps += 1
        if check is not None and steps % CHECK_EVERY == 0:
            check()
        incoming, new, old, nxt = stack.pop()
        if not new:
            # Nodes with the same literals, the same obligations for the next position and the
            # same membership in every acceptance set are bisimilar: merge them (plain GPVW
            # merges only nodes with equal Old sets, keeping many copies of one state).
            lits = frozenset(i for i in old if kind[i] in literal)
            key = (lits, frozenset(nxt),
                   tuple(u not in old or args[u][1] in old for u in untils))
            if key in index:
                done[index[key]][0].update(incoming)
                continue
            index[key] = len(done)
            done.append((incoming, frozenset(old), frozenset(nxt)))
            stack.append(({len(done) - 1}, set(nxt), set(), set()))
            continue
        eta = new.pop()
        if eta in old:
            stack.append((incoming, new, old, nxt))
            continue
        k = kind[eta]
        if k in literal:
            if k == _FALSE or t.negation.get(eta, -1) in old:
                continue  # contradiction: drop the node
            if k == _POS and atom[eta] in exclusive and any(
                    kind[g] == _POS and atom[g] in exclusive for g in old):
                continue  # two events at one position
            if k != _TRUE:
                old.add(eta)
            stack.append((incoming, new, old, nxt))
            continue
        old.add(eta)
        if k == _NEXT:
            nxt.add(args[eta][0])
            stack.append((incoming, new, old, nxt))
        elif k == _AND:
            new.update(a for a in args[eta] if a not in old)
            stack.append((incoming, new, old, nxt))
        else:
            a, b = args[eta]
            other = (set(incoming), set(new), set(old), set(nxt))
            if k == _OR:
                first, second = {a}, {b}
            elif k == _UNTIL:                  # a U b = b | (a & X(a U b))
                first, second = {a}, {b}
                nxt.add(eta)
            else:                              # a R b = b & (a | X(a R b))
                first, second = {b}, {a, b}
                nxt.add(eta)
            new.update(first - old)
            other[1].update(second - other[2])
            stack.append((incoming, new, old, nxt))
            stack.append(other)

    n = len(done)
    succ: list[set[int]] = [set() for _ in range(n)]
    initial = set()
    for j, (incoming, _, _) in enumerate(done):
        for i in incoming:
            (initial.add(j) if i == _INIT else succ[i].add(j))
    pos = tuple(frozenset(atom[g] for g in old if kind[g] == _POS) for _, old, _ in done)
    neg = tuple(frozenset(atom[g] for g in old if kind[g] == _NEG) for _, old, _ in done)
    acceptance = tuple(frozenset(j for j, (_, old, _) in enumerate(done)
                                 if u not in old or args[u][1] in old) for u in untils)
    return Buchi(n, frozenset(initial), tuple(frozenset(x) for x in succ), pos, neg, acceptance)
