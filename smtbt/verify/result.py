"""What every engine returns: a verdict, a counterexample lasso, and statistics.

A bounded search that finds nothing is UNKNOWN, never HOLDS: only a complete method may say a
spec holds.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Callable


class Verdict(enum.Enum):
    HOLDS = "holds"
    VIOLATED = "violated"
    UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class Step:
    """One position of a run: the event and the whole state right after it."""

    event: str
    conditions: frozenset[str]     # the conditions true after the event
    counters: tuple[int, ...]      # per ``System.variables``, after the event
    pc: int                        # the leaf ticked next
    ends_tick: bool                # the root returned with this event


@dataclass(frozen=True, slots=True)
class Lasso:
    """An infinite run ``prefix . loop^omega``; ``loop`` is never empty."""

    prefix: tuple[Step, ...]
    loop: tuple[Step, ...]

    def __len__(self) -> int:
        return len(self.prefix) + len(self.loop)

    def events(self) -> tuple[list[str], list[str]]:
        return [s.event for s in self.prefix], [s.event for s in self.loop]


@dataclass
class Result:
    verdict: Verdict
    engine: str
    counterexample: Lasso | None = None
    seconds: float = 0.0
    method: str = ""
    bound: int | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    reason: str = ""               # why UNKNOWN (limit hit, solver unknown, ...)

    @property
    def length(self) -> int | None:
        return len(self.counterexample) if self.counterexample else None

    def to_json(self) -> dict[str, Any]:
        cex = None
        if self.counterexample is not None:
            prefix, loop = self.counterexample.events()
            cex = {"prefix": prefix, "loop": loop}
        out: dict[str, Any] = {"verdict": self.verdict.value, "engine": self.engine,
                               "counterexample": cex, "length": self.length,
                               "seconds": round(self.seconds, 6)}
        if self.method:
            out["method"] = self.method
        if self.bound is not None:
            out["bound"] = self.bound
        if self.reason:
            out["reason"] = self.reason
        if self.stats:
            out["stats"] = self.stats
        return out


@dataclass(frozen=True)
class Options:
    """What a caller may ask of any engine."""

    avoid: frozenset[str] = frozenset()   # events a counterexample must never emit
    bound: int = 40                       # symbolic: deepest BMC unrolling
    solver_timeout: float | None = None   # seconds per solver query
    max_states: int = 2_000_000           # explicit: product states before giving up
    # explicit: system transitions (successors computed) before giving up, None: no limit;
    # ``auto`` sets it, since 2^K volatile choices per tick cost time without many states
    max_transitions: int | None = None
    time_limit: float | None = None       # seconds for the whole check
    # explicit: recompute a short lasso once a violation is found (the repair's loop, which
    # only needs some counterexample, turns it off on large products)
    short_counterexample: bool = True
    # Called now and then with what the engine is doing ("bmc: no lasso up to bound 12"), for
    # a status line; not part of the question, so not compared or hashed.
    progress: Callable[[str], None] | None = field(default=None, compare=False, repr=False)
