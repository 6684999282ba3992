"""Seeded random trees over the BT.CPP node library, and the mission their leaves follow.

Shared by the lockstep test (BT.CPP runs must be runs of the system) and the differential
tests under the ``btcpp`` semantics (Spin, Spot, both engines).
"""

from __future__ import annotations

import random

from smtbt import logic as L
from smtbt.mission_loader import parse_mission
from smtbt.nodes import LIBRARY, Generate, NodeType
from smtbt.tree import Leaf, Node, Tree, leaf_names

MISSION_TEXT = '''
name = "lockstep"
semantics = "btcpp"
conditions = ["C1", "C2"]
volatile = ["C1"]
spec = "G F A_s"
[init]
C2 = true
[actions.A]
running_bound = 1
may_fail = true
[actions.B]
running_bound = 2
requires = ["C2"]
results = ["!C2"]
[actions.D]
running_bound = 0
results = ["C2"]
[actions.E]
running_bound = 2
may_fail = true
results = ["C2"]
'''
MISSION = parse_mission(MISSION_TEXT, "lockstep.toml")

MISSION_LEAVES = ["A", "B", "D", "E", "C1", "C2"]


def drawn(pool: str, category: str, branch: bool = False) -> list[str]:
    """The library's nodes of ``category`` the ``pool`` generator draws (their ``generate``
    facet), in library order; read at every call, so a node registered later is drawn, and
    one the release in use does not register (``refused``: SequenceWithMemory under 3.8) is
    not."""
    return [n for n, t in LIBRARY.items() if t.category == category
            and isinstance(t.generate, Generate) and pool in t.generate.pools
            and t.generate.branch == branch and not t.refused]


def _attrs(kind: str, rng: random.Random, n: int) -> tuple:
    t: NodeType = LIBRARY[kind]
    assert isinstance(t.generate, Generate), kind
    return t.generate.attrs(rng, n)


def default_leaves() -> list[str]:
    """The leaves :func:`random_tree` draws by default: the mission's, then the library's."""
    return MISSION_LEAVES + drawn("btcpp", "leaf")


def random_tree(rng: random.Random, depth: int, leaves: list[str] | None = None,
                nav2: bool = False) -> Tree:
    """A tree of at most ``depth`` levels; ``leaves``: the leaf names to draw from.

    ``nav2=True``: nav2's nodes mixed with the BT.CPP nodes ``tests/nav2_reference.py`` also
    implements (:func:`random_nav2_tree`); the default output is unchanged."""
    if nav2:
        return random_nav2_tree(rng, depth, leaves)
    pool = leaves or default_leaves()
    if depth == 0 or rng.random() < 0.3:
        name = rng.choice(pool)
        return Leaf(name, _attrs(name, rng, 0)) if name in LIBRARY else Leaf(name)
    r = rng.random()
    if r < 0.55:
        kind = rng.choice(drawn("btcpp", "control"))
        kids = tuple(random_tree(rng, depth - 1, pool) for _ in range(rng.randint(1, 3)))
        return Node(kind, kids, _attrs(kind, rng, len(kids)))
    if r < 0.85:
        kind = rng.choice(drawn("btcpp", "decorator"))
        attrs = _attrs(kind, rng, 1)
        return Node(kind, (random_tree(rng, depth - 1, pool),), attrs)
    kind = rng.choice(drawn("btcpp", "control", branch=True))
    # the first child of IfThenElse/WhileDoElse must not return SKIPPED (BT.CPP throws)
    first = Leaf(rng.choice(["C1", "C2", "A", "E"]))
    kids = (first,) + tuple(random_tree(rng, depth - 1, pool) for _ in range(rng.randint(1, 2)))
    return Node(kind, kids)



PARALLEL_KINDS = ("Parallel", "ParallelAll")


def random_parallel_tree(rng: random.Random, depth: int,
                         leaves: list[str] | None = None) -> Tree:
    """A tree of at most ``depth`` levels whose inner nodes are mostly Parallel and
    ParallelAll (thresholds drawn by their ``generate`` facet), nested in one another: the
    trees whose control paths multiply (issue 21); the rest are the library's controls and
    decorators as :func:`random_tree` draws them; ``leaves`` as there."""
    if depth == 0 or rng.random() < 0.2:
        return random_tree(rng, 0, leaves)
    sub = lambda: random_parallel_tree(rng, depth - 1, leaves)  # noqa: E731
    if rng.random() < 0.75:
        kind = rng.choice(PARALLEL_KINDS)
        kids = tuple(sub() for _ in range(rng.randint(1, 3)))
        return Node(kind, kids, _attrs(kind, rng, len(kids)))
    if rng.random() < 0.5:
        kind = rng.choice(drawn("btcpp", "decorator"))
        return Node(kind, (sub(),), _attrs(kind, rng, 1))
    kind = rng.choice(drawn("btcpp", "control"))
    kids = tuple(sub() for _ in range(rng.randint(1, 3)))
    return Node(kind, kids, _attrs(kind, rng, len(kids)))


# the BT.CPP nodes the nav2 reference (tests/nav2_reference.py) implements: a fact of that
# reference, not of the nodes; nav2's own are the library's "nav2" pool
NAV2_BTCPP_MANY = ["Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback"]
NAV2_BTCPP_ONE = ["Inverter", "ForceSuccess", "ForceFailure", "RunOnce",
                  "KeepRunningUntilFailure"]
NAV2_LEAVES = ["A", "B", "D", "E", "C1", "C2", "AlwaysSuccess", "AlwaysFailure"]


def nav2_kinds() -> tuple[list[str], list[str]]:
    """The nav2 controls and decorators the library's ``nav2`` generator entries name."""
    return drawn("nav2", "control"), drawn("nav2", "decorator")


def random_nav2_tree(rng: random.Random, depth: int, leaves: list[str] | None = None,
                     kinds: tuple[list[str], list[str]] | None = None) -> Tree:
    """A tree of at most ``depth`` levels where about half the inner nodes are nav2's."""
    pool = leaves or NAV2_LEAVES
    many, one = kinds or nav2_kinds()
    if depth == 0 or rng.random() < 0.25:
        return Leaf(rng.choice(pool))
    sub = lambda: random_nav2_tree(rng, depth - 1, pool, (many, one))  # noqa: E731
    r = rng.random()
    if r < 0.55:
        kind = rng.choice(many if rng.random() < 0.6 else NAV2_BTCPP_MANY)
        t = LIBRARY[kind]
        if t.min_children == t.max_children:   # RecoveryNode: exactly two
            kids: tuple = tuple(sub() for _ in range(t.min_children))
        else:
            kids = tuple(sub() for _ in range(rng.randint(1, 3)))
        return Node(kind, kids, _attrs(kind, rng, len(kids)))
    kind = rng.choice(one if rng.random() < 0.6 else NAV2_BTCPP_ONE)
    attrs = _attrs(kind, rng, 1)
    return Node(kind, (sub(),), attrs)


def random_atom(rng: random.Random, tree: Tree) -> L.Formula:
    """An atom of the mission: an event of a leaf of the tree (halts too), a condition, idle."""
    names = sorted(n for n in leaf_names(tree) if n in MISSION.node_names) or ["A"]
    r = rng.random()
    if r < 0.08:
        return L.Atom("idle")
    if r < 0.25:
        return L.Atom(rng.choice(MISSION.conditions))
    name = rng.choice(names)
    suffixes = ["_s", "_f", "_r", "_h", "_s"] if MISSION.is_action(name) else ["_s", "_f"]
    return L.Atom(name + rng.choice(suffixes))


def random_spec(rng: random.Random, tree: Tree) -> L.Formula:
    a, b = random_atom(rng, tree), random_atom(rng, tree)
    f = rng.choice([L.Finally(a), L.Globally(a), L.Until(a, b), L.Release(a, b),
                    L.Globally(L.Finally(a)), L.Finally(L.Globally(a)),
                    L.Globally(L.Implies(a, L.Finally(b))), L.Implies(L.Finally(a), L.Finally(b))])
    r = rng.random()
    if r < 0.2:
        f = L.And(f, L.Globally(L.Finally(random_atom(rng, tree))))
    elif r < 0.3:
        f = L.Not(f)
    return f


def tick_events(ticks) -> tuple[list[str], list[bool]]:
    """A run's events per tick (lists of (instance, event)) as one sequence with tick ends,
    the way the system labels it: a tick with no event is ``idle``."""
    events, ends = [], []
    for tick in ticks:
        names = [e for _, e in tick] or ["idle"]
        events += names
        ends += [False] * (len(names) - 1) + [True]
    return events, ends
