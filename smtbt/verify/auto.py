"""The default engine: explicit within a state budget, symbolic beyond it.

On the small and medium systems of behavior trees the explicit engine decides in milliseconds
where a Z3 proof takes a second or more; where the state space outgrows the budget, the
symbolic engine (BMC, k-induction, SCC induction) gets the rest of the time, and if it cannot
decide either, the explicit engine goes on with the caller's full state limit. The result is
the deciding engine's (its ``engine`` field names it); ``stats["auto"]`` lists the attempts.
"""

from __future__ import annotations

import time
from dataclasses import replace

from .. import logic as L
from ..system import System
from . import explicit
from .result import Options, Result, Verdict

ENGINE = "auto"
BUDGET = 200_000         # reachable/product states the first explicit attempt may build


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

    budget = min(BUDGET, options.max_states)
    r = explicit.check(system, formula, replace(options, max_states=budget))
    if r.verdict is not Verdict.UNKNOWN or r.stats.get("limit") != "states":
        return done(r)
    attempts.append(f"explicit: beyond {budget} states")
    from . import symbolic           # Z3 only when it is needed
    r = symbolic.check(system, formula, replace(options, time_limit=left()))
    if r.verdict is not Verdict.UNKNOWN or budget >= options.max_states or left() == 0.0:
        return done(r)
    attempts.append(f"symbolic: unknown ({r.reason})")
    return done(explicit.check(system, formula, replace(options, time_limit=left())))
