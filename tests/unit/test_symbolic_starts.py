"""The initial states as a Z3 predicate (issue 18, item 1; ``smtbt/verify/symbolic/starts.py``):
the same states as the compiler's list ``System.initial`` on random blackboard trees whose
ticks begin with scripts, and, where the start valuations are too many to list (an int over
BT.CPP's whole int32 range, no ``init``), a symbolic-only check from the CLI: ``auto`` decides
with the symbolic engine, ``explicit`` gives the clear error (exit 2), and a small
``--time-limit`` ends the check (no hang)."""

from __future__ import annotations

import random
import time

import z3

from blackboard_gen import random_case, random_leading_case
from smtbt.cli import main
from smtbt.compiler import compile_system, library
from smtbt.errors import CompileError
from smtbt.verify.symbolic import scripts, starts
from smtbt.verify.symbolic.encode import and_all, encoding, or_any

SEEDS = 24


def _listed(enc, s) -> z3.BoolRef:
    """The disjunction of the listed initial states (what ``Encoding.init`` read before)."""
    return or_any(enc.ctx, [and_all(enc.ctx, [s.pc == enc.pc_val(pc)] + [
        x == enc.var_val(k, v) for k, (x, v) in enumerate(zip(s.ctrs, vals))])
        for pc, vals in enc.system.initial])


def test_the_predicate_has_the_listed_initial_states():
    """Every state the predicate admits is listed, and every listed state is admitted (its
    fresh start constants, where a start path's script writes a free variable, are
    existential), on random trees with scripts before the first event."""
    compared = opened = 0
    for seed in range(SEEDS):
        case = random_leading_case(seed) if seed % 4 else random_case(seed)
        limit, library.MAX_TRANSITIONS = library.MAX_TRANSITIONS, 100
        try:
            system = compile_system(case[1], case[2])
        except CompileError:
            continue
        finally:
            library.MAX_TRANSITIONS = limit
        enc = encoding(system)
        s = enc.state("t")
        try:
            pred = starts.initial(system.start, enc.ctx, s.pc, s.ctrs, enc.pc_val,
                                  enc.var_bits, "t")
        except scripts.Refused:
            continue
        listed = _listed(enc, s)
        solver = z3.SolverFor("QF_FD", ctx=enc.ctx)
        solver.add(*pred.constraints)
        assert solver.check(z3.Not(listed)) == z3.unsat, seed
        rng = random.Random(seed)
        for pc, vals in rng.sample(list(system.initial), min(8, len(system.initial))):
            state = [s.pc == enc.pc_val(pc)] + [x == enc.var_val(k, v)
                                                for k, (x, v) in enumerate(zip(s.ctrs, vals))]
            assert solver.check(*state) == z3.sat, (seed, pc, vals)
        compared += 1
        opened += not pred.closed
    print(f"{compared} systems compared, {opened} with fresh start constants")
    assert compared >= SEEDS // 2 and opened >= 3, (compared, opened)


BIG = '''name = "big"
conditions = []
spec = "G !Script_error"
root_events = true
[actions.Act]
[blackboard]
n = { type = "int", min = -2147483648, max = 2147483647 }
'''


def _run(capsys, tmp_path, tree: str, *argv):
    m, t = tmp_path / "m.toml", tmp_path / "t.bt"
    m.write_text(BIG)
    t.write_text(tree)
    code = main(["check", str(m), "--bt", "@" + str(t), *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_a_free_int32_is_checked_symbolically_and_refused_by_the_explicit_engine(capsys,
                                                                               tmp_path):
    """2^32 start values: ``auto`` picks the symbolic engine (HOLDS by induction; VIOLATED
    with the start value that overflows in the counterexample); ``explicit`` is the clear
    error of the listing, exit 2."""
    guarded = '(Sequence (ScriptCondition code="n < 2147483000") (Script code="n += 1") Act)'
    code, out, _ = _run(capsys, tmp_path, guarded)
    assert code == 0 and "HOLDS (symbolic" in out, out
    code, out, _ = _run(capsys, tmp_path, '(Sequence Act (Script code="n += 1"))', "--json")
    assert code == 1 and '"engine": "symbolic"' in out and '"n": 2147483647' in out, out
    code, out, err = _run(capsys, tmp_path, guarded, "--engine", "explicit")
    assert code == 2 and not out.strip().startswith("verdict"), out
    assert err.count("\n") == 1 and "m.toml: the blackboard variables without an init (n) " \
        "have 4294967296 start valuations, more than 100000" in err, err


def test_a_small_time_limit_ends_a_symbolic_only_check(capsys, tmp_path):
    """A liveness spec no quick proof settles (n counts up from anywhere; ``F {n > 100}``
    needs over 100 ticks from n = 0, so no short lasso refutes it and k-liveness needs a K
    over 100): the check ends at its time limit, UNKNOWN (exit 4), never a hang."""
    t0 = time.perf_counter()
    code, out, _ = _run(capsys, tmp_path, '(Sequence Act (Script code="n += 1"))',
                        "--spec", "F {n > 100}", "--time-limit", "0.3")
    assert time.perf_counter() - t0 < 6, out
    assert code == 4 and "UNKNOWN (symbolic" in out and "time limit reached" in out, out
