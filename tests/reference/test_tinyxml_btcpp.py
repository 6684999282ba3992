"""BT.CPP's tinyxml2 (behaviortreepy) decides which XML texts load; smtbt reads exactly those of
a list of lenient and broken spellings (smtbt/syntax/tinyxml.py, and two rules of BT.CPP's
VerifyXML on <root>'s children), and reads the same
attribute values (a Script writes the value into the blackboard, and BT.CPP's value is read
back)."""

from __future__ import annotations

import pytest

from btcpp_harness import btcpp_loads
from smtbt.errors import SmtbtError
from smtbt.syntax.btcpp_xml import parse_xml

bt = pytest.importorskip("behaviortreepy")

TREE = '<BehaviorTree ID="M">{}</BehaviorTree>'
CASES = {
    "-- in a comment": '<!-- a -- b -->' + TREE.format("<AlwaysSuccess/>"),
    "---> ends a comment": '<!-- a --->' + TREE.format("<AlwaysSuccess/>"),
    "a tag in a comment": '<!-- <Sequence> & -->' + TREE.format("<AlwaysSuccess/>"),
    "< in a value": TREE.format('<ScriptCondition code="1 &lt; 2 &amp;&amp; 1 < 2"/>'),
    "> in a value": TREE.format('<ScriptCondition code="2 > 1"/>'),
    "bare & in a value": TREE.format('<ScriptCondition code="true && true"/>'),
    "single quotes": TREE.format("<ScriptCondition code='1 < 2'/>"),
    "a line break in a value": TREE.format('<Script code="x:=1;\ny:=2"/>'),
    "unquoted value": TREE.format("<Repeat num_cycles=1><AlwaysSuccess/></Repeat>"),
    "duplicate attribute": TREE.format('<Repeat num_cycles="1" num_cycles="2">'
                                       '<AlwaysSuccess/></Repeat>'),
    "mismatched tag": TREE.format("<Sequence><AlwaysSuccess></Sequence>"),
    "unclosed comment": "<!-- open " + TREE.format("<AlwaysSuccess/>"),
    "< in text": TREE.format("<AlwaysSuccess/> a < b "),
    # BT.CPP's VerifyXML on <root>'s children
    "two TreeNodesModel": "<TreeNodesModel/><TreeNodesModel/>" + TREE.format("<AlwaysSuccess/>"),
    "one TreeNodesModel": "<TreeNodesModel/>" + TREE.format("<AlwaysSuccess/>"),
    "a tree without ID and a sibling": "<TreeNodesModel/><BehaviorTree><AlwaysSuccess/>"
                                       "</BehaviorTree>",
    "a tree without ID alone": "<BehaviorTree><AlwaysSuccess/></BehaviorTree>",
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_smtbt_reads_what_tinyxml2_reads(name):
    xml = f'<root BTCPP_format="4">{CASES[name]}</root>'
    loads = btcpp_loads(xml)
    try:
        parse_xml(xml, "t.xml")
        ours = True
    except SmtbtError:
        ours = False
    assert ours == loads, f"{name}: tinyxml2 {'reads' if loads else 'refuses'} it"


@pytest.mark.parametrize("value", ["n < 3", "a && b", "a &lt; b &amp;&amp; c", "x &nbsp; y",
                                   "&#65;&#x42;", "p > q"])
def test_attribute_values_are_the_ones_btcpp_reads(value):
    """SetBlackboard copies its value attribute into the blackboard: BT.CPP's string there is
    the attribute value tinyxml2 read."""
    xml = (f'<root BTCPP_format="4"><BehaviorTree ID="M"><SetBlackboard value="{value}" '
           f'output_key="out"/></BehaviorTree></root>')
    board = bt.Blackboard.create()
    tree = bt.BehaviorTreeFactory().create_tree_from_text(xml, board)
    tree.tick_once()
    ours = dict(parse_xml(xml, "t.xml").attrs)["value"]
    assert ours == board.get_string("out")
