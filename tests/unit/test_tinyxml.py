"""What tinyxml2 reads and expat refuses is read (smtbt/syntax/tinyxml.py), with every
position kept: ``--`` in a comment, ``<`` in an attribute value, a bare ``&`` or an unknown
entity (kept as text). tests/reference/test_tinyxml_btcpp.py asks BT.CPP's tinyxml2."""

from __future__ import annotations

import pytest

from smtbt.errors import SyntaxError_
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.syntax.tinyxml import AMP, LT, expat_text

HEAD = '<root BTCPP_format="4">\n<BehaviorTree ID="M">\n'
TAIL = '\n</BehaviorTree>\n</root>\n'


def tree(body: str, comment: str = ""):
    return parse_xml(HEAD.replace("\n<Beh", comment + "\n<Beh", 1) + body + TAIL, "t.xml")


@pytest.mark.parametrize("comment", ["<!-- a -- b -->", "<!-- a --->", "<!---->",
                                     "<!-- <Sequence> & -->", "<!--\n-- two lines --\n-->"])
def test_comments_end_at_the_first_close(comment):
    t = tree('<Sequence><AlwaysSuccess/><AlwaysFailure/></Sequence>', comment)
    assert t.kind == "Sequence"
    assert t.pos.line == 3 + comment.count("\n")


@pytest.mark.parametrize("code, value", [
    ("n < 3", "n < 3"), ("a && b", "a && b"), ("a &lt; b &amp;&amp; c", "a < b && c"),
    ("x &nbsp; y", "x &nbsp; y"), ("&#65;&#x42;", "AB"), ("a > b", "a > b"),
])
def test_attribute_values_are_tinyxml2s(code, value):
    t = tree(f'<Sequence><ScriptCondition code="{code}"/><AlwaysSuccess/></Sequence>')
    assert dict(t.children[0].attrs)["code"] == value
    t = tree(f"<Sequence><ScriptCondition code='{code}'/><AlwaysSuccess/></Sequence>")
    assert dict(t.children[0].attrs)["code"] == value


def test_positions_after_a_rewritten_value_are_the_files():
    t = tree('<Sequence><ScriptCondition code="a < b && c"/><AlwaysSuccess/></Sequence>')
    assert (t.children[1].pos.line, t.children[1].pos.column) == (3, 47)   # 10 + 36 + 1
    assert len(expat_text('<a x="<&"/>')) == len('<a x="<&"/>')


def test_a_text_holding_the_placeholders_gets_entities():
    text = f'<a x="{LT} < &"/>'
    assert expat_text(text) == f'<a x="{LT} &lt; &amp;"/>'
    assert expat_text(f"<a>{AMP}</a>") == f"<a>{AMP}</a>"


@pytest.mark.parametrize("body, line, column, what", [
    ("<AlwaysSuccess x=1/>", 3, 18, "not well-formed"),            # unquoted: tinyxml2 too
    ('<Repeat a="1" a="2"><AlwaysSuccess/></Repeat>', 3, 15, "duplicate attribute"),
    ("<Sequence><AlwaysSuccess></Sequence>", 3, 28, "mismatched tag"),
])
def test_what_tinyxml2_refuses_stays_refused(body, line, column, what):
    with pytest.raises(SyntaxError_) as e:
        tree(body)
    assert (e.value.line, e.value.column) == (line, column) and what in e.value.message


def test_an_unclosed_comment_is_located():
    with pytest.raises(SyntaxError_) as e:
        parse_xml('<root BTCPP_format="4">\n<!-- open\n<BehaviorTree ID="M"/>', "t.xml")
    assert e.value.line is not None


from hypothesis import given, settings, strategies as st  # noqa: E402

from smtbt.errors import SmtbtError  # noqa: E402

_PIECES = st.sampled_from(['<', '>', '"', "'", '&', '-', '!', '?', '=', ' ', '\n', 'a', '/',
                           '<!--', '-->', '<![CDATA[', ']]>', '&amp;', '&#65;', '&nbsp;',
                           '<root BTCPP_format="4">', '</root>', '<BehaviorTree ID="M">',
                           '</BehaviorTree>', '<AlwaysSuccess/>', ' x="', '"/>'])


@settings(max_examples=300, deadline=None)
@given(st.lists(_PIECES, max_size=30).map("".join))
def test_any_text_keeps_its_length_and_fails_only_located(text):
    assert len(expat_text(text)) == len(text)
    try:
        parse_xml(text, "t.xml")
    except SmtbtError as e:
        assert e.line is None or e.line >= 1
