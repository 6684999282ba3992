"""BehaviorTree.CPP XML: round trips, located import errors, and conformance with the real BT.CPP.

Conformance: every exported tree is loaded into BT.CPP 4.8 (PyPI ``behaviortreepy``) with stub
leaves that follow the mission's action model (read from the Mission, independently of
``smtbt.system``), ticked under a seeded environment, and the event sequence it produces must be
a run prefix of our compiled system (``smtbt.runs.first_mismatch``), tick ends included.
"""

from __future__ import annotations

import random
import re

import pytest

from catalog import PAPER_TREES, compiled
from randgen import random_tree
from smtbt.errors import CompileError, SyntaxError_
from smtbt.export import btcpp_xml as ex
from smtbt.mission import Mission
from smtbt.mission_loader import load_mission
from smtbt.runs import first_mismatch
from smtbt.syntax.bt import parse_tree
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.compiler import compile_system
from smtbt.tree import to_text

bt = pytest.importorskip("behaviortreepy")

PAPER = [(m, t) for m, trees in PAPER_TREES.items() for t in trees]
RUNS, TICKS = 100, 8


class StubWorld:
    """The environment of the stub leaves: conditions, running counters, and a seeded RNG.

    Written from the mission's action model (docs/semantics.md), not from ``smtbt.system``:
    a requirement that does not hold fails (applying ``on_failure``, resetting the counter);
    one that holds runs (``on_running``, counter + 1) while the counter is below the bound and
    the RNG says so, else succeeds (``results``, counter reset). Volatile conditions take random
    values between ticks; conditions without an initial value start random.
    """

    def __init__(self, mission: Mission, rng: random.Random, p_running: float = 0.5,
                 script: list[str] | None = None, start: dict[str, bool] | None = None) -> None:
        self.mission = mission
        self.rng = rng
        self.p_running = p_running
        self.script = script      # replay: run exactly when the scripted event is a run
        init = dict(mission.init) | (start or {})
        self.conds = {c: init[c] if c in init else rng.random() < 0.5 for c in mission.conditions}
        self.counters = {a.name: 0 for a in mission.actions}
        self.events: list[str] = []
        self.ends: list[bool] = []

    def _emit(self, event: str) -> None:
        self.events.append(event)
        self.ends.append(False)

    def _apply(self, lits) -> None:
        for c, v in lits:
            self.conds[c] = v

    def condition(self, name: str) -> str:
        ok = self.conds[name]
        self._emit(name + ("_s" if ok else "_f"))
        return "success" if ok else "failure"

    def action(self, name: str) -> str:
        a = self.mission.action(name)
        assert a is not None
        if not all(self.conds[c] == v for c, v in a.requires):
            self._apply(a.on_failure)
            self.counters[name] = 0
            self._emit(name + "_f")
            return "failure"
        if self.script is not None:
            want = len(self.events) < len(self.script) and self.script[len(self.events)] == name + "_r"
        else:
            want = self.rng.random() < self.p_running
        if self.counters[name] < self.mission.running_bound and want:
            self._apply(a.on_running)
            self.counters[name] += 1
            self._emit(name + "_r")
            return "running"
        self._apply(a.results)
        self.counters[name] = 0
        self._emit(name + "_s")
        return "success"

    def end_tick(self) -> None:
        assert self.events, "a tick emitted no event"
        self.ends[-1] = True
        for c in self.mission.volatile:
            self.conds[c] = self.rng.random() < 0.5


STATUS = {"success": bt.NodeStatus.SUCCESS, "failure": bt.NodeStatus.FAILURE,
          "running": bt.NodeStatus.RUNNING}


def run_btcpp(xml: str, mission: Mission, seed: int, ticks: int = TICKS,
              world: StubWorld | None = None) -> StubWorld:
    """Tick the XML in BT.CPP with stub leaves; the world records the events."""
    world = world if world is not None else StubWorld(mission, random.Random(seed))
    factory = bt.BehaviorTreeFactory()
    for c in mission.conditions:
        factory.register_simple_condition(c, lambda node, c=c: STATUS[world.condition(c)])
    for a in mission.actions:
        step = (lambda node, a=a.name: STATUS[world.action(a)])
        factory.register_simple_stateful_action(a.name, step, step, lambda node: None)
    tree = factory.create_tree_from_text(xml)
    for _ in range(ticks):
        status = tree.tick_exactly_once()
        last = world.events[-1]
        assert status == STATUS[{"_s": "success", "_f": "failure", "_r": "running"}[last[-2:]]]
        world.end_tick()
    return world


@pytest.mark.parametrize("mission,text", PAPER)
def test_round_trip_paper_trees(mission, text):
    m, system = compiled(mission, text)
    xml = ex.to_xml(system, m.spec)
    assert parse_xml(xml, "t.xml", m) == system.tree
    assert to_text(parse_xml(xml, mission=m)) == text
    # without a mission the XML is BT.CPP's own: the reactive nodes keep their names
    assert to_text(parse_xml(xml)).startswith("(Reactive")


def test_round_trip_random_trees():
    rng = random.Random(5)
    for name in ("pickup", "alarm", "charge"):
        m = load_mission(name)
        for _ in range(40):
            tree = random_tree(rng, m, max_leaves=12, holes=False)
            assert parse_xml(ex.to_xml(compile_system(m, tree)), "t.xml", m) == tree


def test_xml_shape():
    m, system = compiled("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    xml = ex.export(system, m.spec)
    assert '<root BTCPP_format="4" main_tree_to_execute="MainTree">' in xml
    assert xml.count("<BehaviorTree ") == 1
    model = xml[xml.index("<TreeNodesModel>"):]
    assert re.findall(r'<(Action|Condition) ID="(\w+)"/>', model) == [
        ("Action", "GotoA"), ("Action", "GotoB"), ("Action", "Pickup"), ("Action", "Place")]
    assert "<Sequence>" not in xml and "<ReactiveSequence>" in xml
    assert ex.to_xml(system, m.spec) == xml  # deterministic
    comment = xml[xml.index("<!--"):xml.index("-->")]
    assert "--" not in comment[4:]
    assert "Pickup: requires AtA !Picked; success sets Picked" in comment


def test_condition_declared_in_model():
    m, system = compiled("charge", "(? (-> LowBattery GotoRechargingPos) GotoDestination)")
    xml = ex.to_xml(system)
    assert '<Condition ID="LowBattery"/>' in xml and '<Action ID="GotoDestination"/>' in xml


def test_async_warnings():
    _, system = compiled("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    warnings = ex.async_warnings(system)
    assert len(warnings) == 3 and warnings[0].startswith("ReactiveFallback at root ")
    assert "WARNING" in ex.to_xml(system)
    _, calm = compiled("charge", "(? (-> LowBattery GotoRechargingPos) AtDestinationPos)")
    assert ex.async_warnings(calm) == []  # only one child of each node can run
    assert "WARNING" not in ex.to_xml(calm)
    m = load_mission("pickup")
    from dataclasses import replace
    static = replace(m, running_bound=0, _by_name={})
    assert ex.async_warnings(compile_system(static, parse_tree("(-> GotoA GotoB)"))) == []
    # under btcpp the verified semantics is BT.CPP's own: nothing is inexact, nothing warned
    btcpp = compile_system(m.with_semantics("btcpp"), system.tree)
    assert ex.async_warnings(btcpp) == [] and "WARNING" not in ex.to_xml(btcpp)


def test_holes_refused(tmp_path):
    from smtbt.errors import SmtbtError
    from smtbt.export.files import write_tree
    m = load_mission("pickup")
    with pytest.raises(SmtbtError, match="holes"):
        ex.to_xml(compile_system(m, parse_tree("(-> GotoA <Root>)")))
    assert ex.async_warnings(compile_system(m, parse_tree("(-> GotoA <Root> GotoB)"))) != []
    with pytest.raises(SmtbtError, match="holes"):
        write_tree(tmp_path / "t.xml", m, parse_tree("(-> GotoA <Root>)"))


def test_explicit_forms_and_plain_controls():
    m = load_mission("pickup")
    xml = """<root BTCPP_format="4">
      <BehaviorTree ID="T">
        <Fallback name="top">
          <Condition ID="Placed"/>
          <Sequence><Action ID="GotoA" name="go"/><Pickup/></Sequence>
        </Fallback>
      </BehaviorTree>
    </root>"""
    # the plain (memory) nodes are BT.CPP's own, never read as the paper's memoryless ones
    assert to_text(parse_xml(xml, "t.xml", m.with_semantics("btcpp"))) == (
        '(Fallback name=top Placed (Sequence (GotoA name=go) Pickup))')
    with pytest.raises(SyntaxError_, match="paper semantics reads only ReactiveSequence"):
        parse_xml(xml, "t.xml", m)
    reactive = xml.replace("Fallback", "ReactiveFallback").replace("Sequence>",
                                                                   "ReactiveSequence>")
    assert to_text(parse_xml(reactive, "t.xml", m)) == "(? Placed (-> GotoA Pickup))"


def test_main_tree_selection():
    xml = """<root main_tree_to_execute="B">
      <BehaviorTree ID="A"><GotoA/></BehaviorTree>
      <BehaviorTree ID="B"><GotoB/></BehaviorTree></root>"""
    assert to_text(parse_xml(xml)) == "GotoB"
    with pytest.raises(SyntaxError_, match="no main_tree_to_execute"):
        parse_xml(xml.replace(' main_tree_to_execute="B"', ""))


BAD = [
    ("<root><BehaviorTree>\n\n<SubTree ID=\"x\"/></BehaviorTree></root>", 3,
     "<SubTree ID='x'>: no <BehaviorTree> has that ID"),
    ("<root main_tree_to_execute=\"A\"><BehaviorTree ID=\"A\"><SubTree ID=\"B\"/>"
     "</BehaviorTree>\n<BehaviorTree ID=\"B\">\n<SubTree ID=\"A\"/></BehaviorTree></root>", 3,
     "recursive (through A -> B -> A)"),
    ("<root><BehaviorTree><Sequence>\n <Action ID=\"AtA\"/></Sequence></BehaviorTree></root>",
     2, "'AtA' is a condition of mission 'pickup', not an action"),
    ("<root><BehaviorTree>\n<Sequence/></BehaviorTree></root>", 2, "<Sequence> has no children"),
    ("<root><BehaviorTree>\n<GotoA><GotoB/></GotoA></BehaviorTree></root>", 2,
     "leaf <GotoA> has child elements"),
    ("<root><BehaviorTree/>\n<Include path=\"x.xml\"/></root>", 2, "unsupported element <Include>"),
    ("<root><BehaviorTree ID=\"T\"><GotoA/></BehaviorTree>\n<include path=\"nowhere.xml\"/>"
     "</root>", 2, "<include path='nowhere.xml'>: cannot read"),
    ("<BehaviorTree><GotoA/></BehaviorTree>", 1, "document element is <BehaviorTree>"),
    ("<root BTCPP_format=\"5\"><BehaviorTree><GotoA/></BehaviorTree></root>", 1, "BTCPP_format"),
    ("<root><BehaviorTree ID=\"T\">\n<GotoA/><GotoB/></BehaviorTree></root>", 1,
     "exactly one child"),
    ("<root><BehaviorTree>\n<Sequence>\n<GotoA/>", 3, "XML: no element found"),
    ("<!DOCTYPE r [\n<!ENTITY boom \"aaaaaaaaaa\">]>\n<root>&boom;</root>", 2,
     "entity declaration 'boom' refused"),
    ("<?xml version=\"1.0\"?>\n<!DOCTYPE r SYSTEM \"file:///etc/passwd\"><root/>", 2,
     "ExternalReferenceForbidden"),
]


@pytest.mark.parametrize("text,line,message", BAD)
def test_import_errors(text, line, message):
    with pytest.raises(SyntaxError_) as e:
        parse_xml(text, "bad.xml", load_mission("pickup").with_semantics("btcpp"))
    assert e.value.line == line, str(e.value)
    assert message in str(e.value)
    assert str(e.value).startswith(f"bad.xml:{line}:") and "\n" not in str(e.value)


COMPILE_BAD = [
    ("<Inverter><GotoA/><GotoB/></Inverter>", "Inverter needs exactly 1 child(ren), not 2"),
    ("<RetryUntilSuccessful num_attempts=\"x\"><GotoA/></RetryUntilSuccessful>",
     "num_attempts='x' is not an integer"),
    ("<RetryUntilSuccessful><GotoA/></RetryUntilSuccessful>", "needs the attribute 'num_attempts'"),
    ("<Parallel success_count=\"3\"><GotoA/><GotoB/></Parallel>",
     "success_count=3 needs 3 successes but the node has 2 children"),
    ("<Parallel failure_count=\"-4\"><GotoA/></Parallel>", None),
    ("<Sequence _skipIf=\"x\"><GotoA/></Sequence>", "attribute _skipIf='x'"),
    ("<Sequence foo=\"1\"><GotoA/></Sequence>", "Sequence: unknown attribute 'foo'"),
    ("<Frobnicate><GotoA/></Frobnicate>", "unknown node 'Frobnicate'; smtbt's nodes: docs/semantics.md, 'btcpp'"),
    ("<IfThenElse><GotoA/></IfThenElse>", "IfThenElse needs at least 2 child(ren), not 1"),
    ("<IfThenElse><RunOnce><AtA/></RunOnce><GotoA/></IfThenElse>", "may return SKIPPED"),
]


@pytest.mark.parametrize("body,message", COMPILE_BAD)
def test_compile_errors_are_located(body, message):
    m = load_mission("pickup").with_semantics("btcpp")
    tree = parse_xml(f"<root><BehaviorTree ID=\"T\">\n  {body}</BehaviorTree></root>", "c.xml", m)
    if message is None:           # within the rules: compiles
        compile_system(m, tree, "c.xml")
        return
    with pytest.raises(CompileError) as e:
        compile_system(m, tree, "c.xml")
    assert str(e.value).startswith("c.xml:2:") and message in str(e.value), str(e.value)


def test_unknown_leaf_located_by_compile():
    m = load_mission("pickup")
    tree = parse_xml("<root><BehaviorTree>\n <ReactiveSequence>\n  <GotoZ/></ReactiveSequence>"
                     "</BehaviorTree></root>", "u.xml", m)
    with pytest.raises(CompileError) as e:
        compile_system(m, tree, "u.xml")
    assert (e.value.line, e.value.column) == (3, 3) and "'GotoZ'" in str(e.value)


def test_deep_nesting_refused():
    text = "<root><BehaviorTree>" + "<Sequence>" * 300 + "<GotoA/>" + "</Sequence>" * 300
    with pytest.raises(SyntaxError_, match="nested too deeply"):
        parse_xml(text + "</BehaviorTree></root>")


@pytest.mark.parametrize("mission,text", PAPER)
def test_btcpp_runs_are_runs_of_thecompiled(mission, text):
    m, system = compiled(mission, text)
    xml = ex.to_xml(system, m.spec)
    seen: set[str] = set()
    for seed in range(RUNS):
        world = run_btcpp(xml, m, seed)
        bad = first_mismatch(system, world.events, world.ends)
        assert bad is None, (seed, world.events[:bad + 1])
        seen.update(world.events)
    # the runs are not vacuous: every event the system can emit showed up... or nearly
    assert any(e.endswith("_r") for e in seen) and any(e.endswith("_s") for e in seen)


def test_btcpp_random_trees_with_volatile_conditions():
    """Random trees (repeated actions, deep nesting) on a mission with a volatile condition."""
    from dataclasses import replace
    m = load_mission("alarm")
    m = replace(m, volatile=("Alarm",), _by_name={})
    rng = random.Random(11)
    for i in range(25):
        tree = random_tree(rng, m, max_leaves=10, holes=False)
        system = compile_system(m, tree)
        xml = ex.to_xml(system)
        for seed in range(8):
            world = run_btcpp(xml, m, 1000 * i + seed)
            assert first_mismatch(system, world.events, world.ends) is None, to_text(tree)


def test_plain_sequence_is_not_our_semantics():
    """The judge can fail: BT.CPP's plain Sequence resumes a running child without re-ticking
    the condition before it, which our memoryless semantics never does."""
    m, system = compiled("charge", "(? (-> LowBattery GotoRechargingPos) GotoDestination)")
    xml = ex.to_xml(system).replace("ReactiveSequence", "Sequence")
    mismatches = 0
    for seed in range(30):
        world = run_btcpp(xml, m, seed)
        mismatches += first_mismatch(system, world.events, world.ends) is not None
    assert mismatches > 0


def test_wrong_stub_model_is_caught():
    """A stub whose GotoA does not set AtA is told apart from the system."""
    from dataclasses import replace
    m, system = compiled("pickup", "(-> (? Picked (-> (? AtA GotoA) Pickup)) "
                                  "(? Placed (-> (? AtB GotoB) Place)))")
    broken = replace(m, actions=tuple(replace(a, results=(("AtB", False),))
                                      if a.name == "GotoA" else a for a in m.actions),
                     _by_name={})
    xml = ex.to_xml(system)
    assert any(first_mismatch(system, w.events, w.ends) is not None
               for w in (run_btcpp(xml, broken, s) for s in range(20)))


def test_cli_reads_xml_trees(tmp_path, capsys):
    from smtbt.cli import main
    m, system = compiled("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))")
    path = tmp_path / "tree.xml"
    path.write_text(ex.to_xml(system, m.spec))
    assert main(["check", "pickup", "--bt", f"@{path}"]) == 0
    assert "tree:    (? Place (-> GotoA (-> Pickup GotoB)))" in capsys.readouterr().out
    path.write_text("<root><BehaviorTree>\n  <ReactiveSequence>\n    <Action ID=\"Picked\"/>"
                    "</ReactiveSequence></BehaviorTree></root>")
    assert main(["check", "pickup", "--bt", f"@{path}"]) == 2
    err = capsys.readouterr().err
    assert f"{path}:3:5: <Action ID='Picked'>: 'Picked' is a condition" in err
    path.write_text("<root><BehaviorTree>\n <ReactiveSequence>\n  <GotoQ/></ReactiveSequence>"
                    "</BehaviorTree></root>")
    assert main(["check", "pickup", "--bt", f"@{path}"]) == 2
    assert f"{path}:3:3: 'GotoQ' is neither" in capsys.readouterr().err


def test_groot2_style_file():
    m = load_mission("charge")
    xml = """<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" project="demo">
  <BehaviorTree ID="Untitled" _description="made in Groot2">
    <ReactiveFallback name="top">
      <ReactiveSequence>
        <Condition ID="LowBattery" name="battery low?"/>
        <GotoRechargingPos/>
      </ReactiveSequence>
      <Action ID="GotoDestination"/>
    </ReactiveFallback>
  </BehaviorTree>

  <!-- Description of Node Models (used by Groot) -->
  <TreeNodesModel>
    <Action ID="GotoDestination" editable="true"/>
    <Action ID="GotoRechargingPos" editable="true"/>
    <Condition ID="LowBattery" editable="true"/>
  </TreeNodesModel>
</root>"""
    assert to_text(parse_xml(xml, "g.xml", m)) == PAPER_TREES["charge"][0]
    bad = xml.replace('<Condition ID="LowBattery" editable', '<Action ID="LowBattery" editable')
    with pytest.raises(SyntaxError_, match="'LowBattery' is a condition"):
        parse_xml(bad, "g.xml", m)


from hypothesis import example, given, settings, strategies as st  # noqa: E402

_PICKUP = load_mission("pickup")
_VALID = ex.to_xml(compile_system(_PICKUP, parse_tree("(? Place (-> GotoA (-> Pickup GotoB)))")))


@settings(max_examples=300, deadline=None)
@given(st.integers(0, len(_VALID)), st.integers(0, 40), st.text(max_size=12))
@example(start=31, length=0, insert="0")      # encoding="U0TF-8": a LookupError escaped
def test_import_fuzz_only_located_errors(start, length, insert):
    """Any damage to a valid file gives a tree or a one-line SyntaxError_, nothing else."""
    text = _VALID[:start] + insert + _VALID[start + length:]
    try:
        parse_xml(text, "f.xml", _PICKUP)
    except SyntaxError_ as e:
        assert "\n" not in str(e) and str(e).startswith("f.xml")


@pytest.mark.parametrize("mission,text,spec", [
    ("pickup", "(? Place (-> GotoA (-> Pickup GotoB)))", "G !Place_s"),
    ("charge", "(? (-> LowBattery GotoRechargingPos) GotoDestination)", "G !GotoDestination_s"),
    ("alarm", "(? (-> Alarm (? TaskFinishedA (-> (? AtA GotoA) DoTaskA))) "
              "(? TaskFinishedB (-> (? AtB GotoB) DoTaskB)))", "F G !Alarm_s")])
def test_counterexample_replays_in_btcpp(mission, text, spec):
    """A counterexample of our engine, replayed by BT.CPP: stubs run where the lasso runs, and
    BT.CPP emits exactly the lasso's events (prefix, then the loop twice)."""
    from itertools import product
    from smtbt.spec import parse_spec
    from smtbt.verify import Verdict, check
    m, system = compiled(mission, text)
    result = check(system, parse_spec(spec, m))
    assert result.verdict is Verdict.VIOLATED
    prefix, loop = result.counterexample.events()
    script = prefix + loop * 2
    ends = [s.ends_tick for s in result.counterexample.prefix] + \
        [s.ends_tick for s in result.counterexample.loop] * 2
    ticks = sum(ends) + (not ends[-1])   # finish a tick the loop leaves unfinished
    free = [c for c in m.conditions if m.initial_value(c) is None]
    xml = ex.to_xml(system)
    replays = []
    for bits in product([False, True], repeat=len(free)):
        world = StubWorld(m, random.Random(0), script=script, start=dict(zip(free, bits)))
        world = run_btcpp(xml, m, 0, ticks=ticks, world=world)
        replays.append(world.events)
    assert any(events[:len(script)] == script for events in replays), replays
