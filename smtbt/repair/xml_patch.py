"""Write a repaired tree back into the user's BehaviorTree.CPP XML, changing only what changed.

Everything outside the repaired ``<BehaviorTree>``'s root element stays byte for byte: the
header, other trees, ``<TreeNodesModel>``, comments, includes. Inside it, every element whose
subtree the repair left alone is copied as it was written (its attributes in their order, its
quoting, the explicit ``<Action ID=...>`` form, comments inside it), re-indented only when it
moved to another depth; an element whose kind and attributes stayed keeps its own start and end
tags. New elements are written in BT.CPP's compact form. Comments before a kept child stay
before it.

The patched text is parsed again and must give the repaired tree: a patch that does not is a
:class:`~smtbt.errors.SmtbtError`, never a silently different file.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from ..errors import SmtbtError
from ..mission import Mission
from ..syntax import btcpp_xml as reader
from ..tree import FALLBACK, SEQUENCE, Leaf, Node, Pos, Tree

PAPER_NAMES = {SEQUENCE: "ReactiveSequence", FALLBACK: "ReactiveFallback"}
_NAME_END = re.compile(r"[\s/>]")


@dataclass(frozen=True)
class Span:
    """Where an element is in the text: ``<tag ...>`` is ``start..open_end``, its end tag
    ``close..end`` (a self-closing element: ``open_end == close == end``)."""

    start: int
    open_end: int
    close: int
    end: int


def _offsets(text: str) -> list[int]:
    out, n = [0], 0
    for line in text.split("\n"):
        n += len(line) + 1
        out.append(n)
    return out


def _skip_markup(text: str, i: int) -> int:
    """``i`` at ``<!--``, ``<![CDATA[`` or ``<?``: the offset after it."""
    for opener, closer in (("<!--", "-->"), ("<![CDATA[", "]]>"), ("<?", "?>"), ("<!", ">")):
        if text.startswith(opener, i):
            j = text.find(closer, i + len(opener))
            if j < 0:
                raise ValueError("unterminated markup")
            return j + len(closer)
    raise ValueError("not markup")


def _tag_end(text: str, i: int) -> tuple[int, bool]:
    """``i`` at ``<name``: (offset after the tag's ``>``, whether it was ``/>``)."""
    quote = None
    j = i + 1
    while j < len(text):
        ch = text[j]
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == ">":
            return j + 1, text[j - 1] == "/"
        j += 1
    raise ValueError("unterminated tag")


def span_at(text: str, start: int) -> Span:
    """The span of the element whose ``<`` is at ``start``."""
    open_end, closed = _tag_end(text, start)
    if closed:
        return Span(start, open_end, open_end, open_end)
    depth, j = 1, open_end
    while True:
        j = text.find("<", j)
        if j < 0:
            raise ValueError("no end tag")
        if text.startswith(("<!", "<?"), j):
            j = _skip_markup(text, j)
        elif text.startswith("</", j):
            depth -= 1
            k = text.find(">", j)
            if depth == 0:
                return Span(start, open_end, j, k + 1)
            j = k + 1
        else:
            j, closed = _tag_end(text, j)
            if not closed:
                depth += 1


class _Writer:
    def __init__(self, text: str, original: Tree) -> None:
        self.text = text
        self.lines = _offsets(text)
        self.orig: dict[tuple[int, int], Tree] = {}
        self.spans: dict[tuple[int, int], Span] = {}
        self.kids: dict[tuple[int, int], list[tuple[int, int]]] = {}
        self._index(original)
        self.unit = self._unit(original)

    def offset(self, pos: Pos) -> int:
        return self.lines[pos.line - 1] + pos.column - 1

    def _index(self, t: Tree) -> None:
        stack = [t]
        while stack:
            x = stack.pop()
            if x.pos is None:
                continue
            key = (x.pos.line, x.pos.column)
            self.orig[key] = x
            start = self.offset(x.pos)
            if not self.text.startswith("<", start):
                raise SmtbtError("cannot patch this XML file (a position does not point at "
                                 "an element)")
            self.spans[key] = span_at(self.text, start)
            if isinstance(x, Node) and x.kind != "SubTree":
                self.kids[key] = [(c.pos.line, c.pos.column) for c in x.children if c.pos]
                stack.extend(x.children)

    def indent_of(self, pos: Pos) -> str:
        line = self.text[self.lines[pos.line - 1]:self.offset(pos)]
        return line if not line.strip() else ""

    def _unit(self, t: Tree) -> str:
        if isinstance(t, Node) and t.pos and t.children and t.children[0].pos:
            a, b = self.indent_of(t.pos), self.indent_of(t.children[0].pos)
            if b.startswith(a) and len(b) > len(a):
                return b[len(a):]
        return "  "

    def _copy(self, key: tuple[int, int], indent: str) -> str:
        sp = self.spans[key]
        body = self.text[sp.start:sp.end]
        old = self.indent_of(Pos(*key))
        if old == indent:
            return body
        lines = body.split("\n")
        return "\n".join([lines[0]] + [indent + ln[len(old):] if ln.startswith(old) else ln
                                       for ln in lines[1:]])

    def _inner_indent(self, key: tuple[int, int] | None, indent: str) -> str:
        """The children's indentation: as the node's own children had it, else one unit in."""
        if key in self.kids and self.kids[key]:
            old, kid = self.indent_of(Pos(*key)), self.indent_of(Pos(*self.kids[key][0]))
            if kid.startswith(old) and len(kid) > len(old):
                return indent + kid[len(old):]
        return indent + self.unit

    def _comments(self, between: str, indent: str) -> str:
        """The comments in the text between two siblings, each on a line of its own."""
        out = []
        for m in re.finditer(r"<!--.*?-->", between, re.S):
            out.append("\n" + indent + m.group(0))
        return "".join(out)

    def write(self, t: Tree, indent: str) -> str:
        key = (t.pos.line, t.pos.column) if t.pos is not None else None
        if key in self.orig and self.orig[key] == t:
            return self._copy(key, indent)
        if isinstance(t, Leaf):
            return f"<{t.name}{_attrs(t.attrs)}/>"
        assert isinstance(t, Node)
        if key in self.orig and isinstance(self.orig[key], Node) and \
                (self.orig[key].kind, self.orig[key].attrs) == (t.kind, t.attrs):
            sp = self.spans[key]
            head, tail = self.text[sp.start:sp.open_end], self.text[sp.close:sp.end]
            if sp.open_end == sp.end:           # was self-closing: cannot be, it has children
                head, tail = head[:-2].rstrip() + ">", f"</{_name(t)}>"
        else:
            head, tail = f"<{_name(t)}{_attrs(t.attrs)}>", f"</{_name(t)}>"
        inner = self._inner_indent(key, indent)
        parts = [head]
        for c in t.children:
            ck = _anchor(c)
            if key in self.kids and ck in self.kids[key]:
                i = self.kids[key].index(ck)
                before = self.spans[self.kids[key][i - 1]].end if i else \
                    self.spans[key].open_end
                parts.append(self._comments(self.text[before:self.spans[ck].start], inner))
            parts.append("\n" + inner + self.write(c, inner))
        if key in self.kids and self.kids[key]:
            last = self.spans[self.kids[key][-1]].end
            parts.append(self._comments(self.text[last:self.spans[key].close], inner))
        parts.append("\n" + indent + tail)
        return "".join(parts)


def _anchor(t: Tree) -> tuple[int, int] | None:
    """The position of ``t``, or of its first child down the line when ``t`` is new (a node
    wrapped around an original one keeps the comments before it)."""
    while t.pos is None and isinstance(t, Node):
        t = t.children[0]
    return (t.pos.line, t.pos.column) if t.pos is not None else None


def _name(t: Node) -> str:
    return PAPER_NAMES.get(t.kind, t.kind)


def _attrs(attrs) -> str:
    return "".join(f" {k}={quoteattr(v)}" for k, v in attrs)


def patch(text: str, source: str | None, original: Tree, repaired: Tree,
          mission: Mission | None = None, tree_id: str | None = None,
          also: tuple[tuple[str, str], ...] = ()) -> str:
    """``text`` (the XML ``original`` was read from) with ``repaired`` in its place."""
    if original.pos is None:
        raise SmtbtError("the tree has no positions in its XML file")
    try:
        w = _Writer(text, original)
        root = (original.pos.line, original.pos.column)
        sp = w.spans[root]
        new = text[:sp.start] + w.write(repaired, w.indent_of(original.pos)) + text[sp.end:]
    except (ValueError, KeyError) as e:
        raise SmtbtError(f"cannot write the repair into {source or 'the XML file'}: {e}; "
                         "write it with --out FILE.bt instead") from None
    try:
        again = reader.parse_xml(new, source, mission, tree_id, also)
    except SmtbtError as e:    # e.g. an edit inside a tree that another registered file holds
        raise SmtbtError(f"cannot write the repair into {source or 'the XML file'} exactly "
                         f"({e.message}); write it with --out FILE.bt instead") from None
    if again != repaired:
        raise SmtbtError(f"cannot write the repair into {source or 'the XML file'} exactly; "
                         "write it with --out FILE.bt instead")
    return new
