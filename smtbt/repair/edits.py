"""Edits of a behavior tree, the steps of a repair: what they are, how they apply, how they read.

An edit names a node by its *path* (child indices from the root; ``()`` is the root) in the
tree it applies to, so a script of edits applies left to right, each to the result of the one
before. The kinds are the ones issue 11 asks for:

* ``replace-leaf``: a leaf becomes another leaf of the mission;
* ``replace-node``: an inner node gets another kind (its children stay; ports the new kind
  does not declare are dropped, the ``name`` attribute is kept);
* ``wrap``: a subtree is put under a new decorator;
* ``unwrap``: a one-child node (a decorator, a one-child control) is replaced by its child;
* ``delete``: a child of a node with at least two children is removed with its subtree;
* ``insert``: a new leaf becomes child ``index`` of a control node;
* ``move``: a subtree is taken out and put back as child ``index`` of the node at ``to``
  (a path in the tree *after* the removal);
* ``swap``: children ``index`` and ``other`` of one node trade places.

Each edit also says which nodes it changes (:func:`changed_nodes`): the repair's localisation
(:mod:`.localize`) keeps only edits that change a node some counterexample ticks.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..tree import Leaf, Node, Tree, to_text

Path = tuple[int, ...]

KINDS = ("replace-leaf", "replace-node", "wrap", "unwrap", "delete", "insert", "move", "swap")


@dataclass(frozen=True, slots=True)
class Edit:
    """One step of a repair script (see the module docstring for each kind's fields)."""

    kind: str
    path: Path                       # the node edited; insert: the parent
    new: Tree | None = None          # replace-leaf / insert: the leaf; replace-node / wrap: a
    #                                  template Node(kind, (placeholder,), attrs)
    index: int = 0                   # insert / move: the position; swap: the first child
    other: int = 0                   # swap: the second child
    to: Path = ()                    # move: the new parent, in the tree after the removal

    def to_json(self, before: Tree, source: str | None = None) -> dict[str, object]:
        out: dict[str, object] = {"kind": self.kind, "path": list(self.path),
                                  "location": location(before, self.path, source),
                                  "text": describe(self, before, source)}
        if self.new is not None:
            out["new"] = _head(self.new)
        if self.kind in ("insert", "move"):
            out["index"] = self.index
        if self.kind == "move":
            out["to"] = list(self.to)
        if self.kind == "swap":
            out["other"] = self.other
        return out


def at(tree: Tree, path: Path) -> Tree:
    for i in path:
        assert isinstance(tree, Node)
        tree = tree.children[i]
    return tree


def replace(tree: Tree, path: Path, new: Tree) -> Tree:
    """``tree`` with the subtree at ``path`` replaced by ``new`` (positions elsewhere kept)."""
    if not path:
        return new
    assert isinstance(tree, Node)
    i = path[0]
    kids = list(tree.children)
    kids[i] = replace(kids[i], path[1:], new)
    return Node(tree.kind, tuple(kids), tree.attrs, tree.pos)


def _with_children(node: Node, kids: list[Tree]) -> Node:
    return Node(node.kind, tuple(kids), node.attrs, node.pos)


def apply(tree: Tree, e: Edit) -> Tree:
    """The tree after edit ``e``; ``ValueError`` if ``e`` does not fit ``tree``."""
    target = at(tree, e.path)
    k = e.kind
    if k == "replace-leaf":
        if not isinstance(target, Leaf) or not isinstance(e.new, Leaf):
            raise ValueError("replace-leaf needs a leaf")
        return replace(tree, e.path, e.new)
    if k == "replace-node":
        if not isinstance(target, Node) or not isinstance(e.new, Node):
            raise ValueError("replace-node needs an inner node")
        return replace(tree, e.path, Node(e.new.kind, target.children, e.new.attrs, target.pos))
    if k == "wrap":
        if not isinstance(e.new, Node):
            raise ValueError("wrap needs a node kind")
        return replace(tree, e.path, Node(e.new.kind, (target,), e.new.attrs))
    if k == "unwrap":
        if not isinstance(target, Node) or len(target.children) != 1:
            raise ValueError("unwrap needs a node with one child")
        return replace(tree, e.path, target.children[0])
    if k == "delete":
        parent = at(tree, e.path[:-1]) if e.path else None
        if not isinstance(parent, Node) or len(parent.children) < 2:
            raise ValueError("delete needs a parent with two children or more")
        kids = list(parent.children)
        del kids[e.path[-1]]
        return replace(tree, e.path[:-1], _with_children(parent, kids))
    if k == "insert":
        if not isinstance(target, Node) or e.new is None:
            raise ValueError("insert needs a parent node")
        kids = list(target.children)
        kids.insert(e.index, e.new)
        return replace(tree, e.path, _with_children(target, kids))
    if k == "swap":
        if not isinstance(target, Node):
            raise ValueError("swap needs a parent node")
        kids = list(target.children)
        kids[e.index], kids[e.other] = kids[e.other], kids[e.index]
        return replace(tree, e.path, _with_children(target, kids))
    if k == "move":
        removed = apply(tree, Edit("delete", e.path))
        parent = at(removed, e.to)
        if not isinstance(parent, Node):
            raise ValueError("move needs a parent node")
        kids = list(parent.children)
        kids.insert(e.index, target)
        return replace(removed, e.to, _with_children(parent, kids))
    raise ValueError(f"unknown edit kind {k!r}")


def changed_nodes(e: Edit) -> list[Path]:
    """The nodes of the tree *before* ``e`` whose behaviour ``e`` may change.

    A node not ticked in a run, with no ticked node below it changed, behaves the same in that
    run; so a run that ticks none of these paths is a run of the edited tree as well (its
    parent ticks the same children in the same order). ``delete``/``insert``/``swap`` change
    the parent's child list; ``move`` changes both parents (the new one is named in the tree
    before the removal by :func:`before_removal`).
    """
    k = e.kind
    if k in ("replace-leaf", "replace-node", "wrap", "unwrap"):
        return [e.path]
    if k == "delete":
        return [e.path[:-1]]
    if k in ("insert", "swap"):
        return [e.path]
    if k == "move":
        return [e.path[:-1], before_removal(e.to, e.path)]
    raise ValueError(k)


def before_removal(to: Path, removed: Path) -> Path:
    """Path ``to`` (in the tree after removing ``removed``) as a path in the tree before."""
    p, n = list(to), len(removed)
    if len(p) >= n and tuple(p[:n - 1]) == removed[:-1] and p[n - 1] >= removed[-1]:
        p[n - 1] += 1
    return tuple(p)


def _head(t: Tree) -> str:
    if isinstance(t, Node):
        attrs = "".join(f" {k}={v}" for k, v in t.attrs if k != "name")
        return f"{t.kind}{attrs}"
    return to_text(t)


def label(t: Tree) -> str:
    """``Kind`` or ``Kind[name]`` for a node, the leaf's name for a leaf."""
    head = t.kind if isinstance(t, Node) else t.name if isinstance(t, Leaf) else to_text(t)
    name = t.attr("name") if isinstance(t, (Node, Leaf)) else None
    return head if not name or name == head else f"{head}[{name}]"


def location(tree: Tree, path: Path, source: str | None = None) -> str:
    """``file:line:col`` of the node at ``path`` when it has a position, else its path."""
    t = at(tree, path)
    pos = getattr(t, "pos", None)
    where = "/".join(str(i) for i in path) or "root"
    if pos is None:
        return f"node {where}"
    return f"{pos.source or source or '<tree>'}:{pos.line}:{pos.column}"


def describe(e: Edit, tree: Tree, source: str | None = None) -> str:
    """One readable line: what ``e`` does to ``tree``, naming nodes as the user wrote them."""
    t = at(tree, e.path)
    here = f"{label(t)} ({location(tree, e.path, source)})"
    k = e.kind
    if k == "replace-leaf":
        return f"replace leaf {here} with {_head(e.new)}"
    if k == "replace-node":
        return f"change {here} into {_head(e.new)}"
    if k == "wrap":
        return f"wrap {here} in {_head(e.new)}"
    if k == "unwrap":
        return f"remove {here}, keeping its child {label(t.children[0])}"
    if k == "delete":
        return f"delete {here}"
    if k == "insert":
        return f"insert {_head(e.new)} as child {e.index + 1} of {here}"
    if k == "swap":
        a, b = t.children[e.index], t.children[e.other]
        return f"swap children {e.index + 1} ({label(a)}) and {e.other + 1} ({label(b)}) of {here}"
    if k == "move":
        before = before_removal(e.to, e.path)
        dest = at(tree, before)
        return (f"move {here} to child {e.index + 1} of {label(dest)} "
                f"({location(tree, before, source)})")
    raise ValueError(k)
