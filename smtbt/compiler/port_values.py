"""Leaf models chosen by the value a port reads when the node is ticked (issue 18, item 4):
``[instances.NAME] when = { goal = "kitchen" }`` applies to a ``<MoveTo goal="{target}"/>``
at each tick where ``target`` holds ``"kitchen"``.

A node's ``when`` tables become its *cases*: one per combination of the values the tables
name for each variable its ports read, plus "other" (none of them) per variable; each case is
a conjunction of tests on the variables (``target == kitchen``, or ``target != kitchen`` and
``target != door``) and the model of the first table it satisfies (else the node's model
without ``when``). So a leaf costs one control path per named value plus one, whatever the
size of the variable's domain: the compiler never enumerates it. A port written as a literal
is decided here (its text against the value), a port the node does not write never matches.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

from ..errors import CompileError
from ..mission import Action, Mission
from ..script.domains import Declared
from ..tree import Leaf, located
from .scopes import BOOL_TEXT as _BOOL
from .scopes import ROOT, Scope
from .scripts import prepare_outputs

MAX_CASES = 256          # cases of one node (the product over its variables' named values)


@dataclass(frozen=True)
class Case:
    """One case of a node: the tests on the start state (variable name, op, domain index),
    the model (an :class:`~smtbt.mission.Action`, a :class:`~smtbt.mission.ConditionModel`,
    or None: a condition's own value) and the table that chose it (None: no ``when``
    table)."""

    tests: tuple[tuple[str, str, int], ...]
    model: object
    table: str | None


def _text(value: object) -> str:
    """``value`` as a user writes it in an XML attribute (messages)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def reads(text: str, value: object) -> bool:
    """Does a literal port ``text`` read ``value``? ``getInput`` parses the attribute's text
    with ``parseString<T>`` (``include/behaviortree_cpp/tree_node.h`` 451-510): a string as
    it is, an integer in decimal, a bool as ``convertFromString<bool>`` takes it."""
    if isinstance(value, bool):
        return _BOOL.get(text) is value
    if isinstance(value, int):
        return re.fullmatch(r"[+-]?[0-9]+", text) is not None and int(text) == value
    return text == value


def value_index(d: Declared, value: object) -> int | None:
    """The domain index of a ``when`` value in variable ``d`` (None: not a value of it)."""
    if d.type == "bool":
        return int(value) if isinstance(value, bool) else None
    if d.type == "enum":
        return d.values.index(value) if isinstance(value, str) and value in d.values else None
    if isinstance(value, bool):
        return None
    if d.type == "double" and isinstance(value, int):     # getInput<double> of "1": 1.0
        return d.index(float(value))
    return d.index(value)


def value_cases(mission: Mission, t: Leaf, ports: dict[str, str], base: object,
                source: str | None) -> list[Case] | None:
    """The cases of leaf ``t`` (``ports``: its port attributes, ``{entry}`` resolved through
    the SubTree scopes; ``base``: its model without ``when``), or None where no ``when`` table
    names its node. A located error where a table's port reads a variable the blackboard
    does not declare, or names a value outside the variable's domain."""
    tables = mission.value_models(t.name, ports)
    if not tables:
        return None
    where = located(t.pos, source)
    named: dict[str, list[int]] = {}
    conds: list[tuple[str, object, list[tuple[str, int]] | None]] = []
    for iname, when, model in tables:
        need: list[tuple[str, int]] | None = []
        for port, want in when:
            text = ports.get(port)
            if text is None or not (len(text) >= 3 and text[0] == "{" and text[-1] == "}"):
                if text is None or not reads(text, want):
                    need = None         # a literal that reads another value, or no port
                    break
                continue
            var = text[1:-1]
            d = mission.variable(var)
            if d is None:
                raise CompileError(f"{t.name} {port}={text!r}: [instances.{iname}] when.{port} "
                                   f"reads {var!r}, which the mission's [blackboard] does not "
                                   f"declare (declare it, e.g. {var} = {{ type = \"string\", "
                                   f"values = [{_text(want)!r}] }})", **where)
            k = value_index(d, want)
            if k is None:
                shown = (f"{d.values[0]} .. {d.values[-1]}" if d.type == "int" else
                         ", ".join(d.show(i) for i in range(len(d.values))))
                raise CompileError(f"{t.name} {port}={text!r}: [instances.{iname}] when.{port} "
                                   f"= {want!r} is not a value of the {d.type} variable {var!r} "
                                   f"(its values: {shown})", **where)
            need.append((var, k))
            if k not in named.setdefault(var, []):
                named[var].append(k)
        conds.append((iname, model, need))
    names = sorted(named)
    combos = list(itertools.product(*[named[v] + [None] for v in names]))
    if len(combos) > MAX_CASES:
        raise CompileError(f"{t.name}: its when tables name {len(combos)} combinations of "
                           f"values (at most {MAX_CASES})", **where)
    out = []
    for combo in combos:
        value = dict(zip(names, combo))
        tests: list[tuple[str, str, int]] = []
        for var, k in value.items():
            tests += [(var, "==", k)] if k is not None else [(var, "!=", j) for j in named[var]]
        chosen = next(((iname, model) for iname, model, need in conds
                       if need is not None and all(value[v] == k for v, k in need)),
                      (None, base))
        out.append(Case(tuple(tests), chosen[1], chosen[0]))
    return out


def condition_leaf(mission: Mission, t: Leaf, instance: str | None, ports: dict[str, str],
                   source: str | None) -> tuple[dict, set[str]]:
    """A condition node's parameters (``model``: its :class:`~smtbt.mission.ConditionModel`
    by ports or XML name, None for its own value; ``by_value``: its cases) and the port
    attributes that chose them (modelled, not "kept")."""
    model = mission.condition_model(t.name, instance, ports)
    cases = value_cases(mission, t, ports, model, source)
    if mission.goal_reader(t.name) is not None and (model is not None or cases):
        raise CompileError(f"{t.name} reads the mission's [goal]: its answer cannot also come "
                           f"from an [instances] table", **located(t.pos, source))
    params: dict = {"model": model}
    if cases:
        params["by_value"] = cases
    return params, _modelled(mission, t, model, cases, mission.condition_instances)


def action_leaf(mission: Mission, t: Leaf, instance: str | None, ports: dict[str, str],
                source: str | None, scope: Scope | None = ROOT) -> tuple[Action, dict, set[str]]:
    """An action node's model (by ports or XML name), its parameters (``post``: the output
    steps of that model, ``_output`` and ``_free``; ``by_value``: (case, (output step, free
    steps)) per case) and the port attributes that chose or that the outputs write. A case
    whose running bound differs from the node's is a located error."""
    action = mission.instance_action(t.name, instance, ports)
    assert action is not None
    cases = value_cases(mission, t, ports, action, source)
    bound = mission.bound_of(action)
    for case in cases or ():
        if mission.bound_of(case.model) != bound:
            raise CompileError(f"{t.name}: [instances.{case.table}] has running_bound "
                               f"{mission.bound_of(case.model)}, the node's model {bound}: a "
                               f"node's RUNNING counter cannot depend on a value it reads",
                               **located(t.pos, source))
    params: dict = {}
    outs: dict = {}
    if mission.blackboard is not None:
        outs = {id(a): prepare_outputs(mission, t, a.outputs, source, scope)
                for a in [action] + [c.model for c in cases or ()] if a.outputs}
        step, free = outs.get(id(action), (None, ()))
        if step is not None:
            params.setdefault("post", {})["_output"] = step
        if free:
            params.setdefault("post", {})["_free"] = free
    if cases:
        params["by_value"] = [(c, outs.get(id(c.model), (None, ()))) for c in cases]
    return action, params, _modelled(mission, t, action, cases, mission.instances)


def _modelled(mission: Mission, t: Leaf, model, cases, tables) -> set[str]:
    """The ports that chose a leaf's model (``ports``, ``when``) or that its outputs write,
    as the compiler's "kept, not modelled" list names them."""
    models = [model] + [c.model for c in cases or ()]
    keys = {k for a in models if a is not None for k, _ in getattr(a, "outputs", ())} \
        if mission.blackboard is not None else set()     # without one: kept, not modelled
    by_ports, when = dict(mission.instance_ports), dict(mission.instance_when)
    for iname, table in tables:
        if any(table is a for a in models):
            keys |= {k for k, _ in by_ports.get(iname, ())}
            keys |= {k for k, _ in when.get(iname, ())}
    return {f"{t.name}.{k}={v}" for k, v in t.attrs if k in keys}
