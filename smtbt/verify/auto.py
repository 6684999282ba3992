"""The default engine: explicit within a budget of states and transitions, symbolic beyond.

On the small and medium systems of behavior trees the explicit engine decides in milliseconds
where a Z3 proof takes a second or more; where the state space outgrows the budget, the
symbolic engine (BMC, k-induction, SCC induction) gets the rest of the time, and if it cannot
decide either, the explicit engine goes on with the caller's full state limit. The result is
the deciding engine's (its ``engine`` field names it); ``stats["auto"]`` lists the attempts.

Counts whose ranges multiply past :data:`WIDE_BUDGET` (``RecoveryNode number_of_retries="1e6"``,
two nested ones of 1000) make a state space the explicit engine can rarely finish but the
symbolic one encodes in a few bits: the first explicit attempt then gets only
:data:`WIDE_BUDGET` states, enough for a tree that never advances its counts far, and the
symbolic engine gets the time; on a system of more than :data:`BIG_ENCODING` transitions,
whose Z3 encoding alone takes seconds, only half of it, the explicit engine's second attempt
the rest: trees whose many small counts multiply past the bound but whose reachable states are
few for the explicit engine (elsabot's bt_ball_picker1: 143,845 states, 5 s) were unknown when
the symbolic engine, unable to encode their 27,160 transitions in time, took all of it. Only
variables of more than :data:`COUNT` values are counted (not the flags and child indices,
which the explicit engine handles well).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

from .. import logic as L
from ..system import System
from . import explicit
from .result import Options, Result, Verdict

ENGINE = "auto"
BUDGET = 200_000         # reachable/product states the first explicit attempt may build
TRANSITIONS = 2_000_000  # ... and system transitions computed (5 s on sensors-12)
WIDE_BUDGET = 10_000     # ... when the counts' ranges multiply past this
COUNT = 8                # a variable of more values is a count (RecoveryNode's retries)
BIG_ENCODING = 5_000     # transitions: past this the symbolic engine gets half the time


def check(system: System, formula: L.Formula, options: Options = Options()) -> Result:
    t0 = time.perf_counter()
    deadline = t0 + options.time_limit if options.time_limit else None
    attempts: list[str] = []

    def left() -> float | None:
        return None if deadline is None else max(0.0, deadline - time.perf_counter())

    def done(r: Result) -> Result:
        attempts.append(f"{r.engine}: {r.verdict.value}" + (f" ({r.reason})" if r.reason else ""))
        r.stats["auto"] = list(attempts)
        r.seconds = time.perf_counter() - t0
        return r

    if not system.listed:            # too many start valuations to list: symbolic only
        from . import symbolic
        return done(symbolic.check(system, formula, replace(options, time_limit=left())))
    wide = math.prod(v.size for v in system.variables if v.size > COUNT) > WIDE_BUDGET
    budget = min(WIDE_BUDGET if wide else BUDGET, options.max_states)
    r = explicit.check(system, formula, replace(options, max_states=budget,
                                                max_transitions=TRANSITIONS))
    limit = r.stats.get("limit")
    if r.verdict is not Verdict.UNKNOWN or limit not in ("states", "transitions"):
        return done(r)
    attempts.append(f"explicit: {r.reason}")
    from . import symbolic           # Z3 only when it is needed
    share = left()
    if wide and share is not None and len(system.transitions) > BIG_ENCODING:
        share /= 2                   # the symbolic engine's encoding is slow: keep half
    r = symbolic.check(system, formula, replace(options, time_limit=share))
    if r.verdict is not Verdict.UNKNOWN or left() == 0.0 or (
            limit == "states" and budget >= options.max_states):    # the same limit again
        return done(r)
    attempts.append(f"symbolic: unknown ({r.reason})")
    return done(explicit.check(system, formula, replace(options, time_limit=left())))
