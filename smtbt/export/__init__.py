"""Exporters: pure functions from a compiled :class:`~smtbt.system.System` (and a spec) to text.

Formats are chosen by name from :data:`EXPORTERS` (module paths, imported lazily); each module
defines ``export(system, formula) -> str``. An unknown format gets an error listing the valid ones.
"""

from __future__ import annotations

import importlib

from .. import logic as L
from ..errors import SmtbtError
from ..spec import refuse_data
from ..system import ACTION, CONDITION, HOLE, Location, System

__all__ = ["DATA", "EXPORTERS", "SCRIPTED", "TABULATED", "export", "leaf_locations",
           "refuse_port_models", "refuse_scripts"]

EXPORTERS: dict[str, str] = {
    "promela": "smtbt.export.promela",
    "btcpp": "smtbt.export.btcpp_xml",
    "pytrees": "smtbt.export.pytrees",
    "dot": "smtbt.export.dot",
    "csp": "smtbt.export.csp",
}
# the formats that read the tree, not the transitions, and so carry script nodes as they are
SCRIPTED: frozenset[str] = frozenset({"btcpp", "dot"})
# the formats that write the transitions' script steps as tables of values (Effect.apply)
TABULATED: frozenset[str] = frozenset({"promela", "csp"})
# the formats that write a spec's data atoms ({battery} < 20); their ``export`` takes the spec's
# source name, for a located refusal of an atom they cannot write
DATA: frozenset[str] = frozenset({"promela", "csp"})


def export(format: str, system: System, formula: L.Formula,
           spec_source: str | None = None) -> str:
    """The text of ``system`` (with ``formula`` where the format carries a spec) in ``format``
    (``spec_source``: the spec's file name, or ``--spec``, for located errors)."""
    if format not in EXPORTERS:
        raise SmtbtError(f"unknown export format {format!r} "
                         f"(valid: {', '.join(sorted(EXPORTERS))})")
    if format in DATA:
        return importlib.import_module(EXPORTERS[format]).export(system, formula, spec_source)
    if format not in SCRIPTED:
        refuse_data(formula, f"the {format} export", spec_source)
    if format not in SCRIPTED | TABULATED | {"pytrees"}:   # (pytrees: its btcpp export
        refuse_scripts(system, f"the {format} export")     # writes them, the paper's refuses)
    if format == "pytrees":
        refuse_port_models(system, "the pytrees export")
    return importlib.import_module(EXPORTERS[format]).export(system, formula)


def refuse_scripts(system: System, what: str) -> None:
    """A clear refusal where ``what`` would drop the script steps of the system's
    transitions (a mission with a [blackboard]): they are guards and updates it cannot
    write yet."""
    if any(t.script is not None for t in system.transitions):
        raise SmtbtError(f"{what} does not model script nodes over the blackboard yet "
                         f"(with a [blackboard]: Script, ScriptCondition, SetBlackboard, "
                         f"UnsetBlackboard, Precondition, Switch2..6, the _skipIf/_onSuccess... "
                         f"attributes, a count read from the blackboard): "
                         f"export btcpp, dot, promela or csp, or check with --engine explicit")


def refuse_port_models(system: System, what: str) -> None:
    """A clear refusal where ``what`` reads each leaf's model from the mission by XML name
    (py_trees, the replay test) and the mission chooses some by ports."""
    m = system.mission
    tables = [i for i, _ in m.instance_ports + m.instance_when + m.condition_instances]
    if tables:
        names = ", ".join(f"[instances.{i}]" for i in dict.fromkeys(tables))
        raise SmtbtError(f"{what} does not choose a leaf's model by its ports yet ({names} "
                         f"has ports = {{...}}, when = {{...}} or condition = ...): export "
                         f"btcpp, dot, promela or csp")


def leaf_locations(system: System) -> tuple[Location, ...]:
    """The leaf occurrences of a tree that is complete: formats meant to run a tree (BT.CPP,
    py_trees) have nothing to put where a hole is."""
    for loc in system.locations:
        if loc.kind == HOLE:
            raise SmtbtError(f"a tree with holes (<{loc.name}>) cannot be exported: fill them "
                             f"first")
    seen: set[int] = set()
    out = []
    for loc in system.locations:      # one per leaf occurrence (btcpp has several per leaf)
        if loc.kind in (ACTION, CONDITION) and loc.leaf not in seen:
            seen.add(loc.leaf)
            out.append(loc)
    return tuple(sorted(out, key=lambda x: x.leaf))
