"""The leaves of a BehaviorTree.CPP XML tree that a mission must give, each with its guessed
kind (action or condition) and why: the first half of ``smtbt init`` (``smtbt.init_mission``
writes the skeleton from them).

The kind is taken from the first of these that says something: Groot2's
``<TreeNodesModel>``; the element that names the leaf in a tree (``<Condition ID="X"/>``);
what the node is in BehaviorTree.CPP 4.8.2 or in nav2's plugins (``missions/nav2.toml``);
the name (``IsDoorOpen``, ``BatteryOK``: a condition); otherwise an action.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from .errors import SyntaxError_
from .mission import EVENT_SUFFIXES, RESERVED, ROOT, Mission, node_name_problem
from .mission_loader import load_mission
from .nodes import lookup
from .nodes.custom import use_mission_nodes
from .semantics import DEFAULT
from .syntax.btcpp_xml import Declared, declared_kinds, parse_xml
from .tree import Leaf, Node, Tree, located

__all__ = ["LeafGuess", "infer_leaves", "unmodelled_inner", "leaves_of", "DEFAULT_BOUND"]

# BT.CPP 4.8.2's built-in leaves that the node library does not model (bt_factory.cpp)
BTCPP_LEAVES = {"WasEntryUpdated": ("action", 0, "BT.CPP's EntryUpdatedAction, a "
                                                 "SyncActionNode")}
_COND_PREFIX = re.compile(r"(Is|Are|Has|Have|Can|Could|Should|Was|Were|Would|Does|Did|Check|"
                          r"Need|Needs)(?=[A-Z_0-9])")
_COND_SUFFIX = re.compile(r"(Available|Reached|Received|Present|Detected|Valid|Invalid|OK|Ok|"
                          r"Empty|Full|Low|High|Open|Closed|Ready|Exists|Near|Nearby|Expired|"
                          r"Updated|Visible|Found|Free|Clear|Charged|Charging|Active|Enabled|"
                          r"Locked|Unlocked|Safe|Done)$")
DEFAULT_BOUND = 1


@dataclass
class LeafGuess:
    """One mission leaf of the tree: its kind, why, and what the XML says about it."""

    name: str
    kind: str                        # "action" | "condition"
    why: str
    line: int
    column: int
    running_bound: int = DEFAULT_BOUND
    ports: list[str] = field(default_factory=list)       # declared in <TreeNodesModel>
    uses: list[str] = field(default_factory=list)        # attributes, as the tree writes them
    instances: list[str] = field(default_factory=list)   # XML name= attributes
    count: int = 0                                       # how many nodes of the tree


def _nav2() -> Mission:
    return load_mission("nav2")


def _name_hint(name: str) -> str | None:
    name = re.split(r"::|/|\.", name)[-1]      # bt_demo_skills::IsArmed: its last part
    m = _COND_PREFIX.match(name)
    if m:
        return f"its name starts with {m.group(1)!r}"
    m = _COND_SUFFIX.search(name)
    if m and len(name) > len(m.group(1)):
        return f"its name ends with {m.group(1)!r}"
    return None


def unmodelled_inner(tree: Tree) -> list[Node]:
    """The nodes with children that the node library does not model (``Precondition``,
    ``LoopDouble``, a plugin's control node): a check refuses them, each at its line."""
    out: list[Node] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            if lookup(t.kind) is None:
                out.append(t)
            stack.extend(reversed(t.children))
    return out


def leaves_of(tree: Tree) -> list[Leaf]:
    out: list[Leaf] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Leaf):
            if lookup(t.name) is None:
                out.append(t)
        elif isinstance(t, Node):
            stack.extend(reversed(t.children))
    return out


def _where(d: Declared) -> str:
    return f"{Path(d.source).name if d.source else 'the file'}:{d.line}"


def _declared(decls: list[Declared]) -> dict[str, Declared]:
    """The one kind each name is declared with; two kinds for one name is a located error."""
    first: dict[str, Declared] = {}
    for d in decls:
        seen = first.setdefault(d.name, d)
        if seen.kind != d.kind:
            raise SyntaxError_(f"<{d.kind.capitalize()} ID={d.name!r}>: {d.name!r} is also "
                               f"declared <{seen.kind.capitalize()}> ({_where(seen)}); a node "
                               f"is one kind", source=d.source, line=d.line, column=d.column)
    return first


def _at(leaf: Leaf, source: str | None) -> dict:
    """The location keywords of an error at ``leaf`` (in its own file, when another
    registered file holds it)."""
    return located(leaf.pos, source)


def _check_name(leaf: Leaf, source: str | None) -> None:
    at = _at(leaf, source)
    problem = node_name_problem(leaf.name)
    if problem is not None:
        raise SyntaxError_(f"<{leaf.name}>: a mission leaf's name {problem}; this one needs "
                           f"another ID", **at)
    if leaf.name in RESERVED or leaf.name == ROOT:
        raise SyntaxError_(f"<{leaf.name}>: {leaf.name!r} is a reserved word of smtbt's specs; "
                           f"this leaf needs another ID to be modelled", **at)


def infer_leaves(text: str, source: str | None = None, tree_id: str | None = None,
                 also: tuple[tuple[str, str], ...] = (),
                 btcpp_version: str | None = None) -> tuple[Tree, list[LeafGuess]]:
    """The tree of a BT.CPP XML text and its mission leaves in document order, each with its
    guessed kind; a located ``SmtbtError`` when the XML does not give one tree or a leaf
    cannot be a mission leaf (two kinds, a name that is not an identifier).
    ``btcpp_version``: the release whose XML and node library the text is read by (default
    4.8.2)."""
    rules = DEFAULT if btcpp_version is None else DEFAULT.at_release(btcpp_version)
    nav2 = _nav2()       # loading it sets the library: before the release's is set below
    use_mission_nodes((), rules.node_facts)   # no mission yet: the library's own inner nodes
    tree = parse_xml(text, source, None, tree_id, also, rules)   # also: files registered first
    decls = declared_kinds(text, source, also)
    trees = {d.name: d for d in decls if d.kind == "tree"}
    declared = _declared([d for d in decls if d.kind != "tree"])
    guesses: dict[str, LeafGuess] = {}
    inner = {n.kind: n for n in unmodelled_inner(tree)}
    for leaf in leaves_of(tree):
        _check_name(leaf, source)
        if leaf.name in trees:
            raise SyntaxError_(f"<{leaf.name}/> names a <BehaviorTree> ({_where(trees[leaf.name])})"
                               f": a tree is called with <SubTree ID=\"{leaf.name}\"/> (BT.CPP "
                               f"refuses this leaf unless a node of that name is registered)",
                               **_at(leaf, source))
        if leaf.name in inner:
            at = inner[leaf.name].pos
            raise SyntaxError_(f"<{leaf.name}> is a leaf here and has children at line "
                               f"{at.line if at else '?'}: a node is a leaf or not (BT.CPP "
                               f"refuses it too)", **_at(leaf, source))
        line, col = (leaf.pos.line, leaf.pos.column) if leaf.pos else (0, 0)
        g = guesses.get(leaf.name)
        if g is None:
            g = guesses[leaf.name] = _guess(leaf.name, declared.get(leaf.name), nav2, line, col,
                                            source)
        attrs = [f"{k}={json.dumps(v)}" for k, v in leaf.attrs
                 if k not in ("name", "_description")]
        g.uses.extend(a for a in attrs if a not in g.uses)
        g.count += 1
        iname = dict(leaf.attrs).get("name")
        if iname and iname != leaf.name and iname not in g.instances:
            g.instances.append(iname)
    events = {n + s for n in guesses for s in EVENT_SUFFIXES}
    for g in guesses.values():
        if g.name in events:
            raise SyntaxError_(f"<{g.name}>: its name is an event of another leaf "
                               f"({g.name[:-2]}); this leaf needs another ID", source=source,
                               line=g.line, column=g.column)
    return tree, list(guesses.values())


def _guess(name: str, decl: Declared | None, nav2: Mission, line: int, col: int,
           source: str | None) -> LeafGuess:
    if decl is not None and decl.kind not in ("action", "condition"):
        raise SyntaxError_(f"<{name}> is a leaf here but declared <{decl.kind.capitalize()}> "
                           f"({_where(decl)}): smtbt does not model this {decl.kind}",
                           source=source, line=line, column=col)
    if decl is not None:
        how = ("Groot2's <TreeNodesModel> declares" if decl.origin == "model"
               else "the tree writes")
        g = LeafGuess(name, decl.kind, f"{how} <{decl.kind.capitalize()} ID=\"{name}\"> "
                                       f"({_where(decl)})", line, col)
        g.ports = [f"{d.split('_')[0]} {p}" for d, p in decl.ports]
    elif name in BTCPP_LEAVES:
        kind, bound, what = BTCPP_LEAVES[name]
        g = LeafGuess(name, kind, what, line, col, bound)
    elif nav2.is_action(name) or nav2.is_condition(name):
        kind = "action" if nav2.is_action(name) else "condition"
        g = LeafGuess(name, kind, f"nav2's {kind} plugin of that name (missions/nav2.toml)",
                      line, col)
    else:
        hint = _name_hint(name)
        g = LeafGuess(name, "condition" if hint else "action",
                      f"{hint}, so a condition" if hint else
                      "nothing says it is a condition, so an action", line, col)
    if g.kind == "action" and nav2.is_action(name):
        model = next(a for a in nav2.actions if a.name == name)
        if model.running_bound == 0:
            g.running_bound = 0
            g.why += "; nav2's SyncActionNode: running_bound = 0"
    return g
