"""Suite-wide fixtures and the tiers: what one test module leaves in the process must not slow
the next, and every test is marked with the folder it lives in.

The folder says what a test trusts (STYLE.md, "Tests say what they trust"):

* ``unit/``: our own expectations, written here (hand-checked verdicts, the lasso judge, the
  independent interpreters in this folder);
* ``reference/``: an oracle nobody here wrote: Spin, Spot, the real BehaviorTree.CPP
  (``behaviortreepy``), py_trees running our exports, nav2's own unit tests transcribed;
* ``scale/``: search at scale and other long-running size tests.

``pytest -m unit`` (or ``reference``, ``scale``) then selects a tier by marker as well as by
path, and combines with ``slow`` and ``spin``.
"""

import gc
from pathlib import Path

import pytest

TIERS = ("unit", "reference", "scale")
HERE = Path(__file__).parent


def pytest_collection_modifyitems(config, items):
    """Mark each test with its tier, the first folder below tests/ it lives in."""
    for item in items:
        parts = Path(str(item.path)).relative_to(HERE).parts
        if len(parts) > 1 and parts[0] in TIERS:
            item.add_marker(getattr(pytest.mark, parts[0]))


@pytest.fixture(autouse=True, scope="module")
def _forget_solver_sessions():
    """The incremental symbolic engine keeps Z3 sessions alive between calls (that is its
    point). Across test modules they only hold memory, and a full garbage collection over
    their objects in the middle of a timing test made it overrun its deadline; so each module
    ends by dropping them and collecting (only then: a full collection over the heap a long
    session builds costs seconds)."""
    yield
    from smtbt.verify.symbolic import incremental
    if incremental.reset():
        gc.collect()


def pytest_collection_finish(session):
    """The test process's collector is the command's (:mod:`smtbt.collector`), set once
    collection has imported everything: the tests build the same large acyclic structures,
    cached per seed, and under CPython's default thresholds the collector was a fifth of
    test_nav2_lockstep's CPU (measured with gc.callbacks)."""
    from smtbt import collector
    collector.for_one_run()


@pytest.hookimpl(tryfirst=True)
def pytest_sessionfinish(session):
    """Nothing the tests built is collected any more: pytest's unraisable-exception check ends
    the session with five full collections (``gc_collect_harder``), over a heap a worker has
    grown for ten minutes (16 s of test_nav2_lockstep's 166 s run alone, measured with py-spy).
    Frozen objects are not scanned; garbage made during the tests is still reported by the
    per-test checks, which do not collect."""
    gc.freeze()
