"""Synthesis end to end: every bundled mission solved, each answer confirmed by Spin; the CLI."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pytest

from smtbt.cli import main
from smtbt.mission_loader import load_mission
from smtbt.search.mcts import SearchOptions
from smtbt.search.synthesis import synthesize
from smtbt.compiler import compile_system
from smtbt.tree import holes
from smtbt.verify import Verdict, check
from smtbt.verify.lasso import confirm

try:
    from spin_oracle import spin_available, spin_verdicts
except ImportError:  # pragma: no cover - the oracle is written concurrently
    spin_available = None


@pytest.mark.slow
@pytest.mark.spin
@pytest.mark.parametrize("name", ["charge", "patrol1", "patrol2", "pickup", "alarm"])
def test_each_mission_is_solved_and_spin_agrees(name):
    m = load_mission(name)
    r = synthesize(m, SearchOptions(seed=1, time_limit=60))
    assert r.found, r.reason
    assert r.tree is not None and not holes(r.tree)
    assert r.reverified.get("explicit") == "holds"
    assert "violated" not in r.reverified.values()
    system = compile_system(m, r.tree)
    assert check(system, m.spec).verdict is Verdict.HOLDS
    if spin_available is not None and spin_available():
        assert spin_verdicts(system, {"p": m.spec}) == {"p": True}
    st = r.stats
    assert st.verified <= st.generated and st.calls >= st.verified
    assert st.pruned == st.pruned_determined + st.pruned_refuted + st.pruned_structure


def test_paper_profile_and_ablation_options_still_search():
    m = load_mission("charge")
    paper = SearchOptions(seed=2, values="paper", width=None, progress=0.0, penalty=None,
                          inline=False, time_limit=30)
    r = synthesize(m, paper, check_answer=False)
    assert r.found and r.stats.verified > 0
    bare = SearchOptions(seed=1, refute=False, static=False, transposition=False,
                         stutter=False, time_limit=30)
    r2 = synthesize(m, bare, check_answer=False)
    assert r2.found and r2.stats.pruned_refuted == 0 and r2.stats.cache_hits == 0


def test_no_answer_in_a_tiny_space_is_exit_status_1(capsys):
    assert main(["synth", "alarm", "--max-leaves", "2", "--seed", "1"]) == 1
    out = capsys.readouterr().out
    assert "no tree found for alarm: search space exhausted" in out
    assert "satisfies the spec: try --max-leaves" in out
    assert "best candidate" in out


def test_cli_json_and_out_file(tmp_path, capsys):
    out_file = tmp_path / "charge.bt"
    assert main(["synth", "charge", "--json", "--seed", "1", "--out", str(out_file)]) == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("tree", "found", "seconds", "candidates", "verified", "pruned"):
        assert key in d
    assert d["found"] is True and d["mission"] == "charge"
    assert d["reverified"]["explicit"] == "holds"
    assert out_file.read_text().strip() == d["tree"]
    m = load_mission("charge")
    from smtbt.syntax.bt import parse_tree
    assert check(compile_system(m, parse_tree(d["tree"])), m.spec).verdict is Verdict.HOLDS


def test_cli_bad_input_is_status_2(capsys):
    assert main(["synth", "nosuchmission"]) == 2
    assert "no mission file" in capsys.readouterr().err


@pytest.mark.slow
def test_ctrl_c_reports_what_was_found_so_far(tmp_path):
    # A space without an answer, so the search is still running when SIGINT arrives (a spec
    # smtbt.search.impossible does not see through: F DoTaskA_s is, DoTaskA needing Alarm).
    p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "synth", "alarm", "--spec",
                          "F GotoA_s & G !GotoA_s", "--max-leaves", "9", "--time-limit",
                          "60"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(3)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 1, err
    assert "no tree found for alarm: interrupted" in out
    assert "candidates" in out


def test_counterexample_of_a_refuted_candidate_is_a_real_run():
    # The hole-avoiding counterexample the search relies on is a run of the candidate.
    from smtbt.syntax.bt import parse_tree
    from smtbt.verify import Options
    m = load_mission("charge")
    s = compile_system(m, parse_tree("(? (-> LowBattery <Root>) AtDestinationPos)"))
    r = check(s, m.spec, "explicit", Options(avoid=frozenset({"unknown"})))
    assert r.verdict is Verdict.VIOLATED
    assert "unknown" not in sum(r.counterexample.events(), [])
    confirm(s, m.spec, r.counterexample)     # raises unless it is a violating run


@pytest.mark.parametrize("which,engines", [("explicit", ["explicit"]), ("symbolic", ["symbolic"]),
                                           ("none", []), ("both", ["explicit", "symbolic"])])
def test_reverify_choice(which, engines, capsys):
    import json

    from smtbt.cli import main
    assert main(["synth", "charge", "--reverify", which, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert sorted(out["reverified"]) == engines
    assert out["proved_by"] == [e for e in engines if out["reverified"][e] == "holds"]
