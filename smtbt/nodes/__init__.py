"""The node library: every BehaviorTree.CPP node smtbt verifies, one entry each.

``LIBRARY`` maps a node's BT.CPP name to its :class:`~smtbt.nodes.base.NodeType`. The paper's
memoryless ``->`` and ``?`` are BT.CPP's ReactiveSequence and ReactiveFallback. Adding a node
is one entry in one of the family modules (``docs/architecture.md``, "Adding a node"): the
compiler, the engines and the exporters see it through the compiled system, and the py_trees
export, synthesis, repair and the lockstep generator through its facets. A node defined
elsewhere is added with :func:`register` (or :func:`registered`, for a block).
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import replace
from functools import lru_cache
from typing import Iterator

from ..tree import FALLBACK, SEQUENCE
from .base import Generate, NodeType, Port, PyTrees, Without
from .controls import CONTROLS, SEQUENCE_STAR
from .decorators import DECORATORS
from .leaves import LEAVES
from .nav2 import NAV2
from .loops import LOOPS
from .manual import MANUAL_SELECTOR
from .switch import SWITCHES
from .updated import UPDATED_DECORATORS, UPDATED_LEAVES
from .old_names import new_name_hint
from .v3 import V3_ONLY

__all__ = ["LIBRARY", "PAPER_KINDS", "lookup", "parse_port", "register", "registered", "NodeType",
           "PyTrees", "Generate", "Without", "use_release",
           "only_older_release_registers"]

LIBRARY: dict[str, NodeType] = {t.name: t for t in CONTROLS + (MANUAL_SELECTOR,) + SWITCHES
                                 + DECORATORS + UPDATED_DECORATORS + LOOPS + LEAVES
                                 + UPDATED_LEAVES + NAV2}
PAPER_KINDS = {SEQUENCE: "ReactiveSequence", FALLBACK: "ReactiveFallback"}
# the entries whose rules differ by BT.CPP release, as 4.8.2 has them
_VERSIONED: dict[str, NodeType] = {n: t for n, t in LIBRARY.items()
                                   if t.at_release is not None or t.since is not None}
# the entries only BT.CPP 3 registers: in the library while a 3.x release is used
_UNTIL: dict[str, NodeType] = {t.name: t for t in (SEQUENCE_STAR,) + V3_ONLY}


@lru_cache(maxsize=None)
def _unregistered(entry: NodeType, since: str, release: str, v3: bool) -> NodeType:
    """``entry`` under a release whose factory does not register it: every use is refused
    (``v3``: the release is a 3.x one, whose name for the node is said too)."""
    instead = new_name_hint(entry.name) if v3 else ""
    message = (f"{entry.name} is registered from BT.CPP {since} on"
               f"{'; ' + instead if instead else ''}; "
               f"{release} does not have it (check with --btcpp-version {since} or later)")
    return replace(entry, check=lambda n, p, kids: message, refused=message)


def use_release(facts: object | None) -> None:
    """Make the library's entries those of the release ``facts`` describes (a
    :class:`smtbt.semantics.NodeFacts`; None: ``btcpp_version``'s, 4.8.2), in place of the
    previous mission's: the compiler, the XML reader and the repair call it (through
    :func:`smtbt.nodes.custom.use_mission_nodes`) for the mission they are given. A node the
    release's factory does not register is refused (its ``since``); one only older releases
    register (its ``until``: BT.CPP 3's names) is in the library only while one is used."""
    release = None if facts is None else (facts.names_of or facts.release)
    for name, base in _VERSIONED.items():
        entry = base if facts is None or base.at_release is None else base.at_release(facts)
        if facts is not None and not facts.registers(base.since):
            entry = _unregistered(entry, base.since, release, facts.xml_format == 3)
        LIBRARY[name] = entry
    for name, base in _UNTIL.items():
        if facts is not None and facts.registers(base.since, base.until):
            LIBRARY[name] = base if base.at_release is None else base.at_release(facts)
        elif LIBRARY.get(name) in (base, None) or LIBRARY[name].until is not None:
            LIBRARY.pop(name, None)


def only_older_release_registers(name: str, facts: object | None) -> bool:
    """Whether ``name`` is a node that the release ``facts`` describes registers and 4.8.2's
    does not (BT.CPP 3's SequenceStar, BlackboardCheckInt, ...): a project's node of that name
    would be a second registration under that release."""
    base = _UNTIL.get(name)
    return base is not None and facts is not None and facts.registers(base.since, base.until)


def lookup(kind: str) -> NodeType | None:
    """The library entry of a node kind (``->`` and ``?`` included), or None."""
    return LIBRARY.get(PAPER_KINDS.get(kind, kind))


def register(ntype: NodeType) -> None:
    """Add ``ntype`` to the library (a node of smtbt itself is an entry of a family module;
    this is for a node defined elsewhere, or a test). Its name must be new."""
    if ntype.name in LIBRARY or ntype.name in PAPER_KINDS:
        raise ValueError(f"the node library already has {ntype.name!r}")
    LIBRARY[ntype.name] = ntype


@contextmanager
def registered(*types: NodeType) -> Iterator[None]:
    """The library with ``types`` added for the ``with`` block, as it was after."""
    for t in types:
        register(t)
    try:
        yield
    finally:
        for t in types:
            LIBRARY.pop(t.name, None)


def inner_names() -> list[str]:
    return sorted(n for n, t in LIBRARY.items() if t.category != "leaf")


def leaf_names() -> list[str]:
    return sorted(n for n, t in LIBRARY.items() if t.category == "leaf")


_TRUE, _FALSE = {"true", "1"}, {"false", "0"}


def parse_port(port: Port, text: str) -> object:
    """A port's value from its attribute text; ``ValueError`` names what is wrong."""
    t = text.strip()
    is_entry = t.startswith("{") and t.endswith("}") and len(t) > 2
    if port.type == "key":                 # the port names a blackboard entry the node keeps
        if not is_entry:
            raise ValueError(f"{port.name}={text!r}: must name a blackboard entry, "
                             f"like {port.name}=\"{{{port.name}}}\"")
        return t
    if port.type == "text":                # a literal or an entry, read as written
        return text
    if port.type == "count" and is_entry:  # an int literal, or an entry read at each tick
        return t
    if is_entry:
        raise ValueError(f"{port.name}={text!r}: a blackboard entry; smtbt needs the value "
                         f"written in the tree")
    if port.type in ("int", "count"):
        try:
            v = int(t)
        except ValueError:
            raise ValueError(f"{port.name}={text!r} is not an integer") from None
        if port.minimum is not None and v < port.minimum:
            raise ValueError(f"{port.name}={v} is below {port.minimum}")
        return v
    if port.type == "bool":
        low = t.lower()
        if low in _TRUE:
            return True
        if low in _FALSE:
            return False
        raise ValueError(f"{port.name}={text!r} is not true or false")
    return text
