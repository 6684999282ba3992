"""The paper's semantics (Hong et al., section 4.1): memoryless Sequence/Fallback trees.

Leaf occurrences are numbered left to right; the program counter names the one ticked next.
Each action *name* has one counter ``n_a`` in ``0..N`` (the paper's CSP model has one per
action), kept when a tick does not reach the action. The target of an event is found once
from the tree: walk up from the leaf; at a Sequence after success, or a Fallback after failure,
go to the first leaf of the next sibling if there is one; otherwise propagate the status. If the
root is reached, the next tick starts at the first leaf (``ends_tick``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import CompileError, did_you_mean
from ..limits import Budget, phase
from ..mission import EVENT_SUFFIXES, UNKNOWN, Lit, Mission
from ..tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Tree, located
from ..system import (ACTION, CONDITION, FAILURE, HOLE, RUNNING, SUCCESS, Guard, Location,
                      StateVar, System, Transition)

_SUFFIX = {SUCCESS: "_s", FAILURE: "_f", RUNNING: "_r"}


def unknown_leaf(mission: Mission, leaf: Leaf, source: str | None) -> CompileError:
    # an event name where a node belongs (Pickup_s) suggests the node
    stem = leaf.name[:-2] if leaf.name[-2:] in EVENT_SUFFIXES else leaf.name
    return CompileError(
        f"{leaf.name!r} is neither an action nor a condition of mission "
        f"{mission.name!r}{did_you_mean(stem, mission.node_names)}",
        **located(leaf.pos, source))


Steps = tuple[tuple[Node, int], ...]    # (node, child index) from the root down to a leaf


@dataclass
class Layout:
    """A tree's leaf occurrences, one location each in left-to-right order, and what finding
    the leaf a tick goes to next needs."""

    locations: list[Location] = field(default_factory=list)
    paths: list[Steps] = field(default_factory=list)     # per location: its path from the root
    first: dict[tuple[int, ...], int] = field(default_factory=dict)   # subtree -> leftmost pc
    preorder: dict[tuple[int, ...], int] = field(default_factory=dict)  # -> preorder number

    def after(self, pc: int, status: str) -> tuple[int, bool, tuple[tuple[int, str], ...]]:
        """Where the tick goes when leaf ``pc`` returns ``status``: (next pc, root returned,
        the inner nodes that returned on the way: ``Transition.flow``)."""
        path = self.paths[pc]
        flow = []
        for depth in reversed(range(len(path))):
            node, i = path[depth]
            if i + 1 < len(node.children) and (
                    (node.kind == SEQUENCE and status == SUCCESS)
                    or (node.kind == FALLBACK and status == FAILURE)):
                return (self.first[tuple(j for _, j in path[:depth]) + (i + 1,)], False,
                        tuple(flow))
            flow.append((self.preorder[tuple(j for _, j in path[:depth])], status))
        return 0, True, tuple(flow)


def layout(mission: Mission, tree: Tree, source: str | None = None) -> Layout:
    """The leaf occurrences of ``tree``; a node or leaf outside the paper semantics, or a leaf
    the mission does not name, is a located :class:`CompileError`."""
    out = Layout()
    locations = out.locations
    stack: list[tuple[Tree, Steps]] = [(tree, ())]
    while stack:
        t, path = stack.pop()
        out.first.setdefault(tuple(i for _, i in path), len(locations))
        out.preorder[tuple(i for _, i in path)] = len(out.preorder)
        if isinstance(t, Node):
            if t.kind not in (SEQUENCE, FALLBACK) or t.attrs:
                raise CompileError(
                    f"({t.kind} ...): the paper semantics has only the memoryless (-> ...) and "
                    f"(? ...); use --semantics btcpp for BehaviorTree.CPP's nodes",
                    source=source, line=t.pos.line if t.pos else None,
                    column=t.pos.column if t.pos else None)
            for i in reversed(range(len(t.children))):
                stack.append((t.children[i], path + ((t, i),)))
            continue
        n = len(locations)
        if isinstance(t, Hole):
            locations.append(Location(n, t.symbol, HOLE, n, n == 0))
        elif isinstance(t, Leaf):
            if t.attrs:
                raise CompileError(f"{t.name}: the paper semantics has no ports or attributes",
                                   source=source, line=t.pos.line if t.pos else None,
                                   column=t.pos.column if t.pos else None)
            if mission.is_action(t.name):
                kind = ACTION
            elif mission.is_condition(t.name):
                kind = CONDITION
            else:
                raise unknown_leaf(mission, t, source)
            locations.append(Location(n, t.name, kind, n, n == 0))
        else:
            raise TypeError(f"not a tree: {t!r}")
        out.paths.append(path)
    return out


def _transitions(mission: Mission, leaves: Layout, index: dict[str, int]) -> list[Transition]:
    """Each leaf's events (``index``: an action's counter), in location order."""
    bound = mission.running_bound
    transitions: list[Transition] = []
    for loc in leaves.locations:
        def emit(status: str, guard: Guard, sets: tuple[Lit, ...] = (),
                 op: str | None = None) -> None:
            target, ends, flow = leaves.after(loc.index, status)
            event = UNKNOWN if loc.kind == HOLE else loc.name + _SUFFIX[status]
            updates = ()
            if op is not None:
                updates = ((index[loc.name], "+", 1),) if op == "inc" else \
                    ((index[loc.name], "=", 0),)
            transitions.append(Transition(loc.index, event, status, guard, sets, updates,
                                          target, ends, flow))

        if loc.kind == HOLE:
            emit(RUNNING, Guard())
        elif loc.kind == CONDITION:
            emit(SUCCESS, Guard(((loc.name, True),)))
            emit(FAILURE, Guard(((loc.name, True),), holds=False))
        else:
            a = mission.action(loc.name)
            assert a is not None
            if a.requires:  # an empty requirement never fails
                emit(FAILURE, Guard(a.requires, holds=False), a.on_failure, "reset")
            if bound > 0:
                emit(RUNNING, Guard(a.requires, tests=((index[a.name], "<", bound),)),
                     a.on_running, "inc")
            emit(SUCCESS, Guard(a.requires), a.results, "reset")
    return transitions


def compile_paper(mission: Mission, tree: Tree, source: str | None = None,
                  budget: Budget | None = None) -> System:
    """The paper's semantics: one location per leaf occurrence, one counter per action
    (linear in the tree: ``budget`` only names the phase)."""
    with phase(budget, "compiling the tree"):
        return _compile(mission, tree, source)


def _compile(mission: Mission, tree: Tree, source: str | None) -> System:
    leaves = layout(mission, tree, source)
    bound = mission.running_bound
    counters = tuple(sorted({loc.name for loc in leaves.locations if loc.kind == ACTION},
                            key=[a.name for a in mission.actions].index))
    index = {a: k for k, a in enumerate(counters)}
    transitions = _transitions(mission, leaves, index)
    init = tuple(mission.initial_value(c) for c in mission.conditions)
    variables = tuple(StateVar("n_" + a, bound + 1) for a in counters)
    return System(mission, tree, mission.conditions, init, mission.volatile, variables,
                  tuple(leaves.locations), tuple(transitions), ((0, tuple(0 for _ in counters)),),
                  mission.semantics)
