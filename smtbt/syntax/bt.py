"""The BT language (``grammars/bt.lark``): prefix s-expressions -> :class:`smtbt.tree.Tree`.

``(-> ...)`` and ``(? ...)`` are the paper's memoryless nodes; any other head names a node of
the library (``(Sequence a b)``) or, with attributes and no children, a leaf with ports
(``(GotoA name=left)``). Whether a head is a known node is decided when the tree is compiled,
with the head's position, so that an unknown name gets the supported list.
"""

from __future__ import annotations

from lark import Token, Transformer, v_args

from ..errors import SyntaxError_
from ..tree import Hole, Leaf, Node, Pos, Tree
from .common import parse_with
from .hints import tree_hint


def _unquote(value: str) -> str:
    if value.startswith('"'):
        body = value[1:-1]
        out, i = [], 0
        while i < len(body):
            if body[i] == "\\" and i + 1 < len(body):
                out.append(body[i + 1])
                i += 2
            else:
                out.append(body[i])
                i += 1
        return "".join(out)
    return value


class _ToTree(Transformer):
    def __init__(self, source: str | None) -> None:
        super().__init__()
        self.source = source

    def start(self, children: list) -> Tree:
        return children[0]

    def leaf(self, children: list[Token]) -> Leaf:
        t = children[0]
        return Leaf(str(t), pos=Pos(t.line, t.column))

    def hole(self, children: list[Token]) -> Hole:
        t = children[0]
        return Hole(str(t)[1:-1], Pos(t.line, t.column))

    def head(self, children: list[Token]) -> Token:
        return children[0]

    def attr(self, children: list[Token]) -> tuple[str, str, Token]:
        key, value = children
        return str(key)[:-1], _unquote(str(value)), key

    @v_args(meta=True)
    def node(self, meta, children: list) -> Tree:
        head: Token = children[0]
        attrs: list[tuple[str, str]] = []
        kids: list[Tree] = []
        for c in children[1:]:
            if isinstance(c, tuple):
                key, value, tok = c
                if kids:
                    raise SyntaxError_(f"attribute {key!r} after a child: attributes come "
                                       f"right after the node's name", source=self.source,
                                       line=tok.line, column=tok.column)
                if any(k == key for k, _ in attrs):
                    raise SyntaxError_(f"attribute {key!r} given twice", source=self.source,
                                       line=tok.line, column=tok.column)
                attrs.append((key, value))
            else:
                kids.append(c)
        pos = Pos(meta.line, meta.column) if not meta.empty else None
        if not kids:
            if head.type == "OP":   # located at the closing parenthesis
                raise SyntaxError_(f"tree: ({head} ...) needs at least one child", source=self.source,
                                   line=meta.end_line, column=meta.end_column - 1)
            return Leaf(str(head), tuple(attrs), pos)
        return Node(str(head), tuple(kids), tuple(attrs), pos)


def parse_tree(text: str, source: str | None = None) -> Tree:
    """Parse a tree; raises :class:`smtbt.errors.SyntaxError_` with line and column."""
    try:
        return parse_with("bt.lark", text, _ToTree(source).transform, "tree", source)
    except SyntaxError_ as e:
        hint = tree_hint(text, source)
        if not hint:
            raise
        raise SyntaxError_(e.message + hint, source=e.source, line=e.line,
                           column=e.column) from None
