"""Seeded random trees and specs for differential tests (shared by every oracle test)."""

from __future__ import annotations

import random

from smtbt import logic as L
from smtbt.mission import Mission
from smtbt.tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Tree


def random_tree(rng: random.Random, mission: Mission, max_leaves: int = 9,
                holes: bool = True) -> Tree:
    """A random tree of 1..max_leaves leaves over the mission's nodes (and holes)."""
    n = rng.randint(1, max_leaves)
    names = list(mission.node_names)

    def leaf() -> Tree:
        if holes and rng.random() < 0.12:
            return Hole(rng.choice(["Root", "A", "C"]))
        return Leaf(rng.choice(names))

    def build(k: int) -> Tree:
        if k == 1:
            return leaf()
        arity = rng.randint(2, min(k, 3))
        cuts = sorted(rng.sample(range(1, k), arity - 1))
        sizes = [b - a for a, b in zip([0] + cuts, cuts + [k])]
        return Node(rng.choice([SEQUENCE, FALLBACK]), tuple(build(s) for s in sizes))

    return build(n)


def random_atom(rng: random.Random, mission: Mission, tree: Tree | None = None) -> L.Formula:
    from smtbt.tree import leaf_names
    in_tree = sorted(leaf_names(tree)) if tree is not None else []
    r = rng.random()
    if r < 0.1:
        return L.Atom("unknown")
    if r < 0.25:
        return L.Atom(rng.choice(mission.conditions))
    pool = in_tree if in_tree and rng.random() < 0.85 else list(mission.node_names)
    name = rng.choice(pool)
    if mission.is_action(name):
        suffix = rng.choice(["_s", "_s", "_f", "_r"])
    else:
        suffix = rng.choice(["_s", "_f"])
    return L.Atom(name + suffix)


def random_spec(rng: random.Random, mission: Mission, tree: Tree | None = None,
                allow_next: bool = False) -> L.Formula:
    """A spec from the patterns F/G/U/R/W/GF/FG/implication, sometimes combined."""
    def p() -> L.Formula:
        a = random_atom(rng, mission, tree)
        if rng.random() < 0.25:
            b = random_atom(rng, mission, tree)
            return rng.choice([L.And, L.Or])(a, b) if rng.random() < 0.7 else L.Not(a)
        return a

    def pattern() -> L.Formula:
        k = rng.randrange(11 if allow_next else 10)
        a, b = p(), p()
        return [
            lambda: L.Finally(a),
            lambda: L.Globally(a),
            lambda: L.Until(a, b),
            lambda: L.Release(a, b),
            lambda: L.Binary("W", a, b),
            lambda: L.Globally(L.Finally(a)),
            lambda: L.Finally(L.Globally(a)),
            lambda: L.Globally(L.Implies(a, L.Finally(b))),
            lambda: L.Implies(L.Finally(a), L.Finally(b)),
            lambda: L.Globally(L.Implies(a, L.Until(L.Not(b), a))),
            lambda: L.Next(L.Until(a, b)),
        ][k]()

    f = pattern()
    r = rng.random()
    if r < 0.25:
        f = L.And(f, pattern())
    elif r < 0.35:
        f = L.Or(f, pattern())
    elif r < 0.45:
        f = L.Not(f)
    return f
