"""Behavior-tree values: control and decorator nodes, leaves and search-grammar holes.

Trees are immutable and hashable (frozen dataclasses over tuples), so they serve as keys of
visited sets and transposition tables. Source positions are kept for error messages but take no
part in equality.

A node's ``kind`` is the paper's memoryless ``->``/``?`` or a BehaviorTree.CPP node name
(``Sequence``, ``RetryUntilSuccessful``, ...); which kinds exist and what they mean is the node
library's business (:mod:`smtbt.nodes`), not this module's. ``attrs`` keeps every XML attribute
or BT-language ``key=value`` (ports, ``name``, remappings) in source order, so that a tree read
from XML is written back with them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Iterator, Union

SEQUENCE = "->"
FALLBACK = "?"


@dataclass(frozen=True, slots=True)
class Pos:
    """A 1-based line and column in some source text; ``source``: the file, when it is not
    the tree's own (a tree that another registered XML file defines)."""

    line: int
    column: int
    source: str | None = field(default=None, compare=False)


def located(pos: Pos | None, source: str | None) -> dict:
    """The ``source``/``line``/``column`` keywords of an error at ``pos`` of a tree read from
    ``source`` (the position's own file wins)."""
    if pos is None:
        return {"source": source, "line": None, "column": None}
    return {"source": pos.source or source, "line": pos.line, "column": pos.column}


Attrs = tuple[tuple[str, str], ...]


@dataclass(frozen=True, slots=True)
class Leaf:
    """A leaf node by name: an action or condition of the mission, or a library leaf."""

    name: str
    attrs: Attrs = ()
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)

    def attr(self, key: str, default: str | None = None) -> str | None:
        return dict(self.attrs).get(key, default)


@dataclass(frozen=True, slots=True)
class Hole:
    """An unexpanded non-terminal of the search grammar, printed ``<symbol>``."""

    symbol: str
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)


@dataclass(frozen=True, slots=True)
class Node:
    """An inner node: ``kind`` (``->``, ``?`` or a library name), children and attributes."""

    kind: str
    children: tuple["Tree", ...]
    attrs: Attrs = ()
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)

    def __post_init__(self) -> None:
        if not self.kind:
            raise ValueError("a node needs a kind")
        if not self.children:
            raise ValueError("an inner node needs at least one child")

    def attr(self, key: str, default: str | None = None) -> str | None:
        return dict(self.attrs).get(key, default)


Tree = Union[Leaf, Hole, Node]


def seq(*children: Tree) -> Node:
    return Node(SEQUENCE, tuple(children))


def fb(*children: Tree) -> Node:
    return Node(FALLBACK, tuple(children))


def leaves(tree: Tree) -> Iterator[Leaf | Hole]:
    """Leaves and holes, left to right (the order of the program counter)."""
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            stack.extend(reversed(t.children))
        else:
            yield t


def holes(tree: Tree) -> list[Hole]:
    return [t for t in leaves(tree) if isinstance(t, Hole)]


def leaf_names(tree: Tree) -> set[str]:
    return {t.name for t in leaves(tree) if isinstance(t, Leaf)}


def size(tree: Tree) -> int:
    """Number of leaves and holes."""
    return sum(1 for _ in leaves(tree))


def depth(tree: Tree) -> int:
    if isinstance(tree, Node):
        return 1 + max(depth(c) for c in tree.children)
    return 0


def _quote(value: str) -> str:
    if _BARE.match(value):
        return value
    return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'


_BARE = re.compile(r"-?[A-Za-z0-9_.{}]+\Z")


def _attrs_text(attrs: Attrs) -> str:
    return "".join(f" {k}={_quote(v)}" for k, v in attrs)


def _head(node: Node) -> str:
    return f"({node.kind}{_attrs_text(node.attrs)}"


def _leaf_text(leaf: Leaf) -> str:
    return f"({leaf.name}{_attrs_text(leaf.attrs)})" if leaf.attrs else leaf.name


def to_text(tree: Tree) -> str:
    """The canonical text of a tree: ``(-> a (? b c))``; parse(to_text(t)) == t."""
    if isinstance(tree, Leaf):
        return _leaf_text(tree)
    if isinstance(tree, Hole):
        return f"<{tree.symbol}>"
    parts: list[str] = []
    # Iterative to survive deep trees: a stack of (node, next child index).
    stack: list[tuple[Node, int]] = [(tree, 0)]
    parts.append(_head(tree))
    while stack:
        node, i = stack.pop()
        if i == len(node.children):
            parts.append(")")
            continue
        stack.append((node, i + 1))
        child = node.children[i]
        if isinstance(child, Node):
            parts.append(" " + _head(child))
            stack.append((child, 0))
        else:
            parts.append(" " + to_text(child))
    return "".join(parts)
