"""What a node *can* return, asked of the node library through the compiler.

Whether "never succeeds" is a defect depends on the node: a KeepRunningUntilFailure never
succeeds by design, a Sequence that never succeeds has a problem. Lint does not know node names;
it asks: compile the node (its kind and ports as written) over stand-in children that return
given sets of statuses, explore that small system, and read what the node returned. With
children that may return anything this is what the node's *type* can do; with children that
return what the real children returned in the tree, it says whether the children explain a
status the node never returns.

A stand-in child for a set of statuses is a mission action of a small generated mission
(``running_bound`` 1 for RUNNING, ``may_fail`` for FAILURE), ``AlwaysFailure`` (failure only), a
search hole (RUNNING only), or ``ForceFailure`` over a running action (failure or RUNNING).
"""

from __future__ import annotations

from functools import lru_cache

from ..errors import SmtbtError
from ..mission import Mission
from ..mission_loader import parse_mission
from ..system import FAILURE, RUNNING, SUCCESS
from ..compiler import compile_system
from ..tree import Hole, Leaf, Node, Tree

FREE = frozenset({SUCCESS, FAILURE, RUNNING})
ANY = FREE | {"skipped"}
Statuses = frozenset[str]


def _stand_in(i: int, want: Statuses) -> tuple[Tree, str | None]:
    """A subtree returning exactly ``want`` (a non-empty subset of FREE), and the mission
    action it needs (its TOML table), if any."""
    name = f"K{i}"
    bound = 1 if RUNNING in want else 0
    fails = FAILURE in want
    if SUCCESS in want:
        return Leaf(name), (f"[actions.{name}]\nrunning_bound = {bound}\n"
                            f"may_fail = {'true' if fails else 'false'}\n")
    if want == {FAILURE}:
        return Leaf("AlwaysFailure"), None
    if want == {RUNNING}:
        return Hole(name), None
    # failure or running
    return Node("ForceFailure", (Leaf(name),)), f"[actions.{name}]\nrunning_bound = 1\n"


@lru_cache(maxsize=4096)
def node_returns(kind: str, attrs: tuple, kids: tuple[Statuses, ...],
                 release: str | None = None) -> Statuses:
    """The statuses node ``kind`` (with ``attrs``) returns over stand-in children returning
    ``kids[i]`` (an empty set: any status), under the node rules of BT.CPP ``release`` (None:
    the default, 4.8.2). ANY when the library refuses the combination."""
    from .findings import node_table
    from .reach import explore
    children, tables = [], []
    for i, want in enumerate(kids):
        t, table = _stand_in(i, (want & FREE) or FREE)
        children.append(t)
        if table:
            tables.append(table)
    tree: Tree = Node(kind, tuple(children), attrs) if children else Leaf(kind, attrs)
    try:
        system = compile_system(_mission("\n".join(tables), release), tree, None)
    except SmtbtError:
        return ANY
    facts = explore(system, node_table(tree, None), frozenset(), 100_000)
    if not facts.complete:
        return ANY
    return frozenset(facts.statuses[0])


@lru_cache(maxsize=256)
def _mission(tables: str, release: str | None = None) -> Mission:
    version = f'btcpp_version = "{release}"\n' if release is not None else ""
    text = ('name = "lint-stand-in"\nsemantics = "btcpp"\n' + version
            + 'conditions = ["Unused"]\nspec = "F idle"\n' + tables)
    return parse_mission(text, "<lint stand-in>")


def type_returns(tree: Tree, release: str | None = None) -> Statuses:
    """What the node's type can return when its children may return anything (at BT.CPP
    ``release``, the mission's ``btcpp_version``)."""
    if isinstance(tree, Node):
        return node_returns(_kind(tree), tree.attrs, tuple(FREE for _ in tree.children),
                            release)
    if isinstance(tree, Leaf):
        return node_returns(tree.name, tree.attrs, (), release)
    return frozenset({RUNNING})


def _kind(tree: Node) -> str:
    # the paper's memoryless -> and ? are the library's reactive nodes (smtbt.nodes.PAPER_KINDS)
    from ..nodes import PAPER_KINDS
    return PAPER_KINDS.get(tree.kind, tree.kind)


def returns_over(tree: Node, kids: list[Statuses], release: str | None = None) -> Statuses:
    """What the node returns when child i returns the statuses ``kids[i]`` (at ``release``)."""
    return node_returns(_kind(tree), tree.attrs, tuple(frozenset(k) for k in kids), release)
