"""THE semantics: a (mission, tree) pair compiled once into a transition system.

Every engine, exporter and the simulator read this one object; none re-derives BT semantics.
See ``docs/semantics.md`` for the contract. The system is a set of guarded transitions over

* a program counter: the *location* whose event comes next (a leaf about to be ticked, a
  running action about to be halted, an idle tick, or, with the mission's ``root_events``,
  the root's completion: event ``root_s`` / ``root_f``);
* the mission's conditions (Booleans; volatile ones may change before each tick);
* finite-domain variables: the paper's action counters, or BehaviorTree.CPP's node-local state
  (a Sequence's index, a Retry's attempts, an action instance's progress);
* the last event.

Each transition emits one event (one position of the run), tests conditions and variables,
sets conditions and updates variables, and names the next location. Two compilers build it,
chosen by the mission's semantics (:func:`smtbt.compiler.compile_system`):
:mod:`smtbt.compiler.paper` (the paper's memoryless trees) and :mod:`smtbt.compiler.library`
(BehaviorTree.CPP 4.8.2 through the node library). This module holds the types only, so the
compilers import it and it imports no compiler.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator

from .errors import MissionError
from .memo import Memo
from .mission import Lit, Mission
from .script.effects import Effect
from .semantics import Semantics, semantics_named
from .tree import Tree

SUCCESS, FAILURE, RUNNING = "success", "failure", "running"
HALTED = "halted"
RESET = "reset"    # in a Transition's ``flow``: the subtree was halted or reset (haltChild)
ACTION, CONDITION, HOLE, HALT, IDLE_TICK = "action", "condition", "hole", "halt", "idle"
ROOT_DONE = "root"     # btcpp with root_events: the root completed (event root_s / root_f)
ERROR = "error"        # btcpp with a [blackboard]: a script node's error stopped the tree
DOMAIN = "domain"      # ... a script node left a variable outside its declared domain

Test = tuple[int, str, int]        # (variable index, "==" "!=" "<" "<=" ">" ">=", value)
Update = tuple[int, str, int]      # (variable index, "=" | "+", value)

TEST_OPS = {"==": int.__eq__, "!=": int.__ne__, "<": int.__lt__, "<=": int.__le__,
            ">": int.__gt__, ">=": int.__ge__}


@dataclass(frozen=True, slots=True)
class Guard:
    """When an event may fire.

    ``literals`` is a conjunction over conditions; ``holds=False`` negates it (an action's
    failure: some required literal is false). ``tests`` is a conjunction over variables.
    """

    literals: tuple[Lit, ...] = ()
    holds: bool = True
    tests: tuple[Test, ...] = ()


@dataclass(frozen=True, slots=True)
class StateVar:
    """A finite-domain variable: values ``0 .. size-1``, starting at ``init``."""

    name: str
    size: int
    init: int = 0


@dataclass(frozen=True, slots=True)
class Location:
    """What the program counter points at: the place of the next event."""

    index: int
    name: str              # the node's name, the hole's symbol, or "idle"
    kind: str              # ACTION | CONDITION | HOLE | HALT | IDLE_TICK | ROOT_DONE | ERROR | DOMAIN
    leaf: int = -1         # the leaf occurrence (left to right in the tree) it belongs to
    tick_start: bool = False   # its event is the first of a tick: volatiles change before it
    instance: str | None = None  # the node's XML name, where it has one


@dataclass(frozen=True, slots=True)
class Transition:
    source: int                    # location of the event
    event: str                     # "GotoA_r", "AtA_s", "GotoA_h", "unknown", "idle"
    status: str                    # SUCCESS | FAILURE | RUNNING | HALTED, what the leaf did
    guard: Guard
    sets: tuple[Lit, ...]          # conditions assigned by the event
    updates: tuple[Update, ...]    # variables changed by the event and the control flow after it
    target: int                    # location of the next event
    ends_tick: bool                # the root returned between this event and the next
    # What the control flow after the event did, in order, for readers such as ``smtbt lint``
    # (engines do not read it; it takes no part in equality): (node, status) where node is the
    # node's preorder number in ``System.tree`` (root 0) and status the one it returned
    # (SUCCESS, FAILURE, RUNNING, "skipped"), or RESET when its subtree was halted or reset.
    flow: tuple[tuple[int, str], ...] = field(default=(), compare=False, repr=False)
    # The script nodes the control flow ran (btcpp with a [blackboard]): a guard and updates
    # over the blackboard variables, as expressions (smtbt.script.effects.Effect): the
    # transition fires only where ``script.apply`` of the start values is not None, and sets
    # the variables it returns, after ``updates``. None: no script node ran.
    script: Effect | None = None


@dataclass(frozen=True, slots=True)
class StartPath:
    """One control path before the first event (btcpp with a [blackboard]): into
    ``location``, with the node variables' ``updates`` and the blackboard's script steps
    (``script``, run on the start values; None: no script node ran)."""

    location: int
    updates: tuple[Update, ...]
    script: Effect | None


@dataclass(frozen=True, slots=True)
class Start:
    """The initial states as a predicate, for the symbolic engine (issue 18): a start
    valuation is ``base`` with each ``free`` variable (index, size) at any value of
    ``0 .. size-1``; an initial state is a start path's location with the values its updates
    and script leave on a start valuation where the script's guard holds. ``System.initial``
    lists the same states (when they are few enough to list)."""

    base: tuple[int, ...]
    free: tuple[tuple[int, int], ...]
    paths: tuple[StartPath, ...]


class Unlisted:
    """``System.initial`` where the start valuations are too many to list: any read of it
    raises the :class:`~smtbt.errors.MissionError` that says so (the explicit engine, the
    exporters, lint and replay enumerate initial states); the symbolic engine reads
    ``System.start`` instead."""

    def __init__(self, message: str, source: str | None) -> None:
        self.message, self.source = message, source

    def _refuse(self, *_):
        raise MissionError(self.message, source=self.source)

    __iter__ = __len__ = __getitem__ = __bool__ = __contains__ = _refuse


@dataclass(frozen=True)
class System:
    """Guarded events over conditions, finite-domain variables and a program counter."""

    mission: Mission
    tree: Tree
    conditions: tuple[str, ...]
    init: tuple[bool | None, ...]          # per condition; None: either value
    volatile: tuple[str, ...]
    variables: tuple[StateVar, ...]
    locations: tuple[Location, ...]
    transitions: tuple[Transition, ...]
    # (location, variable values) to start in; :class:`Unlisted` where they are too many
    initial: tuple[tuple[int, tuple[int, ...]], ...]
    semantics: str = "paper"               # its name; :attr:`rules` is its record
    unmodelled: tuple[str, ...] = ()       # ports and attributes kept but not modelled
    # the ``flow`` (see Transition) before the first event, per path into an initial state:
    # (index into ``initial``, flow); not read by engines, no part in equality
    initial_flows: tuple[tuple[int, tuple[tuple[int, str], ...]], ...] = field(
        default=(), compare=False, repr=False)
    # with a [blackboard]: per initial state, the start valuations (of all variables, before
    # the control flow that precedes the first event ran its scripts) that lead to it, as
    # (index into ``initial``, values); replay tests set BT.CPP's blackboard from them
    initial_starts: tuple[tuple[int, tuple[int, ...]], ...] = field(
        default=(), compare=False, repr=False)
    # the data atoms of a spec (issue 18; :func:`smtbt.spec.with_data_atoms`): conditions whose
    # value after each event is a function of the blackboard variables, as (condition, Effect
    # of one ScriptCondition step wanting ``true``: the atom holds where ``apply`` is not
    # None). No transition sets them; they start false (the state before the first event is
    # not a position); every engine recomputes them from the values after each event (where
    # the transition's Effect has a ``tick_end``, from the values at its tick's end)
    derived: tuple[tuple[str, Effect], ...] = ()
    # with a [blackboard]: the initial states as a predicate (:class:`Start`); the symbolic
    # engine reads it, so a free variable of 2^32 values is not listed
    start: Start | None = field(default=None, compare=False, repr=False)
    # what engines derive from the system and keep (see :mod:`smtbt.memo`)
    memo: Memo = field(default_factory=Memo, init=False, compare=False, repr=False)

    @property
    def rules(self) -> Semantics:
        """The record of the system's semantics (what the name decides)."""
        return semantics_named(self.semantics)

    @property
    def events(self) -> tuple[str, ...]:
        """The events a spec may name (the whole mission's alphabet)."""
        return self.mission.events

    @property
    def emitted(self) -> frozenset[str]:
        """The events some transition can emit."""
        return frozenset(t.event for t in self.transitions)

    @property
    def listed(self) -> bool:
        """Whether :attr:`initial` lists the initial states (not :class:`Unlisted`)."""
        return not isinstance(self.initial, Unlisted)

    @property
    def start_locations(self) -> tuple[int, ...]:
        """The locations a run may start at (of :attr:`initial`, or of :attr:`start` where
        the initial states are not listed), in order, each once."""
        if self.listed or self.start is None:
            return tuple(dict.fromkeys(pc for pc, _ in self.initial))
        return tuple(dict.fromkeys(p.location for p in self.start.paths))

    @property
    def var_names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.variables)

    def outgoing(self, pc: int) -> tuple[Transition, ...]:
        return self.memo.get("outgoing", self._by_source)[pc]

    def _by_source(self) -> tuple[tuple[Transition, ...], ...]:
        by: list[list[Transition]] = [[] for _ in self.locations]
        for t in self.transitions:
            by[t.source].append(t)
        return tuple(tuple(x) for x in by)

    def initial_conditions(self) -> Iterator[frozenset[str]]:
        """Every initial valuation, as the set of conditions that are true."""
        free = [c for c, v in zip(self.conditions, self.init) if v is None]
        fixed = frozenset(c for c, v in zip(self.conditions, self.init) if v)
        for bits in range(1 << len(free)):
            yield fixed | {c for i, c in enumerate(free) if bits >> i & 1}

