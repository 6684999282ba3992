"""What tinyxml2 (BT.CPP's XML parser) reads and expat refuses, made readable for expat.

BT.CPP 4.8.2 parses with tinyxml2, which is more lenient than XML 1.0 (and than expat, which
``defusedxml`` drives). Checked against behaviortreepy, which loads the XML through tinyxml2
(``tests/unit/test_tinyxml.py`` and ``tests/reference/test_tree_files_btcpp.py``):

* a comment ends at the first ``-->``: ``--`` inside it (``<!-- a -- b -->``) and ``--->`` are
  read (XML forbids both);
* an attribute value ends at its closing quote: ``<`` inside it (``code="n < 3"``) is read;
* ``&`` that does not start one of XML's five entities or a character reference (a bare
  ``&`` in ``code="a && b"``, an unknown ``&nbsp;``) is kept as the text ``&``.

:func:`expat_text` rewrites these spots with characters of the same length, so every line and
column expat reports is the one of the original text: a comment's body becomes spaces (line
breaks kept), and ``<`` / ``&`` inside attribute values and text become two private-use
characters that :func:`restore` turns back. (A text that already holds those characters gets
the longer entities instead.) Everything else is left to expat, which refuses what tinyxml2
refuses too (an unquoted or duplicated attribute, a mismatched tag).
"""

from __future__ import annotations

import re

__all__ = ["expat_text", "restore"]

LT, AMP = "\ue000", "\ue001"
_REFERENCE = re.compile(r"&(?:amp|lt|gt|quot|apos|#[0-9]+|#x[0-9A-Fa-f]+);")


def restore(value: str) -> str:
    """An attribute value or text as the original file has it."""
    if LT in value or AMP in value:
        return value.replace(LT, "<").replace(AMP, "&")
    return value


def expat_text(text: str) -> str:
    """``text`` with tinyxml2's leniencies rewritten for expat (same length, same positions,
    unless the text holds the private-use characters: then ``&lt;`` and ``&amp;``)."""
    same_length = LT not in text and AMP not in text
    lt, amp = (LT, AMP) if same_length else ("&lt;", "&amp;")
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "<":
            if text.startswith("<!--", i):
                end = text.find("-->", i + 4)
                if end < 0:              # unclosed: expat says where
                    out.append(text[i:])
                    break
                out.append("<!--" + _blank(text[i + 4:end]) + "-->")
                i = end + 3
                continue
            if text.startswith("<![CDATA[", i):
                end = text.find("]]>", i)
                end = n if end < 0 else end + 3
                out.append(text[i:end])
                i = end
                continue
            if text.startswith(("<?", "<!"), i):
                end = text.find(">", i)
                end = n if end < 0 else end + 1
                out.append(text[i:end])
                i = end
                continue
            i = _tag(text, i, out, lt, amp)
            continue
        if c == "&":
            out.append(c if _REFERENCE.match(text, i) else amp)
        else:
            out.append(c)
        i += 1
    return "".join(out)


def _tag(text: str, i: int, out: list[str], lt: str, amp: str) -> int:
    """Copy the tag starting at ``text[i] == "<"`` up to its ``>``, rewriting ``<`` and bare
    ``&`` inside quoted attribute values; returns the index after it."""
    out.append("<")
    i += 1
    quote = None
    n = len(text)
    while i < n:
        c = text[i]
        if quote is not None:
            if c == quote:
                quote = None
                out.append(c)
            elif c == "<":
                out.append(lt)
            elif c == "&":
                out.append(c if _REFERENCE.match(text, i) else amp)
            else:
                out.append(c)
        elif c in "\"'":
            quote = c
            out.append(c)
        elif c == ">":
            out.append(c)
            return i + 1
        elif c == "<":          # a new tag before this one closed: expat reports it here
            return i
        else:
            out.append(c)
        i += 1
    return i


def _blank(part: str) -> str:
    return "".join(ch if ch in "\r\n" else " " for ch in part)
