"""The real BehaviorTree.CPP 4.8.2 (PyPI ``behaviortreepy``) loads what smtbt reads, and runs it
as smtbt says: trees spread over files, a project folder, and the attributes an editor writes.

* **Which attributes BT.CPP ignores** is asked of BT.CPP: each name of a list (editor names,
  odd first characters, ports no node has) on a control, a decorator and a leaf: BT.CPP builds
  the tree exactly when smtbt compiles it, and exactly when
  :func:`smtbt.nodes.attributes.btcpp_ignores` says so.
* **Files**: BT.CPP registers the files (``registerBehaviorTreeFromText`` of each, in order)
  and creates the tree by ID; every run it makes, over seeded random leaf choices, is a run of
  the system smtbt compiles from ``--include`` / ``--tree-dir``: t07 and t14 with their other
  documents, the project folder (the files :func:`~smtbt.syntax.tree_files.folder_files`
  picks), and the editor-saved tree.
* **Duplicate IDs**: BT.CPP keeps the tree registered last, silently (so which one runs
  depends on the order): the reason smtbt refuses them.
"""

from __future__ import annotations

import random
import re
from pathlib import Path

import pytest

from btcpp_gen import tick_events
from btcpp_harness import (BTCPPError, RandomChooser, btcpp_loads, models_from_mission,
                           run_registered, run_tree)
from smtbt.compiler import compile_system
from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.nodes.attributes import btcpp_ignores
from smtbt.runs import first_mismatch
from smtbt.syntax.btcpp_xml import declared_kinds, parse_xml
from smtbt.syntax.tree_files import folder_files, registered_files

bt = pytest.importorskip("behaviortreepy")

CORPUS = Path(__file__).resolve().parents[1] / "corpus"
REAL = CORPUS / "real" / "btcpp"
DIR = CORPUS / "treedir"
SEEDS = 150
TICKS = 10

NAMES = ["_collapsed", "_description", "_uid", "_fullpath", "_favorite", "__shared_blackboard",
         "_autoremap", "_", ":x", "\u00e9ta", "colour", "Colour", "x:y", "x_1", "name"]
HOSTS = ['<Sequence {a}="v"><AlwaysSuccess/></Sequence>',
         '<RetryUntilSuccessful num_attempts="2" {a}="v"><AlwaysSuccess/></RetryUntilSuccessful>',
         '<Sequence><AlwaysSuccess {a}="v"/></Sequence>']
PLAIN = parse_mission('name = "m"\nsemantics = "btcpp"\nconditions = []\nspec = "G true"\n')


@pytest.mark.parametrize("host", HOSTS)
@pytest.mark.parametrize("attr", NAMES)
def test_btcpp_builds_the_tree_exactly_when_smtbt_compiles_it(attr, host):
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="M">{host.format(a=attr)}</BehaviorTree></root>'
    loads = btcpp_loads(xml)
    try:
        system = compile_system(PLAIN, parse_xml(xml, "t.xml", PLAIN), "t.xml")
        ours = True
    except SmtbtError:
        ours = False
    if attr != "name":
        assert btcpp_ignores(attr) == loads
    if host == HOSTS[2] and not loads:
        # a port that a library leaf lacks: BT.CPP refuses it; smtbt's compiler keeps it as
        # "kept, not modelled" (a known difference, left to the compiler: not an editor's)
        assert ours and any(u.startswith(f"AlwaysSuccess.{attr}=") for u in system.unmodelled)
        return
    assert ours == loads, f"{attr!r} on {host}: BT.CPP {'loads' if loads else 'refuses'} it"
    if ours:
        assert not any(attr in u for u in system.unmodelled)    # ignored, not "kept"


def _lockstep(mission, tree, runs) -> int:
    """Every BT.CPP run of ``runs(seed)`` is a run of the compiled system; returns how many
    events were compared."""
    system = compile_system(mission, tree)
    compared = 0
    for seed in range(SEEDS):
        run = runs(seed)
        events, ends = tick_events(t.events for t in run.ticks)
        bad = first_mismatch(system, events, ends)
        assert bad is None, f"seed {seed}: BT.CPP's run leaves our system at {events[:bad + 1]}"
        compared += len(events)
    return compared


def _init(mission, seed: int) -> dict[str, bool]:
    rng = random.Random(seed)
    return {c: rng.random() < 0.5 for c in mission.conditions}


def btcpp_text(text: str, mission) -> str:
    """The XML BT.CPP is given: the mission leaves' ports dropped (behaviortreepy registers a
    Python leaf without ports, so BT.CPP would refuse ``message="..."``; smtbt keeps them
    "not modelled"). Their ``name`` and every attribute not starting with a letter (an
    editor's) stay, as do every other node's."""
    leaves = "|".join(re.escape(n) for n in mission.node_names)

    def strip(m: re.Match) -> str:
        attrs = re.sub(r'\s(?!name=)[A-Za-z][\w:.-]*="[^"]*"', "", m.group(2))
        return f"<{m.group(1)}{attrs}"
    return re.sub(rf"<({leaves})(\s[^>]*)?(?=/?>)", lambda m: strip(m) if m.group(2) else
                  m.group(0), text)


def _files_case(mission, main: Path, files: list[str], tree_id: str) -> int:
    also = registered_files(files, exclude=str(main))
    tree = parse_xml(main.read_text(), str(main), mission, tree_id, also)
    texts = [btcpp_text(text, mission) for text, _ in also] + [
        btcpp_text(main.read_text(), mission)]

    def runs(seed: int):
        rng = random.Random(seed)
        return run_registered(texts, tree_id, models_from_mission(mission),
                              list(mission.conditions), _init(mission, seed),
                              list(mission.volatile), RandomChooser(rng), TICKS)
    return _lockstep(mission, tree, runs)


def test_t07_and_t14_run_in_btcpp_as_smtbt_reads_them():
    t07 = [REAL / f"t07_load_multiple_xml_{x}.xml" for x in "abc"]
    assert _files_case(load_mission(REAL / "t07_load_multiple_xml_a.toml"), t07[0],
                       [str(t07[1]), str(t07[2])], "MainTree") > SEEDS
    t14 = [REAL / f"t14_subtree_model_{x}.xml" for x in "ab"]
    assert _files_case(load_mission(REAL / "t14_subtree_model_b.toml"), t14[1],
                       [str(t14[0])], "MainTree") >= SEEDS * TICKS


def test_the_folder_btcpp_registers_is_the_one_smtbt_reads():
    folder = DIR / "project"
    files = folder_files(str(folder))
    assert [Path(f).name for f in files] == ["approach.xml", "grasp.xml", "main.xml"]
    factory = bt.BehaviorTreeFactory()
    for name in ("MoveTo", "CloseGripper"):
        factory.register_simple_action(name, lambda node: bt.NodeStatus.SUCCESS)
    factory.register_simple_condition("IsNear", lambda node: bt.NodeStatus.SUCCESS)
    for f in files:
        factory.register_behavior_tree_from_text(Path(f).read_text())
    ours = {d.name for f in files for d in declared_kinds(Path(f).read_text(), f)
            if d.kind == "tree"}
    assert set(factory.registered_behavior_trees()) == ours == {"MainTree", "Approach", "Grasp"}
    mission = load_mission(DIR / "project.toml")
    assert _files_case(mission, folder / "main.xml", files, "MainTree") > SEEDS * TICKS


def test_the_editor_saved_tree_runs_as_the_plain_one():
    mission = load_mission(CORPUS / "groot2" / "pick.toml")
    for name in ("pick_editor.xml", "pick_plain.xml"):
        path = CORPUS / "groot2" / name
        tree = parse_xml(path.read_text(), str(path), mission)
        xml = btcpp_text(path.read_text(), mission)
        assert ("_uid=" in xml) == (name == "pick_editor.xml")    # the editor's attributes stay

        def runs(seed: int, xml=xml):
            return run_tree(xml, models_from_mission(mission), list(mission.conditions),
                            _init(mission, seed), list(mission.volatile),
                            RandomChooser(random.Random(seed)), TICKS)
        assert _lockstep(mission, tree, runs) > SEEDS * TICKS


def test_btcpp_keeps_the_tree_registered_last():
    a, b = DIR / "dup" / "a.xml", DIR / "dup" / "b.xml"
    for order, ticked in (([a, b], ["IsNear", "CloseGripper"]), ([b, a], ["CloseGripper"])):
        seen: list[str] = []
        factory = bt.BehaviorTreeFactory()
        factory.register_simple_condition(
            "IsNear", lambda node: (seen.append("IsNear"), bt.NodeStatus.SUCCESS)[1])
        factory.register_simple_action(
            "CloseGripper", lambda node: (seen.append("CloseGripper"), bt.NodeStatus.SUCCESS)[1])
        for f in order:
            factory.register_behavior_tree_from_text(f.read_text())   # no error either way
        assert factory.create_tree("MainTree").tick_once() == bt.NodeStatus.SUCCESS
        assert seen == ticked


def test_a_missing_subtree_is_refused_by_both():
    t07 = REAL / "t07_load_multiple_xml_a.xml"
    with pytest.raises(BTCPPError):
        run_registered([t07.read_text()], "MainTree", {}, [], {}, [], RandomChooser(random.Random(0)),
                       1)
    with pytest.raises(SmtbtError, match="SubA"):
        parse_xml(t07.read_text(), str(t07))


def test_names_btcpp_accepts_run_as_smtbt_reads_them():
    """bt_demo_skills::Trigger as an element, "arm/close gripper" as an ID: BT.CPP registers
    and runs them, and its runs are runs of the system; the exported XML (explicit form for
    such names) is what BT.CPP runs too."""
    from smtbt.export.btcpp_xml import to_xml
    mission = load_mission(CORPUS / "names" / "skills.toml")
    path = CORPUS / "names" / "skills.xml"
    tree = parse_xml(path.read_text(), str(path), mission)
    exported = to_xml(compile_system(mission, tree))
    assert '<Action ID="arm/close gripper"/>' in exported
    for xml in (path.read_text(), exported):
        def runs(seed: int, xml=xml):
            return run_tree(xml, models_from_mission(mission), list(mission.conditions),
                            _init(mission, seed), list(mission.volatile),
                            RandomChooser(random.Random(seed)), TICKS)
        assert _lockstep(mission, tree, runs) > SEEDS * TICKS


def test_btcpp_registers_a_project_file_and_the_same_file_again(monkeypatch):
    """The Groot2 project file's <include>s register the folder's trees (relative to the cwd,
    as loadFromText reads them; loadFromFile would use the file's folder), and registering
    main.xml again afterwards is no error: smtbt reads the pair as one registration."""
    folder = DIR / "project"
    monkeypatch.chdir(folder)
    factory = bt.BehaviorTreeFactory()
    for name in ("MoveTo", "CloseGripper"):
        factory.register_simple_action(name, lambda node: bt.NodeStatus.SUCCESS)
    factory.register_simple_condition("IsNear", lambda node: bt.NodeStatus.SUCCESS)
    factory.register_behavior_tree_from_text((folder / "project.btproj").read_text())
    factory.register_behavior_tree_from_text((folder / "main.xml").read_text())
    assert set(factory.registered_behavior_trees()) == {"MainTree", "Approach", "Grasp"}
    # (MainTree calls MoveTo goal=..., a port a Python leaf cannot declare: Grasp has none)
    assert factory.create_tree("Grasp").tick_once() == bt.NodeStatus.SUCCESS
    also = registered_files([str(folder / "project.btproj")], exclude=str(folder / "main.xml"))
    tree = parse_xml((folder / "main.xml").read_text(), str(folder / "main.xml"), None, None,
                     also)
    assert tree.kind == "Sequence" and len(tree.children) == 2
