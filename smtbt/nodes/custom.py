"""A mission's own control and decorator nodes (``[nodes.NAME]``): ``like`` and ``opaque``.

Projects register inner nodes BT.CPP does not ship (``ForEach``, ``WaitForEvent`` ...). A
mission names each one in a ``[nodes.NAME]`` table (:mod:`smtbt.mission_loader`), as a
:class:`CustomNode`; this module turns it into a :class:`~.base.NodeType` of the library, so
that every facet (the compiler and both engines, the exporters, lint, repair, pictures) sees
it through :func:`smtbt.nodes.lookup`:

* ``like = "Repeat"``: the library node under another name, its ports mapped by name;
* ``opaque = true``: any behaviour BT.CPP's contract for the kind allows (``docs/semantics.md``,
  "Opaque custom nodes"): at each step of a tick it halts any of its children, in any order,
  then ticks any child or returns any status, up to ``ticks`` child ticks per tick. The
  environment chooses (``Ctx.choose``), so every concrete node of the kind is one of its runs.

:func:`use_mission_nodes` puts a mission's nodes in the library (replacing the previous
mission's): the command line calls it when it reads the mission, and the compiler and the
XML reader call it again for the mission they are given.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

from .base import (FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, NodeType, Return, Tick,
                   Var, Without)

KINDS = ("control", "decorator")
# the child ticks an opaque node may do in one tick, by default: one more than its children
# (a Repeat or RetryUntilSuccessful ticks its child twice in a tick, once more after a
# RUNNING child completes; IfThenElse and WhileDoElse two children; Sequence, Fallback,
# their reactive forms and Parallel each child at most once)
DEFAULT_EXTRA_TICKS = 1
OPAQUE_SOURCE = "include/behaviortree_cpp/control_node.h, decorator_node.h (the contract)"


@dataclass(frozen=True)
class CustomNode:
    """One ``[nodes.NAME]`` table: a control or decorator behaving as the library node
    ``like``, or (``like`` None) opaque, ticking its children at most ``ticks`` times per tick
    (None: one more than its children, :data:`DEFAULT_EXTRA_TICKS`)."""

    name: str
    kind: str                      # "control" | "decorator"
    like: str | None = None
    ticks: int | None = None
    line: int | None = None        # where the mission declares it (for messages)

    @property
    def opaque(self) -> bool:
        return self.like is None


@dataclass(frozen=True)
class Placeholder:
    """How the BT.CPP export writes an opaque node: as the library node ``kind`` with
    ``attrs`` (which BT.CPP loads without the project's plugin), named after the node, its
    own attributes dropped (the library node has no such ports), preceded by ``comment``."""

    kind: str
    attrs: tuple[tuple[str, str], ...]
    comment: str


def _no_generate(c: CustomNode) -> Without:
    return Without(f"{c.name} is a node of one mission ([nodes.{c.name}]): the lockstep "
                   f"generator draws the library's nodes")


def node_type(c: CustomNode) -> NodeType:
    """The library entry of a mission's custom node (one object per declaration and release,
    so that registering it again is a no-op). ``like`` must name a library node of ``kind``
    (the loader checks it and reports where); such a node is exported under its own name,
    which the project registers, and follows the library entry of the release in use."""
    from . import LIBRARY
    return _node_type(c, LIBRARY[c.like] if c.like is not None else None)


@functools.lru_cache(maxsize=None)
def _node_type(c: CustomNode, base: NodeType | None) -> NodeType:
    if base is not None:
        return replace(base, name=c.name, source=f"[nodes.{c.name}] like {c.like}: {base.source}",
                       description=f"a custom {c.kind} of the mission, behaving as {c.like}: "
                                   f"{base.description}",
                       synthesis=False, repair=None, generate=_no_generate(c))
    return _opaque(c)


def max_ticks(c: CustomNode, n: int) -> int:
    """The child ticks an opaque node with ``n`` children may do in one tick."""
    return c.ticks if c.ticks is not None else n + DEFAULT_EXTRA_TICKS


def _opaque(c: CustomNode) -> NodeType:
    def variables(n: int, p: dict, kids: list[bool]) -> list[Var]:
        # the child ticks done in this tick; what each child last returned (0: IDLE or reset,
        # 1: RUNNING, 2: SUCCESS/FAILURE, kept until a reset), kept by halt() since a halt
        # that does not reach the node (it returned with a child RUNNING) leaves them true,
        # and a stale 1 or 2 only allows a halt that changes nothing; the node's status
        # RUNNING (it may return with a child still RUNNING: a halt from above then reaches
        # the child only while the node runs)
        return ([Var("ticks", max_ticks(c, n) + 1)]
                + [Var(f"child{j}", 3, kept_on_halt=True) for j in range(n)]
                + [Var("running", 2, status=True)])

    def step(ctx: Ctx) -> Action:
        """One step of a tick: halts (haltChild) of any RUNNING children, in any order, then
        a child's tick (while the bound allows) or a return of any status. A completed child
        keeps its status until reset; resetting it is silent (no event, no state but the
        status), so the reset is chosen just before the child is ticked again."""
        left = list(range(ctx.children))
        while left:
            for j in left:
                if ctx.test(f"child{j}", "==", 1) and ctx.choose(f"{c.name} halts child {j}"):
                    ctx.halt_child(j)
                    ctx.set(f"child{j}", 0)
                    left.remove(j)
                    break
            else:
                break
        if ctx.test("ticks", "<", max_ticks(c, ctx.children)):
            for i in range(ctx.children):
                if ctx.choose(f"{c.name} ticks child {i}"):
                    if ctx.test(f"child{i}", "==", 2) and ctx.choose(f"{c.name} resets {i}"):
                        ctx.reset_child_status(i)
                    ctx.add("ticks", 1)
                    return Tick(i)
        for status in (SUCCESS, FAILURE, RUNNING):
            if ctx.choose(f"{c.name} returns {status}"):
                return Return(status)
        return Return(SKIPPED)

    def enter(ctx: Ctx) -> Action:
        ctx.set("ticks", 0)
        return step(ctx)

    def resume(ctx: Ctx, i: int, status: str) -> Action:
        # SKIPPED keeps the child IDLE (TreeNode::executeTick)
        ctx.set(f"child{i}", {RUNNING: 1, SUCCESS: 2, FAILURE: 2}.get(status, 0))
        return step(ctx)

    decorator = c.kind == "decorator"
    lo, hi = (1, 1) if decorator else (1, None)
    library = "Repeat" if decorator else "Sequence"
    attrs = (("num_cycles", "1"),) if decorator else ()
    return NodeType(
        c.name, c.kind, OPAQUE_SOURCE, min_children=lo, max_children=hi, variables=variables,
        enter=enter, resume=resume, keeps_child_status=lambda n, i: True, detaches=True,
        can_skip=lambda p, kids: True, open_ports=True,
        description=f"an opaque custom {c.kind} of the mission: any behaviour BT.CPP's "
                    f"{'DecoratorNode' if decorator else 'ControlNode'} allows, up to "
                    f"{c.ticks if c.ticks is not None else 'one more than its children'}"
                    f" child ticks per tick",
        pytrees=Without(f"{c.name} is opaque ([nodes.{c.name}] opaque = true): it has no "
                        f"behaviour to write; give it like = \"...\", or use --format btcpp"),
        synthesis=False, repair=None, generate=_no_generate(c),
        placeholder=Placeholder(library, attrs,
                                f"{c.name}: an opaque custom {c.kind} of the mission "
                                f"(checked as any behaviour BT.CPP allows a {c.kind}); "
                                f"{library} is a placeholder BT.CPP loads: register the "
                                f"project's {c.name} and write <{c.name}> here"))


_ACTIVE: dict[str, NodeType] = {}       # the current mission's custom nodes, by name


def use_mission_nodes(nodes: tuple[CustomNode, ...], facts: object | None = None) -> None:
    """Make ``nodes`` the library's custom nodes, in place of the previous mission's, and the
    library's entries those of the BT.CPP release ``facts`` describes (``Semantics.node_facts``;
    None: 4.8.2's, :func:`smtbt.nodes.use_release`)."""
    from . import LIBRARY, use_release
    use_release(facts)
    types = [node_type(c) for c in nodes]
    if [t.name for t in types] == list(_ACTIVE) and all(LIBRARY.get(t.name) is t for t in types):
        return
    for name, t in _ACTIVE.items():      # not a library entry the release put back in its place
        if LIBRARY.get(name) is t:
            del LIBRARY[name]
    _ACTIVE.clear()
    for t in types:
        if t.name in LIBRARY:
            raise ValueError(f"the node library already has {t.name!r}")
        LIBRARY[t.name] = t
        _ACTIVE[t.name] = t


def is_custom(name: str) -> bool:
    """Whether ``name`` is one of the current mission's custom nodes (and the library's entry
    of that name is it)."""
    from . import LIBRARY
    return name in _ACTIVE and LIBRARY.get(name) is _ACTIVE[name]


def is_opaque(ntype: NodeType | None) -> bool:
    """Whether a library entry is an opaque custom node (repair never edits inside one)."""
    return ntype is not None and ntype.source == OPAQUE_SOURCE


NODE_KEYS = ("kind", "like", "opaque", "ticks")


def read_custom_nodes(table: object, leaves: tuple[str, ...], fail) -> tuple[CustomNode, ...]:
    """The ``[nodes.NAME]`` tables of a mission, checked; ``fail(message, key, section)``
    returns the located error to raise (the loader's), ``leaves`` the mission's actions and
    conditions (a custom node needs a name of its own)."""
    from . import LIBRARY, PAPER_KINDS
    if not isinstance(table, dict):
        raise fail("'nodes' must be a table of [nodes.NAME] sections", "nodes", None)
    out = []
    for name, v in table.items():
        section = f"nodes.{name}"
        if not isinstance(v, dict):
            raise fail(f"nodes.{name} must be a table ([nodes.{name}] with kind = ...)",
                       name, "nodes")
        if (name in LIBRARY and not is_custom(name)) or name in PAPER_KINDS:
            raise fail(f"[nodes.{name}]: {name!r} is a node of the library already (a "
                       f"custom node needs a name of its own)", name, "nodes")
        if name in leaves:
            raise fail(f"[nodes.{name}]: {name!r} is an action or condition of the mission",
                       name, "nodes")
        for k in v:
            if k not in NODE_KEYS:
                raise fail(f"[nodes.{name}]: unknown key {k!r} (known: "
                           f"{', '.join(NODE_KEYS)})", k, section)
        kind = v.get("kind")
        if kind not in KINDS:
            raise fail(f"[nodes.{name}]: kind must be \"decorator\" or \"control\", not "
                       f"{kind!r}", "kind" if "kind" in v else name,
                       section if "kind" in v else "nodes")
        like, opaque = v.get("like"), v.get("opaque")
        if opaque is not None and not isinstance(opaque, bool):
            raise fail(f"[nodes.{name}]: opaque must be true or false", "opaque", section)
        if (like is None) == (not opaque):
            raise fail(f"[nodes.{name}]: give either like = \"LibraryNode\" or opaque = true",
                       "like" if like is not None else name,
                       section if like is not None else "nodes")
        if like is not None:
            target = LIBRARY.get(like) if isinstance(like, str) else None
            if target is None or target.category == "leaf" or is_custom(like):
                inner = sorted(n for n, t in LIBRARY.items()
                               if t.category == kind and not is_custom(n))
                raise fail(f"[nodes.{name}]: like = {like!r} is not a library {kind} "
                           f"(the library's: {', '.join(inner)})", "like", section)
            if target.category != kind:
                raise fail(f"[nodes.{name}]: like = {like!r} is a {target.category}, not a "
                           f"{kind}", "like", section)
        ticks = v.get("ticks")
        if ticks is not None:
            if not like is None:
                raise fail(f"[nodes.{name}]: ticks bounds an opaque node's child ticks; a "
                           f"like node ticks as {like} does", "ticks", section)
            if not isinstance(ticks, int) or isinstance(ticks, bool) or not 1 <= ticks <= 16:
                raise fail(f"[nodes.{name}]: ticks must be an integer from 1 to 16",
                           "ticks", section)
        out.append(CustomNode(name, kind, like, ticks))
    return tuple(out)
