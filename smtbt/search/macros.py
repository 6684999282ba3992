"""Macro-productions: whole subtrees proposed by backchaining from the spec's goals.

The grammar builds a tree one node at a time, so a sequence of eight moves is eight levels of
search, and the partial trees on the way tell the value function little. A planner would
propose the pieces at once (PA-BT, Colledanchise et al., "Towards blocks-world planning with
behavior trees", 2019; BT Expansion, Cai et al. 2021): the *goals* are the actions whose
events the spec requires (:func:`.prune.required_nodes`, singleton sets), in the order the
spec names them; goals that need the same conditions made true by the same other action
(``Pickup1``, ``Pickup2`` both need ``AtA``, which ``GotoA`` gives) form a group, and so do
goals that need nothing of the kind. For each group this module proposes

* ``(-> g1 (-> g2 ...))``: do them all, in the spec's order;
* ``(? g1 (? g2 ...))``: do whichever can be done;
* ``(-> achiever (-> g1 ...))``: make their requirement true first, then do them all;
* ``(-> achiever (? g1 (? g2 ... <Root>)))``: make it true, do whichever goal can be done, and
  else go on with the rest of the tree (the shape PA-BT gives a goal whose other requirements
  are another group's results: ``Place_i`` needs ``AtB`` and the ``Picked_i`` that a pickup
  gives);

and adds each as a terminal production of every grammar symbol that derives it. Only trees
the grammar already derives are added (:func:`derives`), so the language, hence every
exhaustion proof of iterative deepening and the minimality of answers, is unchanged: a macro
is a shortcut that the search can take in one step and that the priors (V3 counts the spec's
names) rank high. Every answer is still verified.

When every goal of a group can succeed only once (:func:`once_only`: objects written with
``TodoI``/``HasI``, whose ``PickupI`` requires and clears ``TodoI``, which nothing sets again),
the two sequences are dropped and ``(-> achiever (? g1 (? g2 ...)))`` takes the achiever's
one's place: make the requirement true, then do whichever goal can still be done. A sequence
re-ticked from its first child (the paper's ``->``) never gets past a goal done in an earlier
tick, so once a later goal has run for a tick it is never ticked again: those sequences are
traps, ranked as high as the answer's piece (the MCTS, refuted there, left the right prefix
and did not come back: ``todo-has`` K = 3 was solved on 1 seed of 3 in 60 s). Without the
fallback macro that piece was three steps of the search away, none ranked high, where the
original family's ``(-> GotoA (-> Pickup1 ...))`` is one step. The fallback chain does for a
memory Sequence too (BT.CPP's ``Sequence``).
"""

from __future__ import annotations

from .. import logic as L
from ..mission import Mission
from ..tree import Hole, Leaf, Node, Tree
from .constants import applied, changed_by_world
from .grammar import Grammar, Production
from .prune import required_nodes


def goals(formula: L.Formula, mission: Mission) -> list[str]:
    """The actions every answer must contain, in the order the spec first names them."""
    must = {next(iter(s)) for s in required_nodes(formula, mission) if len(s) == 1}
    order = [a.name.rsplit("_", 1)[0] for a in L.atoms(formula)]
    seen: list[str] = []
    for n in order:
        if n in must and mission.is_action(n) and n not in seen:
            seen.append(n)
    return seen


def groups(goal_names: list[str], mission: Mission) -> list[tuple[str | None, list[str]]]:
    """Goals grouped by the non-goal action that makes their requirements true (None: they
    need nothing another action gives); goals whose requirement only the environment can
    make true stay alone."""
    gs = set(goal_names)
    out: dict[tuple, list[str]] = {}
    for n in goal_names:
        a = mission.action(n)
        assert a is not None
        achievers: set[str] = set()
        alone = False
        for c, v in a.requires:
            by = {b.name for b in mission.actions if (c, v) in b.results and b.name not in gs}
            if by:
                achievers |= by
            elif c not in mission.volatile and mission.initial_value(c) == v:
                continue              # holds at the start (``TodoI`` true), as ``!PickedI`` does
            elif not any((c, v) in b.results for b in mission.actions):
                alone = True          # only the environment (a volatile condition) gives it
        if not alone:
            out.setdefault(tuple(sorted(achievers)), []).append(n)
    return [(key[0] if len(key) == 1 else None, names) for key, names in out.items()]


def once_only(name: str, mission: Mission) -> bool:
    """Whether action ``name`` can succeed at most once in any run: its results falsify a
    literal it requires, of a condition the world does not change, that no action can make
    true again (:func:`.constants.applied`: results, running, failure, and the paper's
    clearing of positive results). After its first success its requirement is false for
    good, so it never succeeds nor runs again (the requirement guard)."""
    a = mission.action(name)
    if a is None:
        return False
    world = changed_by_world(mission)
    sets = applied(mission, set())
    return any((c, not v) in a.results and c not in world and (c, v) not in sets
               for c, v in a.requires)


def _chain(kind: str, items: list[Tree]) -> Tree:
    t = items[-1]
    for x in reversed(items[:-1]):
        t = Node(kind, (x, t))
    return t


def proposals(formula: L.Formula, mission: Mission, symbol: str = "Root") -> list[Tree]:
    """The macro subtrees for ``formula`` (module docstring), without duplicates; ``symbol``
    is the hole the open-ended one continues with."""
    seq, fb = mission.rules.macro_kinds
    out: list[Tree] = []
    for achiever, names in groups(goals(formula, mission), mission):
        leaves = [Leaf(n) for n in names]
        once = len(leaves) > 1 and all(once_only(n, mission) for n in names)
        if len(leaves) > 1:
            out += [_chain(fb, leaves)] if once else [_chain(seq, leaves), _chain(fb, leaves)]
        if achiever is not None:
            out.append(Node(seq, (Leaf(achiever), _chain(fb, leaves))) if once
                       else _chain(seq, [Leaf(achiever)] + leaves))
            out.append(Node(seq, (Leaf(achiever), _chain(fb, leaves + [Hole(symbol)]))))
    return list(dict.fromkeys(out))


def derives(g: Grammar, symbol: str, tree: Tree) -> bool:
    """Whether ``symbol`` derives exactly ``tree`` in ``g`` (a hole ``<S>`` in ``tree``: a
    sentential form, where ``S`` stays as it is)."""
    if isinstance(tree, Hole) and tree.symbol == symbol:
        return True
    for p in g.productions(symbol):
        if _match(g, p.rhs, tree):
            return True
    return False


def _match(g: Grammar, pattern: Tree, tree: Tree) -> bool:
    if isinstance(pattern, Hole):
        return derives(g, pattern.symbol, tree)
    if isinstance(pattern, Leaf):
        return isinstance(tree, Leaf) and tree == pattern
    return (isinstance(tree, Node) and tree.kind == pattern.kind and tree.attrs == pattern.attrs
            and len(tree.children) == len(pattern.children)
            and all(_match(g, p, t) for p, t in zip(pattern.children, tree.children)))


def with_macros(g: Grammar, formula: L.Formula, mission: Mission) -> Grammar:
    """``g`` with each proposal added to every symbol that derives it (same language)."""
    rules = []
    added = 0
    for s, prods in g.rules:
        extra = tuple(Production(s, m) for m in proposals(formula, mission, s)
                      if Production(s, m) not in prods and derives(g, s, m))
        added += len(extra)
        rules.append((s, prods + extra))
    if not added:
        return g
    return Grammar(g.start, tuple(rules), g.source + f" (+{added} macros)")
