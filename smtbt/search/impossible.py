"""Goals no tree can meet, found from the mission alone, before any search (issue 20).

Every tree of a mission shares one run of its environment in which

- each action that ``may_fail`` fails each time it is ticked (the environment's choice);
- a condition that no action model sets true (``results``, ``on_running``, ``on_failure``,
  of the action or of any ``[instances.*]`` model), that the world does not change (not
  ``volatile``, not read from ``[goal]``) and that may start false, stays false; one that no
  model sets false and that starts true (``[init]``) stays true;
- an action that requires a condition to have the value it never has fails each time.

So an event ``X_s`` of such an action never happens in that run, nor ``C_s`` (``C_f``) of a
condition that is never true (false). If the spec is false once those atoms are replaced by
their constant values (:func:`smtbt.ltl.rewrite.simplify` folds it to ``false``), it is false
on that run, and so violated by every tree: ``synth`` and ``repair`` say so at once, with the
reason, instead of searching until their limit. The analysis is sound and incomplete: it
never calls a satisfiable goal impossible, and says nothing of goals that are impossible for
other reasons.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import logic as L
from ..ltl.rewrite import simplify
from ..mission import Action, Mission


@dataclass(frozen=True)
class Impossible:
    """Why no tree can satisfy ``spec``: what never happens in the run every tree has (one
    claim per atom the verdict needs) and why."""
    spec: str
    claims: tuple[str, ...]
    reasons: tuple[str, ...]

    @property
    def text(self) -> str:
        return (f"no tree can satisfy {self.spec}: every tree has a run in which "
                f"{' and '.join(self.claims)}, because {'; '.join(self.reasons)}")

    def to_json(self) -> dict[str, object]:
        return {"spec": self.spec, "never": list(self.claims), "reasons": list(self.reasons)}


def _models(mission: Mission) -> list[Action]:
    return list(mission.actions) + [model for _, model in mission.instances]


Facts = dict[str, tuple[str, tuple[str, ...]]]   # key -> (one short fact, the keys it rests on)


def _shared_run(mission: Mission) -> tuple[dict[str, bool], dict[str, bool], Facts]:
    """The constant conditions of the shared run (name -> value), the actions that never
    succeed in it (name -> True), and why (each a fact resting on others: condition keys
    ``C``, action keys ``X_s``), to their fixpoint: an action that never succeeds applies no
    ``results``, which may make another condition constant."""
    changed = set(mission.volatile) | {c for c, _ in (mission.goal or ())}
    every = _all_sets(mission)
    constant: dict[str, bool] = {}
    failing: dict[str, bool] = {}
    facts: Facts = {}
    while True:
        sets = {lit for a in _models(mission) for lit in
                a.on_running + a.on_failure + (() if a.name in failing else a.results)}
        new_constant: dict[str, bool] = {}
        for c in mission.conditions:
            start = mission.initial_value(c)
            for value in (False, True):
                setter = (c, not value)
                if c in changed or setter in sets or (start is True) != value:
                    continue
                new_constant[c] = value
                by = sorted(set(every.get(setter, ())))
                word = str(not value).lower()
                facts[c] = (f"{c} {'starts true' if value else 'may start false'}, the world "
                            f"does not change it, and "
                            + (f"only the results of {', '.join(by)} set it {word}" if by
                               else f"no action sets it {word}"),
                            tuple(a + "_s" for a in by))
        new_failing: dict[str, bool] = {}
        by_name: dict[str, list[Action]] = {}
        for a in _models(mission):
            by_name.setdefault(a.name, []).append(a)
        for name, models in by_name.items():
            whys: list[tuple[str, tuple[str, ...]]] = []
            for a in models:
                if a.may_fail:
                    whys.append((f"{name} may fail each time it is ticked (may_fail = true)",
                                 ()))
                    continue
                blocked = next(((c, v) for c, v in a.requires
                                if c in new_constant and new_constant[c] != v), None)
                if blocked is None:
                    break
                c, v = blocked
                whys.append((f"{name} requires {'' if v else '!'}{c}", (c,)))
            else:
                new_failing[name] = True
                facts[name + "_s"] = whys[0]
        if new_constant == constant and new_failing == failing:
            return constant, failing, facts
        constant, failing = new_constant, new_failing


def _because(keys: list[str], facts: Facts) -> list[str]:
    """The facts of ``keys`` and of what they rest on, each once, the deepest first."""
    out: list[str] = []
    seen: set[str] = set()

    def visit(key: str) -> None:
        if key in seen or key not in facts:
            return
        seen.add(key)
        text, deps = facts[key]
        for d in deps:
            visit(d)
        out.append(text)
    for k in keys:
        visit(k)
    return out


def _all_sets(mission: Mission) -> dict[tuple[str, bool], list[str]]:
    sets: dict[tuple[str, bool], list[str]] = {}
    for a in _models(mission):
        for lit in a.results + a.on_running + a.on_failure:
            sets.setdefault(lit, []).append(a.name)
    return sets


def replace_atoms(f: L.Formula, values: dict[str, bool]) -> L.Formula:
    """``f`` with each atom named in ``values`` replaced by that constant."""
    if isinstance(f, L.Atom):
        return L.Const(values[f.name]) if f.name in values else f
    if isinstance(f, L.Const):
        return f
    if isinstance(f, L.Binary):
        return L.Binary(f.op, replace_atoms(f.left, values), replace_atoms(f.right, values))
    return type(f)(replace_atoms(f.arg, values))


def _false(f: L.Formula, values: dict[str, bool]) -> bool:
    return simplify(replace_atoms(f, values)) == L.FALSE


def impossible_goal(mission: Mission, formula: L.Formula | None = None) -> Impossible | None:
    """Why no tree of ``mission`` can satisfy ``formula`` (default: the mission's spec), or
    None when this analysis finds no reason (see the module doc)."""
    formula = mission.spec if formula is None else formula
    constant, failing, facts = _shared_run(mission)
    values: dict[str, bool] = {}
    claim: dict[str, tuple[str, str]] = {}      # atom -> (what never happens, its fact's key)
    for c, v in constant.items():
        values[c] = v
        values[c + ("_f" if v else "_s")] = False
        claim[c] = claim[c + ("_f" if v else "_s")] = (f"{c} is never {str(not v).lower()}", c)
    for a in failing:
        values[a + "_s"] = False
        claim[a + "_s"] = (f"{a}_s never happens", a + "_s")
    named = {a.name for a in L.atoms(formula)}
    values = {k: v for k, v in values.items() if k in named}
    if not values or not _false(formula, values):
        return None
    for atom in sorted(values):           # keep only the atoms the verdict needs
        fewer = {k: v for k, v in values.items() if k != atom}
        if _false(formula, fewer):
            values = fewer
    needed = [claim[k] for k in sorted(values)]
    return Impossible(L.to_text(formula), tuple(dict.fromkeys(c for c, _ in needed)),
                      tuple(_because([key for _, key in needed], facts)))
