"""Human-readable reports of results: verdict lines and counterexamples grouped by tick."""

from __future__ import annotations

from .explore import tick_end_values
from .system import System
from .verify.result import Lasso, Result, Step, Verdict


def count(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` with its noun, singular for one: "1 event", "2 events", "1 leaf", "3 leaves"."""
    return f"{n} {noun if n == 1 else plural or noun + 's'}"


def ticks(lasso: Lasso) -> list[tuple[str, list[Step]]]:
    """The lasso's steps as (label, steps) lines: one per tick, split where the loop starts.

    A ``("loop", [])`` line marks the loop's start; a tick cut by it continues as "(cont.)".
    """
    steps = lasso.prefix + lasso.loop
    lines: list[tuple[str, list[Step]]] = []
    current: list[Step] = []
    tick, cont = 1, False
    for i, step in enumerate(steps):
        if i == len(lasso.prefix):
            if current:
                lines.append((f"tick {tick}", current))
                current, cont = [], True
            lines.append(("loop", []))
        current.append(step)
        if step.ends_tick:
            lines.append((f"tick {tick}" + (" (cont.)" if cont else ""), current))
            current, tick, cont = [], tick + 1, False
    if current:
        lines.append((f"tick {tick}" + (" (cont.)" if cont else ""), current))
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
    tick, in_loop, at = 1, False, -1
    ended = tick_board(system, lasso)
    for label, steps in ticks(lasso):
        if label == "loop":
            in_loop = True
            continue
        at += len(steps)
        continued = label.endswith("(cont.)")
        tick = int(label.split()[1])
        out.append({"tick": tick, "events": [s.event for s in steps],
                    "conditions": sorted(steps[-1].conditions), "loop": in_loop,
                    "continued": continued})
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
    ended, at = tick_board(system, lasso), -1
    for label, steps in lines:
        if label == "loop":
            out.append("  -- loop: from here on the run repeats forever --")
            continue
        at += len(steps)
        events = " ".join(s.event for s in steps)
        conds = ", ".join(sorted(steps[-1].conditions)) or "-"
        out.append(f"  {label + ':':<{width + 1}} {events}    [{conds}]"
                   + board_text(system, steps[-1], ended.get(at)))
    return "\n".join(out)


def format_result(result: Result, system: System | None = None) -> str:
    word = {Verdict.HOLDS: "HOLDS", Verdict.VIOLATED: "VIOLATED", Verdict.UNKNOWN: "UNKNOWN"}
    details = [result.engine]
    if result.method:
        details.append(result.method)
    if result.bound is not None:
        details.append(f"bound {result.bound}")
    details.append(f"{result.seconds * 1000:.1f} ms")
    if "states" in result.stats:
        details.append(f"{result.stats['states']} states")
    line = f"verdict: {word[result.verdict]} ({', '.join(details)})"
    if result.verdict is Verdict.UNKNOWN and result.reason:
        line += f"\nreason: {result.reason}"
    if result.counterexample is not None:
        n = len(result.counterexample)
        line += (f"\ncounterexample: {count(n, 'event')} ({len(result.counterexample.prefix)} before the "
                 f"loop); each line is one tick, [conditions true after it]"
                 + (" {the blackboard after it}" if board_text(system, result.counterexample.loop[0])
                    else "") + "\n"
                 + format_counterexample(result.counterexample, system))
    return line
