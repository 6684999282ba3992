"""The default engine ``auto``: explicit within a state budget, symbolic beyond it."""

from __future__ import annotations

from dataclasses import replace

from catalog import compiled
from smtbt.spec import parse_spec
from smtbt.verify import Options, Verdict, auto, check


def test_small_systems_are_decided_by_the_explicit_engine():
    m, system = compiled("pickup", "(-> GotoA Pickup GotoB Place)")
    r = check(system, m.spec, "auto")
    assert r.engine == "explicit" and r.verdict is Verdict.HOLDS
    assert r.stats["auto"] == ["explicit: holds"]


def test_beyond_the_budget_the_symbolic_engine_decides(monkeypatch):
    m, system = compiled("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    monkeypatch.setattr(auto, "BUDGET", 5)          # every system is "large" now
    held = check(system, m.spec, "auto")
    assert held.engine == "symbolic" and held.verdict is Verdict.HOLDS
    assert held.stats["auto"][0] == "explicit: beyond 5 states"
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
    assert "(explicit, product" in capsys.readouterr().out
