"""The LTL language (``grammars/ltl.lark``) -> :mod:`smtbt.logic` formulas."""

from __future__ import annotations

from lark import Token, Transformer

from .. import logic as L
from ..errors import SyntaxError_
from ..script import ScriptSyntaxError, parse_script
from ..tree import Pos
from .common import MAX_NESTING, parse_with, too_deep
from .hints import formula_hint


class _ToFormula(Transformer):
    def __init__(self, source: str | None = None) -> None:
        super().__init__()
        self.source = source

    def true(self, _):
        return L.TRUE

    def false(self, _):
        return L.FALSE

    def atom(self, children: list[Token]):
        t = children[0]
        return L.Atom(str(t), Pos(t.line, t.column))

    def data(self, children: list[Token]):
        """A data atom: its script parsed here, so that a syntax error names the column inside
        the spec (the script is the token with braces made parentheses, of the same length)."""
        t = children[0]
        try:
            parse_script(L.data_script(str(t)))
        except ScriptSyntaxError as e:
            before = str(t)[:e.offset]
            line = t.line + before.count("\n")
            column = (t.column + e.offset if "\n" not in before
                      else len(before) - before.rfind("\n"))
            reason = e.reason
            if str(t)[e.offset:e.offset + 1] in ("{", "}"):
                reason = reason.replace("'('", "'{'").replace("')'", "'}'")
            raise SyntaxError_(f"in the data atom {str(t)!r}: {reason}", source=self.source,
                               line=line, column=column) from None
        return L.Atom(L.data_name(str(t)), Pos(t.line, t.column))

    def quoted_atom(self, children: list[Token]):
        """``"bt_demo::Pick_s"``: the atom is the text between the quotes, verbatim."""
        t = children[0]
        return L.Atom(str(t)[1:-1], Pos(t.line, t.column))

    def not_(self, c):
        return L.Not(c[0])

    def next_(self, c):
        return L.Next(c[0])

    def finally_(self, c):
        return L.Finally(c[0])

    def globally(self, c):
        return L.Globally(c[0])

    def always_eventually(self, c):
        return L.Globally(L.Finally(c[0]))

    def eventually_always(self, c):
        return L.Finally(L.Globally(c[0]))

    def _bin(op):  # noqa: N805 - a factory for the binary callbacks
        return lambda self, c: L.Binary(op, c[0], c[1])

    iff = _bin("<->")
    implies = _bin("->")
    or_ = _bin("|")
    and_ = _bin("&")
    until = _bin("U")
    release = _bin("R")
    weak_until = _bin("W")


def parse_formula(text: str, source: str | None = None) -> L.Formula:
    """Parse an LTL formula; raises :class:`smtbt.errors.SyntaxError_` with line and column."""
    try:
        f = parse_with("ltl.lark", text, _ToFormula(source).transform, "formula", source)
    except SyntaxError_ as e:
        hint = formula_hint(text)
        if not hint:
            raise
        raise SyntaxError_(e.message + hint, source=e.source, line=e.line,
                           column=e.column) from None
    if L.depth(f) > MAX_NESTING:
        raise too_deep("formula", source)
    return f
