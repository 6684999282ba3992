"""Loading the lark grammars once and turning lark's failures into our one-line errors."""

from __future__ import annotations

import functools
from typing import Callable, TypeVar

import lark
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, VisitError

from ..errors import SyntaxError_
from ..resources import folder

T = TypeVar("T")

MAX_TEXT = 1_000_000        # characters; larger inputs are refused before parsing
MAX_NESTING = 200           # parentheses; deeper inputs are refused before parsing


def grammar_text(name: str) -> str:
    return folder("grammars").joinpath(name).read_text(encoding="utf-8")


def lark_cache(name: str) -> str | bool:
    """Where lark may keep a grammar's LALR tables between runs: ``smtbt`` under the user's
    cache directory (``$XDG_CACHE_HOME`` or ``~/.cache``), private to the user, since lark
    reads the file back with pickle (never the shared temporary directory). lark checks the
    file's first line, a hash of the grammar, the options and its version, and rebuilds a stale
    or unreadable one. False (no cache) where the directory cannot be made. Building the
    parsers costs 0.1 s, a third of a cold ``smtbt check``."""
    import os
    from pathlib import Path
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    d = Path(base) / "smtbt"
    try:
        d.mkdir(mode=0o700, parents=True, exist_ok=True)
        if d.stat().st_uid != os.getuid() or not os.access(d, os.W_OK):
            return False
    except (OSError, AttributeError):
        return False
    return str(d / f"lark-{name}.cache")


@functools.cache
def parser(name: str) -> lark.Lark:
    return lark.Lark(grammar_text(name), parser="lalr", propagate_positions=True,
                     maybe_placeholders=False, cache=lark_cache(name))


def check_size(text: str, what: str, source: str | None) -> None:
    """Refuse inputs that would exhaust memory or the recursion of the transformer."""
    if len(text) > MAX_TEXT:
        raise SyntaxError_(f"{what} is too long ({len(text)} characters, at most {MAX_TEXT})",
                           source=source)
    level = 0
    line, col = 1, 0
    for ch in text:
        col += 1
        if ch == "\n":
            line, col = line + 1, 0
        elif ch == "(":
            level += 1
            if level > MAX_NESTING:
                raise SyntaxError_(f"{what} is nested too deeply (more than {MAX_NESTING} levels)",
                                   source=source, line=line, column=col)
        elif ch == ")":
            level -= 1


def parse_with(grammar: str, text: str, transform: Callable[[lark.Tree], T], what: str,
               source: str | None) -> T:
    """Parse ``text`` with the named grammar and transform it; all failures are ``SyntaxError_``."""
    check_size(text, what, source)
    try:
        tree = parser(grammar).parse(text)
    except UnexpectedInput as e:
        reason = _describe(e, text)
        line, column = (e.line, e.column) if e.line > 0 else (None, None)
        if reason == "unexpected end of input":
            line, column = _end_position(text)
        raise SyntaxError_(f"{what}: {reason}", source=source, line=line,
                           column=column) from None
    try:
        return transform(tree)
    except VisitError as e:
        if isinstance(e.orig_exc, RecursionError):
            raise too_deep(what, source) from None
        raise e.orig_exc from None
    except RecursionError:
        raise too_deep(what, source) from None


def too_deep(what: str, source: str | None) -> SyntaxError_:
    return SyntaxError_(f"{what} is nested too deeply (more than {MAX_NESTING} levels)",
                        source=source)


def _end_position(text: str) -> tuple[int, int]:
    """Line and column just after the last character."""
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1


def _describe(e: UnexpectedInput, text: str) -> str:
    if isinstance(e, UnexpectedEOF):
        return "unexpected end of input"
    if isinstance(e, UnexpectedCharacters):
        return f"unexpected character {text[e.pos_in_stream]!r}"
    token = getattr(e, "token", None)
    if token is not None:
        if token.type == "$END":
            return "unexpected end of input"
        return f"unexpected {str(token)!r}"
    return "syntax error"
