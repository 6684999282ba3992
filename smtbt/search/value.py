"""The value of a non-determined candidate: the paper's V1..V4 (Hong et al., section 4.2).

* V1, determinacy: terminals / (terminals + non-terminals) among the candidate's leaves
  (the paper's example ``(? Picked (-> AtPos GotoPos) <A>)`` has V1 = 3/4).
* V2, the expansion that produced the candidate: 0.9 for a *key terminal* expansion (the new
  terminal shares a condition with a terminal already in the tree, w.r.t. the actions' models:
  a condition relates to itself, an action to the conditions it requires or writes), 0.6 for a
  non-terminal expansion (``Root -> (? Root Root)``, ``Root -> A``), 0.3 for another terminal
  expansion. A production of an inlined grammar that introduces a terminal and a hole at once,
  ``Root -> (? c <Root>)``, counts as a terminal expansion by its terminal.
* V3, literal relevance: the fraction of the node names the spec mentions (``X`` for the atoms
  ``X_s X_f X_r`` and the condition ``X``) that occur in the candidate.
* V4, verification relevance: ``ln N / (ln N + 2)`` for a counterexample of N events.

:class:`Weights` scales each term, so the ablation of the paper's Fig. 9 (one value disabled)
is ``Weights(v1=0)`` and so on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import logic as L
from ..mission import EVENT_SUFFIXES, UNKNOWN, Mission
from ..tree import Hole, Leaf, Tree, leaves
from .grammar import Production

KEY_TERMINAL, NON_TERMINAL, OTHER_TERMINAL = 0.9, 0.6, 0.3


@dataclass(frozen=True, slots=True)
class Weights:
    """Multipliers of V1..V4 (1 = as the paper, 0 = disabled)."""

    v1: float = 1.0
    v2: float = 1.0
    v3: float = 1.0
    v4: float = 1.0

    def total(self, v1: float, v2: float, v3: float, v4: float) -> float:
        return self.v1 * v1 + self.v2 * v2 + self.v3 * v3 + self.v4 * v4


def v1(tree: Tree) -> float:
    n_term = n_hole = 0
    for x in leaves(tree):
        if isinstance(x, Hole):
            n_hole += 1
        else:
            n_term += 1
    return n_term / (n_term + n_hole)


def related_conditions(mission: Mission, name: str) -> frozenset[str]:
    """The conditions a node is entangled with by the mission's function descriptions."""
    a = mission.action(name)
    if a is None:
        return frozenset({name})
    return frozenset(c for c, _ in a.requires + a.results)


def v2(production: Production | None, parent: Tree | None, mission: Mission) -> float:
    if production is None or parent is None:
        return NON_TERMINAL
    new = [x.name for x in leaves(production.rhs) if isinstance(x, Leaf)]
    if not new:
        return NON_TERMINAL
    existing: set[str] = set()
    for x in leaves(parent):
        if isinstance(x, Leaf):
            existing |= related_conditions(mission, x.name)
    if any(related_conditions(mission, n) & existing for n in new):
        return KEY_TERMINAL
    return OTHER_TERMINAL


def spec_names(formula: L.Formula, mission: Mission) -> frozenset[str]:
    """Node names a spec mentions: ``X`` for ``X_s``/``X_f``/``X_r`` and for condition ``X``."""
    out = set()
    for a in L.atoms(formula):
        n = a.name
        if n == UNKNOWN:
            continue
        for suf in EVENT_SUFFIXES:
            if n.endswith(suf) and n[:-len(suf)] in mission.node_names:
                n = n[:-len(suf)]
                break
        if n in mission.node_names:
            out.add(n)
    return frozenset(out)


def v3(tree: Tree, names: frozenset[str]) -> float:
    if not names:
        return 0.0
    present = {x.name for x in leaves(tree) if isinstance(x, Leaf)}
    return len(names & present) / len(names)


def v4(length: int | None) -> float:
    if not length or length < 1:
        return 0.0
    ln = math.log(length)
    return ln / (ln + 2)
