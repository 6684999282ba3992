"""One node instance of a compiled tree (:class:`Inst`): what the static half of the compiler
(:mod:`.instances`) knows of a node, and what the control paths (:mod:`.flow`) read."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..mission import Action
from ..nodes.base import NodeType
from ..tree import Node, Tree


@dataclass
class Inst:
    """One node instance of the tree."""

    id: int
    tree: Tree
    parent: int | None
    index: int                               # among the parent's children
    leaf_no: int = -1                        # leaf occurrence, left to right
    children: list[int] = field(default_factory=list)
    type: NodeType | None = None             # library node (None: a mission leaf)
    kind: str = ""                           # ACTION | CONDITION for mission leaves
    action: Action | None = None
    bound: int = 0
    keeps_status: bool = False               # an action whose parent re-ticks it when done
    params: dict = field(default_factory=dict)
    vars: dict[str, int] = field(default_factory=dict)   # local name -> variable index
    can_skip: bool = False
    child_can_skip: bool = False             # can any child return SKIPPED
    name: str | None = None                  # the XML instance name
    goal: str | None = None                  # a condition reading the mission's [goal]

    @property
    def label(self) -> str:
        head = self.tree.kind if isinstance(self.tree, Node) else self.tree.name
        return f"{head}@{self.id}" if self.name is None else f"{head}[{self.name}]@{self.id}"
