"""Graphviz pictures of trees and counterexamples, in the style of the paper's figures.

:func:`tree_dot` draws a tree as the paper does (Hong et al., Fig. 1): Sequence and Fallback as
boxes labelled ``→`` and ``?``, actions as grey rectangles, conditions as ellipses (holes as
dashed diamonds). Which leaf is an action comes from the compiled system's locations.

:func:`counterexample_dot` draws a lasso: the tree once per tick (as grouped by
:func:`smtbt.report.ticks`, so a tick cut by the loop's start appears in two panels), visited
leaves numbered in the order they were ticked and coloured by the status their event returned
(read from the system's transitions), control nodes coloured by the status they returned (the
status of the last leaf ticked below them, which is what a Sequence/Fallback propagates), nodes
not ticked greyed out, and the loop marked by a back edge "repeats forever". Both are pure
functions returning DOT text; :mod:`smtbt.export.files` runs ``dot`` for SVG and PNG.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import logic as L
from ..report import ticks
from ..system import ACTION, CONDITION, FAILURE, HOLE, RUNNING, SUCCESS, System
from ..tree import FALLBACK, Node, Tree, to_text
from ..verify.result import Lasso, Step

__all__ = ["tree_dot", "counterexample_dot", "export", "STATUS_COLOURS"]

STATUS_COLOURS = {SUCCESS: "#9be29b", FAILURE: "#f4a3a3", RUNNING: "#f9d27c"}
_SYMBOL = {FALLBACK: "?", "->": "\u2192"}
_FONT = "Helvetica"


@dataclass(frozen=True, slots=True)
class _Shape:
    """One node of the drawing: preorder id, parent id, label, what it is."""

    id: int
    parent: int | None
    label: str
    kind: str            # "control" | ACTION | CONDITION | HOLE
    leaf: int | None     # location index (program counter) of a leaf


def _shapes(system: System) -> list[_Shape]:
    """The tree's nodes in preorder; leaves carry their location (left-to-right order)."""
    out: list[_Shape] = []
    stack: list[tuple[Tree, int | None]] = [(system.tree, None)]
    leaf = 0
    while stack:
        t, parent = stack.pop()
        i = len(out)
        if isinstance(t, Node):
            out.append(_Shape(i, parent, _SYMBOL[t.kind], "control", None))
            stack.extend((c, i) for c in reversed(t.children))
        else:
            loc = system.locations[leaf]
            label = f"<{loc.name}>" if loc.kind == HOLE else loc.name
            out.append(_Shape(i, parent, label, loc.kind, leaf))
            leaf += 1
    return out


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _attrs(shape: _Shape, fill: str | None = None, dim: bool = False) -> dict[str, str]:
    if shape.kind == "control":
        a = {"shape": "box", "width": "0.45", "height": "0.4", "fontsize": "18"}
    elif shape.kind == ACTION:
        a = {"shape": "box", "style": "filled", "fillcolor": "#c8c8c8"}
    elif shape.kind == CONDITION:
        a = {"shape": "ellipse"}
    else:
        a = {"shape": "diamond", "style": "dashed"}
    a["label"] = shape.label
    if fill is not None:
        a["style"] = "filled,bold" if shape.kind != HOLE else "filled,dashed"
        a["fillcolor"] = fill
    elif dim:
        a["style"] = "dashed" if shape.kind != ACTION else "filled,dashed"
        if shape.kind == ACTION:
            a["fillcolor"] = "#eeeeee"
        a["color"] = a["fontcolor"] = "#999999"
    return a


def _node(name: str, attrs: dict[str, str]) -> str:
    return f"{name} [" + ", ".join(f"{k}={_q(v)}" for k, v in attrs.items()) + "];"


def _header(title: str) -> list[str]:
    return ["digraph smtbt {", f"  graph [label={_q(title)}, labelloc=t, fontname={_q(_FONT)}, "
            f"ordering=out, nodesep=0.25, ranksep=0.35];",
            f"  node [fontname={_q(_FONT)}];", f"  edge [arrowhead=none, fontname={_q(_FONT)}];"]


def tree_dot(system: System, title: str | None = None) -> str:
    """DOT text of the system's tree in the paper's style; pure and deterministic."""
    shapes = _shapes(system)
    out = _header(title if title is not None else f"{system.mission.name}: "
                  f"{to_text(system.tree)}")
    for s in shapes:
        out.append("  " + _node(f"n{s.id}", _attrs(s)))
    for s in shapes:
        if s.parent is not None:
            out.append(f"  n{s.parent} -> n{s.id};")
    out.append("}")
    return "\n".join(out) + "\n"


def _sources(lasso: Lasso) -> list[int]:
    """The program counter each step was taken from: the previous step's ``pc`` (0 first)."""
    steps = lasso.prefix + lasso.loop
    return [0] + [s.pc for s in steps[:-1]]


def _status(system: System, pc: int, step: Step) -> str:
    for t in system.outgoing(pc):
        if t.event == step.event:
            return t.status
    raise ValueError(f"the lasso's event {step.event!r} is not a transition of leaf {pc}")


def counterexample_dot(system: System, lasso: Lasso, formula: L.Formula | None = None) -> str:
    """DOT text of a counterexample: one panel per tick, the loop marked; pure."""
    shapes = _shapes(system)
    by_leaf = {s.leaf: s for s in shapes if s.leaf is not None}
    parent = {s.id: s.parent for s in shapes}
    sources = _sources(lasso)
    title = f"{system.mission.name}: {to_text(system.tree)}"
    if formula is not None:
        title += f"\nviolates {L.to_text(formula)}"
    out = _header(title)
    out[1] = out[1].replace("ordering=out,", "ordering=out, compound=true, newrank=true,")
    index = 0
    panels: list[tuple[int, str]] = []      # (panel number, label) of tick panels
    loop_panel: int | None = None
    for label, steps in ticks(lasso):
        if label == "loop":
            loop_panel = len(panels)
            continue
        p = len(panels)
        status: dict[int, str] = {}
        order: dict[int, list[int]] = {}
        for k, step in enumerate(steps):
            pc = sources[index + k]
            st = _status(system, pc, step)
            leaf = by_leaf[pc]
            order.setdefault(leaf.id, []).append(index + k + 1)
            node: int | None = leaf.id
            while node is not None:       # a control node returns its last ticked leaf's status
                status[node] = st
                node = parent[node]
        index += len(steps)
        events = " ".join(s.event for s in steps)
        conds = ", ".join(sorted(steps[-1].conditions)) or "-"
        caption = f"{label}: {events}\n[{conds}]"
        if loop_panel == p:
            caption = "\u27f2 loop starts here\n" + caption
        out.append(f"  subgraph cluster_{p} {{")
        out.append(f"    graph [label={_q(caption)}, labeljust=l, fontsize=11, style=rounded, "
                   f"color={_q('#3465a4' if loop_panel is not None and p >= loop_panel else '#888888')}];")
        for s in shapes:
            attrs = _attrs(s, STATUS_COLOURS.get(status.get(s.id, "")), dim=s.id not in status)
            if s.id in order:   # the paper's Fig. 1 numbers the ticked nodes in order
                attrs["label"] = f"{','.join(map(str, order[s.id]))}: {attrs['label']}"
            out.append("    " + _node(f"p{p}_n{s.id}", attrs))
        for s in shapes:
            if s.parent is not None:
                style = "" if s.id in status else " [color=\"#bbbbbb\"]"
                out.append(f"    p{p}_n{s.parent} -> p{p}_n{s.id}{style};")
        out.append("  }")
        panels.append((p, caption))
    if len(panels) > 1:
        out.append("  { rank=same; " + " ".join(f"p{p}_n0;" for p, _ in panels) + " }")
    if loop_panel is not None and panels:
        last = panels[-1][0]
        clip = f", ltail=cluster_{last}, lhead=cluster_{loop_panel}" if last != loop_panel else ""
        out.append(f"  p{last}_n0 -> p{loop_panel}_n0 [arrowhead=normal, style=dashed, "
                   f"color=\"#3465a4\", constraint=false, label=\"repeats forever\", "
                   f"fontcolor=\"#3465a4\"{clip}];")
    out.append("  // fill: green success, red failure, orange running; grey dashed: not ticked;")
    out.append("  // numbers: positions of the leaf's events in the run (from 1)")
    out.append("}")
    return "\n".join(out) + "\n"


def export(system: System, formula: L.Formula) -> str:
    """The registry's entry point: the tree picture (the spec is not drawn)."""
    return tree_dot(system)
