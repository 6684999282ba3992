"""Blackboard variables and script nodes (issue 18, first slice): the mission's
``[blackboard]``, its located errors, the script nodes compiled into guard and update
expressions, the error outcomes, and the issue's false alarm gone, end to end through the CLI.
BT.CPP's own behaviour is held to in ``tests/reference/test_blackboard_btcpp.py``."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from smtbt.cli import main
from smtbt.compiler import compile_system
from smtbt.errors import CompileError, MissionError
from smtbt.mission_loader import TOP_KEYS, parse_mission
from smtbt.script import ScriptSyntaxError
from smtbt.script.domains import KEYS, TYPES
from smtbt.syntax.bt import parse_tree
from smtbt.verify import Verdict, check
from smtbt.spec import parse_spec

ROOT = Path(__file__).resolve().parents[2]

DOOR = '''name = "door"
conditions = []
spec = "G !root_f"
root_events = true
[actions.Act]
[blackboard]
door_open = "bool"
'''
FALSE_ALARM = '(Sequence (Script code="door_open:=true") Act (ScriptCondition code="door_open"))'


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _files(tmp_path: Path, mission: str, tree: str) -> tuple[str, str]:
    m, t = tmp_path / "m.toml", tmp_path / "t.bt"
    m.write_text(mission)
    t.write_text(tree)
    return str(m), "@" + str(t)


def test_the_false_alarm_is_gone(capsys, tmp_path):
    """The issue's example: BT.CPP can never fail it, and now smtbt proves so; without the
    [blackboard] (scripts not modelled) it is the old false alarm."""
    m, t = _files(tmp_path, DOOR, FALSE_ALARM)
    for engine in ("explicit", "auto"):
        code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", engine)
        assert code == 0 and "HOLDS" in out, out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !Script_error && "
                       "G !ScriptCondition_error", "--engine", "explicit")
    assert code == 0 and "HOLDS" in out
    old, _ = _files(tmp_path, DOOR.split("[blackboard]")[0], FALSE_ALARM)
    code, out, _ = run(capsys, "check", old, "--bt", t, "--engine", "explicit")
    assert code == 1 and "VIOLATED" in out and "root_f" in out


def test_symbolic_decides_scripts_and_refuses_the_rest_by_name(capsys, tmp_path):
    m, t = _files(tmp_path, DOOR, FALSE_ALARM)
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", "symbolic")
    assert code == 0 and "HOLDS" in out, out
    mission = DOOR + 'goal = { type = "string", values = ["a", "b"] }\n'
    m, t = _files(tmp_path, mission, '(Sequence (Script code="goal := \'b\'") Act)')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", "symbolic")
    assert code == 0 and "HOLDS" in out, out
    m, t = _files(tmp_path, mission, '(Sequence Act (Script code="goal := goal .. 1"))')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", "symbolic")
    assert "UNKNOWN" in out and "'..' with a number side" in out and "--engine explicit" in out
    code, out, _ = run(capsys, "check", m, "--bt", t, "--engine", "auto")
    assert code == 0 and "HOLDS (explicit" in out, out


def test_a_value_outside_the_domain_is_a_reachable_error(capsys, tmp_path):
    mission = DOOR + 'battery = { type = "int", min = 0, max = 3, init = 2 }\n'
    m, t = _files(tmp_path, mission, '(Sequence Act (Script code="battery += 1"))')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !Script_error",
                       "--engine", "explicit")
    assert code == 1 and "VIOLATED" in out and "Script_error" in out
    # two increments from 2: the second leaves 0..3, and the run stops there
    system = compile_system(parse_mission(mission), parse_tree(
        '(Sequence Act (Script code="battery += 1"))'))
    r = check(system, parse_spec("F Script_error", system.mission), "explicit")
    assert r.verdict is Verdict.HOLDS


def test_json_counterexample_has_the_blackboard(capsys, tmp_path):
    import json
    mission = DOOR + 'battery = { type = "int", min = 0, max = 3, init = 2 }\n'
    m, t = _files(tmp_path, mission, '(Sequence Act (Script code="battery += 1"))')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !Script_error",
                       "--engine", "explicit", "--json")
    ticks = json.loads(out)["counterexample"]["ticks"]
    assert code == 1 and ticks[0]["blackboard"] == {"door_open": ticks[0]["blackboard"]
                                                    ["door_open"], "battery": 3}
    assert ticks[-1]["events"][-1] == "Script_error"


def test_a_script_that_throws_stops_the_tree(tmp_path):
    mission = parse_mission(DOOR + 'n = { type = "int", min = 0, max = 5, init = 2 }\n')
    # cast<bool> of the int 2 throws ("Implicit casting to bool is not allowed")
    system = compile_system(mission, parse_tree('(Sequence Act (ScriptCondition code="n"))'))
    for spec, verdict in (("F ScriptCondition_error", Verdict.HOLDS),
                          ("F root_s", Verdict.VIOLATED),
                          ("G (ScriptCondition_error -> G ScriptCondition_error)",
                           Verdict.HOLDS)):
        assert check(system, parse_spec(spec, mission), "explicit").verdict is verdict, spec


def test_expressions_do_not_multiply_transitions():
    """A counter over a wide int costs the same transitions as over a narrow one: the guard
    and updates are expressions, never one transition per value."""
    sizes = []
    for hi in (3, 3000):
        mission = parse_mission(DOOR + f'n = {{ type = "int", min = 0, max = {hi}, '
                                       f'init = 0 }}\n')
        system = compile_system(mission, parse_tree(
            '(Sequence (ScriptCondition code="n < 3") (Script code="n += 1") Act)'))
        sizes.append((len(system.locations), len(system.transitions)))
    assert sizes[0] == sizes[1]


def test_script_errors_are_located(tmp_path):
    mission = parse_mission(DOOR)
    with pytest.raises(ScriptSyntaxError, match=r"at offset \d+"):
        compile_system(mission, parse_tree('(Sequence (Script code="door_open := := 1") Act)'))
    # an undeclared variable is inferred only from literals and comparisons (test_infer.py)
    with pytest.raises(CompileError, match="cannot infer the blackboard variable 'window'"):
        compile_system(mission, parse_tree('(Sequence (Script code="window += 1") Act)'))
    with pytest.raises(CompileError, match="output_key"):
        compile_system(mission, parse_tree('(SetBlackboard value="1" output_key="x")'))


def test_cli_bad_script_exit_2(capsys, tmp_path):
    m, t = _files(tmp_path, DOOR, '(Sequence (Script code="door_open := (") Act)')
    code, _, err = run(capsys, "check", m, "--bt", t)
    assert code == 2 and "offset" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("table,message", [
    ('x = "float"', "unknown type 'float'"),
    ('x = { type = "int", min = 3, max = 1 }', "above 'max'"),
    ('x = { type = "int", min = 0 }', "needs 'min' and 'max'"),
    ('x = { type = "int", min = 0, max = 4294967296 }', "32 bits"),
    ('x = { type = "enum", values = [] }', "non-empty list"),
    ('x = { type = "string", values = ["a", "a"] }', "listed twice"),
    ('x = { type = "bool", init = 1 }', "true or false"),
    ('x = { type = "int", min = 0, max = 3, init = 9 }', "one of its values"),
    ('x = { type = "bool", values = ["a"] }', "unknown key 'values'"),
    ('Act = "bool"', "also a node"),
    ('c = { type = "enum", values = ["A"] }\nd = { type = "enum", values = ["A"] }',
     "another enum"),
])
def test_bad_declarations_are_located(table, message):
    text = DOOR.replace('door_open = "bool"\n', table + "\n")
    with pytest.raises(MissionError, match=re.escape(message)) as e:
        parse_mission(text, "m.toml")
    assert e.value.line is not None and e.value.line > 5


def test_paper_semantics_has_no_blackboard():
    with pytest.raises(MissionError, match="btcpp"):
        parse_mission('semantics = "paper"\n' + DOOR.replace("root_events = true\n", ""))


def test_docs_name_every_mission_key_and_type():
    """docs/missions.md's tables list every key the loader knows, and every variable type."""
    doc = (ROOT / "docs" / "missions.md").read_text()
    for key in sorted(TOP_KEYS):
        assert f"| `{key}` |" in doc, key
    for t in TYPES:
        assert f"`{t}`" in doc, t
    for keys in KEYS.values():
        for k in keys:
            assert f"`{k}`" in doc, k


def test_free_start_values_are_every_value():
    mission = parse_mission(DOOR + 'n = { type = "int", min = 0, max = 4 }\n')
    system = compile_system(mission, parse_tree("Act"))
    assert len(system.initial) == 2 * 5


def test_static_outcomes_cover_every_concrete_outcome():
    """The compiler forks only on the outcomes smtbt.script.ranges finds possible: on random
    script nodes over random boards, every start valuation's concrete outcome (the exact
    evaluator's) is among them; and the analysis prunes (most conditions cannot throw)."""
    import itertools
    import random

    from blackboard_gen import mission_text, random_board, random_node
    from smtbt.compiler.scripts import prepare
    from smtbt.script.domains import enums
    from smtbt.script.effects import outcome_of, DOMAIN, ERROR

    pruned = 0
    for seed in range(400):
        rng = random.Random(seed)
        board = random_board(rng)
        mission = parse_mission(mission_text(board))
        node = random_node(rng, rng.choice(["Script", "ScriptCondition", "SetBlackboard"]),
                           board)
        kind, payload, _, outcomes = prepare(mission, node, None)
        decls = mission.blackboard
        pruned += len(outcomes) < {"script": 3, "condition": 4, "set": 3}[kind]
        for start in itertools.product(*(range(d.size) for d in decls)):
            bb = {d.name: d.entry(i) for d, i in zip(decls, start)}
            got, after, _ = outcome_of(kind, payload, bb, enums(decls))
            if got != ERROR and any(d.index(after[d.name].value) is None for d in decls):
                got = DOMAIN
            assert got in outcomes, (node, start, got, outcomes)
    assert pruned > 200


SPEED = DOOR.replace('door_open = "bool"', 'speed = { type = "double", values = [0.5, 1, 1.5] }')


def test_a_declared_double_is_its_values(capsys, tmp_path):
    """Issue 18: a double is allowed where its values are a declared finite set. The run
    holds its values (``speed += 0.5`` from 1.5 gives 2.0, off the set: the domain stop; 0.5 +
    0.5 is 1.0, the declared 1); the explicit engine decides, the symbolic one refuses it by
    name and ``auto`` decides with the explicit engine."""
    tree = ('(Sequence (ScriptCondition code="speed < 1.5") (Script code="speed += 0.5") Act '
            '(ScriptCondition code="speed <= 1.5"))')
    m, t = _files(tmp_path, SPEED.replace("1.5] }", "1.5], init = 0.5 }"), tree)
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !Script_error & F root_s",
                       "--engine", "explicit")
    assert code == 0 and "HOLDS" in out, out
    spec = ("--spec", "G !Script_error & F root_s")
    code, out, _ = run(capsys, "check", m, "--bt", t, *spec, "--engine", "symbolic")
    assert code == 4 and "does not encode the double variable 'speed'" in out, out
    code, out, _ = run(capsys, "check", m, "--bt", t, *spec, "--engine", "auto")
    assert code == 0 and "HOLDS (explicit" in out, out
    m, t = _files(tmp_path, SPEED, '(Sequence (Script code="speed += 0.5") Act)')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !Script_error", "--json")
    assert code == 1 and '"speed": 1.5' in out, out      # 1.5 + 0.5: the stop, from 1.5
    m, t = _files(tmp_path, SPEED, '(Sequence (SetBlackboard value="3" output_key="speed") Act)')
    code, out, _ = run(capsys, "check", m, "--bt", t, "--spec", "G !SetBlackboard_error")
    assert code == 1 and "VIOLATED" in out, out          # 3.0 is no declared value


@pytest.mark.parametrize("table, says", [
    ('{ type = "double" }', "a double needs 'values', a non-empty list of numbers"),
    ('{ type = "double", values = [true, 1] }', "a double needs 'values'"),
    ('{ type = "double", values = [1, 1.0] }', "a value is listed twice"),
    ('{ type = "double", values = [1, inf] }', "a double's values are finite numbers"),
    ('{ type = "double", values = [1, nan] }', "a double's values are finite numbers"),
    ('{ type = "double", values = [0.5, 1], init = 2 }', "'init' must be one of its values"),
    ('{ type = "double", values = [0.5], min = 0 }', "unknown key 'min' for type double"),
])
def test_a_bad_double_is_a_located_error(table, says):
    text = DOOR.replace('door_open = "bool"', f"speed = {table}")
    with pytest.raises(MissionError, match=re.escape(says)) as e:
        parse_mission(text, "m.toml")
    assert e.value.line == text.splitlines().index(f"speed = {table}") + 1
