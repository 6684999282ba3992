"""Every phase under the limits (issue 21, item 3): ``--time-limit`` counts from the command's
start and stops parsing, compiling, the automaton, lint's exploration, a synthesis or a repair
as well as the engines; ``--max-memory`` stops a blow-up; either way exit status 4 and one
line naming the phase and how far it got. Ctrl-C says the same.

The slow inputs: nested ``ParallelAll`` nodes (8 x 4 of them, 32 leaves: the next event after
a leaf may be at any leaf whose branch is not done, so the transitions grow with the square of
the leaves, 10 s to compile here; 3 x 3 took a minute until the compiler dropped the paths no
run reaches, and a ``RecoveryNode`` with a large ``number_of_retries`` was the slow one until
counts became interval sets), a spec whose automaton is exponential (GPVW on the negation of
eight disjuncts), many volatile conditions (lint's walk), a large objects
mission (the search's cover rule), nav2's shipped trees (the slowest of the corpus to compile).
"""

from __future__ import annotations

import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import bench_scripts
from smtbt.commands.inputs import load_tree
from smtbt.compiler import compile_system
from smtbt.limits import GRACE, HARD_GRACE, Budget, LimitReached, bytes_text
from smtbt.lint import lint
from smtbt.mission_loader import load_mission, parse_mission

ROOT = Path(__file__).resolve().parents[2]
PARALLEL = bench_scripts.load("bench_parallel_nodes")     # the nested Parallel family
CORPUS = ROOT / "tests" / "corpus"
LIMIT = 1.0
WALL = LIMIT + 1.0          # "ends within limit + 1 s wall", interpreter start included

RETRIES = """semantics = "btcpp"
name = "retries"
conditions = ["Done"]
spec = "G F A_s"
[actions.A]
may_fail = true
results = ["Done"]
[actions.B]
may_fail = true
"""


def recovery_xml(retries: int) -> str:
    return f"""<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RecoveryNode number_of_retries="{retries}" name="Recovery">
      <Action ID="A"/>
      <Action ID="B"/>
    </RecoveryNode>
  </BehaviorTree>
</root>
"""


def wide(n: int) -> str:
    """n volatile conditions: every tick may set each either way (2^n successors a state)."""
    conds = ", ".join(f'"C{i}"' for i in range(n))
    lines = ['semantics = "btcpp"', f'name = "wide{n}"', f"conditions = [{conds}]",
             f"volatile = [{conds}]", 'spec = "G F A0_s"']
    for i in range(n):
        lines += [f"[actions.A{i}]", f'on_running = ["!C{(i + 1) % n}"]']
    return "\n".join(lines) + "\n"


def exponential_spec() -> str:
    """A mission whose spec's negation is a conjunction of eight (F a | G b): GPVW's tableau
    of it has thousands of states (16 s here)."""
    conds = [f"p{i}" for i in range(8)] + [f"q{i}" for i in range(8)]
    spec = " | ".join(f"(G !p{i} & F !q{i})" for i in range(8))
    return "\n".join(['semantics = "btcpp"', 'name = "gpvw"',
                      "conditions = [" + ", ".join(f'"{c}"' for c in conds) + "]",
                      f'spec = "{spec}"', "[init]", *(f"{c} = false" for c in conds),
                      "[actions.A]", "may_fail = true"]) + "\n"


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("limits")
    files = {"retries.toml": RETRIES, "r1e3.xml": recovery_xml(1000),
             "r1e6.xml": recovery_xml(1_000_000),
             "wide16.toml": wide(16),
             "par32.toml": PARALLEL.mission(32), "par84.xml": PARALLEL.xml("ParallelAll", 8, 4),
             "gpvw.toml": exponential_spec(),
             "objects8.toml": bench_scripts.load("bench_scale").objects(8),
             "big.bt": "(-> " + " ".join("(? Done A)" for _ in range(60_000)) + ")"}
    for name, text in files.items():
        (d / name).write_text(text)
    return {name.split(".")[0]: d / name for name in files}


def smtbt(*args: str, timeout: float = 60) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-m", "smtbt.cli", *map(str, args)],
                       capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    return p, time.monotonic() - t0


class Clock:
    """A clock that moves ``step`` seconds each time it is read."""

    def __init__(self, step: float = 1.0) -> None:
        self.now, self.step, self.reads = 0.0, step, 0

    def __call__(self) -> float:
        self.reads += 1
        self.now += self.step
        return self.now


# -- the budget itself -------------------------------------------------------------------------
def test_check_raises_at_the_deadline_naming_the_phase_and_how_far() -> None:
    now = [0.0]
    b = Budget(2, None, start=0.0, clock=lambda: now[0])
    done = [0]
    with pytest.raises(LimitReached) as e:
        with b.phase("compiling the tree", lambda: f"{done[0]} control paths"):
            for k in range(10):
                now[0] = k * 0.5
                done[0] = k
                b.check()
    assert e.value.kind == "time" and e.value.phase == "compiling the tree"
    assert str(e.value) == "time limit (2 s) reached while compiling the tree: 4 control paths"
    assert b.remaining() == 0.0 and b.where_stopped.startswith("compiling the tree")


def test_memory_is_read_at_most_every_tenth_of_a_second(monkeypatch) -> None:
    import smtbt.limits as limits
    reads = []
    monkeypatch.setattr(limits, "resident_memory", lambda: reads.append(1) or 1 << 20)
    now = [0.0]
    b = Budget(None, 2 << 20, start=0.0, clock=lambda: now[0])
    for k in range(1000):           # 1000 checks in 0.5 s: five reads, not a thousand
        now[0] = k * 0.0005
        b.check()
    assert 4 <= len(reads) <= 6
    monkeypatch.setattr(limits, "resident_memory", lambda: 3 << 20)
    now[0] = 1.0
    with pytest.raises(LimitReached, match=r"^memory limit \(2 MiB\) reached while lint"):
        with b.phase("lint"):
            b.check()
    assert bytes_text(1536 << 20) == "1.5 GiB"


def test_the_backstop_stops_a_step_that_never_checks() -> None:
    """A loop that never calls check() (one control path over a huge range, a tableau) is
    interrupted GRACE seconds past the deadline, in the phase it was in."""
    b = Budget(0.3, None)
    t0 = time.monotonic()
    with pytest.raises(LimitReached, match="while spinning: turn"):
        with b.watch(hard_exit=False), b.phase("spinning", lambda: "turn"):
            x = 0
            while True:
                x += 1
    assert time.monotonic() - t0 < 0.3 + GRACE + 0.5


def test_the_backstop_waits_out_a_garbage_collector_callback() -> None:
    """Python drops an exception raised in a ``gc.callbacks`` function (hypothesis times
    collections there) as "Exception ignored", which pytest reports as a failure (CI found
    it): the backstop does not raise there, and raises once the callback has returned."""
    import gc
    dropped: list[object] = []
    inside: list[bool] = []

    def slow_callback(phase: str, info: dict) -> None:
        inside.append(True)
        time.sleep(0.5)                      # the backstop fires while we are here

    b = Budget(0.1, None)
    old_hook = sys.unraisablehook
    sys.unraisablehook = dropped.append
    gc.callbacks.append(slow_callback)
    try:
        with pytest.raises(LimitReached, match="while collecting"):
            with b.watch(hard_exit=False), b.phase("collecting", None):
                gc.collect()
                gc.callbacks.remove(slow_callback)
                for _ in range(300):         # a dropped raise is not sent again: 3 s, fail
                    time.sleep(0.01)
    finally:
        if slow_callback in gc.callbacks:
            gc.callbacks.remove(slow_callback)
        sys.unraisablehook = old_hook
    assert inside and dropped == []


def test_a_phase_that_swallows_the_limit_is_ended_by_the_process_exit() -> None:
    """Stuck for good (the raise caught and ignored, as C code stuck in a call would be):
    HARD_GRACE seconds after the backstop fired, the line is printed and the process exits 4."""
    code = ("from smtbt.limits import Budget, LimitReached\n"
            "import time\n"
            "b = Budget(0.2, None)\n"
            "with b.watch(), b.phase('stuck', lambda: 'forever'):\n"
            "    while True:\n"
            "        try:\n"
            "            time.sleep(1)\n"
            "        except LimitReached:\n"
            "            pass\n")
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=30,
                       cwd=ROOT)
    assert p.returncode == 4, p.stderr
    assert p.stderr == "smtbt: time limit (0.2 s) reached while stuck: forever\n"
    assert time.monotonic() - t0 < 0.2 + GRACE + HARD_GRACE + 1.5


# -- each slow phase, in process, with a clock that moves a second a read -----------------------
def test_the_compiler_checks_before_each_control_path(inputs) -> None:
    m = load_mission(str(inputs["retries"]))
    tree, source = load_tree(f"@{inputs['r1e3']}", m)
    clock = Clock()
    with pytest.raises(LimitReached) as e:
        compile_system(m, tree, source, Budget(6, None, start=0.0, clock=clock))
    assert e.value.phase == "compiling the tree"
    assert re.match(r"\d+ control paths? run, \d+ locations and \d+ transitions so far; running "
                    r"node RecoveryNode 'Recovery' at .*r1e3\.xml:3:5$", e.value.how_far), \
        e.value.how_far
    assert clock.reads == 6         # entering the phase, then one read per control path
    compile_system(m, tree, source, Budget(60, None))     # in time: the same system compiles


def test_lint_stops_its_walk_at_the_limit_and_keeps_what_it_saw(inputs) -> None:
    m = parse_mission(inputs["wide16"].read_text(), str(inputs["wide16"]))
    from smtbt.syntax.bt import parse_tree
    system = compile_system(m, parse_tree("(-> " + " ".join(f"A{i}" for i in range(16)) + ")"))
    report = lint(system, None, budget=Budget(50, None, start=0.0, clock=Clock()))
    assert report.limit is not None and not report.complete
    assert report.limit.phase == "exploring the reachable states"
    assert report.states == 49 and "time limit (50 s)" in " ".join(report.notes)
    assert report.to_json()["limit"].startswith("time limit (50 s) reached while exploring")


# -- each slow phase from the CLI: exit status 4, the phase named, within the limit + 1 s ------
SLOW_PHASES = {
    "parse": (("check", "retries", "@big"), "reading the tree: ", "big.bt (660004 bytes)"),
    "compile": (("check", "par32", "@par84", "--engine", "explicit"), "compiling the tree: ",
                "par84.xml:"),
    "lint": (("lint", "wide16", "(Sequence " + " ".join(f"(Fallback C{i} A{i})" for i in range(16))
              + ")"), "exploring the reachable states: ", "states explored"),
    "repair": (("repair", "par32", "@par84"), "compiling the tree: ",
               "par84.xml:"),
}


@pytest.mark.parametrize("phase", SLOW_PHASES)
def test_a_slow_phase_stops_at_the_time_limit(inputs, phase: str) -> None:
    (command, mission, tree, *rest), where, how_far = SLOW_PHASES[phase]
    tree = f"@{inputs[tree[1:]]}" if tree.startswith("@") else tree
    p, wall = smtbt(command, inputs[mission], "--bt", tree, *rest, "--time-limit", LIMIT)
    assert p.returncode == 4, (p.returncode, p.stderr)
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith(f"smtbt: time limit (1 s) reached while {where}") and how_far in line, \
        line
    assert "Traceback" not in p.stderr
    assert wall < WALL, wall


def test_the_automaton_stops_at_the_time_limit(inputs) -> None:
    """GPVW's tableau checks the engine's deadline as it grows (the explicit engine: verdict
    unknown, saying so); before, only the backstop stopped it, GRACE seconds late."""
    p, wall = smtbt("check", inputs["gpvw"], "--bt", "(-> A)", "--engine", "explicit",
                    "--time-limit", LIMIT)
    assert p.returncode == 4, (p.returncode, p.stderr)
    assert "reason: time limit reached while translating the spec into an automaton" in \
        p.stdout, p.stdout
    assert "Traceback" not in p.stderr and wall < WALL, wall


def test_the_tableau_calls_check_and_caches_only_what_it_finished() -> None:
    from smtbt import logic as L
    from smtbt.ltl import buchi, tgba
    from smtbt.syntax.ltl import parse_formula as parse_ltl
    f = L.Not(parse_ltl(" | ".join(f"(G !p{i} & F !q{i})" for i in range(8))))
    calls = []

    def check() -> None:
        calls.append(1)
        if len(calls) == 3:
            raise LimitReached("time", "1 s", "translating")
    for build in (buchi.translate, tgba.state_automaton, tgba.automaton):
        calls.clear()
        with pytest.raises(LimitReached):
            build(f, frozenset(), check)
        assert len(calls) == 3
    assert (f, frozenset()) not in buchi._TRANSLATED      # nothing half-built is cached
    small = parse_ltl("G F a")
    assert tgba.automaton(small, frozenset(), check) is tgba.automaton(small)


def test_check_json_says_unknown_and_where(inputs) -> None:
    import json
    p, wall = smtbt("check", inputs["par32"], "--bt", f"@{inputs['par84']}", "--json",
                    "--time-limit", LIMIT)
    assert p.returncode == 4, p.stderr
    out = json.loads(p.stdout)
    assert out["verdict"] == "unknown" and out["limit"]["phase"] == "compiling the tree"
    assert out["limit"]["kind"] == "time" and out["reason"] == p.stderr.strip()[len("smtbt: "):]
    assert wall < WALL


def test_a_memory_blow_up_stops_with_the_phase_named(inputs) -> None:
    """The nested parallel nodes' control paths fill memory while compiling: the budget
    stops them, and the line names the phase."""
    p, wall = smtbt("check", inputs["par32"], "--bt", f"@{inputs['par84']}",
                    "--max-memory", "50M")
    assert p.returncode == 4, p.stderr
    assert p.stderr.startswith("smtbt: memory limit (50 MiB) reached while compiling the "
                               "tree: "), p.stderr
    assert p.stderr.count("\n") == 1 and wall < 10


def test_ctrl_c_while_compiling_says_where(inputs) -> None:
    p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "check", str(inputs["par32"]),
                          "--bt", f"@{inputs['par84']}"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, cwd=ROOT,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(1.5)                 # past the imports: compiling
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130, err
    assert re.fullmatch(r"smtbt: interrupted after [\d.]+ s while compiling the tree: \d+ "
                        r"control paths? run, .*running node .*par84\.xml:\d+:\d+\n", err), err


# -- every command on the slowest inputs found: within the limit + 1 s ---------------------------
NAV2 = CORPUS / "nav2"
SLOWEST = [   # measured with --time-limit 1 over tests/corpus (real, nav2, lint) and the families
    ("check", "missions/nav2.toml", f"@{NAV2}/odometry_calibration.xml"),
    ("check", "missions/nav2.toml",
     f"@{NAV2}/navigate_to_pose_w_replanning_goal_patience_and_recovery.xml"),
    ("lint", "missions/nav2.toml",
     f"@{NAV2}/nav_to_pose_with_consistent_replanning_and_if_path_becomes_invalid.xml"),
    ("lint", "missions/nav2.toml", f"@{NAV2}/navigate_on_route_graph_w_recovery.xml"),
    ("repair", "missions/nav2.toml", f"@{NAV2}/navigate_on_route_graph_w_recovery.xml"),
    ("repair", "missions/nav2.toml",
     f"@{NAV2}/nav_to_pose_with_consistent_replanning_and_if_path_becomes_invalid.xml"),
    ("check", "retries", "@r1e6", "--engine", "symbolic"),
    ("synth", "objects8"),
    ("synth", "objects8", "--grammar", "grammars/btcpp.grammar", "--semantics", "btcpp"),
    ("synth", "alarm", "--grammar", "grammars/btcpp.grammar", "--semantics", "btcpp"),
]


@pytest.mark.parametrize("run", SLOWEST, ids=lambda r: "-".join(Path(x).stem for x in r[:3]))
def test_every_command_ends_within_the_limit(inputs, run: tuple[str, ...]) -> None:
    command, mission, *rest = run
    mission = inputs.get(mission, mission)
    if rest and rest[0].startswith("@") and rest[0][1:] in inputs:
        rest[0] = f"@{inputs[rest[0][1:]]}"
    args = [command, mission, *(["--bt", rest[0]] if rest and rest[0].startswith("@") else []),
            *(rest[1:] if rest and rest[0].startswith("@") else rest)]
    p, wall = smtbt(*args, "--time-limit", LIMIT)
    assert p.returncode in (0, 1, 4), p.stderr
    assert "Traceback" not in p.stderr and "internal error" not in p.stderr
    if p.returncode == 4 and command in ("synth", "repair"):     # a phase stopped: one line
        assert re.search(r"smtbt: time limit \(1 s\) reached while \w", p.stderr), p.stderr
    assert wall < WALL, (wall, p.stderr[-300:])


def test_init_stops_its_trial_compilation_at_the_limit(tmp_path) -> None:
    """init compiles the tree under its skeleton to say whether check will refuse it; a tree
    of opaque custom nodes (aerostack2's takeoff.xml: WaitForEvent over a SequenceStar) ran
    7 s to the compiler's path bound. Past --time-limit (default 5 s) init writes the mission
    all the same and says that it could not tell, and how far the compiler got."""
    # (its <SubTree __shared_blackboard="true">, 3.8's attribute, is refused under 4.x since
    # the 3.8 reader: the copy drops it, so that the compilation is what runs into the limit)
    original = CORPUS / "public/aerostack2__aerostack2/as2_behavior_tree/resource/takeoff.xml"
    xml = tmp_path / "takeoff.xml"
    xml.write_text(original.read_text().replace(' __shared_blackboard="true"', ""))
    out = tmp_path / "takeoff.toml"
    p, wall = smtbt("init", xml, "-o", out, "--time-limit", LIMIT)
    assert p.returncode == 0, p.stderr
    assert re.match(r"smtbt: note: the mission is written; whether smtbt check accepts the tree "
                    r"is not known: compiling the tree took more than 1 s \(\d+ control paths",
                    p.stderr), p.stderr
    assert out.read_text().startswith("# Mission skeleton") and wall < WALL, wall


def test_the_symbolic_engine_stops_while_encoding_the_step() -> None:
    """Building the step's Z3 terms is Python work that no solver interrupt reaches: a random
    blackboard tree with 549 script transitions (tests/reference/test_data_specs_btcpp.py,
    seed 37) took 17 s wall (6.5 s CPU) over a 5 s limit before the encoding checked it."""
    from blackboard_gen import random_case
    from smtbt import logic as L
    from smtbt.verify import Verdict, check
    from smtbt.verify.result import Options
    _, mission, tree = random_case(37)
    system = compile_system(mission, tree)
    assert len(system.transitions) > 500
    t0 = time.perf_counter()
    r = check(system, L.Globally(L.Finally(L.Atom("A_s"))), "symbolic", Options(time_limit=0.2))
    assert r.verdict is Verdict.UNKNOWN and r.reason.startswith("time limit reached"), r.reason
    assert time.perf_counter() - t0 < 0.2 + 0.5


def test_the_too_large_refusal_names_what_multiplies_the_transitions(monkeypatch) -> None:
    """roscon24's problem4.xml (18 RetryUntilSuccessful, no Parallel node) passes the
    transition bound: the refusal blamed "nested Parallel nodes"."""
    import smtbt.compiler.library as library
    from smtbt.errors import CompileError
    from smtbt.syntax.bt import parse_tree
    m = parse_mission(RETRIES, "retries.toml")
    monkeypatch.setattr(library, "MAX_TRANSITIONS", 3)
    for text, why in (("(Sequence (RetryUntilSuccessful num_attempts=3 A) B)",
                       "the counts and child indices of its nodes multiply them"),
                      ("(ParallelAll (Sequence A B) (Sequence B A))",
                       "nested Parallel nodes multiply them")):
        with pytest.raises(CompileError, match=re.escape(why)):
            compile_system(m, parse_tree(text))
