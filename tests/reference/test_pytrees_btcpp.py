"""py_trees export under the btcpp semantics: the module, ticked in py_trees 2.x, runs as the
verified system (BehaviorTree.CPP 4.8.2 through smtbt's node rules).

* lockstep: seeded random trees over the node library (``btcpp_gen``), exported, imported and
  ticked 12 times with a seeded random environment; the events (halts included, a tick with no
  leaf event is ``idle``) with their tick ends must be a run prefix of the compiled system;
* hand-written runs with the exact events BehaviorTree.CPP produces (written from BT.CPP's
  behaviour, ``reference/btcpp-facts.md`` and its sources, with one root tick per
  ``tick_exactly_once``; replayed in the real BT.CPP when ``behaviortreepy`` is installed);
* what the export refuses (RunOnce's SKIPPED) is one clear line.
"""

from __future__ import annotations

import os
import random
import subprocess
import sys
import time
import types
from dataclasses import replace
from pathlib import Path

import pytest

from btcpp_gen import MISSION, MISSION_TEXT, random_tree
from catalog import PAPER_TREES
from smtbt.errors import CompileError, SmtbtError
from smtbt.export import pytrees as ex
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.runs import first_mismatch
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.tree import Leaf, Node, to_text

py_trees = pytest.importorskip("py_trees")

TICKS = 12
_loaded = 0


def load(source: str):
    """The generated module, imported from its text."""
    global _loaded
    _loaded += 1
    module = types.ModuleType(f"smtbt_btcpp_generated_{_loaded}")
    exec(compile(source, f"<{module.__name__}>", "exec"), module.__dict__)
    return module


def run(module, env, ticks: int = TICKS):
    py_trees.blackboard.Blackboard.clear()
    tree = module.create_tree(env)
    for _ in range(ticks):
        tree.tick()
    return env


def per_tick(env) -> list[str]:
    ticks, cur = [], []
    for event, end in zip(env.events, env.ends):
        cur.append(event)
        if end:
            ticks.append(" ".join(cur))
            cur = []
    assert not cur, "every tick ends"
    return ticks


# -- lockstep: random trees -----------------------------------------------------------------

def _lockstep(mission, trees, runs: int) -> tuple[int, int, int]:
    """Trees exported and checked, refused, ticks; asserts every run is a run of the system."""
    checked = refused = ticks = 0
    for seed, tree in trees:
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        try:
            source = ex.to_module(system)
        except SmtbtError as e:
            assert "RunOnce with then_skip=true" in str(e), e
            refused += 1
            continue
        module = load(source)
        for r in range(runs):
            env = run(module, module.Environment(rng=random.Random(seed * 100 + r)))
            ticks += TICKS
            bad = first_mismatch(system, env.events, env.ends)
            assert bad is None, (f"seed {seed}.{r}: {to_text(tree)}: the py_trees run leaves the "
                                 f"system at event {bad}: {env.events[:bad + 1]}")
        checked += 1
    return checked, refused, ticks


def test_lockstep_random_trees():
    def trees():
        for seed in range(400):
            rng = random.Random(seed)
            yield seed, random_tree(rng, rng.randint(1, 4))
    start = time.perf_counter()
    checked, refused, ticks = _lockstep(MISSION, trees(), runs=2)
    assert checked >= 350 and refused > 0, (checked, refused)
    print(f"lockstep: {checked} trees, {ticks} ticks, {refused} refused, "
          f"{time.perf_counter() - start:.1f} s")


INSTANCES = parse_mission(MISSION_TEXT.replace('name = "lockstep"', 'name = "lockstep-timed"')
                          + '[instances.slow]\naction = "A"\nrunning_bound = 3\n'
                            'requires = ["C2"]\non_failure = ["!C2"]\n', "timed.toml")


def _timed(rng: random.Random, t):
    """The tree with timers, Sleep, SubTree, RunOnce then_skip=false and instance names."""
    if isinstance(t, Node):
        kids = tuple(_timed(rng, c) for c in t.children)
        attrs = (("then_skip", "false"),) if t.kind == "RunOnce" else t.attrs
        t = Node(t.kind, kids, attrs)
    elif t.name in ("AlwaysSuccess", "AlwaysFailure") and rng.random() < 0.6:
        t = Leaf("Sleep", (("msec", rng.choice(["0", "20"])),))
    elif t.name == "A" and rng.random() < 0.5:
        t = Leaf("A", (("name", "slow"),))
    r = rng.random()
    if r < 0.12:
        return Node("Timeout", (t,), (("msec", rng.choice(["0", "100"])),))
    if r < 0.2:
        return Node("Delay", (t,), (("delay_msec", "50"),))
    if r < 0.24:
        return Node("SubTree", (t,), (("ID", "Sub"),))
    return t


def test_lockstep_timers_sleep_subtrees_and_instances():
    def trees():
        for seed in range(150):
            rng = random.Random(10_000 + seed)
            yield seed, _timed(rng, random_tree(rng, rng.randint(1, 3)))
    checked, refused, ticks = _lockstep(INSTANCES, trees(), runs=2)
    assert checked >= 140 and refused == 0, (checked, refused)


@pytest.mark.parametrize("mission,text", [(m, t) for m, ts in PAPER_TREES.items() for t in ts])
def test_paper_trees_under_btcpp(mission, text):
    m = load_mission(mission).with_semantics("btcpp")
    system = compile_system(m, parse_tree(text))
    module = load(ex.export(system, m.spec))
    kinds = set()
    for seed in range(20):
        env = run(module, module.Environment(seed))
        bad = first_mismatch(system, env.events, env.ends)
        assert bad is None, (seed, env.events[:bad + 1])
        kinds.update(e[-2:] for e in env.events)
    assert {"_s", "_r"} <= kinds


# -- hand-written runs: BehaviorTree.CPP's events ------------------------------------------

# (tree, C1 before each tick (the last value repeats), the outcomes each action picks in
#  order, the events of each tick). Mission: btcpp_gen.MISSION (A: bound 1, may fail;
#  B: bound 2, requires C2, results !C2; D: synchronous, results C2; E: bound 2, may fail).
HAND = [
    # a reactive sequence halts its running child when an earlier one fails
    ("(ReactiveSequence C1 A)", "1 0", {"A": "r"}, ["C1_s A_r", "C1_f A_h"]),
    # Sequence resumes at the running child; a failure starts it again from the first
    ("(Sequence A E)", "1", {"A": "ss", "E": "frrs"}, ["A_s E_f", "A_s E_r", "E_r", "E_s"]),
    ("(Fallback A E)", "1", {"A": "f", "E": "rrs"}, ["A_f E_r", "E_r", "E_s"]),
    # ReactiveSequence re-ticks A every tick; A running halts E
    ("(ReactiveSequence A E)", "1", {"A": "rsrs", "E": "rr"},
     ["A_r", "A_s E_r", "A_r E_h", "A_s E_r"]),
    # ReactiveFallback: the condition succeeding halts the running sequence below it
    ("(ReactiveFallback C1 (Sequence A E))", "0 0 1", {"A": "s", "E": "rr"},
     ["C1_f A_s E_r", "C1_f E_r", "C1_s E_h"]),
    # SequenceWithMemory yields after a synchronous child, resumes at the child that failed
    ("(SequenceWithMemory A E)", "1", {"A": "s", "E": "fs"}, ["A_s", "E_f", "E_s"]),
    # Parallel: completed children are not ticked again; an early failure stops it
    ("(Parallel success_count=2 failure_count=1 A E)", "1", {"A": "rs", "E": "rrs"},
     ["A_r E_r", "A_s E_r", "E_s"]),
    ("(Parallel success_count=1 failure_count=1 A E)", "1", {"A": "f"}, ["A_f"]),
    # halts go depth first, left to right
    ("(ReactiveSequence C1 (Parallel success_count=-1 failure_count=1 A E))", "1 0",
     {"A": "r", "E": "r"}, ["C1_s A_r E_r", "C1_f A_h E_h"]),
    # Retry/Repeat: after an idle child's attempt they yield; after a running one they loop
    ("(RetryUntilSuccessful num_attempts=3 A)", "1", {"A": "ffs"}, ["A_f", "A_f", "A_s"]),
    ("(RetryUntilSuccessful num_attempts=3 A)", "1", {"A": "rfs"}, ["A_r", "A_f A_s"]),
    ("(Repeat num_cycles=2 A)", "1", {"A": "rss"}, ["A_r", "A_s A_s"]),
    ("(KeepRunningUntilFailure A)", "1", {"A": "ssf"}, ["A_s", "A_s", "A_f"]),
    # IfThenElse without else returns FAILURE and keeps its condition's status: a stateful
    # action that completed is not ticked again (BT.CPP returns its status), so nothing runs
    ("(IfThenElse A B)", "1", {"A": "f"}, ["A_f", "idle", "idle"]),
    # WhileDoElse keeps the first child's SUCCESS while the second runs
    ("(WhileDoElse A E)", "1", {"A": "ss", "E": "rrss"}, ["A_s E_r", "E_r", "E_s", "A_s E_s"]),
    # a running IfThenElse that is halted resets its condition child: A is ticked again
    ("(ReactiveSequence C1 (IfThenElse A E))", "1 0 1", {"A": "ss", "E": "rr"},
     ["C1_s A_s E_r", "C1_f E_h", "C1_s A_s E_r"]),
    ("(RunOnce then_skip=false A)", "1", {"A": "rf"}, ["A_r", "A_f", "idle", "idle"]),
    # the mission's model: B's result makes its requirement false
    ("(Sequence B B D)", "1", {"B": "ss", "D": "s"}, ["B_s B_f", "B_f"]),
]

# Time and scripts are the environment's (time: Timeout fires / Delay, Sleep end, in order).
TIMED = [
    ("(Timeout msec=100 E)", {"E": "rr"}, "y", ["E_r", "E_h"]),
    ("(Timeout msec=100 E)", {"E": "rrs"}, "nn", ["E_r", "E_r", "E_s"]),
    ("(Timeout msec=0 E)", {"E": "rrs"}, "", ["E_r", "E_r", "E_s"]),
    ("(Delay delay_msec=50 A)", {"A": "s"}, "ny", ["idle", "A_s"]),
    ("(Sequence (Sleep msec=20) A)", {"A": "s"}, "ny", ["idle", "idle", "A_s"]),
    ("(RetryUntilSuccessful num_attempts=2 (Timeout msec=10 E))", {"E": "rr"}, "y",
     ["E_r", "E_h E_r"]),
]


def scripted(module, c1: str, outcomes: dict[str, str], times: str = "", scripts: str = ""):
    class Scripted(module.Environment):
        def __init__(self):
            super().__init__(0)
            self.queue = {a: list(v) for a, v in outcomes.items()}
            self.c1 = [v == "1" for v in c1.split()]
            self.times = list(times)
            self.scripts = list(scripts)

        def outcome(self, action, allowed):
            pick = self.queue[action.leaf].pop(0)
            assert pick in allowed, (action.leaf, pick, allowed)
            return pick

        def choose(self, condition):
            return self.c1.pop(0) if len(self.c1) > 1 else self.c1[0]

        def time_passed(self, node, what):
            return self.times.pop(0) == "y"

        def script_holds(self, node):
            return self.scripts.pop(0) == "1"
    return Scripted()


def _hand_run(text, c1, outcomes, ticks, times=""):
    system = compile_system(MISSION, parse_tree(text))
    module = load(ex.to_module(system))
    env = run(module, scripted(module, c1, outcomes, times), ticks)
    return system, env


@pytest.mark.parametrize("text,c1,outcomes,want", HAND)
def test_hand_written_runs(text, c1, outcomes, want):
    _, env = _hand_run(text, c1, outcomes, len(want))
    assert per_tick(env) == want


@pytest.mark.parametrize("text,c1,outcomes,want", HAND)
def test_hand_written_runs_are_runs_of_the_system(text, c1, outcomes, want):
    system, env = _hand_run(text, c1, outcomes, len(want))
    assert first_mismatch(system, env.events, env.ends) is None


@pytest.mark.parametrize("text,outcomes,times,want", TIMED)
def test_hand_written_timers(text, outcomes, times, want):
    system, env = _hand_run(text, "1", outcomes, len(want), times)
    assert per_tick(env) == want
    assert first_mismatch(system, env.events, env.ends) is None


def test_hand_written_runs_replay_in_btcpp():
    """The hand-written runs are BT.CPP's own: replayed in BehaviorTree.CPP 4.8.2."""
    pytest.importorskip("behaviortreepy")
    from btcpp_harness import ScriptedChooser, ScriptTick, models_from_mission, run_tree
    from smtbt.export.btcpp_xml import to_xml
    for text, c1, _outcomes, want in HAND:
        values = [v == "1" for v in c1.split()]
        script = [ScriptTick([(e.rpartition("_")[0], e) for e in tick.split() if e != "idle"],
                             None, {"C1": values[min(i, len(values) - 1)]} if i else {})
                  for i, tick in enumerate(want)]
        chooser = ScriptedChooser(script)
        system = compile_system(MISSION, parse_tree(text))
        run_tree(to_xml(system), models_from_mission(MISSION), list(MISSION.conditions),
                 {"C1": values[0], "C2": True}, list(MISSION.volatile), chooser, len(want))
        assert chooser.mismatch is None, (text, chooser.mismatch)


def test_instances_keep_their_own_model_and_progress():
    text = "(Parallel success_count=-1 failure_count=1 A (A name=slow))"
    system = compile_system(INSTANCES, parse_tree(text))
    module = load(ex.to_module(system))
    env = module.Environment(0)
    env.outcome = lambda action, allowed: "r" if "r" in allowed else "s"
    run(module, env, 4)
    # A may run 1 tick, the instance slow 3 (its own model; may_fail as A): each counts its own
    assert per_tick(env) == ["A_r A_r", "A_s A_r", "A_r", "A_s"]
    assert first_mismatch(system, env.events, env.ends) is None
    assert "'A[slow]': ((('C2', True),), (), (), (('C2', False),), 3, True)" in ex.to_module(system)


# -- structure ------------------------------------------------------------------------------

def test_nodes_map_to_py_trees_classes():
    text = ("(ReactiveSequence (Sequence C1 A) (Fallback B D) (? C2 E) (Inverter A) "
            "(ForceSuccess A) (ForceFailure A) (KeepRunningUntilFailure A) "
            "(RunOnce then_skip=false A) (SubTree ID=Sub A) AlwaysSuccess AlwaysFailure "
            "(Script code=x) (SequenceWithMemory A B) (Parallel success_count=1 A B) "
            "(ParallelAll A B) (IfThenElse C1 A B) (WhileDoElse C1 A) "
            "(RetryUntilSuccessful num_attempts=2 A) (Repeat num_cycles=2 A) "
            "(Timeout msec=5 A) (Delay delay_msec=5 A) (Sleep msec=5) ScriptCondition)")
    system = compile_system(MISSION, parse_tree(text))
    module = load(ex.to_module(system))
    root = module.create_root()
    c, d, b = py_trees.composites, py_trees.decorators, py_trees.behaviours
    assert type(root) is c.Sequence and root.memory is False
    assert root.name == "lockstep ReactiveSequence"
    kids = root.children
    assert type(kids[0]) is c.Sequence and kids[0].memory is True
    assert type(kids[1]) is c.Selector and kids[1].memory is True
    assert type(kids[2]) is c.Selector and kids[2].memory is False
    assert [type(k) for k in kids[3:9]] == [d.Inverter, d.FailureIsSuccess, d.SuccessIsFailure,
                                            d.SuccessIsRunning, d.OneShot, d.PassThrough]
    assert kids[7].policy is py_trees.common.OneShotPolicy.ON_COMPLETION
    assert [type(k) for k in kids[9:12]] == [b.Success, b.Failure, b.Success]
    assert [type(k) for k in kids[12:]] == [
        module.SequenceWithMemory, module.Parallel, module.ParallelAll, module.IfThenElse,
        module.WhileDoElse, module.RetryUntilSuccessful, module.Repeat, module.Timeout,
        module.Delay, module.Sleep, module.ScriptCondition]
    assert type(kids[0].children[0]) is module.Condition
    assert type(kids[0].children[1]) is module.Action
    assert kids[15].children[1].keeps_status is False              # IfThenElse with 3 children
    ite2 = compile_system(MISSION, parse_tree("(IfThenElse A B)"))
    assert load(ex.to_module(ite2)).create_root().children[0].keeps_status is True
    assert "Parallel" in module.__doc__ and "OneShot" in module.__doc__   # the mapping


def test_deterministic_and_deep():
    tree = parse_tree("A")
    for i in range(300):   # deeper than Python's parser nests parentheses
        tree = Node("Inverter", (tree,)) if i % 2 else Node("Sequence", (tree, parse_tree("C2")))
    system = compile_system(MISSION, tree)
    text = ex.to_module(system)
    assert text == ex.to_module(system)
    module = load(text)
    env = run(module, module.Environment(0), 4)
    assert first_mismatch(system, env.events, env.ends) is None


def test_py_trees_render_btcpp(tmp_path):
    system = compile_system(MISSION, parse_tree("(Sequence (RetryUntilSuccessful "
                                                "num_attempts=2 A) (IfThenElse C1 B E))"))
    (tmp_path / "lock_bt.py").write_text(ex.to_module(system))
    exe = Path(sys.executable).with_name("py-trees-render")
    if not exe.exists():
        pytest.skip("py-trees-render not installed")
    proc = subprocess.run([str(exe), "lock_bt.create_root"], cwd=tmp_path,
                          env=dict(os.environ, PYTHONPATH=str(tmp_path)),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "RetryUntilSuccessful" in "".join(p.read_text() for p in tmp_path.glob("*.dot"))


# -- refused --------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["(RunOnce A)", "(Sequence C1 (RunOnce then_skip=true A))"])
def test_refuses_run_once_skipped(text):
    system = compile_system(MISSION, parse_tree(text))
    with pytest.raises(SmtbtError) as info:
        ex.to_module(system)
    message = str(info.value)
    assert "\n" not in message
    assert "RunOnce with then_skip=true" in message and "SKIPPED" in message
    assert "then_skip=false" in message and "--format btcpp" in message


def test_cli_refuses_with_one_line(tmp_path, capsys):
    from smtbt.cli import main
    mission = tmp_path / "lockstep.toml"
    mission.write_text('''name = "lockstep"\nsemantics = "btcpp"\nconditions = ["C1"]\n'''
                       '''spec = "G F A_s"\n[actions.A]\nrunning_bound = 1\n''')
    out = tmp_path / "bt.py"
    assert main(["export", str(mission), "--bt", "(RunOnce A)", "--format", "pytrees",
                 "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "RunOnce" in err and not out.exists()
    assert main(["export", str(mission), "--bt", "(RunOnce then_skip=false A)", "--format",
                 "pytrees", "-o", str(out)]) == 0
    module = load(out.read_text())
    assert per_tick(run(module, module.Environment(1), 3))[-1] == "idle"


def test_holes_are_refused():
    m = replace(MISSION, _by_name={})
    system = compile_system(m, parse_tree("(Sequence A <X>)"))
    with pytest.raises(SmtbtError, match="holes"):
        ex.to_module(system)


# -- the blackboard -------------------------------------------------------------------------

BOARD_SEEDS = int(os.environ.get("SMTBT_PYTREES_BOARD_SEEDS", "45"))   # more: set it


def _board_case(seed: int):
    """(mission, tree): a random blackboard (blackboard_gen) and a random library tree whose
    leaves are the mission's and Script, ScriptCondition, SetBlackboard, UnsetBlackboard nodes
    with random code over it, and on some nodes the attributes the export writes
    (``_failureIf``, ``_successIf``, ``_onSuccess``, ``_onFailure``, ``_post``, ``_onHalted``)
    or a Precondition (else SUCCESS or FAILURE) around them, Switch2..Switch6 controls
    (blackboard_gen's: a string variable, cases that match, near misses, absent ones), and
    Repeat / Retry counts read from an int variable, LoopInt / LoopBool over literal queues
    (elements in and outside the domain); no ``_skipIf`` or ``_while`` (refused,
    test_blackboard_refusals).
    Odd seeds have the root's events (root_events = true)."""
    from blackboard_gen import (COUNTED, PLACEHOLDERS, _assignment, _switch, _truth,
                                mission_text, random_board, random_node)
    rng = random.Random(f"pytrees-board-{seed}")
    board = random_board(rng)
    text = mission_text(board)
    if seed % 2:
        text = text.replace('semantics = "btcpp"', 'semantics = "btcpp"\nroot_events = true')
    mission = parse_mission(text, "blackboard.toml")
    pool = ["A", "B", "C1", "C2"] + ["_S", "_C", "_B"] * 2 + ["_U"]
    ints = [name for name, ty, _ in board if ty == "int"]
    bools = [name for name, ty, _ in board if ty == "bool"]

    def fill(t):
        if isinstance(t, Leaf):
            out = random_node(rng, PLACEHOLDERS[t.name], board) if t.name in PLACEHOLDERS \
                else t
        else:
            kids = tuple(fill(c) for c in t.children)
            attrs = t.attrs
            if t.kind in COUNTED and ints and rng.random() < 0.6:    # a count from the board
                attrs = ((COUNTED[t.kind], "{" + rng.choice(ints) + "}"),)
            out = _switch(rng, kids, board) if rng.random() < 0.25 and len(kids) < 7 and \
                t.kind not in ("IfThenElse", "WhileDoElse") else Node(t.kind, kids, attrs)
        extra = []
        if rng.random() < 0.15:
            extra.append((rng.choice(["_failureIf", "_successIf"]), _truth(rng, board)))
        if rng.random() < 0.2:
            extra.append((rng.choice(["_onSuccess", "_onFailure", "_post", "_onHalted",
                                      "_onHalted"]), _assignment(rng, board)))
        if extra:
            out = Leaf(out.name, out.attrs + tuple(extra)) if isinstance(out, Leaf) else \
                Node(out.kind, out.children, out.attrs + tuple(extra))
        if (ints or bools) and rng.random() < 0.08:     # a Loop over a literal queue
            if ints and (not bools or rng.random() < 0.5):
                kind, var, parts = "LoopInt", rng.choice(ints), [str(rng.randint(-3, 5))
                                                                 for _ in range(3)]
            else:
                kind, var, parts = "LoopBool", rng.choice(bools), [
                    rng.choice(["true", "false", "1", "0"]) for _ in range(3)]
            queue = ";".join(parts[:rng.randint(0, 3)])
            attrs = (("queue", queue),) + ((("value", "{" + var + "}"),)
                                            if rng.random() < 0.8 else ())
            out = Node(kind, (out,), attrs + (("if_empty", rng.choice(["SUCCESS", "FAILURE"])),))
        if ints and rng.random() < 0.08:
            kind = rng.choice(sorted(COUNTED))
            out = Node(kind, (out,), ((COUNTED[kind], "{" + rng.choice(ints) + "}"),))
        if rng.random() < 0.1:
            out = Node("Precondition", (out,), (("if", _truth(rng, board)),
                                                ("else", rng.choice(["SUCCESS", "FAILURE"]))))
        return out
    return mission, fill(random_tree(rng, rng.randint(1, 3), pool))


def _board_run(module, env, ticks: int = TICKS):
    """Tick until ``ticks`` ticks or the tree stops at a script node; whether it stopped."""
    py_trees.blackboard.Blackboard.clear()
    tree = module.create_tree(env)
    try:
        for _ in range(ticks):
            tree.tick()
    except module.Stopped:
        return True
    return False


def valued_mismatch(system, module, env) -> int | None:
    """The first event of ``env``'s run that no run of ``system`` has there with the same tick
    end and the same blackboard values when it happens (a state's values are those the
    event sees: the steps up to it ran), or None."""
    from smtbt.explore import stepper
    st = stepper(system)
    names = list(module.BOARD)
    ks = [system.var_names.index(n) for n in names]

    def index(name, v):     # from the mission's declaration, not the module's BOARD
        d = system.mission.variable(name)
        if v is None:
            return d.unset_index
        if d.type == "bool":
            assert isinstance(v, bool), (name, v)
            return int(v)
        return next(k for k, x in enumerate(d.values) if x == v and type(x) is type(v))
    want_event = {e: i for i, e in enumerate(system.events)}
    frontier = set(st.initial())
    for i, (event, end, values) in enumerate(zip(env.events, env.ends, env.values)):
        want = tuple(index(n, values[n]) for n in names)
        frontier = {s for s in frontier if tuple(s[2][k] for k in ks) == want}
        nxt = {succ for s in frontier for tr, succ in st.successors(s)
               if succ[3] == want_event.get(event) and tr.ends_tick == end}
        if not nxt:
            return i
        frontier = nxt
    return None


def test_lockstep_blackboard_trees():
    """Random blackboard trees (``_board_case``), exported, imported and ticked in py_trees
    with a seeded environment (random start values where the mission leaves them open): every
    run, with the blackboard's values at every event, is a run of the system, a script node's
    stop (a throw, a value outside its domain) included."""
    checked = runs = stopped = scripted = refused = rooted = attributed = switched = 0
    counted = looped = 0
    from blackboard_gen import _size
    for seed in range(BOARD_SEEDS):
        mission, tree = _board_case(seed)
        if _size(tree) > 12:        # (15 nodes: up to 35 000 transitions, 7 s to compile)
            continue
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        try:
            source = ex.to_module(system)
        except SmtbtError as e:
            assert "RunOnce with then_skip=true" in str(e), e
            refused += 1
            continue
        module = load(source)
        scripted += bool(getattr(module, "SCRIPTS", None))
        attributed += "Attributes('" in source or "Precondition('" in source
        switched += "Switch('" in source
        counted += "BoardRepeat('" in source or "BoardRetryUntilSuccessful('" in source
        looped += "QueueLoop('" in source
        for r in range(2):
            env = module.Environment(rng=random.Random(seed * 100 + r))
            stopped += _board_run(module, env)
            rooted += "root_s" in env.events or "root_f" in env.events
            bad = valued_mismatch(system, module, env)
            assert bad is None, (f"seed {seed}.{r}: {to_text(tree)}: the py_trees run leaves "
                                 f"the system at event {bad}: "
                                 f"{list(zip(env.events, env.values))[:bad + 1]}")
            runs += 1
        checked += 1
    print(f"pytrees blackboard lockstep: {checked} trees, {runs} runs, {stopped} stopped, "
          f"{refused} refused, {rooted} with root events, {attributed} trees with attributes or "
          f"a Precondition, {switched} with a Switch, {counted} with a count from the blackboard, "
          f"{looped} with a Loop")
    assert checked >= 35 and scripted >= 30 and 10 <= stopped <= runs - 30 and rooted >= 20 \
        and attributed >= 20 and switched >= 3 and counted >= 5 and looped >= 5, (
            checked, scripted, runs, stopped, rooted, attributed, switched, counted, looped)


COUNTER = parse_mission(MISSION_TEXT.replace('name = "lockstep"', 'name = "counter"')
                        + '[blackboard]\nn = { type = "int", min = 0, max = 2, init = 0 }\n',
                        "counter.toml")


def test_a_counting_script_runs_and_stops_as_the_system():
    """``n += 1`` before ``n < 2`` and A, n in 0..2: the first tick succeeds with n = 1 on
    the py_trees blackboard, the second fails at the ScriptCondition (n = 2: idle), in the
    third the script leaves the domain and the tree stops with Script_error (n keeps 2, the
    system's state)."""
    system = compile_system(COUNTER, parse_tree(
        '(Sequence (Script code="n += 1") (ScriptCondition code="n < 2") A)', COUNTER))
    module = load(ex.to_module(system))

    class Succeeds(module.Environment):
        def outcome(self, action, allowed):
            return "s"
    env = Succeeds(0)
    assert _board_run(module, env, 5)
    assert env.events == ["A_s", "idle", "Script_error"] and env.ends == [True, True, False]
    assert [v["n"] for v in env.values] == [1, 2, 2]
    assert valued_mismatch(system, module, env) is None
    env.values[1] = {"n": 1}
    assert valued_mismatch(system, module, env) == 1       # the check sees a wrong value


ATTRIBUTE_TREES = [
    # _onHalted after the halt of A (C1 fails while A runs): the next events see n = 2
    ('(ReactiveSequence C1 (A _onHalted="n := 2"))', ("A_h", 0), ("C1_s", 2)),
    # a pre-condition's status, then the post-conditions: the first tick is idle with n = 2
    ('(Sequence (A _successIf="n == 0" _onSuccess="n := 1") (B _failureIf="n == 1" '
     '_onFailure="n := 2" _post="n := n"))', ("idle", 2), ("A_s", 2)),
    # halts deepest first: A's _onHalted, then the Sequence's
    ('(ReactiveFallback (Inverter C1) (Sequence _onHalted="n := 2" (A _onHalted="n := 1") B))',
     ("A_h", 0), ("C1_f", 2)),
    # Precondition: the if only while the child is not running
    ('(Precondition if="n == 0" else="FAILURE" (Sequence A (Script code="n := 1") B))',
     ("B_r", 1), ("idle", 1)),
]


@pytest.mark.parametrize("text, first, second", ATTRIBUTE_TREES)
def test_attributes_and_precondition_run_as_the_system(text, first, second):
    """The pre/post-condition attributes (an Attributes wrapper) and Precondition, on trees
    that reach each case: 15 seeded runs of 8 ticks, each with its values a run of the
    system, and the (event, n) pairs that show the case happened."""
    system = compile_system(COUNTER, parse_tree(text))
    module = load(ex.to_module(system))
    seen = set()
    for seed in range(15):
        env = module.Environment(rng=random.Random(seed))
        _board_run(module, env, 8)
        assert valued_mismatch(system, module, env) is None, (seed, env.events)
        seen |= {(e, v["n"]) for e, v in zip(env.events, env.values)}
    assert first in seen and second in seen, sorted(seen)


@pytest.mark.parametrize("tree, words", [
    ('(Sequence (Script code="n := 1" _skipIf="n == 2") A)', "--bt:1:11: the py_trees export "
     "does not write the attribute _skipIf"),
    ('(Sequence A (Precondition if="n == 1" else="SKIPPED" B))', "--bt:1:13: the py_trees "
     "export does not write Precondition else=\"SKIPPED\""),
    ('(Sequence A (B _while="n == 1"))', "--bt:1:13: the py_trees export does not write the "
     "attribute _while"),
    ('(Sequence A (LoopInt queue="1;2" value="{n}" if_empty="SKIPPED" B))', "--bt:1:13: the "
     "py_trees export does not write LoopInt if_empty=\"SKIPPED\""),
    ('(Sequence A (WasEntryUpdated entry="n"))', "--bt:1:13: "),
])
def test_blackboard_refusals(tree, words, tmp_path, capsys):
    """What the export does not write is one line at the node, exit 2."""
    from smtbt.cli import main
    mission = tmp_path / "counter.toml"
    mission.write_text(MISSION_TEXT.replace('name = "lockstep"', 'name = "counter"')
                       + '[blackboard]\nn = { type = "int", min = 0, max = 2, init = 0 }\n')
    assert main(["export", str(mission), "--bt", tree, "--format", "pytrees"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and words in err, err


def test_root_events_and_stop_on_completion():
    """root_events: root_s / root_f when the root completes (no idle then); with
    stop_on_completion the run stops at the first completion, as the system's does (the
    event repeats, no tick ends)."""
    text = MISSION_TEXT.replace('name = "lockstep"', 'name = "rooted"').replace(
        'semantics = "btcpp"', 'semantics = "btcpp"\nroot_events = true')
    for stop in (False, True):
        m = parse_mission(text.replace("root_events = true", "root_events = true\n"
                                       "stop_on_completion = true") if stop else text, "r.toml")
        system = compile_system(m, parse_tree("(Sequence C1 A)"))
        module = load(ex.to_module(system))
        for seed in range(10):
            env = module.Environment(rng=random.Random(seed))
            stopped = _board_run(module, env, 6)
            assert first_mismatch(system, env.events, env.ends) is None, env.events
            assert stopped == stop and ("root_s" in env.events or "root_f" in env.events)
            if stop:
                assert env.events[-1] in ("root_s", "root_f") and not env.ends[-1]


def test_action_outputs_run_as_the_system():
    """An action's output ports (the mission's outputs): a free one (``"*"``, the
    Environment's choose_output) and an expression, after its SUCCESS and before its
    _onSuccess; every run, values included, is a run of the system, and both writes show."""
    text = MISSION_TEXT.replace('name = "lockstep"', 'name = "outputs"') + (
        '[actions.Put]\nrunning_bound = 1\noutputs = { o = "*" }\n'
        '[actions.Inc]\nrunning_bound = 0\noutputs = { o = "n < 2 ? n + 1 : 0" }\n'
        '[blackboard]\nn = { type = "int", min = 0, max = 2, init = 0 }\n'
        'm = { type = "int", min = 0, max = 2, init = 0 }\n')
    mission = parse_mission(text, "outputs.toml")
    system = compile_system(mission, parse_tree(
        '(Sequence (Put o="{n}") (Inc o="{m}" _onSuccess="m := m") '
        '(ScriptCondition code="n == 2") A)'))
    module = load(ex.to_module(system))
    seen = set()
    for seed in range(15):
        env = module.Environment(rng=random.Random(seed))
        _board_run(module, env, 8)
        assert valued_mismatch(system, module, env) is None, (seed, env.events, env.values)
        seen |= {(e, v["n"], v["m"]) for e, v in zip(env.events, env.values)}
    assert {n for e, n, _ in seen if e == "Inc_s"} == {0, 1, 2}       # Put's free choice
    # Inc's expression: m := 2 after n = 1 (seen at the next event), m := 0 when n = 2 (at A)
    assert 2 in {m for _, _, m in seen} and {m for e, _, m in seen if e.startswith("A_")} == {0}


SUBTREE_SEEDS = 40


def test_lockstep_subtree_blackboards_and_outputs():
    """``<SubTree>`` blackboards (remapping, ``_autoremap``, literals, the subtree's own
    entries: blackboard_gen.random_subtree_case) and actions writing output ports (some inside
    a SubTree that remaps them: random_output_case): the scripts name the variables the
    compiler resolved them to (its scopes), and every py_trees run, values included, is a run
    of the system."""
    from blackboard_gen import _size, random_output_case, random_subtree_case
    checked = subtrees = outputs = 0
    cases = [random_subtree_case(seed)[:3] for seed in range(SUBTREE_SEEDS)]
    cases += [random_output_case(seed)[:3] for seed in range(SUBTREE_SEEDS)]
    for n, (_, mission, tree) in enumerate(cases):
        if _size(tree) > 9:       # (at 11 to 13 nodes: up to 6 000 transitions, 2 s each)
            continue
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if len(system.transitions) > 2000:
            continue
        try:
            source = ex.to_module(system)
        except SmtbtError as e:    # _skipIf, _while, SKIPPED; RunOnce's SKIPPED
            assert "SKIPPED" in str(e), e
            continue
        module = load(source)
        for r in range(2):
            env = module.Environment(rng=random.Random(n * 100 + r))
            _board_run(module, env)
            bad = valued_mismatch(system, module, env)
            assert bad is None, (n, r, to_text(tree), list(zip(env.events, env.values))[:bad + 1])
        checked += 1
        subtrees += "SubTree" in to_text(tree)
        outputs += n >= SUBTREE_SEEDS and "Attributes(" in source.split("def create_root")[-1]
    print(f"pytrees subtrees and outputs: {checked} trees, {subtrees} with a SubTree, "
          f"{outputs} with outputs")
    assert checked >= 25 and subtrees >= 10 and outputs >= 10, (checked, subtrees, outputs)
