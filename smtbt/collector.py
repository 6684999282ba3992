"""The garbage collector's settings for one command.

A command builds large acyclic structures (systems of tens of thousands of transitions, the
explicit engine's state sets, Z3 terms) that reference counting frees. Under CPython's default
thresholds the collector still walks them again and again as they grow: 15–25 % of an explicit
check of nav2's trees, a fifth of the nav2 lockstep tests. So a command freezes what importing
built (the modules, the grammars, Z3's bindings: never garbage) and collects less often. Only
the ``smtbt`` command and the test processes do this; a program that calls :func:`smtbt.cli.main`
keeps its own settings.
"""

from __future__ import annotations

import gc

# A young-generation collection every 100,000 net allocations (CPython: 700), an older one
# every 20 of those, a full one every 10 older ones (CPython: 10 and 10; a full one still waits
# until the long-lived objects grew by a quarter).
THRESHOLDS = (100_000, 20, 10)


def for_one_run() -> None:
    """Freeze everything alive now out of the collector and collect less often from here on."""
    gc.collect()
    gc.freeze()
    gc.set_threshold(*THRESHOLDS)
