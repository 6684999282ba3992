"""The two engines agree on systems with script steps: the explicit engine (held to BT.CPP by
``test_blackboard_btcpp.py``) and the symbolic engine's Z3 terms for the same guard and update
expressions, on the random blackboard cases it encodes, two random specs each (events of the
tree's leaves, and "no script node ever stops"); and on trees whose ticks begin with scripts,
specs over data atoms, which after a tick's last event read the tick's end (reading 14); and on
trees over string variables and a queue variable (``tests/symbolic_string_gen.py``)."""

from __future__ import annotations

import random

import pytest

from blackboard_gen import random_case, random_condition, random_leading_case
from btcpp_gen import random_spec
from smtbt import logic as L
from smtbt.compiler import compile_system, library
from smtbt.errors import CompileError
from smtbt.explore import stepper
from smtbt.mission import ERROR_EVENTS
from smtbt.runs import random_states
from smtbt.spec import with_data_atoms
from smtbt.tree import to_text
from smtbt.verify import Verdict, check
from smtbt.verify.result import Options
from smtbt.verify.symbolic.scripts import refusal

SEEDS = 60
# beyond this the symbolic engine's 10 s mostly end UNKNOWN (no comparison): seed 14 (5046
# transitions) costs 100 s of CPU for two UNKNOWNs, seed 37 (549) 22 s for two
MAX_TRANSITIONS = 500


def _engines_agree(system, tree, rng: random.Random, time_limit: float, seed) -> bool:
    """Check a random spec (over the tree's leaves' events, or "no script node ever stops")
    with both engines: they give the same verdict (asserted), or the symbolic one gives none
    within ``time_limit`` s (False)."""
    f = random_spec(rng, tree)
    if rng.random() < 0.3:
        f = L.Globally(L.Not(L.Atom(rng.choice(ERROR_EVENTS))))
    a = check(system, f, "explicit")
    b = check(system, f, "symbolic", Options(time_limit=time_limit))
    if b.verdict is Verdict.UNKNOWN:
        return False
    assert a.verdict is b.verdict, (seed, to_text(tree), L.to_text(f))
    return True


@pytest.mark.parametrize("chunk", range(2))
def test_explicit_and_symbolic_agree(chunk: int):
    same = 0
    for seed in range(chunk, SEEDS, 2):
        _, mission, tree = random_case(seed)
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        if refusal(system) is not None or len(system.transitions) > MAX_TRANSITIONS:
            continue
        rng = random.Random(seed)
        for _ in range(2):
            same += _engines_agree(system, tree, rng, 10, seed)
    assert same >= SEEDS // 2


STRING_SEEDS = 10


def test_explicit_and_symbolic_agree_on_strings_and_queues():
    """The same on trees of ``symbolic_string_gen`` (string expressions of every kind, a
    Switch, and a queue variable that LoopInt pops and scripts refill), where the symbolic
    engine's string terms and queue pops decide (``smtbt/verify/symbolic/strings.py``)."""
    from blackboard_gen import mission_text
    from smtbt.errors import SmtbtError
    from smtbt.mission_loader import parse_mission
    from smtbt.syntax.bt import parse_tree
    from symbolic_string_gen import random_board, random_tree
    same = queues = 0
    for seed in range(STRING_SEEDS):
        rng = random.Random(f"engines-strings-{seed}")
        board, strings = random_board(rng, queue=seed % 2 == 0)
        limit, library.MAX_TRANSITIONS = library.MAX_TRANSITIONS, 300
        try:
            tree = parse_tree(random_tree(rng, strings))
            system = compile_system(parse_mission(mission_text(board), "s.toml"), tree)
        except SmtbtError:
            continue
        finally:
            library.MAX_TRANSITIONS = limit
        if refusal(system) is not None:
            continue
        if not _engines_agree(system, tree, rng, 5, seed):
            continue
        same += 1
        queues += "LoopInt" in to_text(tree)
    print(f"strings and queues: {same} agree, {queues} with a LoopInt")
    assert same >= STRING_SEEDS // 2 and queues >= 2, (same, queues)


LEADING_SEEDS = 40


def _z3_admits(system, states) -> bool:
    """Is the explicit run ``states`` (pc, conditions, values, event), exactly, a path of the
    symbolic engine's encoding?"""
    import z3

    from smtbt.verify.symbolic.encode import encoding
    from smtbt.verify.symbolic.unroll import Unrolling
    enc = encoding(system)
    solver = z3.SolverFor("QF_FD", ctx=enc.ctx)
    path = Unrolling(enc, solver)
    path.extend_to(len(states) - 1)
    for z, (pc, conds, vals, ev) in zip(path.states, states):
        solver.add(z.pc == enc.pc_val(pc), z.ev == enc.ev_val(
            enc.no_event if ev == -1 else enc.event_index[system.events[ev]]))
        solver.add(*[c == bool(conds >> i & 1) for i, c in enumerate(z.conds)])
        solver.add(*[n == enc.var_val(k, v) for k, (n, v) in enumerate(zip(z.ctrs, vals))])
    return solver.check() == z3.sat


def test_explicit_and_symbolic_read_data_atoms_at_tick_ends_alike():
    """Trees whose ticks begin with scripts (``blackboard_gen.random_leading_case``), where
    an atom after a tick's last event reads the tick's end, not the state's values: a random
    run of the explicit engine's stepper, its atom values included, is a path of the Z3
    encoding, and with an atom flipped after a tick's end it is not."""
    admitted = flipped = 0
    for seed in range(LEADING_SEEDS):
        board, mission, tree = random_leading_case(seed)
        limit, library.MAX_TRANSITIONS = library.MAX_TRANSITIONS, 100   # Z3: 3 s at 323
        try:
            system = compile_system(mission, tree)
        except CompileError:
            continue
        finally:
            library.MAX_TRANSITIONS = limit
        rng = random.Random(seed)
        atoms = [L.Atom("{" + random_condition(rng, board) + "}") for _ in range(2)]
        aug = with_data_atoms(system, L.And(*atoms))
        if refusal(aug) is not None:
            continue
        st = stepper(aug)
        states = random_states(aug, 12, rng)
        assert _z3_admits(aug, states), (seed, to_text(tree))
        admitted += 1
        bits = sum(1 << aug.conditions.index(n) for n in {a.name for a in atoms})
        for i in range(1, len(states)):
            tr = next(tr for tr, t in st.successors(states[i - 1]) if t == states[i])
            if tr.script is None or tr.script.tick_end is None:
                continue
            pc, conds, vals, ev = states[i]
            bad = (pc, conds ^ (bits & -bits), vals, ev)      # the first atom flipped
            if any(t == bad for _, t in st.successors(states[i - 1])):
                break
            assert not _z3_admits(aug, states[:i] + [bad]), (seed, to_text(tree), i)
            flipped += 1
            break
    print(f"tick ends: {admitted} explicit runs admitted by Z3, {flipped} flipped atoms not")
    assert admitted >= LEADING_SEEDS // 2 and flipped >= LEADING_SEEDS // 5, (admitted,
                                                                              flipped)
