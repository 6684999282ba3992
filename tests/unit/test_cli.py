"""`smtbt check` end to end: text and JSON output, exit statuses, one-line errors."""

import json
import subprocess
import sys

import pytest

from cli_run import run
from smtbt.cli import main

PICKUP = "(? Place (-> GotoA (-> Pickup GotoB)))"



def test_check_holds(capsys):
    code, out, err = run(capsys, "check", "pickup", "--bt", PICKUP, "--engine", "explicit")
    assert code == 0 and "verdict: HOLDS" in out and err == ""


def test_check_violated_prints_ticks_and_loop(capsys):
    code, out, _ = run(capsys, "check", "pickup", "--bt", PICKUP, "--spec", "G !Place_s",
                       "--engine", "explicit")
    assert code == 1 and "verdict: VIOLATED" in out
    assert "tick 1:" in out and "-- loop" in out and "Place_s" in out


def test_check_json(capsys, tmp_path):
    tree = tmp_path / "t.bt"
    tree.write_text("; pickup\n" + PICKUP + "\n")
    code, out, _ = run(capsys, "check", "pickup", "--bt", f"@{tree}", "--spec", "G !Pickup_s",
                       "--engine", "explicit", "--json")
    data = json.loads(out)
    assert code == 1
    assert data["verdict"] == "violated" and data["engine"] == "explicit"
    cex = data["counterexample"]
    assert data["length"] == len(cex["prefix"]) + len(cex["loop"]) > 0
    assert "Pickup_s" in cex["prefix"] + cex["loop"]
    assert isinstance(data["seconds"], float)


def test_mission_file_path(capsys, tmp_path):
    m = tmp_path / "door.toml"
    m.write_text('semantics = "paper"\nname = "door"\nconditions = ["Open"]\nspec = "F Open"\n'
                 '[init]\nOpen = false\n[actions.Push]\nresults = ["Open"]\n')
    code, out, _ = run(capsys, "check", str(m), "--bt", "Push", "--engine", "explicit")
    assert code == 0


def exit_code(argv):
    """main()'s status, also when argparse itself exits (usage errors)."""
    try:
        return main(argv)
    except SystemExit as e:
        return e.code


@pytest.mark.parametrize("argv, where", [
    (["check", "pickup", "--bt", "(-> GotoA"], "--bt:1:10: tree: unexpected end of input"),
    (["check", "pickup", "--bt", "(-> GotoA Fly)"], "--bt:1:11: 'Fly' is neither"),
    (["check", "pickup", "--bt", "GotoA", "--spec", "F (Goto_s"], "--spec:1:"),
    (["check", "pickup", "--bt", "GotoA", "--spec", "F Fly_s"], "--spec:1:3: unknown atom"),
    (["check", "nowhere", "--bt", "GotoA"], "no mission file 'nowhere'"),
    # misspellings get the closest name (case first, then difflib), events get their node
    (["check", "pikup", "--bt", "GotoA"], "(did you mean pickup?)"),
    (["check", "pickup", "--bt", "(-> GotoA pickup)"], "(did you mean Pickup?)"),
    (["check", "pickup", "--bt", "(-> GotoA Pickup_s)"], "(did you mean Pickup?)"),
    (["check", "pickup", "--bt", "GotoA", "--spec", "F Pikup_s"], "(did you mean Pickup_s?)"),
    (["check", "pickup", "--bt", "@/nonexistent.bt"], "/nonexistent.bt: cannot read tree file"),
    (["check", "pickup", "--bt", "GotoA", "--engine", "magic"], "invalid choice"),
    # Python 3.11's argparse turned ``--opt=--`` into [] (a crash, or the option ignored)
    (["check", "pickup", "--bt=--"], "--bt:1:1: tree: unexpected '--'"),
    (["check", "pickup", "--bt", "GotoA", "--spec=--"], "--spec:1:1: formula"),
    (["check", "pickup", "--bt", "GotoA", "--render=--"], "cannot tell the format of '--'"),
    (["synth", "pickup", "--out=--"], "cannot tell the format of '--'"),
    # 1e999 is inf: it reached Z3 as a timeout and overflowed; nan made UCT meaningless
    (["check", "pickup", "--bt", "GotoA", "--solver-timeout=1e999"], "must be a finite number"),
    (["check", "pickup", "--bt", "GotoA", "--time-limit", "inf"], "must be a finite number"),
    (["synth", "pickup", "--uct-c", "nan"], "must be a finite number"),
])
def test_bad_input_is_one_line_and_status_2(capsys, argv, where):
    code = exit_code(argv)
    _, err = capsys.readouterr()
    assert code == 2
    assert where in err
    assert "Traceback" not in err
    if not err.startswith("usage:"):  # argparse's own errors print the usage line first
        assert err.count("\n") == 1 and err.startswith("smtbt: error: ")


def test_console_script_runs_as_a_process():
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", "check", "patrol1", "--bt",
                        "(-> (-> GotoC GotoB) GotoA)", "--engine", "explicit"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "HOLDS" in p.stdout


@pytest.mark.parametrize("argv,hint", [
    (["check", "pickup", "--bt", "tree.bt"], "hint: to read the file, write @tree.bt"),
    (["check", "pickup", "--bt", "GotoA -> Pickup"], "hint: trees are prefix s-expressions"),
    (["check", "pickup", "--bt", "(-> GotoA Pickup)", "--spec", "[] <> Pickup_s"],
     "hint: Spin's [] is G and <> is F"),
    (["check", "pickup", "--bt", "(-> GotoA Pickup)", "--spec", "eventually Pickup_s"],
     "F for eventually"),
    (["check", "pickup", "--bt", "(-> GotoA Pickup)", "--spec", "G always"],
     "G for always"),
    (["check", "pickup", "--bt", "(Sequence GotoA Pickup)"], "use --semantics btcpp"),
])
def test_common_slips_get_a_hint(argv, hint, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert hint in err and err.count("\n") == 1, err


def test_py_trees_module_gets_a_hint(tmp_path, capsys):
    path = tmp_path / "tree.py"
    path.write_text("import py_trees\nroot = py_trees.composites.Sequence('s', memory=False)\n")
    assert main(["check", "pickup", "--bt", f"@{path}"]) == 2
    assert "a .py file is read only if smtbt exported it" in capsys.readouterr().err


@pytest.mark.parametrize("semantics,tree", [
    ("paper", "(-> GotoA (? AtA Pickup))"),
    ("btcpp", '(Sequence (GotoA name=g) (RetryUntilSuccessful num_attempts=2 Pickup))')])
def test_a_py_trees_module_smtbt_wrote_is_read_back(tmp_path, capsys, semantics, tree):
    path = tmp_path / "tree.py"
    assert main(["export", "pickup", "--semantics", semantics, "--bt", tree, "--format",
                 "pytrees", "-o", str(path)]) == 0
    assert main(["check", "pickup", "--semantics", semantics, "--bt", f"@{path}", "--spec",
                 "G !unknown", "--engine", "explicit"]) == 0
    assert f"tree:    {tree}" in capsys.readouterr().out
