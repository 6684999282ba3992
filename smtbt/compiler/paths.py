"""Paths through straight-line control code over finite-domain variables.

The BT.CPP compiler runs a node's rule (Python code written in the primitives of
:class:`smtbt.nodes.base.Ctx`) on every path its tests allow, by re-execution: each test that
the values known so far do not decide is a choice point, and the runs enumerate the choices
depth first (as stateless model checkers do). A path keeps, per variable, the start values the
path's tests allowed, as an interval set (:mod:`.intervals`), and the variable's value now, a
constant or the start value plus an offset. Its guard and its updates are read off at the end.

Every test is a comparison with a constant, so a path costs the same whatever the range of a
counter (``RecoveryNode number_of_retries="99999999"`` is one interval, not 10^8 values); only
:meth:`Path.get`, a rule reading a concrete value (a child index), forks per value.
"""

from __future__ import annotations

from typing import Callable, Iterator, TypeVar

from ..system import TEST_OPS, Test, Update
from . import intervals as I
from .intervals import Intervals

T = TypeVar("T")

Value = tuple[str, int]       # ("=", c): the constant c; ("+", d): the start value plus d

_UNCHANGED: Value = ("+", 0)  # a variable the path has not changed

EXCLUSIONS = 64               # value_tests: up to this many excluded values, one "!=" each


class Infeasible(Exception):
    """The path's tests contradict each other (never raised to callers)."""


class TooManyPaths(Exception):
    """More control paths between two events than the limit."""


class Path:
    """One run of the code: the choices made, and what the path knows of the variables."""

    def __init__(self, sizes: list[int], choices: list[int],
                 fulls: list[Intervals] | None = None) -> None:
        self.sizes = sizes
        self.fulls = fulls if fulls is not None else [I.full(n) for n in sizes]
        self.choices = choices
        self.arity: list[int] = []
        self.pos = 0
        self.possible: dict[int, Intervals] = {}
        self.now: dict[int, Value] = {}
        self.steps: list[tuple[str, object, str]] = []     # script steps taken, in order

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
    def start_values(self, var: int) -> Intervals:
        """The start values of ``var`` this path allows."""
        got = self.possible.get(var)
        return got if got is not None else self.fulls[var]

    def test(self, var: int, op: str, value: int, now: Value | None = None) -> bool:
        """``var op value`` (``var`` as it is now, or as ``now`` says); forks if undecided."""
        kind, k = now if now is not None else self.now.get(var, _UNCHANGED)
        if kind == "=":
            return True if not self.start_values(var) else TEST_OPS[op](k, value)
        starts = self.possible.get(var)
        if starts is None:
            starts = self.fulls[var]
        elif not starts:
            return True
        yes = I.restrict(starts, op, value - k)
        if yes == starts:
            return True
        if not yes:
            return False
        taken = self.fork(2) == 0
        self.possible[var] = yes if taken else I.minus(starts, yes)
        return taken

    def get(self, var: int) -> int:
        """The value of ``var`` now: one branch per value the path allows."""
        kind, k = self.now.get(var, ("+", 0))
        starts = self.start_values(var)
        if kind == "=":
            return k
        n = I.count(starts)
        if n == 1:
            return starts[0][0] + k
        x = I.nth(starts, self.fork(n))
        self.possible[var] = I.point(x)
        return x + k

    def known(self, var: int) -> int | None:
        """The value of ``var`` now if the path has decided it (no fork), else None."""
        kind, k = self.now.get(var, _UNCHANGED)
        if kind == "=":
            return k
        starts = self.start_values(var)
        return starts[0][0] + k if I.count(starts) == 1 else None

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
            d = k + delta
            keep = I.clip(self.start_values(var), -d, self.sizes[var] - 1 - d)
            if not keep:
                raise Infeasible
            self.possible[var] = keep

    # -- script steps (expression values: smtbt.script.effects) ---------------------------
    def script_step(self, kind: str, payload: object, outcomes: tuple[str, ...]) -> str:
        """A script node's outcome, a choice among ``outcomes`` that enumerates no value: the
        step joins the path's steps, whose guard and updates are expressions over the start
        state (an outcome no start state has is a transition no state takes)."""
        outcome = outcomes[self.fork(len(outcomes))]
        self.steps.append((kind, payload, outcome))
        return outcome

    def script_steps(self) -> tuple:
        """The script steps the path took, in order."""
        return tuple(self.steps)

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
            starts = self.start_values(var)
            if kind == "=" and starts == I.point(k):
                continue
            if starts:
                lo, hi = (k, k) if kind == "=" else (starts[0][0] + k, starts[-1][1] + k)
                if lo < 0 or hi >= self.sizes[var]:
                    bad = lo if lo < 0 else hi
                    raise ValueError(f"internal: variable {var} leaves its range "
                                     f"(-> {bad}, size {self.sizes[var]})")
            out.append((var, "=" if kind == "=" else "+", k))
        return tuple(out)


def value_tests(var: int, allowed: Intervals, size: int) -> list[Test]:
    """Tests that hold exactly for the values ``allowed`` of a variable of ``size`` values:
    none for all of them, ``==``/``>=``/``<=`` for an interval, else the exclusions (``!=``
    each value left out; beyond :data:`EXCLUSIONS` of them, the bounds and the holes)."""
    n = I.count(allowed)
    if n == size:
        return []
    lo, hi = allowed[0][0], allowed[-1][1]
    if lo == hi:
        return [(var, "==", lo)]
    if n == hi - lo + 1:
        return ([(var, ">=", lo)] if lo > 0 else []) + \
            ([(var, "<=", hi)] if hi < size - 1 else [])
    if size - n <= EXCLUSIONS:
        return [(var, "!=", v) for v in I.values(I.minus(I.full(size), allowed))]
    # a counter's range with a few holes (each "!=" test makes one): bounds and holes
    return ([(var, ">=", lo)] if lo > 0 else []) + \
        ([(var, "<=", hi)] if hi < size - 1 else []) + \
        [(var, "!=", v) for v in I.values(I.minus(((lo, hi),), allowed))]


def chain_tests(path: Path, wanted: list) -> tuple[tuple, tuple] | None:
    """Tests on the start state for "these halted actions are idle, the last one running".

    Each item: (kind, var, value at the halt, bound, keeps its done status). A halted
    action's value at the halt is its start value or what the event made it; non-running
    ones that keep a done status are reset by the transition. None: contradicts what the
    path knows.
    """
    tests: list = []
    resets: list = []
    for kind, var, (how, k), bound, keep in wanted:
        starts = path.start_values(var)
        if how == "=":
            want = starts if (1 <= k <= bound) == (kind == "running") else I.EMPTY
            over = k > bound
        else:
            running = I.clip(starts, 1 - k, bound - k)
            want = running if kind == "running" else I.minus(starts, running)
            over = bool(I.restrict(want, ">", bound - k))
        if not want:
            return None
        if want != starts:
            tests += value_tests(var, want, path.sizes[var])
        if kind == "idle" and not keep and over:
            resets.append((var, "=", 0))
    return tuple(tests), tuple(resets)


def simplify(tests: list, sizes: list[int]) -> list | None:
    """Drop tests every value passes; None if some variable has no value left."""
    allowed: dict[int, Intervals] = {}
    for var, op, k in tests:
        allowed[var] = I.restrict(allowed.get(var, I.full(sizes[var])), op, k)
    out = []
    for var in sorted(allowed):
        if not allowed[var]:
            return None
        out += value_tests(var, allowed[var], sizes[var])
    return out


def all_paths(sizes: list[int], run: Callable[[Path], T], limit: int = 20_000,
              check: Callable[[], None] | None = None) -> Iterator[T]:
    """``run`` on every path, depth first; each yields what ``run`` returned for it.
    ``check`` is called before each path (the command's limits: it raises to stop)."""
    choices: list[int] = []
    count = 0
    fulls = [I.full(n) for n in sizes]
    while True:
        if check is not None:
            check()
        path = Path(sizes, list(choices), fulls)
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
