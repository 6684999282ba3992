"""Specs against a mission: which atoms are events and which are conditions.

An atom is an event (``Name_s``, ``Name_f``, ``Name_r``, ``Name_h`` for a node of the mission,
``unknown``, ``idle``, and ``root_s``/``root_f`` where the mission has ``root_events``) or a
condition (a state atom). Any other atom is an error, with its position.

A data atom (``{battery} < 20``, :func:`smtbt.logic.is_data`) is a script expression over the
mission's ``[blackboard]``: it must name declared variables (or enum values) only and assign
nothing. :func:`with_data_atoms` adds a spec's data atoms to a compiled system as conditions
the engines compute from the variables after each event, or at a tick-ending event from the
values at the tick's end (``Effect.tick_end``; docs/semantics.md, reading 14).
"""

from __future__ import annotations

import re
from dataclasses import replace

from . import logic as L
from .errors import CompileError, did_you_mean
from .mission import ROOT_EVENTS, Mission
from .script import ast as A
from .script import parse_script
from .script.domains import enums
from .script.effects import CONDITION, TRUE, Effect
from .syntax.hints import formula_hint
from .syntax.ltl import parse_formula
from .system import System


def data_script(name: str) -> A.Script:
    """The parsed script of a data atom's name (it parsed when the spec did)."""
    return parse_script(L.data_script(name))


def _check_data(a: L.Atom, mission: Mission, source: str | None, infer: bool) -> None:
    """A located error where a data atom cannot be evaluated over the mission's blackboard
    (``infer``: a name it does not declare may still be inferred from a tree)."""

    def fail(message: str, at: str = "") -> CompileError:
        col = a.pos.column if a.pos else None
        if col is not None and at and at in a.name:
            col += a.name.index(at)
        return CompileError(f"data atom {a.name!r}: {message}", source=source,
                            line=a.pos.line if a.pos else None, column=col)

    if mission.blackboard is None:
        raise fail("a data atom reads the blackboard, and the mission has no [blackboard] "
                   "(declare its variables there, e.g. battery = { type = \"int\", min = 0, "
                   "max = 100 }; btcpp only)")
    script = data_script(a.name)     # one expression: in parentheses, ';' does not parse
    if A.assigns(script):
        op = re.search(r":=|\+=|-=|\*=|/=|(?<![=!<>])=(?!=)", a.name)
        raise fail("a data atom only reads the blackboard: no assignment (write == to "
                   "compare)", op.group() if op else "")
    declared = {d.name for d in mission.blackboard}
    names_enum = enums(mission.blackboard)
    for name in sorted(A.names(script)):
        key = name[1:] if name.startswith("@") else name
        d = mission.variable(key)
        if name not in names_enum and d is not None and d.type == "queue":
            raise fail(f"{name!r} is a queue variable: a data atom cannot read a SharedQueue "
                       f"(a script cannot either; not modelled)", name)
        if name not in names_enum and key not in declared and not infer:
            raise fail(f"{name!r} is not a variable of the mission's [blackboard] (declare "
                       f"it, e.g. {key} = \"bool\" or {key} = {{ type = \"int\", min = 0, "
                       f"max = 9 }}){did_you_mean(key, declared)}", name)


def check_atoms(formula: L.Formula, mission: Mission, source: str | None = None,
                infer: bool = False) -> None:
    """A located error for an atom that names nothing of the mission. ``infer``: the tree is
    not known yet (a mission file's own specs), so a data atom may name a blackboard variable
    the tree will infer; the command checks it again against the tree's mission."""
    known = set(mission.events) | set(mission.conditions)
    for a in L.atoms(formula):
        if L.is_data(a.name):
            _check_data(a, mission, source, infer)
        elif a.name not in known:
            if a.name in mission.node_names:
                hint = f" (did you mean {a.name}_s?)"
            elif a.name in ROOT_EVENTS:
                hint = " (the root's events need root_events = true in the mission)"
            else:
                hint = did_you_mean(a.name, known)
            words = formula_hint(a.name)
            raise CompileError(f"unknown atom {a.name!r}{hint}: atoms are events "
                               f"Name_s/_f/_r/_h of mission nodes, 'unknown', 'idle', or "
                               f"condition names{words}",
                               source=source, line=a.pos.line if a.pos else None,
                               column=a.pos.column if a.pos else None)


def parse_spec(text: str, mission: Mission, source: str | None = None,
               infer: bool = False) -> L.Formula:
    """Parse an LTL spec and check its atoms against the mission (``infer``: see
    :func:`check_atoms`)."""
    f = parse_formula(text, source)
    check_atoms(f, mission, source, infer)
    return f


def refuse_data(formula: L.Formula, what: str, source: str | None = None) -> None:
    """A refusal where ``what`` cannot read a spec's data atoms (yet), naming the atom, at
    its line and column in the spec text ``source`` where the caller gives one."""
    for a in L.atoms(formula):
        if L.is_data(a.name):
            raise CompileError(f"{what} does not read data atoms ({a.name}) yet: check the "
                               f"spec with smtbt check", source=source,
                               line=a.pos.line if a.pos and source else None,
                               column=a.pos.column if a.pos and source else None)


def with_data_atoms(system: System, formula: L.Formula) -> System:
    """``system`` with the data atoms of ``formula`` as derived conditions (``System.derived``),
    or ``system`` itself when the formula has none (cached on the system per set of atoms).

    A data atom holds after an event iff the ScriptCondition of its expression would return
    SUCCESS on the blackboard then: an error (a failed cast, an unset entry) makes it false
    (docs/semantics.md, reading 14). Its Effect is that one step, wanting ``true``."""
    have = set(system.conditions)
    new = tuple(sorted({a.name for a in L.atoms(formula) if L.is_data(a.name)} - have))
    if not new:
        return system
    cache = system.memo.table("data_atoms")
    got = cache.get(new)
    if got is not None:
        return got
    mission = system.mission
    if mission.blackboard is None:
        raise CompileError(f"data atom {new[0]!r}: the mission has no [blackboard]")
    decl = {d.name: d for d in mission.blackboard}
    index = {v.name: i for i, v in enumerate(system.variables)}
    names_enum = tuple(sorted(enums(mission.blackboard).items()))
    derived = []
    for name in new:
        script = data_script(name)
        used = []
        for n in sorted(A.names(script)):
            key = n[1:] if n.startswith("@") else n
            if n in dict(names_enum) and key not in decl:
                continue
            if key not in decl or key not in index:
                raise CompileError(f"data atom {name!r}: {key!r} is not a variable of the "
                                   f"mission's [blackboard]")
            used.append(key)
        derived.append((name, Effect(((CONDITION, script, TRUE),),
                                     tuple((n, index[n], decl[n]) for n in dict.fromkeys(used)),
                                     names_enum)))
    got = cache[new] = replace(system, conditions=system.conditions + new,
                               init=system.init + (False,) * len(new),
                               derived=system.derived + tuple(derived))
    return got
