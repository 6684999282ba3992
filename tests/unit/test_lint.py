"""``smtbt lint``: seeded defects found where they are, the paper's trees judged, BT.CPP agrees.

* The corpus ``tests/corpus/lint/`` holds one tree per seeded defect over one small mission;
  ``INDEX.toml`` lists every finding each must give (rule, line:col, node path) and lint must
  give exactly those.
* The paper's trees (``catalog.PAPER_TREES``) and smtbt's synthesized ones (README, seed 1)
  give only findings that are true; each expected finding carries the reason it is true.
* The real BehaviorTree.CPP (``behaviortreepy``) is the oracle of the #573 rule: the run lint
  gives as a witness, played in BT.CPP, has two children of the reactive node RUNNING at the
  moment BT.CPP halts one of them; and the "never" findings on random library trees are never
  contradicted by random BT.CPP runs.
"""

from __future__ import annotations

import json
import random
import re
import tomllib
from pathlib import Path

import pytest

from catalog import PAPER_TREES
from replay_script import script_of_run
from smtbt.cli import main
from smtbt.commands.inputs import load_tree
from smtbt.compiler.instances import Builder
from smtbt.lint import lint
from smtbt.lint.findings import node_table
from smtbt.mission_loader import load_mission
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system

CORPUS = Path(__file__).parents[1] / "corpus" / "lint"
MISSION = CORPUS / "mission.toml"
CASES = tomllib.loads((CORPUS / "INDEX.toml").read_text())["case"]
LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<rule>[a-z-]+): (?P<msg>.+)$")


def _lint_xml(name: str, max_states: int = 200_000):
    mission = load_mission(MISSION)
    tree, source = load_tree("@" + str(CORPUS / name), mission)
    return lint(compile_system(mission, tree, source), source, max_states)


def _at(location: str) -> str:
    return ":".join(location.split(":")[-2:])


# -- the corpus of seeded defects -------------------------------------------------------------

def test_every_corpus_tree_is_indexed():
    trees = [p.name for p in CORPUS.iterdir() if p.suffix in (".xml", ".bt")]
    assert sorted(c["file"] for c in CASES) == sorted(trees)


@pytest.mark.parametrize("case", CASES, ids=[c["file"] for c in CASES])
def test_seeded_defect_is_found_at_its_node(case):
    report = _lint_xml(case["file"])
    assert report.complete
    got = {(f.rule, _at(f.location), f.path) for f in report.findings}
    want = {(f["rule"], f["at"], f["path"]) for f in case["findings"]}
    assert got == want, (case["why"], [f.text() for f in report.findings])
    for f in report.findings:
        assert f.location.startswith(str(CORPUS / case["file"]) + ":")
        assert "\n" not in f.message


def test_cli_text_one_finding_per_line_and_exit_status(capsys):
    rc = main(["lint", str(MISSION), "--bt", "@" + str(CORPUS / "unreachable.xml")])
    out = capsys.readouterr().out.splitlines()
    assert rc == 1
    found = [LINE.match(line) for line in out if LINE.match(line)]
    assert [(m["line"], m["col"], m["rule"]) for m in found] == [
        ("5", "7", "unreachable"), ("7", "9", "action-never-ticked")]
    assert found[0]["file"].endswith("unreachable.xml")
    rc = main(["lint", str(MISSION), "--bt", "@" + str(CORPUS / "clean.xml")])
    out = capsys.readouterr().out
    assert rc == 0 and not any(LINE.match(line) for line in out.splitlines())
    assert "0 findings" in out


def test_cli_json_is_one_object_with_findings(capsys):
    rc = main(["lint", str(MISSION), "--bt", "@" + str(CORPUS / "reactive_573.xml"), "--json"])
    data = json.loads(capsys.readouterr().out)
    assert rc == 1 and data["complete"] is True
    [f] = data["findings"]
    assert f["rule"] == "reactive-multiple-running" and _at(f["location"]) == "3:5"
    assert f["witness"] == [["Ok_s", "Work_r"], ["Ok_f", "Recover_r"]]
    assert data["undecided"] == []          # no ports: nothing left undecided
    rc = main(["lint", str(MISSION), "--bt", "@" + str(CORPUS / "ports.xml"), "--json"])
    data = json.loads(capsys.readouterr().out)
    assert rc == 0 and data["findings"] == [] and data["complete"] is True
    assert data["undecided"] == ["port-written-never-read"]
    assert "Work.goal={target}" in data["notes"][0]


def test_cli_bad_input_is_one_located_line_and_status_2(tmp_path, capsys):
    bad = tmp_path / "bad.xml"
    bad.write_text('<root BTCPP_format="4"><BehaviorTree ID="M">\n  <Sequence><Wrok/></Sequence>'
                   '\n</BehaviorTree></root>')
    rc = main(["lint", str(MISSION), "--bt", "@" + str(bad)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1
    assert err[0].startswith(f"smtbt: error: {bad}:2:") and "Wrok" in err[0]
    assert main(["lint", str(MISSION), "--bt", "@" + str(tmp_path / "missing.xml")]) == 2
    assert main(["lint", str(MISSION), "--bt", "(-> Work", "--json"]) == 2


def test_budget_reports_only_what_was_witnessed(capsys):
    full = _lint_xml("unreachable.xml")
    assert {f.rule for f in full.findings} == {"unreachable", "action-never-ticked"}
    cut = _lint_xml("unreachable.xml", max_states=1)
    assert not cut.complete and cut.findings == ()
    assert "unreachable" in cut.undecided and "never-succeeds" in cut.undecided
    rc = main(["lint", str(MISSION), "--bt", "@" + str(CORPUS / "unreachable.xml"),
               "--max-states", "1"])
    out = capsys.readouterr().out
    assert rc == 4 and "undecided: unreachable" in out and "(incomplete)" in out


def test_flow_numbers_nodes_as_the_compiler_numbers_instances():
    from btcpp_gen import MISSION as GEN, random_tree
    rng = random.Random(11)
    for _ in range(60):
        tree = random_tree(rng, 3)
        try:
            b = Builder(GEN, tree, None)
        except Exception:      # noqa: BLE001 - a tree the compiler refuses
            continue
        nodes = node_table(tree, None)
        assert [i.tree for i in b.insts] == [n.tree for n in nodes]
        assert [i.leaf_no for i in b.insts] == [n.leaf_no for n in nodes]


# -- the paper's trees: only true findings ----------------------------------------------------

REACTIVE_REPEATS = ("`->`/`?` are BT.CPP's reactive nodes: each tick re-ticks the children "
                    "that already succeeded (failed), and a Goto action has no requirement, so "
                    "it may start RUNNING again while a later sibling is still RUNNING; BT.CPP "
                    "then halts that sibling (the patrol1 livelock of tests/reference/test_lockstep.py)")
PAPER_KEEPS_RUNNING = ("under the paper semantics nothing is halted: a pre-empted action keeps "
                       "its counter (docs/semantics.md, reading 1), so it is still RUNNING when "
                       "the earlier branch runs again; under btcpp the failing sequence halts it")
ALARM_FIXED = ("missions/alarm.toml leaves Alarm free initially but not volatile, and no action "
               "writes it: within a run it never changes, so re-checking it is moot")
POSITIONS = ("AtB (AtC) is checked only once (? AtA GotoA) (and (? AtB GotoB)) succeeded in the "
             "same tick, i.e. at A (at B); the Goto actions make the positions exclusive")
CHARGE_ONCE = ("LowBattery is not volatile and only GotoRechargingPos changes it (to false): "
               "AtRechargingPos is checked only while the battery is low, before the robot "
               "recharged, when it is never there")

R, NS, C = "reactive-multiple-running", "never-succeeds", "constant-condition"
BOTH = ("paper", "btcpp")
SYNTHESIZED = {
    "charge": "(? (-> LowBattery GotoRechargingPos) GotoDestination)",
    "patrol1": "(-> GotoC (-> GotoB GotoA))",
    "patrol2": "(-> (-> GotoA GotoB) GotoC)",
    "pickup": "(? (-> (? Place Pickup) GotoB) GotoA)",
    "alarm": "(-> (? (-> Alarm (? DoTaskA GotoA)) GotoB) DoTaskB)",
}
# (mission, tree) -> [(semantics, rule, path, why it is true)]
EXPECTED = {
    ("charge", SYNTHESIZED["charge"]): [],
    ("patrol1", SYNTHESIZED["patrol1"]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                          (BOTH, R, "->/1.->", REACTIVE_REPEATS)],
    ("patrol2", SYNTHESIZED["patrol2"]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                          (BOTH, R, "->/0.->", REACTIVE_REPEATS)],
    ("pickup", SYNTHESIZED["pickup"]): [(("paper",), R, "?/0.->", PAPER_KEEPS_RUNNING)],
    ("alarm", SYNTHESIZED["alarm"]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                      (BOTH, C, "->/0.?/0.->/0.Alarm", ALARM_FIXED)],
    ("charge", PAPER_TREES["charge"][1]): [(BOTH, NS, "?/0.->/1.?/0.AtRechargingPos",
                                            CHARGE_ONCE)],
    ("patrol1", PAPER_TREES["patrol1"][0]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                             (BOTH, R, "->/0.->", REACTIVE_REPEATS)],
    ("patrol1", PAPER_TREES["patrol1"][1]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                             (BOTH, NS, "->/1.?/0.AtB", POSITIONS),
                                             (BOTH, NS, "->/2.?/0.AtC", POSITIONS)],
    ("patrol2", PAPER_TREES["patrol2"][1]): [(BOTH, R, "->", REACTIVE_REPEATS),
                                             (BOTH, NS, "->/1.?/0.AtB", POSITIONS),
                                             (BOTH, NS, "->/2.?/0.AtC", POSITIONS)],
    ("pickup", PAPER_TREES["pickup"][0]): [(BOTH, R, "?/1.->", REACTIVE_REPEATS),
                                           (("paper",), R, "?/1.->/1.->", PAPER_KEEPS_RUNNING)],
    ("pickup", PAPER_TREES["pickup"][1]): [],
    ("alarm", PAPER_TREES["alarm"][0]): [(BOTH, R, "?", REACTIVE_REPEATS),
                                         (BOTH, R, "?/0.->", REACTIVE_REPEATS),
                                         (BOTH, R, "?/0.->/0.->", REACTIVE_REPEATS),
                                         (BOTH, C, "?/0.->/0.->/1.->/0.Alarm", ALARM_FIXED)],
    ("alarm", PAPER_TREES["alarm"][1]): [(BOTH, C, "?/0.->/0.Alarm", ALARM_FIXED)],
}


def test_every_paper_tree_is_judged():
    trees = {(m, t) for m, ts in PAPER_TREES.items() for t in ts} | set(SYNTHESIZED.items())
    assert trees == set(EXPECTED)


@pytest.mark.parametrize("semantics", BOTH)
@pytest.mark.parametrize("mission,tree", sorted(EXPECTED))
def test_paper_trees_have_only_true_findings(mission, tree, semantics):
    m = load_mission(mission).with_semantics(semantics)
    report = lint(compile_system(m, parse_tree(tree)), "--bt")
    assert report.complete
    got = {(f.rule, f.path) for f in report.findings}
    want = {(rule, path) for sems, rule, path, _why in EXPECTED[(mission, tree)]
            if semantics in sems}
    assert got == want, [f.text() for f in report.findings]


# -- the real BehaviorTree.CPP ------------------------------------------------------------------

def _btcpp_run(xml: str, conditions: dict[str, bool], actions: list[str],
               ticks: list[tuple[dict[str, bool], dict[str, str]]]):
    """Tick ``xml`` in BT.CPP: before tick i set the conditions ``ticks[i][0]`` and the
    actions' outcomes ``ticks[i][1]`` (s/r/f; default r). Returns the events per tick and, at
    every halt, the statuses (BT.CPP's own) of every action instance seen so far."""
    bt = pytest.importorskip("behaviortreepy")
    world, plan, nodes = dict(conditions), {}, {}
    events: list[list[str]] = []
    halts: list[tuple[str, dict[str, str]]] = []
    closed = [False]
    status = {"s": bt.NodeStatus.SUCCESS, "r": bt.NodeStatus.RUNNING,
              "f": bt.NodeStatus.FAILURE}

    def condition(cid):
        def tick(node):
            events[-1].append(cid + ("_s" if world[cid] else "_f"))
            return status["s" if world[cid] else "f"]
        return tick

    def step(aid):
        def tick(node):
            if closed[0]:
                return status["f"]
            nodes[aid] = node
            x = plan.get(aid, "r")
            events[-1].append(f"{aid}_{x}")
            return status[x]
        return tick

    def halted(aid):
        def halt(node):
            if not closed[0]:
                events[-1].append(aid + "_h")
                halts.append((aid, {a: n.status().name for a, n in nodes.items()}))
        return halt

    factory = bt.BehaviorTreeFactory()
    for a in actions:
        factory.register_simple_stateful_action(a, step(a), step(a), halted(a))
    for c in conditions:
        factory.register_simple_condition(c, condition(c))
    tree = factory.create_tree_from_text(xml)
    try:
        for values, outcomes in ticks:
            world.update(values)
            plan.clear()
            plan.update(outcomes)
            events.append([])
            tree.tick_exactly_once()
    finally:
        closed[0] = True
        del tree
    return events, halts


def test_reactive_finding_shows_two_children_running_in_btcpp():
    [f] = _lint_xml("reactive_573.xml").findings
    assert f.witness == (("Ok_s", "Work_r"), ("Ok_f", "Recover_r"))
    conds = {"Ok": True, "Door": False, "Battery": True, "Fixed": False}
    events, halts = _btcpp_run((CORPUS / "reactive_573.xml").read_text(), conds,
                               ["Work", "Recover", "Unlock", "Open"],
                               [({}, {"Work": "r"}), ({"Ok": False}, {"Recover": "r"})])
    # BT.CPP makes the witness (and then halts Work) ...
    assert [e[:len(w)] for e, w in zip(events, f.witness)] == [list(w) for w in f.witness]
    assert events[-1][len(f.witness[-1]):] == ["Work_h"]
    # ... and when it halts Work, both children are RUNNING: Recover (under the Fallback) and Work
    assert halts == [("Work", {"Work": "RUNNING", "Recover": "RUNNING"})]


def test_paper_patrol_finding_shows_two_children_running_in_btcpp():
    from smtbt.export.btcpp_xml import to_xml
    m = load_mission("patrol1").with_semantics("btcpp")
    system = compile_system(m, parse_tree(SYNTHESIZED["patrol1"]))
    found = {f.path: f for f in lint(system).findings}
    f = found["->"]          # GotoC runs again while the inner sequence (GotoB) is RUNNING
    assert f.witness == (("GotoC_s", "GotoB_r"), ("GotoC_r",))
    events, halts = _btcpp_run(to_xml(system), {"AtA": False, "AtB": False, "AtC": False},
                               ["GotoA", "GotoB", "GotoC"],
                               [({}, {"GotoC": "s", "GotoB": "r"}), ({}, {"GotoC": "r"})])
    assert events == [["GotoC_s", "GotoB_r"], ["GotoC_r", "GotoB_h"]]
    assert halts == [("GotoB", {"GotoC": "RUNNING", "GotoB": "RUNNING"})]


@pytest.mark.slow
def test_never_findings_are_not_contradicted_by_btcpp_runs():
    """On random library trees, no BT.CPP run ticks a leaf lint says is never ticked, or
    makes a leaf succeed (fail) that lint says never succeeds (fails), and the root returns
    only statuses the flow record gave it. Only leaves whose name occurs once are checked
    (BT.CPP's events name the node, not the instance)."""
    pytest.importorskip("behaviortreepy")
    from btcpp_gen import MISSION as GEN, random_tree
    from btcpp_harness import RandomChooser, models_from_mission, run_tree
    from smtbt.errors import CompileError
    from smtbt.export.btcpp_xml import to_xml
    checked = 0
    for seed in range(150):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(2, 4))
        try:
            system = compile_system(GEN, tree)
        except CompileError:
            continue
        report = lint(system)
        nodes = node_table(tree, None)
        counts: dict[str, int] = {}
        for n in nodes:
            if n.leaf_no >= 0 and hasattr(n.tree, "name"):
                counts[n.tree.name] = counts.get(n.tree.name, 0) + 1
        by_path = {n.path: n for n in nodes}
        banned: set[str] = set()
        for f in report.findings:
            n = by_path[f.path]
            below = [x for x in nodes if n.subtree >> x.id & 1 and x.leaf_no >= 0
                     and counts.get(getattr(x.tree, "name", ""), 0) == 1
                     and (GEN.is_action(x.tree.name) or GEN.is_condition(x.tree.name))]
            if f.rule in ("unreachable", "action-never-ticked"):
                banned |= {x.tree.name + s for x in below for s in ("_s", "_f", "_r")}
            elif f.rule == "never-succeeds" and n.leaf_no >= 0 and below:
                banned.add(n.tree.name + "_s")
            elif f.rule == "never-fails" and n.leaf_no >= 0 and below:
                banned.add(n.tree.name + "_f")
        from smtbt.lint.reach import explore
        root = explore(system, nodes, frozenset(), 200_000)
        root_did = {s.upper() for s in root.statuses[0] | root.events[0]}
        checked += 1
        xml = to_xml(system)
        for run_seed in range(8):
            r2 = random.Random(run_seed)
            init = {"C1": r2.random() < 0.5, "C2": True}
            run = run_tree(xml, models_from_mission(GEN), list(GEN.conditions), init,
                           list(GEN.volatile), RandomChooser(r2), 10)
            seen = {e for t in run.ticks for _, e in t.events}
            assert not seen & banned, (seed, tree, sorted(seen & banned))
            assert {t.status for t in run.ticks} <= root_did, (seed, tree)
    assert checked >= 100


# -- inner nodes' statuses: the compiler's flow record against independent readings ---------

def _reference_statuses(tree, mission, monkeypatch) -> dict[int, set[str]]:
    """Per node (by object identity), every status it returns in some reachable tick, by the
    recursive reference interpreter of the paper semantics (no program counter, no flow)."""
    from itertools import product

    import reference_interpreter as ri
    seen: dict[int, set[str]] = {}
    orig = ri.tick

    def tick(t, m, env):
        out = orig(t, m, env)
        seen.setdefault(id(t), set()).update(s for s, _, _ in out)
        return out

    monkeypatch.setattr(ri, "tick", tick)
    free = [c for c in mission.conditions if mission.initial_value(c) is None]
    fixed = frozenset(c for c in mission.conditions if mission.initial_value(c))
    todo = [(fixed | {c for c, b in zip(free, bits) if b}, ())
            for bits in product([False, True], repeat=len(free))]
    done = set(todo)
    while todo:
        env = todo.pop()
        for _, _, (conds, counters) in tick(tree, mission, env):
            for bits in product([False, True], repeat=len(mission.volatile)):
                c = (conds - set(mission.volatile)) | {
                    v for v, b in zip(mission.volatile, bits) if b}
                if (c, counters) not in done:
                    done.add((c, counters))
                    todo.append((c, counters))
    return seen


PAPER_MISSIONS = ["alarm", "charge", "patrol1", "patrol2", "pickup"] + [
    str(p) for p in sorted((Path(__file__).parents[1] / "missions").glob("*.toml"))]


@pytest.mark.parametrize("mission_name", PAPER_MISSIONS)
def test_paper_node_statuses_match_the_reference_interpreter(mission_name, monkeypatch):
    from randgen import random_tree as paper_tree
    from smtbt.lint.reach import explore
    from smtbt.lint.rules import reactive_nodes
    mission = load_mission(mission_name)
    rng = random.Random(5)
    for _ in range(25):
        tree = paper_tree(rng, mission, max_leaves=7)
        system = compile_system(mission, tree)
        nodes = node_table(tree, None)
        facts = explore(system, nodes, reactive_nodes(nodes), 200_000)
        assert facts.complete
        ref = _reference_statuses(tree, mission, monkeypatch)
        for n in nodes:
            got = facts.statuses[n.id] | facts.events[n.id]
            assert got == ref.get(id(n.tree), set()), (tree, n.path)




@pytest.mark.slow
def test_reactive_witnesses_replay_in_btcpp_and_btcpp_halts_the_other_child():
    """Random reactive nodes over library subtrees: every two-children-RUNNING witness is a
    run BT.CPP makes, and when the other child has a running action, BT.CPP halts it right
    after the child returned RUNNING (onHalted: it was RUNNING). Otherwise the other child is
    RUNNING through a control node (a wake-up yield, KeepRunningUntilFailure), not an action."""
    pytest.importorskip("behaviortreepy")
    from btcpp_gen import MISSION as GEN, random_tree
    from btcpp_harness import ScriptedChooser, models_from_mission, run_tree
    from smtbt.errors import CompileError
    from smtbt.explore import stepper
    from smtbt.export.btcpp_xml import to_xml
    from smtbt.lint.reach import explore
    from smtbt.lint.rules import reactive_nodes
    from smtbt.tree import Node, to_text
    confirmed = through_control = 0
    for seed in range(200):
        rng = random.Random(seed)
        tree = Node(rng.choice(["ReactiveSequence", "ReactiveFallback"]),
                    tuple(random_tree(rng, 2) for _ in range(rng.randint(2, 3))))
        if "ScriptCondition" in to_text(tree):      # BT.CPP evaluates its script: no choice
            continue
        try:
            system = compile_system(GEN, tree)
        except CompileError:
            continue
        nodes = node_table(tree, None)
        insts = Builder(GEN, tree, None).insts
        facts = explore(system, nodes, reactive_nodes(nodes), 200_000)
        st = stepper(system)
        for r, (i, j, run) in facts.together.items():
            states = list(facts.together_states[r])
            at = states[-1]
            while not system.locations[states[-1][0]].tick_start:    # finish the tick
                states.append(next(iter(st.successors(states[-1])))[1])
            ticks = script_of_run(system, states)
            init = {c: bool(states[0][1] >> k & 1) for k, c in enumerate(system.conditions)}
            chooser = ScriptedChooser(ticks)
            out = run_tree(to_xml(system), models_from_mission(GEN), list(GEN.conditions),
                           init, list(GEN.volatile), chooser, len(ticks))
            assert chooser.mismatch is None, (to_text(tree), chooser.mismatch)

            def names(k):
                return {x.tree.name for x in nodes if nodes[k].subtree >> x.id & 1
                        and x.leaf_no >= 0}
            others = set().union(*[names(c) for c in nodes[r].children if c not in (i, j)])
            halts = []
            for _, e in out.ticks[-1].events[len(run[-1]):]:
                if not e.endswith("_h"):
                    break
                halts.append(e[:-2])
            running_j = [x for x in insts if nodes[j].subtree >> x.id & 1 and x.kind == "action"
                         and 1 <= at[2][x.vars["progress"]] <= x.bound]
            if running_j and {x.tree.name for x in running_j} - others:
                assert set(halts) & ({x.tree.name for x in running_j} - others), \
                    (to_text(tree), run, out.ticks[-1].events)
                confirmed += 1
            elif not running_j:
                through_control += 1
    assert confirmed >= 15 and through_control >= 1


def test_ctrl_c_keeps_what_was_witnessed(monkeypatch):
    """Ctrl-C during the walk: the run found so far is reported, the "never" rules are not."""
    import smtbt.lint.reach as reach
    real = reach.stepper
    calls = [0]

    class Interrupting:
        def __init__(self, st):
            self.st = st

        def initial(self):
            return self.st.initial()

        def settle(self, states, loop):
            return self.st.settle(states, loop)

        def successors(self, state):
            calls[0] += 1
            if calls[0] > 12:
                raise KeyboardInterrupt
            return self.st.successors(state)

    monkeypatch.setattr(reach, "stepper", lambda *args: Interrupting(real(*args)))
    report = _lint_xml("reactive_573.xml")
    assert report.interrupted and not report.complete
    assert [f.rule for f in report.findings] == ["reactive-multiple-running"]
    assert "unreachable" in report.undecided
    assert any("interrupted" in n for n in report.notes)


def test_nav2_follow_point_runs_on_by_design():
    """nav2's follow_point.xml never succeeds (KeepRunningUntilFailure around FollowPath): the
    idiom, not a defect; lint explores all its states and reports nothing."""
    path = Path(__file__).parents[1] / "corpus" / "nav2" / "follow_point.xml"
    mission = load_mission("nav2")
    tree, source = load_tree("@" + str(path), mission)
    report = lint(compile_system(mission, tree, source), source)
    assert report.complete and report.findings == ()
