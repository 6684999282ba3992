"""smtbt's script evaluator (smtbt/script/) against the real BehaviorTree.CPP 4.8.2
(``behaviortreepy``): for seeded random scripts on random typed blackboards, whether the script
parses, the error or status of a ``Script`` and of a ``ScriptCondition`` node, and every
blackboard entry afterwards (kind and value) are what BT.CPP does. BT.CPP's behaviour is read
from BT.CPP (tests/btcpp_script.py), never from our model.
"""

from __future__ import annotations

import collections

import pytest

pytest.importorskip("behaviortreepy")

from btcpp_script import run_btcpp, same_read  # noqa: E402
from script_gen import ScriptGen, token_soup  # noqa: E402

from smtbt.script import Entry, ScriptSyntaxError, condition, kind, parse_script, run  # noqa: E402

N_RANDOM = 1000


def ours(code: str, init, node: str):
    """Our prediction in the shape of a BtRun: (parsed, status, error?, blackboard)."""
    board = {k: Entry(int(v) if t == "bool" else v, t if t != "string" else None)
             for k, (t, v) in init.items()}
    if code == "":
        # script_node.h 49-59 / script_condition.h 51-60: the cached script starts as "", so
        # code="" is never parsed: Script succeeds without running, ScriptCondition calls
        # an empty std::function (the node layer owns this; the parser refuses "")
        if node == "Script":
            return True, "SUCCESS", None, _read(board)
        return True, None, "bad_function_call", _read(board)
    try:
        script = parse_script(code, "test.xml", 1, 1)
    except ScriptSyntaxError as e:
        return False, None, e.message, _read(board)
    outcome = run(script, board)
    if node == "Script":
        status = "SUCCESS" if outcome.ok else None
        return True, status, outcome.error, _read(outcome.blackboard)
    verdict = condition(outcome)
    if isinstance(verdict, str):
        return True, None, verdict, _read(outcome.blackboard)
    return True, "SUCCESS" if verdict else "FAILURE", None, _read(outcome.blackboard)


def _read(board):
    return {k: (kind(e.value), e.value) for k, e in board.items()}


def mismatch(code: str, init, node: str, real=None) -> str | None:
    """None when we agree with BT.CPP on ``code``, else a description of the difference."""
    real = real or run_btcpp(code, init, node)
    parsed, status, error, board = ours(code, init, node)
    if parsed != real.parsed:
        return f"parsed: ours {parsed} ({error}), BT.CPP {real.parsed} ({real.error})"
    if not parsed:
        return None
    if status != real.status:
        return (f"status: ours {status} ({error}), BT.CPP {real.status} "
                f"({(real.error or '').splitlines()[-1:]})")
    if set(board) != set(real.blackboard) or not all(
            same_read(board[k], real.blackboard[k]) for k in board):
        return f"blackboard: ours {board}, BT.CPP {real.blackboard}"
    return None


# Each line probes one corner (docs/blackboard.md, "Scripts"); BT.CPP decides.
CORNERS = [
    ("x := 3", {}), ("x := -3", {}), ("x := +3", {}), ("x := 1 + 2", {}), ("x := true", {}),
    ("x := trueValue", {}), ("falsey := 1", {}), ("x := 1; x = '5'", {}),
    ("x := 1; x = 2.5", {}), ("x := 1; x = 2.0", {}), ("x := 1; x += 0.5", {}),
    ("x := 'a' .. 1", {}), ("x := 1.5 .. ''", {}), ("x := 1 .. 2", {}), ("x := !1 + 1", {}),
    ("x := -1 | 1", {}), ("x := 1 + 2 .. 'a'", {}), ("x := 'a' .. -1", {}),
    ("x := 1 < 2 < 3", {}), ("x := 3 > 2 > 1", {}), ("x := 1 ? 2 : 3 ? 4 : 5", {}),
    ("a := b := 1", {}), ("a := 1 + (b := 2)", {}), ("x := 1 || 0 && 0", {}),
    ("x := 2 && 1", {}), ("x := 2.0 && 1", {}), ("x := 'abc' ? 1 : 2", {}),
    ("x := '5' ? 1 : 2", {}), ("x := '5abc' == 5", {}), ("x := ' 5' == 5", {}),
    ("x := '0x10' == 16", {}), ("x := 'true' == 1", {}), ("x := 10 / 0", {}),
    ("x := 0/0; y := x == x; z := x != x; w := x < 1; v := x > 1", {}),
    ("x := 1/0; y := x == x", {}), ("x := 0/0 .. ''", {}), ("x := 0x10", {}), ("x := 3abc", {}),
    ("x := 65.", {}), ("x := 9223372036854775807", {}), ("x := 9223372036854775808", {}),
    ("x := 9223372036854775807 + 1", {}), ("x := ~5.5", {}), ("y := 1; x := @y", {}),
    ("@y := 1", {}), ("x := 1;", {}), ("x := 1;; y := 2", {}), (" ", {}),
    ("x := 1\ny := 2", {}), ("x := 1;\ny := 2", {}), ("x := (1 +\n 2)", {}),
    ("x := 1 \\\n + 2", {}), ("x := 1e400", {}), ("x := 1 > 2 < (y := 5)", {}),
    ("x := 1 < 2 < (y := 5)", {}), ("1 + 2 := 3", {}), ("x := 1; (x) := 2", {}),
    ("x := 1 ? y := 2 : 3", {}), ("x := 1 + 1 ? 1 | 2 : 3", {}), ("x := 1 + 1 ? 1 : 3 | 1", {}),
    ("x := 'B' < 'a'", {}), ("x := 5; x += 'a'", {}), ("x := 'a'; x += 3", {}),
    ("x := 2; x *= '3'", {}), ("x := 1; x /= 0", {}), ("x := y", {}), ("x := y ? 1 : 2", {}),
    ("x := 1 == 1.0000001", {}), ("x := 1 == 1.001", {}), ("x := é := 1", {}), ("é := 1", {}),
    ("x := 'é'", {}), ("x := 1\r", {}), ("x := (1\r)", {}), ("x := 1\r\n", {}),
    ("x := 007", {}), ("x := 0X1f", {}), ("x := +1.5", {}), ("x := + 1", {}), ("x := 1e+3", {}),
    ("x := -'a'", {}), ("x := 'a' - 'b'", {}), ("x := 1 & 1.5", {}), ("x := 4.0 & 5", {}),
    ("s = 5", {"s": ("string", "hi")}), ("s += 'yo'", {"s": ("string", "hi")}),
    ("s += 1", {"s": ("string", "hi")}), ("s -= 'a'", {"s": ("string", "hi")}),
    ("i = 'abc'", {"i": ("int", 3)}), ("i = '12abc'", {"i": ("int", 3)}),
    ("i = ' 12'", {"i": ("int", 3)}), ("i = '+12'", {"i": ("int", 3)}),
    ("i = '3000000000'", {"i": ("int", 3)}), ("i = 5000000000", {"i": ("int", 3)}),
    ("i += 0.5", {"i": ("int", 3)}), ("i = 'true'", {"i": ("int", 3)}),
    ("b = 'true'", {"b": ("bool", True)}), ("b = 'TRUE'", {"b": ("bool", True)}),
    ("b = 'yes'", {"b": ("bool", True)}), ("b = 2", {"b": ("bool", True)}),
    ("b = !b", {"b": ("bool", True)}), ("b && true", {"b": ("bool", True)}),
    ("d = 'abc'", {"d": ("double", 1.5)}), ("d = ' 2.5'", {"d": ("double", 1.5)}),
    ("d = '2.5x'", {"d": ("double", 1.5)}), ("d = 'inf'", {"d": ("double", 1.5)}),
    ("d = '1e400'", {"d": ("double", 1.5)}), ("d = 3", {"d": ("double", 1.5)}),
    ("d = 2 ** 3", {"d": ("double", 1.5)}), ("i := 'x'", {"i": ("int", 3)}),
    ("i = i * 1000000000", {"i": ("int", 3)}), ("i *= 1000000000", {"i": ("int", 3)}),
    ("", {}), ("x", {}), ("1", {}), ("0", {}), ("2", {}), ("-1", {}), ("0.5", {}), ("-0.5", {}),
    ("'a'", {}), ("x := 1; x", {}), ("x := y; x", {}),
    # associativity: + - * / are right associative in BT.CPP 4.8.2, & | ^ and .. left
    ("x := 1 - 2 + 3", {}), ("x := 8 / 2 / 2", {}), ("x := 8 / 2 * 2", {}),
    ("x := 10 - 2 - 3 - 4", {}), ("x := 2 * 3 - 4 * 5 + 1", {}), ("x := 2 / 2 * 3 - 1 - 1", {}),
    ("x := 1 ^ 1 | 1", {}), ("x := 1 | 1 ^ 1", {}), ("x := 3 & 1 | 2 ^ 2", {}),
    ("x := 1 .. 2 .. 'a'", {}), ("x := 'a' .. 1 .. 2", {}), ("x := -2 - 3 - 4", {}),
    ("x := 1 || 0 && 0", {}), ("x := 0 && 0 || 1", {}),
    # claims of docs/blackboard.md
    ("x := -9007199254740993", {}), ("x := 9007199254740993 + 0", {}),
    ("x := 9223372036854775807 == 1", {}), ("x := 1; x *= 1e19", {}),
    ("x := 1/0; y := x == x; z := x < x", {}), ("x := '0' ? 1 : 2", {}),
    ("x := '' ? 1 : 2", {}), ("x := 3.0", {}), ("x := 3", {}), ("x := 1 + 2", {}),
    ("x := 0/0; y := x < 1; z := x > 1; w := x <= 1; v := x >= 1", {}),
    ("x := 'b' >= 'a'", {}), ("x := 'ab' <= 'a'", {}), ("x := 'a' != 'a'", {}),
    ("x := 1; x = '1e3'", {}), ("x := 1; x = 'true'", {}), ("x := 1.5; x = 'abc'", {}),
    ("x := 's'; x = 1", {}), ("x := y", {}), ("x := y; x = 'a'", {}), ("x := y; x = 2", {}),
    ("x := 1 + 2 := 3", {}), ("(x) := 1", {}), ("x := (1 ? 2 : 3) ? 4 : 5", {}),
    ("x := 2 ? 2 : 3", {}), ("x := -1 ? 2 : 3", {}), ("x := 0.5 ? 2 : 3", {}),
    ("b = b + 1", {"b": ("bool", False)}), ("b := 'x'", {"b": ("bool", False)}),
    ("b = 'False'", {"b": ("bool", True)}), ("b = '0'", {"b": ("bool", True)}),
    ("d = '0x1p3'", {"d": ("double", 1.5)}), ("d = 'nan'", {"d": ("double", 1.5)}),
    ("d += '1'", {"d": ("double", 1.5)}), ("i = '-7'", {"i": ("int", 3)}),
    ("i = '2147483648'", {"i": ("int", 3)}), ("i = 2147483648", {"i": ("int", 3)}),
    ("s = 'x'; s = s .. 1 .. 2.5", {"s": ("string", "")}), ("s == ''", {"s": ("string", "")}),
    ("s == 0", {"s": ("string", "")}), ("s == 0", {"s": ("string", "0")}),
    ("s ? 1 : 2", {"s": ("string", "1.5")}), ("s", {"s": ("string", "")}),
    ("@s := 'q'; s", {"s": ("string", "")}), ("@u = 1", {}), ("x := @u", {}),
    # white space: ascii::space inside ( ) and the middle of ?:, not elsewhere; identifiers
    ("x := 1 ? 2\f : 3", {}), ("x := 1 ?\f2 : 3", {}), ("x := 1 ? 2 :\f3", {}),
    ("x := 1\f? 2 : 3", {}), ("x := (1)\f", {}), ("x := (\f1)", {}), ("\fx := 1", {}),
    ("x := '\f'", {}), ("x := 1 ? (2\v) : 3", {}), ("x := 1\r\n", {}), ("x := 1 ?\r2 : 3", {}),
    ("x² := 1", {}), ("x := x²", {}), ("xé := 1", {}), ("@é := 1", {}), ("@1 := 2", {}),
    ("ǅ := 1", {}), ("x_1 := 1", {}), ("_ := 1", {}), ("@ := 1", {}), ("x@ := 1", {}),
    # leading zeros (Python's int() refuses 4300+ digits; lexy and from_chars skip them)
    ("x := 0000000000000000000000007", {}), ("x := " + "0" * 60 + "9223372036854775807", {}),
    ("x := 0x0000000000000000000001", {}), ("x := 00.5", {}),
    ("i = '0000000000000000000000000012'", {"i": ("int", 3)}),
    ("i = '-0000000000000000000000000012'", {"i": ("int", 3)}), ("i = '-0'", {"i": ("int", 3)}),
]


@pytest.mark.parametrize("node", ["Script", "ScriptCondition"])
def test_corners_as_btcpp(node):
    bad = [(code, init, m) for code, init in CORNERS
           if (m := mismatch(code, init, node)) is not None]
    assert not bad, "\n".join(f"{c!r} {i}: {m}" for c, i, m in bad)


def test_random_scripts_as_btcpp():
    gen = ScriptGen(20261224)
    bad, seen = [], collections.Counter()
    for _ in range(N_RANDOM):
        init, code = gen.case()
        for node in ("Script", "ScriptCondition"):
            real = run_btcpp(code, init, node)
            m = mismatch(code, init, node, real)
            if m is not None:
                bad.append(f"{node} {code!r} {init}: {m}")
            seen[node, "parse error" if not real.parsed else real.status or "tick error"] += 1
    assert not bad, f"{len(bad)} of {2 * N_RANDOM} differ:\n" + "\n".join(bad[:15])
    # the sample covers every outcome, each in a fair share (per 700 scripts: Script 183
    # SUCCESS / 419 tick errors / 98 parse errors; ScriptCondition 74 SUCCESS / 79 FAILURE)
    wanted = [("Script", "SUCCESS"), ("Script", "tick error"), ("Script", "parse error"),
              ("ScriptCondition", "SUCCESS"), ("ScriptCondition", "FAILURE")]
    assert all(seen[k] >= N_RANDOM // 20 for k in wanted), seen


def test_token_soup_parses_as_btcpp():
    """Random sequences of tokens: what BT.CPP parses, we parse (and then run alike)."""
    import random
    r = random.Random(7)
    bad, parsed = [], 0
    for _ in range(1500):
        code = token_soup(r)
        real = run_btcpp(code, {"x": ("int", 1)}, "Script")
        parsed += real.parsed
        m = mismatch(code, {"x": ("int", 1)}, "Script", real)
        if m is not None:
            bad.append(f"{code!r}: {m}")
    assert not bad, f"{len(bad)} differ:\n" + "\n".join(bad[:20])
    assert parsed >= 40      # seed 7: 66 of 1500 parse


PRE = {"_skipIf": ("SKIPPED", "FAILURE"), "_successIf": ("SUCCESS", "FAILURE"),
       "_failureIf": ("FAILURE", "FAILURE"), "_while": ("FAILURE", "SKIPPED")}


@pytest.mark.parametrize("attr", sorted(PRE))
def test_precondition_attributes_share_the_truth(attr):
    """tree_node.cpp 187-238: _skipIf, _successIf, _failureIf and _while take the script's
    cast<bool>() as ScriptCondition does; what an AlwaysFailure returns (or the exception)
    follows from smtbt.script.condition."""
    gen = ScriptGen(99)
    cases = [("x := 1", {}), ("x := 0", {}), ("x := 2", {}), ("x := -1", {}), ("x := 0.5", {}),
             ("x := 'a'", {}), ("x := 0/0", {}), ("x := 1 .. 2", {}), ("x := 3.0", {})]
    cases += [tuple(reversed(gen.case())) for _ in range(60)]
    bad = []
    for code, init in cases:
        real = run_btcpp(code, init, attr)
        parsed, status, error, _ = ours(code, init, "ScriptCondition")
        want = ("unparsed" if not parsed else None if status is None else
                PRE[attr][0] if status == "SUCCESS" else PRE[attr][1])
        got = real.status if real.parsed else "unparsed"
        if got != want:
            bad.append(f"{code!r} {init}: BT.CPP {got} ({real.error}), ours {want} ({error})")
    assert not bad, "\n".join(bad[:10])



# -- a declared variable's entry is the one the application's Blackboard::set<T> makes -------

# (declaration, the setter docs/blackboard.md says the application used, a value) per type
DECLARED = [
    ({"type": "bool"}, "bool", True),
    ({"type": "int", "min": -2, "max": 9}, "int", 3),
    ({"type": "string", "values": ["a", "kitchen"]}, "string", "kitchen"),
    ({"type": "double", "values": [0.5, 1, 2.5]}, "double", 2.5),
]
# scripts whose outcome depends on the entry's C++ type and converter (operators.hpp 558-663)
PROBES = ["x = '5'", "x = '1.5x'", "x = 'abc'", "x = ''", "x := 1", "x := 2.5", "x += 1",
          "x += 'a'", "x := 'kitchen'", "x = true", "x == 1", "x == '2.5'", "x"]


@pytest.mark.parametrize("table, setter, value", DECLARED)
def test_a_declared_variables_entry_is_the_applications(table, setter, value):
    """``Declared.entry`` (smtbt/script/domains.py) is what the application's
    ``Blackboard::set<T>`` creates: on probes that depend on the entry's C++ type and string
    converter, our evaluator on that entry does what BT.CPP does on a blackboard filled with
    the ``set_<T>`` the docs name (a Script and a ScriptCondition each)."""
    from smtbt.script.domains import declare
    d = declare("x", table)
    entry = d.entry(d.index(int(value) if setter == "bool" else
                            float(value) if setter == "double" else value))
    bad = []
    for code in PROBES:
        for node in ("Script", "ScriptCondition"):
            real = run_btcpp(code, {"x": (setter, value)}, node)
            try:
                script = parse_script(code, "test.xml", 1, 1)
            except ScriptSyntaxError:
                continue
            outcome = run(script, {"x": entry})
            ok = outcome.ok if node == "Script" else condition(outcome)
            status = (("SUCCESS" if ok else None) if node == "Script" else
                      None if isinstance(ok, str) else "SUCCESS" if ok else "FAILURE")
            board = {k: (kind(e.value), e.value) for k, e in outcome.blackboard.items()}
            if status != real.status or not same_read(board["x"], real.blackboard["x"]):
                bad.append((code, node, status, board["x"], real.status, real.blackboard["x"]))
    assert not bad, bad


SET_VALUES = ["2.5", "1", "5", "abc", "kitchen", "true", "1.5x"]


@pytest.mark.parametrize("table, setter, value", DECLARED)
def test_set_blackboard_into_a_declared_variable_is_btcpps(table, setter, value):
    """``<SetBlackboard value=V output_key="x"/>`` on the entry ``set_<T>`` made: the compiled
    system's one step from ``x``'s start value ends where BT.CPP's tick does: the value
    BT.CPP holds then (a declared value), a stop outside the domain where BT.CPP's value is
    no declared value (or the entry is emptied), an error stop where BT.CPP throws."""
    import behaviortreepy as bt
    from btcpp_script import _probe
    from blackboard_gen import mission_text
    from smtbt.compiler import compile_system
    from smtbt.explore import stepper
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    from smtbt.system import DOMAIN, ERROR
    decl = dict(table, init=value)
    mission = parse_mission(mission_text([("x", table["type"], decl)]), "m.toml")
    bad = []
    for v in SET_VALUES:
        board = bt.Blackboard.create()
        getattr(board, f"set_{setter}")("x", value)
        xml = (f'<root BTCPP_format="4"><BehaviorTree ID="M"><SetBlackboard value="{v}" '
               f'output_key="x"/></BehaviorTree></root>')
        try:
            bt.BehaviorTreeFactory().create_tree_from_text(xml, board).tick_exactly_once()
            thrown = False
        except Exception:  # noqa: BLE001 - whatever BT.CPP threw is the observation
            thrown = True
        real = _probe(board)["x"]
        system = compile_system(mission, parse_tree(f'(SetBlackboard value="{v}" '
                                                    f'output_key=x)'))
        st = stepper(system)
        start = next(iter(st.initial()))       # x's init: one start state
        (_, (nloc, _, nvals, _)), *_ = st.successors(start)
        kind_ = system.locations[nloc].kind
        d = mission.variable("x")
        if thrown:
            ok = kind_ == ERROR
        elif kind_ == DOMAIN:       # BT.CPP's value must be off the declared set
            ok = real[0] == "empty" or d.index(real[1] if d.type != "bool" else
                                                 int(real[1])) is None
        else:
            ours = d.values[nvals[system.var_names.index("x")]]
            want = (("string", ours) if d.type == "string" else ("double", float(ours))
                    if d.type == "double" else ("int", int(ours)))
            ok = kind_ not in (ERROR, DOMAIN) and same_read(want, real)
        if not ok:
            bad.append((v, kind_, thrown, real))
    assert not bad, bad
