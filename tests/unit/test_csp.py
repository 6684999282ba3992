"""CSP# export (PAT, the paper's Fig. 4 style): the model read back by a small CSP# interpreter
written here has the same event traces as the compiled system (PAT itself is not installed),
under the paper semantics and under btcpp (seeded random BT.CPP trees, the paper's trees)."""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, replace

import pytest

from btcpp_gen import MISSION as BTCPP_MISSION
from btcpp_gen import random_spec as random_btcpp_spec
from btcpp_gen import random_tree as random_btcpp_tree
from catalog import PAPER_TREES
from randgen import random_tree
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.export import csp as ex
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.bt import parse_tree
from smtbt.compiler import compile_system

PAPER = [(m, t) for m, trees in PAPER_TREES.items() for t in trees]
DEPTH = 7

# --- a CSP# reader for the subset the exporter writes -------------------------------------

_TOKEN = re.compile(r"\s*(#define|#assert|\[\]|->|==|!=|<=|>=|&&|\|\||\|=|<>|[A-Za-z_]\w*|\d+"
                    r"|[()\[\]{};=<>!+])")


@dataclass(frozen=True)
class Alt:
    guard: str          # a Python expression
    event: str          # "tau" for internal events
    program: tuple[tuple[str, str], ...]
    target: object      # a process name (str) or a tuple of Alt


class Reader:
    def __init__(self, text: str) -> None:
        text = re.sub(r"//[^\n]*", "", text)
        self.tokens: list[str] = []
        pos = 0
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if not m:
                assert not text[pos:].strip(), f"cannot read {text[pos:pos + 30]!r}"
                break
            self.tokens.append(m.group(1))
            pos = m.end()
        self.i = 0
        self.vars: dict[str, int] = {}
        self.consts: dict[str, int] = {}
        self.procs: dict[str, tuple[Alt, ...] | str] = {}
        self.asserts: list[str] = []
        self.program()

    def peek(self, k: int = 0) -> str:
        return self.tokens[self.i + k]

    def take(self, want: str | None = None) -> str:
        tok = self.tokens[self.i]
        assert want is None or tok == want, (want, tok, self.tokens[self.i - 5:self.i + 5])
        self.i += 1
        return tok

    def program(self) -> None:
        while self.i < len(self.tokens):
            tok = self.peek()
            if tok == "var":
                self.take()
                name = self.take()
                self.take("=")
                self.vars[name] = int(self.take())
                self.take(";")
            elif tok == "#define":
                self.take()
                name = self.take()
                if self.peek() == "(":
                    while self.take() != ";":
                        pass
                else:
                    self.consts[name] = int(self.take())
                    self.take(";")
            elif tok == "#assert":
                start = self.i
                while self.take() != ";":
                    pass
                self.asserts.append(" ".join(self.tokens[start:self.i]))
            else:
                name = self.take()
                self.take("=")
                if self.peek(1) == ";":
                    self.procs[name] = self.take()
                else:
                    self.procs[name] = self.choice()
                self.take(";")

    def choice(self) -> tuple[Alt, ...]:
        alts = list(self.prefix())
        while self.peek() == "[]":
            self.take()
            alts += self.prefix()
        return tuple(alts)

    def prefix(self) -> tuple[Alt, ...]:
        self.take("(")
        if self.peek() == "[":
            self.take()
            guard = []
            while self.peek() != "]":
                guard.append(self.take())
            self.take("]")
            out = (self.event(" ".join(guard)),)
        elif self.peek() == "tau" or self.peek(1) in ("{", "->"):
            out = (self.event("true"),)
        else:
            out = self.choice()
        self.take(")")
        return out

    def event(self, guard: str) -> Alt:
        name = self.take()
        program = []
        if self.peek() == "{":
            self.take()
            while self.peek() != "}":
                var = self.take()
                self.take("=")
                rhs = []
                while self.peek() != ";":
                    rhs.append(self.take())
                self.take(";")
                program.append((var, " ".join(rhs)))
            self.take("}")
        self.take("->")
        target = self.take() if self.peek() != "(" else self.prefix_choice()
        py = guard.replace("&&", "and").replace("||", "or")
        py = re.sub(r"!(?!=)", " not ", py).replace("true", "True").replace("false", "False")
        return Alt(py, name, tuple(program), target)

    def prefix_choice(self) -> tuple[Alt, ...]:
        self.take("(")
        out = self.choice()
        self.take(")")
        return out

    # --- semantics: traces of visible events (tau steps are not positions of the run) ---
    def _eval(self, text: str, env: dict[str, int]) -> int:
        code = self._code.get(text)
        if code is None:
            code = self._code[text] = compile(text.strip(), "<csp>", "eval")
        return eval(code, {}, env)

    def _term(self, term):
        """A term as a hashable key (its id; the term is kept in ``self._terms``)."""
        while isinstance(term, str):
            term = self.procs[term]
        self._terms[id(term)] = term
        return id(term)

    def steps(self, state):
        term, values = state
        env = {**self.consts, **dict(zip(self.vars, values))}
        for alt in self._terms[term]:
            if self._eval(alt.guard, env):
                new = dict(env)
                for var, rhs in alt.program:
                    new[var] = self._eval(rhs, new)
                yield (None if alt.event == "tau" else alt.event,
                       (self._term(alt.target), tuple(new[v] for v in self.vars)))

    def traces(self, depth: int) -> set[tuple[str, ...]]:
        self._code, self._terms = {}, {}
        return bfs_traces([(self._term("P"), tuple(self.vars.values()))], self.steps, depth)


def bfs_traces(initial, successors, depth: int) -> set[tuple[str, ...]]:
    """Every trace of at most ``depth`` visible events; ``successors(state)`` yields
    ``(event, state)``, event None for tau. The states after each trace are kept as a set, so
    runs that meet again are not walked twice."""
    out: set[tuple[str, ...]] = set()
    level = {(): set(initial)}
    for n in range(depth + 1):
        out |= level.keys()
        if n == depth:
            break
        nxt: dict[tuple[str, ...], set] = {}
        for trace, states in level.items():
            todo = list(states)
            while todo:
                for event, succ in successors(todo.pop()):
                    if event is None:
                        if succ not in states:
                            states.add(succ)
                            todo.append(succ)
                    else:
                        nxt.setdefault(trace + (event,), set()).add(succ)
        level = nxt
    return out


def system_traces(system, depth: int) -> set[tuple[str, ...]]:
    st = stepper(system)
    return bfs_traces(st.initial(), lambda s: ((system.events[succ[3]], succ)
                                               for _, succ in st.successors(s)), depth)


@pytest.mark.parametrize("mission,text", PAPER)
def test_traces_equal_the_system(mission, text):
    m = load_mission(mission)
    system = compile_system(m, parse_tree(text))
    model = ex.export(system, m.spec)
    reader = Reader(model)
    assert reader.traces(DEPTH) == system_traces(system, DEPTH)
    assert len(reader.asserts) == 1


def test_random_trees_volatile_and_holes():
    m = replace(load_mission("alarm"), volatile=("Alarm", "AtB"), _by_name={})
    rng = random.Random(7)
    for _ in range(25):
        tree = random_tree(rng, m, max_leaves=8, holes=True)
        system = compile_system(m, tree)
        assert Reader(ex.to_csp(system)).traces(5) == system_traces(system, 5)


def test_reader_notices_a_wrong_model():
    """The comparison can fail: drop one assignment and the traces differ."""
    m = load_mission("pickup")
    system = compile_system(m, parse_tree("(-> (? AtA GotoA) Pickup)"))
    model = ex.to_csp(system)
    broken = model.replace("GotoA_s{AtA = 1;", "GotoA_s{AtA = 0;", 1)
    assert broken != model
    assert Reader(broken).traces(DEPTH) != system_traces(system, DEPTH)


def test_fig4_shape_and_spec():
    m = load_mission("pickup")
    system = compile_system(m, parse_tree("(? Place (-> GotoA (-> Pickup GotoB)))"))
    model = ex.to_csp(system, m.spec)
    assert "#define N 2;" in model and "var n_Pickup = 0;" in model
    assert "[AtA == 1 && Picked == 0] Pickup_s{Picked = 1; n_Pickup = 0;} ->" in model
    assert "[n_Pickup < N && AtA == 1 && Picked == 0] Pickup_r{" in model
    assert model.rstrip().endswith("#assert P |= (<> Pickup_s) && (<> Place_s);")
    assert ex.to_csp(system, m.spec) == model
    assert not re.search(r"[ \t]$", model, re.M)


def test_ltl_spelling_and_condition_atoms():
    m = load_mission("charge")
    system = compile_system(m, parse_tree("(? (-> LowBattery GotoRechargingPos) GotoDestination)"))
    f = parse_spec("G (AtRechargingPos -> X !LowBattery_s) & (GotoDestination_f W LowBattery_s)", m)
    model = ex.to_csp(system, f)
    assert "#define AtRechargingPos_holds (AtRechargingPos == 1);" in model
    assert ("#assert P |= ([] (AtRechargingPos_holds -> (X !LowBattery_s))) && "
            "(LowBattery_s R (GotoDestination_f || LowBattery_s));") in model
    assert "Init0 = (tau{LowBattery = 0;} -> BT) [] (tau{LowBattery = 1;} -> BT);" in model


def test_reserved_names_renamed():
    from smtbt.mission_loader import parse_mission
    m = parse_mission('semantics = "paper"\nname = "r"\nconditions = ["N", "var"]\nspec = "F a_s"\n'
                      '[actions.a]\nrequires = ["N"]\nresults = ["var"]\n')
    system = compile_system(m, parse_tree("(-> N a)"))
    model = ex.to_csp(system, m.spec)
    assert "var N = 0;" in model and "var var_ = 0;" in model and "#define N_ 2;" in model
    assert Reader(model).traces(5) == system_traces(system, 5)


# --- the btcpp semantics ------------------------------------------------------------------

BTCPP_TREES, BTCPP_DEPTH = 120, 3    # trees that compile; the random trees' depth


def _btcpp_systems(seed: int, count: int, depth: int):
    rng = random.Random(seed)
    while count:
        tree = random_btcpp_tree(rng, depth)
        try:
            system = compile_system(BTCPP_MISSION, tree)
        except CompileError:        # too many control paths, or a tree BT.CPP refuses
            continue
        count -= 1
        yield tree, system


@pytest.mark.slow
def test_btcpp_random_trees_traces_equal_the_system(monkeypatch):
    specs = random.Random(5)
    seen = {"several initial states": 0, "initial location not 0": 0,
            "several tick starts": 0, "one process per location": 0}
    limit = ex._INLINE_LIMIT
    for i, (tree, system) in enumerate(_btcpp_systems(4, BTCPP_TREES, BTCPP_DEPTH)):
        # random trees this deep stay under the inlining limit: every fourth is written with
        # one process per location, as a large tree is
        monkeypatch.setattr(ex, "_INLINE_LIMIT", 4 if i % 4 == 0 else limit)
        reader = Reader(ex.export(system, random_btcpp_spec(specs, tree)))
        assert reader.traces(DEPTH) == system_traces(system, DEPTH), tree
        assert len(reader.asserts) == 1
        seen["several initial states"] += len(system.initial) > 1
        seen["initial location not 0"] += any(pc for pc, _ in system.initial)
        seen["several tick starts"] += sum(loc.tick_start for loc in system.locations) > 1
        seen["one process per location"] += len(system.locations) > ex._INLINE_LIMIT
    assert all(seen.values()), seen        # the sample covers each way of writing the model


@pytest.mark.parametrize("mission,text", PAPER)
def test_btcpp_paper_trees_traces_equal_the_system(mission, text):
    m = load_mission(mission).with_semantics("btcpp")
    system = compile_system(m, parse_tree(text))
    reader = Reader(ex.export(system, m.spec))
    assert reader.traces(DEPTH) == system_traces(system, DEPTH)
    assert len(reader.asserts) == 1


def test_btcpp_shape():
    system = compile_system(BTCPP_MISSION, parse_tree("(Sequence (ScriptCondition code=true) E)"))
    model = ex.to_csp(system, BTCPP_MISSION.spec)
    assert "var Sequence_0_idx = 1; // Sequence@0.idx: 0..1" in model
    assert "var E_2 = 0; // E@2: 0..2" in model
    assert ("BT = ([Sequence_0_idx == 0 && E_2 <= 1] E_r{Sequence_0_idx = 1; E_2 = E_2 + 1;} "
            "-> Tick0_0)") in model
    assert "Init0 = (tau{C1 = 0;} -> Start) [] (tau{C1 = 1;} -> Start);" in model
    assert "Start = (tau -> BT)\n      [] (tau{Sequence_0_idx = 0;} -> L1);" in model
    assert "Tick1_0 = (tau{C1 = 0;} -> L1) [] (tau{C1 = 1;} -> L1);" in model
    assert "// Not modelled: ScriptCondition.code=true" in model and "#define N" not in model
    assert model.rstrip().endswith("P = Init0;\n\n#assert P |= [] (<> A_s);")
    assert ex.to_csp(system, BTCPP_MISSION.spec) == model
    assert not re.search(r"[ \t]$", model, re.M)


@pytest.mark.parametrize("tree,old,new", [
    ("(Sequence (ScriptCondition code=true) E)", "E_2 <= 1]", "E_2 <= 0]"),      # tests
    ("(Sequence (ScriptCondition code=true) E)", "\n      [] (tau{Sequence_0_idx = 0;} -> L1)",
     ""),                                                                     # an initial state
    ("(ReactiveSequence C1 B)", "Tick = Tick0;", "Tick = BT;"),             # the volatile choice
])
def test_reader_notices_a_wrong_btcpp_model(tree, old, new):
    system = compile_system(BTCPP_MISSION, parse_tree(tree))
    model = ex.to_csp(system)
    broken = model.replace(old, new)
    assert broken != model
    assert Reader(broken).traces(DEPTH) != system_traces(system, DEPTH)


# --- the blackboard -----------------------------------------------------------------------

BLACKBOARD_SEEDS = 15
LEADING_SEEDS = 5       # blackboard_gen.random_leading_case: ticks that start with scripts


def _valued_traces(system, model: str, depth: int):
    """(the model's, the system's) traces whose events carry the blackboard's values and the
    data atoms' truth after them (as domain indices and 0 / 1)."""
    ks = [k for k, v in enumerate(system.variables)
          if v.name in {d.name for d in system.mission.blackboard}]
    atoms = [system.conditions.index(c) for c, _ in system.derived]
    names = ex.Names(system)
    reader = Reader(model)
    order = list(reader.vars)
    idx = [order.index(names.counters[k]) for k in ks]
    idx += [order.index(names.conds[system.conditions[b]]) for b in atoms]
    reader._code, reader._terms = {}, {}

    def csp(state):
        for ev, succ in reader.steps(state):
            yield (None if ev is None else (ev, tuple(succ[1][i] for i in idx))), succ

    def ours(s):
        for _, n in st.successors(s):
            yield (system.events[n[3]], tuple(n[2][k] for k in ks)
                   + tuple(n[1] >> b & 1 for b in atoms)), n
    st = stepper(system)
    mine = bfs_traces(st.initial(), ours, depth)
    theirs = bfs_traces([(reader._term("P"), tuple(reader.vars.values()))], csp, depth)
    return theirs, mine


def test_blackboard_trees_traces_equal_the_system():
    """Script steps over the blackboard (random blackboard_gen cases: Script, ScriptCondition,
    SetBlackboard, Precondition, the pre/post attributes, Switch, counts from the blackboard)
    written as tables of values: the variables are vars, each row an alternative; and a spec
    over two random data atoms, each a var every event's program assigns (on trees whose
    ticks start with scripts too, where an atom after a tick's end reads the values the tick
    ended with). The traces, with the blackboard's values and the atoms' truth after every
    event, are the system's."""
    from blackboard_gen import random_case, random_condition, random_leading_case
    from smtbt import logic as L
    from smtbt.spec import check_atoms, with_data_atoms
    compared = scripted = atoms = ended = 0
    cases = [random_case(seed) for seed in range(BLACKBOARD_SEEDS)]
    cases += [random_leading_case(seed) for seed in range(LEADING_SEEDS)]
    for seed, (board, mission, tree) in enumerate(cases):
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if len(system.transitions) > 100:     # (seed 12's 114: 2 s of traces)
            continue
        rng = random.Random(seed)
        a, b = (L.Atom("{" + random_condition(rng, board) + "}") for _ in range(2))
        f = L.Globally(L.Implies(a, L.Finally(b)))
        check_atoms(f, mission)
        aug = with_data_atoms(system, f)
        theirs, ours = _valued_traces(aug, ex.to_csp(system, f), DEPTH)
        assert theirs == ours, (seed, tree, L.to_text(f))
        compared += 1
        scripted += any(t.script is not None for t in system.transitions)
        atoms += len({x[1][-2:] for trace in ours for x in trace}) > 1   # the atoms change
        ended += any(t.script is not None and t.script.tick_end is not None
                     for t in system.transitions)
    print(compared, scripted, atoms, ended)
    assert compared >= 14 and scripted >= 11 and atoms >= 4 and ended >= 3, (
        compared, scripted, atoms, ended)


def test_blackboard_shape_and_a_reader_that_notices_a_wrong_row():
    """A Script that counts: one alternative per start value, the write after the updates;
    a row with the wrong write changes the traces."""
    from smtbt.mission_loader import parse_mission
    m = parse_mission('name = "n"\nsemantics = "btcpp"\nconditions = []\nspec = "G !A_f"\n'
                      '[blackboard]\nn = { type = "int", min = 0, max = 2, init = 0 }\n'
                      '[actions.A]\n', "n.toml")
    system = compile_system(m, parse_tree('(Sequence (ScriptCondition code="n < 2") '
                                          '(Script code="n += 1") A)', m))
    model = ex.to_csp(system, m.spec)
    assert "var n = 1; // n: 0..2 (a blackboard variable: the index of its value)" in model
    assert "n == 1] A_r{" in model and "n = 2;} ->" in model
    broken = model.replace("n = 2;}", "n = 0;}")
    assert broken != model
    assert Reader(model).traces(DEPTH) == system_traces(system, DEPTH)
    assert Reader(broken).traces(DEPTH + 3) != system_traces(system, DEPTH + 3)


def test_cli_data_atoms_and_their_refusals(tmp_path, capsys):
    """``export --format csp`` writes a data atom as a var and a proposition; an atom over more
    than 4096 valuations is refused at its column, more than MAX_SPLIT atoms by name."""
    from smtbt.cli import main
    m = tmp_path / "wide.toml"
    m.write_text('name = "wide"\nsemantics = "btcpp"\nconditions = []\nspec = "G !A_f"\n'
                 '[blackboard]\na = { type = "int", min = 0, max = 99, init = 0 }\n'
                 'b = { type = "int", min = 0, max = 99, init = 0 }\n[actions.A]\n')
    tree = '(Sequence (Script code="a := a < 99 ? a + 1 : 0") A)'
    assert main(["export", str(m), "--bt", tree, "--format", "csp", "--spec",
                 "G (A_s -> {a} < 20)"]) == 0
    out = capsys.readouterr().out
    assert "var data0 = 0; // the data atom {a} < 20, after each event" in out
    assert "#define data0_holds (data0 == 1);" in out and "[] (A_s -> data0_holds)" in out
    assert main(["export", str(m), "--bt", tree, "--format", "csp", "--spec",
                 "G (A_s -> {a < b})"]) == 2
    err = capsys.readouterr().err
    assert "--spec:1:11: the csp export writes the data atom {a < b}" in err
    assert err.count("\n") == 1
    spec = " & ".join(f"G {{a}} != {k}" for k in range(ex.MAX_SPLIT + 1))
    assert main(["export", str(m), "--bt", tree, "--format", "csp", "--spec", spec]) == 2
    assert "splits every event on the value of each data atom" in capsys.readouterr().err
