"""The BT language (``grammars/bt.lark``): prefix s-expressions -> :class:`smtbt.tree.Tree`."""

from __future__ import annotations

from lark import Token, Transformer, v_args

from ..tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Pos, Tree
from .common import parse_with


class _ToTree(Transformer):
    def start(self, children: list) -> Tree:
        return children[0]

    def leaf(self, children: list[Token]) -> Leaf:
        t = children[0]
        return Leaf(str(t), Pos(t.line, t.column))

    def hole(self, children: list[Token]) -> Hole:
        t = children[0]
        return Hole(str(t)[1:-1], Pos(t.line, t.column))

    @v_args(meta=True)
    def node(self, meta, children: list) -> Node:
        op = str(children[0])
        kind = SEQUENCE if op == "->" else FALLBACK
        pos = Pos(meta.line, meta.column) if not meta.empty else None
        return Node(kind, tuple(children[1:]), pos)


def parse_tree(text: str, source: str | None = None) -> Tree:
    """Parse a tree; raises :class:`smtbt.errors.SyntaxError_` with line and column."""
    return parse_with("bt.lark", text, _ToTree().transform, "tree", source)
