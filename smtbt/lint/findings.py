"""What lint reports: findings located at tree nodes, and the tree's nodes in compiler order.

A :class:`Finding` names its rule, where the node is (``file:line:col`` when the tree carries
positions, and the node's path from the root, so two instances of one SubTree are told apart)
and a one-line reason. :func:`node_table` numbers the nodes of ``System.tree`` in preorder,
the numbering ``Transition.flow`` uses (the BT.CPP compiler's instance ids,
``smtbt/compiler/instances.py``; the paper compiler numbers them the same way).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..limits import LimitReached
from ..tree import Hole, Leaf, Node, Tree


@dataclass(frozen=True, slots=True)
class Finding:
    rule: str
    location: str          # file:line:col (or the tree source when there is no position)
    path: str              # the node's path from the root: Sequence/1.Fallback[recover]/0.GotoA
    message: str
    witness: tuple[tuple[str, ...], ...] = field(default=(), compare=False)  # events per tick

    def text(self) -> str:
        """One line: ``file:line:col: rule: message (at path)``."""
        return f"{self.location}: {self.rule}: {self.message} (at {self.path})"

    def to_json(self) -> dict[str, object]:
        out: dict[str, object] = {"rule": self.rule, "location": self.location,
                                  "path": self.path, "message": self.message}
        if self.witness:
            out["witness"] = [list(t) for t in self.witness]
        return out


@dataclass(frozen=True)
class NodeInfo:
    """One node of the tree: its preorder number, parent, place and label."""

    id: int
    tree: Tree
    parent: int | None
    index: int                       # among the parent's children
    children: tuple[int, ...]
    leaf_no: int                     # leaf occurrence left to right (-1: an inner node)
    path: str
    location: str
    subtree: int                     # bit mask of this node and its descendants

    @property
    def label(self) -> str:
        """``Kind`` or ``Kind[name]`` (the XML name), as the user wrote it."""
        t = self.tree
        head = t.kind if isinstance(t, Node) else t.name if isinstance(t, Leaf) else \
            f"<{t.symbol}>"
        name = (t.attr("name") or t.attr("ID")) if isinstance(t, (Node, Leaf)) else None
        return head if name is None else f"{head}[{name}]"


def node_table(tree: Tree, source: str | None) -> list[NodeInfo]:
    """The tree's nodes in preorder (root 0), with their paths and source locations."""
    raw: list[list] = []           # [tree, parent, index, children, leaf_no, path]
    stack: list[tuple[Tree, int | None, int, str]] = [(tree, None, 0, "")]
    leaf_no = 0
    while stack:
        t, parent, index, prefix = stack.pop()
        k = len(raw)
        if isinstance(t, (Leaf, Hole)):
            no = leaf_no
            leaf_no += 1
        else:
            no = -1
        raw.append([t, parent, index, [], no, ""])
        if parent is not None:
            raw[parent][3].append(k)
        if isinstance(t, Node):
            for i in reversed(range(len(t.children))):
                stack.append((t.children[i], k, i, ""))
    nodes: list[NodeInfo] = []
    for k, (t, parent, index, kids, no, _) in enumerate(raw):
        kids.sort(key=lambda c: raw[c][2])
        pos = getattr(t, "pos", None)
        src = (pos.source if pos is not None and pos.source else None) or source or "<tree>"
        where = f"{src}:{pos.line}:{pos.column}" if pos else src
        nodes.append(NodeInfo(k, t, parent, index, tuple(kids), no, "", where, 0))
    # paths and subtree masks (children have larger numbers than their parent)
    paths: list[str] = [""] * len(nodes)
    masks = [1 << k for k in range(len(nodes))]
    for n in nodes:
        if n.parent is None:
            paths[n.id] = n.label
        else:
            paths[n.id] = f"{paths[n.parent]}/{n.index}.{n.label}"
    for n in reversed(nodes):
        if n.parent is not None:
            masks[n.parent] |= masks[n.id]
    return [NodeInfo(n.id, n.tree, n.parent, n.index, n.children, n.leaf_no, paths[n.id],
                     n.location, masks[n.id]) for n in nodes]


@dataclass(frozen=True)
class LintReport:
    """What lint found, and how much of the state space it saw."""

    findings: tuple[Finding, ...]
    states: int                       # reachable states explored
    complete: bool                    # every reachable state was explored
    undecided: tuple[str, ...] = ()   # rules not decided (the budget ran out, or not modelled)
    notes: tuple[str, ...] = ()
    interrupted: bool = False
    limit: LimitReached | None = None  # the time or memory limit that stopped the exploration

    def to_json(self) -> dict[str, object]:
        return {"findings": [f.to_json() for f in self.findings], "states": self.states,
                "complete": self.complete, "undecided": list(self.undecided),
                "notes": list(self.notes), "interrupted": self.interrupted,
                "limit": str(self.limit) if self.limit is not None else None}
