"""A control or decorator node without children, held to the real BehaviorTree.CPP 4.8.2
(``behaviortreepy``): its ``VerifyXML`` refuses the XML before any tick ("The node 'X' must
have 1 or more children", "... exactly 1 child", ``src/xml_parsing.cpp`` 497-511), so
smtbt refuses it too, with the node's line and exit status 2. A childless
``<ManualSelector/>`` (ex03_ncurses; ``manual_node.cpp``'s ``selectStatus()`` is never
reached) is refused the same way: 4.8.2 registers no ManualSelector at all ("Node not
recognized"), and an application that registers it is a control as any other."""

from __future__ import annotations

import pytest

from cli_run import run

bt = pytest.importorskip("behaviortreepy")

MISSION = '''name = "childless"
semantics = "btcpp"
conditions = []
spec = "G !Act_f"
[actions.Act]
'''


def _xml(body: str) -> str:
    return (f'<root BTCPP_format="4">\n<BehaviorTree ID="Main">\n<Sequence>\n<Act/>\n{body}\n'
            f'</Sequence>\n</BehaviorTree>\n</root>\n')


def _btcpp_refusal(xml: str) -> str:
    """BT.CPP's message for the XML (it must refuse it when it creates the tree)."""
    f = bt.BehaviorTreeFactory()
    f.register_simple_action("Act", lambda node: bt.NodeStatus.SUCCESS)
    with pytest.raises(RuntimeError) as e:
        f.create_tree_from_text(xml)
    return str(e.value)


@pytest.mark.parametrize("body, btcpp", [
    ("<Fallback/>", "The node 'Fallback' must have 1 or more children"),
    ("<ReactiveSequence/>", "The node 'ReactiveSequence' must have 1 or more children"),
    ("<Inverter/>", "The node 'Inverter' must have exactly 1 child"),
    ("<ManualSelector/>", "Node not recognized: ManualSelector"),
])
def test_a_childless_inner_node_is_refused_as_btcpp_refuses_it(tmp_path, capsys, body, btcpp):
    xml = _xml(body)
    assert btcpp in _btcpp_refusal(xml) and "line 5" in _btcpp_refusal(xml)
    (tmp_path / "m.toml").write_text(MISSION)
    (tmp_path / "t.xml").write_text(xml)
    code, out, err = run(capsys, "check", str(tmp_path / "m.toml"), "--bt",
                         f"@{tmp_path / 't.xml'}")
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and ":5:" in lines[0], err
    assert f"{body.strip('</>')}> has no children" in lines[0], err


def test_a_childless_manual_selector_in_the_text_syntax_is_located():
    """In smtbt's text syntax a childless node is a bare name: the compiler says it is a
    control that needs a child, at its column, citing BT.CPP's refusal."""
    from smtbt.compiler import compile_system
    from smtbt.errors import CompileError
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    mission = parse_mission(MISSION, "m.toml")
    with pytest.raises(CompileError) as e:
        compile_system(mission, parse_tree("(Sequence Act ManualSelector)"))
    assert e.value.column == 15 and "must have 1 or more children" in e.value.message
