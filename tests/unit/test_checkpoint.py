"""Checkpoint and resume of the synthesis search (issue 6): a resumed search gives the same
tree and the same counters as an uninterrupted one; bad checkpoint files are refused."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest

from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission
from smtbt.search import mcts_checkpoint as ck
from smtbt.search.mcts import Search, SearchOptions
from smtbt.search.deepen import search_grammar
from smtbt.search.synthesis import synthesize
from smtbt.tree import to_text


def outcome(r) -> tuple:
    st = r.stats.as_dict()
    st.pop("verifier_seconds")
    return (to_text(r.tree) if r.tree else None, r.found, st)


# pickup without the macro-productions: with them its answer is found within the first
# candidates, before any checkpoint these tests need is written
P = SearchOptions(seed=1, macros=False)


def run(mission: str, options: SearchOptions, **kw):
    return synthesize(load_mission(mission), options, check_answer=False, **kw)


# the alarm cases are slow (the longest searches; the pickup cases stay in the quick tier)
CASES = [("pickup", SearchOptions(seed=1)),
         pytest.param("alarm", SearchOptions(seed=3), marks=pytest.mark.slow),
         ("pickup", SearchOptions(seed=2, width=None)),
         # the paper's values never find an alarm answer: a candidate cap (not the 60 s
         # time limit, which made the comparison depend on the machine's speed) ends it
         pytest.param("alarm", SearchOptions(seed=1, width=3, values="paper", progress=0.0,
                                             penalty=None, inline=False, max_candidates=3000),
                      marks=pytest.mark.slow)]


@pytest.mark.parametrize("mission,options", CASES)
def test_resume_gives_the_uninterrupted_result(tmp_path: Path, mission: str,
                                               options: SearchOptions) -> None:
    whole = run(mission, options)
    assert whole.found or options.values == "paper"
    n = whole.stats.generated
    f = tmp_path / "run.ck"
    # Interrupted three times (after about a tenth, a third and two thirds of the run),
    # resumed each time from the file, the last time with the run's own options.
    limits = sorted({max(1, n // 10), max(2, n // 3), max(3, 2 * n // 3)})
    first = run(mission, replace(options, max_candidates=limits[0]), checkpoint=f)
    assert first.reason == "limit" and not first.found
    assert json.loads(f.read_text())["format"] == "smtbt-checkpoint"
    for m in limits[1:]:
        part = run(mission, replace(options, max_candidates=m), checkpoint=f, resume=f)
        assert part.reason in ("limit", "found"), part.reason
    last = run(mission, options, checkpoint=f, resume=f)
    assert outcome(last) == outcome(whole)
    assert last.reason == whole.reason


def test_snapshot_restore_snapshot_is_identity(tmp_path: Path) -> None:
    m = load_mission("alarm")
    o = SearchOptions(seed=5, max_candidates=150)
    g = search_grammar(m, o)
    s = Search(m, m.spec, g, o)
    s.run()
    data = ck.snapshot(s, s.elapsed)
    f = tmp_path / "x.ck"
    ck.save(f, data)
    t = Search(m, m.spec, g, o)
    ck.restore(t, ck.load(f), str(f))
    assert ck.snapshot(t, s.elapsed) == data
    assert [p.name for p in tmp_path.iterdir()] == ["x.ck"]      # no temporary file left


def test_limits_and_workers_are_not_part_of_the_identity(tmp_path: Path) -> None:
    f = tmp_path / "a.ck"
    run("pickup", replace(P, max_candidates=40, time_limit=30), checkpoint=f)
    r = run("pickup", replace(P, time_limit=20, jobs=2), resume=f)
    assert r.found


@pytest.fixture(scope="module")
def saved(tmp_path_factory) -> Path:
    f = tmp_path_factory.mktemp("ck") / "pickup.ck"
    run("pickup", replace(P, max_candidates=60), checkpoint=f)
    return f


def _refused(path: Path, mission: str = "pickup", options: SearchOptions = P,
             match: str = "checkpoint") -> None:
    with pytest.raises(ck.CheckpointError, match=match) as e:
        run(mission, options, resume=path)
    assert "\n" not in str(e.value) and str(path) in str(e.value)


def test_foreign_checkpoints_are_refused(saved: Path) -> None:
    _refused(saved, "alarm", match="another mission")
    _refused(saved, options=replace(P, seed=2), match="other options.*seed=1")
    _refused(saved, options=replace(P, max_leaves=4), match="max_leaves")
    m = load_mission("pickup")
    moved = m.with_spec(m.spec)            # same content, another object: accepted
    assert synthesize(moved, P, check_answer=False, resume=saved).found


def test_another_spec_is_refused(saved: Path) -> None:
    from smtbt.spec import parse_spec
    m = load_mission("pickup")
    f = parse_spec("GF GotoA_s", m, "--spec")
    with pytest.raises(ck.CheckpointError, match="another search"):
        synthesize(m, P, f, check_answer=False, resume=saved)


def _mangle(saved: Path, tmp_path: Path, name: str, change) -> Path:
    data = json.loads(saved.read_text())
    change(data)
    p = tmp_path / name
    p.write_text(json.dumps(data))
    return p


def test_corrupt_checkpoints_are_refused(saved: Path, tmp_path: Path) -> None:
    text = saved.read_bytes()
    cases = {
        "truncated": text[: len(text) // 2],
        "empty": b"",
        "garbage": b"\x00\x01 not json",
        "latin1": "{\"format\": \"smtbt-checkpoint\", \"x\": \"\xe9\"}".encode("latin-1"),
        "list": b"[1, 2, 3]",
        "nan": text.replace(b'"elapsed":', b'"elapsed":NaN,"x":'),
    }
    for name, raw in cases.items():
        p = tmp_path / name
        p.write_bytes(raw)
        _refused(p)
    _refused(tmp_path / "missing.ck", match="cannot read")


def test_wrong_format_or_version_is_refused(saved: Path, tmp_path: Path) -> None:
    _refused(_mangle(saved, tmp_path, "v2", lambda d: d.update(version=2)), match="version 2")
    _refused(_mangle(saved, tmp_path, "fmt", lambda d: d.update(format="pickle")),
             match="not a checkpoint")
    _refused(_mangle(saved, tmp_path, "nofp", lambda d: d.pop("nodes")), match="no 'nodes'")


@pytest.mark.parametrize("name,change", [
    ("tree", lambda d: d["nodes"][1].update(tree="(-> (? Bad")),
    ("prod", lambda d: d["nodes"][0]["pending"][0].__setitem__(3, ["Root", 10 ** 6])
     if d["nodes"][0]["pending"] else d["nodes"][1].update(children=[0])),
    ("cycle", lambda d: d["nodes"][1].update(children=[0])),
    ("rng", lambda d: d.update(rng=[3, [1, 2], None])),
    ("stats", lambda d: d["stats"].pop("calls")),
    ("value", lambda d: d["nodes"][1].update(value="lots")),
    ("best", lambda d: d.update(best=10 ** 6)),
    ("todo", lambda d: d.update(todo=["x"])),
])
def test_tampered_state_is_refused(saved: Path, tmp_path: Path, name, change) -> None:
    _refused(_mangle(saved, tmp_path, name, change), match="corrupt checkpoint")


def test_checkpoint_error_is_a_one_line_cli_error(saved: Path, tmp_path: Path) -> None:
    bad = tmp_path / "bad.ck"
    bad.write_bytes(saved.read_bytes()[:100])
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", "synth", "pickup", "--resume",
                        str(bad)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1 and "truncated" in p.stderr and "Traceback" not in p.stderr
    assert issubclass(ck.CheckpointError, SmtbtError)


def test_unwritable_checkpoint_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(ck.CheckpointError, match="cannot write"):
        run("pickup", replace(P, max_candidates=10),
            checkpoint=tmp_path / "no" / "such" / "dir.ck")


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "smtbt.cli", "synth", *args]


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_signal_saves_and_resume_matches_an_uninterrupted_run(tmp_path: Path, sig) -> None:
    """A real process, stopped by SIGTERM (or SIGINT) mid-search (alarm with the paper's values does not
    finish in 10 s), resumed to a candidate limit: the same counters as one run to it."""
    f = tmp_path / "alarm.ck"
    common = ["alarm", "--values", "paper", "--seed", "1", "--json"]
    proc = subprocess.Popen(_cli(*common, "--time-limit", "60", "--checkpoint", str(f),
                                 "--checkpoint-every", "0.2"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 30
        while not f.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert f.exists(), "no checkpoint written"
        time.sleep(0.3)
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 1, err
    first = json.loads(out)
    assert first["reason"] == "interrupted" and not first["found"]
    saved = json.loads(f.read_text())
    assert saved["stats"]["generated"] == first["candidates"]   # the final save, at the stop
    limit = first["candidates"] + 500
    resumed = subprocess.run(_cli(*common, "--resume", str(f), "--max-candidates", str(limit)),
                             capture_output=True, text=True, timeout=60)
    whole = subprocess.run(_cli(*common, "--max-candidates", str(limit)),
                           capture_output=True, text=True, timeout=60)
    assert resumed.returncode == whole.returncode == 1, (resumed.stderr, whole.stderr)
    a, b = json.loads(resumed.stdout), json.loads(whole.stdout)
    for r in (a, b):
        r["stats"].pop("verifier_seconds")
    assert a["reason"] == b["reason"] == "limit"
    assert (a["best"], a["stats"]) == (b["best"], b["stats"])
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]


def test_periodic_saves_are_whole_checkpoints(tmp_path: Path, monkeypatch) -> None:
    """With a save at every iteration, each file written is loadable and resumes to the
    uninterrupted result (here: the one from the middle of the run, and the first one of
    the last deepening level). Charge: its deepening goes from 2 leaves to 3 in a few dozen
    iterations (alarm's levels take thousands, each saved here)."""
    o = SearchOptions(seed=4)
    whole = run("charge", o)
    f = tmp_path / "every.ck"
    copies: list[bytes] = []
    real_save = ck.save

    def keep(path, data):
        real_save(path, data)
        copies.append(Path(path).read_bytes())

    monkeypatch.setattr(ck, "save", keep)
    again = run("charge", o, checkpoint=f, checkpoint_every=0.0)
    monkeypatch.setattr(ck, "save", real_save)
    assert outcome(again) == outcome(whole)
    assert len(copies) > 10
    levels = [json.loads(c)["level"] for c in copies]
    assert levels == sorted(levels) and levels[-1] == whole.bound["level"] > levels[0]
    middle = tmp_path / "middle.ck"
    for copy in (copies[len(copies) // 2], copies[levels.index(levels[-1])]):
        middle.write_bytes(copy)
        assert outcome(run("charge", o, resume=middle)) == outcome(whole)
