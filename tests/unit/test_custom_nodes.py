"""A mission's own inner nodes, ``[nodes.NAME]``: ``like`` a library node, or ``opaque``.

The located errors of a bad table or a tree that disagrees with it; a ``like`` node checks as
the node it names; and the soundness of ``opaque`` (docs/semantics.md, "Opaque custom nodes"):
on random trees and random specs, a verdict HOLDS with an opaque node in place of a library
node of its kind implies HOLDS with that library node, for every decorator and control.
"""

from __future__ import annotations

import random
import subprocess
import sys

import pytest

from btcpp_gen import MISSION_TEXT, random_spec, random_tree
from smtbt.compiler import compile_system
from smtbt.errors import CompileError, MissionError, SmtbtError
from smtbt.mission_loader import parse_mission
from smtbt.nodes import LIBRARY, lookup
from smtbt.nodes.custom import use_mission_nodes
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.tree import Leaf, Node, Tree, to_text
from smtbt.verify import Verdict, check

NODES = '''
[nodes.ForEach]
kind = "decorator"
like = "Repeat"
[nodes.Gate]
kind = "decorator"
opaque = true
[nodes.Mix]
kind = "control"
opaque = true
'''
MISSION = parse_mission(MISSION_TEXT + NODES, "custom.toml")


@pytest.fixture(autouse=True)
def _nodes():
    """The library has this mission's nodes (another module's mission may have replaced
    them since this one was read)."""
    use_mission_nodes(MISSION.custom_nodes)


def _error(text: str) -> MissionError:
    with pytest.raises(MissionError) as e:
        parse_mission(MISSION_TEXT + text, "bad.toml")
    return e.value


def test_a_like_node_checks_as_the_node_it_names():
    for tree in ("(Sequence (ForEach num_cycles=2 A) C1)",
                 "(ForEach num_cycles=-1 (Fallback A B))"):
        mine = compile_system(MISSION, parse_tree(tree))
        theirs = compile_system(MISSION, parse_tree(tree.replace("ForEach", "Repeat")))
        for spec in ("F A_s", "G F A_s", "G !B_h", "F G C1", "G (A_s -> F B_s)"):
            f = parse_spec(spec, MISSION)
            assert check(mine, f).verdict == check(theirs, f).verdict, (tree, spec)
    assert lookup("ForEach").ports == LIBRARY["Repeat"].ports


def _line(text: str, line: str) -> int:
    return (MISSION_TEXT + text).splitlines().index(line) + 1


def test_bad_tables_are_located_errors():
    bad = '[nodes.ForEach]\nkind = "decorator"\nlike = "Repeet"\n'
    e = _error(bad)
    assert e.line == _line(bad, 'like = "Repeet"') and "like = 'Repeet' is not a library decorator" in e.message
    e = _error('[nodes.ForEach]\nkind = "decorator"\nlike = "Sequence"\n')
    assert "'Sequence' is a control, not a decorator" in e.message and e.line == \
        _line(bad, 'like = "Repeet"')
    e = _error('[nodes.ForEach]\nkind = "leaf"\nopaque = true\n')
    assert "kind must be" in e.message and e.line == _line(bad, 'like = "Repeet"') - 1
    e = _error('[nodes.ForEach]\nkind = "control"\n')
    assert "either like" in e.message
    e = _error('[nodes.Sequence]\nkind = "control"\nopaque = true\n')
    assert "a node of the library already" in e.message
    e = _error('[nodes.A]\nkind = "control"\nopaque = true\n')
    assert "an action or condition" in e.message
    e = _error('[nodes.Fx]\nkind = "control"\nlike = "Sequence"\nticks = 3\n')
    assert "ticks bounds an opaque node" in e.message


def test_a_tree_that_disagrees_with_the_kind_is_a_located_error():
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="T">\n'
           '  <Gate><A/><B/></Gate>\n</BehaviorTree></root>')
    tree = parse_xml(xml, "t.xml", MISSION)
    with pytest.raises(CompileError) as e:
        compile_system(MISSION, tree, "t.xml")
    assert e.value.line == 2 and "Gate" in e.value.message and "decorator" in e.value.message
    with pytest.raises(SmtbtError) as e:      # the XML reader: an inner node with none
        parse_xml(xml.replace("<Gate><A/><B/></Gate>", "<Sequence><Gate/></Sequence>"),
                  "t.xml", MISSION)
    assert e.value.line == 2 and "<Gate> has no children" in e.value.message
    with pytest.raises(CompileError) as e:      # the BT text: a leaf named after it
        compile_system(MISSION, parse_tree("(Sequence Gate A)"))
    assert "custom decorator of the mission ([nodes.Gate])" in e.value.message


def test_the_cli_says_one_located_line_and_exits_2(tmp_path):
    mission = tmp_path / "m.toml"
    mission.write_text(MISSION_TEXT + '[nodes.ForEach]\nkind = "decorator"\nlike = "Nope"\n')
    out = subprocess.run([sys.executable, "-c", "from smtbt.cli import entry; entry()", "check",
                          str(mission), "--bt", "(ForEach A)"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2, out.stderr
    lines = out.stderr.strip().splitlines()
    line = _line('[nodes.ForEach]\nkind = "decorator"\nlike = "Nope"\n', 'like = "Nope"')
    assert len(lines) == 1 and f" {mission}:{line}:" in lines[0], lines
    assert "'Nope' is not a library decorator" in lines[0] and "Traceback" not in out.stderr


# -- soundness of opaque ----------------------------------------------------------------------

def _params(kind: str, rng: random.Random, n: int) -> tuple:
    t = LIBRARY[kind]
    if hasattr(t.generate, "attrs"):
        return t.generate.attrs(rng, n)
    return tuple((p.name, "1") for p in t.ports if p.default is None)


def _inner(tree: Tree, category: str, max_children: int) -> list[tuple[int, ...]]:
    """Paths to the tree's nodes of ``category`` with at most ``max_children`` children."""
    out, stack = [], [(tree, ())]
    while stack:
        t, path = stack.pop()
        if isinstance(t, Node):
            ntype = lookup(t.kind)
            if ntype is not None and ntype.category == category and \
                    len(t.children) <= max_children:
                out.append(path)
            stack += [(c, path + (i,)) for i, c in enumerate(t.children)]
    return out


def _replace(tree: Tree, path: tuple[int, ...], kind: str, attrs: tuple) -> Tree:
    if not path:
        assert isinstance(tree, Node)
        return Node(kind, tree.children, attrs)
    assert isinstance(tree, Node)
    kids = list(tree.children)
    kids[path[0]] = _replace(kids[path[0]], path[1:], kind, attrs)
    return Node(tree.kind, tuple(kids), tree.attrs)


def _library(category: str) -> list[str]:
    return [n for n, t in LIBRARY.items() if t.category == category and n not in
            ("SubTree", "Precondition", "ForEach", "Gate", "Mix")]


def _implied(category: str, opaque: str, seeds: range, max_children: int) -> tuple[int, int]:
    held = checked = 0
    for seed in seeds:
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 3), ["A", "B", "D", "C1", "C2"])
        spots = _inner(tree, category, max_children)
        if not spots:
            continue
        spot = rng.choice(spots)
        try:
            loose = compile_system(MISSION, _replace(tree, spot, opaque, ()))
        except CompileError:
            continue
        specs = [random_spec(rng, tree) for _ in range(3)]
        verdicts = [check(loose, f, "explicit").verdict for f in specs]
        for kind in _library(category):
            concrete = _replace(tree, spot, kind, _params(kind, rng, 1))
            try:
                system = compile_system(MISSION, concrete)
            except CompileError:
                continue
            for f, v in zip(specs, verdicts):
                if v is Verdict.HOLDS:
                    held += 1
                    assert check(system, f, "explicit").verdict is Verdict.HOLDS, \
                        (to_text(concrete), f)
            checked += 1
    return held, checked


def test_opaque_decorator_verdicts_are_implied_by_every_library_decorator():
    held, checked = _implied("decorator", "Gate", range(40), 1)
    assert checked >= 100 and held >= 30, (held, checked)


@pytest.mark.slow
def test_opaque_control_verdicts_are_implied_by_every_library_control():
    held, checked = _implied("control", "Mix", range(25), 2)
    assert checked >= 60 and held >= 20, (held, checked)


def test_the_opaque_model_is_not_everything():
    """It is an over-approximation of the kind, not of anything: a decorator only ticks its
    child, so a leaf outside it still runs as the tree says."""
    system = compile_system(MISSION, parse_tree("(Sequence D (Gate A))"))
    assert check(system, parse_spec("G (A_s -> !C2 | C2)", MISSION), "explicit").verdict \
        is Verdict.HOLDS
    assert check(system, parse_spec("F A_s", MISSION), "explicit").verdict is Verdict.VIOLATED
    assert check(system, parse_spec("G F D_s", MISSION), "explicit").verdict is Verdict.VIOLATED
    assert check(system, parse_spec("F D_s", MISSION), "explicit").verdict is Verdict.HOLDS
    assert isinstance(parse_tree("(Gate A)"), Node) and Leaf("A") is not None


def test_repair_never_edits_inside_an_opaque_node():
    from smtbt.repair.neighbours import edits, vocabulary
    tree = parse_tree("(Sequence (Mix A C2) (Gate B) D)")
    vocab = vocabulary(MISSION, tree)
    assert all(t.kind not in ("Mix", "Gate") for t in vocab.controls + vocab.decorators)
    found = list(edits(tree, vocab))
    assert found and all(len(e.path) < 2 for e in found), \
        [e for e in found if len(e.path) >= 2][:3]
    inside = [e for e in found if e.path in ((0,), (1,)) and e.kind in
              ("replace-node", "unwrap", "insert", "swap")]
    assert not inside, inside[:3]
    assert any(e.kind == "delete" and e.path == (0,) for e in found)   # kept, moved, deleted whole
    assert not any(e.kind == "move" and e.to in ((0,), (1,)) for e in found)


def test_the_btcpp_export_writes_an_opaque_node_as_a_placeholder():
    from smtbt.export.btcpp_xml import to_xml
    system = compile_system(MISSION, parse_tree("(Sequence (Gate name=g D) "
                                                "(ForEach num_cycles=2 A))"))
    xml = to_xml(system)
    assert '<Repeat name="g" num_cycles="1">' in xml
    assert not any(line.lstrip().startswith("<Gate") for line in xml.splitlines())
    assert "Gate: an opaque custom decorator" in xml
    assert '<ForEach num_cycles="2">' in xml          # a like node: its own name, registered


def test_the_soundness_property_can_fail():
    """A decorator that is not an over-approximation (a pass-through) in the opaque node's
    place is caught: some verdict HOLDS for it and not for a library decorator."""
    from smtbt.nodes import NodeType, Without, registered
    from smtbt.nodes.base import COMPLETED, Return, Tick

    def resume(c, i, status):
        if status in COMPLETED:
            c.reset_children()
        return Return(status)
    same = NodeType("PassThrough", "decorator", "tests/unit/test_custom_nodes.py",
                    min_children=1, max_children=1, enter=lambda c: Tick(0), resume=resume,
                    can_skip=lambda p, kids: kids[0], description="passes its child's status",
                    pytrees=Without("a test's"), generate=Without("a test's"))
    with registered(same), pytest.raises(AssertionError):
        _implied("decorator", "PassThrough", range(40), 1)


@pytest.mark.slow
def test_init_writes_opaque_tables_for_unknown_inner_nodes():
    from smtbt.init_mission import skeleton_toml
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="T">\n<Sequence>\n'
           '  <ForEachPose poses="{p}"><MoveTo/></ForEachPose>\n'
           '  <WaitAll><IsReady/></WaitAll>\n</Sequence>\n</BehaviorTree></root>')
    toml = skeleton_toml(xml, "proj.xml")
    assert '[nodes.ForEachPose]\nkind = "decorator"\nopaque = true' in toml
    assert '[nodes.WaitAll]\nkind = "decorator"' in toml      # one child at its one use
    assert "# ForEachPose (line 3, 1 use)" in toml
    mission = parse_mission(toml, "proj.toml")
    assert [c.name for c in mission.custom_nodes] == ["ForEachPose", "WaitAll"]
    system = compile_system(mission, parse_xml(xml, "proj.xml", mission))
    assert check(system, mission.spec).verdict in (Verdict.HOLDS, Verdict.VIOLATED)


def test_a_node_name_is_any_name_bt_cpp_registers():
    text = '[nodes."bt_demo::ForEach"]\nkind = "decorator"\nlike = "Repeat"\n'
    mission = parse_mission(MISSION_TEXT + text, "names.toml")
    assert mission.custom_nodes[0].name == "bt_demo::ForEach"
    e = _error('[nodes." Loop"]\nkind = "decorator"\nopaque = true\n')
    assert "node name ' Loop' starts or ends with a space" in e.message
