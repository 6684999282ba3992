"""Specs against a mission: which atoms are events and which are conditions.

An atom is an event (``Name_s``, ``Name_f``, ``Name_r``, ``Name_h`` for a node of the mission,
``unknown``, ``idle``, and ``root_s``/``root_f`` where the mission has ``root_events``) or a
condition (a state atom). Any other atom is an error, with its position.
"""

from __future__ import annotations

from . import logic as L
from .errors import CompileError, did_you_mean
from .mission import ROOT_EVENTS, Mission
from .syntax.hints import formula_hint
from .syntax.ltl import parse_formula


def check_atoms(formula: L.Formula, mission: Mission, source: str | None = None) -> None:
    known = set(mission.events) | set(mission.conditions)
    for a in L.atoms(formula):
        if a.name not in known:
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


def parse_spec(text: str, mission: Mission, source: str | None = None) -> L.Formula:
    """Parse an LTL spec and check its atoms against the mission."""
    f = parse_formula(text, source)
    check_atoms(f, mission, source)
    return f
