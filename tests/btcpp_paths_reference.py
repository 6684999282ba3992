"""The BT.CPP compiler's control paths as they were before interval sets (issue 21): per
variable the *set* of start values a path allows, ``frozenset(range(size))`` to begin with.

Kept only as the reference of tests/unit/test_paths_intervals.py, which compiles random trees
with this and with :mod:`smtbt.compiler.paths` and compares the systems. Cost: O(range) per
test, which is what the interval sets remove.
"""

from __future__ import annotations

from typing import Callable, Iterator, TypeVar

from smtbt.compiler.paths import Infeasible, TooManyPaths
from smtbt.system import TEST_OPS, Test, Update

T = TypeVar("T")

Value = tuple[str, int]


class Path:
    """One run of the code: the choices made, and what the path knows of the variables."""

    def __init__(self, sizes: list[int], choices: list[int]) -> None:
        self.sizes = sizes
        self.choices = choices
        self.arity: list[int] = []
        self.pos = 0
        self.possible: dict[int, frozenset[int]] = {}
        self.now: dict[int, Value] = {}
        self.steps: list[tuple[str, object, str]] = []

    # -- script steps: the package's own (they enumerate no value) -------------------------
    def script_step(self, kind: str, payload: object, outcomes: tuple[str, ...]) -> str:
        outcome = outcomes[self.fork(len(outcomes))]
        self.steps.append((kind, payload, outcome))
        return outcome

    def script_steps(self) -> tuple:
        return tuple(self.steps)

    # -- choices --------------------------------------------------------------------------
    def fork(self, n: int) -> int:
        """A choice among ``n`` branches (the i-th run takes the next combination)."""
        if self.pos < len(self.choices):
            c = self.choices[self.pos]
        else:
            c = 0
            self.choices.append(0)
        self.arity.append(n)
        self.pos += 1
        return c

    # -- variables ------------------------------------------------------------------------
    def start_values(self, var: int) -> frozenset[int]:
        got = self.possible.get(var)
        return got if got is not None else frozenset(range(self.sizes[var]))

    def value_of(self, var: int, start: int, now: Value | None = None) -> int:
        kind, k = now if now is not None else self.now.get(var, ("+", 0))
        return k if kind == "=" else start + k

    def test(self, var: int, op: str, value: int, now: Value | None = None) -> bool:
        fn = TEST_OPS[op]
        yes, no = [], []
        for v in self.start_values(var):
            (yes if fn(self.value_of(var, v, now), value) else no).append(v)
        if not no:
            return True
        if not yes:
            return False
        taken = self.fork(2) == 0
        self.possible[var] = frozenset(yes if taken else no)
        return taken

    def get(self, var: int) -> int:
        by: dict[int, list[int]] = {}
        for v in sorted(self.start_values(var)):
            by.setdefault(self.value_of(var, v), []).append(v)
        values = sorted(by)
        if len(values) == 1:
            return values[0]
        x = values[self.fork(len(values))]
        self.possible[var] = frozenset(by[x])
        return x

    def known(self, var: int) -> int | None:
        """The value now if the path has decided it (one value for every start it allows)."""
        kind, k = self.now.get(var, ("+", 0))
        if kind == "=":
            return k
        values = {self.value_of(var, v) for v in self.start_values(var)}
        return values.pop() if len(values) == 1 else None

    def set(self, var: int, value: int) -> None:
        self.now[var] = ("=", value)

    def add(self, var: int, delta: int) -> None:
        """Add ``delta``; start values that would leave the domain are dropped from the path.

        They are unreachable (a counter never exceeds what the node's rule allows); were one
        reachable, its state would have no successor, which the tests' deadlock check finds.
        """
        kind, k = self.now.get(var, ("+", 0))
        self.now[var] = (kind, k + delta)
        if kind == "+":
            keep = frozenset(v for v in self.start_values(var)
                             if 0 <= v + k + delta < self.sizes[var])
            if not keep:
                raise Infeasible
            self.possible[var] = keep

    # -- results --------------------------------------------------------------------------
    def guard(self) -> tuple[Test, ...]:
        """The tests on the start state this path needs, as few and as plain as possible."""
        out: list[Test] = []
        for var in sorted(self.possible):
            out += value_tests(var, self.possible[var], self.sizes[var])
        return tuple(out)

    def updates(self, now: dict[int, Value] | None = None) -> tuple[Update, ...]:
        out: list[Update] = []
        for var, (kind, k) in sorted((now if now is not None else self.now).items()):
            if kind == "+" and k == 0:
                continue
            if kind == "=" and self.start_values(var) == frozenset((k,)):
                continue
            for v in self.start_values(var):
                after = k if kind == "=" else v + k
                if not 0 <= after < self.sizes[var]:
                    raise ValueError(f"internal: variable {var} leaves its range "
                                     f"({v} -> {after}, size {self.sizes[var]})")
            out.append((var, "=" if kind == "=" else "+", k))
        return tuple(out)


def value_tests(var: int, allowed: frozenset[int] | set[int], size: int) -> list[Test]:
    """Tests that hold exactly for the values ``allowed`` of a variable of ``size`` values:
    none for all of them, ``==``/``>=``/``<=`` for an interval, else the exclusions."""
    if len(allowed) == size:
        return []
    lo, hi = min(allowed), max(allowed)
    if lo == hi:
        return [(var, "==", lo)]
    if len(allowed) == hi - lo + 1:
        return ([(var, ">=", lo)] if lo > 0 else []) + \
            ([(var, "<=", hi)] if hi < size - 1 else [])
    return [(var, "!=", v) for v in range(size) if v not in allowed]


def all_paths(sizes: list[int], run: Callable[[Path], T], limit: int = 20_000,
              check: Callable[[], None] | None = None) -> Iterator[T]:
    """``run`` on every path, depth first; each yields what ``run`` returned for it
    (``check``, the command's limits, before each path)."""
    choices: list[int] = []
    count = 0
    while True:
        if check is not None:
            check()
        path = Path(sizes, list(choices))
        try:
            result = run(path)
        except Infeasible:
            result = None
        else:
            count += 1
            if count > limit:
                raise TooManyPaths(f"more than {limit} control paths between two events")
            yield result
        # next combination: the last choice point with a branch left
        arity = path.arity
        taken = path.choices[:len(arity)]
        i = len(arity) - 1
        while i >= 0 and taken[i] + 1 >= arity[i]:
            i -= 1
        if i < 0:
            return
        choices = taken[:i] + [taken[i] + 1]


def chain_tests(path: Path, wanted: list) -> tuple[tuple, tuple] | None:
    """Tests on the start state for "these halted actions are idle, the last one running".

    Each item: (kind, var, value at the halt, bound, keeps its done status). A halted
    action's value at the halt is
    its start value or what the event made it; non-running ones that keep a done status are
    reset by the transition. None: contradicts what the path knows.
    """
    tests: list = []
    resets: list = []
    for kind, var, value, bound, keep in wanted:
        starts = path.start_values(var)
        vals = {s: path.value_of(var, s, value) for s in starts}
        want = [s for s, v in vals.items() if (1 <= v <= bound) == (kind == "running")]
        if not want:
            return None
        if len(want) < len(starts):
            tests += value_tests(var, set(want), path.sizes[var])
        if kind == "idle" and not keep and any(v > bound for s, v in vals.items() if s in want):
            resets.append((var, "=", 0))
    return tuple(tests), tuple(resets)


def simplify(tests: list, sizes: list[int]) -> list | None:
    """Drop tests every value passes; None if some variable has no value left."""
    allowed: dict[int, set[int]] = {}
    for var, op, k in tests:
        cur = allowed.setdefault(var, set(range(sizes[var])))
        cur &= {v for v in range(sizes[var]) if TEST_OPS[op](v, k)}
    out = []
    for var in sorted(allowed):
        if not allowed[var]:
            return None
        out += value_tests(var, allowed[var], sizes[var])
    return out
