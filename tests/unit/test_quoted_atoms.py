"""The spec language quotes an atom that is not an identifier, so a spec can name a BT.CPP node
such as ``bt_demo_skills::Trigger`` (grammars/ltl.lark, QUOTED): the whole atom, suffix
included, between double or single quotes; ``to_text`` writes it back quoted."""

from __future__ import annotations

import pytest

from smtbt import logic as L
from smtbt.errors import SyntaxError_
from smtbt.syntax.ltl import parse_formula


@pytest.mark.parametrize("text, atoms", [
    ('G ("bt_demo_skills::Trigger_s" -> F "Move To_s")',
     {"bt_demo_skills::Trigger_s", "Move To_s"}),
    ("G !'arm/close_f'", {"arm/close_f"}),
    ('"plain_s" U plain_f', {"plain_s", "plain_f"}),     # quoting an identifier is allowed
])
def test_quoted_atoms_parse_and_print_back(text, atoms):
    f = parse_formula(text)
    assert {a.name for a in L.atoms(f)} == atoms
    assert parse_formula(L.to_text(f)) == f
    assert "'" not in L.to_text(parse_formula('G "a::b_s"'))


def test_an_identifier_prints_unquoted_and_a_name_with_a_double_quote_single_quoted():
    assert L.to_text(L.Globally(L.Atom("a_s"))) == "G a_s"
    f = L.Globally(L.Atom('say "hi"_s'))
    assert L.to_text(f) == "G 'say \"hi\"_s'" and parse_formula(L.to_text(f)) == f


@pytest.mark.parametrize("text", ['G ""', 'G "a_s', "G 'a\nb'"])
def test_bad_quotes_are_located(text):
    with pytest.raises(SyntaxError_) as e:
        parse_formula(text, "spec")
    assert e.value.line is not None and e.value.column is not None
