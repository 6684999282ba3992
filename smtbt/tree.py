"""Behavior-tree values: Sequence/Fallback nodes, leaves and search-grammar holes.

Trees are immutable and hashable (frozen dataclasses over tuples), so they serve as keys of
visited sets and transposition tables. Source positions are kept for error messages but take no
part in equality.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Union

SEQUENCE = "->"
FALLBACK = "?"


@dataclass(frozen=True, slots=True)
class Pos:
    """A 1-based line and column in some source text."""

    line: int
    column: int


@dataclass(frozen=True, slots=True)
class Leaf:
    """An action or condition node, by name (which one is decided by the mission)."""

    name: str
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)


@dataclass(frozen=True, slots=True)
class Hole:
    """An unexpanded non-terminal of the search grammar, printed ``<symbol>``."""

    symbol: str
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)


@dataclass(frozen=True, slots=True)
class Node:
    """A memoryless Sequence (``->``) or Fallback (``?``) with one or more children."""

    kind: str
    children: tuple["Tree", ...]
    pos: Pos | None = field(default=None, compare=False, hash=False, repr=False)

    def __post_init__(self) -> None:
        if self.kind not in (SEQUENCE, FALLBACK):
            raise ValueError(f"unknown control node kind {self.kind!r}")
        if not self.children:
            raise ValueError("a control node needs at least one child")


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


def to_text(tree: Tree) -> str:
    """The canonical text of a tree: ``(-> a (? b c))``; parse(to_text(t)) == t."""
    if isinstance(tree, Leaf):
        return tree.name
    if isinstance(tree, Hole):
        return f"<{tree.symbol}>"
    parts: list[str] = []
    # Iterative to survive deep trees: a stack of (node, next child index).
    stack: list[tuple[Node, int]] = [(tree, 0)]
    parts.append(f"({tree.kind}")
    while stack:
        node, i = stack.pop()
        if i == len(node.children):
            parts.append(")")
            continue
        stack.append((node, i + 1))
        child = node.children[i]
        if isinstance(child, Node):
            parts.append(f" ({child.kind}")
            stack.append((child, 0))
        else:
            parts.append(" " + to_text(child))
    return "".join(parts)
