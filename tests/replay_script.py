"""Our system's runs as BT.CPP scripts: the replay direction of the lockstep tests (a run of
the system must be a run the real BT.CPP makes). Kept apart from :mod:`btcpp_harness`, which
knows nothing of smtbt."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from btcpp_harness import Event, ScriptTick


def script_of_run(system: Any, states: Sequence[Any]) -> list[ScriptTick]:
    """BT.CPP's script for a run of our system's states (initial first): per tick, the
    volatile values before it and the (instance, event) pairs; only whole ticks are kept.
    The replay tests (our run -> BT.CPP) give it to :class:`ScriptedChooser`."""
    return script_and_error(system, states)[0]


def script_and_error(system: Any, states: Sequence[Any]) -> tuple[list[ScriptTick], bool]:
    """:func:`script_of_run`, and whether the run ends in an error event (BT.CPP throws:
    the tick it ends is kept, partial)."""
    from smtbt.system import ERROR
    from smtbt.explore import stepper
    st = stepper(system)
    ticks: list[ScriptTick] = []
    cur: list[Event] = []
    volatile: dict[str, bool] = {}
    for before, after in zip(states, states[1:]):
        pc, conds, vals, ev = before
        if st.starts[pc] and ev != -1 and system.volatile:
            # which values the volatile conditions took before this tick
            for c in st._havoc(conds & ~st.volatile_mask):
                if any(t == after for _, t in st.successors((pc, c, vals, -1))):
                    volatile = {v: bool(c >> system.conditions.index(v) & 1)
                                for v in system.volatile}
                    break
        loc, src, event = system.locations[after[0]], system.locations[pc], system.events[after[3]]
        if event != "idle":
            cur.append((src.instance or src.name, event))
        if loc.kind == ERROR:              # the tree stops after this event: BT.CPP throws
            if loc.tick_start:             # ... in the next tick, before any leaf event
                ticks.append(ScriptTick(cur, None, volatile))
                cur, volatile = [], {}
            ticks.append(ScriptTick(cur, None, volatile))
            return ticks, True
        if loc.tick_start:
            ticks.append(ScriptTick(cur, None, volatile))
            cur, volatile = [], {}
    return ticks, False
