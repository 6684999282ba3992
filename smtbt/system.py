"""THE semantics: a (mission, tree) pair compiled once into a transition system.

Every engine, exporter and the simulator read this one object; none re-derives BT semantics.
See ``docs/semantics.md`` for the contract this module implements. In short:

* the state is (program counter, conditions, the counters of the actions in the tree, the last
  event); the program counter names the leaf occurrence (left to right) ticked next;
* each leaf occurrence has guarded events: a condition ``c`` emits ``c_s``/``c_f``; an action
  ``a`` emits ``a_f`` (requirement false), ``a_r`` (requirement true and ``n_a < N``) or ``a_s``
  (requirement true); a hole emits ``unknown`` and returns running;
* the target of an event is the leaf the memoryless Sequence/Fallback semantics ticks next, or
  the first leaf when the root returns (``ends_tick``); volatile conditions may change value
  just before every tick except the first (they start as ``[init]`` says).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

from .errors import CompileError, did_you_mean
from .mission import EVENT_SUFFIXES, UNKNOWN, Lit, Mission
from .tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Tree

SUCCESS, FAILURE, RUNNING = "success", "failure", "running"
_SUFFIX = {SUCCESS: "_s", FAILURE: "_f", RUNNING: "_r"}
ACTION, CONDITION, HOLE = "action", "condition", "hole"


@dataclass(frozen=True, slots=True)
class Guard:
    """When an event may fire.

    ``literals`` is a conjunction over conditions; ``holds=False`` negates it (an action's
    failure: some required literal is false). ``below_bound`` adds ``counter < N`` (running).
    """

    literals: tuple[Lit, ...] = ()
    holds: bool = True
    below_bound: bool = False


@dataclass(frozen=True, slots=True)
class Location:
    """A leaf occurrence: what the program counter points at."""

    index: int
    name: str              # node name, or the hole's symbol
    kind: str              # ACTION | CONDITION | HOLE


@dataclass(frozen=True, slots=True)
class Transition:
    source: int                    # program counter of the leaf being ticked
    event: str                     # "GotoA_r", "AtA_s", "unknown"
    status: str                    # SUCCESS | FAILURE | RUNNING, what the leaf returns
    guard: Guard
    sets: tuple[Lit, ...]          # conditions assigned by the event
    counter: str | None            # the action whose counter the event changes
    counter_op: str | None         # "inc" | "reset"
    target: int                    # program counter ticked next
    ends_tick: bool                # the root returned with this event


@dataclass(frozen=True)
class System:
    """Guarded events over conditions, action counters and a program counter."""

    mission: Mission
    tree: Tree
    conditions: tuple[str, ...]
    init: tuple[bool | None, ...]          # per condition; None: either value
    volatile: tuple[str, ...]
    counters: tuple[str, ...]              # actions that occur in the tree
    bound: int                             # N: an action runs at most N ticks in a row
    locations: tuple[Location, ...]
    transitions: tuple[Transition, ...]

    @property
    def events(self) -> tuple[str, ...]:
        """The events a spec may name (the whole mission's alphabet)."""
        return self.mission.events

    @property
    def emitted(self) -> frozenset[str]:
        """The events some transition can emit."""
        return frozenset(t.event for t in self.transitions)

    def outgoing(self, pc: int) -> tuple[Transition, ...]:
        return self._outgoing[pc]

    def __post_init__(self) -> None:
        by: list[list[Transition]] = [[] for _ in self.locations]
        for t in self.transitions:
            by[t.source].append(t)
        object.__setattr__(self, "_outgoing", tuple(tuple(x) for x in by))

    def initial_conditions(self) -> Iterator[frozenset[str]]:
        """Every initial valuation, as the set of conditions that are true."""
        free = [c for c, v in zip(self.conditions, self.init) if v is None]
        fixed = frozenset(c for c, v in zip(self.conditions, self.init) if v)
        for bits in range(1 << len(free)):
            yield fixed | {c for i, c in enumerate(free) if bits >> i & 1}


def compile_system(mission: Mission, tree: Tree, source: str | None = None) -> System:
    """Compile a tree for a mission; unknown leaf names are a :class:`CompileError`."""
    locations: list[Location] = []
    paths: list[tuple[tuple[Node, int], ...]] = []
    first: dict[tuple[int, ...], int] = {}   # child-index path of a subtree -> its leftmost pc
    stack: list[tuple[Tree, tuple[tuple[Node, int], ...]]] = [(tree, ())]
    while stack:
        t, path = stack.pop()
        first.setdefault(tuple(i for _, i in path), len(locations))
        if isinstance(t, Node):
            for i in reversed(range(len(t.children))):
                stack.append((t.children[i], path + ((t, i),)))
            continue
        if isinstance(t, Hole):
            locations.append(Location(len(locations), t.symbol, HOLE))
        elif isinstance(t, Leaf):
            if mission.is_action(t.name):
                kind = ACTION
            elif mission.is_condition(t.name):
                kind = CONDITION
            else:
                # an event name where a node belongs (Pickup_s) suggests the node
                stem = t.name[:-2] if t.name[-2:] in EVENT_SUFFIXES else t.name
                raise CompileError(
                    f"{t.name!r} is neither an action nor a condition of mission "
                    f"{mission.name!r}{did_you_mean(stem, mission.node_names)}", source=source,
                    line=t.pos.line if t.pos else None, column=t.pos.column if t.pos else None)
            locations.append(Location(len(locations), t.name, kind))
        else:
            raise TypeError(f"not a tree: {t!r}")
        paths.append(path)

    def after(pc: int, status: str) -> tuple[int, bool]:
        """Where the tick goes when leaf ``pc`` returns ``status``: (next pc, root returned)."""
        path = paths[pc]
        for depth in reversed(range(len(path))):
            node, i = path[depth]
            if i + 1 < len(node.children) and (
                    (node.kind == SEQUENCE and status == SUCCESS)
                    or (node.kind == FALLBACK and status == FAILURE)):
                return first[tuple(j for _, j in path[:depth]) + (i + 1,)], False
        return 0, True

    bound = mission.running_bound
    transitions: list[Transition] = []
    for loc in locations:
        def emit(status: str, guard: Guard, sets: tuple[Lit, ...] = (),
                 counter: str | None = None, op: str | None = None) -> None:
            target, ends = after(loc.index, status)
            event = UNKNOWN if loc.kind == HOLE else loc.name + _SUFFIX[status]
            transitions.append(Transition(loc.index, event, status, guard, sets, counter, op,
                                          target, ends))

        if loc.kind == HOLE:
            emit(RUNNING, Guard())
        elif loc.kind == CONDITION:
            emit(SUCCESS, Guard(((loc.name, True),)))
            emit(FAILURE, Guard(((loc.name, True),), holds=False))
        else:
            a = mission.action(loc.name)
            assert a is not None
            if a.requires:  # an empty requirement never fails
                emit(FAILURE, Guard(a.requires, holds=False), a.on_failure, a.name, "reset")
            if bound > 0:
                emit(RUNNING, Guard(a.requires, below_bound=True), a.on_running, a.name, "inc")
            emit(SUCCESS, Guard(a.requires), a.results, a.name, "reset")

    counters = tuple(sorted({loc.name for loc in locations if loc.kind == ACTION},
                            key=[a.name for a in mission.actions].index))
    init = tuple(mission.initial_value(c) for c in mission.conditions)
    return System(mission, tree, mission.conditions, init, mission.volatile, counters, bound,
                  tuple(locations), tuple(transitions))
