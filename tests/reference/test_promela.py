"""The Promela exporter: the catalog through Spin, the claim translation T, the CLI, and the
structure of the model (deterministic, X refused, names that clash with Promela renamed)."""

from __future__ import annotations

import random
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest

from catalog import cases, compiled
from randgen import random_spec, random_tree
from spin_oracle import compile_model, require_spin, run_claim, run_pan, spin_verdicts
from spot_oracle import spot_holds
from smtbt import logic as L
from smtbt.cli import main
from smtbt.errors import SmtbtError
from smtbt.export import export
from smtbt.export.promela import NONE_ATOM, shift, to_promela
from smtbt.mission_loader import load_mission, parse_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.lasso import evaluate
from smtbt.verify.result import Lasso, Step

MISSIONS = ("charge", "patrol1", "patrol2", "pickup", "alarm")


def _groups():
    """Catalog cases grouped by (mission, tree): one Spin model each."""
    out = defaultdict(list)
    for c in cases():
        out[(c.mission, c.tree)].append(c)
    return sorted(out.items())


GROUPS = _groups()


@pytest.mark.spin
@pytest.mark.slow
@pytest.mark.parametrize("key,group", GROUPS, ids=[f"{k[0]}:{k[1]}" for k, _ in GROUPS])
def test_catalog_through_spin(key, group):
    """Every X-free catalog case gets its expected verdict from pan on the exported model.

    Spin's own LTL translation is exponential on the negated mission specs (the automaton of
    the spec itself: ``G F a & G F b & G F c`` with nested untils takes Spin minutes and
    gigabytes), so those claims are translated by Spot into a never claim; the model and
    pan's search are the same. Every other claim goes through Spin's ``ltl`` translation.
    """
    require_spin()
    m, system = compiled(*key)
    negated = "!(" + m.spec_text + ")"
    claims = {"spin": {}, "spot": {}}
    expected = {}
    for i, c in enumerate(group):
        if c.spec is not None and "X" in c.spec.split():
            continue
        f = parse_spec(c.spec, m) if c.spec else m.spec
        claims["spot" if c.spec == negated else "spin"][f"c{i}"] = f
        expected[f"c{i}"] = c.holds
    got = {}
    for translator, cl in claims.items():
        if cl:
            got.update(spin_verdicts(system, cl, translator=translator))
    assert got == expected


@pytest.mark.spin
@pytest.mark.slow
def test_spin_translates_the_negated_charge_spec():
    """Where Spin's own translation of a negated spec finishes (charge: a few seconds), it gives
    the same verdict as the Spot-made never claim: that path hides nothing."""
    require_spin()
    negations = [c for c in cases() if c.mission == "charge" and c.spec
                 and c.spec.startswith("!(")]
    assert len(negations) == 2
    for c in negations:
        m, system = compiled("charge", c.tree)
        f = parse_spec(c.spec, m)
        assert spin_verdicts(system, {"n": f}) == {"n": False}
        assert spin_verdicts(system, {"n": f}, translator="spot") == {"n": False}


def test_every_catalog_case_is_checked_somewhere():
    """The X cases the Spin test skips are few, and the grouping loses no case."""
    n = sum(len(g) for _, g in GROUPS)
    assert n == len(cases())
    with_x = [c for c in cases() if c.spec and "X" in c.spec.split()]
    assert 0 < len(with_x) <= 3


# --- T, judged on words by the independent lasso evaluator ---------------------------------

def _random_word(rng: random.Random, atoms: list[str], conds: list[str]) -> Lasso:
    def step() -> Step:
        return Step(rng.choice(atoms), frozenset(c for c in conds if rng.random() < 0.5),
                    (), 0, False)
    prefix = tuple(step() for _ in range(rng.randint(1, 4)))
    loop = tuple(step() for _ in range(rng.randint(1, 4)))
    return Lasso(prefix, loop)


def test_shift_is_exact_on_random_words():
    """w, 0 |= f  iff  (none . w), 0 |= T(f), for random X-free specs and words, where the
    position of ``none`` has arbitrary condition values (Spin's initial state)."""
    rng = random.Random(7)
    checked = 0
    for mission in MISSIONS:
        m = load_mission(mission)
        for _ in range(80):
            tree = random_tree(rng, m)
            f = random_spec(rng, m, tree)
            events = sorted({a.name for a in L.atoms(f)} - set(m.conditions)) or ["unknown"]
            events.append("other_event")
            for _ in range(6):
                w = _random_word(rng, events, list(m.conditions))
                s0 = Step(NONE_ATOM.name, frozenset(c for c in m.conditions
                                                    if rng.random() < 0.5), (), 0, False)
                shifted = Lasso((s0,) + w.prefix, w.loop)
                assert evaluate(shift(f), shifted) == evaluate(f, w), L.to_text(f)
                checked += 1
    assert checked == 5 * 80 * 6


def test_shift_of_the_basic_operators():
    none, live = NONE_ATOM, L.Not(NONE_ATOM)
    p, q = L.Atom("p"), L.Atom("q")
    assert shift(L.Globally(p)) == L.Release(L.FALSE, L.Or(none, p))
    assert shift(L.Finally(p)) == L.Until(L.TRUE, L.And(live, p))
    assert shift(L.Until(p, q)) == L.Until(L.Or(none, p), L.And(live, q))
    assert shift(L.Release(p, q)) == L.Release(L.And(live, p), L.Or(none, q))
    assert shift(p) == L.Until(none, L.And(live, p))
    # inner formulas are unchanged, and & distributes
    assert shift(L.And(p, L.Globally(L.Finally(q)))) == L.And(
        L.Until(none, L.And(live, p)), L.Release(L.FALSE, L.Or(none, L.Until(L.TRUE, q))))


# --- structure of the model ------------------------------------------------------------------

def test_output_is_deterministic_and_has_one_claim_per_name():
    m = load_mission("alarm")
    tree = "(? (-> Alarm (? TaskFinishedA (-> (? AtA GotoA) DoTaskA))) DoTaskB)"
    a = to_promela(compile_system(m, parse_tree(tree)), {"spec": m.spec, "g": L.TRUE})
    b = to_promela(compile_system(load_mission("alarm"), parse_tree(tree)),
                   {"spec": m.spec, "g": L.TRUE})
    assert a == b
    lines = a.splitlines()
    assert [ln.split()[1] for ln in lines if ln.startswith("ltl ")] == ["spec", "g"]
    assert "mtype ev = none;" in lines
    assert a.count("atomic {") == 1
    # Alarm starts with either value: chosen inside the step, only before the first event
    assert "if :: ev == none ->" in a and "Alarm = true :: Alarm = false" in a


def test_model_reads_every_transition_of_thecompiled():
    m, system = compiled("pickup", "(-> (? Picked (-> GotoA Pickup)) Place)")
    text = to_promela(system, {})
    body = [ln.strip() for ln in text.splitlines()]
    guards = [ln for ln in body if ln.startswith(":: (pc == ")]
    assert len(guards) == len(system.transitions)
    for t in system.transitions:
        assert any(ln.startswith(f"ev = {t.event};") and ln.split("pc = ")[-1].split()[0]
                   == str(t.target) for ln in body), t


def test_x_is_refused():
    m, system = compiled("pickup", "GotoA")
    with pytest.raises(SmtbtError, match="Spin cannot check X"):
        to_promela(system, {"spec": parse_spec("G (GotoA_r -> X GotoA_s)", m)})
    with pytest.raises(SmtbtError, match="not a usable Promela identifier"):
        to_promela(system, {"do": L.TRUE})
    with pytest.raises(SmtbtError, match="valid: .*promela"):
        export("nope", system, L.TRUE)


CLASH = """
semantics = "paper"
name = "clash"
conditions = ["do", "none", "pc", "n_run", "for", "_pid", "AtA"]
volatile = ["pc"]
spec = "F run_s & G (run_s -> do)"
[init]
do = false
none = false
[actions.run]
requires = ["none"]
results = ["do"]
[actions.skip]
results = ["none", "!do"]
"""


@pytest.mark.spin
def test_names_that_clash_with_promela_are_renamed():
    """Conditions named like Promela keywords or our own variables still give a model Spin
    accepts, with Spot's verdicts."""
    require_spin()
    m = parse_mission(CLASH, "clash.toml")
    system = compile_system(m, parse_tree("(? (-> pc run) skip)"))
    claims = {"c0": m.spec, "c1": parse_spec("G F skip_s | G F run_s", m),
              "c2": parse_spec("F G none", m), "c3": parse_spec("G (none -> F do)", m),
              "c4": parse_spec("G F (for | _pid) -> G (AtA | pc)", m)}
    text = to_promela(system, claims)
    assert "bool do_ = false;" in text and "bool none_ = false;" in text
    assert "bool for_ " in text and "bool u_pid " in text and "bool AtA " in text
    got = spin_verdicts(system, claims)
    assert got == {k: spot_holds(system, f) for k, f in claims.items()}
    assert set(got.values()) == {True, False}


# --- the CLI ---------------------------------------------------------------------------------

@pytest.mark.spin
def test_cli_export_then_spin(tmp_path: Path, capsys):
    """``smtbt export`` (in-process and as a subprocess) writes a model that pan checks with
    the expected verdict."""
    require_spin()
    tree = "(-> (? Picked (-> (? AtA GotoA) Pickup)) (? Placed (-> (? AtB GotoB) Place)))"
    out = tmp_path / "holds.pml"
    assert main(["export", "pickup", "--bt", tree, "--format", "promela", "-o", str(out)]) == 0
    assert capsys.readouterr().out == ""
    assert main(["export", "pickup", "--bt", tree, "--format", "promela"]) == 0
    assert capsys.readouterr().out == out.read_text()
    work = tmp_path / "holds"
    work.mkdir()
    compile_model(out.read_text(), work)
    assert run_claim(work, "spec") is True

    p = subprocess.run([sys.executable, "-m", "smtbt.cli", "export", "pickup", "--bt", tree,
                        "--format", "promela", "--spec", "G !Place_s"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    work = tmp_path / "violated"
    work.mkdir()
    compile_model(p.stdout, work)
    assert run_claim(work, "spec") is False


def test_cli_export_errors(capsys):
    assert main(["export", "pickup", "--bt", "GotoA", "--format", "promela",
                 "--spec", "X GotoA_s"]) == 2
    assert "Spin cannot check X" in capsys.readouterr().err
    assert main(["export", "pickup", "--bt", "GotoA", "--format", "promela", "-o",
                 "/nonexistent-dir/x.pml"]) == 2
    assert "cannot write" in capsys.readouterr().err


@pytest.mark.spin
def test_an_unfinished_search_is_an_error_not_holds(tmp_path: Path, monkeypatch):
    """A claim that holds, searched with a depth limit too small: the oracle must raise."""
    require_spin()
    import spin_oracle

    m, system = compiled("patrol1", "(-> (? AtA GotoA) (? AtB GotoB) (? AtC GotoC))")
    compile_model(to_promela(system, {"spec": m.spec}), tmp_path)
    assert run_claim(tmp_path, "spec") is True
    monkeypatch.setattr(spin_oracle, "DEPTH", 5)
    with pytest.raises(spin_oracle.SpinFailed, match="did not finish"):
        run_claim(tmp_path, "spec")


@pytest.mark.spin
def test_constants_and_propositional_claims_through_spin():
    """Top-level constants and state formulas (judged at the first event only) via Spin."""
    require_spin()
    m, system = compiled("charge", "(? LowBattery GotoDestination)")
    claims = {"t": L.TRUE, "f": L.FALSE, "p": parse_spec("LowBattery_s", m),
              "q": parse_spec("LowBattery_s | LowBattery_f", m),
              "r": parse_spec("!AtDestinationPos & (LowBattery_f | LowBattery)", m),
              "w": parse_spec("LowBattery_f W AtDestinationPos", m)}
    got = spin_verdicts(system, claims)
    assert got == {k: spot_holds(system, f) for k, f in claims.items()}
    assert got["t"] and not got["f"] and not got["p"] and got["q"] and got["r"]


@pytest.mark.spin
def test_pan_compiled_by_tcc_searches_as_pan_compiled_by_gcc(tmp_path: Path):
    """The oracle compiles pan.c with tcc where it is installed (40 times faster than gcc -O0
    on a large model): pan built by either compiler finds the same verdict and stores the
    same number of states, on random BT.CPP trees and specs (btcpp_gen's)."""
    import re
    import shutil

    import btcpp_gen
    from smtbt.errors import CompileError
    require_spin()
    if not (shutil.which("tcc") and shutil.which("gcc")):
        pytest.skip("needs both tcc and gcc")
    stored = re.compile(r"(\d+) states, stored")
    made = 0
    for seed in range(40):
        if made == 4:
            break
        rng = random.Random(f"tcc:{seed}")
        tree = btcpp_gen.random_tree(rng, rng.randint(2, 4))
        try:
            system = compile_system(btcpp_gen.MISSION, tree)
        except CompileError:
            continue
        made += 1
        claims = {f"p{i}": btcpp_gen.random_spec(rng, tree) for i in range(3)}
        model = to_promela(system, claims)
        runs = {}
        for cc in ("gcc", "tcc"):
            work = tmp_path / f"{seed}-{cc}"
            work.mkdir()
            compile_model(model, work, cc=cc)
            runs[cc] = {}
            for name in claims:
                runs[cc][name] = (run_claim(work, name),
                                  stored.findall(run_pan(work, name).stdout))
        assert runs["gcc"] == runs["tcc"], (seed, runs)
        assert all(found for _, found in runs["tcc"].values()), runs
    assert made == 4


def _small_systems(case, seeds: int):
    """(seed, board, mission, tree, system) of each seed's blackboard case (``case(seed)``:
    blackboard_gen's) that compiles, to at most 400 transitions (Spin's models stay small)."""
    from smtbt.errors import CompileError
    for seed in range(seeds):
        board, mission, tree = case(seed)
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if len(system.transitions) <= 400:
            yield seed, board, mission, tree, system


BLACKBOARD_SEEDS = 30


@pytest.mark.spin
def test_spin_agrees_on_trees_with_script_nodes():
    """The Promela model of a tree with script nodes over the blackboard (each transition's
    steps as a table of values) gives Spin's verdicts the explicit engine gives, on random
    blackboard cases (blackboard_gen), three random specs each (events of the tree's leaves,
    and "no script node ever stops") and two random specs over data atoms (``_data_spec``;
    test_spin_agrees_on_specs_over_data has more), all claims of a case in one model."""
    from blackboard_gen import random_case
    from btcpp_gen import random_spec
    from smtbt.mission import ERROR_EVENTS
    compared = scripted = reached = data = data_violated = 0
    for seed, board, mission, tree, system in _small_systems(random_case, BLACKBOARD_SEEDS):
        rng = random.Random(seed)
        specs = [random_spec(rng, tree) for _ in range(2)]
        specs.append(L.Globally(L.Not(L.Atom(rng.choice(ERROR_EVENTS)))))
        # and which events are ever emitted: what the script steps write decides that
        specs += [L.Globally(L.Not(L.Atom(e))) for e in sorted(_emitted(system))]
        specs = [f for f in specs if not L.has_next(f)]
        over_data = [_data_spec(rng, mission, board, tree) for _ in range(2)]
        claims = {f"c{i}": f for i, f in enumerate(specs + over_data)}
        spin = spin_verdicts(system, claims)
        for name, f in claims.items():
            ours = check(system, f, "explicit").verdict
            assert spin[name] == (ours is Verdict.HOLDS), (seed, to_text(tree), L.to_text(f))
            compared += 1
            reached += ours is Verdict.VIOLATED
            if f in over_data:
                data += 1
                data_violated += ours is Verdict.VIOLATED
        scripted += any(t.script is not None for t in system.transitions)
    assert compared >= 100 and scripted >= 15 and reached >= 40, (compared, scripted, reached)
    print(data, data_violated)
    assert data >= 40 and 10 <= data_violated <= data - 10, (data, data_violated)

DOOR = """
name = "door"
semantics = "btcpp"
conditions = []
root_events = true
spec = "G !root_f"
[blackboard]
door_open = { type = "bool", init = false }
[actions.Act]
running_bound = 1
"""


@pytest.mark.spin
def test_spin_sees_what_a_script_wrote():
    """A variable written in one tick and read in the next: the Script opens the door after
    the action, and the tick after, the ScriptCondition succeeds, so the root succeeds at
    some tick (and the issue's false alarm, "the condition may fail at any tick", is gone);
    Spin says so too, and finds the run that never succeeds once the Script writes false."""
    m = parse_mission(DOOR, "door.toml")
    spec = parse_spec("F root_s", m)
    for value, holds in (("true", True), ("false", False)):
        tree = parse_tree(f'(Fallback (ScriptCondition code="door_open") (Sequence Act '
                          f'(Script code="door_open:={value}") AlwaysFailure))', m)
        system = compile_system(m, tree)
        assert spin_verdicts(system, {"spec": spec}) == {"spec": holds}
        assert (check(system, spec, "explicit").verdict is Verdict.HOLDS) == holds


def _emitted(system) -> set[str]:
    """The events some transition of ``system`` emits (reachable or not)."""
    return {t.event for t in system.transitions}


LEADING_SEEDS = 10


def _data_spec(rng: random.Random, mission, board, tree) -> L.Formula:
    """A random spec over two random data atoms of ``board`` (the ScriptCondition codes of
    blackboard_gen, checked against the mission as a parsed spec's are) and an event of the
    tree's leaves."""
    from blackboard_gen import random_condition
    from btcpp_gen import random_atom
    from smtbt.spec import check_atoms
    a, b = (L.Atom("{" + random_condition(rng, board) + "}") for _ in range(2))
    e = random_atom(rng, tree)
    f = rng.choice([L.Globally(a), L.Finally(a), L.Globally(L.Finally(a)),
                    L.Finally(L.Globally(a)), L.Globally(L.Implies(e, a)),
                    L.Globally(L.Implies(a, L.Finally(e))), L.Until(a, e), L.Until(e, a),
                    L.Globally(L.Or(a, b)), L.Release(a, b), L.Globally(L.Implies(a, b))])
    check_atoms(f, mission)
    return f


@pytest.mark.spin
def test_spin_agrees_on_specs_over_data():
    """Specs with data atoms ({battery} < 20), written into the model as one bool per atom
    that every event's atomic step assigns from the variables, on cases whose ticks start
    with scripts (blackboard_gen.random_leading_case), where an atom after a tick-ending
    event reads the values the tick ended with, not the next tick's (Effect.tick_end): Spin's
    verdict is the explicit engine's, four random specs over two random atoms each, all
    claims of a case in one model. (Reading the values after the event instead fails here.)"""
    from blackboard_gen import random_leading_case
    compared = violated = ended = 0
    for seed, board, mission, tree, system in _small_systems(random_leading_case,
                                                             LEADING_SEEDS):
        rng = random.Random(seed)
        claims = {f"c{i}": _data_spec(rng, mission, board, tree) for i in range(4)}
        spin = spin_verdicts(system, claims)
        for name, f in claims.items():
            ours = check(system, f, "explicit").verdict
            assert spin[name] == (ours is Verdict.HOLDS), (seed, to_text(tree), L.to_text(f))
            compared += 1
            violated += ours is Verdict.VIOLATED
        ended += any(t.script is not None and t.script.tick_end is not None
                     for t in system.transitions)
    print(compared, violated, ended)
    assert compared >= 30 and 8 <= violated <= compared - 8 and ended >= 6, (
        compared, violated, ended)


WIDE = """
name = "wide"
spec = "G !Act_f"
semantics = "btcpp"
conditions = []
[blackboard]
a = { type = "int", min = 0, max = 99, init = 0 }
b = { type = "int", min = 0, max = 99, init = 0 }
[actions.Act]
"""


def test_cli_exports_a_data_spec_and_refuses_a_wide_atom_at_its_column(tmp_path: Path,
                                                                        capsys):
    """``export --format promela`` writes a spec's data atom as a bool of the model that each
    event assigns (a range for a run of values), the claim reading the bool; an atom over
    more valuations than its table may have (100 x 100) is one located line, exit 2."""
    m = tmp_path / "wide.toml"
    m.write_text(WIDE)
    tree = '(Sequence (Script code="a += 1") Act)'
    assert main(["export", str(m), "--bt", tree, "--format", "promela", "--spec",
                 "G (Act_s -> {a} < 20)"]) == 0
    out = capsys.readouterr().out
    assert "bool data0 = false;" in out and "data0 = (a <= 19)" in out
    assert "ltl spec { ([] ((ev == none) || (!(ev == Act_s) || data0))) }" in out
    assert main(["export", str(m), "--bt", tree, "--format", "promela", "--spec",
                 "G (Act_s -> {a < b})"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("smtbt: error: --spec:1:13: the promela export writes the data "
                          "atom {a < b}")
    assert "10000 valuations" in err and len(err.splitlines()) == 1
