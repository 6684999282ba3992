"""What a node of the library is: its ports, its local state, and its tick rule.

A node type is written once here and read by the one compiler (:mod:`smtbt.compiler.library`),
which every engine and exporter then sees through the compiled system (BT.CPP keeps one class
per node under ``src/controls`` and ``src/decorators``; py_trees keeps ``composites.py`` and
``decorators.py``: the same idea).

A tick rule is split where BT.CPP's ``tick()`` hands control to a child: ``enter`` runs when the
node is ticked, ``resume`` when child ``i`` has returned. Each returns ``Tick(i)`` (tick child
``i`` next) or ``Return(status)``. Everything a rule keeps across a child's tick is a declared
variable (BT.CPP's members, and the few locals that live across a child's tick), read and
written through the :class:`Ctx` primitives; the compiler turns the rule into guarded
transitions by running it on every path its tests allow.

Beyond its rules an entry carries every other fact smtbt needs about the kind (its facets: the
py_trees mapping, the synthesis and repair flags, the random-tree generator entry), each given
or explicitly declined with :class:`Without`; what it may return is derived from the rules
(:mod:`.outcomes`).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any, Callable, NoReturn, Protocol, Union

SUCCESS, FAILURE, RUNNING, SKIPPED = "success", "failure", "running", "skipped"
COMPLETED = (SUCCESS, FAILURE)


def all_may_skip(p: dict, kids: list[bool]) -> bool:
    """``can_skip`` of a control that returns SKIPPED when every child did."""
    return bool(kids) and all(kids)


def child_may_skip(p: dict, kids: list[bool]) -> bool:
    """``can_skip`` of a decorator that passes its child's SKIPPED on."""
    return kids[0]


@dataclass(frozen=True, slots=True)
class Tick:
    child: int


@dataclass(frozen=True, slots=True)
class Return:
    status: str


Action = Union[Tick, Return]


@dataclass(frozen=True, slots=True)
class Var:
    """A local variable of a node instance: values ``0 .. size-1``."""

    name: str
    size: int
    init: int = 0
    kept_on_halt: bool = False     # BT.CPP's halt() does not reset it (SequenceWithMemory)
    status: bool = False           # part of the node's status: resetStatus() clears it too
    goal: bool = False             # "the goal changed since the node read it": set to 1 when
                                   # the goal changes, between two ticks (a mission's [goal])
    path: bool = False             # "a new path since the node read it": set to 1 when one of
                                   # a mission's path_writers succeeds


@dataclass(frozen=True, slots=True)
class Port:
    """An attribute a node reads: its type (``int``/``bool``/``str``, ``key``: the name of a
    blackboard entry the node keeps its state in, ``text``: a literal or a ``{key}`` entry,
    kept as written) and default."""

    name: str
    type: str
    default: object = None         # None: required
    minimum: int | None = None


class Ctx(Protocol):
    """The primitives a rule is written in (provided by the compiler, per node instance)."""

    children: int                                    # number of children
    child_can_skip_any: bool                         # some child may return SKIPPED

    def param(self, name: str) -> object: ...        # a port's value
    def test(self, var: str, op: str, value: int) -> bool: ...  # op: == != < <= > >=
    def get(self, var: str) -> int: ...
    # the value of ``var`` if the compiler's path has decided it, else None (never forks: a
    # rule may use it only to test a claim of unreachability where it has the facts at hand)
    def known(self, var: str) -> int | None: ...
    def set(self, var: str, value: int) -> None: ...
    def add(self, var: str, delta: int) -> None: ...
    def choose(self, what: str) -> bool: ...         # the environment decides (time, a script)
    # a script node's step (kind: "script" | "condition" | "set", smtbt.script.effects): its
    # truth (a condition's), True otherwise; an error outcome stops the tree (never returns).
    # kind "match", ``which`` i: does a Switch's variable match its case i; kind "count",
    # ``which`` read | more | inc | reset: a count read from the blackboard (decorators.py);
    # kind "updated": was the node's entry written since it last looked (updated.py); kind
    # "loop", ``which`` k: a Loop writes its k-th element; kind "pop": a Loop pops its
    # {queue}, False when empty (loops.py)
    def script(self, kind: str, which: int | str | None = None) -> bool: ...
    def halt_child(self, i: int) -> None: ...        # BT.CPP's haltChild(i)
    # BT.CPP's haltChild(i) of a child the rule knows is not RUNNING (it completed and was
    # not ticked since): haltChild halts only a RUNNING child, so this is resetStatus() only
    def reset_child_status(self, i: int) -> None: ...
    def reset_children(self) -> None: ...            # BT.CPP's resetChildren()
    def child_was_idle(self, i: int) -> bool: ...    # child i's status was IDLE before its tick
    def child_can_skip(self, i: int) -> bool: ...    # child i may return SKIPPED
    # the rule reached a configuration of the node's own variables that no run reaches (a
    # local invariant of the node, proven in docs/semantics.md, "Parallel nodes"): the
    # compiler drops the path; the outcome analysis, which visits exactly the reachable
    # configurations, treats reaching it as a broken invariant (never returns)
    def unreachable(self, why: str) -> NoReturn: ...
    # BT.CPP's tick throws a LogicError (ReactiveSequence's "only a single child can return
    # RUNNING" in 4.2.0-4.5.2): the tree stops with the event ``event`` (never returns)
    def throw(self, event: str) -> NoReturn: ...


@dataclass(frozen=True, slots=True)
class Without:
    """An explicit "this facet does not apply to the node", and why (the py_trees export's
    refusal, the random-tree generator's omission)."""

    reason: str


@dataclass(frozen=True)
class PyTrees:
    """How the py_trees export (``smtbt/export/pytrees_btcpp.py``) writes the node.

    ``expr`` is a Python expression, formatted with ``label`` (the node's name), ``kids`` (the
    children's variables, comma-separated), ``child`` (the first) and ``p`` (the ports'
    values, as the compiler reads them): a py_trees class where one behaves exactly as the
    node, else a class of the shipped runtime (``smtbt/export/pytrees_runtime/btcpp.py.in``)
    or of ``code``. ``refuse`` names a port setting py_trees cannot express (None: none).
    ``code``: the source of a class the runtime does not have, inlined once after it when a
    tree uses the node.
    """

    expr: str
    refuse: Callable[[dict], str | None] = lambda p: None
    code: str = ""


@dataclass(frozen=True)
class Generate:
    """The node's entry in the lockstep tests' seeded random trees (``tests/btcpp_gen.py``).

    ``pools``: the generators that draw it (``btcpp``: BT.CPP's nodes, ``nav2``: nav2's);
    ``attrs(rng, n)`` draws its attributes (``n``: the number of children). A decorator's are
    drawn before its child, a control's after its children, as the generator always did.
    ``branch``: a control whose first child must not return SKIPPED (IfThenElse,
    WhileDoElse), drawn with a condition or action as that child.
    """

    pools: tuple[str, ...] = ("btcpp",)
    attrs: Callable[[random.Random, int], tuple] = lambda rng, n: ()
    branch: bool = False


@dataclass(frozen=True)
class NodeType:
    """One entry of the library: every fact any part of smtbt needs about a node kind.

    The rules (``variables``, ``enter``, ``resume``, ``leaf``...) are read by the compiler;
    the outcome facts (what it may return, given what its children may) are derived from
    them (:func:`smtbt.nodes.outcomes.may_return`); the other facets say how the py_trees
    export writes it (``pytrees``), which of its derived facts the synthesis's canonical forms
    rely on (``search_facts``), whether a search grammar may name it (``synthesis``), what a
    repair offers of it by default (``repair``) and how the lockstep tests draw it
    (``generate``). ``tests/unit/test_node_library.py`` checks every entry has each facet or
    an explicit :class:`Without`.
    """

    name: str
    category: str                                    # "control" | "decorator" | "leaf"
    source: str                                      # the BT.CPP (or nav2) file it follows
    ports: tuple[Port, ...] = ()
    min_children: int = 0
    max_children: int | None = 0
    variables: Callable[[int, dict, list[bool]], list[Var]] = lambda n, p, skip: []
    enter: Callable[[Ctx], Action] | None = None
    resume: Callable[[Ctx, int, str], Action] | None = None
    # whether the rule reads child_was_idle (the child then gets a status variable)
    uses_prev_status: bool = False
    # child i keeps its SUCCESS/FAILURE status and may be ticked again before a reset
    keeps_child_status: Callable[[int, int], bool] = lambda n, i: False
    # tests (variable, op, value) on the node's own variables that hold whenever it ticks
    # child i (n children), and until that child returns: what the compiler may assume at a
    # leaf below child i (checked on every reachable configuration by :mod:`.outcomes`)
    ticking: Callable[[int, int], tuple[tuple[str, str, int], ...]] = lambda n, i: ()
    # may this node return SKIPPED, given which children may
    can_skip: Callable[[dict, list[bool]], bool] = lambda p, kids: False
    # static checks of the instance (children count, thresholds): an error message or None
    check: Callable[[int, dict, list[bool]], str | None] = lambda n, p, kids: None
    # a library leaf: the status it returns (may call ctx.choose); it emits no event
    leaf: Callable[[Ctx], str] | None = None
    description: str = ""
    # attributes beyond the ports are kept, not modelled (SubTree's port remappings)
    open_ports: bool = False
    # may complete while its child is still RUNNING, without halting it (nav2's
    # PathLongerOnApproach; Repeat and RetryUntilSuccessful whose count, read at every tick
    # from the blackboard, dropped). Its own status then is not RUNNING, and BT.CPP's
    # haltChild / resetChildren halt only RUNNING nodes: a halt reaches the child only while
    # the node is RUNNING. Such a node declares a ``running`` status variable. A function of
    # the instance's parameters where only some instances may (a count from the blackboard,
    # not a literal one: its halts need no gate, which would only split transitions).
    detaches: bool | Callable[[dict], bool] = False
    # its halt() halts its child (DecoratorNode::halt's resetChild); False: its halt() leaves
    # the child as it is, RUNNING too (EntryUpdatedDecorator::halt, updated_decorator.cpp
    # 73-76), and only resets the node's own members
    halts_child: bool = True
    # -- facets beyond the rules (see the class docstring) --
    pytrees: PyTrees | Without | None = None
    # the statuses whose absence from may_return synthesis may use to prune (SUCCESS,
    # FAILURE, RUNNING); the others are taken as possible. A choice, not a fact: widening it
    # changes the search space
    search_facts: frozenset[str] = field(default_factory=frozenset)
    synthesis: bool = True                           # a search grammar may name it
    # the attributes a repair's default vocabulary offers it with; None: offered only when
    # the tree already uses it
    repair: tuple[tuple[str, str], ...] | None = None
    generate: Generate | Without | None = None
    # how the BT.CPP export writes a mission's custom node (smtbt.nodes.custom.Placeholder):
    # as a library node BT.CPP loads, with a comment; None: under its own name
    placeholder: object = None
    # the entry as another BT.CPP release has it, given that release's facts
    # (:class:`smtbt.semantics.NodeFacts`; :func:`smtbt.nodes.use_release` installs it);
    # None: every modelled release has this entry's rules. ``at_release`` of the facts of
    # 4.8.2 (``btcpp_version``) is the entry itself
    at_release: "Callable[[Any], NodeType] | None" = None
    # the first BT.CPP release whose factory registers it (src/bt_factory.cpp; the commit is
    # in docs/semantics.md's "Names by release"); None: every modelled release. Under an
    # earlier release a tree that uses it is refused (:func:`smtbt.nodes.use_release`)
    since: str | None = None
    # the last release whose factory registers it (BT.CPP 3's SequenceStar, BlackboardCheck*,
    # SubTreePlus: 3.8.8); None: the newest. Such an entry is in the library only while such
    # a release is used (:func:`smtbt.nodes.use_release`)
    until: str | None = None
    # set: the release in use does not register the node, and this says so (one line, the
    # releases that have it); every use of the node is refused with it
    refused: str = ""
    # attributes that are ports of this node in another BT.CPP version -> what to say (the
    # port this version has instead), for the refusal of an unknown attribute
    other_ports: tuple[tuple[str, str], ...] = ()
    # how a SubTree-like node gives its subtree a blackboard (:mod:`smtbt.compiler.scopes`):
    # "4" (4.x's <SubTree>), "3" (3.8's <SubTree>), "3+" (3.8's <SubTreePlus>); "": not one
    blackboard: str = ""
