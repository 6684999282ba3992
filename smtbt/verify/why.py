"""Why a counterexample violates a spec: the failing conjunct, its failing part, and where.

Judged by the independent evaluator of :mod:`.lasso` (truth of every subformula at every
position of the lasso), never by an engine. The conjunct is the first top-level conjunct that
is false at the first position; the explanation then follows the formula down to the smallest
part that fails and the positions that witness it:

* ``G p`` fails at the first position where ``p`` is false (then why ``p`` fails there);
* ``F p``: ``p`` never holds, neither in the prefix nor in the loop;
* ``a -> b`` fails where ``a`` holds and ``b`` fails (then why ``b`` fails);
* ``G (a -> F b)``: the ``a`` that is never answered, and ``b`` never holding after it;
* ``a U b``: where ``a`` stops holding before ``b`` came, or ``b`` never holding.

Positions are numbered from 1 along the run (prefix, then loop), one event each; ``positions``
keeps those numbers (``--json``), and the sentence says them in words, with the event and its
tick as the counterexample prints them: "at the 4th event (Place_s in tick 1)", "in the loop,
events 4 to 7 (ticks 1 to 2), which repeats forever".
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import logic as L
from .lasso import successors, truth
from .result import Lasso


@dataclass(frozen=True)
class Why:
    conjunct: L.Formula
    subformula: L.Formula
    positions: tuple[int, ...]        # 1-based positions of the lasso that witness it
    text: str                         # one sentence

    def to_json(self) -> dict:
        return {"conjunct": L.to_text(self.conjunct), "subformula": L.to_text(self.subformula),
                "positions": list(self.positions), "text": self.text}


def conjuncts(f: L.Formula) -> list[L.Formula]:
    if isinstance(f, L.Binary) and f.op == "&":
        return conjuncts(f.left) + conjuncts(f.right)
    return [f]


def why(formula: L.Formula, lasso: Lasso) -> Why | None:
    """The explanation of a violation, or None if ``lasso`` satisfies ``formula``."""
    table = truth(lasso)
    if table(formula)[0]:
        return None
    nxt = successors(lasso)
    loop = len(lasso.prefix)
    conjunct = next(c for c in conjuncts(formula) if not table(c)[0])
    words = Words(lasso)
    sub, positions, text = _explain(conjunct, 0, table, nxt, loop, words)
    return Why(conjunct, sub, tuple(p + 1 for p in positions),
               f"{L.to_text(conjunct)} fails: {text}")


ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
            "ninth", "tenth")


def ordinal(n: int) -> str:
    """``first`` ... ``tenth``, then ``11th``, ``21st``, ``22nd``, ``103rd``."""
    if n <= len(ORDINALS):
        return ORDINALS[n - 1]
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


class Words:
    """A lasso's positions in words: the event and the tick of each, as the counterexample
    prints them (one tick a line, counted from 1)."""

    def __init__(self, lasso: Lasso) -> None:
        self.steps = lasso.prefix + lasso.loop
        self.ticks, tick = [], 1
        for step in self.steps:
            self.ticks.append(tick)
            tick += step.ends_tick

    def at(self, i: int, about: str = "") -> str:
        """Position ``i`` (0-based): "the 4th event (Place_s in tick 1)"; "(in tick 1)" where
        the sentence is ``about`` that event."""
        event = self.steps[i].event
        return (f"the {ordinal(i + 1)} event ({'' if about == event else event + ' '}in tick "
                f"{self.ticks[i]})")

    def span(self, i: int, j: int) -> str:
        """Positions ``i`` to ``j`` (0-based, inclusive): "events 4 to 7 (ticks 1 to 2)", or
        :meth:`at` for one."""
        if i == j:
            return self.at(i)
        a, b = self.ticks[i], self.ticks[j]
        return f"events {i + 1} to {j + 1} ({f'tick {a}' if a == b else f'ticks {a} to {b}'})"

    def first(self, n: int) -> str:
        """The first ``n`` positions: "the first 3 events (ticks 1 to 2)"."""
        if n == 1:
            return self.at(0)
        a, b = self.ticks[0], self.ticks[n - 1]
        return f"the first {n} events ({f'tick {a}' if a == b else f'ticks {a} to {b}'})"


def _reach(i: int, nxt: list[int]) -> list[int]:
    """The positions from ``i`` on, each once, in the order the run visits them."""
    out, seen = [], set()
    while i not in seen:
        seen.add(i)
        out.append(i)
        i = nxt[i]
    return out


def _t(f: L.Formula) -> str:
    return L.to_text(f)


def _explain(f: L.Formula, i: int, table, nxt: list[int], loop: int, w: Words
             ) -> tuple[L.Formula, list[int], str]:
    """(smallest failing part, witness positions (0-based), sentence) of ``f`` false at ``i``."""
    if L.is_propositional(f) and not _implication(f):
        return f, [i], f"{_t(f)} is false at {w.at(i)}"
    if isinstance(f, L.Globally):
        j = next(k for k in _reach(i, nxt) if not table(f.arg)[k])
        if isinstance(f.arg, L.Finally):          # G F p: p stops recurring
            n = len(nxt)
            return f, list(range(loop, n)), (f"{_t(f.arg.arg)} never holds in the loop, "
                                             f"{w.span(loop, n - 1)}, which repeats "
                                             f"forever")
        if isinstance(f.arg, L.Not) and isinstance(f.arg.arg, L.Atom):
            return f, [j], f"{_t(f.arg.arg)} holds at {w.at(j, _t(f.arg.arg))}"
        if L.is_propositional(f.arg) and not _implication(f.arg):
            return f, [j], f"{_t(f.arg)} is false at {w.at(j)}"
        sub, pos, text = _explain(f.arg, j, table, nxt, loop, w)
        return sub, _merge([j], pos), text
    if isinstance(f, L.Finally):
        if i == 0:
            n = len(nxt)
            where = (f"not in {w.first(loop)}, nor in the loop after "
                     f"{'it' if loop == 1 else 'them'}, {w.span(loop, n - 1)}, which repeats "
                     f"forever" if loop else
                     f"the run repeats {w.span(0, n - 1)} forever")
            return f, [], f"{_t(f.arg)} never holds: {where}"
        return f, [], f"{_t(f.arg)} never holds from {w.at(i)} on"
    if isinstance(f, L.Next):
        sub, pos, text = _explain(f.arg, nxt[i], table, nxt, loop, w)
        return sub, pos, text
    if isinstance(f, L.Not) and isinstance(f.arg, L.Finally):   # ! F a: a happens
        j = next(k for k in _reach(i, nxt) if table(f.arg.arg)[k])
        return f, [j], f"{_t(f.arg.arg)} holds at {w.at(j, _t(f.arg.arg))}"
    if isinstance(f, L.Binary):
        if f.op == "&":
            side = f.left if not table(f.left)[i] else f.right
            return _explain(side, i, table, nxt, loop, w)
        if f.op == "->":
            lead = (f"{_t(f.left)} holds at {w.at(i, _t(f.left))}" if L.is_propositional(f.left)
                    else f"{_t(f.left)} holds")
            if L.is_propositional(f.right):
                return f, [i], f"{lead} and {_t(f.right)} does not"
            sub, pos, text = _explain(f.right, i, table, nxt, loop, w)
            return sub, _merge([i], pos), f"{lead} and {text}"
        if f.op in ("U", "W"):
            run = _reach(i, nxt)
            for k in run:
                if table(f.right)[k]:
                    break
                if not table(f.left)[k]:
                    return f, [k], (f"{_t(f.left)} stops holding at {w.at(k)} before "
                                    f"{_t(f.right)} holds")
            return f, [], f"{_t(f.right)} never holds from {w.at(i)} on"
        if f.op == "R":
            k = next(k for k in _reach(i, nxt) if not table(f.right)[k])
            return f, [k], (f"{_t(f.right)} is false at {w.at(k)} before {_t(f.left)} "
                            f"released it")
    return f, [i], f"{_t(f)} is false at {w.at(i)}"


def _implication(f: L.Formula) -> bool:
    return isinstance(f, L.Binary) and f.op == "->"


def _merge(a: list[int], b: list[int]) -> list[int]:
    out = list(a)
    out += [x for x in b if x not in out]
    return out
