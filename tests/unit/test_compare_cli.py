"""``smtbt compare``: both engines side by side, and the exit status of the comparison."""

from __future__ import annotations

import json

from smtbt.cli import main
from smtbt.verify import Result, Verdict

PICKUP = "(? Place (-> GotoA (-> Pickup GotoB)))"


def _json(capsys, argv: list[str]) -> tuple[int, dict]:
    code = main(argv + ["--json"])
    return code, json.loads(capsys.readouterr().out)


def test_both_violated(capsys):
    code, out = _json(capsys, ["compare", "pickup", "--bt", PICKUP, "--spec", "G !Place_s"])
    assert code == 1 and out["status"] == 1 and out["agree"]
    ex, sy = out["engines"]["explicit"], out["engines"]["symbolic"]
    assert ex["verdict"] == sy["verdict"] == "violated"
    assert sy["method"] == "bmc" and sy["length"] <= ex["length"]
    assert ex["stats"]["states"] > 0 and sy["stats"]["clauses"] > 0


def test_both_hold(capsys):
    code, out = _json(capsys, ["compare", "pickup", "--bt", "GotoA", "--spec", "G F GotoA_s"])
    assert code == 0
    assert {e["verdict"] for e in out["engines"].values()} == {"holds"}


def test_undecided(capsys):
    """Bound 3 cannot reach the shortest violation (6 events): symbolic is unknown -> 4."""
    code, out = _json(capsys, ["compare", "pickup", "--bt", PICKUP, "--spec", "G !Place_s",
                               "--bound", "3"])
    assert code == 4
    assert out["engines"]["symbolic"]["verdict"] == "unknown"
    assert out["engines"]["explicit"]["verdict"] == "violated"


def test_bad_input(capsys):
    assert main(["compare", "pickup", "--bt", "(? Nothing)"]) == 2
    assert "Nothing" in capsys.readouterr().err


def test_disagreement_is_loud(capsys, monkeypatch):
    from smtbt.commands import compare

    def lying(system, formula, engine, options):
        verdict = Verdict.HOLDS if engine == "symbolic" else Verdict.VIOLATED
        return Result(verdict, engine)

    monkeypatch.setattr(compare, "check", lying)
    assert main(["compare", "pickup", "--bt", "GotoA"]) == 3
    captured = capsys.readouterr()
    assert "DISAGREE" in captured.err
    assert "holds" in captured.out and "violated" in captured.out


def test_text_table(capsys):
    assert main(["compare", "pickup", "--bt", "GotoA", "--spec", "G !GotoA_s"]) == 1
    out = capsys.readouterr().out
    for row in ("verdict", "how", "counterexample", "time", "size"):
        assert row in out
    assert "explicit" in out and "symbolic" in out and "variables" in out
    # the method's names, the automaton's and the product's states: --verbose (and --json)
    assert "bmc" not in out and "automaton" not in out and "product" not in out
    assert main(["compare", "pickup", "--bt", "GotoA", "--spec", "G !GotoA_s", "-v"]) == 1
    out = capsys.readouterr().out
    assert "method" in out and "bmc" in out and "automaton states" in out
