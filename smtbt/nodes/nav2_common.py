"""What nav2's nodes share: their source folder and the halt()-while-RUNNING flags.

See :mod:`.nav2` for the conventions (BT.CPP 4's ``haltChild`` halts only a RUNNING node).
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

from .base import RUNNING, Action, Ctx, NodeType, Return, Var, Without

SRC = "nav2_behavior_tree/plugins/"


def nav2_type(name: str, category: str, file: str, **kw) -> NodeType:
    """A nav2 entry: its source under :data:`SRC`; not exported to py_trees unless it says
    how (py_trees has no class that behaves as most of them, and the shipped runtime covers
    BT.CPP's nodes only)."""
    source = SRC + file
    kw.setdefault("pytrees", Without(
        f"nav2's {name} cannot be exported to py_trees: py_trees has no node that behaves as "
        f"it does ({source}); use --format btcpp"))
    return NodeType(name, category, source, **kw)


# -- the halt()-while-RUNNING flags ----------------------------------------------------------

HALT_FLAGS = [Var("ran", 2, kept_on_halt=True), Var("alive", 2)]


def halted_while_running(c: Ctx) -> bool:
    """Was the node halted (its ``halt()`` called) since it last returned RUNNING?"""
    return c.test("ran", "==", 1) and c.test("alive", "==", 0)


def returns(c: Ctx, status: str) -> Action:
    """Return ``status``, setting the flags :func:`halted_while_running` reads."""
    running = 1 if status == RUNNING else 0
    c.set("ran", running)
    c.set("alive", running)
    return Return(status)


# -- nodes nav2 added after Humble ---------------------------------------------------------

@lru_cache(maxsize=None)
def not_in_humble(entry: NodeType, commit: str, nav2: str) -> NodeType:
    """``entry`` under the nav2 ``nav2`` (``NodeFacts.nav2``: "humble", which a BT.CPP 3.x
    release runs), which has no such node (navigation2 ``commit`` added it on main): every
    use is refused, saying so."""
    message = (f"{entry.name} is a nav2 node from navigation2 {commit} on (main, not in "
               f"ROS 2 {nav2.capitalize()}'s nav2, which a BT.CPP 3.x release runs; check "
               f"with a 4.x --btcpp-version)")
    return replace(entry, check=lambda n, p, kids: message, refused=message, at_release=None)
