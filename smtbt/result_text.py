"""Human-readable reports of results: verdict lines and counterexamples grouped by tick."""

from __future__ import annotations

import re

from .explore import tick_end_values
from .system import System
from .verify.result import Lasso, Result, Step, Verdict


def count(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` with its noun, singular for one: "1 event", "2 events", "1 leaf", "3 leaves"."""
    return f"{n} {noun if n == 1 else plural or noun + 's'}"


LOOP, AGAIN = "loop", "again"      # the markers among the lines of :func:`ticks`


def _parts(lasso: Lasso) -> list[tuple[int, list[Step], bool, bool, bool]]:
    """The lasso's steps cut at each tick's end and at the loop's start: (tick, steps, in the
    loop, continues the tick before the loop's start, ends its tick)."""
    steps = lasso.prefix + lasso.loop
    parts: list[tuple[int, list[Step], bool, bool, bool]] = []
    current: list[Step] = []
    tick, cont = 1, False
    for i, step in enumerate(steps):
        if i == len(lasso.prefix) and current:
            parts.append((tick, current, False, False, False))
            current, cont = [], True
        current.append(step)
        if step.ends_tick:
            parts.append((tick, current, i >= len(lasso.prefix), cont, True))
            current, tick, cont = [], tick + 1, False
    if current:
        parts.append((tick, current, True, cont, False))
    return parts


def ticks(lasso: Lasso) -> list[tuple[str, list[Step]]]:
    """The lasso's steps as (label, steps) lines: one per tick, split where the loop starts.

    A ``(LOOP, [])`` line marks the loop's start. Where the loop starts inside a tick, no line
    claims a tick it is not: the tick's part before the loop is its "first part" and the part
    in the loop its "rest"; the loop's last line, a tick the loop's start ends, is a "first
    part" too, and an ``(AGAIN, [])`` line after it says that the tick ends at the loop's
    start (rotating the lasso to start the loop at a tick would renumber the run's positions,
    which the spec's explanation, ``--json`` and the replay test name, and tests pin).
    """
    lines: list[tuple[str, list[Step]]] = []
    in_loop = False
    for tick, steps, loop, cont, ends in _parts(lasso):
        if loop and not in_loop:
            lines.append((LOOP, []))
            in_loop = True
        label = f"tick {tick}"
        if cont:
            label += ", rest" if ends else ", rest (it never ends)"
        elif not ends:
            label += ", first part"
        lines.append((label, steps))
        if loop and not ends and not cont:
            lines.append((AGAIN, []))
    return lines


def tick_board(system: System | None, lasso: Lasso) -> dict[int, tuple[int, ...]]:
    """Per position (from 0) of the lasso's word that ends a tick, the variables' values when
    that tick returned (:func:`~smtbt.explore.tick_end_values`): what a counterexample shows
    after a tick, and what its data atoms read; the state's own values hold the next tick's
    scripts up to its first event."""
    if system is None or not system.mission.blackboard:
        return {}
    word = lasso.prefix + lasso.loop
    out = {}
    for i, step in enumerate(word):
        if step.ends_tick:
            before = (word[i - 1].pc, word[i - 1].counters) if i else None
            out[i] = tick_end_values(system, before, step.event, step.pc, step.counters)
    return out


def board_json(system: System | None, step: Step,
               values: tuple[int, ...] | None = None) -> dict[str, object] | None:
    """The blackboard variables after ``step`` (``values``: these instead of the state's) as
    JSON values, or None without a [blackboard]."""
    if system is None or not system.mission.blackboard:
        return None
    names = system.var_names
    counters = step.counters if values is None else values
    out: dict[str, object] = {}
    for d in system.mission.blackboard:
        i = counters[names.index(d.name)]
        out[d.name] = None if i == d.unset_index else bool(i) if d.type == "bool" \
            else d.values[i]
    return out


def ticks_json(lasso: Lasso, system: System | None = None) -> list[dict[str, object]]:
    """The lines of :func:`ticks` as JSON: one object per tick (per part of a tick the loop's
    start cuts), with its events, the conditions true after it, ``loop`` (the part is in the
    loop) and ``continued`` (the part continues the tick before the loop's start)."""
    out: list[dict[str, object]] = []
    ended, at = tick_board(system, lasso), -1
    for tick, steps, loop, cont, _ in _parts(lasso):
        at += len(steps)
        out.append({"tick": tick, "events": [s.event for s in steps],
                    "conditions": sorted(steps[-1].conditions), "loop": loop,
                    "continued": cont})
        board = board_json(system, steps[-1], ended.get(at))
        if board is not None:
            out[-1]["blackboard"] = board
    return out


def counterexample_json(lasso: Lasso, system: System | None = None) -> dict[str, object]:
    """``prefix`` and ``loop`` (the events), ``loop_start`` (the loop's first position, from 1)
    and ``ticks`` (:func:`ticks_json`): what the text output shows, for a program."""
    prefix, loop = lasso.events()
    return {"prefix": prefix, "loop": loop, "loop_start": len(prefix) + 1,
            "ticks": ticks_json(lasso, system)}


def result_json(result: Result, system: System | None = None) -> dict[str, object]:
    """``result.to_json()`` with the counterexample of :func:`counterexample_json` (with the
    blackboard after each tick, given the ``system`` of a mission with a [blackboard])."""
    out = result.to_json()
    if result.counterexample is not None:
        out["counterexample"] = counterexample_json(result.counterexample, system)
    inferred = inferred_json(system)
    if inferred:
        out["inferred"] = inferred
    return out


def inferred_json(system: System | None) -> dict[str, dict[str, object]]:
    """The blackboard variables inferred from the tree (``smtbt.script.infer``): their type
    and domain, ``null`` standing for unset."""
    if system is None or not system.mission.blackboard:
        return {}
    return {d.name: {"type": d.type, "values": list(d.values) + [None]}
            for d in system.mission.blackboard if d.unset}


def board_text(system: System | None, step: Step, values: tuple[int, ...] | None = None) -> str:
    """`` {x=1, door_open=true}``: the blackboard variables after ``step`` (after its event
    and the script nodes that ran after it; ``values``: these instead, a tick's end from
    :func:`tick_board`), or ``""`` without a [blackboard]."""
    if system is None or not system.mission.blackboard:
        return ""
    names = system.var_names
    counters = step.counters if values is None else values
    parts = [f"{d.name}={d.show(counters[names.index(d.name)])}"
             for d in system.mission.blackboard]
    return " {" + ", ".join(parts) + "}"


def format_counterexample(lasso: Lasso, system: System | None = None) -> str:
    out = []
    lines = ticks(lasso)
    width = max(len(label) for label, _ in lines)
    last = ""
    ended, at = tick_board(system, lasso), -1
    for label, steps in lines:
        if label == LOOP:
            out.append("  -- loop: from here on the run repeats forever --")
            continue
        if label == AGAIN:
            out.append(f"  -- back to the loop's start: its first line ends {last} --")
            continue
        last = label.split(",")[0]
        at += len(steps)
        events = " ".join(s.event for s in steps)
        conds = ", ".join(sorted(steps[-1].conditions)) or "-"
        out.append(f"  {label + ':':<{width + 1}} {events}    [{conds}]"
                   + board_text(system, steps[-1], ended.get(at)))
    return "\n".join(out)


# what each method showed, in words (``--json`` and ``--verbose`` keep the method's name)
_PROVED = {"kinduction": "proved by induction",
           "scc-induction": "proved by induction: no run can stay in a violation forever",
           "kliveness": "proved: no run can keep coming back to a violation forever",
           "relational": "proved: following every reachable combination of the nodes' "
                         "states, no run keeps coming back to a violation"}
_REASONS = (
    (r"no counterexample up to bound (\d+) and no proof \((.*)\)",
     lambda m: f"no counterexample of up to {count(int(m[1]), 'event')}, and no proof found "
               f"(--verbose names the attempts)"),
    (r"time limit reached at bound (\d+)",
     lambda m: f"time limit reached, with no counterexample of up to "
               f"{count(int(m[1]), 'event')}"),
    (r"solver returned unknown at bound (\d+): (.*)",
     lambda m: f"the solver gave up on runs of {count(int(m[1]), 'event')} ({m[2]})"),
)


def shown(result: Result) -> str:
    """What the engine showed, in words a reader without model checking reads: "all 199
    states checked", "proved by induction", "no counterexample of up to 12 events"."""
    states = result.stats.get("states")
    bound = result.bound
    if result.verdict is Verdict.HOLDS:
        if result.method == "product" and states is not None:
            return f"all {count(states, 'state')} of the tree checked"
        if result.method == "bmc-prefix" and bound is not None:
            return (f"proved: no run's first {count(bound, 'event')} can begin a "
                    f"counterexample")
        return _PROVED.get(result.method, "proved")
    if result.verdict is Verdict.VIOLATED:
        if result.method == "bmc" and bound is not None:
            return f"found by trying runs of up to {count(bound, 'event')}"
        if states is not None:
            return f"found among {count(states, 'state')}"
        return "found"
    if result.method == "bmc" and bound is not None:
        return f"no counterexample of up to {count(bound, 'event')}"
    if states is not None:
        return f"stopped after {count(states, 'state')}"
    return "stopped by a limit" if result.stats.get("limit") else "undecided"


def reason_text(reason: str) -> str:
    """An UNKNOWN's reason in words (the engines' own text stays in ``--json``)."""
    for pattern, words in _REASONS:
        m = re.fullmatch(pattern, reason)
        if m:
            return words(m)
    return reason


def format_result(result: Result, system: System | None = None, verbose: bool = False) -> str:
    """The verdict line (what was shown, in words; ``verbose``: the engine's method, bound
    and state count, as ``--json`` has them), an UNKNOWN's reason and the counterexample."""
    word = {Verdict.HOLDS: "HOLDS", Verdict.VIOLATED: "VIOLATED", Verdict.UNKNOWN: "UNKNOWN"}
    ms = f"{result.seconds * 1000:.1f} ms"
    if verbose:
        details = [result.engine]
        if result.method:
            details.append(result.method)
        if result.bound is not None:
            details.append(f"bound {result.bound}")
        details.append(ms)
        if "states" in result.stats:
            details.append(f"{result.stats['states']} states")
        line = f"verdict: {word[result.verdict]} ({', '.join(details)})"
    else:
        line = f"verdict: {word[result.verdict]} ({result.engine}: {shown(result)}, {ms})"
    if result.verdict is Verdict.UNKNOWN and result.reason:
        line += f"\nreason: {result.reason if verbose else reason_text(result.reason)}"
    if result.counterexample is not None:
        n = len(result.counterexample)
        line += (f"\ncounterexample: {count(n, 'event')} ({len(result.counterexample.prefix)} before the "
                 f"loop); each line is a tick (or its part before or after the loop's start), "
                 f"[conditions true after it]"
                 + (" {the blackboard after it}" if board_text(system, result.counterexample.loop[0])
                    else "") + "\n"
                 + format_counterexample(result.counterexample, system))
    return line
