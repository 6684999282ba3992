"""Node names as BT.CPP accepts them (``bt_demo_skills::Trigger``, ``arm/close gripper``) are
mission names: TOML quotes them as keys, specs as atoms (``"bt_demo_skills::Trigger_s"``),
and every command reads and writes them (tests/corpus/names). What no quoting can hold, or
what another syntax claims, is a located error."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cli_run import run
from smtbt.mission import node_name_problem

DIR = Path(__file__).resolve().parents[1] / "corpus" / "names"
MISSION, TREE = DIR / "skills.toml", DIR / "skills.xml"



def verdict(capsys, *argv) -> str:
    code, out, err = run(capsys, "check", *argv, "--json")
    assert code in (0, 1), err
    return json.loads(out)["verdict"]


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_the_skills_mission_checks(capsys, engine):
    got = {s: verdict(capsys, MISSION, "--bt", f"@{TREE}", "--spec", f"@{s}", "--engine", engine)
           for s in ("trigger-only-closed", "triggers", "closes-armed")}
    assert got == {"trigger-only-closed": "holds", "triggers": "violated",
                   "closes-armed": "holds"}


def test_a_counterexample_and_its_why_quote_the_atom(capsys):
    code, out, _ = run(capsys, "check", MISSION, "--bt", f"@{TREE}", "--spec", "@triggers",
                       "--engine", "explicit")
    assert code == 1 and 'spec:    F "bt_demo_skills::Trigger_s"' in out
    assert "bt_demo_skills::IsArmed_f" in out


def test_an_unknown_quoted_atom_is_located(capsys):
    code, _, err = run(capsys, "check", MISSION, "--bt", f"@{TREE}", "--spec",
                       'G !"bt_demo_skills::Triger_s"')
    assert code == 2 and "--spec:1:4:" in err and "bt_demo_skills::Trigger_s" in err


def test_export_writes_the_explicit_form_and_reads_back(capsys, tmp_path):
    out = tmp_path / "skills_out.xml"
    code, _, err = run(capsys, "export", MISSION, "--bt", f"@{TREE}", "--format", "btcpp",
                       "-o", out)
    assert code == 0, err
    text = out.read_text()
    assert '<Action ID="arm/close gripper"/>' in text
    assert '<Condition ID="bt_demo_skills::IsArmed"/>' in text
    for s in ("trigger-only-closed", "triggers"):
        assert verdict(capsys, MISSION, "--bt", f"@{out}", "--spec", f"@{s}") == \
            verdict(capsys, MISSION, "--bt", f"@{TREE}", "--spec", f"@{s}")


@pytest.mark.parametrize("fmt, ident", [("promela", r"[A-Za-z_][A-Za-z0-9_]*"),
                                        ("csp", r"[A-Za-z_][A-Za-z0-9_]*")])
def test_model_exports_use_identifiers(capsys, tmp_path, fmt, ident):
    out = tmp_path / f"skills.{'pml' if fmt == 'promela' else 'csp'}"
    code, _, err = run(capsys, "export", MISSION, "--bt", f"@{TREE}", "--format", fmt, "-o", out)
    assert code == 0, err
    code_lines = [ln for ln in out.read_text().splitlines()
                  if not ln.lstrip().startswith(("/*", "//", "*"))]
    body = "\n".join(re.sub(r"/\*.*?\*/|//.*", "", ln) for ln in code_lines)
    assert "bt_demo_skills::" not in body and "arm/close" not in body
    if fmt == "promela":
        mtype = re.search(r"mtype = \{([^}]*)\}", body).group(1)
        assert all(re.fullmatch(ident, e.strip()) for e in mtype.split(","))
        assert "bt_demo_skills__Trigger_s" in mtype


def test_init_quotes_keys_and_atoms_and_its_mission_checks(capsys, tmp_path):
    out = tmp_path / "m.toml"
    code, _, err = run(capsys, "init", TREE, "-o", out)
    assert code == 0, err
    text = out.read_text()
    assert '[actions."bt_demo_skills::Trigger"]' in text
    assert 'conditions = ["bt_demo_skills::IsArmed"]' in text     # "Is" of its last part
    assert 'reaches-bt_demo_skills--Trigger = "F \\"bt_demo_skills::Trigger_s\\""' in text
    for spec in ("keeps-completing", "never-halted", "reaches-bt_demo_skills--Trigger"):
        assert verdict(capsys, out, "--bt", f"@{TREE}", "--spec", f"@{spec}") in (
            "holds", "violated")


@pytest.mark.parametrize("name, problem", [
    ("", "is empty"), (" x", "starts or ends with a space"), ("a\tb", "control character"),
    ("a\"b'c", "both quote characters"), ("{x}", "starts with {"), ("!x", "starts with !"),
])
def test_names_no_quoting_can_hold_are_refused(capsys, tmp_path, name, problem):
    assert problem in node_name_problem(name)
    m = tmp_path / "m.toml"
    m.write_text(f'name = "m"\nsemantics = "btcpp"\nconditions = [{json.dumps(name)}]\n'
                 f'spec = "G true"\n')
    code, out, err = run(capsys, "check", m, "--bt", "AlwaysSuccess")
    assert code == 2 and out == "" and f"{m}:3:" in err and problem in err


@pytest.mark.parametrize("name", ["bt_demo_skills::Trigger", "arm/close gripper", "a.b-c",
                                  "Gr\u00fc\u00dfe", "say 'hi'"])
def test_names_btcpp_accepts_are_accepted(name):
    assert node_name_problem(name) is None


def test_a_variable_stays_an_identifier(capsys, tmp_path):
    m = tmp_path / "m.toml"
    m.write_text('name = "m"\nsemantics = "btcpp"\nconditions = []\nspec = "G true"\n'
                 '[blackboard]\n"a::b" = "bool"\n')
    code, _, err = run(capsys, "check", m, "--bt", "AlwaysSuccess")
    assert code == 2 and "variable name 'a::b' is not an identifier" in err
