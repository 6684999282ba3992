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

``Precondition`` is the runtime's class of that name (its ``if`` a table too), so is
``Switch2``..``Switch6`` (a case's match a table, where the compiler did not decide it) and a
Repeat / Retry whose count is read from the blackboard (the compiler's count steps) and a
``Loop*`` over a literal queue (each element's write a table), and the
pre/post-condition attributes ``_failureIf``, ``_successIf``, ``_onSuccess``, ``_onFailure``,
``_post``, ``_onHalted`` an ``Attributes`` wrapper around the node (``TreeNode::executeTick``:
the pre-conditions while the node is not RUNNING, the post-conditions after it completed;
``haltNode``: ``_onHalted`` after a halt while RUNNING).

What py_trees has no equivalent for, or this export does not write yet, is refused with the
node's line and column: ``_skipIf``, ``_while`` and ``Precondition else="SKIPPED"`` (SKIPPED
is no py_trees status, nor ``if_empty="SKIPPED"``), a ``Loop*`` over a queue from the
blackboard, the updated-entry nodes (their library entries' refusals),
and a ``<SubTree>`` (its own blackboard and remapping). An action's output ports (the
mission's ``outputs``) run in the same wrapper, after its SUCCESS and before ``_onSuccess``; a
free output (``"*"``) is the ``Environment``'s ``choose_output``.
"""

from __future__ import annotations

import itertools

from ..compiler.instances import LOOPS, PRE_POST
from ..compiler.entries import loop_steps
from ..compiler.inference import set_blackboard
from ..compiler.scopes import Scope, Scopes, scoped
from ..compiler.scripts import (count_steps, prepare, prepare_outputs, prepare_post,
                                prepare_pre, switch_cases)
from ..errors import SmtbtError
from ..mission import LOOP_ERROR, POST_ERROR, PRE_ERROR, SCRIPT_NODES
from ..nodes import lookup
from ..script.domains import Declared, enums
from ..script.effects import DOMAIN, OUTCOMES, Effect, outcome_of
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


# the pre/post-condition attributes the export writes (an ``Attributes`` wrapper of the
# runtime); ``_skipIf`` and ``_while`` are refused: they return SKIPPED, which py_trees has
# no status for
PRE_WRITTEN = (("_failureIf", "FAILURE"), ("_successIf", "SUCCESS"))
POST_WRITTEN = ("_onSuccess", "_onFailure", "_post", "_onHalted")


def check_node(system: System, t: Tree) -> None:
    """Refuse what the export does not write for a blackboard tree, at the node."""
    written = {k for k, _ in PRE_WRITTEN} | set(POST_WRITTEN)
    for key, _ in t.attrs:
        if key in PRE_POST and key not in written:
            raise refuse(f"the py_trees export does not write the attribute {key} (it may "
                         f"return SKIPPED, which py_trees has no status for): export btcpp "
                         f"or promela", t)
    if isinstance(t, Node) and t.kind in LOOPS and (t.attr("queue") or "").startswith("{"):
        raise refuse(f"the py_trees export does not write {t.kind}'s queue from the blackboard "
                     f"(a queue variable) yet: export btcpp or promela", t)
    if isinstance(t, Node) and t.kind in LOOPS and t.attr("if_empty") == "SKIPPED":
        raise refuse(f"the py_trees export does not write {t.kind} if_empty=\"SKIPPED\" (py_trees "
                     f"has no SKIPPED status): export btcpp or promela", t)
    if isinstance(t, Node) and t.kind in SCRIPT_NODES and t.attr("else") == "SKIPPED":
        raise refuse("the py_trees export does not write Precondition else=\"SKIPPED\" "
                     "(py_trees has no SKIPPED status): export btcpp or promela", t)


def scope_of(system: System, t: Tree) -> Scope | None:
    """The blackboard scope node ``t`` of ``system.tree`` reads (:func:`~smtbt.compiler.scopes.
    scoped`: a ``<SubTree>``'s remappings, ``_autoremap``, its own entries), so that its
    scripts name the variables the compiler resolved them to."""
    table = system.memo.get("pytrees_scopes", lambda: {
        id(node): scope for node, scope in scoped(system.tree, Scopes())})
    return table.get(id(t))


def is_script_node(t: Tree) -> bool:
    """A node the mission's [blackboard] turns into a script step (``mission.SCRIPT_NODES``:
    the script leaves, and Precondition)."""
    return (t.name if isinstance(t, Leaf) else t.kind) in SCRIPT_NODES   # type: ignore


def script_entry(system: System, t: Leaf | Node) -> tuple[str, tuple[str, ...], dict]:
    """``SCRIPTS[...]`` of one script node (a leaf, or Precondition's ``if``): (its stop
    event, the variables it reads, its table of values read -> (outcome, values written))."""
    kind, payload, names, _ = prepare(system.mission, t, None, scope_of(system, t))
    name = t.name if isinstance(t, Leaf) else t.kind
    return table(system, t, kind, payload, names, name + "_error")


def attribute_entries(system: System, t: Tree) -> tuple[dict, dict, tuple]:
    """The steps of the node's written pre/post-condition attributes, as ``SCRIPTS`` entries
    by attribute, and of an action's output ports (:func:`outputs_of`): (pre, post,
    outputs)."""
    m = system.mission
    pre = {k: table(system, t, *step[:3], PRE_ERROR)
           for k, step in prepare_pre(m, t, None, scope_of(system, t)).items()}
    post = {k: table(system, t, *step[:3], POST_ERROR)
            for k, step in prepare_post(m, t, None, scope_of(system, t)).items()}
    return pre, post, outputs_of(system, t)


def outputs_of(system: System, t: Tree) -> tuple:
    """An action's output ports (the mission's ``outputs``; the compiler's
    :func:`~smtbt.compiler.scripts.prepare_outputs`), run after it returned SUCCESS, before
    its ``_onSuccess``: (the entry of the expressions' step or None, per free output ``"*"``
    the entries of its steps, one per value: the environment chooses), or ``()``."""
    m = system.mission
    if not isinstance(t, Leaf) or not m.is_action(t.name):
        return ()
    a = m.instance_action(t.name, t.attr("name"))
    if a is None or not a.outputs:
        return ()
    step, free = prepare_outputs(m, t, a.outputs, None, scope_of(system, t))
    if step is None and not free:
        return ()
    return (None if step is None else table(system, t, *step[:3], POST_ERROR),
            tuple(tuple(table(system, t, *s[:3], POST_ERROR) for s in steps)
                  for steps in free))


def count_entries(system: System, t: Node, port: str, text: str) -> dict:
    """A Repeat's or Retry's count read from the blackboard (``num_cycles="{n}"``): the
    ``SCRIPTS`` entries of the compiler's steps (:func:`~smtbt.compiler.scripts.count_steps`:
    ``read``, ``more``, ``inc``, ``reset``), over the variable and two of the node's own, the
    value read and the counter (``own``: their names, which the runtime keeps as members)."""
    decls, steps = count_steps(system.mission, t, port, text, 0, None, scope_of(system, t))
    out = {op: table(system, t, kind, payload, names, POST_ERROR, outcomes, decls)
           for op, (kind, payload, names, outcomes) in steps.items()}
    return {"steps": out, "own": {n: value(d, d.init) for n, d in decls.items()}}


def loop_entries(system: System, t: Node, params: dict) -> list | None:
    """A ``Loop*`` over a literal queue (``queue="1;2;3"``): per element the ``SCRIPTS`` entry
    of the step writing it into the ``value`` port's variable (the compiler's
    :func:`~smtbt.compiler.entries.loop_steps`), or None where nothing is written."""
    steps = loop_steps(system.mission, t, params, None, frozenset(set_blackboard(system.tree)),
                       scope_of(system, t))
    if steps is None:
        return None
    return [table(system, t, kind, payload, names, LOOP_ERROR, outcomes)
            for kind, payload, names, outcomes in steps]


def switch_entries(system: System, t: Node, params: dict, cases: int) -> list:
    """Per case of a ``SwitchN`` (the compiler's :func:`~smtbt.compiler.scripts.switch_cases`):
    True / False where decided when compiling, else the ``SCRIPTS`` entry of its match step."""
    out = []
    for case in switch_cases(system.mission, t, params, cases, None, scope_of(system, t)):
        if isinstance(case, bool):
            out.append(case)
        else:
            kind, payload, names, outcomes = case
            out.append(table(system, t, kind, payload, names, "Switch_error", outcomes))
    return out


def table(system: System, t: Tree, kind: str, payload, names, event: str,
          outcomes: tuple[str, ...] | None = None,
          extra: dict[str, Declared] | None = None) -> tuple[str, tuple[str, ...], dict]:
    """(event, names, the step's table) by :meth:`Effect.apply` on every valuation (the
    outcomes tried: ``outcomes``, else every outcome of ``kind``; ``extra``: variables of the
    compiler's own beside the declared ones, a count's)."""
    m = system.mission
    decl = {d.name: d for d in m.blackboard or ()}
    decl.update(extra or {})
    names = tuple(dict.fromkeys(names))
    vars_ = tuple((n, j, decl[n]) for j, n in enumerate(names))     # the step's own indices
    rows = 1
    for n in names:
        rows *= decl[n].size
    if rows > MAX_TABLE:
        what = t.name if isinstance(t, Leaf) else t.kind      # type: ignore[union-attr]
        raise refuse(f"the py_trees export writes {what}'s script as a table of the values "
                     f"of its variables, and it would have {rows} rows (more than "
                     f"{MAX_TABLE}): declare smaller domains, or export btcpp", t)
    names_enum = tuple(sorted(enums(m.blackboard or ()).items()))
    effects = [(want, Effect(((kind, payload, want),), vars_, names_enum))
               for want in (outcomes or OUTCOMES[kind])]
    by_index = {i: (n, d) for n, i, d in vars_}
    out = {}
    for combo in itertools.product(*(range(decl[n].size) for n in names)):
        got = [(want, w) for want, e in effects if (w := e.apply(combo)) is not None]
        if len(got) != 1:
            raise SmtbtError(f"internal: a script step has {len(got)} outcomes on {combo}")
        want, writes = got[0]
        row = (want, tuple((by_index[i][0], value(by_index[i][1], k)) for i, k in writes))
        if want == DOMAIN:
            row += (_outside(kind, payload, vars_, combo, names_enum),)
        out[tuple(value(decl[n], v) for n, v in zip(names, combo))] = row
    return event, names, out


def _outside(kind: str, payload, vars_, combo, names_enum) -> tuple[str, ...]:
    """The variables a step that left its domain leaves outside it. The system keeps, for
    each, the value it had when its path began (the last event: ``Effect`` compares with the
    path's start values and drops a value outside the domain), which the runtime restores."""
    bb = {}
    for (n, _, d), v in zip(vars_, combo):
        e = d.entry(v)
        if e is not None:
            bb[n] = e
    _, after, _ = outcome_of(kind, payload, bb, dict(names_enum))
    return tuple(n for n, _, d in vars_
                 if (d.unset_index if after.get(n) is None else d.index(after[n].value)) is None)
