"""Limits are honoured within about a second and reported as such, never as "holds" (issue 6).

The hard case is a generated mission with many volatile conditions: every tick may set each
of them either way, so a state has 2^n successors and neither engine can finish."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest

from smtbt.mission_loader import load_mission, parse_mission
from smtbt.search import mcts
from smtbt.search import deepen as synth_module
from smtbt.search.mcts import SearchOptions
from smtbt.search.evaluation import LIMITED, Evaluation, Settings, evaluate
from smtbt.search.synthesis import synthesize
from smtbt.syntax.bt import parse_tree
from smtbt.tree import to_text
from smtbt.verify import BASE_ENGINES, Options, Verdict, get_engine
from smtbt.compiler import compile_system

SLACK = 1.0            # "within a second"
STARTUP = 1.0          # a fresh interpreter importing smtbt (and z3), on a loaded machine


def wide(n: int) -> tuple[str, str]:
    conds = [f"C{i}" for i in range(n)]
    names = ", ".join(f'"{c}"' for c in conds)
    lines = ['semantics = "paper"', f'name = "wide{n}"', f"conditions = [{names}]", f"volatile = [{names}]",
             'spec = "G F A0_s & G F A1_s & G F A2_s"', "running_bound = 2"]
    for i in range(n):
        lines += [f"[actions.A{i}]", f'on_running = ["!C{(i + 1) % n}"]']
    tree = "(-> " + " ".join(f"(? C{i} A{i})" for i in range(n)) + ")"
    return "\n".join(lines) + "\n", tree


@pytest.fixture(scope="module")
def hard(tmp_path_factory) -> tuple[Path, str]:
    d = tmp_path_factory.mktemp("wide")
    text, tree = wide(18)
    (d / "wide18.toml").write_text(text)
    return d / "wide18.toml", tree


def smtbt(*args: str, timeout: float = 60) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", *args], capture_output=True,
                       text=True, timeout=timeout)
    return p, time.monotonic() - t0


@pytest.mark.parametrize("engine", BASE_ENGINES)
def test_check_time_limit(hard, engine: str) -> None:
    mission, tree = hard
    p, wall = smtbt("check", str(mission), "--bt", tree, "--engine", engine,
                    "--time-limit", "1", "--json")
    assert p.returncode == 4, p.stderr
    out = json.loads(p.stdout)
    assert out["verdict"] == "unknown" and "time limit" in out["reason"]
    assert out["seconds"] < 1 + SLACK
    assert wall < 1 + SLACK + STARTUP


@pytest.mark.parametrize("engine", BASE_ENGINES)
def test_ctrl_c_stops_a_check_and_says_where_it_was(hard, engine: str) -> None:
    mission, tree = hard
    p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "check", str(mission), "--bt", tree,
                          "--engine", engine], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True,  # a shell may start us with SIGINT ignored: undo that
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(STARTUP + 1.5)   # past the imports: the engine is at work
    p.send_signal(signal.SIGINT)
    t0 = time.monotonic()
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130, err
    assert time.monotonic() - t0 < SLACK
    assert err.count("\n") == 1 and "Traceback" not in err
    # the engine's progress in words (issue 20: not "bmc: no lasso up to bound 12")
    said = r"\d+ states (of the tree )?explored" if engine == "explicit" else \
        r"(no counterexample of up to \d+ steps|looking for a proof)"
    assert re.match(rf"smtbt: interrupted after [\d.]+ s while checking with the {engine} "
                    rf"engine: {said}", err), err


@pytest.mark.slow          # 6 s: two engines on wide18 for a few seconds each
def test_engines_report_progress(hard) -> None:
    mission, tree = hard
    m = parse_mission(mission.read_text(), str(mission))
    system = compile_system(m, parse_tree(tree))
    for engine, expected in (("explicit", "reachable states"), ("symbolic", "bmc: no lasso")):
        said: list[str] = []
        r = get_engine(engine)(system, m.spec, Options(time_limit=3, progress=said.append))
        assert r.verdict is Verdict.UNKNOWN and any(expected in x for x in said), (engine, said)


def test_check_max_states(hard) -> None:
    mission, tree = hard
    p, wall = smtbt("check", str(mission), "--bt", tree, "--engine", "explicit",
                    "--max-states", "5000", "--json")
    assert p.returncode == 4, p.stderr
    out = json.loads(p.stdout)
    assert out["verdict"] == "unknown" and "--max-states" in out["reason"]
    assert wall < SLACK + STARTUP


def test_check_solver_timeout_is_unknown_not_a_verdict(hard) -> None:
    mission, tree = hard
    # (a whole-check limit far above what the first query needs: at 5 s a loaded machine
    # reached it before the solver's first answer, and the reason was the time limit)
    p, wall = smtbt("check", str(mission), "--bt", tree, "--engine", "symbolic",
                    "--solver-timeout", "0.001", "--time-limit", "30", "--json")
    assert p.returncode == 4, p.stderr
    out = json.loads(p.stdout)
    assert out["verdict"] == "unknown" and "solver returned unknown" in out["reason"]


def test_engines_stop_at_the_deadline_in_process(hard) -> None:
    mission, tree = hard
    m = parse_mission(mission.read_text(), str(mission))
    system = compile_system(m, parse_tree(tree))
    for engine in BASE_ENGINES:
        t0 = time.perf_counter()
        r = get_engine(engine)(system, m.spec, Options(time_limit=0.5))
        assert r.verdict is Verdict.UNKNOWN, engine
        # In the whole suite's long-lived process (Z3's context after a thousand tests) the
        # symbolic engine overran by up to 1.3 s, never alone (1.7 s); a fresh process is held
        # to SLACK by the CLI tests above. Investigating the long-lived case is open.
        slack = SLACK if engine == "explicit" else 2 * SLACK
        took = time.perf_counter() - t0
        assert took < 0.5 + slack, (engine, took, r.method, r.reason, r.stats)


def test_synth_time_limit_with_expensive_calls(hard) -> None:
    """Every candidate of this search is expensive: the spec needs ten of the 18 actions
    (the cover rule starts deepening at 10 leaves), over 18 volatile conditions. The search
    still stops on time. (The mission's own spec now has a 3-leaf answer that deepening finds
    at once, in cheap calls.)"""
    mission, _ = hard
    spec = " & ".join(f"G F A{i}_s" for i in range(10))
    p, wall = smtbt("synth", str(mission), "--spec", spec, "--time-limit", "1", "--json")
    out = json.loads(p.stdout)
    if p.returncode == 4:   # a loaded machine spent the second before the search (issue 21)
        assert out["reason"].startswith("time limit (1 s) reached while") and not out["found"]
    else:
        assert p.returncode == 1, p.stderr
        assert out["reason"] == "time" and not out["found"] and out["tree"] is None
    assert out["seconds"] < 1 + SLACK
    assert wall < 1 + SLACK + STARTUP


def test_synth_time_limit_on_a_long_search() -> None:
    p, wall = smtbt("synth", "alarm", "--values", "paper", "--time-limit", "1", "--json")
    out = json.loads(p.stdout)
    # --time-limit counts from the command's start (issue 21): the search gets what is left,
    # and on a loaded machine nothing may be left after the imports (exit 4, the phase named)
    if p.returncode == 4:
        assert out["reason"].startswith("time limit (1 s) reached while") and not out["found"]
    else:
        assert p.returncode == 1, p.stderr
        assert out["reason"] == "time" and not out["found"]
        assert 0 < out["search_seconds"] < 1 + SLACK
    assert wall < 1 + SLACK + STARTUP


def test_synth_max_candidates() -> None:
    p, _ = smtbt("synth", "alarm", "--max-candidates", "30", "--json")
    assert p.returncode == 1, p.stderr
    out = json.loads(p.stdout)
    assert out["reason"] == "limit" and not out["found"]
    # Stops at the first iteration boundary at or past the limit.
    assert 30 <= out["candidates"] < 30 + 40
    p2, _ = smtbt("synth", "alarm", "--max-candidates", "30")
    assert p2.returncode == 1 and "candidate limit reached" in p2.stdout


def test_synth_max_states_reaches_the_engine(hard) -> None:
    """With a small --max-states the explicit engine says unknown at once: nothing is pruned
    or answered on an unknown, and the run ends at the candidate limit, not by time."""
    mission, _ = hard
    # 100: the macro (-> A0 (-> A1 A2)) holds with fewer than 1000 states
    p, wall = smtbt("synth", str(mission), "--max-states", "100", "--max-candidates", "200",
                    "--time-limit", "30", "--json")
    assert p.returncode == 1, p.stderr
    out = json.loads(p.stdout)
    assert out["reason"] in ("limit", "exhausted") and not out["found"]
    assert out["calls"] > 0 and out["stats"]["pruned_determined"] == 0
    assert wall < 20


def test_evaluate_out_of_time_is_limited_not_a_value() -> None:
    m = load_mission("pickup")
    s = Settings(m, m.spec)
    t = parse_tree("(-> GotoA <Root>)")
    assert evaluate(t, None, None, s, 0.0).kind == LIMITED
    assert evaluate(t, None, None, s, 30.0).kind != LIMITED


@pytest.mark.slow
def test_an_iteration_cut_by_time_is_not_applied(monkeypatch, tmp_path: Path) -> None:
    """The 5th batch comes back out of time: that run stops ("time") and its checkpoint,
    resumed, ends exactly where an uninterrupted run ends."""
    o = SearchOptions(seed=2)
    whole = synthesize(load_mission("alarm"), o, check_answer=False)
    real = mcts.Evaluator

    class Flaky(real):
        calls = 0

        def map(self, items, time_limit=None):
            Flaky.calls += 1
            if Flaky.calls == 5:
                return [Evaluation(LIMITED, float("-inf"), (), 0, 0.0) for _ in items]
            return super().map(items, time_limit)

    f = tmp_path / "cut.ck"
    monkeypatch.setattr(mcts, "Evaluator", Flaky)
    monkeypatch.setattr(synth_module, "Evaluator", Flaky)   # the deepening levels share one
    cut = synthesize(load_mission("alarm"), o, check_answer=False, checkpoint=f)
    monkeypatch.setattr(mcts, "Evaluator", real)
    monkeypatch.setattr(synth_module, "Evaluator", real)
    assert cut.reason == "time" and not cut.found
    done = synthesize(load_mission("alarm"), replace(o, time_limit=30), check_answer=False,
                      resume=f)
    a, b = done.stats.as_dict(), whole.stats.as_dict()
    a.pop("verifier_seconds"), b.pop("verifier_seconds")
    assert (to_text(done.tree), a) == (to_text(whole.tree), b)


def test_ctrl_c_inside_a_z3_call_is_an_interrupt(monkeypatch, capsys) -> None:
    """SIGINT while ctypes converts a Z3 call's arguments surfaces as ctypes.ArgumentError
    ("argument 3: KeyboardInterrupt: "), found once by CI timing: it is Ctrl-C, exit 130."""
    import ctypes

    import smtbt.commands.check as check_cmd
    import smtbt.commands.compare as compare_cmd
    from smtbt.cli import main

    def interrupted(*a, **k):
        raise ctypes.ArgumentError("argument 3: <class 'KeyboardInterrupt'>: ")
    for module in (check_cmd, compare_cmd):
        monkeypatch.setattr(module, "check", interrupted)
    for command in ("check", "compare"):
        code = main([command, "pickup", "--bt", "(-> GotoA Pickup GotoB Place)"])
        err = capsys.readouterr().err
        assert code == 130 and err.startswith("smtbt: interrupted"), err
    def other(*a, **k):
        raise ctypes.ArgumentError("argument 1: wrong type")
    monkeypatch.setattr(check_cmd, "check", other)
    assert main(["check", "pickup", "--bt", "(-> GotoA)"]) == 2     # not an interrupt
    assert "internal error" in capsys.readouterr().err


def test_a_ctrl_c_python_dropped_is_raised_again_at_the_next_progress_report() -> None:
    """Python drops an exception raised in a finalizer (Z3's ``AstRef.__del__``), so a SIGINT
    landing there would be lost (CI found a check that went on after Ctrl-C). The status line
    notes it and raises it again at the engine's next progress report."""
    import os
    import signal

    from smtbt.commands.signals import StatusLine
    status = StatusLine("check (symbolic)")
    before = signal.getsignal(signal.SIGINT)
    with status.noting_ctrl_c():
        try:                         # what a finalizer does with the KeyboardInterrupt
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.2)
        except KeyboardInterrupt:
            pass
        assert status.noted
        with pytest.raises(KeyboardInterrupt):
            status("bmc: no lasso up to bound 3")
    assert signal.getsignal(signal.SIGINT) is before
