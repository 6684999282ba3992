"""Fuzzing the parsers and loaders through the CLI: only clean one-line errors, status 2.

Issue 6 asks for 10,000 inputs in CI; each example is ~1 ms, so these run in seconds.
"""

import string

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from smtbt.cli import main
from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree

PICKUP = load_mission("pickup")
BT_ALPHABET = "()->?<> \n\t;_" + "GotoAPickupPlacedRootC" + string.digits + "%é\x00"
LTL_ALPHABET = "()!&|-><=XFGURW _ \n" + "GotoA_sPickup_fAtAunknowntruefalse" + "%é"
TOML_PIECES = ['name = "m"\n', 'conditions = ["A", "B"]\n', 'spec = "F A"\n', "[init]\n",
               "A = true\n", "[actions.Go]\n", 'requires = ["A"]\n', 'results = ["!B"]\n',
               'on_running = ["B"]\n', "running_bound = 3\n", 'volatile = ["A"]\n',
               'spec = "G (Go_s -> F B)"\n', "[actions.A]\n", '"\n', "= \n", "[[x]]\n",
               'conditions = "A"\n', "unknown = 1\n", "\x00", "é"]

SETTINGS = dict(max_examples=2500, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def only_clean_errors(fn, *args):
    try:
        fn(*args)
    except SmtbtError as e:
        msg = str(e)
        assert msg and "\n" not in msg and "Traceback" not in msg


@pytest.mark.slow
@given(st.text(BT_ALPHABET, max_size=60))
@settings(**SETTINGS)
def test_tree_parser(text):
    only_clean_errors(parse_tree, text)


@pytest.mark.slow
@given(st.text(LTL_ALPHABET, max_size=60))
@settings(**SETTINGS)
def test_spec_parser(text):
    only_clean_errors(parse_spec, text, PICKUP)


@pytest.mark.slow
@given(st.lists(st.sampled_from(TOML_PIECES), max_size=12).map("".join))
@settings(**SETTINGS)
def test_mission_loader(text):
    only_clean_errors(parse_mission, text.encode("utf-8", "surrogatepass"), "m.toml")


@given(st.binary(max_size=80))
@settings(**SETTINGS)
def test_mission_loader_on_bytes(data):
    only_clean_errors(parse_mission, data, "m.toml")


@given(st.text(BT_ALPHABET, max_size=40), st.text(LTL_ALPHABET, max_size=30))
@example(tree="--", spec="")  # Python 3.11's argparse made ``--bt=--`` an empty list
@example(tree="(-> GotoA)", spec="--")
@settings(max_examples=300, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@pytest.mark.slow
def test_cli_check(capsys, tree, spec):
    code = main(["check", "pickup", f"--bt={tree or 'x'}", f"--spec={spec or 'x'}",
                 "--engine", "explicit"])
    out, err = capsys.readouterr()
    assert code in (0, 1, 2)
    if code == 2:
        assert err.startswith("smtbt: error: ") and err.count("\n") == 1
        assert "internal error" not in err
