"""The default engine ``auto``: explicit within a budget of states and transitions, symbolic
beyond it."""

from __future__ import annotations

from dataclasses import replace

import pytest

import bench_scripts
from catalog import compiled
from smtbt.spec import parse_spec
from smtbt.verify import Options, Verdict, auto, check


def test_small_systems_are_decided_by_the_explicit_engine():
    m, system = compiled("pickup", "(-> GotoA Pickup GotoB Place)")
    r = check(system, m.spec, "auto")
    assert r.engine == "explicit" and r.verdict is Verdict.HOLDS
    assert r.stats["auto"] == ["explicit: holds"]


@pytest.mark.slow
def test_beyond_the_budget_the_symbolic_engine_decides(monkeypatch):
    m, system = compiled("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    monkeypatch.setattr(auto, "BUDGET", 5)          # every system is "large" now
    held = check(system, m.spec, "auto")
    assert held.engine == "symbolic" and held.verdict is Verdict.HOLDS
    assert held.stats["auto"][0] == "explicit: more than 5 states (--max-states)"
    bad = check(system, parse_spec("G !Place_s", m), "auto")
    assert bad.engine == "symbolic" and bad.verdict is Verdict.VIOLATED
    assert bad.counterexample is not None


def test_when_symbolic_cannot_decide_explicit_goes_on(monkeypatch):
    """The symbolic engine gives up (bound 1, no proof); explicit with the caller's limit."""
    m, system = compiled("pickup", "(-> GotoA Pickup GotoB Place)")
    monkeypatch.setattr(auto, "BUDGET", 5)
    from smtbt.verify import symbolic
    monkeypatch.setattr(symbolic, "check", lambda s, f, o=Options(): replace(
        check(s, f, "explicit", Options(max_states=1)), engine="symbolic"))
    r = check(system, m.spec, "auto")
    assert r.engine == "explicit" and r.verdict is Verdict.HOLDS
    assert [a.split(":")[0] for a in r.stats["auto"]] == ["explicit", "symbolic", "explicit"]


def test_check_defaults_to_auto(capsys):
    from smtbt.cli import main
    assert main(["check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)"]) == 0
    assert "(explicit: all 199 states of the tree checked" in capsys.readouterr().out


@pytest.mark.slow
def test_many_volatile_choices_go_to_the_symbolic_engine(monkeypatch):
    """Few states but 2^K successors each (K volatile sensors, re-chosen every tick): the
    transition budget sends the check to the symbolic engine, which proves it."""
    bench = bench_scripts.load("bench_fairness")
    m, system = bench.sensors(6)                   # 127 states, 64 successors each
    alone = check(system, m.spec, "explicit", Options(max_transitions=1000))
    assert alone.verdict is Verdict.UNKNOWN and alone.stats["limit"] == "transitions"
    assert check(system, m.spec, "explicit").stats["states"] < auto.BUDGET
    monkeypatch.setattr(auto, "TRANSITIONS", 1000)
    m, system = bench.sensors(6)                   # no graph cached on it
    r = check(system, m.spec, "auto")
    assert (r.engine, r.verdict, r.method) == ("symbolic", Verdict.HOLDS, "kliveness")
    assert r.stats["auto"][0] == "explicit: more than 1000 transitions"


def test_past_the_wide_budget_a_big_system_keeps_half_the_time_for_explicit(monkeypatch):
    """Many small counts multiply past WIDE_BUDGET: the symbolic engine gets the time left,
    but only half of it when the system has more than BIG_ENCODING transitions (its Z3
    encoding alone took elsabot's bt_ball_picker1, 27,160 transitions, past 20 s, where the
    explicit engine decides it in 11 s)."""
    m, system = compiled("pickup", "(-> GotoA Pickup GotoB Place)")
    from smtbt.verify import symbolic
    given = []
    monkeypatch.setattr(auto, "WIDE_BUDGET", 1)
    monkeypatch.setattr(auto, "COUNT", 1)           # every variable of 2 values is a count
    monkeypatch.setattr(auto, "BUDGET", 5)
    monkeypatch.setattr(symbolic, "check", lambda s, f, o=Options(): given.append(
        o.time_limit) or replace(check(s, f, "explicit", Options(max_states=1)),
                                 engine="symbolic"))
    for big, share in ((len(system.transitions) + 1, 1.0), (0, 0.5)):
        given.clear()
        monkeypatch.setattr(auto, "BIG_ENCODING", big)
        r = check(system, m.spec, "auto", Options(time_limit=30))
        assert r.engine == "explicit" and r.verdict is Verdict.HOLDS, r.stats
        assert 30 * share * 0.9 < given[0] <= 30 * share, (given, share)
