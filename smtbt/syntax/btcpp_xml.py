"""BehaviorTree.CPP XML (v3 and v4) -> :class:`smtbt.tree.Tree`, for ``--bt tree.xml``.

What BT.CPP reads is read: every ``<BehaviorTree>`` of the file and of its ``<include>`` files
(relative to the including file), and of the files registered before it (``also``:
``--include``, ``--tree-dir``; :mod:`.tree_files`), the tree ``main_tree_to_execute`` names
(or ``--tree ID``), ``SubTree`` nodes inlined under a ``SubTree`` node that keeps their attributes (port remappings
are kept, not modelled), the compact form (``<Sequence>``, ``<GotoA/>``) and the explicit one
(``<Action ID="GotoA"/>``, ``<Control ID="Sequence">``). Every attribute is kept on its node,
so a tree read from XML is written back with its ports. Which node names exist, and which
attributes change what a node does, is the compiler's business (it knows the node library and
the mission); this module only builds the tree and keeps positions.

Under the ``paper`` semantics, ReactiveSequence and ReactiveFallback are the paper's memoryless
``->`` and ``?``, and the other control nodes are refused (never read as something else).

The elements and their positions come from :mod:`.xml_elements`, which reads what tinyxml2
(BT.CPP's parser) reads and refuses entity declarations and external references.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import SyntaxError_
from ..mission import Mission
from ..nodes import lookup
from ..nodes.attributes import btcpp_ignores
from ..nodes.custom import use_mission_nodes
from ..semantics import DEFAULT, Semantics
from ..tree import FALLBACK, SEQUENCE, Leaf, Node, Pos, Tree
from .xml_elements import Element, read_elements

__all__ = ["parse_xml", "declared_kinds", "Declared", "PAPER_CONTROLS"]

PAPER_CONTROLS = {"ReactiveSequence": SEQUENCE, "ReactiveFallback": FALLBACK}
EXPLICIT = {"Action": "action", "Condition": "condition", "Control": "control",
            "Decorator": "decorator", "SubTree": "subtree"}


def parse_xml(text: str, source: str | None = None, mission: Mission | None = None,
              tree_id: str | None = None, also: tuple[tuple[str, str], ...] = (),
              rules: Semantics | None = None) -> Tree:
    """The tree of a BT.CPP XML text; every failure is a located ``SyntaxError_``.

    ``tree_id`` picks the ``<BehaviorTree>`` to verify when the file has several and no
    ``main_tree_to_execute`` (or to override it), as a program passes it to BT.CPP's
    ``createTree``; without it that file is an error, as in BT.CPP (the message names the tree
    no ``<SubTree>`` uses, when there is one). ``rules``: the semantics to read by when there
    is no mission (``smtbt init --btcpp-version``; default 4.8.2's).
    """
    trees: dict[str, tuple[Element, str | None]] = {}
    models: list[tuple[Element, str | None]] = []
    for other_text, other_source in also:   # files registered before this one, as in C++
        _document(other_text, other_source, trees, set(), models)
    root = _document(text, source, trees, set(), models)
    main = tree_id or root.attrs.get("main_tree_to_execute")
    if main is None:
        own = [k for k, (_, src) in trees.items() if src == source]
        if len(own) > 1:    # BT.CPP too needs the ID then: createTree(ID)
            roots = _roots(own, trees)
            hint = (f" ({roots[0]} is the only one no <SubTree> uses)" if len(roots) == 1
                    else "")
            raise SyntaxError_(f"<root> has {len(own)} <BehaviorTree> elements ("
                               f"{', '.join(own)}) and no main_tree_to_execute: choose one "
                               f"with --tree ID{hint}", source=source, **root.at())
        main = own[0] if own else next(iter(trees))
    if main not in trees:
        raise SyntaxError_(f"no <BehaviorTree ID={main!r}> (trees: {', '.join(trees)})",
                           source=source, **root.at())
    rules = mission.rules if mission is not None else rules or DEFAULT
    if mission is not None:
        use_mission_nodes(mission.custom_nodes, rules.node_facts)   # its [nodes.*], release
    elif rules is not DEFAULT:
        use_mission_nodes((), rules.node_facts)      # no mission: the release's library
    reader = _Reader(trees, rules, mission, source)
    for model, src in models:         # declarations must agree with the mission
        for decl in model.children:
            if "ID" in decl.attrs:
                reader.check_kind(decl.attrs["ID"], EXPLICIT.get(decl.tag), decl, src)
    return reader.tree(main, ())


@dataclass(frozen=True)
class Declared:
    """What a file says a node is: ``kind`` from Groot2's ``<TreeNodesModel>`` (``origin``
    ``"model"``, with its ports) or from an explicit element in a tree (``<Action ID="X">``,
    ``origin`` ``"element"``), and where it says so."""

    name: str
    kind: str          # "action" | "condition" | "control" | "decorator" | "subtree" | "tree"
    origin: str                     # "model" | "element"
    ports: tuple[tuple[str, str], ...]   # (direction, name): input_port, output_port, inout_port
    source: str | None
    line: int
    column: int


def declared_kinds(text: str, source: str | None = None,
                   also: tuple[tuple[str, str], ...] = ()) -> list[Declared]:
    """Every kind a file (with its ``<include>`` files) declares, in document order: the
    ``<TreeNodesModel>`` entries first, then each ``<BehaviorTree>`` (kind ``"tree"``)
    followed by the explicit elements inside it. A located
    ``SyntaxError_`` when the file does not parse (as :func:`parse_xml`)."""
    trees: dict[str, tuple[Element, str | None]] = {}
    models: list[tuple[Element, str | None]] = []
    for other_text, other_source in also:
        _document(other_text, other_source, trees, set(), models)
    _document(text, source, trees, set(), models)
    out: list[Declared] = []
    for model, src in models:
        for decl in model.children:
            kind = EXPLICIT.get(decl.tag)
            if kind is not None and "ID" in decl.attrs:
                ports = tuple((p.tag, p.attrs["name"]) for p in decl.children
                              if p.tag.endswith("_port") and "name" in p.attrs)
                out.append(Declared(decl.attrs["ID"], kind, "model", ports, src, decl.line,
                                    decl.column))

    def walk(el: Element, src: str | None) -> None:
        kind = EXPLICIT.get(el.tag)
        if kind in ("action", "condition", "control", "decorator") and "ID" in el.attrs:
            out.append(Declared(el.attrs["ID"], kind, "element", (), src, el.line, el.column))
        for child in el.children:
            walk(child, src)
    for tid, (el, src) in trees.items():
        out.append(Declared(tid, "tree", "element", (), src, el.line, el.column))
        walk(el, src)
    return out


def _roots(ids: list[str], trees: dict[str, tuple[Element, str | None]]) -> list[str]:
    """The trees of ``ids`` that no ``<SubTree>`` of any tree uses (the examples' C++ passes
    the one such tree to ``createTree``)."""
    used: set[str] = set()
    stack = [el for el, _ in trees.values()]
    while stack:
        el = stack.pop()
        if el.tag in ("SubTree", "SubTreePlus") and "ID" in el.attrs:
            used.add(el.attrs["ID"])
        stack.extend(el.children)
    return [k for k in ids if k not in used]


def _fail(message: str, el: Element, source: str | None) -> SyntaxError_:
    return SyntaxError_(message, source=source, **el.at())


def _document(text: str, source: str | None, trees: dict, seen: set,
              models: list) -> Element:
    """Read one file's trees (and its includes') into ``trees``; return its <root>."""
    root = read_elements(text, source)
    if root.tag != "root":
        raise _fail(f"the document element is <{root.tag}>; BT.CPP XML starts with "
                    f"<root BTCPP_format=\"4\">", root, source)
    fmt = root.attrs.get("BTCPP_format", "4")
    if fmt not in ("3", "4"):
        raise _fail(f"<root>: BTCPP_format={fmt!r} is not 3 or 4", root, source)
    for el in root.children:
        if el.tag == "BehaviorTree":
            # BT.CPP names a tree without an ID BehaviorTree_0, _1, ... (xml_parsing.cpp)
            tid = el.attrs.get("ID") or f"BehaviorTree_{sum(1 for k in trees if k.startswith('BehaviorTree_'))}"
            if tid in trees:
                if _same_element(trees[tid], el, source):
                    continue    # one file registered twice (a project file includes it too)
                raise _fail(_twice(tid, trees[tid], source), el, source)
            trees[tid] = (el, source)
        elif el.tag == "include":
            _include(el, source, trees, seen, models)
        elif el.tag == "TreeNodesModel":
            models.append((el, source))
        else:
            raise _fail(f"unsupported element <{el.tag}> in <root>: BT.CPP reads "
                        f"<BehaviorTree>, <include> and <TreeNodesModel>", el, source)
    if not trees:
        raise _fail("<root> has no <BehaviorTree>", root, source)
    _verify_root(root, source)
    return root


def _verify_root(root: Element, source: str | None) -> None:
    """Two rules of BT.CPP's ``VerifyXML`` (``src/xml_parsing.cpp``) on ``<root>``'s
    children: at most one ``<TreeNodesModel>``, and a ``<BehaviorTree>`` without ``ID`` only
    as the one child element."""
    models = [el for el in root.children if el.tag == "TreeNodesModel"]
    if len(models) > 1:
        raise _fail("only one <TreeNodesModel> per file (BT.CPP refuses a second one)",
                    models[1], source)
    if len(root.children) > 1:
        for el in root.children:
            if el.tag == "BehaviorTree" and not el.attrs.get("ID"):
                raise _fail("<BehaviorTree> needs an ID when <root> has other elements "
                            "(BT.CPP refuses it)", el, source)


def _same_element(first: tuple[Element, str | None], el: Element, source: str | None) -> bool:
    other, src = first
    if (other.line, other.column) != (el.line, el.column) or src is None or source is None:
        return False
    return src == source or Path(src).resolve() == Path(source).resolve()


def _twice(tid: str, first: tuple[Element, str | None], source: str | None) -> str:
    """The error of a tree ID registered twice, naming both places. BT.CPP 4.8.2 keeps the
    later one silently (``tree_roots[tree_name] = bt_node`` in ``loadDocImpl``), so which tree
    a ``<SubTree>`` calls would depend on the order the files are registered in."""
    el, src = first
    where = (f"line {el.line}" if src == source
             else f"{src or 'the tree text'}:{el.line}:{el.column}")
    return (f"<BehaviorTree ID={tid!r}> is defined twice: here and at {where} (BT.CPP would "
            f"keep the one registered last; give each tree its own ID)")


def _include(el: Element, source: str | None, trees: dict, seen: set, models: list) -> None:
    rel = el.attrs.get("path")
    if rel is None:
        raise _fail("<include> has no path attribute", el, source)
    base = Path(source).parent if source and source not in ("--bt", "<xml>") else Path(".")
    path = (base / rel).resolve()
    if path in seen:
        raise _fail(f"<include path={rel!r}>: included twice (or in a cycle)", el, source)
    seen.add(path)
    try:
        data = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise _fail(f"<include path={rel!r}>: cannot read {path}: "
                    f"{getattr(e, 'strerror', None) or e}", el, source) from None
    _document(data, str(path), trees, seen, models)


def _is_inner(tag: str) -> bool:
    t = lookup(tag)
    return t is not None and t.category != "leaf"


class _Reader:
    def __init__(self, trees: dict[str, tuple[Element, str | None]], rules: Semantics,
                 mission: Mission | None = None, main: str | None = None) -> None:
        self.trees = trees
        self.main = main              # the tree's own file: positions elsewhere name theirs
        self.rules = rules            # the XML policy: node_library or the paper's -> and ?
        facts = rules.node_facts
        # a 3.x release: <SubTreePlus> calls a tree, as <SubTree> (BT.CPP 4 has no such node)
        self.v3 = facts is not None and facts.xml_format == 3
        self.mission = mission

    def check_kind(self, name: str, kind: str | None, el: Element, source: str | None) -> None:
        """An explicit <Action>/<Condition> must agree with the mission."""
        m = self.mission
        if m is None or kind not in ("action", "condition"):
            return
        if kind == "action" and m.is_condition(name):
            raise _fail(f"<{el.tag} ID={name!r}>: {name!r} is a condition of mission "
                        f"{m.name!r}, not an action", el, source)
        if kind == "condition" and m.is_action(name):
            raise _fail(f"<{el.tag} ID={name!r}>: {name!r} is an action of mission "
                        f"{m.name!r}, not a condition", el, source)

    def tree(self, tid: str, active: tuple[str, ...]) -> Tree:
        el, source = self.trees[tid]
        kids = el.children
        if len(kids) != 1:
            raise _fail(f"<BehaviorTree ID={tid!r}> must have exactly one child, not "
                        f"{len(kids)}", el, source)
        return self.node(kids[0], source, active + (tid,))

    def node(self, el: Element, source: str | None, active: tuple[str, ...]) -> Tree:
        pos = self.pos(el, source)
        attrs = tuple(el.attrs.items())
        tag = el.tag
        explicit = EXPLICIT.get(tag)
        if explicit in ("action", "condition", "control", "decorator"):
            if "ID" not in el.attrs:
                raise _fail(f"<{tag}> has no ID attribute", el, source)
            tag = el.attrs["ID"]
            attrs = tuple((k, v) for k, v in attrs if k != "ID")
            self.check_kind(tag, explicit, el, source)
        if (el.children and self.mission is not None and tag in self.mission.node_names
                and explicit not in ("control", "decorator")):
            raise _fail(f"leaf <{tag}> has child elements (it is a node of mission "
                        f"{self.mission.name!r})", el, source)
        if explicit == "subtree" or (tag == "SubTreePlus" and self.v3):
            return self.subtree(el, source, active)
        if not self.rules.node_library:
            if attrs and not all(k == "name" or btcpp_ignores(k) for k, _ in attrs):
                raise _fail(f"<{el.tag}>: attributes (ports) are outside the paper semantics; "
                            f"use --semantics btcpp", el, source)
            if el.children:
                kind = PAPER_CONTROLS.get(tag)
                if kind is None:
                    raise _fail(f"<{tag}>: the paper semantics reads only ReactiveSequence "
                                f"(->) and ReactiveFallback (?); use --semantics btcpp for "
                                f"BehaviorTree.CPP's {tag}", el, source)
                kids = tuple(self.node(c, source, active) for c in el.children)
                return Node(kind, kids, pos=pos)
            if explicit is None and tag in PAPER_CONTROLS:
                raise _fail(f"<{tag}> has no children", el, source)
            return Leaf(tag, pos=pos)
        if el.children:
            kids = tuple(self.node(c, source, active) for c in el.children)
            return Node(tag, kids, attrs, pos)
        if explicit in ("control", "decorator") or _is_inner(tag):
            # BT.CPP's VerifyXML refuses it too, before any tick (src/xml_parsing.cpp 497-511)
            raise _fail(f"<{tag}> has no children (BT.CPP refuses a control or decorator "
                        f"without children when it loads the XML)", el, source)
        return Leaf(tag, attrs, pos)

    def subtree(self, el: Element, source: str | None, active: tuple[str, ...]) -> Tree:
        tid = el.attrs.get("ID")
        tag = el.tag
        if tid is None:
            raise _fail(f"<{tag}> has no ID attribute", el, source)
        if tid not in self.trees:
            raise _fail(f"<{tag} ID={tid!r}>: no <BehaviorTree> has that ID (trees: "
                        f"{', '.join(self.trees)})", el, source)
        if tid in active:
            raise _fail(f"<{tag} ID={tid!r}>: recursive (through "
                        f"{' -> '.join(active + (tid,))}); BT.CPP cannot instantiate it",
                        el, source)
        if el.children:
            raise _fail(f"<{tag} ID={tid!r}> has child elements", el, source)
        inner = self.tree(tid, active)
        if not self.rules.node_library:
            return inner     # the paper's trees have no SubTree node: inlined as it is
        return Node(tag, (inner,), tuple(el.attrs.items()), self.pos(el, source))

    def pos(self, el: Element, source: str | None) -> Pos:
        """Where ``el`` is: its file too when that is not the tree's own."""
        return Pos(el.line, el.column, None if source == self.main else source)
