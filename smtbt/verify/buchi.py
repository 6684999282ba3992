"""LTL to generalised Büchi automata by the tableau of Gerth, Peled, Vardi and Wolper
("Simple On-the-fly Automatic Verification of Linear Temporal Logic", PSTV 1995).

The automaton is state-labelled: a run ``q0 q1 ...`` reads position ``i`` in state ``qi``, and
position ``i`` must satisfy every literal of ``qi`` (``pos`` atoms true, ``neg`` atoms false).
It accepts when it visits every set of ``acceptance`` infinitely often (one set per ``U``
subformula: states that do not promise it, or fulfil it now). The explicit engine and the
symbolic provers read this one construction.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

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


class _Node:
    __slots__ = ("incoming", "new", "old", "next")

    def __init__(self, incoming: set[int], new: set, old: set, nxt: set) -> None:
        self.incoming = incoming
        self.new = new
        self.old = old
        self.next = nxt

    def split(self) -> "_Node":
        return _Node(set(self.incoming), set(self.new), set(self.old), set(self.next))


_INIT = -1


def _is_literal(f: L.Formula) -> bool:
    return isinstance(f, (L.Atom, L.Const)) or (isinstance(f, L.Not) and isinstance(f.arg, L.Atom))


def _negate_literal(f: L.Formula) -> L.Formula:
    if isinstance(f, L.Atom):
        return L.Not(f)
    if isinstance(f, L.Not):
        return f.arg
    assert isinstance(f, L.Const)
    return L.Const(not f.value)


@functools.lru_cache(maxsize=4096)
def translate(formula: L.Formula, exclusive: frozenset[str] = frozenset()) -> Buchi:
    """A generalised Büchi automaton accepting exactly the words that satisfy ``formula``.

    ``exclusive`` names atoms of which at most one holds at any position (the events: one per
    position). The tableau drops nodes that promise two of them, which keeps automata of
    specs over many events small; the language over words that respect exclusivity is unchanged.
    """
    f = L.nnf(formula)
    done: list[_Node] = []
    index: dict[tuple[frozenset, frozenset], int] = {}
    stack = [_Node({_INIT}, {f}, set(), set())]
    while stack:
        node = stack.pop()
        if not node.new:
            key = (frozenset(node.old), frozenset(node.next))
            if key in index:
                done[index[key]].incoming |= node.incoming
                continue
            index[key] = len(done)
            done.append(node)
            stack.append(_Node({len(done) - 1}, set(node.next), set(), set()))
            continue
        eta = node.new.pop()
        if eta in node.old:
            stack.append(node)
            continue
        if _is_literal(eta):
            if eta == L.FALSE or _negate_literal(eta) in node.old:
                continue  # contradiction: drop the node
            if isinstance(eta, L.Atom) and eta.name in exclusive and any(
                    isinstance(g, L.Atom) and g.name in exclusive for g in node.old):
                continue  # two events at one position
            if eta != L.TRUE:
                node.old.add(eta)
            stack.append(node)
            continue
        node.old.add(eta)
        if isinstance(eta, L.Next):
            node.next.add(eta.arg)
            stack.append(node)
        elif isinstance(eta, L.Binary) and eta.op == "&":
            node.new |= {eta.left, eta.right} - node.old
            stack.append(node)
        elif isinstance(eta, L.Binary) and eta.op in ("|", "U", "R"):
            other = node.split()
            if eta.op == "|":
                node.new |= {eta.left} - node.old
                other.new |= {eta.right} - other.old
            elif eta.op == "U":                      # a U b = b | (a & X(a U b))
                node.new |= {eta.left} - node.old
                node.next.add(eta)
                other.new |= {eta.right} - other.old
            else:                                    # a R b = b & (a | X(a R b))
                node.new |= {eta.right} - node.old
                node.next.add(eta)
                other.new |= {eta.left, eta.right} - other.old
            stack.append(node)
            stack.append(other)
        else:
            raise TypeError(f"not in negation normal form: {eta!r}")

    n = len(done)
    succ: list[set[int]] = [set() for _ in range(n)]
    initial = set()
    for j, node in enumerate(done):
        for i in node.incoming:
            if i == _INIT:
                initial.add(j)
            else:
                succ[i].add(j)
    pos = tuple(frozenset(g.name for g in node.old if isinstance(g, L.Atom)) for node in done)
    neg = tuple(frozenset(g.arg.name for g in node.old
                          if isinstance(g, L.Not) and isinstance(g.arg, L.Atom)) for node in done)
    untils = sorted({g for node in done for g in node.old
                     if isinstance(g, L.Binary) and g.op == "U"}, key=L.to_text)
    acceptance = tuple(frozenset(j for j, node in enumerate(done)
                                 if u not in node.old or u.right in node.old) for u in untils)
    return Buchi(n, frozenset(initial), tuple(frozenset(s) for s in succ), pos, neg, acceptance)
