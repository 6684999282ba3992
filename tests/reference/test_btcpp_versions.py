"""BehaviorTree.CPP releases built from source, run through the version harness (issue 19).

What it checks: that ``btcpp_versions.run_tree`` really runs the tagged release (each test
shows a behaviour one release has and another has not, with leaves scripted to the same
choices), and that the pipe driver is faithful (the 4.8.2 driver built from the tag makes the
same runs as PyPI ``behaviortreepy``, which bundles 4.8.2). The facts are the ones the git
history gives (docs/semantics.md, "BT.CPP versions"): the commit is named at each test.

The drivers are built on first use (minutes each) and cached (``tests/btcpp_builds.py``);
``.ci/run`` builds them before the tests.
"""

from __future__ import annotations

import random

import pytest

pytest.importorskip("behaviortreepy")

from btcpp_builds import can_run  # noqa: E402
from btcpp_harness import ActionModel, main_tree  # noqa: E402
from btcpp_versions import BTCPPError, RandomChooser, ScriptedChooser, run_tree  # noqa: E402

ACTIONS = {"A": ActionModel(running_bound=2, may_fail=True),
           "E": ActionModel(running_bound=2, may_fail=True)}
CONDITIONS = ["C1", "C2"]

pytestmark = pytest.mark.skipif(can_run() is not None, reason=str(can_run()))


def v3_tree(body: str) -> str:
    """A BT.CPP 3 document (no BTCPP_format) holding one tree whose root is ``body``."""
    return f'<root main_tree_to_execute="Main"><BehaviorTree ID="Main">{body}</BehaviorTree></root>'


def scripted(version: str, xml: str, script: list[str]) -> tuple[list[str], str | None]:
    """The compact run of ``xml`` in ``version`` with leaves choosing as ``script`` says, and
    the chooser's first disagreement with the script (None: the release ran the script)."""
    chooser = ScriptedChooser(script)
    run = run_tree(xml, ACTIONS, CONDITIONS, {"C1": True, "C2": True}, ["C1"], chooser,
                   len(script), version=version, stop_on_error=True)
    return run.compact(), chooser.mismatch


def plain(script: list[str]) -> list[str]:
    """A script as the run's compact form: without the volatile settings ``C=0``/``C=1``."""
    return [" ".join(t for t in tick.split(" ") if "=" not in t) for tick in script]


def test_v3_names_load_only_in_3_8():
    """3.8.7's factory registers SequenceStar and BlackboardCheckInt (src/bt_factory.cpp);
    4.x has neither (SequenceStar only under USE_BTCPP3_OLD_NAMES)."""
    for body in ('<SequenceStar><A/><E/></SequenceStar>',
                 '<BlackboardCheckInt value_A="1" value_B="1"><A/></BlackboardCheckInt>'):
        got, miss = scripted("3.8.7", v3_tree(body), ["A_s E_s|SUCCESS"] if "Star" in body
                             else ["A_s|SUCCESS"])
        assert miss is None, (body, got, miss)
        for v in ("4.3.5", "4.8.2", "4.10.0"):
            with pytest.raises(BTCPPError, match="not recognized|not a registered node"):
                scripted(v, main_tree(body), ["A_s"])


@pytest.mark.parametrize("name", ["RetryUntilSuccesful", "FallbackStar", "SequenceWithMemory"])
def test_names_3_8_does_not_register(name: str):
    """RetryUntilSuccesful's registration is commented out since 3.6.1 (4b87a8e5, "remove
    deprecated code"); FallbackStar is BT.CPP 2's name (3.8's MigrationGuide); and
    SequenceWithMemory is 4.x's name for SequenceStar."""
    extra = ' num_attempts="2"' if "Retry" in name else ""
    body = f"<{name}{extra}><A/></{name}>" if "Retry" in name else f"<{name}><A/><E/></{name}>"
    with pytest.raises(BTCPPError, match=f"not recognized: {name}"):
        scripted("3.8.7", v3_tree(body), ["A_s"])


def test_retry_retries_within_the_tick_in_3_8_and_yields_in_4():
    """3.8's RetryNode loops inside one tick; every 4.x (retry_node.cpp since 4.0.1) returns
    RUNNING after a failed attempt and retries at the next root tick."""
    body = '<RetryUntilSuccessful num_attempts="3"><A/></RetryUntilSuccessful>'
    assert scripted("3.8.7", v3_tree(body), ["A_f A_s|SUCCESS"]) == (["A_f A_s|SUCCESS"], None)
    for v in ("4.3.5", "4.8.2", "4.10.0"):
        assert scripted(v, main_tree(body), ["A_f|RUNNING", "A_s|SUCCESS"]) == (
            ["A_f|RUNNING", "A_s|SUCCESS"], None), v


def test_reactive_fallback_resets_the_failed_children_from_4_3_6():
    """Before 4fec9893 (4.3.6) a RUNNING child of ReactiveFallback halted only the children
    after it: a stateful child that had failed kept its FAILURE and was not ticked again (its
    tick returns the old status). 3.8.7 (51f92c49 in 3.8.6, db25cfbd) and 4.3.6+ reset it."""
    xml = main_tree("<ReactiveFallback><E/><A/></ReactiveFallback>")
    script = ["E_f A_r|RUNNING", "E_s A_h|SUCCESS"]
    got, miss = scripted("4.3.5", xml, script)
    assert got == ["E_f A_r|RUNNING", "A_s|SUCCESS"] and miss is not None
    for v in ("4.8.2", "4.10.0"):
        assert scripted(v, xml, script) == (script, None), v
    assert scripted("3.8.7", v3_tree("<ReactiveFallback><E/><A/></ReactiveFallback>"),
                    script) == (script, None)


def test_reactive_sequence_throws_on_a_second_running_child_until_4_6():
    """From 53e1f153 (4.3.8; the check itself since 1e27f646, 4.2.0) to 97a434d7 (4.6.0),
    ReactiveSequence threw when a second child returned RUNNING; 4.6.0 made it opt-in."""
    script = ["E_r|RUNNING", "E_s A_r|RUNNING", "E_r A_h|RUNNING"]
    xml = main_tree("<ReactiveSequence><E/><A/></ReactiveSequence>")
    got, _ = scripted("4.3.5", xml, script)
    assert got[-1] == "E_s A_r|ERROR", got
    for v in ("4.8.2", "4.10.0"):
        assert scripted(v, xml, script) == (script, None), v
    assert scripted("3.8.7", v3_tree("<ReactiveSequence><E/><A/></ReactiveSequence>"),
                    script) == (script, None)


def test_halted_sequence_with_memory_keeps_its_place_from_4_4_1():
    """f3a6c429 (4.4.1, "don't reset SequenceWithMemory when halted"): a halted
    SequenceWithMemory resumes at the child it had reached; 4.3.5 and 3.8's SequenceStar
    start over. (4.x also yields RUNNING after a child's synchronous success.)"""
    body = "<ReactiveSequence><C1/><SequenceWithMemory><A/><E/></SequenceWithMemory></ReactiveSequence>"
    first = ["C1_s A_s|RUNNING", "C1=0 C1_f|FAILURE"]
    assert scripted("4.3.5", main_tree(body), first + ["C1=1 C1_s A_s|RUNNING"]) == (
        ["C1_s A_s|RUNNING", "C1_f|FAILURE", "C1_s A_s|RUNNING"], None)
    for v in ("4.8.2", "4.10.0"):
        assert scripted(v, main_tree(body), first + ["C1=1 C1_s E_s|SUCCESS"]) == (
            ["C1_s A_s|RUNNING", "C1_f|FAILURE", "C1_s E_s|SUCCESS"], None), v
    v3 = v3_tree(body.replace("SequenceWithMemory", "SequenceStar"))
    script = ["C1_s A_s E_r|RUNNING", "C1=0 C1_f E_h|FAILURE", "C1=1 C1_s A_s E_s|SUCCESS"]
    assert scripted("3.8.7", v3, script) == (plain(script), None)


@pytest.mark.slow
def test_driver_makes_the_runs_of_the_bindings():
    """The pipe driver built from tag 4.8.2 and behaviortreepy (bundling 4.8.2) make the same
    runs on test_lockstep's first 150 seeded trees: the driver adds nothing of its own."""
    from btcpp_gen import MISSION, random_tree
    from btcpp_harness import models_from_mission
    from smtbt.compiler import compile_system
    from smtbt.errors import CompileError
    from smtbt.export.btcpp_xml import to_xml

    compared = 0
    for seed in range(150):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4))
        try:
            xml = to_xml(compile_system(MISSION, tree))
        except CompileError:
            continue
        runs = []
        for driver in (False, True):
            r = random.Random(seed)
            init = {"C1": r.random() < 0.5, "C2": True}
            runs.append(run_tree(xml, models_from_mission(MISSION), list(MISSION.conditions),
                                 init, list(MISSION.volatile), RandomChooser(r), 12,
                                 version="4.8.2", driver=driver, stop_on_error=True).compact())
        assert runs[0] == runs[1], (seed, runs)
        compared += 1
    assert compared >= 130


def test_parallel_ports_by_version():
    """3.8's Parallel reads ``success_threshold`` / ``failure_threshold`` (3.8.7
    ``parallel_node.h``; without success_threshold its tick throws), 4.x reads
    ``success_count`` / ``failure_count`` (4.0.1 on); a port of the other version, or
    ``threshold``, is a port the node does not declare: BT.CPP refuses the tree."""
    v3 = "<Parallel {}><A/><E/></Parallel>"
    got, miss = scripted("3.8.7", v3_tree(v3.format('success_threshold="1"')),
                         ["A_r E_s A_h|SUCCESS"])
    assert (got, miss) == (["A_r E_s A_h|SUCCESS"], None)
    got, _ = scripted("3.8.7", v3_tree(v3.format("")), ["A_r"])
    assert got == ["|ERROR"]
    for port in ('threshold="1"', 'success_count="1"'):
        with pytest.raises(BTCPPError, match="does not contain a port"):
            scripted("3.8.7", v3_tree(v3.format(port)), ["A_r"])
    for v in ("4.3.5", "4.8.2", "4.10.0"):
        assert scripted(v, main_tree(v3.format('success_count="1"')),
                        ["A_r E_s A_h|SUCCESS"]) == (["A_r E_s A_h|SUCCESS"], None), v
        for port in ('threshold="1"', 'success_threshold="1"'):
            with pytest.raises(BTCPPError):
                scripted(v, main_tree(v3.format(port)), ["A_r"])


def _lockstep_mismatches(version: str, count: int) -> tuple[int, list[tuple[int, str]]]:
    """test_lockstep's first ``count`` seeded trees run in ``version`` (same seeds and
    choosers), each run checked against the compiled (4.8.2) system: how many trees were run,
    and (seed, tree text) of those whose run leaves the system or makes BT.CPP raise."""
    from btcpp_gen import MISSION, random_tree, tick_events
    from btcpp_harness import models_from_mission
    from smtbt.compiler import compile_system
    from smtbt.errors import CompileError
    from smtbt.export.btcpp_xml import to_xml
    from smtbt.runs import first_mismatch
    from smtbt.tree import to_text

    checked, bad = 0, []
    for seed in range(count):
        rng = random.Random(seed)
        tree = random_tree(rng, rng.randint(1, 4))
        try:
            system = compile_system(MISSION, tree)
        except CompileError:
            continue
        init = {"C1": rng.random() < 0.5, "C2": True}
        run = run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                       init, list(MISSION.volatile), RandomChooser(rng), 12, version=version,
                       stop_on_error=True)
        events, ends = tick_events(t.events for t in run.ticks)
        if run.error is not None or first_mismatch(system, events, ends) is not None:
            bad.append((seed, to_text(tree)))
        checked += 1
    return checked, bad


@pytest.mark.slow
def test_4_3_5_leaves_the_system_only_under_reactive_nodes():
    """4.3.5 predates the ReactiveFallback reset (4.3.6), the halt of every other child
    (4.3.8) and the end of the multiple-RUNNING throw (4.6.0): some of its runs leave the
    4.8.2 system, and each such tree has a ReactiveSequence or a ReactiveFallback."""
    checked, bad = _lockstep_mismatches("4.3.5", 400)
    assert checked >= 360 and bad, "4.3.5 made only 4.8.2's runs: is it really 4.3.5?"
    assert all("Reactive" in text for _, text in bad), bad


@pytest.mark.parametrize("version,resets", [("3.8.5", False), ("3.8.6", True), ("3.8.7", True),
                                             ("4.3.5", False), ("4.3.6", True), ("4.8.2", True)])
def test_the_reactive_fallback_reset_boundary(version: str, resets: bool):
    """The releases issue 19 names for nav2's GoalUpdated finding: ReactiveFallback re-ticks
    a child that failed before the RUNNING one from 3.8.6 (51f92c49) and 4.3.6 (4fec9893), not
    in 3.8.5 and 4.3.5, where the failed stateful child keeps FAILURE and is skipped."""
    body = "<ReactiveFallback><E/><A/></ReactiveFallback>"
    xml = v3_tree(body) if version.startswith("3.") else main_tree(body)
    got, miss = scripted(version, xml, ["E_f A_r|RUNNING", "E_s A_h|SUCCESS"])
    if resets:
        assert (got, miss) == (["E_f A_r|RUNNING", "E_s A_h|SUCCESS"], None)
    else:
        assert got == ["E_f A_r|RUNNING", "A_s|SUCCESS"] and miss is not None


# -- versioned node rules: each release's build against the system compiled at it ----------

RELEASE_TREES = 150          # test_lockstep's seeded trees, per release and direction
VERSIONED_TREES = 60         # and btcpp_release_lockstep.versioned_tree's


@pytest.mark.slow
@pytest.mark.parametrize("version", ["4.3.5", "4.3.6", "4.10.0"])
def test_release_runs_are_runs_of_the_system_at_that_release(version: str):
    """With the node rules of ``version`` (smtbt.semantics.NodeFacts), its build's runs of
    test_lockstep's first RELEASE_TREES seeded trees, and of VERSIONED_TREES trees nested of
    the kinds whose rules differ by release (ReactiveSequence, ReactiveFallback,
    SequenceWithMemory), are runs of the system compiled at that release; and random runs of
    the system (over test_lockstep's replayed leaves) replay in it event for event: 0
    differences, in both directions. A run BT.CPP ends with 4.3.5's / 4.3.6's LogicError
    ("only a single child can return RUNNING") must end in the system's
    ReactiveSequence_error, and some do. (4.8.2 is test_lockstep's, over 1000 trees; that the
    4.8.2 system is wrong for 4.3.5, test_4_3_5_leaves_the_system_only_under_reactive_nodes.
    4.10.0's rules are 4.8.2's: nothing in the history between them touches these nodes.)"""
    from btcpp_release_lockstep import both_directions, mission_at
    from smtbt.nodes import use_release
    bad, checked, errors = [], [0, 0], [0, 0]
    try:
        for k, _, problem, stopped in both_directions(
                version, ((False, RELEASE_TREES), (True, VERSIONED_TREES))):
            checked[k] += 1
            errors[k] += stopped
            if problem is not None:
                bad.append(problem)
    finally:
        use_release(None)            # the library as 4.8.2 has it, for the tests after
    assert bad == [], bad[:3]
    assert min(checked) >= (RELEASE_TREES + VERSIONED_TREES) * 0.9, checked
    throws = mission_at(version).rules.node_facts.error_events
    assert (min(errors) > 0) == bool(throws), (errors, throws)


# -- BT.CPP 3.8 (ROS 2 Humble): random trees over 3.8's library, in its version-3 XML -----

V3_TREES = 500               # test_lockstep's seeds drawn over 3.8's library, per direction
V3_VERSIONED = 100           # and versioned_tree's (ReactiveSequence/Fallback, SequenceStar)


@pytest.mark.slow
@pytest.mark.parametrize("version", ["3.8.5", "3.8.6", "3.8.7"])
def test_3_8_runs_are_runs_of_the_system_at_that_release(version: str):
    """Seeded random trees over BT.CPP 3.8's node library (the generator draws what the
    release registers: SequenceStar, BlackboardCheckInt/String, 3.8's Parallel with
    success_threshold / failure_threshold, Retry and Repeat that loop inside one tick; no
    SequenceWithMemory, RunOnce, ParallelAll, ScriptCondition), exported as version-3 XML
    (no BTCPP_format) and run in the 3.8 build: every run is a run of the system compiled at
    that release, and random runs of the system replay in it event for event, 0 differences.
    A tick that never returns (``<Repeat num_cycles="-1"><C2/></Repeat>`` loops inside the
    tick) is compared up to where the driver stops it. Across releases the same trees differ
    (3.8.5's reactive nodes halt the children after the RUNNING one, 3.8.6's those before):
    tests/btcpp_release_lockstep.py's functions with the system of one release and the build
    of the other find differences (docs/semantics.md gives the counts)."""
    from btcpp_release_lockstep import both_directions
    from smtbt.nodes import use_release
    from smtbt.tree import to_text
    bad, checked, kinds = [], [0, 0], set()
    try:
        for k, (tree, _), problem, _ in both_directions(
                version, ((False, V3_TREES), (True, V3_VERSIONED))):
            checked[k] += 1
            text = to_text(tree)
            kinds |= {w for w in ("SequenceStar", "BlackboardCheck", "success_threshold",
                                  "RetryUntilSuccessful", "Repeat") if w in text}
            if problem is not None:
                bad.append(problem)
    finally:
        use_release(None)
    assert bad == [], bad[:3]
    assert min(checked) >= (V3_TREES + V3_VERSIONED) * 0.85, checked
    assert kinds == {"SequenceStar", "BlackboardCheck", "success_threshold",
                     "RetryUntilSuccessful", "Repeat"}, kinds
