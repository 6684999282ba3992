"""Counts are exact and cost bits, not values (issue 21): RecoveryNode and RetryUntilSuccessful
with 10^3 .. 10^8 retries, and two nested RecoveryNodes of 10^8, are decided by the symbolic
engine and by ``auto`` with the verdict of the exact model at 2 and 3 retries (the explicit
engine's, the reference); the CLI does it within 10 s wall and 1 GiB.

Not decided: a spec violated only by runs that use up the count (``F root_s`` under
RetryUntilSuccessful: every failure is retried), whose shortest lasso has about 2N events; BMC
cannot reach it at N = 10^8, and the engines say UNKNOWN, never the wrong verdict."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from functools import lru_cache

import pytest

import counters_family as F
from smtbt.compiler import compile_system
from smtbt.spec import parse_spec
from smtbt.verify import Options, Verdict, check

MISSION = F.mission()
LARGE = [("recovery", 10 ** 3), ("recovery", 10 ** 6), ("recovery", 10 ** 8),
         ("nested", 10 ** 8), ("retry", 10 ** 8)]


@lru_cache(maxsize=None)
def _reference(kind: str, spec: str) -> tuple[Verdict, bool]:
    """The explicit engine's verdict at 2 and 3 retries (they agree), and whether the
    shortest counterexample grows with the count (it uses the count up)."""
    got = [check(compile_system(MISSION, F.tree(kind, n, MISSION)), parse_spec(spec, MISSION),
                 "explicit") for n in (2, 3)]
    assert got[0].verdict is got[1].verdict, (kind, spec)
    sizes = [len(r.counterexample.prefix) + len(r.counterexample.loop)
             for r in got if r.counterexample is not None]
    return got[0].verdict, len(set(sizes)) > 1


def _exact(kind: str, spec: str) -> Verdict:
    return _reference(kind, spec)[0]


def test_the_specs_say_something():
    """Both verdicts occur, and the retry tree differs from the recovery on the last spec."""
    assert {_exact("recovery", s) for s in F.SPECS} == {Verdict.HOLDS, Verdict.VIOLATED}
    last = F.SPECS[-1]
    assert (_exact("recovery", last), _exact("retry", last)) == (Verdict.HOLDS,
                                                                  Verdict.VIOLATED)


@pytest.mark.slow
@pytest.mark.parametrize("kind,n", LARGE)
def test_symbolic_decides_large_counts_as_the_exact_model(kind, n):
    system = compile_system(MISSION, F.tree(kind, n, MISSION))
    assert max(v.size for v in system.variables) == n + 1       # exact: no abstraction
    for spec in F.SPECS:
        want, deep = _reference(kind, spec)
        t0 = time.perf_counter()
        r = check(system, parse_spec(spec, MISSION), "symbolic",
                  Options(time_limit=1 if deep and n > 1000 else 10))
        if deep and n > 1000:
            assert r.verdict in (want, Verdict.UNKNOWN), spec      # never the wrong one
            continue
        assert r.verdict is want, (spec, r.reason)
        assert time.perf_counter() - t0 < 10


def test_only_the_retry_tree_has_counterexamples_that_use_the_count_up():
    deep = {(k, s) for k in F.KINDS for s in F.SPECS if _reference(k, s)[1]}
    assert deep == {("retry", "G (A_s -> F root_s)"), ("retry", "F A_s -> F root_s"),
                    ("retry", "F root_s")}


@pytest.mark.parametrize("kind,n", [("recovery", 10 ** 6), ("nested", 10 ** 8)])
def test_auto_goes_symbolic_at_once(kind, n):
    system = compile_system(MISSION, F.tree(kind, n, MISSION))
    for spec in F.SPECS[:4]:
        r = check(system, parse_spec(spec, MISSION), "auto", Options(time_limit=10))
        assert r.verdict is _exact(kind, spec), (spec, r.reason)
        assert r.seconds < 5, r.stats["auto"]


@pytest.mark.parametrize("engine", ["symbolic", "auto"])
def test_the_cli_decides_two_nested_recoveries_of_1e8(tmp_path, engine):
    """What the issue must show, end to end: 10 s wall, 1 GiB, the exact verdict."""
    mission = tmp_path / "counters.toml"
    mission.write_text(F.MISSION_TEXT)
    tree = tmp_path / "nested.xml"
    tree.write_text(F.xml("nested", 10 ** 8))
    for spec in ("F (root_s | root_f)", "G !A_s"):
        out, err = tmp_path / "out", tmp_path / "err"
        t0 = time.perf_counter()
        with out.open("w") as o, err.open("w") as e:
            # 1 GiB as smtbt's own limit: the rusage of a child counts the memory of the
            # (large, forked) test process before its exec, so it cannot say this
            p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "check", str(mission),
                                  "--bt", f"@{tree}", "--spec", spec, "--engine", engine,
                                  "--time-limit", "9", "--max-memory", "1G", "--json"],
                                 stdout=o, stderr=e)
            p.wait()
        wall = time.perf_counter() - t0
        data = json.loads(out.read_text())
        want = _exact("nested", spec)
        assert data["verdict"] == want.value and p.returncode == (
            0 if want is Verdict.HOLDS else 1), err.read_text()
        assert wall < 10
