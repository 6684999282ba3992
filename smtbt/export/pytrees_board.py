"""The blackboard of the py_trees export (``btcpp`` with a ``[blackboard]``; the rest is
:mod:`.pytrees_btcpp`).

The variables live on the py_trees blackboard (``/bb/<name>``, the value itself; ``None``
for an inferred variable's "no entry"). A script node (``Script``, ``ScriptCondition``,
``SetBlackboard``, ``UnsetBlackboard``) is the runtime's ``ScriptNode`` with a **table**: for
every combination of values of the variables the node reads, its outcome and the values it
writes. The table is computed here by the one evaluator the engines read
(:meth:`smtbt.script.effects.Effect.apply` of the node's single step, parsed and checked by the
compiler's :func:`smtbt.compiler.scripts.prepare`), so the module embeds no script language
of its own and runs each script exactly as the verified system does; beyond
:data:`MAX_TABLE` rows it is refused at the node.

What py_trees has no equivalent for, or this export does not write yet, is refused with the
node's line and column: ``Precondition``, ``Switch2``..``Switch6``, the ``Loop*`` nodes, the
updated-entry nodes and counts read from the blackboard (their library entries' refusals),
the pre/post-condition attributes (``_skipIf`` ... ``_post``), a ``<SubTree>`` (its own
blackboard and remapping), and an action whose model writes output ports.
"""

from __future__ import annotations

import itertools

from ..compiler.instances import PRE_POST
from ..compiler.scripts import prepare
from ..errors import SmtbtError
from ..mission import SCRIPT_NODES
from ..nodes import lookup
from ..script.domains import Declared, enums
from ..script.effects import OUTCOMES, Effect
from ..system import System
from ..tree import Leaf, Node, Tree, located

MAX_TABLE = 4096        # rows of one script node's table


def refuse(what: str, t: Tree) -> SmtbtError:
    """A located refusal: the node's line and column where the tree has them, and its file
    where the position names one (else ``smtbt export`` adds the tree's)."""
    return SmtbtError(what, **located(getattr(t, "pos", None), None))


def value(d: Declared, index: int):
    """The py_trees blackboard value of a domain index (None: no entry)."""
    if index == d.unset_index:
        return None
    if d.type == "bool":
        return bool(index)
    return d.values[index]


def board(system: System) -> dict[str, tuple[tuple, int | None]]:
    """``BOARD``: per variable, its values in index order and its initial index (None: any)."""
    out = {}
    for d in system.mission.blackboard or ():
        if d.type == "queue":
            raise SmtbtError(f"the py_trees export does not write the queue variable "
                             f"{d.name!r} (export btcpp or promela)")
        out[d.name] = (tuple(value(d, i) for i in range(d.size)),
                       d.unset_index if d.unset else d.init)
    return out


def check_node(system: System, t: Tree) -> None:
    """Refuse what the export does not write for a blackboard tree, at the node."""
    for key, _ in t.attrs:
        if key in PRE_POST:
            raise refuse(f"the py_trees export does not write the pre/post-condition "
                         f"attribute {key} (py_trees has no script language): export btcpp "
                         f"or promela", t)
    ntype = lookup(t.kind) if isinstance(t, Node) else None
    if ntype is not None and ntype.blackboard:
        raise refuse("the py_trees export does not write a SubTree's blackboard (its "
                     "remapping) yet: export btcpp or promela", t)
    if isinstance(t, Leaf) and system.mission.is_action(t.name):
        a = system.mission.instance_action(t.name, t.attr("name"))
        if a is not None and a.outputs:
            raise refuse(f"the py_trees export does not write the output ports of {t.name} "
                         f"(outputs = {{...}}) yet: export btcpp or promela", t)


def is_script_node(t: Tree) -> bool:
    """A leaf the mission's [blackboard] turns into script steps (``mission.SCRIPT_NODES``)."""
    return isinstance(t, Leaf) and t.name in SCRIPT_NODES


def script_entry(system: System, t: Leaf) -> tuple[str, tuple[str, ...], dict]:
    """``SCRIPTS[...]`` of one script node: (its stop event, the variables it reads, its table
    of values read -> (outcome, values written))."""
    m = system.mission
    kind, payload, names, _ = prepare(m, t, None)
    decl = {d.name: d for d in m.blackboard or ()}
    index = {v.name: i for i, v in enumerate(system.variables)}
    names = tuple(dict.fromkeys(names))
    vars_ = tuple((n, index[n], decl[n]) for n in names)
    rows = 1
    for n in names:
        rows *= decl[n].size
    if rows > MAX_TABLE:
        raise refuse(f"the py_trees export writes {t.name}'s script as a table of the values "
                     f"of its variables, and it would have {rows} rows (more than "
                     f"{MAX_TABLE}): declare smaller domains, or export btcpp", t)
    names_enum = tuple(sorted(enums(m.blackboard or ()).items()))
    effects = [(want, Effect(((kind, payload, want),), vars_, names_enum))
               for want in OUTCOMES[kind]]
    vals = [0] * len(system.variables)
    table = {}
    for combo in itertools.product(*(range(decl[n].size) for n in names)):
        for (_, i, _), v in zip(vars_, combo):
            vals[i] = v
        got = [(want, w) for want, e in effects if (w := e.apply(tuple(vals))) is not None]
        if len(got) != 1:
            raise SmtbtError(f"internal: {t.name} has {len(got)} outcomes on {combo}")
        want, writes = got[0]
        by_index = {i: (n, d) for n, i, d in vars_}
        table[tuple(value(decl[n], v) for n, v in zip(names, combo))] = (
            want, tuple((by_index[i][0], value(by_index[i][1], k)) for i, k in writes))
    return t.name + "_error", names, table
