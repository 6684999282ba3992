"""BehaviorTree.CPP XML -> :class:`smtbt.tree.Tree`, for ``--bt tree.xml``.

The subset read is what smtbt can verify: ``Sequence``, ``Fallback``, ``ReactiveSequence`` and
``ReactiveFallback`` control nodes, and leaves naming mission nodes in the compact form
(``<GotoA/>``) or the explicit one (``<Action ID="GotoA"/>``, ``<Condition ID="AtA"/>``).
Decorators, ``Parallel``, ``SubTree``, scripts, ports and every other element or attribute are
refused with a one-line error that names the element and its line.

All four control nodes are read as smtbt's memoryless Sequence/Fallback, which is what BT.CPP's
*reactive* nodes do. BT.CPP's plain ``Sequence``/``Fallback`` resume a RUNNING child without
re-ticking the earlier ones; the verdict is about the reactive reading (``docs/ecosystem.md``),
and the exporter writes the reactive nodes.

The XML is parsed with ``defusedxml`` (SAX, so every element keeps its line and column): entity
declarations and external references are refused, so no entity is ever expanded.
"""

from __future__ import annotations

import xml.sax
from dataclasses import dataclass, field

import defusedxml
import defusedxml.sax

from ..errors import SyntaxError_
from ..mission import Mission
from ..tree import FALLBACK, SEQUENCE, Leaf, Node, Pos, Tree
from .common import MAX_NESTING, MAX_TEXT

__all__ = ["parse_xml", "CONTROLS"]

CONTROLS = {"Sequence": SEQUENCE, "ReactiveSequence": SEQUENCE,
            "Fallback": FALLBACK, "ReactiveFallback": FALLBACK}
EXPLICIT = {"Action": "action", "Condition": "condition"}
_NODE_ATTRS = {"name", "_description"}   # labels only: no effect on the behaviour
# BT.CPP 4 built-ins that are outside the subset; named so that the error says why.
_BUILTINS = frozenset("""
    Inverter ForceSuccess ForceFailure Repeat RetryUntilSuccessful KeepRunningUntilFailure
    Timeout Delay RunOnce Precondition LoopInt LoopDouble LoopString LoopBool Decorator
    Parallel ParallelAll IfThenElse WhileDoElse Switch2 Switch3 Switch4 Switch5 Switch6
    SequenceWithMemory SubTree SubTreePlus AlwaysSuccess AlwaysFailure Script ScriptCondition
    SetBlackboard UnsetBlackboard Sleep WasEntryUpdated SkipUnlessUpdated WaitValueUpdate
    Control SubTreeWrapper
""".split())


@dataclass
class _Element:
    tag: str
    attrs: dict[str, str]
    line: int
    column: int
    children: list["_Element"] = field(default_factory=list)
    text: str = ""

    def at(self) -> dict[str, int]:
        return {"line": self.line, "column": self.column}


class _Builder(xml.sax.ContentHandler):
    """Collects a light element tree with positions (the locator's column is 0-based)."""

    def __init__(self, source: str | None) -> None:
        super().__init__()
        self.source = source
        self.stack: list[_Element] = []
        self.root: _Element | None = None
        self.locator = None

    def setDocumentLocator(self, locator) -> None:  # noqa: N802 - SAX's name
        self.locator = locator

    def _pos(self) -> tuple[int, int]:
        if self.locator is None:
            return 1, 1
        return self.locator.getLineNumber(), self.locator.getColumnNumber() + 1

    def startElement(self, name: str, attrs) -> None:  # noqa: N802
        line, col = self._pos()
        if len(self.stack) >= MAX_NESTING:
            raise SyntaxError_(f"XML is nested too deeply (more than {MAX_NESTING} levels)",
                               source=self.source, line=line, column=col)
        el = _Element(name, dict(attrs.items()), line, col)
        if self.stack:
            self.stack[-1].children.append(el)
        else:
            self.root = el
        self.stack.append(el)

    def endElement(self, name: str) -> None:  # noqa: N802
        self.stack.pop()

    def characters(self, content: str) -> None:
        if self.stack:
            self.stack[-1].text += content


def parse_xml(text: str, source: str | None = None, mission: Mission | None = None) -> Tree:
    """The tree of a BT.CPP v3/v4 XML text; every failure is a located ``SyntaxError_``.

    With ``mission``, a leaf declared as ``Action`` that is a condition (or the reverse) is an
    error here; unknown leaf names are left to :func:`smtbt.system.compile_system`, which
    reports them with the position this parser keeps.
    """
    if len(text) > MAX_TEXT:
        raise SyntaxError_(f"XML is too long ({len(text)} characters, at most {MAX_TEXT})",
                           source=source)
    root = _read(text, source)
    return _Reader(source, mission).document(root)


def _read(text: str, source: str | None) -> _Element:
    builder = _Builder(source)
    try:
        defusedxml.sax.parseString(text.encode("utf-8"), builder, forbid_dtd=False,
                                   forbid_entities=True, forbid_external=True)
    except xml.sax.SAXParseException as e:
        raise SyntaxError_(f"XML: {e.getMessage()}", source=source, line=e.getLineNumber(),
                           column=e.getColumnNumber() + 1) from None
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


def _where(builder: _Builder) -> dict[str, int]:
    line, col = builder._pos()
    return {"line": line, "column": col}


class _Reader:
    def __init__(self, source: str | None, mission: Mission | None) -> None:
        self.source = source
        self.mission = mission

    def fail(self, message: str, el: _Element) -> SyntaxError_:
        return SyntaxError_(message, source=self.source, **el.at())

    def no_text(self, el: _Element) -> None:
        if el.text.strip():
            raise self.fail(f"unexpected text {el.text.strip()[:30]!r} inside <{el.tag}>", el)

    def document(self, root: _Element) -> Tree:
        if root.tag != "root":
            raise self.fail(f"the document element is <{root.tag}>; "
                            f"BT.CPP XML starts with <root BTCPP_format=\"4\">", root)
        fmt = root.attrs.get("BTCPP_format", "4")
        if fmt not in ("3", "4"):
            raise self.fail(f"<root>: BTCPP_format={fmt!r} is not 3 or 4",
                            root)
        # other <root> attributes (Groot2's "project", ...) do not change the behaviour
        self.no_text(root)
        trees: dict[str, _Element] = {}
        for el in root.children:
            if el.tag == "BehaviorTree":
                tid = el.attrs.get("ID", "")
                if tid in trees:
                    raise self.fail(f"<BehaviorTree ID={tid!r}> is defined "
                                    f"twice", el)
                trees[tid] = el
            elif el.tag == "TreeNodesModel":
                self.model(el)
            else:
                raise self.fail(f"unsupported element <{el.tag}> in <root>: "
                                f"only <BehaviorTree> and <TreeNodesModel> are read", el)
        if not trees:
            raise self.fail("<root> has no <BehaviorTree>", root)
        main = root.attrs.get("main_tree_to_execute")
        if main is None:
            if len(trees) > 1:
                raise self.fail(f"<root> has {len(trees)} <BehaviorTree> "
                                f"elements and no main_tree_to_execute", root)
            bt = next(iter(trees.values()))
        elif main in trees:
            bt = trees[main]
        else:
            raise self.fail(f"main_tree_to_execute={main!r}: no <BehaviorTree> has that ID",
                            root)
        self.no_text(bt)
        if len(bt.children) != 1:
            raise self.fail(f"<BehaviorTree> must have exactly one child, not "
                            f"{len(bt.children)}", bt)
        return self.tree(bt.children[0])

    def model(self, el: _Element) -> None:
        """Check ``<TreeNodesModel>`` declarations against the mission (when there is one)."""
        for decl in el.children:
            kind = EXPLICIT.get(decl.tag)
            name = decl.attrs.get("ID")
            if kind is None or name is None or self.mission is None:
                continue  # other declarations (ports, decorators) matter only if used
            self.check_kind(name, kind, decl)

    def check_kind(self, name: str, kind: str, el: _Element) -> None:
        m = self.mission
        if m is None:
            return
        if kind == "action" and m.is_condition(name):
            raise self.fail(f"<{el.tag} ID={name!r}>: {name!r} is a condition "
                            f"of mission {m.name!r}, not an action", el)
        if kind == "condition" and m.is_action(name):
            raise self.fail(f"<{el.tag} ID={name!r}>: {name!r} is an action "
                            f"of mission {m.name!r}, not a condition", el)

    def attrs(self, el: _Element, allowed: set[str]) -> None:
        for a in el.attrs:
            if a not in allowed:
                raise self.fail(f"<{el.tag}>: unsupported attribute {a!r} "
                                f"(ports and scripts are outside the subset smtbt verifies)", el)

    def tree(self, top: _Element) -> Tree:
        """Build bottom-up with an explicit stack (no recursion on deep input)."""
        done: dict[int, Tree] = {}
        stack: list[tuple[_Element, bool]] = [(top, False)]
        while stack:
            el, expanded = stack.pop()
            self.no_text(el)
            if el.tag in CONTROLS and not self.is_mission_node(el.tag):
                if not expanded:
                    self.attrs(el, _NODE_ATTRS)
                    if not el.children:
                        raise self.fail(f"<{el.tag}> has no children", el)
                    stack.append((el, True))
                    stack.extend((c, False) for c in reversed(el.children))
                    continue
                kids = tuple(done.pop(id(c)) for c in el.children)
                done[id(el)] = Node(CONTROLS[el.tag], kids, Pos(el.line, el.column))
            else:
                done[id(el)] = self.leaf(el)
        return done[id(top)]

    def is_mission_node(self, tag: str) -> bool:
        return self.mission is not None and tag in self.mission.node_names

    def leaf(self, el: _Element) -> Leaf:
        if el.tag in EXPLICIT:
            name = el.attrs.get("ID")
            if name is None:
                raise self.fail(f"<{el.tag}> has no ID attribute", el)
            self.attrs(el, _NODE_ATTRS | {"ID"})
            self.check_kind(name, EXPLICIT[el.tag], el)
        else:
            name = el.tag
            if el.tag in _BUILTINS and not self.is_mission_node(el.tag):
                raise self.fail(f"unsupported element <{el.tag}>: decorators, "
                                f"Parallel, SubTree and scripts are outside the subset smtbt "
                                f"verifies (Sequence, Fallback, ReactiveSequence, "
                                f"ReactiveFallback and mission leaves)", el)
            self.attrs(el, _NODE_ATTRS)
        if el.children:
            raise self.fail(f"leaf <{el.tag}> has child elements; only "
                            f"Sequence, Fallback, ReactiveSequence and ReactiveFallback may", el)
        return Leaf(name, Pos(el.line, el.column))
