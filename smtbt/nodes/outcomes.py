"""What a node may return, derived from its rules: an abstract run over its children's outcomes.

The facts synthesis prunes with ("this Fallback never fails", "this Inverter never runs") are
not named per kind: :func:`may_return` runs the node's own ``enter``/``resume`` (or ``leaf``)
rule with children that may return any status of a given set, from every state of the node's
variables reachable that way (across ticks, halts and resets included), and collects what the
rule returns. The environment's choices (``Ctx.choose``) and ``child_was_idle`` take both
values. A child is abstract: stateless, any status of its set at every tick, so the answer
over-approximates every tree with such children (sound for "never").

A tick that comes back to the same configuration (the same variables, about to tick the same
child: RetryUntilSuccessful with num_attempts=-1 over a child that fails at once) is not
followed further; its outcome is taken as unknown, any status.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable, NoReturn

from .base import FAILURE, RUNNING, SKIPPED, SUCCESS, NodeType, Return, Tick, Var

ANY = frozenset({SUCCESS, FAILURE, RUNNING})
_OPS: dict[str, Callable[[int, int], bool]] = {
    "==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


class _Thrown(Exception):
    """A rule's ``throw``: this path of the tick ends the run."""


class _Abstract:
    """The Ctx primitives over one state, with the choices of one path (a prefix replayed,
    False after it; :func:`_paths` tries the other values)."""

    def __init__(self, params: dict, kids: tuple[frozenset[str], ...], state: dict[str, int],
                 prefix: tuple[bool, ...]):
        self.children = len(kids)
        self.child_can_skip_any = any(SKIPPED in k for k in kids)
        self._params, self._kids, self.state = params, kids, dict(state)
        self._prefix, self.made = prefix, []

    def param(self, name: str) -> object:
        return self._params[name]

    def test(self, var: str, op: str, value: int) -> bool:
        return _OPS[op](self.state[var], value)

    def get(self, var: str) -> int:
        return self.state[var]

    def known(self, var: str) -> int | None:
        return self.state[var]

    def set(self, var: str, value: int) -> None:
        self.state[var] = value

    def add(self, var: str, delta: int) -> None:
        self.state[var] += delta

    def choose(self, what: str) -> bool:
        k = len(self.made)
        v = self._prefix[k] if k < len(self._prefix) else False
        self.made.append(v)
        return v

    def child_was_idle(self, i: int) -> bool:
        return self.choose(f"child {i} was idle")

    def script(self, kind: str, which: int | str | None = None) -> bool:
        # an error returns nothing: not collected; a condition, a Switch's case or a count's
        # test: either
        return self.choose("script holds") if kind in ("condition", "match", "updated",
                                                        "pop") or \
            which == "more" else True

    def child_can_skip(self, i: int) -> bool:
        return SKIPPED in self._kids[i]

    def unreachable(self, why: str) -> NoReturn:
        # this analysis visits exactly the node's reachable configurations: a rule that calls
        # a reached one unreachable is wrong (the compiler would drop real runs)
        raise AssertionError(f"internal: a reachable configuration declared unreachable: "
                             f"{why} ({self.state})")

    def throw(self, event: str) -> NoReturn:
        # the tree stops: the tick returns nothing (not collected)
        raise _Thrown(event)

    def halt_child(self, i: int) -> None:          # abstract children keep no state
        pass

    def reset_children(self) -> None:
        pass

    def reset_child_status(self, i: int) -> None:
        pass


def _paths(call: Callable[[_Abstract], object], make: Callable[[tuple], _Abstract]):
    """(result, state after) of ``call`` on every path of its choices."""
    stack: list[tuple[bool, ...]] = [()]
    while stack:
        prefix = stack.pop()
        ctx = make(prefix)
        try:
            result = call(ctx)
        except _Thrown:
            pass
        else:
            yield result, ctx.state
        for k in range(len(prefix), len(ctx.made)):
            stack.append(tuple(ctx.made[:k]) + (True,))


def _key(state: dict[str, int]) -> tuple:
    return tuple(sorted(state.items()))


def _one_tick(ntype: NodeType, params: dict, kids: tuple[frozenset[str], ...],
              state: dict[str, int]) -> tuple[set[str], list[dict[str, int]]]:
    """What one tick from ``state`` may return, and the states it may end in."""
    make = lambda st: lambda prefix: _Abstract(params, kids, st, prefix)  # noqa: E731
    returned: set[str] = set()
    ends: list[dict[str, int]] = []
    if ntype.leaf is not None:
        for status, after in _paths(ntype.leaf, make(state)):
            returned.add(status)                                    # type: ignore[arg-type]
            ends.append(after)
        return returned, ends
    assert ntype.enter is not None and ntype.resume is not None, ntype.name
    # (action, state, configurations seen on the way)
    work: list[tuple[object, dict[str, int], frozenset]] = [
        (a, st, frozenset()) for a, st in _paths(ntype.enter, make(state))]
    while work:
        action, st, seen = work.pop()
        if isinstance(action, Return):
            returned.add(action.status)
            ends.append(st)
            continue
        assert isinstance(action, Tick), action
        for var, op, value in ntype.ticking(len(kids), action.child):
            if not _OPS[op](st[var], value):    # the compiler assumes it at the leaves below
                raise AssertionError(f"internal: {ntype.name} ticks child {action.child} "
                                     f"with not {var} {op} {value} ({st})")
        here = (action.child, _key(st))
        if here in seen:                         # a loop within the tick: not followed
            returned |= ANY
            continue
        for status in sorted(kids[action.child]):
            resume = lambda c, i=action.child, s=status: ntype.resume(c, i, s)  # noqa: E731
            for a, after in _paths(resume, make(st)):
                work.append((a, after, seen | {here}))
    return returned, ends


def _between_ticks(state: dict[str, int], variables: list[Var]) -> list[dict[str, int]]:
    """The states a node may be in at its next tick: halted or reset by its parent (its
    variables back at their initial values, but the kept ones), a new goal or path."""
    halted = {v.name: (state[v.name] if v.kept_on_halt else v.init) for v in variables}
    reset = {v.name: (v.init if v.status else state[v.name]) for v in variables}
    news = dict(state)
    for v in variables:
        if v.goal or v.path:
            news[v.name] = 1
    return [halted, reset, news]


@lru_cache(maxsize=4096)
def _may_return(ntype: NodeType, params: tuple, kids: tuple[frozenset[str], ...]) -> frozenset:
    p = dict(params)
    variables = ntype.variables(len(kids), p, [SKIPPED in k for k in kids])
    init = {v.name: v.init for v in variables}
    seen = {_key(init)}
    todo = [init]
    returned: set[str] = set()
    while todo:
        state = todo.pop()
        out, ends = _one_tick(ntype, p, kids, state)
        returned |= out
        for end in ends:
            for nxt in [end] + _between_ticks(end, variables):
                if _key(nxt) not in seen:
                    seen.add(_key(nxt))
                    todo.append(nxt)
    return frozenset(returned)


def may_return(ntype: NodeType, params: dict, kids: tuple[frozenset[str], ...]) -> frozenset:
    """Every status a node of ``ntype`` with ports ``params`` may return when child ``i``
    may return the statuses of ``kids[i]`` (SUCCESS, FAILURE, RUNNING, SKIPPED)."""
    return _may_return(ntype, tuple(sorted(params.items())), tuple(kids))
