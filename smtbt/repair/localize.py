"""Which nodes of a tree a counterexample ticks: where a repair's next edit must change something.

A counterexample run of tree ``T`` ticks some nodes. An edit that changes only nodes the run
never ticks (see :func:`smtbt.repair.edits.changed_nodes`) leaves the run a run of the edited
tree, so the edited tree violates the spec too: no repair starts there. More: if a script of
edits repairs ``T``, one of its edits changes a ticked node (otherwise the run survives them
all), and that edit can be made first when the script's edits are independent. So a search that
only ever makes edits changing a node ticked by the current tree's counterexample still finds
every repair of independent edits, with the fewest edits, and verifies far fewer candidates
(the same argument as counterexample-guided inductive synthesis: each candidate must refute the
counterexample of the last).

The ticked nodes are read off the compiled system, not the tree: the location of every event
of the run (a leaf's tick or halt) with its ancestors, and every inner node the control flow of
the run's transitions went through (``Transition.flow``, which also names nodes that returned
without ticking a child).
"""

from __future__ import annotations

from ..lint.findings import node_table
from ..system import System
from ..verify.result import Lasso
from .edits import Path


def _paths(system: System) -> tuple[list[Path], dict[int, int], list[int | None]]:
    table = node_table(system.tree, None)
    paths: list[Path] = []
    for n in table:
        paths.append(() if n.parent is None else paths[n.parent] + (n.index,))
    by_leaf = {n.leaf_no: n.id for n in table if n.leaf_no >= 0}
    return paths, by_leaf, [n.parent for n in table]


def ticked(system: System, run: Lasso) -> frozenset[Path]:
    """The paths of the nodes ``run`` ticks, with all their ancestors (a superset, never less)."""
    paths, by_leaf, parent = _paths(system)
    ids: set[int] = {0}
    steps = list(run.prefix) + list(run.loop)
    pcs = [s.pc for s in steps]
    firsts = {loc for loc, _ in system.initial}
    for loc in firsts | set(pcs):
        leaf = system.locations[loc].leaf
        if leaf >= 0 and leaf in by_leaf:
            ids.add(by_leaf[leaf])
    # the transitions of the run: (source, event, target) for each step, and the loop's return
    moves: set[tuple[int | None, str, int]] = set()
    prev: int | None = None
    for s in steps:
        moves.add((prev, s.event, s.pc))
        prev = s.pc
    if run.loop:
        moves.add((steps[-1].pc, run.loop[0].event, run.loop[0].pc))
    for t in system.transitions:
        src = t.source
        if ((src, t.event, t.target) in moves
                or (src in firsts and (None, t.event, t.target) in moves)):
            ids.update(node for node, _ in t.flow)
            leaf = system.locations[src].leaf
            if leaf in by_leaf:
                ids.add(by_leaf[leaf])
    for _, flow in system.initial_flows:
        ids.update(node for node, _ in flow)
    out: set[Path] = set()
    for i in ids:
        while i is not None and paths[i] not in out:
            out.add(paths[i])
            i = parent[i]
    return frozenset(out)
