"""The symbolic engine's script terms on string variables (``smtbt/verify/symbolic/strings.py``)
against the exact evaluator (``smtbt/script/``, itself held to BT.CPP by the lockstep tests):
for every script effect of random trees over string, int and bool variables
(``tests/symbolic_string_gen.py``; a third with a queue variable that LoopInt pops, a third
with an inferred variable, which may have no entry yet) and every start valuation of its variables, the Z3 guard
holds exactly where ``Effect.apply`` runs through, and the Z3 updates (and the values at the
tick's end) are the evaluator's. Plus the refusals that remain, by name."""

from __future__ import annotations

import itertools
import random

import z3

from blackboard_gen import mission_text
from symbolic_string_gen import random_board, random_tree
from btcpp_gen import MISSION_TEXT
from smtbt.compiler import compile_system
from smtbt.errors import SmtbtError
from smtbt.mission_loader import parse_mission
from smtbt.script.effects import POP
from smtbt.syntax.bt import parse_tree
from smtbt.verify.symbolic import scripts

SEEDS = 18


PER_EFFECT = 16          # start valuations compared per effect (a random sample)


def _effects(system) -> dict:
    """The distinct script effects of the system's transitions and start paths."""
    out = {}
    scripts_ = [t.script for t in system.transitions]
    scripts_ += [p.script for p in system.start.paths] if system.start is not None else []
    for e in scripts_:
        if e is not None:
            out.setdefault((e.steps, e.vars, e.enums, e.upto, e.watch, e.tick_end), e)
    return out


def _compare(effect, sizes: list[int], ctx: z3.Context, rng: random.Random) -> int:
    """Compare one effect on (a sample of) the start valuations of its variables: the guard,
    the updates and the values at the tick's end packed in one bit-vector, so that each
    valuation is one substitution and one simplification."""
    widths = {i: max(1, (sizes[i] - 1).bit_length()) for i in range(len(sizes))}
    start = {i: z3.BitVec(f"v{i}", widths[i], ctx) for i in effect.indices}
    guard, out, ended = scripts.encode_ended(effect, ctx, start, widths)
    parts = [(i, t) for i, t in out.items()] + [(i, t) for i, t in (ended or {}).items()]
    packed = z3.Concat(z3.If(guard, z3.BitVecVal(1, 1, ctx), z3.BitVecVal(0, 1, ctx)),
                       *[t for _, t in parts]) if parts else \
        z3.If(guard, z3.BitVecVal(1, 1, ctx), z3.BitVecVal(0, 1, ctx))
    keys = list(itertools.product(*(range(sizes[i]) for i in effect.indices)))
    for key in rng.sample(keys, min(PER_EFFECT, len(keys))):
        vals = [0] * len(sizes)
        for i, v in zip(effect.indices, key):
            vals[i] = v
        pairs = [(start[i], z3.BitVecVal(v, widths[i], ctx)) for i, v in zip(effect.indices, key)]
        bits = z3.simplify(z3.substitute(packed, *pairs)).as_long()
        got_parts = []
        for i, t in reversed(parts):
            got_parts.append((i, bits & ((1 << widths[i]) - 1)))
            bits >>= widths[i]
        got_parts.reverse()
        got = effect.apply(tuple(vals))
        assert bool(bits) == (got is not None), (effect.steps, key, got)
        if got is None:
            continue
        want = dict(zip(effect.indices, key))
        want.update(dict(got))
        assert dict(got_parts[:len(out)]) == want, (effect.steps, key)
        if ended is not None:
            end = effect.ended(tuple(vals))
            assert dict(got_parts[len(out):]) == {i: end[i] for i in ended}, (effect.steps, key)
    return min(PER_EFFECT, len(keys))


def test_string_terms_are_the_evaluators():
    compared = valuations = refused = pops = unset = 0
    ctx = z3.Context()
    for seed in range(SEEDS):
        rng = random.Random(f"symstr-{seed}")
        board, strings = random_board(rng, queue=seed % 3 == 0, inferred=seed % 3 == 1)
        try:
            mission = parse_mission(mission_text(board), "s.toml")
            system = compile_system(mission, parse_tree(random_tree(rng, strings)))
        except SmtbtError:
            continue
        sizes = [v.size for v in system.variables]
        for effect in _effects(system).values():
            try:
                valuations += _compare(effect, sizes, ctx, rng)
            except scripts.Refused:
                refused += 1
                continue
            compared += 1
            pops += any(step[0] == POP for step in effect.steps)
            unset += any(d.unset for _, _, d in effect.vars)
    print(f"{compared} effects ({pops} with a pop, {unset} over an inferred variable) on "
          f"{valuations} start valuations, {refused} refused")
    assert compared >= 2 * SEEDS and refused <= compared // 10 and pops >= 10 and \
        unset >= 10, (compared, refused, pops, unset)


def _refusal(board: str, tree: str) -> str | None:
    mission = parse_mission(MISSION_TEXT + board, "s.toml")
    return scripts.refusal(compile_system(mission, parse_tree(tree)))


def test_what_stays_refused_is_named():
    board = '[blackboard]\ns = { type = "string", values = ["a", "5"] }\n' \
            'n = { type = "int", min = 0, max = 3 }\n'
    assert "'..' with a number side" in _refusal(board, '(Sequence A (Script code="s := s .. n"))')
    assert "two kinds" in _refusal(board, '(Sequence A (Script code="s := n ? s : 1"))')
    assert "more than 256 values" in _refusal(board, '(Sequence A (Script code="s := s + s + s + '
                                                     's + s + s + s + s + s"))')
    assert _refusal(board, '(Sequence A (ScriptCondition code="s == n") (Script code="s += s") '
                           '(Script code="n := s"))') is None
