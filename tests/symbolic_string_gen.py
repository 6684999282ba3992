"""Seeded random scripts over string variables, for the symbolic engine's string terms
(``smtbt/verify/symbolic/strings.py``): concatenation, ``..``, every comparison of two strings
and of a string with a number (strings that ``StringToDouble`` reads as numbers, partly, or
not at all), ``?:`` on a string, a string into an int or bool entry, ``+=`` and ``-=`` on a
string, operators that throw on a string. Shared by ``tests/unit/test_symbolic_strings.py``
(the Z3 terms against the evaluator) and ``tests/reference/test_symbolic_strings_btcpp.py``
(BT.CPP's runs against the Z3 terms)."""

from __future__ import annotations

import random

# strings BT.CPP's StringToDouble reads as 5, 5, 1000, 1, NaN, 16, 2.5, inf; or not at all
NUMERIC = ["5", " 5", "1e3", "true", "nan", "0x10", "2.5", "inf", "5abc"]
WORDS = ["a", "b", "ab", "kitchen"]
OPS = ["==", "!=", "<", "<=", ">", ">="]

def random_board(rng: random.Random, queue: bool = False, inferred: bool = False
                 ) -> tuple[list[tuple[str, str, dict]], dict[str, list]]:
    """(the board as ``blackboard_gen`` writes it, ``mission_text(board)`` its mission; the
    string variables' values): two string variables over strings of ``NUMERIC`` and
    ``WORDS``, an int and a bool, each maybe with an ``init``."""
    pool = NUMERIC + WORDS
    s0 = rng.sample(pool, rng.randint(2, 4))
    s1 = rng.sample(pool, rng.randint(1, 3))
    board = [("s0", "string", {"type": "string", "values": s0}),
             ("s1", "string", {"type": "string", "values": s1}),
             ("i2", "int", {"type": "int", "min": -2, "max": 6}),
             ("b3", "bool", {"type": "bool"})]
    for _, t, table in board[1:]:
        if rng.random() < 0.3:
            table["init"] = {"string": s1[0], "int": rng.randint(-2, 6), "bool": True}[t]
    strings = {"s0": s0, "s1": s1}
    if queue:         # a queue the Loops pop (13 values), given new values by scripts
        board.append(("q", "queue", {"type": "queue", "of": "int", "min": 0, "max": 2,
                                     "max_length": 2}))
        strings["q"] = []
    if inferred:      # m: not declared, so inferred (its literals, and unset at the start)
        strings["m"] = rng.choice(["int", "string"])
    return board, strings


def _string(rng: random.Random, strings: dict, depth: int) -> str:
    r = rng.random()
    if depth > 0 and r < 0.2:
        return f"({_string(rng, strings, depth - 1)} {rng.choice(['+', '..'])} " \
               f"{_string(rng, strings, depth - 1)})"
    if depth > 0 and r < 0.3:
        return f"({_number(rng, strings, depth - 1)} ? {_string(rng, strings, depth - 1)} : " \
               f"{_string(rng, strings, depth - 1)})"
    if r < 0.65:
        return rng.choice(["s0", "s1"])
    var = rng.choice(["s0", "s1"])
    return "'" + rng.choice(strings[var] + WORDS[:2] + ["5"]) + "'"


def _number(rng: random.Random, strings: dict, depth: int) -> str:
    r = rng.random()
    if depth > 0 and r < 0.45:
        a = _string(rng, strings, depth - 1)
        b = _string(rng, strings, depth - 1) if rng.random() < 0.5 else \
            rng.choice(["i2", "b3", str(rng.randint(-1, 6)), "i2 + 1"])
        if rng.random() < 0.5:
            a, b = b, a
        return f"({a} {rng.choice(OPS)} {b})"
    if depth > 0 and r < 0.55:     # throws: no arithmetic on a string but +
        return f"({_string(rng, strings, depth - 1)} {rng.choice(['-', '*', '&&'])} 1)"
    if depth > 0 and r < 0.6:
        return f"{rng.choice(['-', '!'])}{_string(rng, strings, 0)}"
    if depth > 0 and r < 0.7:      # a string as ?:'s test (std::stod of it)
        return f"({_string(rng, strings, depth - 1)} ? 1 : 0)"
    return rng.choice(["i2", "b3", "i2 == 3", str(rng.randint(0, 1))])


def random_statement(rng: random.Random, strings: dict) -> str:
    target = rng.choice(["s0", "s0", "s1", "i2", "b3"])
    r = rng.random()
    if target.startswith("s"):
        if r < 0.15:
            return f"{target} += {_string(rng, strings, 1)}"
        if r < 0.2:
            return f"{target} {rng.choice(['-=', ':='])} {_number(rng, strings, 0)}"
        return f"{target} {rng.choice([':=', '='])} {_string(rng, strings, 2)}"
    if r < 0.5:          # a string into a typed entry: its converter
        return f"{target} := {_string(rng, strings, 0)}"
    return f"{target} := {_number(rng, strings, 2)}"


def random_condition(rng: random.Random, strings: dict) -> str:
    return _number(rng, strings, 2)


def random_tree(rng: random.Random, strings: dict) -> str:
    """A tree of the bundled lockstep mission's leaves with Script, ScriptCondition,
    SetBlackboard, a Switch over a string variable, where the board has the queue ``q`` a
    LoopInt popping it, and where ``m`` is inferred, scripts assigning it literals and
    conditions comparing it."""
    def script() -> str:
        code = "; ".join(random_statement(rng, strings) for _ in range(rng.randint(1, 2)))
        return f'(Script code="{code}")'

    def cond() -> str:
        return f'(ScriptCondition code="{random_condition(rng, strings)}")'

    def setbb() -> str:
        key = rng.choice(["s0", "s1", "i2", "b3"])
        value = rng.choice(["{s0}", "{s1}", "{i2}", "5", "a", "true"])
        return f'(SetBlackboard value="{value}" output_key="{key}")'

    def switch() -> str:
        var = rng.choice(["s0", "s1"])
        cases = rng.sample(strings[var] + ["5", "zz"], 2)
        return (f'(Switch2 variable="{{{var}}}" case_1="{cases[0]}" case_2="{cases[1]}" A '
                f'(Sequence {script()} B) AlwaysFailure)')

    def loop() -> str:      # the queue popped in place into i2; a script refills it
        refill = rng.choice(["'1;2'", "'0'", "''", "'7'", "'2;x'", "'0;1;2'"])
        empty = rng.choice(["SUCCESS", "FAILURE", "SKIPPED"])
        return (f'(Sequence (LoopInt queue="{{q}}" value="{{i2}}" if_empty="{empty}" '
                f'{rng.choice([script(), cond(), "A"])}) (Script code="q := {refill}"))')

    def inferred() -> str:  # m, not declared: assigned literals and compared (inferred)
        lits = {"int": ["0", "1", "3"], "string": ["'a'", "'5'"]}[strings["m"]]
        if rng.random() < 0.5:
            return f'(Script code="m {rng.choice([":=", ":=", "="])} {rng.choice(lits)}")'
        other = rng.choice(lits + ["s0", "i2"])
        return f'(ScriptCondition code="m {rng.choice(OPS)} {other}")'

    pool = [script, cond, script] + ([inferred] * 3 if "m" in strings else [])
    parts = [rng.choice(pool)() for _ in range(rng.randint(1, 2))]
    parts.append(rng.choice(["A", "B", switch()] + ([loop()] * 2 if "q" in strings else [])))
    if rng.random() < 0.5:
        parts.append(rng.choice(pool + [setbb])())
    root = rng.choice(["Sequence", "Fallback", "ReactiveSequence", "SequenceWithMemory"])
    return f"({root} {' '.join(parts)})"
