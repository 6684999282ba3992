"""Specs over data (issue 18, item 6): a braced atom is a BT.CPP script expression over the
blackboard, evaluated after each event (docs/semantics.md, reading 14). Parsing and printing,
located errors, the reading of an atom whose expression throws, and the CLI end to end
(HOLDS, VIOLATED with the values in the counterexample, exit 2 on bad input). BT.CPP's and
Spot's agreement is tests/reference/test_data_specs_btcpp.py."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from smtbt import logic as L
from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.errors import CompileError, SyntaxError_
from smtbt.mission_loader import parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.syntax.ltl import parse_formula
from smtbt.verify import Verdict, check

MISSION = '''name = "battery"
conditions = []
spec = "G ({battery} < 2 -> F Charge_s)"
root_events = true
[actions.Move]
[actions.Charge]
[blackboard]
battery = { type = "int", min = 0, max = 4, init = 4 }
door_open = "bool"
color = { type = "enum", values = ["RED", "GREEN"], init = "GREEN" }
'''
# charge when low, else move and use one unit
TREE = ('(Fallback (Sequence (ScriptCondition code="battery < 2") Charge '
        '(Script code="battery := 4")) (Sequence Move (Script code="battery -= 1")))')


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def files(tmp_path: Path):
    def make(mission: str = MISSION, tree: str = TREE) -> tuple[str, str]:
        m, t = tmp_path / "m.toml", tmp_path / "t.bt"
        m.write_text(mission)
        t.write_text(tree)
        return str(m), "@" + str(t)
    return make


@pytest.mark.parametrize("text, names", [
    ("G ({battery} < 20 -> F Charge_s)", ["{battery} < 20", "Charge_s"]),
    ("G !({door_open} && Move_r)", ["{door_open}", "Move_r"]),
    ("G {battery  <   3}", ["{battery < 3}"]),
    ("F {a} <-> b", ["{a}", "b"]),
    ("{s == '}  {'} U {x} >= -3", ["{s == '}  {'}", "{x} >= -3"]),
    ("X{c}==RED", ["{c}==RED"]),
    ("G ({a} == {b} -> {a} < 3 < {b})", ["{a} == {b}", "{a} < 3 < {b}"]),
])
def test_data_atoms_parse_and_print_back(text, names):
    f = parse_formula(text)
    assert [a.name for a in L.atoms(f)] == names
    assert all(L.is_data(n) == n.startswith("{") for n in names)
    assert parse_formula(L.to_text(f)) == f


def test_a_braced_operand_keeps_its_precedence():
    """{a || b} < 1 compares the whole braced expression: the braces become parentheses."""
    assert L.data_script("{a || b} < 1") == "(a || b) < 1"
    assert L.data_script("{s == '{'}") == "(s == '{')"


@pytest.mark.parametrize("spec, column, words", [
    ("G ({battery} < 3 && {battery + })", 32, "unexpected '}'"),
    ("G {battery := := 1}", 15, "unexpected ':='"),
    ("G {battery < 3; door_open}", 15, "expected an operand after ';'"),   # one expression
    ("G {'open}", 3, ""),     # the quote runs on: the formula's own error
])
def test_a_script_error_names_the_column_inside_the_spec(spec, column, words):
    with pytest.raises(SyntaxError_) as e:
        parse_formula(spec, "--spec")
    assert e.value.source == "--spec" and e.value.line == 1 and e.value.column == column
    assert words in e.value.message


def test_a_script_error_on_a_later_line_has_that_line():
    with pytest.raises(SyntaxError_) as e:
        parse_formula("G (Move_s ->\n   {battery <})", "m.toml")
    assert (e.value.line, e.value.column) == (2, 14)


@pytest.mark.parametrize("spec, column, words", [
    ("G {dor_open}", 4, "did you mean door_open?"),
    ("G ({battery} < 3 -> {x := 1})", 24, "no assignment"),
    ("G {battery += 1}", 12, "no assignment"),
])
def test_a_data_atom_over_unknown_names_or_with_effects_is_located(spec, column, words):
    mission = parse_mission(MISSION)
    with pytest.raises(CompileError) as e:
        parse_spec(spec, mission, "--spec")
    assert e.value.column == column and words in e.value.message, e.value.message


def test_a_data_atom_needs_a_blackboard():
    mission = parse_mission(MISSION.split("[blackboard]")[0].replace(MISSION.splitlines()[2],
                                                                     'spec = "G Move_s"'))
    with pytest.raises(CompileError, match=r"no \[blackboard\]"):
        parse_spec("G {battery < 3}", mission)


def _system():
    mission = parse_mission(MISSION)
    return mission, compile_system(mission, parse_tree(TREE))


@pytest.mark.parametrize("spec, verdict", [
    ("G ({battery} < 2 -> F Charge_s)", Verdict.HOLDS),
    ("G ({battery} >= 0 && {battery <= 4})", Verdict.HOLDS),
    ("G ({battery} == 4 -> X ({battery} == 3 | {battery == 4}))", Verdict.HOLDS),
    ("G (Charge_s -> {battery} == 4)", Verdict.HOLDS),     # after the Script, at root_s
    ("G (Charge_s -> X {battery} == 4)", Verdict.HOLDS),
    ("G {battery} > 1", Verdict.VIOLATED),
    ("F G {battery} == 4", Verdict.VIOLATED),
    ("G ({color == GREEN} && ({door_open} | !{door_open}))", Verdict.HOLDS),
    ("G {door_open}", Verdict.VIOLATED),      # free at the start: either value
    ("G {color} == RED", Verdict.VIOLATED),
])
def test_both_engines_decide_specs_over_data(spec, verdict):
    mission, system = _system()
    f = parse_spec(spec, mission)
    for engine in ("explicit", "symbolic"):
        assert check(system, f, engine).verdict is verdict, engine


def test_an_atom_whose_expression_throws_is_false():
    """Reading 14: the atom is ScriptCondition's SUCCESS. battery is an int entry; cast<bool>
    of the int 4 or 3 throws in BT.CPP, so {battery} is false there (and true at 1, not 0)."""
    mission, system = _system()
    assert check(system, parse_spec("G !{battery}", mission), "explicit").verdict \
        is Verdict.VIOLATED
    f = parse_spec("G ({battery} -> {battery == 1})", mission)
    for engine in ("explicit", "symbolic"):
        assert check(system, f, engine).verdict is Verdict.HOLDS
    # a string compared with a number throws in BT.CPP: the atom is never true
    f = parse_spec("G !{'abc' == battery}", mission)
    assert check(system, f, "explicit").verdict is Verdict.HOLDS


def test_cli_holds_and_violated_with_the_values(capsys, files):
    m, t = files()
    code, out, _ = run(capsys, "check", m, "--bt", t)
    assert code == 0 and "HOLDS" in out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G {battery} > 1",
                       "--engine", "explicit")
    assert code == 1 and "VIOLATED" in out
    assert "{battery=1, door_open=false, color=GREEN}" in out
    assert "[{battery} > 1] {battery=3" in out      # the atom is listed where it holds
    assert "{battery} > 1 is false at the fifth event (Move_s in tick 3)" in out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G {battery} > 1",
                       "--engine", "symbolic", "--json")
    ticks = json.loads(out)["counterexample"]["ticks"]
    assert code == 1 and any(tk["blackboard"]["battery"] == 1 and
                             "{battery} > 1" not in tk["conditions"] for tk in ticks)


LEADING = '''name = "p"
conditions = []
spec = "G !{p == 1}"
[blackboard]
p = { type = "int", min = 0, max = 3, init = 0 }
'''


@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_a_counterexample_shows_the_blackboard_each_tick_returned_with(capsys, files, tmp_path,
                                                                      engine):
    """After a tick, the counterexample's blackboard is BT.CPP's when the tick returned (the
    values the atoms read), not the next tick's leading script's: tick 1 of
    (SequenceWithMemory (Script p := 1) (Script p := 3)) ends with p = 1 (text, --json and the
    HTML report)."""
    m, t = files(LEADING, '(SequenceWithMemory (Script code="p := 1") (Script code="p := 3"))')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", engine)
    assert code == 1 and "tick 1: idle    [{p == 1}] {p=1}" in out, out
    assert "tick 2: idle    [-] {p=3}" in out, out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", engine, "--json")
    assert [tk["blackboard"]["p"] for tk in json.loads(out)["counterexample"]["ticks"]] == [1, 3]
    from smtbt.export.html_report import counterexample_data
    from smtbt.mission_loader import parse_mission
    mission = parse_mission(LEADING, "p.toml")
    system = compile_system(mission, parse_tree(
        '(SequenceWithMemory (Script code="p := 1") (Script code="p := 3"))'))
    f = parse_spec("G !{p == 1}", mission)
    lasso = check(system, f, engine).counterexample
    assert [s["counters"]["p"] for s in counterexample_data(system, lasso, f)["steps"]] == \
        ["1", "3"]


@pytest.mark.parametrize("spec, words", [
    ("G {battery <}", "--spec:1:13: in the data atom"),
    ("G {batery < 3}", "'batery' is not a variable"),
])
def test_cli_bad_data_atom_is_one_located_line_exit_2(capsys, files, spec, words):
    m, t = files()
    code, out, err = run(capsys, "check", m, "--bt", t, "--spec", spec)
    assert code == 2 and words in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_consumers_that_cannot_read_data_atoms_refuse_them(capsys, files, tmp_path):
    m, t = files()
    code, out, _ = run(capsys, "export", m, "--bt", t, "--format", "promela")
    assert code == 0 and "ltl spec" in out      # promela writes them (tests/reference/test_promela)
    code, out, _ = run(capsys, "export", m, "--bt", t, "--format", "csp", "--spec",
                       "G (Move_s -> {battery} < 3)")
    assert code == 0 and "#define data0_holds" in out     # csp too (tests/unit/test_csp.py)
    code, _, err = run(capsys, "export", m, "--bt", t, "--format", "pytrees", "--spec",
                       "G (Move_s -> {battery} < 3)")
    assert code == 2 and "--spec:1:14: the pytrees export does not read data atoms" in err
    code, out, _ = run(capsys, "export", m, "--bt", t, "--format", "btcpp")
    assert code == 0 and "<BehaviorTree" in out       # the tree formats carry no spec
    code, _, err = run(capsys, "monitor", m, "--spec", "G {door_open}", "-o",
                       str(tmp_path / "mon.py"))
    assert code == 2 and "--spec:1:3: smtbt monitor does not read data atoms" in err


INFERRED = '''name = "door"
conditions = []
spec = "G (Act_s -> {door} == 'open')"
root_events = true
[actions.Act]
[blackboard]
'''


def test_a_data_atom_may_read_an_inferred_variable(capsys, files):
    """The mission's own spec and --spec may name variables the tree infers (test_infer.py);
    one it does not is an error at the command, located inside --spec."""
    m, t = files(INFERRED, '(Sequence (Script code="door := \'open\'") Act '
                           '(Script code="mode := 2"))')
    code, out, _ = run(capsys, "check", m, "--bt", t)
    assert code == 0 and "HOLDS" in out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G {mode} == 2")
    assert code == 1 and "{door='open', mode=unset}" in out
    code, _, err = run(capsys, "check", m, "--bt", t, "--spec", "G {moda} == 2")
    assert code == 2 and "--spec:1:4:" in err and "did you mean mode?" in err
    m, t = files(INFERRED, "Act")
    code, _, err = run(capsys, "check", m, "--bt", t)
    assert code == 2 and "m.toml: spec: data atom" in err and "'door' is not a variable" in err


def test_the_symbolic_engine_names_a_data_atom_it_does_not_encode():
    mission = parse_mission(MISSION + 'goal = { type = "string", values = ["a", "b"], '
                                      'init = "a" }\n')
    system = compile_system(mission, parse_tree(TREE))
    f = parse_spec("G {goal == 'a'}", mission)      # a string atom is encoded (exactly)
    assert check(system, f, "symbolic").verdict is Verdict.HOLDS
    f = parse_spec("G {battery / 2 >= 0}", mission)      # '/': explicit only
    r = check(system, f, "symbolic")
    assert r.verdict is Verdict.UNKNOWN
    assert "'/' in the data atom {battery / 2 >= 0}" in r.reason, r.reason
    assert check(system, f, "auto").verdict is Verdict.HOLDS


def test_the_issues_door_example_end_to_end(capsys, files):
    """`G !({door_open} && Move_r)`: never moving while the door is open."""
    mission = MISSION.replace("door_open = \"bool\"", "door_open = { type = \"bool\", "
                                                      "init = false }")
    spec = "G !({door_open} && Move_r)"
    m, t = files(mission, '(Sequence (Fallback (ScriptCondition code="door_open == false") '
                          '(Script code="door_open := false")) Move)')
    for engine in ("explicit", "symbolic", "auto"):
        code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", spec, "--engine", engine)
        assert code == 0 and "HOLDS" in out, (engine, out)
    m, t = files(mission, '(Sequence Move (Script code="door_open := true"))')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", spec)
    assert code == 1 and "VIOLATED" in out
    assert "Move_r    [{door_open}] {battery=4, door_open=true, color=GREEN}" in out, out
