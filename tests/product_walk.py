"""The exhaustive walk of a system's product with the automaton of a negated spec: the tests
that hold an abstraction of the product to it (test_cartesian, test_relational) read every
step of it. The concrete stepper of smtbt.explore, lazy: a condition the tree has not chosen
may be either value."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

from smtbt.compiler import compile_system
from smtbt.explore import stepper
from smtbt.syntax.btcpp_xml import parse_xml

NAV2 = Path(__file__).resolve().parent / "corpus" / "nav2"

Position = tuple[tuple, int]     # (the stepper's state, the automaton state; aut.size first)


def nav2_system(mission, tree: str):
    """The compiled system of nav2's shipped tree ``tree`` (tests/corpus/nav2) under
    ``mission``."""
    path = NAV2 / f"{tree}.xml"
    return compile_system(mission, parse_xml(path.read_text(), str(path), mission), str(path))


def product_steps(system, enc, aut) -> Iterator[tuple[Position | None, Position, bool]]:
    """``(before, after, new)`` for every step of the product, the initial positions first
    (``before`` None), each step once; ``new``: ``after`` was not reached before."""
    st = stepper(system, frozenset())
    sh, pre = len(system.conditions), aut.size

    def label(r: int, s: tuple) -> bool:
        ev = system.events[s[3]] if s[3] < len(system.events) else None
        for x, want in [(x, True) for x in aut.pos[r]] + [(x, False) for x in aut.neg[r]]:
            if x in enc.cond_index:
                i = enc.cond_index[x]
                if not (s[1] >> sh) >> i & 1 and bool(s[1] >> i & 1) != want:
                    return False
            elif (x == ev) != want:
                return False
        return True

    work = [(s, pre) for s in st.initial()]
    seen = set(work)
    for p in list(work):
        yield None, p, True
    while work:
        s, q = work.pop()
        for _, t in st.successors(s):
            for r in (aut.initial if q == pre else aut.succ[q]):
                if not label(r, t):
                    continue
                new = (t, r) not in seen
                if new:
                    seen.add((t, r))
                    work.append((t, r))
                yield (s, q), (t, r), new
