"""What every run of every tree of the search keeps constant, for the cover rule (issue 21,
item 5): conditions nothing can change, actions whose requirement they block, and the case
split on the constant conditions whose initial value is free.

In the search's trees every leaf is one of the mission's (``mission_leaves``): a condition
changes only by an action's literals (``results`` on success, ``on_running`` while running,
``on_failure`` on failure; under the paper semantics a failure or a run also clears the
positive results, ``Semantics.resets_results``) or, between ticks, by the environment
(``volatile``, ``[goal]``); a halt sets nothing. An action emits ``X_s`` and ``X_r`` only when
its requirement holds (docs/semantics.md, btcpp reading 4; the paper's section 4.1). Hence, to
the least fixpoint, in every run of every tree:

* a condition that the world does not change, whose initial value is fixed to ``v``, and that
  no action able to apply the literal ``!v`` can apply it (an action is able unless it is
  blocked, below, for ``results`` and ``on_running``; ``on_failure`` always) stays ``v``;
* an action that requires a literal a constant condition contradicts is *blocked*: its
  ``X_s`` and ``X_r`` never happen.

(By induction on the first position where a constant changes or a blocked action succeeds or
runs: either needs the other to have happened before.) So in the spec ``X_s``, ``X_r`` of a
blocked action, ``C_s`` of a condition constant false, ``C_f`` of one constant true, and ``C``
itself are constants, and the simplified spec is what every tree must satisfy.

*Case split*: a condition that the world does not change and that no action writes, but whose
initial value is free (alarm's ``Alarm``), keeps whichever value a run starts with. A tree
satisfies the spec only if it does so on the runs that start with each value, that is under
the mission with that initial value fixed; so the nodes each case requires are all required
(:func:`smtbt.search.prune.required_nodes` takes their union). Alarm: with ``Alarm`` true
``DoTaskB`` (which requires ``!Alarm``) is blocked and ``F (DoTaskA_s | DoTaskB_s)`` needs
``DoTaskA`` and its achiever ``GotoA``; with ``Alarm`` false, ``DoTaskB`` and ``GotoB``; with
``F (Alarm_s | Alarm_f)``, five leaves, where the rule without the split knew of three.
"""

from __future__ import annotations

import dataclasses
import itertools

from .. import logic as L
from ..ltl.rewrite import simplify
from ..mission import Mission
from .impossible import replace_atoms

MAX_SPLIT = 6            # at most 2**6 cases; beyond, no split (the rule is merely weaker)


def applies(mission: Mission) -> bool:
    """Whether the mission's conditions change only as the module doc says: no per-instance
    action or condition models, no blackboard (whose scripts may write conditions' ports)."""
    return not (mission.instances or mission.condition_instances or mission.blackboard)


def changed_by_world(mission: Mission) -> set[str]:
    """The conditions the world changes between ticks (volatile ones, ``[goal]``'s)."""
    return set(mission.volatile) | {c for c, _ in (mission.goal or ())}


def applied(mission: Mission, blocked: set[str]) -> set[tuple[str, bool]]:
    """The literals some run may apply, when the ``blocked`` actions never succeed nor run."""
    out: set[tuple[str, bool]] = set()
    resets = mission.rules.resets_results
    for a in mission.actions:
        out.update(a.on_failure)
        if a.name not in blocked:
            out.update(a.results)
            out.update(a.on_running)
        if resets:
            out.update((c, False) for c, v in a.results if v)
    return out


def constants(mission: Mission) -> tuple[dict[str, bool], frozenset[str]]:
    """The conditions constant in every run (name -> value) and the blocked actions, to the
    least fixpoint (see the module doc)."""
    world = changed_by_world(mission)
    blocked: set[str] = set()
    while True:
        sets = applied(mission, blocked)
        const: dict[str, bool] = {}
        for c in mission.conditions:
            v = mission.initial_value(c)
            if c not in world and v is not None and (c, not v) not in sets:
                const[c] = v
        new = {a.name for a in mission.actions
               if any(c in const and const[c] != v for c, v in a.requires)}
        if new == blocked:
            return const, frozenset(blocked)
        blocked = new


def specialise(formula: L.Formula, mission: Mission) -> L.Formula:
    """``formula`` with the atoms that are constant in every run of ``mission`` replaced by
    their value, simplified (:func:`smtbt.ltl.rewrite.simplify`, negation normal form)."""
    const, blocked = constants(mission)
    values: dict[str, bool] = {}
    for a in blocked:
        values[a + "_s"] = values[a + "_r"] = False
    for c, v in const.items():
        values[c] = v
        values[c + ("_f" if v else "_s")] = False
    named = {a.name for a in L.atoms(formula)}
    if not named & set(values):
        return formula
    return simplify(replace_atoms(formula, values))


def split_conditions(mission: Mission) -> tuple[str, ...]:
    """The conditions whose initial value is free and that nothing changes: each run keeps
    the value it starts with (empty when more than :data:`MAX_SPLIT`)."""
    world = changed_by_world(mission)
    written = {c for a in mission.actions for c, _ in a.results + a.on_running + a.on_failure}
    free = tuple(c for c in mission.conditions
                 if mission.initial_value(c) is None and c not in world and c not in written)
    return free if len(free) <= MAX_SPLIT else ()


def cases(mission: Mission) -> list[Mission]:
    """The mission once per initial value of its :func:`split_conditions` (itself alone when
    there are none): every run of a tree is a run under one of them."""
    split = split_conditions(mission)
    if not split:
        return [mission]
    return [dataclasses.replace(mission, init=mission.init + tuple(zip(split, bits)),
                                _by_name={})
            for bits in itertools.product((False, True), repeat=len(split))]

