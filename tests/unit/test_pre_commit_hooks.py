"""``.pre-commit-hooks.yaml``: the fields pre-commit's documentation requires and allows
(https://pre-commit.com/#new-hooks), and each hook run as pre-commit runs it: the entry split
like a shell line, the files the ``files``/``exclude`` patterns select (``re.search`` on the
path relative to the repository) appended as arguments, the commit failing on a non-zero
exit status."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:   # Python 3.10
    import tomli as tomllib

import pytest
from ci_trees import NEVER_DONE, NEVER_TICKED

yaml = pytest.importorskip("yaml")   # PyYAML: what pre-commit itself reads the file with

ROOT = Path(__file__).resolve().parents[2]
REQUIRED = {"id", "name", "entry", "language"}
ALLOWED = REQUIRED | {"files", "exclude", "types", "types_or", "exclude_types", "always_run",
                      "fail_fast", "verbose", "pass_filenames", "require_serial",
                      "description", "language_version", "minimum_pre_commit_version",
                      "args", "stages", "alias"}
T04 = ROOT / "tests/corpus/real/btcpp/t04_reactive_sequence_a.xml"
FAILS = NEVER_TICKED
BAD = {"smtbt-lint": FAILS, "smtbt-check": NEVER_DONE}   # a finding; a tree that never completes


def hooks() -> dict[str, dict]:
    data = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    assert isinstance(data, list)
    return {h["id"]: h for h in data}


def test_the_hooks_have_pre_commits_fields():
    found = hooks()
    assert set(found) == {"smtbt-lint", "smtbt-check"}
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    for hook in found.values():
        assert REQUIRED <= set(hook) <= ALLOWED
        assert hook["language"] == "python"          # pre-commit pip-installs the repository
        assert shlex.split(hook["entry"])[0] in scripts   # ... which provides the command
        assert hook.get("pass_filenames", True) is True
        assert re.search(hook["files"], "trees/door.xml")
        assert not re.search(hook["files"], "missions/door.toml")


def _selected(hook: dict, repo: Path) -> list[str]:
    files = sorted(str(p.relative_to(repo)) for p in repo.rglob("*") if p.is_file())
    return [f for f in files if re.search(hook.get("files", ""), f)
            and not re.search(hook.get("exclude", "^$"), f)]


def _run_as_pre_commit(hook: dict, repo: Path) -> tuple[int, str]:
    """The hook on ``repo``'s files, as pre-commit would call it (with this checkout's smtbt
    for the ``smtbt`` console script the install would provide)."""
    argv = shlex.split(hook["entry"]) + list(hook.get("args", [])) + _selected(hook, repo)
    assert argv[0] == "smtbt"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", *argv[1:]], cwd=repo, env=env,
                       capture_output=True, text=True, timeout=120)
    assert "Traceback" not in p.stderr
    return p.returncode, p.stdout + p.stderr


@pytest.mark.parametrize("hook_id", ["smtbt-lint", "smtbt-check"])
def test_each_hook_passes_a_good_tree_and_fails_a_bad_one(hook_id, tmp_path):
    hook = hooks()[hook_id]
    repo = tmp_path / "repo"
    (repo / "trees").mkdir(parents=True)
    shutil.copy(T04, repo / "trees" / "t04.xml")
    (repo / "missions").mkdir()
    (repo / "missions" / "other.toml").write_text("not a tree\n")   # not selected
    code, out = _run_as_pre_commit(hook, repo)
    assert code == 0, out
    (repo / "trees" / "fails.xml").write_text(BAD[hook_id])
    code, out = _run_as_pre_commit(hook, repo)
    assert code == 1, out
    assert "2 trees: 1 " in out
    if hook_id == "smtbt-lint":
        assert "trees/fails.xml:5:7: action-never-ticked" in out
    else:
        assert "trees/fails.xml:3:5: violated: G F (root_s | root_f); counterexample" in out
