"""XML text -> a light element tree with positions, read as tinyxml2 (BT.CPP's parser) reads it.

The text is parsed with ``defusedxml`` (SAX, so every element keeps its line and column) after
:mod:`.tinyxml` rewrote what tinyxml2 reads and expat does not (a bare ``&``, ``<`` inside an
attribute value, ``--`` inside a comment), positions kept; text outside the root element is
blanked. Entity declarations and external references are refused, so no entity is ever
expanded.
"""

from __future__ import annotations

import xml.sax
from dataclasses import dataclass, field

import defusedxml
import defusedxml.sax

from ..errors import SyntaxError_
from .common import MAX_NESTING, MAX_TEXT
from .tinyxml import expat_text, restore

__all__ = ["Element", "read_elements"]


@dataclass
class Element:
    """One XML element: its tag, attributes (as the file has them), position and children."""

    tag: str
    attrs: dict[str, str]
    line: int
    column: int
    children: list["Element"] = field(default_factory=list)
    text: str = ""

    def at(self) -> dict[str, int]:
        return {"line": self.line, "column": self.column}


class _Builder(xml.sax.ContentHandler):
    """Collects a light element tree with positions (the locator's column is 0-based)."""

    def __init__(self, source: str | None) -> None:
        super().__init__()
        self.source = source
        self.stack: list[Element] = []
        self.root: Element | None = None
        self.locator = None

    def setDocumentLocator(self, locator) -> None:  # noqa: N802 - SAX's name
        self.locator = locator

    def pos(self) -> tuple[int, int]:
        """The (line, 1-based column) the parser is at."""
        if self.locator is None:
            return 1, 1
        return self.locator.getLineNumber(), self.locator.getColumnNumber() + 1

    def startElement(self, name: str, attrs) -> None:  # noqa: N802
        line, col = self.pos()
        if len(self.stack) >= MAX_NESTING:
            raise SyntaxError_(f"XML is nested too deeply (more than {MAX_NESTING} levels)",
                               source=self.source, line=line, column=col)
        el = Element(name, {k: restore(v) for k, v in attrs.items()}, line, col)
        if self.stack:
            self.stack[-1].children.append(el)
        else:
            self.root = el
        self.stack.append(el)

    def endElement(self, name: str) -> None:  # noqa: N802
        self.stack.pop()

    def characters(self, content: str) -> None:
        if self.stack:
            self.stack[-1].text += restore(content)


def read_elements(text: str, source: str | None) -> Element:
    """The element tree of an XML text, every element with its line and column; a located
    ``SyntaxError_`` where tinyxml2 too refuses the text, or for a DTD or an entity."""
    if len(text) > MAX_TEXT:
        raise SyntaxError_(f"XML is too long ({len(text)} characters, at most {MAX_TEXT})",
                           source=source)
    text = expat_text(text)     # what tinyxml2 reads: a bare &, < in a value, -- in a comment
    text = _blank_outside_root(text)
    builder = _Builder(source)
    try:
        defusedxml.sax.parseString(text.encode("utf-8"), builder, forbid_dtd=False,
                                   forbid_entities=True, forbid_external=True)
    except xml.sax.SAXParseException as e:
        raise SyntaxError_(f"XML: {e.getMessage()}", source=source, line=e.getLineNumber(),
                           column=e.getColumnNumber() + 1) from None
    except LookupError as e:      # the XML declaration names an encoding Python lacks
        raise SyntaxError_(f"XML: {e}", source=source, line=1, column=1) from None
    except defusedxml.DTDForbidden:
        raise SyntaxError_("XML: a DTD is refused (no entity is ever expanded)",
                           source=source, **_where(builder)) from None
    except defusedxml.EntitiesForbidden as e:
        raise SyntaxError_(f"XML: entity declaration {e.name!r} refused (no entity is ever "
                           f"expanded)", source=source, **_where(builder)) from None
    except defusedxml.DefusedXmlException as e:
        raise SyntaxError_(f"XML: refused: {e}", source=source, **_where(builder)) from None
    assert builder.root is not None  # expat rejects a document without an element
    return builder.root


def _blank_outside_root(text: str) -> str:
    """Text before the first element or after the last one (tinyxml2 keeps it as a text node
    that BT.CPP never reads; expat refuses it), blanked with positions kept."""
    first, last = text.find("<"), text.rfind(">")
    if first < 0 or last < first:
        return text

    def blank(part: str) -> str:
        return "".join(c if c in "\r\n" else " " for c in part)
    return blank(text[:first]) + text[first:last + 1] + blank(text[last + 1:])


def _where(builder: _Builder) -> dict[str, int]:
    line, col = builder.pos()
    return {"line": line, "column": col}
