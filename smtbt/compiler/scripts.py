"""The script nodes of a tree whose mission declares a ``[blackboard]``: their scripts parsed
once (syntax errors located at the node, with the offset inside the script), every name they
use checked against the declaration, and the :class:`~smtbt.script.effects.Effect` of a
control path built from the steps the path took.

Without a ``[blackboard]`` the script nodes are not modelled (a ScriptCondition is the
environment's choice, a Script and a SetBlackboard succeed), as before issue 18.
"""

from __future__ import annotations

from dataclasses import replace

from ..errors import CompileError
from ..mission import Mission
from ..script import ast as A
from ..script import parse_script
from ..script.domains import enums
from ..script.ranges import possible
from ..script.infer import infer
from ..script.effects import CONDITION, DOMAIN, ERROR, OK, OUTCOMES, SCRIPT, SET, Effect, Step
from ..tree import Leaf, Node, located

KINDS = {"Script": SCRIPT, "ScriptCondition": CONDITION, "SetBlackboard": SET,
         "Precondition": CONDITION}
# the attribute holding a node's script (SetBlackboard: its two ports)
ATTRS = {"Script": ("code",), "ScriptCondition": ("code",), "SetBlackboard": ("value",
                                                                             "output_key"),
         "Precondition": ("if",)}


def _where(t: Leaf | Node, source: str | None) -> dict:
    return located(t.pos, source)


_assigns = A.assigns


def prepare(mission: Mission, t: Leaf | Node,
            source: str | None) -> tuple[str, object, tuple[str, ...], tuple[str, ...]]:
    """(step kind, what it runs, the variables it names, its possible outcomes) of a script
    node, or a located error: a script that does not parse, or a name the blackboard does not
    declare. A script without an assignment cannot leave a domain; ``code=""`` has one
    outcome (Script: success, ScriptCondition: it throws)."""
    name = t.name if isinstance(t, Leaf) else t.kind
    kind = KINDS[name]
    where = _where(t, source)
    declared = {d.name for d in mission.blackboard or ()}
    names_enum = enums(mission.blackboard or ())
    if kind == SET:
        value, key = t.attr("value"), t.attr("output_key")
        if value is None or key is None:
            raise CompileError("SetBlackboard needs the attributes 'value' and 'output_key'",
                               **where)
        if key.startswith("{") or key.lstrip("@") not in declared:
            raise CompileError(f"SetBlackboard output_key={key!r}: not a variable the "
                               f"mission's [blackboard] declares (declare it, e.g. "
                               f"{key.strip('{}@')} = \"int\"; a {{key}} output_key is not "
                               f"modelled yet)", **where)
        d = mission.variable(key)
        if d is not None and d.type == "enum":
            raise CompileError(f"SetBlackboard output_key={key!r}: writing an enum variable "
                               f"through its string converter is not modelled yet (use a "
                               f"Script: {key} := NAME)", **where)
        used = [key.lstrip("@")]
        if value.startswith("{") and value.endswith("}"):
            src = value[1:-1].lstrip("@")
            if src not in declared:
                raise CompileError(f"SetBlackboard value={value!r}: {src!r} is not a variable "
                                   f"the mission's [blackboard] declares", **where)
            used.append(src)
        payload = (value, key.lstrip("@"))
        decl = {d.name: d for d in mission.blackboard or ()}
        return kind, payload, tuple(dict.fromkeys(used)), possible(kind, payload, decl,
                                                                   names_enum, OUTCOMES[kind])
    return _code(mission, kind, t.attr(ATTRS[name][0], ""), where)


# the post-condition attributes (tree_node.cpp, checkPostConditions): run after the node's
# tick returned SUCCESS (``_onSuccess``) or FAILURE (``_onFailure``), then ``_post``
POST = ("_onSuccess", "_onFailure", "_post")


def prepare_post(mission: Mission, t: Leaf | Node, source: str | None) -> dict[str, tuple]:
    """The steps of a node's post-condition attributes (an empty script is none)."""
    where = _where(t, source)
    return {key: _code(mission, SCRIPT, t.attr(key), where) for key in POST
            if t.attr(key)}


def _code(mission: Mission, kind: str, code: str, where: dict):
    names_enum = enums(mission.blackboard or ())
    declared = {d.name for d in mission.blackboard or ()}
    if code == "":
        return kind, None, (), ((OK,) if kind == SCRIPT else (ERROR,))
    script = parse_script(code, **where)
    used = []
    for name in sorted(A.names(script)):
        key = name[1:] if name.startswith("@") else name
        if name in names_enum:
            continue
        if key not in declared:
            raise CompileError(f"script {code!r} names {name!r}, which the mission's "
                               f"[blackboard] does not declare (declare it, e.g. {key} = "
                               f"\"bool\" or {key} = {{ type = \"int\", min = 0, max = 9 }})",
                               **where)
        used.append(key)
    outcomes = OUTCOMES[kind]
    if not any(_assigns(st) for st in script.statements):
        outcomes = tuple(o for o in outcomes if o != DOMAIN)
    decl = {d.name: d for d in mission.blackboard or ()}
    outcomes = possible(kind, script, decl, names_enum, outcomes)
    return kind, script, tuple(dict.fromkeys(used)), outcomes


def effect(mission: Mission, steps: tuple[Step, ...], used: tuple[str, ...],
           index: dict[str, int]) -> Effect:
    """The effect of a path's steps over the variables they name."""
    decl = {d.name: d for d in mission.blackboard or ()}
    names = tuple(dict.fromkeys(used))
    return Effect(steps, tuple((n, index[n], decl[n]) for n in names),
                  tuple(sorted(enums(mission.blackboard or ()).items())))


def with_inferred(mission: Mission, tree, source: str | None = None) -> Mission:
    """``mission`` with the blackboard variables its ``[blackboard]`` does not declare but the
    tree's scripts only assign literals and compare (:mod:`smtbt.script.infer`; each may be
    unset), or a located error naming one that cannot be inferred. Without a ``[blackboard]``
    scripts are not modelled, so nothing is inferred."""
    if mission.blackboard is None:
        return mission
    found = inferred_variables(tree, mission.blackboard, source)
    if not found:
        return mission
    return replace(mission, blackboard=mission.blackboard + found, _by_name={})


def has_scripts(tree) -> bool:
    """Whether any node of ``tree`` runs a script or writes the blackboard."""
    scripts, blocked = _scripts(tree, None)
    return bool(scripts or blocked)


def set_blackboard(tree) -> list[str]:
    """The keys the tree's SetBlackboard nodes write (their output_key), in document order."""
    out, stack = [], [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Leaf) and t.name == "SetBlackboard":
            out.append((t.attr("output_key") or "").strip("{}").lstrip("@"))
        elif isinstance(t, Node):
            stack.extend(reversed(t.children))
    return out


def _scripts(tree, source: str | None, parse: bool = False):
    """(the scripts of the tree's script nodes and post attributes, as (code or parsed script,
    where) pairs; the names SetBlackboard nodes write or read, with where)."""
    scripts, blocked = [], {}
    stack = [tree]
    while stack:
        t = stack.pop()
        if not isinstance(t, (Leaf, Node)):
            continue
        name = t.name if isinstance(t, Leaf) else t.kind
        where = _where(t, source)
        codes = [t.attr(key) for key in POST if t.attr(key)]
        if name == "SetBlackboard":
            for key in ("value", "output_key"):
                v = t.attr(key) or ""
                blocked[v.strip("{}").lstrip("@")] = where
        elif name in KINDS and t.attr(ATTRS[name][0]):
            codes.insert(0, t.attr(ATTRS[name][0]))
        scripts += [(parse_script(c, **where) if parse else c, where) for c in codes]
        if isinstance(t, Node):
            stack.extend(reversed(t.children))
    return scripts, blocked


def inferred_variables(tree, declared: tuple, source: str | None = None) -> tuple:
    """The variables the tree's scripts infer beyond ``declared`` (:mod:`smtbt.script.infer`),
    or a located error naming one that cannot be inferred."""
    scripts, blocked = _scripts(tree, source, parse=True)
    return infer(scripts, {d.name for d in declared}, set(enums(declared)), blocked)
