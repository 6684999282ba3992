"""Graphviz pictures of trees and counterexamples, in the style of the paper's figures.

:func:`tree_dot` draws a tree as the paper does (Hong et al., Fig. 1): Sequence and Fallback as
boxes labelled ``→`` and ``?``, actions as grey rectangles, conditions as ellipses (holes as
dashed diamonds). Which leaf is an action comes from the compiled system's locations.

:func:`counterexample_dot` draws a lasso: the tree once per tick (cut where ``ends_tick``
says), visited leaves numbered by their positions in the run and coloured by the status their
event returned (read from the system's transitions), control nodes coloured by the status they
returned (the status of the last leaf ticked below them, which is what a Sequence/Fallback
propagates), nodes not ticked greyed out, and the loop marked: its first event gets a double
border and a dashed back edge "repeats from position k" leads to its tick. Both are pure
functions returning DOT text; :mod:`smtbt.export.files` runs ``dot`` for SVG and PNG.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import logic as L
from ..nodes import lookup
from ..system import ACTION, CONDITION, FAILURE, HALTED, HOLE, RUNNING, SUCCESS, System
from ..tree import FALLBACK, Leaf, Node, Tree, to_text
from ..verify.result import Lasso, Step

__all__ = ["tree_dot", "counterexample_dot", "export", "STATUS_COLOURS", "Shape", "tree_shapes",
           "leaf_of", "step_sources", "step_status"]

STATUS_COLOURS = {SUCCESS: "#9be29b", FAILURE: "#f4a3a3", RUNNING: "#f9d27c",
                  HALTED: "#a9c4eb"}
LIBRARY_LEAF = "library"
_SYMBOL = {FALLBACK: "?", "->": "\u2192"}
_FONT = "Helvetica"


@dataclass(frozen=True, slots=True)
class Shape:
    """One node of the drawing: preorder id, parent id, label, what it is (the HTML report
    draws the same nodes)."""

    id: int
    parent: int | None
    label: str
    kind: str            # "control" | "decorator" | ACTION | CONDITION | HOLE | LIBRARY_LEAF
    leaf: int | None     # leaf occurrence (left to right) of a leaf


def tree_shapes(system: System) -> list[Shape]:
    """The tree's nodes in preorder; leaves carry their occurrence number (left to right)."""
    kinds = {loc.leaf: loc.kind for loc in system.locations
             if loc.leaf >= 0 and loc.kind in (ACTION, CONDITION, HOLE)}
    out: list[Shape] = []
    stack: list[tuple[Tree, int | None]] = [(system.tree, None)]
    leaf = 0
    while stack:
        t, parent = stack.pop()
        i = len(out)
        if isinstance(t, Node):
            ntype = lookup(t.kind)
            kind = "decorator" if ntype is not None and ntype.category == "decorator" \
                else "control"
            label = _SYMBOL.get(t.kind, t.kind)
            params = [f"{k}={v}" for k, v in t.attrs if k != "name"]
            if t.kind not in _SYMBOL and (params or t.attr("name")):
                label += "\n" + " ".join(([t.attr("name")] if t.attr("name") else []) + params)
            out.append(Shape(i, parent, label, kind, None))
            stack.extend((c, i) for c in reversed(t.children))
        else:
            kind = kinds.get(leaf, LIBRARY_LEAF)
            label = f"<{t.symbol}>" if kind == HOLE else t.name  # type: ignore[union-attr]
            if isinstance(t, Leaf) and t.attr("name"):
                label += f"\n{t.attr('name')}"
            out.append(Shape(i, parent, label, kind, leaf))
            leaf += 1
    return out


def leaf_of(system: System, pc: int) -> int | None:
    """The leaf occurrence a location belongs to (None: an idle tick)."""
    leaf = system.locations[pc].leaf
    return leaf if leaf >= 0 else None


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _attrs(shape: Shape, fill: str | None = None, dim: bool = False) -> dict[str, str]:
    if shape.kind == "control":
        big = len(shape.label) <= 2
        a = {"shape": "box", "width": "0.45", "height": "0.4", "fontsize": "18" if big else "11"}
    elif shape.kind == "decorator":
        a = {"shape": "hexagon", "fontsize": "11"}
    elif shape.kind == LIBRARY_LEAF:
        a = {"shape": "box", "style": "rounded", "fontsize": "11"}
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


def tree_dot(system: System, title: str | None = None, ids: str | None = None) -> str:
    """DOT text of the system's tree in the paper's style; pure and deterministic.

    ``ids``: give node ``k`` the element id ``{ids}n{k}`` and its edge ``{ids}e{k}`` (the HTML
    report finds them in the SVG)."""
    shapes = tree_shapes(system)
    out = _header(title if title is not None else f"{system.mission.name}: "
                  f"{to_text(system.tree)}")
    for s in shapes:
        attrs = _attrs(s)
        if ids is not None:
            attrs["id"] = f"{ids}n{s.id}"
        out.append("  " + _node(f"n{s.id}", attrs))
    for s in shapes:
        if s.parent is not None:
            out.append(f"  n{s.parent} -> n{s.id}" + (f" [id={ids}e{s.id}]" if ids is not None
                                                      else "") + ";")
    out.append("}")
    return "\n".join(out) + "\n"


def _spans(shapes: list[Shape]) -> dict[int, tuple[int, int]]:
    """Each node's first and last leaf location (leaves of a subtree are contiguous)."""
    span: dict[int, tuple[int, int]] = {}
    for s in reversed(shapes):           # children come after their parent in preorder
        lo_hi = (s.leaf, s.leaf) if s.leaf is not None else span[s.id]
        span[s.id] = lo_hi
        if s.parent is not None:
            lo, hi = span.get(s.parent, lo_hi)
            span[s.parent] = (min(lo, lo_hi[0]), max(hi, lo_hi[1]))
    return span


def step_sources(system: System, lasso: Lasso) -> list[int]:
    """The location each step was taken from: the previous step's ``pc`` (first: the initial
    location that emits the first event)."""
    steps = lasso.prefix + lasso.loop
    starts = system.start_locations
    first = next((pc for pc in starts
                  if any(t.event == steps[0].event for t in system.outgoing(pc))), starts[0])
    return [first] + [s.pc for s in steps[:-1]]


def step_status(system: System, pc: int, step: Step) -> str:
    """The status the event of ``step``, taken from location ``pc``, returned."""
    for t in system.outgoing(pc):
        if t.event == step.event:
            return t.status
    raise ValueError(f"the lasso's event {step.event!r} is not a transition of leaf {pc}")


def _panels(lasso: Lasso) -> list[tuple[int, list[Step]]]:
    """The run cut into whole ticks: (position of the first step, steps); the last tick may be
    incomplete (when the loop starts inside a tick, it ends inside one too)."""
    steps = lasso.prefix + lasso.loop
    out: list[tuple[int, list[Step]]] = []
    current: list[Step] = []
    first = 0
    for i, step in enumerate(steps):
        if not current:
            first = i
        current.append(step)
        if step.ends_tick:
            out.append((first, current))
            current = []
    if current:
        out.append((first, current))
    return out


@dataclass(frozen=True)
class _Drawing:
    """What every panel of a counterexample's drawing reads."""

    system: System
    shapes: list[Shape]
    by_leaf: dict[int, Shape]            # leaf occurrence -> its node
    parent: dict[int, int | None]
    span: dict[int, tuple[int, int]]     # node -> its first and last leaf
    sources: list[int]                   # the location each step was taken from
    panels: list[tuple[int, list[Step]]]
    loop_at: int                         # 0-based index of the loop's first step
    loop_panel: int
    witness: set[int]                    # positions that witness why the spec fails


def counterexample_dot(system: System, lasso: Lasso, formula: L.Formula | None = None) -> str:
    """DOT text of a counterexample: one panel per tick, the loop marked; pure.

    Positions are numbered from 1. A control node is coloured once it has returned in the
    panel: when the tick ends, or when the leaf ticked next (the step's ``pc``, the target of
    the system's transition) lies outside it. In an incomplete last tick the nodes whose subtree
    holds that next leaf are still pending (white, bold).
    """
    shapes = tree_shapes(system)
    loop_at = len(lasso.prefix)
    title = f"{system.mission.name}: {to_text(system.tree)}"
    witness: set[int] = set()
    if formula is not None:
        title += f"\nviolates {L.to_text(formula)}"
        from ..verify.why import why
        reason = why(formula, lasso)
        if reason is not None:
            title += f"\nwhy: {reason.text}"
            witness = set(reason.positions)
    out = _header(title)
    out[1] = out[1].replace("ordering=out,", "ordering=out, compound=true, newrank=true,")
    panels = _panels(lasso)
    loop_panel = next(p for p, (first, steps) in enumerate(panels)
                      if first <= loop_at < first + len(steps))
    d = _Drawing(system, shapes, {s.leaf: s for s in shapes if s.leaf is not None},
                 {s.id: s.parent for s in shapes}, _spans(shapes), step_sources(system, lasso),
                 panels, loop_at, loop_panel, witness)
    for p in range(len(panels)):
        out += _panel(d, p)
    out += _loop_edge(d)
    out += _legend(bool(witness))
    deepest = max(shapes, key=lambda sh: _depth(sh, d.parent)).id
    out.append(f"  p0_n{deepest} -> key0 [style=invis];   // the key goes under the panels")
    out.append("  // fill: green success, red failure, orange running, blue halted; grey dashed:")
    out.append("  // not ticked;")
    out.append("  // white bold: still running its children; double border: the loop's first event;")
    out.append("  // numbers: positions of the leaf's events in the run (from 1)")
    out.append("  // thick red border: a position that witnesses why the spec fails")
    out.append("}")
    return "\n".join(out) + "\n"


def _ticked(d: _Drawing, p: int) -> tuple[dict[int, str], dict[int, list[int]]]:
    """Panel ``p``'s statuses (node -> the status it returned) and each leaf's positions."""
    first, steps = d.panels[p]
    status: dict[int, str] = {}
    order: dict[int, list[int]] = {}
    for k, step in enumerate(steps):
        pc = d.sources[first + k]
        st = step_status(d.system, pc, step)
        at = leaf_of(d.system, pc)
        if at is None:                # an idle tick: no leaf to colour
            continue
        leaf = d.by_leaf[at]
        order.setdefault(leaf.id, []).append(first + k + 1)
        if st == HALTED:              # a halt colours the halted action only
            status[leaf.id] = st
            continue
        node: int | None = leaf.id
        while node is not None:       # a control node returns its last ticked leaf's status
            status[node] = st
            node = d.parent[node]
    return status, order


def _pending(d: _Drawing, p: int) -> set[int]:
    """In a panel whose tick goes on, the nodes whose subtree holds the next leaf."""
    first, steps = d.panels[p]
    pending: set[int] = set()
    last_leaf = leaf_of(d.system, d.sources[first + len(steps) - 1])
    nxt = leaf_of(d.system, steps[-1].pc)
    if not steps[-1].ends_tick and last_leaf is not None and nxt is not None:
        node = d.parent[d.by_leaf[last_leaf].id]
        while node is not None:
            if d.span[node][0] <= nxt <= d.span[node][1]:
                pending.add(node)
            node = d.parent[node]
    return pending


def _caption(d: _Drawing, p: int) -> str:
    """Panel ``p``'s label: its tick, its events, the conditions at its end, the loop."""
    steps = d.panels[p][1]
    tick_no = sum(1 for _, st in d.panels[:p] if st[-1].ends_tick) + 1
    events = " ".join(s.event for s in steps)
    conds = ", ".join(sorted(steps[-1].conditions)) or "-"
    caption = f"tick {tick_no}: {events}\n[{conds}]"
    if not steps[-1].ends_tick:
        caption = f"tick {tick_no}: {events} (continues at position {d.loop_at + 1})\n[{conds}]"
    if p == d.loop_panel:
        caption = f"\u27f2 the loop starts at position {d.loop_at + 1}\n" + caption
    return caption


def _panel(d: _Drawing, p: int) -> list[str]:
    """The DOT lines of panel ``p``: the tree once, coloured by what its tick did."""
    status, order = _ticked(d, p)
    pending = _pending(d, p)
    in_loop = p >= d.loop_panel
    out = [f"  subgraph cluster_{p} {{",
           f"    graph [label={_q(_caption(d, p))}, labeljust=l, fontsize=11, style=rounded, "
           f"color={_q('#3465a4' if in_loop else '#888888')}];"]
    for s in d.shapes:
        if s.id in pending:
            attrs = _attrs(s)
            attrs["style"] = "bold"
        else:
            attrs = _attrs(s, STATUS_COLOURS.get(status.get(s.id, "")),
                           dim=s.id not in status)
        if s.id in order:   # the paper's Fig. 1 numbers the ticked nodes in order
            attrs["label"] = f"{','.join(map(str, order[s.id]))}: {attrs['label']}"
            if d.witness & set(order[s.id]):    # a witness of why the spec fails
                attrs["color"] = "#cc0000"
                attrs["penwidth"] = "3"
            if p == d.loop_panel and d.loop_at + 1 in order[s.id]:
                attrs["peripheries"] = "2"
        out.append("    " + _node(f"p{p}_n{s.id}", attrs))
    for s in d.shapes:
        if s.parent is not None:
            style = "" if s.id in status else " [color=\"#bbbbbb\"]"
            out.append(f"    p{p}_n{s.parent} -> p{p}_n{s.id}{style};")
    out.append("  }")
    return out


def _loop_edge(d: _Drawing) -> list[str]:
    """The panels side by side, and the dashed edge back to the loop's first panel."""
    out = []
    n = len(d.panels)
    if n > 1:
        out.append("  { rank=same; " + " ".join(f"p{p}_n0;" for p in range(n)) + " }")
    last = n - 1
    clip = f", ltail=cluster_{last}, lhead=cluster_{d.loop_panel}" if last != d.loop_panel \
        else ""
    out.append(f"  p{last}_n0 -> p{d.loop_panel}_n0 [arrowhead=normal, style=dashed, "
               f"color=\"#3465a4\", constraint=false, "
               f"label=\"repeats from position {d.loop_at + 1}\", fontcolor=\"#3465a4\"{clip}];")
    return out


def _depth(shape: Shape, parent: dict[int, int | None]) -> int:
    d, node = 0, shape.parent
    while node is not None:
        d, node = d + 1, parent[node]
    return d


def _legend(witness: bool) -> list[str]:
    """A visible key to the colours, as one row of small boxes under the panels."""
    items = [("success", STATUS_COLOURS[SUCCESS], ""), ("failure", STATUS_COLOURS[FAILURE], ""),
             ("running", STATUS_COLOURS[RUNNING], ""), ("halted", STATUS_COLOURS[HALTED], ""),
             ("not ticked", "#eeeeee", "dashed"), ("N: position in the run", "white", ""),
             ("double border: the loop starts", "white", "double")]
    if witness:
        items.append(("red frame: why the spec fails", "white", "witness"))
    out = ["  subgraph cluster_legend {",
           "    graph [label=\"key\", labeljust=l, fontsize=10, style=rounded, "
           "color=\"#bbbbbb\"];"]
    for k, (label, fill, kind) in enumerate(items):
        attrs = {"shape": "box", "style": "filled" + (",dashed" if kind == "dashed" else ""),
                 "fillcolor": fill, "label": label, "fontsize": "9", "height": "0.25"}
        if kind == "double":
            attrs["peripheries"] = "2"
        if kind == "witness":
            attrs.update(color="#cc0000", penwidth="3")
        out.append("    " + _node(f"key{k}", attrs))
    out.append("    " + " -> ".join(f"key{k}" for k in range(len(items)))
               + " [style=invis];")
    out.append("    { rank=same; " + " ".join(f"key{k};" for k in range(len(items))) + " }")
    out.append("  }")
    return out


def export(system: System, formula: L.Formula) -> str:
    """The registry's entry point: the tree picture (the spec is not drawn)."""
    return tree_dot(system)
