"""The reachable states of a compiled system, and what the tree's nodes did in them.

Lint's facts come from here, never from the XML: a breadth-first walk of the states the
system can reach (through :func:`smtbt.explore.stepper`, the one meaning of a transition),
reading each transition's event (a leaf ticked, with its status; a running action halted) and
its ``flow`` (the inner nodes that returned, in order, and the subtrees halted or reset).
Alongside the system's state the walk carries one bit per node, *RUNNING now*: set when the
node returns RUNNING, cleared when it returns anything else or its subtree is halted or reset
(BT.CPP's ``haltChild``/``resetChildren``). It is what "two children RUNNING together" is
judged on: a child of a reactive node returns RUNNING while a sibling's bit is set.

The walk stops at ``max_states`` (states of the product of the system and the running bits),
at the command's time or memory limit, or at Ctrl-C; the facts are then a lower bound (``complete`` False): what was seen did happen,
what was not seen may still happen.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Callable

from ..explore import stepper
from ..limits import Budget, LimitReached, phase
from ..system import ACTION, CONDITION, HALT, HOLE, RESET, RUNNING, System
from .findings import NodeInfo


def unset_read(message: str | None) -> str | None:
    """The variable an error message says was read (or ``=``-assigned) while unset
    (``ExprName`` / ``ExprAssignment``, operators.hpp; smtbt.script.evaluate's texts)."""
    for head, end in (("Variable not found: ", None), ("The blackboard entry [", "]")):
        if message and message.startswith(head):
            rest = message[len(head):]
            return rest.split(end, 1)[0] if end else rest.split()[0]
    return None

Witness = tuple[tuple[str, ...], ...]


@dataclass
class Facts:
    """What the reachable runs did, per node (preorder numbers, as in ``node_table``)."""

    statuses: list[set[str]]               # statuses each node returned
    events: list[set[str]]                 # statuses of each leaf's own events (it was ticked)
    changed: int = 0                       # bits of the conditions some step changes
    # reactive node -> (child that returned RUNNING, child that was RUNNING then, a run)
    together: dict[int, tuple[int, int, Witness]] = field(default_factory=dict)
    # reactive node -> that run as system states (initial first, the state after it last)
    together_states: dict[int, list] = field(default_factory=dict)
    states: int = 0
    complete: bool = True
    interrupted: bool = False
    limit: LimitReached | None = None      # the time or memory limit that stopped the walk
    # variable -> the first run in which a step read it while unset (BT.CPP throws)
    unset_reads: dict[str, Witness] = field(default_factory=dict)


def explore(system: System, nodes: list[NodeInfo], reactive: frozenset[int],
            max_states: int, progress: Callable[[str], None] | None = None,
            budget: Budget | None = None) -> Facts:
    """Walk the reachable states (at most ``max_states``, within ``budget``: the phase
    "exploring the reachable states") and collect the :class:`Facts`."""
    # lazy: a volatile condition is chosen when first read in a tick, not at its start; the
    # runs are the same up to values nobody reads, so every event and flow is the same
    st = stepper(system, frozenset())
    n = len(nodes)
    facts = Facts([set() for _ in range(n)], [set() for _ in range(n)])
    leaf_node = {x.leaf_no: x.id for x in nodes if x.leaf_no >= 0}
    parent = [x.parent for x in nodes]
    sub = [x.subtree for x in nodes]
    sibs = [0] * n
    for x in nodes:
        if x.parent is not None:
            sibs[x.id] = sum(1 << c for c in nodes[x.parent].children if c != x.id)
    seen: dict[tuple, tuple | None] = {}     # state -> (previous state, event) for witnesses
    todo: deque = deque()

    def witness(key: tuple | None, last: tuple[str, bool] | None) -> tuple[Witness, list]:
        steps: list[tuple[str, bool]] = [] if last is None else [last]
        states = []
        while key is not None:
            states.append(key[0])
            back = seen[key]
            if back is None:
                break
            key, step = back
            steps.append(step)
        ticks: list[list[str]] = [[]]
        for event, ends in reversed(steps):
            ticks[-1].append(event)
            if ends:
                ticks.append([])
        return tuple(tuple(t) for t in ticks if t), states[::-1]

    def apply(mask: int, items, at: tuple | None, step: tuple[str, bool] | None,
              after: tuple | None = None) -> int:
        for k, s in items:
            if s == RESET:
                mask &= ~sub[k]
                continue
            facts.statuses[k].add(s)
            if s == RUNNING:
                p = parent[k]
                if p in reactive and mask & sibs[k] and p not in facts.together:
                    other = (mask & sibs[k] & -(mask & sibs[k])).bit_length() - 1
                    run, states = witness(at, step)
                    facts.together[p] = (k, other, run)
                    states += [after] if after else []
                    conds = st.settle(states, len(states))   # a run of the system
                    facts.together_states[p] = [(x[0], c, x[2], x[3])
                                                for x, c in zip(states, conds)]
                mask |= 1 << k
            else:
                mask &= ~(1 << k)
        return mask

    def add(key: tuple, back: tuple | None) -> None:
        if key not in seen:
            seen[key] = back
            todo.append(key)

    flows: dict[int, list] = {}
    for index, flow in system.initial_flows:
        flows.setdefault(index, []).append(flow)
    for count, state in enumerate(st.initial()):   # initial conditions x System.initial
        for flow in flows.get(count % len(system.initial), [()]):
            add((state, apply(0, flow, None, None)), None)
    locations = system.locations
    check = budget.check if budget is not None else None
    try:
        with phase(budget, "exploring the reachable states",
                   lambda: f"{facts.states} states explored, {len(todo)} waiting"):
            while todo:
                key = todo.popleft()
                if facts.states >= max_states:
                    facts.complete = False
                    break
                facts.states += 1
                if check is not None:
                    check()
                if progress is not None and facts.states % 500 == 0:
                    progress(f"{facts.states} states explored")
                state, mask = key
                for tr, nxt in st.successors(state):
                    loc = locations[tr.source]
                    step = (tr.event, tr.ends_tick)
                    if tr.script is not None and tr.script.errors:
                        var = unset_read(tr.script.explain(state[2]))
                        if var is not None and var not in facts.unset_reads:
                            facts.unset_reads[var] = witness(key, step)[0]
                    facts.changed |= state[1] ^ nxt[1]
                    if loc.kind in (ACTION, CONDITION, HOLE):
                        k = leaf_node[loc.leaf]
                        facts.events[k].add(tr.status)
                        items = ((k, tr.status),) + tr.flow
                    elif loc.kind == HALT:
                        items = ((leaf_node[loc.leaf], RESET),) + tr.flow
                    else:
                        items = tr.flow
                    add((nxt, apply(mask, items, key, step, nxt)), (key, step))
    except KeyboardInterrupt:
        facts.complete = False
        facts.interrupted = True
    except LimitReached as e:      # what was seen did happen: reported, as at max_states
        facts.complete = False
        facts.limit = e
    return facts
