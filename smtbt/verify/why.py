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

Positions are numbered from 1 along the run (prefix, then loop); the sentence also names the
tick of each position, as the counterexample is printed one tick per line.
"""

from __future__ import annotations

import re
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
    sub, positions, text = _explain(conjunct, 0, table, nxt, loop)
    steps = lasso.prefix + lasso.loop
    ticks, tick = [], 1                       # the tick of each position, as printed
    for step in steps:
        ticks.append(tick)
        tick += step.ends_tick
    text = re.sub(r"position (\d+)(?!-)", lambda m: f"position {m.group(1)} (tick "
                  f"{ticks[int(m.group(1)) - 1]})", text)
    return Why(conjunct, sub, tuple(p + 1 for p in positions),
               f"{L.to_text(conjunct)} fails: {text}")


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


def _explain(f: L.Formula, i: int, table, nxt: list[int], loop: int
             ) -> tuple[L.Formula, list[int], str]:
    """(smallest failing part, witness positions (0-based), sentence) of ``f`` false at ``i``."""
    if L.is_propositional(f) and not _implication(f):
        return f, [i], f"{_t(f)} is false at position {i + 1}"
    if isinstance(f, L.Globally):
        j = next(k for k in _reach(i, nxt) if not table(f.arg)[k])
        if isinstance(f.arg, L.Finally):          # G F p: p stops recurring
            n = len(nxt)
            return f, list(range(loop, n)), (f"{_t(f.arg.arg)} never holds in the loop "
                                             f"(positions {loop + 1}-{n}), which repeats "
                                             f"forever")
        if isinstance(f.arg, L.Not) and isinstance(f.arg.arg, L.Atom):
            return f, [j], f"{_t(f.arg.arg)} holds at position {j + 1}"
        if L.is_propositional(f.arg) and not _implication(f.arg):
            return f, [j], f"{_t(f.arg)} is false at position {j + 1}"
        sub, pos, text = _explain(f.arg, j, table, nxt, loop)
        return sub, _merge([j], pos), text
    if isinstance(f, L.Finally):
        if i == 0:
            where = (f"not in the prefix (positions 1-{loop}), not in the loop" if loop
                     else "not in the loop")
            return f, [], f"{_t(f.arg)} never holds: {where}"
        return f, [], f"{_t(f.arg)} never holds from position {i + 1} on"
    if isinstance(f, L.Next):
        sub, pos, text = _explain(f.arg, nxt[i], table, nxt, loop)
        return sub, pos, text
    if isinstance(f, L.Not) and isinstance(f.arg, L.Finally):   # ! F a: a happens
        j = next(k for k in _reach(i, nxt) if table(f.arg.arg)[k])
        return f, [j], f"{_t(f.arg.arg)} holds at position {j + 1}"
    if isinstance(f, L.Binary):
        if f.op == "&":
            side = f.left if not table(f.left)[i] else f.right
            return _explain(side, i, table, nxt, loop)
        if f.op == "->":
            lead = (f"{_t(f.left)} holds at position {i + 1}" if L.is_propositional(f.left)
                    else f"{_t(f.left)} holds")
            if L.is_propositional(f.right):
                return f, [i], f"{lead} and {_t(f.right)} does not"
            sub, pos, text = _explain(f.right, i, table, nxt, loop)
            return sub, _merge([i], pos), f"{lead} and {text}"
        if f.op in ("U", "W"):
            run = _reach(i, nxt)
            for k in run:
                if table(f.right)[k]:
                    break
                if not table(f.left)[k]:
                    return f, [k], (f"{_t(f.left)} stops holding at position {k + 1} before "
                                    f"{_t(f.right)} holds")
            return f, [], f"{_t(f.right)} never holds from position {i + 1} on"
        if f.op == "R":
            k = next(k for k in _reach(i, nxt) if not table(f.right)[k])
            return f, [k], (f"{_t(f.right)} is false at position {k + 1} before {_t(f.left)} "
                            f"released it")
    return f, [i], f"{_t(f)} is false at position {i + 1}"


def _implication(f: L.Formula) -> bool:
    return isinstance(f, L.Binary) and f.op == "->"


def _merge(a: list[int], b: list[int]) -> list[int]:
    out = list(a)
    out += [x for x in b if x not in out]
    return out
