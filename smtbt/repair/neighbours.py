"""The trees one edit away from a tree, over a vocabulary the node library and mission give.

The vocabulary (:func:`vocabulary`) is what an edit may bring in: the mission's actions and
conditions as leaves; control kinds and decorators of the semantics, asked of the node library
(:mod:`smtbt.nodes`), never listed by name here beyond the small default choice of which
library entries a repair offers. Under ``paper`` that is ``->`` and ``?`` and no decorator;
under ``btcpp`` BT.CPP's Sequence/Fallback family and four decorators, plus every kind the
tree already uses (a nav2 tree's PipelineSequence, say), with its attributes.

Nodes inside a ``SubTree`` are not edited (their text is another ``<BehaviorTree>``, which
other trees may share); the ``SubTree`` node itself may be wrapped, moved or deleted.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

from ..mission import Mission
from ..nodes import LIBRARY, lookup
from ..nodes.custom import is_opaque, use_mission_nodes
from ..tree import FALLBACK, SEQUENCE, Leaf, Node, Tree
from .edits import Edit, Path, apply, at, before_removal

PLACEHOLDER = Leaf("_")
# what a repair offers under btcpp besides the kinds the tree uses (a choice, not semantics:
# each entry's meaning is the node library's)
BTCPP_CONTROLS = ("Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback",
                  "SequenceWithMemory")


def btcpp_controls() -> tuple[str, ...]:
    """The controls a repair offers by default: the library entries whose ``repair`` facet is
    set and that the release in use registers, in library order (:data:`BTCPP_CONTROLS` under
    4.x; under 3.8 SequenceStar in place of SequenceWithMemory)."""
    return tuple(n for n, t in LIBRARY.items()
                 if t.category == "control" and t.repair is not None and not t.refused)


def btcpp_decorators() -> tuple[tuple[str, tuple], ...]:
    """The decorators a repair offers by default, with their attributes: the library entries
    whose ``repair`` facet is set, in library order (Inverter, ForceSuccess, ForceFailure,
    RetryUntilSuccessful num_attempts=3)."""
    return tuple((n, t.repair) for n, t in LIBRARY.items()
                 if t.category == "decorator" and t.repair is not None and not t.refused)


SUBTREE = "SubTree"
KEPT_ATTRS = ("name",)


@dataclass(frozen=True)
class Vocabulary:
    """What edits may bring into a tree."""

    leaves: tuple[str, ...]
    controls: tuple[Node, ...]        # templates: Node(kind, (PLACEHOLDER,), attrs)
    decorators: tuple[Node, ...]


def _template(kind: str, attrs=()) -> Node:
    return Node(kind, (PLACEHOLDER,), tuple(attrs))


def _sealed(t: Tree) -> bool:
    """A node whose inside a repair never edits: a SubTree (another tree), or an opaque
    custom node (``[nodes.NAME] opaque = true``: what it does with its children is unknown, so
    an edit there could not be explained); it is kept, moved or deleted whole."""
    return isinstance(t, Node) and (t.kind == SUBTREE or is_opaque(lookup(t.kind)))


def _inner(tree: Tree) -> Iterator[Node]:
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            yield t
            if not _sealed(t):
                stack.extend(t.children)


def category(kind: str) -> str:
    """``control``, ``decorator`` or ``leaf``, as the node library says (``->``/``?``: control)."""
    if kind in (SEQUENCE, FALLBACK):
        return "control"
    t = lookup(kind)
    return t.category if t is not None else "control"


def vocabulary(mission: Mission, tree: Tree) -> Vocabulary:
    use_mission_nodes(mission.custom_nodes, mission.rules.node_facts)  # its [nodes.*]
    leaves = tuple(a.name for a in mission.actions) + tuple(mission.conditions)
    if not mission.rules.node_library:
        return Vocabulary(leaves, (_template(SEQUENCE), _template(FALLBACK)), ())
    used = list(_inner(tree))
    paper_kinds = any(n.kind in (SEQUENCE, FALLBACK) for n in used)
    controls: list[Node] = []
    for kind in btcpp_controls():
        if paper_kinds and kind in ("ReactiveSequence", "ReactiveFallback"):
            kind = SEQUENCE if kind == "ReactiveSequence" else FALLBACK
        controls.append(_template(kind))
    decorators = [_template(k, a) for k, a in btcpp_decorators()]
    for n in used:                     # the kinds the tree uses, with their ports
        if _sealed(n):
            continue
        attrs = tuple((k, v) for k, v in n.attrs if k not in KEPT_ATTRS)
        t = _template(n.kind, attrs)
        pool = decorators if category(n.kind) == "decorator" else controls
        if t not in pool:
            pool.append(t)
    return Vocabulary(leaves, tuple(dict.fromkeys(controls)), tuple(dict.fromkeys(decorators)))


def _keep(attrs, template: Node) -> tuple:
    kept = tuple((k, v) for k, v in attrs if k in KEPT_ATTRS)
    return kept + tuple((k, v) for k, v in template.attrs if k not in KEPT_ATTRS)


def _nodes(tree: Tree) -> Iterator[tuple[Path, Tree]]:
    """Editable nodes in preorder: the inside of a SubTree or an opaque node is not."""
    stack: list[tuple[Path, Tree]] = [((), tree)]
    while stack:
        p, t = stack.pop()
        yield p, t
        if isinstance(t, Node) and not _sealed(t):
            for i in reversed(range(len(t.children))):
                stack.append((p + (i,), t.children[i]))


def _room(node: Node) -> bool:
    """May ``node`` take one more child?"""
    if _sealed(node) or category(node.kind) != "control":
        return False
    t = lookup(node.kind)
    return t is None or t.max_children is None or len(node.children) < t.max_children


def edits(tree: Tree, vocab: Vocabulary, changeable=None) -> Iterator[Edit]:
    """Every single edit of ``tree``; with ``changeable`` (a predicate on paths), only those
    whose changed nodes include one it accepts (see :func:`.edits.changed_nodes`)."""
    ok = changeable or (lambda p: True)
    nodes = list(_nodes(tree))
    for p, t in nodes:
        here = ok(p)
        if isinstance(t, Leaf):
            if here:
                for name in vocab.leaves:
                    if name != t.name:
                        yield Edit("replace-leaf", p, Leaf(name))
        elif isinstance(t, Node) and not _sealed(t):
            if here:
                pool = vocab.decorators if category(t.kind) == "decorator" else vocab.controls
                for tpl in pool:
                    new = _template(tpl.kind, _keep(t.attrs, tpl))
                    if (new.kind, new.attrs) != (t.kind, t.attrs):
                        yield Edit("replace-node", p, new)
                if len(t.children) == 1:
                    yield Edit("unwrap", p)
                if _room(t):
                    for i in range(len(t.children) + 1):
                        for name in vocab.leaves:
                            yield Edit("insert", p, Leaf(name), index=i)
                if category(t.kind) == "control":
                    for i in range(len(t.children)):
                        for j in range(i + 1, len(t.children)):
                            if t.children[i] != t.children[j]:
                                yield Edit("swap", p, index=i, other=j)
        if here:
            for tpl in vocab.decorators:
                if not (isinstance(t, Node) and t.kind == tpl.kind):
                    yield Edit("wrap", p, tpl)
        if p:
            parent = p[:-1]
            if len(at(tree, parent).children) >= 2:
                if ok(parent):
                    yield Edit("delete", p)
                yield from _moves(tree, p, t, ok)


def _moves(tree: Tree, p: Path, t: Tree, ok) -> Iterator[Edit]:
    removed = apply(tree, Edit("delete", p))
    for q, node in _nodes(removed):
        if not isinstance(node, Node) or not _room(node):
            continue
        q_before = before_removal(q, p)
        if not (ok(p[:-1]) or ok(q_before)):
            continue
        for i in range(len(node.children) + 1):
            if q_before == p[:-1] and i == p[-1]:
                continue                  # back where it was
            yield Edit("move", p, to=q, index=i)


# the order edits are tried in: the least intrusive first (a tie at the fewest edits then goes
# to the edit that changes least; the count is the same)
RANK = {k: i for i, k in enumerate(("replace-leaf", "replace-node", "swap", "wrap", "unwrap",
                                    "insert", "delete", "move"))}


def neighbours(tree: Tree, vocab: Vocabulary, changeable=None) -> Iterator[tuple[Edit, Tree]]:
    """(edit, edited tree) for every edit of :func:`edits` that fits (a fitting edit is one
    the node library accepts the shape of; the compiler checks ports and child counts)."""
    for e in sorted(edits(tree, vocab, changeable), key=lambda e: RANK[e.kind]):
        try:
            yield e, apply(tree, e)
        except ValueError:
            continue
