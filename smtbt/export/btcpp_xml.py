"""Export a tree as BehaviorTree.CPP v4 XML (the format Groot2 edits), or v3 XML under a 3.8
release (``--btcpp-version 3.8.7``: no ``BTCPP_format``, 3.8's names and ports as the tree
has them, ``<SubTreePlus>`` kept; docs/semantics.md, "BT.CPP 3.8 (version-3 XML)").

The structure comes from the tree; which leaf is an action and which a condition, and the
action models written in the header comment, come from the compiled
:class:`~smtbt.system.System` (its locations and transitions), never from a second reading of
the mission. Output: ``<root BTCPP_format="4" main_tree_to_execute="MainTree">`` with one
``<BehaviorTree ID="MainTree">``, our memoryless Sequence/Fallback as
``ReactiveSequence``/``ReactiveFallback``, leaves in the compact form ``<GotoA/>``, and a
``<TreeNodesModel>`` declaring every leaf as ``<Action ID=.../>`` or ``<Condition ID=.../>``.

How the verified semantics maps onto BT.CPP (also in ``docs/ecosystem.md``): a reactive node
re-ticks its children from the first one at every tick, like ours, and halts a running child
when an earlier child's outcome changes. Two things are not the same for real asynchronous
actions: BT.CPP allows at most one asynchronous child per reactive node (4.x throws when
``ReactiveSequence::EnableException(true)`` is set and a second child returns RUNNING), and an
action halted there restarts from ``onStart()``, while our model keeps its running count
``n_a`` until it next succeeds or fails. :func:`async_warnings` names the nodes where a tree's
running actions make the mapping inexact.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

from .. import logic as L
from ..errors import SmtbtError
from ..mission import NAME_RE
from ..nodes import lookup
from ..system import ACTION, CONDITION, RUNNING, System, Transition
from . import leaf_locations
from ..tree import FALLBACK, SEQUENCE, Leaf, Node, Tree, leaves, to_text

__all__ = ["CONTROL", "to_xml", "export", "async_warnings", "leaf_kinds"]

CONTROL = {SEQUENCE: "ReactiveSequence", FALLBACK: "ReactiveFallback"}
SUBTREES = ("SubTree", "SubTreePlus")   # written as the element that calls a <BehaviorTree>
MAIN = "MainTree"


def leaf_kinds(system: System) -> dict[str, str]:
    """Each leaf name of the tree -> ACTION or CONDITION, as the system compiled it."""
    kinds: dict[str, str] = {}
    for loc in leaf_locations(system):
        kinds[loc.name] = loc.kind
    return kinds


def _can_run(system: System) -> frozenset[str]:
    """Actions that have a running transition (running_bound > 0): the asynchronous ones."""
    return frozenset(system.locations[t.source].name for t in system.transitions
                     if t.status == RUNNING and system.locations[t.source].kind == ACTION)


def async_warnings(system: System) -> list[str]:
    """Where the tree's running actions make the BT.CPP mapping inexact, one line each.

    A reactive node with two or more children that contain an action able to return RUNNING
    breaks BT.CPP's one-asynchronous-child rule, and one of those actions can be halted (and
    restarted, in BT.CPP) when another child's outcome changes. Under the ``btcpp`` semantics
    there is nothing to map: the verified semantics is BT.CPP's own, halts included.
    """
    if system.rules.is_btcpp:
        return []
    running = _can_run(system)
    out: list[str] = []
    stack: list[tuple[Tree, str]] = [(system.tree, "root")]
    while stack:
        t, where = stack.pop()
        if not isinstance(t, Node):
            continue
        asyncs = []
        for i, child in enumerate(t.children):
            names = sorted({lf.name for lf in leaves(child)
                            if isinstance(lf, Leaf) and lf.name in running})
            if names:
                asyncs.append(f"child {i + 1} ({', '.join(names)})")
        if len(asyncs) > 1:
            out.append(f"{CONTROL[t.kind]} at {where} {to_text(t)}: {len(asyncs)} children "
                       f"can return RUNNING: {'; '.join(asyncs)}")
        for i in reversed(range(len(t.children))):
            stack.append((t.children[i], f"{where}.{i + 1}"))
    return out


def _lits(lits: tuple[tuple[str, bool], ...]) -> str:
    return " ".join(c if v else "!" + c for c, v in lits) or "nothing"


def _model_lines(system: System) -> list[str]:
    """The action models as the system compiled them (first occurrence of each action)."""
    seen: set[str] = set()
    out = []
    for loc in system.locations:
        if loc.kind != ACTION or loc.name in seen:
            continue
        seen.add(loc.name)
        by: dict[str, Transition] = {t.status: t for t in system.outgoing(loc.index)}
        ok = by["success"]
        parts = [f"requires {_lits(ok.guard.literals)}",
                 f"success sets {_lits(ok.sets)}"]
        parts.append(f"running sets {_lits(by['running'].sets)}" if "running" in by
                     else "never running")
        parts.append(f"failure sets {_lits(by['failure'].sets)}" if "failure" in by
                     else "never fails")
        out.append(f"  {loc.name}: " + "; ".join(parts))
    return out


def _comment(text: str) -> str:
    """An XML comment body: no ``--`` inside, none at the end."""
    while "--" in text:
        text = text.replace("--", "- -")
    return text.rstrip("-")


NOT_A_VERDICT = ("This export is not a verdict: `smtbt check` says whether the tree satisfies "
                 "the spec.")


def _btcpp_header(system: System) -> list[str]:
    return [f"smtbt models BehaviorTree.CPP {system.mission.rules.runs_release}'s own "
            f"semantics here (semantics {system.semantics}):",
            "  memory Sequence/Fallback, reactive nodes that halt, an action instance that",
            "  loses its progress when halted. The actions must follow the mission's models.",
            NOT_A_VERDICT]


def to_xml(system: System, formula: L.Formula | None = None) -> str:
    """BT.CPP v4 XML of ``system.tree``; pure and deterministic."""
    kinds = leaf_kinds(system)
    m = system.mission
    for leaf in leaves(system.tree):     # a leaf the compiled system never reaches has no
        if isinstance(leaf, Leaf) and leaf.name not in kinds:   # location; still declared
            if m.is_action(leaf.name) or m.is_condition(leaf.name):
                kinds[leaf.name] = ACTION if m.is_action(leaf.name) else CONDITION
    rules = system.mission.rules
    header = [f"Exported by smtbt for mission {system.mission.name!r}"
              + (f"; semantics BehaviorTree.CPP {rules.runs_release}." if rules.is_btcpp else
                 f"; semantics {rules.name}."),
              f"Tree: {to_text(system.tree)}"]
    if formula is not None:
        header.append(f"Spec: {L.to_text(formula)}")
    if rules.is_btcpp:
        return _document(system, header + _btcpp_header(system), kinds)
    header += [
        NOT_A_VERDICT,
        "How smtbt's paper semantics maps onto BehaviorTree.CPP:",
        "  smtbt's Sequence (->) and Fallback (?) have no memory: every tick starts at the",
        "  root and re-ticks the children from the left. ReactiveSequence and ReactiveFallback",
        "  do the same, and halt a running child when an earlier child changes the outcome.",
        "  Conditions are ConditionNodes (SUCCESS or FAILURE); actions are asynchronous",
        "  (StatefulActionNode: RUNNING, SUCCESS or FAILURE) and must follow these models,",
        f"  running at most {system.mission.running_bound} ticks in a row before they succeed "
        f"or fail:",
        *_model_lines(system),
        "  BT.CPP allows at most one asynchronous child per reactive node, and an action that",
        "  a reactive node halts restarts, while smtbt's model keeps its running count.",
    ]
    warnings = async_warnings(system)
    if warnings:
        header.append("WARNING: the mapping is inexact at these reactive nodes (children are")
        header.append("numbered from 1; paths from the root):")
        header += [f"  {w}" for w in warnings]
    else:
        header.append("No reactive node here has two children that can return RUNNING.")
    return _document(system, header, kinds)


def _document(system: System, header: list[str], kinds: dict[str, str]) -> str:
    facts = system.mission.rules.node_facts
    # BT.CPP 3 reads no BTCPP_format (3.8.7 src/xml_parsing.cpp never looks for it)
    fmt = "" if facts is not None and facts.xml_format == 3 else ' BTCPP_format="4"'
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           "<!--", *(_comment("  " + h) for h in header), "-->",
           f'<root{fmt} main_tree_to_execute="{MAIN}">',
           f'  <BehaviorTree ID="{MAIN}">']
    subtrees: dict[str, Tree] = {}
    _tree(system.tree, 2, out, subtrees, kinds)
    out.append("  </BehaviorTree>")
    done: set[str] = set()
    while len(done) < len(subtrees):        # SubTree nodes refer to trees of their own
        sid = next(k for k in subtrees if k not in done)
        done.add(sid)
        out.append(f"  <BehaviorTree ID={quoteattr(sid)}>")
        _tree(subtrees[sid], 2, out, subtrees, kinds)
        out.append("  </BehaviorTree>")
    out.append("  <TreeNodesModel>")
    order = [a.name for a in system.mission.actions] + list(system.mission.conditions)
    for name in sorted(kinds, key=order.index):
        tag = "Action" if kinds[name] == ACTION else "Condition"
        out.append(f"    <{tag} ID={quoteattr(name)}/>")
    out += ["  </TreeNodesModel>", "</root>"]
    return "\n".join(out) + "\n"


def _tree(tree: Tree, indent: int, out: list[str], subtrees: dict[str, Tree],
          kinds: dict[str, str]) -> None:
    """Append the elements of ``tree``; iterative so that deep trees cannot overflow.

    A leaf whose name is not an identifier (``bt_demo::Pick``, ``arm/close``) is written in the
    explicit form, ``<Action ID="arm/close"/>``, which holds any name BT.CPP registers.

    A ``SubTree`` node is written as the reference BT.CPP reads, ``<SubTree ID=.../>`` with
    its remappings; its tree goes to ``subtrees``, to be written as a ``<BehaviorTree>``.
    """
    stack: list[tuple[Tree, int, bool]] = [(tree, indent, False)]
    while stack:
        t, ind, closing = stack.pop()
        pad = "  " * ind
        if isinstance(t, Node) and t.kind in SUBTREES and t.attr("ID") is not None:
            sid = t.attr("ID")
            if subtrees.setdefault(sid, t.children[0]) != t.children[0]:
                raise SmtbtError(f"two different trees named {sid!r} under SubTree nodes")
            out.append(f"{pad}<{t.kind}{_attrs(t.attrs)}/>")
            continue
        if isinstance(t, Node):
            tag, attrs, note = _element(t)
            if closing:
                out.append(f"{pad}</{tag}>")
                continue
            if note:
                out.append(f"{pad}<!-- {_comment(note)} -->")
            out.append(f"{pad}<{tag}{_attrs(attrs)}>")
            stack.append((t, ind, True))
            for child in reversed(t.children):
                stack.append((child, ind + 1, False))
        elif NAME_RE.match(t.name) or t.name not in kinds:  # type: ignore[union-attr]
            out.append(f"{pad}<{t.name}{_attrs(t.attrs)}/>")  # type: ignore[union-attr]
        else:
            name = t.name  # type: ignore[union-attr]
            tag = "Action" if kinds[name] == ACTION else "Condition"
            out.append(f"{pad}<{tag} ID={quoteattr(name)}{_attrs(t.attrs)}/>")


def _element(t: Node) -> tuple[str, tuple[tuple[str, str], ...], str]:
    """The tag, attributes and comment (or "") of an inner node. An opaque custom node (a
    mission's ``[nodes.NAME] opaque = true``) has no behaviour to write: it becomes its
    placeholder, a library node of its kind BT.CPP loads without the project's plugin, named
    after it and preceded by a comment saying so (``smtbt.nodes.custom.Placeholder``)."""
    ntype = lookup(t.kind)
    spot = ntype.placeholder if ntype is not None else None
    if spot is None:
        return CONTROL.get(t.kind, t.kind), t.attrs, ""
    dropped = [k for k, _ in t.attrs if k != "name"]
    note = spot.comment + (f" (its attributes {', '.join(dropped)} dropped)" if dropped else "")
    return spot.kind, (("name", dict(t.attrs).get("name", t.kind)),) + spot.attrs, note


def _attrs(attrs: tuple[tuple[str, str], ...]) -> str:
    return "".join(f" {k}={quoteattr(v)}" for k, v in attrs)


def export(system: System, formula: L.Formula) -> str:
    """The registry's entry point: the XML, with the spec recorded in the header comment."""
    return to_xml(system, formula)

