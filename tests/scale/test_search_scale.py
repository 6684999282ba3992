"""Synthesis at scale (issue 12): iterative deepening gives smallest answers and says when a
bound is too small; the portfolio's winning seed reproduces alone; the families of
``scripts/bench_scale.py`` are solved for small K and Spin confirms every answer."""

from __future__ import annotations

import json
import random
import signal
import subprocess
import sys
import time

import pytest

from smtbt import logic as L
from smtbt.cli import main
from smtbt.mission_loader import load_mission
from smtbt.search.mcts import SearchOptions
from smtbt.search.prune import missing_nodes, required_nodes
from smtbt.search.synthesis import synthesize
from smtbt.spec import parse_spec
from smtbt.compiler import compile_system
from smtbt.tree import leaves, to_text
from smtbt.verify import Verdict, check

import bench_scripts
from randgen import random_spec, random_tree
from spin_oracle import spin_available, spin_verdicts

B = bench_scripts.load("bench_scale")


def size(tree) -> int:
    return len(list(leaves(tree)))


def smallest_by_enumeration(m, formula, limit: int) -> int | None:
    """The leaves of the first tree, in size order, that the explicit engine proves."""
    memo: dict = {}
    for n in range(1, limit + 1):
        for t in B.enumerate_trees(m, n, memo):
            if check(compile_system(m, t), formula).verdict is Verdict.HOLDS:
                return n
    return None


# -- the families ----------------------------------------------------------------------------
SMALL = [("patrol", 2), ("patrol", 3), ("patrol-order", 3), ("charge-patrol", 1),
         ("charge-patrol", 2), ("useless", 2), ("objects", 1)]


@pytest.mark.slow
@pytest.mark.spin
@pytest.mark.parametrize("family,k", SMALL)
def test_family_answers_are_confirmed_by_spin(family, k):
    m = B.mission(family, k)
    r = synthesize(m, SearchOptions(seed=1, time_limit=120, max_leaves=B.bound(family, k)),
                   reverify_with="explicit")
    assert r.found, r.reason
    assert size(r.tree) <= B.FAMILIES[family].size(k)
    system = compile_system(m, r.tree)
    if not spin_available():
        pytest.skip("spin or gcc is not installed")
    assert spin_verdicts(system, {"p": m.spec}) == {"p": True}, to_text(r.tree)


def test_families_are_the_bundled_missions_at_k_3_and_1():
    """patrol K=3 is patrol1's spec, patrol-order K=3 patrol2's, objects K=1 pickup's (up to
    the names): the families generalise the paper's missions."""
    assert len(B.mission("patrol", 3).spec_text.split("&")) == 3
    p2 = load_mission("patrol2")
    order = B.mission("patrol-order", 3)
    rename = {"GotoA": "GotoP1", "GotoB": "GotoP2", "GotoC": "GotoP3"}
    text = p2.spec_text
    for a, b in rename.items():
        text = text.replace(a, b)
    assert parse_spec(text, order) == order.spec
    assert B.mission("objects", 1).spec_text.replace("1", "") == \
        load_mission("pickup").spec_text


# -- iterative deepening: smallest answers -----------------------------------------------------
CASES = [("charge", None), ("patrol1", None), ("pickup", None),
         ("pickup", "F Place_s"), ("patrol1", "G F GotoA_s & G F GotoB_s"),
         ("charge", "G F GotoDestination_s | G F GotoRechargingPos_s")]


@pytest.mark.slow
@pytest.mark.parametrize("name,spec", CASES)
def test_deepening_answers_are_as_small_as_enumeration_finds(name, spec):
    m = load_mission(name)
    f = parse_spec(spec, m) if spec else m.spec
    want = smallest_by_enumeration(m, f, 4)
    assert want is not None
    for seed in (1, 2):
        r = synthesize(m, SearchOptions(seed=seed, time_limit=60), f, check_answer=False)
        assert r.found and size(r.tree) == want, (seed, to_text(r.tree))
        assert r.bound["proved_up_to"] == want - 1
        assert check(compile_system(m, r.tree), f).verdict is Verdict.HOLDS


@pytest.mark.slow
def test_without_deepening_answers_need_not_be_smallest():
    """The door of the issue: the search without deepening may stop at a larger tree."""
    m = load_mission("pickup")
    sizes = set()
    for seed in range(1, 6):
        r = synthesize(m, SearchOptions(seed=seed, deepen=False, max_leaves=6),
                       L.Finally(L.Atom("Place_s")), check_answer=False)
        sizes.add(size(r.tree))
    deep = synthesize(m, SearchOptions(seed=1), L.Finally(L.Atom("Place_s")),
                      check_answer=False)
    assert size(deep.tree) == min(sizes) == smallest_by_enumeration(m, L.Finally(
        L.Atom("Place_s")), 4)


def test_exhausted_space_gives_the_hint_and_status_1(capsys):
    assert main(["synth", "pickup", "--max-leaves", "3", "--json"]) == 1
    d = json.loads(capsys.readouterr().out)
    assert d["reason"] == "exhausted" and d["bound"]["proved_up_to"] == 3
    assert main(["synth", "pickup", "--max-leaves", "3"]) == 1
    out = capsys.readouterr().out
    assert "no tree of at most 3 leaves satisfies the spec: try --max-leaves 4" in out


def test_found_answer_says_it_is_smallest(capsys):
    assert main(["synth", "pickup"]) == 0
    out = capsys.readouterr().out
    assert "smallest: no tree of at most 3 leaves satisfies the spec" in out


def test_a_level_not_searched_through_is_said_not_silent(capsys):
    """A too-small time for the level of the answer: the sizes proved, and that the next
    level was not finished (never a bare "time")."""
    m = B.mission("objects", 2)   # without the rules that find its answer at once
    r = synthesize(m, SearchOptions(seed=1, max_candidates=400, max_leaves=7, macros=False,
                                    symmetry=False, prefixes=False), check_answer=False)
    assert not r.found and r.reason == "limit"
    assert r.bound["proved_up_to"] == 5 and r.bound["level"] == 6
    from smtbt.commands.synth import _text
    text = _text("objects-2", r)
    assert "no tree of at most 5 leaves satisfies the spec" in text
    assert "the trees of 6 leaves were not all looked at" in text


def test_backchaining_needs_what_enables_the_goals():
    m = B.mission("objects", 2)
    req = required_nodes(m.spec, m)
    assert {"GotoA"} in req and {"GotoB"} in req     # Pickup needs AtA, Place needs AtB
    c = B.mission("charge-patrol", 2)
    # "F G !LowBattery -> G F GotoP1_s": the environment can keep the battery fine
    assert set(map(frozenset, [{"Recharge"}, {"GotoP1"}, {"GotoP2"}])) <= set(
        required_nodes(c.spec, c))


@pytest.mark.parametrize("family,k", [("objects", 2), ("charge-patrol", 2), ("useless", 2)])
def test_backchained_cover_rule_only_rejects_violating_trees(family, k):
    m = B.mission(family, k)
    rng = random.Random(3)
    rejected = 0
    for i in range(150):
        t = random_tree(rng, m, 6, holes=False)
        f = m.spec if i % 2 else random_spec(rng, m, t)
        if missing_nodes(t, required_nodes(f, m)) > 0:
            rejected += 1
            assert check(compile_system(m, t), f).verdict is Verdict.VIOLATED, \
                (to_text(t), L.to_text(f))
    assert rejected > 20


# -- the portfolio -------------------------------------------------------------------------------
@pytest.mark.slow
def test_portfolio_winner_reproduces_alone():
    m = B.mission("useless", 4)
    o = SearchOptions(seed=3, time_limit=120, max_leaves=5)
    r = synthesize(m, o, jobs=2, check_answer=False)
    assert r.found and r.seed in (3, 4)
    assert sorted(x["seed"] for x in r.portfolio) == [3, 4]
    alone = synthesize(m, SearchOptions(seed=r.seed, time_limit=120, max_leaves=5),
                       check_answer=False)
    assert to_text(alone.tree) == to_text(r.tree)
    assert alone.stats.verified == r.stats.verified       # the winner's own counters


@pytest.mark.slow
def test_portfolio_cli_names_the_seed_and_refuses_checkpoints(tmp_path):
    run = lambda *a: subprocess.run([sys.executable, "-m", "smtbt.cli", "synth", *a],  # noqa: E731
                                    capture_output=True, text=True, timeout=120)
    p = run("charge", "--jobs", "2", "--json", "--reverify", "explicit")
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["seed"] in (1, 2) and len(d["portfolio"]) == 2 and d["found"]
    p = run("charge", "--jobs", "2")
    assert "won (alone: --seed" in p.stdout
    bad = run("charge", "--jobs", "2", "--checkpoint", str(tmp_path / "c.ck"))
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1
    assert "--jobs 1" in bad.stderr
    bad = run("charge", "--jobs", "100")
    assert bad.returncode == 2 and "--jobs" in bad.stderr


@pytest.mark.slow
def test_portfolio_ctrl_c_stops_every_search_and_keeps_the_best():
    # a spec without an answer that the impossible-goal notice does not answer at once
    p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "synth", "alarm", "--spec",
                          "F GotoA_s & G !GotoA_s", "--max-leaves", "9", "--time-limit",
                          "120", "--jobs", "2"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    time.sleep(6)
    t0 = time.time()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 1, err
    assert time.time() - t0 < 30
    assert "no tree found for alarm: interrupted" in out
    assert "best candidate" in out and "portfolio of 2 searches" in out
