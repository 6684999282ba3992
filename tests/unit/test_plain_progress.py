"""Progress when stderr is not a terminal (a CI log, a pipe): one plain line at most every
10 s (``SMTBT_PROGRESS_EVERY`` shortens it here), no carriage return, no escape sequence, no
engine internals; a run shorter than the interval prints none."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LINE = re.compile(r"(check \(\w+\)|lint|synth|repair): (\d+) s: (.+)")
INTERNAL = re.compile(r"\bbmc\b|lasso|product|automaton|kliveness|scc|bound \d")


def wide(n: int) -> tuple[str, str]:
    """A mission no engine finishes quickly: n volatile conditions, 2^n successors a tick."""
    conds = [f"C{i}" for i in range(n)]
    names = ", ".join(f'"{c}"' for c in conds)
    lines = ['semantics = "paper"', f'name = "wide{n}"', f"conditions = [{names}]",
             f"volatile = [{names}]", 'spec = "G F A0_s & G F A1_s & G F A2_s"',
             "running_bound = 2"]
    for i in range(n):
        lines += [f"[actions.A{i}]", f'on_running = ["!C{(i + 1) % n}"]']
    return "\n".join(lines) + "\n", "(-> " + " ".join(f"(? C{i} A{i})" for i in range(n)) + ")"


@pytest.fixture(scope="module")
def hard(tmp_path_factory) -> tuple[Path, str]:
    text, tree = wide(16)
    path = tmp_path_factory.mktemp("wide") / "wide16.toml"
    path.write_text(text)
    return path, tree


def smtbt(*argv: str, every: str | None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("SMTBT_PROGRESS_EVERY", None)
    if every is not None:
        env["SMTBT_PROGRESS_EVERY"] = every
    return subprocess.run([sys.executable, "-m", "smtbt.cli", *argv], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=60)


def progress_lines(err: str) -> list[re.Match]:
    return [m for m in map(LINE.fullmatch, err.splitlines()) if m]


@pytest.mark.slow
@pytest.mark.parametrize("command", ["check", "lint"])
def test_a_long_run_into_a_pipe_prints_plain_lines_now_and_then(hard, command):
    mission, tree = hard
    extra = ["--engine", "explicit"] if command == "check" else ["--max-states", "10000000"]
    p = smtbt(command, str(mission), "--bt", tree, "--time-limit", "3", *extra, every="0.5")
    assert "\r" not in p.stderr and "\033" not in p.stderr
    found = progress_lines(p.stderr)
    assert 2 <= len(found) <= 3 / 0.5 + 1, p.stderr
    seconds = [int(m.group(2)) for m in found]
    assert seconds == sorted(seconds) and seconds[0] >= 0
    for m in found:
        assert not INTERNAL.search(m.group(3)), m.group(0)
        assert "states" in m.group(3)


def test_a_run_shorter_than_ten_seconds_prints_no_progress_line(hard):
    mission, tree = hard
    p = smtbt("check", str(mission), "--bt", tree, "--engine", "explicit", "--time-limit", "2",
              every=None)
    assert p.returncode == 4
    assert progress_lines(p.stderr) == []
    assert p.stderr == ""          # the engine's verdict (unknown, time limit) is on stdout
