"""Script steps and data atoms as tables of values, for the exporters whose target language has
no BT.CPP script language (Promela, CSP#).

Both tables are read off the one evaluator every engine reads
(:meth:`~smtbt.script.effects.Effect.apply`, held to BT.CPP's own script engine by the
lockstep tests), so an exporter writes what the explicit engine enumerates and re-derives
nothing:

* :func:`script_table`: a transition's script steps as rows (tests on the start values of the
  variables the steps read, the writes those values give);
* :func:`atom_cases`: where a spec's data atom (``System.derived``) holds, as a disjunction of
  value tests over the variables it reads, some of them fixed by the caller (at a tick's end
  the atoms read the values the ending tick's steps left, ``Effect.ended``, which a row knows).
"""

from __future__ import annotations

import itertools
from typing import Callable

from .. import logic as L
from ..errors import CompileError, SmtbtError
from ..script.effects import Effect
from ..spec import with_data_atoms
from ..system import System, Transition

MAX_SCRIPT_ROWS = 4096      # rows of one transition's script table
MAX_ATOM_ROWS = 4096        # valuations of the variables one data atom reads

Row = tuple[tuple[tuple[int, str, int], ...], tuple[tuple[int, int], ...]]


def script_table(t: Transition, system: System, what: str) -> list[Row]:
    """The transition's script steps as a table: one (tests, writes) row per combination of
    the start values of the variables they read where the guard holds, the writes those
    values give; one row with neither where the transition runs no script node. ``what``
    names the exporter in the refusal of a table beyond :data:`MAX_SCRIPT_ROWS` rows."""
    eff = t.script
    if eff is None:
        return [((), ())]
    sizes = [system.variables[i].size for i in eff.indices]
    rows = 1
    for n in sizes:
        rows *= n
    if rows > MAX_SCRIPT_ROWS:
        raise SmtbtError(f"{what} writes a script node's effect as a table of its "
                         f"variables' values, and one here has {rows} rows (more than "
                         f"{MAX_SCRIPT_ROWS}): declare smaller domains, or check with "
                         f"--engine explicit or symbolic")
    vals = [0] * len(system.variables)
    out = []
    for combo in itertools.product(*(range(n) for n in sizes)):
        for i, v in zip(eff.indices, combo):
            vals[i] = v
        writes = eff.apply(tuple(vals))
        if writes is not None:
            out.append((tuple((i, "==", v) for i, v in zip(eff.indices, combo)), writes))
    return out


def ended_values(t: Transition, system: System, row: Row) -> dict[int, int] | None:
    """Where ``t`` ended a tick whose steps go on into the next one (``Effect.tick_end``): the
    values of the steps' variables when the tick returned, for the start values of ``row``
    (what a data atom reads after the event; the other variables keep their start values).
    None where the atoms read the values after the transition (no ``tick_end``)."""
    eff = t.script
    if eff is None or eff.tick_end is None:
        return None
    vals = [0] * len(system.variables)
    for i, _, v in row[0]:
        vals[i] = v
    end = eff.ended(tuple(vals))
    return {i: end[i] for i in eff.indices}


def atom_size(atom: Effect, system: System) -> int:
    """How many valuations of its variables a data atom's table has."""
    out = 1
    for i in atom.indices:
        out *= system.variables[i].size
    return out


def atom_cases(atom: Effect, system: System, fixed: dict[int, int],
               var: Callable[[int], str], ops: tuple[str, str, str] = ("&&", "||", "==")) -> str:
    """A boolean expression, in the target's syntax, over the variables the data atom reads
    and ``fixed`` does not fix (``var(k)``: the name of variable ``k``; ``ops``: and, or,
    equals): true exactly where :meth:`Effect.apply` says the atom holds. Runs of consecutive
    values of the last variable become ranges (``battery <= 19``)."""
    and_, or_, eq = ops
    free = [i for i in dict.fromkeys(atom.indices) if i not in fixed]
    vals = [0] * len(system.variables)
    for i, v in fixed.items():
        vals[i] = v
    if not free:
        return "true" if atom.apply(tuple(vals)) is not None else "false"
    *outer, last = free
    size = system.variables[last].size
    groups = []
    for combo in itertools.product(*(range(system.variables[i].size) for i in outer)):
        for i, v in zip(outer, combo):
            vals[i] = v
        true = []
        for v in range(size):
            vals[last] = v
            if atom.apply(tuple(vals)) is not None:
                true.append(v)
        if not true:
            continue
        tests = [f"{var(i)} {eq} {v}" for i, v in zip(outer, combo)]
        if len(true) < size:
            tests.append(_ranges(var(last), true, size, and_, or_, eq))
        groups.append(f" {and_} ".join(tests) if tests else "true")
    if not groups:
        return "false"
    if "true" in groups:
        return "true"
    if len(groups) == 1:
        return groups[0]
    return f" {or_} ".join(f"({g})" for g in groups)


def _ranges(name: str, values: list[int], size: int, and_: str, or_: str, eq: str) -> str:
    """``name`` in ``values`` (sorted, a proper subset of ``0 .. size - 1``) as ranges."""
    runs: list[list[int]] = []
    for v in values:
        if runs and runs[-1][1] == v - 1:
            runs[-1][1] = v
        else:
            runs.append([v, v])
    parts = []
    for lo, hi in runs:
        if lo == hi:
            parts.append(f"{name} {eq} {lo}")
        elif lo == 0:
            parts.append(f"{name} <= {hi}")
        elif hi == size - 1:
            parts.append(f"{name} >= {lo}")
        else:
            parts.append(f"({name} >= {lo} {and_} {name} <= {hi})")
    return parts[0] if len(parts) == 1 else "(" + f" {or_} ".join(parts) + ")"


def data_system(system: System, claims: dict[str, L.Formula], what: str,
                spec_source: str | None = None) -> System:
    """``system`` with the claims' data atoms as derived conditions
    (:func:`smtbt.spec.with_data_atoms`), each refused at its position in the spec where its
    table of values would exceed :data:`MAX_ATOM_ROWS` (``what``: the exporter)."""
    formulas = list(claims.values())
    if not any(L.is_data(a.name) for f in formulas for a in L.atoms(f)):
        return system
    both = formulas[0]
    for f in formulas[1:]:
        both = L.And(both, f)
    out = with_data_atoms(system, both)
    wide = {c for c, e in out.derived if atom_size(e, out) > MAX_ATOM_ROWS}
    for a in (a for f in formulas for a in L.atoms(f) if a.name in wide):
        at = a.pos if spec_source else None
        raise CompileError(f"{what} writes the data atom {a.name} as a table of the values of "
                           f"its variables, and they have "
                           f"{atom_size(dict(out.derived)[a.name], out)} valuations (more "
                           f"than {MAX_ATOM_ROWS}): declare smaller domains, or check the "
                           f"spec with smtbt check", source=spec_source,
                           line=at.line if at else None, column=at.column if at else None)
    return out


def after_values(t: Transition, system: System, row: Row) -> dict[int, int]:
    """The values a data atom reads after ``t`` (one row of its table) that the row fixes: at
    a tick's end whose steps go on (``Effect.tick_end``) the ending tick's
    (:func:`ended_values`), else the steps' variables after the writes; the other variables
    the atom reads keep their values before the event (no step writes them)."""
    ended = ended_values(t, system, row)
    if ended is not None:
        return ended
    out = {i: v for i, _, v in row[0]}
    out.update(dict(row[1]))
    return out
