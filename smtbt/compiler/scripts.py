"""The script nodes of a tree whose mission declares a ``[blackboard]``: their scripts parsed
once (syntax errors located at the node, with the offset inside the script), every name they
use checked against the declaration, and the :class:`~smtbt.script.effects.Effect` of a
control path built from the steps the path took.

Without a ``[blackboard]`` the script nodes are not modelled (a ScriptCondition is the
environment's choice, a Script and a SetBlackboard succeed), as before issue 18.
"""

from __future__ import annotations

from ..errors import CompileError
from ..mission import Mission
from ..script import ast as A
from ..script import parse_script
from ..script.domains import Declared, declare, enums
from ..script.ranges import possible
from ..script.effects import (CONDITION, DOMAIN, ERROR, FALSE, MATCH, OK, OUTCOMES, SCRIPT, SET,
                              POP, TRUE, UNSET, UPDATED, Effect, Step)
from ..script.values import switch_equal
from ..tree import Leaf, Node, located
from .scopes import ROOT, Scope, crosses, rename, resolve, substitute, through

KINDS = {"Script": SCRIPT, "ScriptCondition": CONDITION, "SetBlackboard": SET,
         "Precondition": CONDITION, "UnsetBlackboard": UNSET}
# the attribute holding a node's script (SetBlackboard: its two ports)
ATTRS = {"Script": ("code",), "ScriptCondition": ("code",), "SetBlackboard": ("value",
                                                                             "output_key"),
         "Precondition": ("if",), "UnsetBlackboard": ("key",)}


def _where(t: Leaf | Node, source: str | None) -> dict:
    return located(t.pos, source)


_assigns = A.assigns


def writes(step: Step) -> bool:
    """May a step change the blackboard (an assignment, SetBlackboard, UnsetBlackboard)?"""
    kind, payload, _ = step
    if kind in (SET, UNSET, UPDATED, POP):   # UPDATED clears its node's bit
        return True
    if kind in (SCRIPT, CONDITION) and isinstance(payload, A.Script):
        return any(_assigns(st) for st in payload.statements)
    return False


def halt_tail(steps: tuple[Step, ...], at: int, marks: tuple[int, ...],
              used: tuple[str, ...], ends: tuple[int, ...] = ()) -> tuple:
    """The steps a path takes after a halt (at step ``at``), for the halt locations' keys:
    (steps, where each of the path's halts (``marks``) falls among them, the variables
    named, where each tick of the path ended among them (``ends``: the path's steps at each
    tick's end)); () if none. A halt event sees the blackboard of its moment, so the steps
    after it belong to the halt transitions. Only the steps that may write: the first
    transition's guard has checked every step's outcome on the start state (so halts stay
    shared)."""
    keep = [i for i in range(at, len(steps)) if writes(steps[i])]
    if not keep:
        return ()
    return (tuple(steps[i] for i in keep), tuple(sum(1 for i in keep if i < m) for m in marks),
            tuple(dict.fromkeys(used)), tuple(sum(1 for i in keep if i < m) for m in ends))


def prepare(mission: Mission, t: Leaf | Node, source: str | None,
            scope: Scope | None = ROOT) -> tuple[str, object, tuple[str, ...], tuple[str, ...]]:
    """(step kind, what it runs, the variables it names, its possible outcomes) of a script
    node, or a located error: a script that does not parse, or a name the blackboard does not
    declare. A script without an assignment cannot leave a domain; ``code=""`` has one
    outcome (Script: success, ScriptCondition: it throws). ``scope``: the ``<SubTree>``
    blackboard the node sits in (:mod:`.scopes`), whose names resolve to real variables."""
    name = t.name if isinstance(t, Leaf) else t.kind
    kind = KINDS[name]
    where = _where(t, source)
    declared = {d.name for d in mission.blackboard or ()}
    names_enum = enums(mission.blackboard or ())
    if kind == UNSET:
        key = t.attr("key")
        if key is None:
            raise CompileError("UnsetBlackboard needs the attribute 'key'", **where)
        _in_subtree(t, "key", key, scope, where)
        var = resolve(scope, key)
        if key.startswith("{") or var not in declared:
            raise CompileError(f"UnsetBlackboard key={key!r}: not a variable the mission's "
                               f"[blackboard] declares (a {{key}} key, naming the entry "
                               f"through another, is not modelled)", **where)
        # the entry is erased: this slice has no "unset" value, so the run leaves the
        # declared domain there (docs/blackboard.md, "Errors and stops")
        return kind, var, (var,), (DOMAIN,)
    if kind == SET:
        value, key = t.attr("value"), t.attr("output_key")
        if value is None or key is None:
            raise CompileError("SetBlackboard needs the attributes 'value' and 'output_key'",
                               **where)
        _in_subtree(t, "output_key", key, scope, where)
        if not key.startswith("{"):
            key = resolve(scope, key)
        if key.startswith("{") or key.lstrip("@") not in declared:
            raise CompileError(f"SetBlackboard output_key={key!r}: not a variable the "
                               f"mission's [blackboard] declares (declare it, e.g. "
                               f"{key.strip('{}@')} = \"int\"; a {{key}} output_key is not "
                               f"modelled yet)", **where)
        d = mission.variable(key)
        src_d = mission.variable(value.strip("{}")) if value.startswith("{") else None
        if (d is not None and d.type == "queue") or (src_d is not None and
                                                     src_d.type == "queue"):
            raise CompileError("SetBlackboard of a queue variable is not modelled yet (a "
                               "Script may assign it a string literal: q := '1;2;3')", **where)
        if d is not None and d.type == "enum":
            raise CompileError(f"SetBlackboard output_key={key!r}: writing an enum variable "
                               f"through its string converter is not modelled yet (use a "
                               f"Script: {key} := NAME)", **where)
        used = [key.lstrip("@")]
        if value.startswith("{") and value.endswith("}"):
            _in_subtree(t, "value", value[1:-1], scope, where)
            src = resolve(scope, value[1:-1])
            value = "{" + src + "}"
            if src not in declared:
                raise CompileError(f"SetBlackboard value={value!r}: {src!r} is not a variable "
                                   f"the mission's [blackboard] declares", **where)
            used.append(src)
        payload = (value, key.lstrip("@"))
        decl = {d.name: d for d in mission.blackboard or ()}
        return kind, payload, tuple(dict.fromkeys(used)), possible(kind, payload, decl,
                                                                   names_enum, OUTCOMES[kind])
    return _code(mission, kind, t.attr(ATTRS[name][0], ""), where, scope=scope)


def _in_subtree(t, port: str, key: str, scope: Scope | None, where: dict) -> None:
    """SetBlackboard and UnsetBlackboard inside a ``<SubTree>`` on a caller's entry: refused.
    ``Blackboard::set`` there creates through ``createEntryImpl`` without the type checks of
    an existing local entry, and ``unset`` erases the subtree's own storage only
    (``blackboard.h`` 187-236): neither is modelled yet."""
    if scope is not None and crosses(scope, key):
        name = t.name if isinstance(t, Leaf) else t.kind
        raise CompileError(f"{name} {port}={key!r} inside a <SubTree>: "
                           f"{'; '.join(through(scope, key))}, and a {name} on a caller's "
                           f"entry from inside a subtree is not modelled yet (write it in the "
                           f"caller, or use '@{resolve(scope, key)}')", **where)


# the post-condition attributes (tree_node.cpp, checkPostConditions): run after the node's
# tick returned SUCCESS (``_onSuccess``) or FAILURE (``_onFailure``), then ``_post``;
# ``_onHalted`` after its halt() (haltNode)
POST = ("_onSuccess", "_onFailure", "_post", "_onHalted")
# the pre-condition attributes, in BT.CPP's order of evaluation (tree_node.h, PreCond)
PRE = ("_failureIf", "_successIf", "_skipIf", "_while")


def prepare_post(mission: Mission, t: Leaf | Node, source: str | None,
                 scope: Scope | None = ROOT) -> dict[str, tuple]:
    """The steps of a node's post-condition attributes (an empty script is none)."""
    where = _where(t, source)
    # an empty attribute is parsed, and refused ("Empty Script", bt_factory.cpp 300-314)
    return {key: _code(mission, SCRIPT, t.attr(key), where, attribute=True, scope=scope)
            for key in POST if t.attr(key) is not None}


def prepare_pre(mission: Mission, t: Leaf | Node, source: str | None,
                scope: Scope | None = ROOT) -> dict[str, tuple]:
    """The condition steps of a node's pre-condition attributes (``cast<bool>`` of the value,
    as a ScriptCondition's); an empty one is refused as BT.CPP refuses it."""
    where = _where(t, source)
    return {key: _code(mission, CONDITION, t.attr(key), where, attribute=True, scope=scope)
            for key in PRE if t.attr(key) is not None}


FREE = "*"           # outputs = { pose = "*" }: any value of the entry's domain
MAX_FREE = 256       # values a free output may choose among (one transition each)


def port_text(t: Leaf, port: str) -> str | None:
    """A leaf's port attribute, ``{=}`` and ``=`` read as ``{port}`` (``setOutput`` writes the
    entry named as the port: ``include/behaviortree_cpp/tree_node.h`` 571-600)."""
    v = t.attr(port)
    return "{" + port + "}" if v in ("{=}", "=") else v


def output_code(t: Leaf, outputs: tuple[tuple[str, str], ...]) -> str | None:
    """The script an action's output ports amount to when it succeeds (``entry := (expr)`` per
    output port the node writes ``{entry}``; a port with a literal or absent writes nothing:
    BT.CPP's ``setOutput`` needs an entry; a free output, ``"*"``, is not a script), or None."""
    out = []
    for port, expr in outputs:
        v = port_text(t, port)
        if expr != FREE and v is not None and len(v) >= 3 and v.startswith("{") \
                and v.endswith("}"):
            out.append(f"{v[1:-1]} := ({expr})")
    return "; ".join(out) or None


def _literal(d: Declared, i: int) -> str | None:
    """Value ``i`` of ``d`` as a script literal (None: a string no literal can hold)."""
    v = d.values[i]
    if d.type == "bool":
        return "true" if i else "false"
    if d.type == "string":
        return None if "'" in v else f"'{v}'"
    return str(v)


def prepare_outputs(mission: Mission, t: Leaf, outputs: tuple[tuple[str, str], ...],
                    source: str | None, scope: Scope | None = ROOT) -> tuple:
    """(the step of an action's output ports, :func:`output_code`, or None; the free ones):
    run after it returned SUCCESS and before its ``_onSuccess`` (the action writes its
    outputs inside its tick, ``TreeNode::setOutput``, ``include/behaviortree_cpp/tree_node.h``).
    A free output (``"*"``) is a choice among one step per value of the entry's declared
    domain (the environment's choice: the action's result is not the tree's to decide)."""
    where = _where(t, source)
    code = output_code(t, outputs)
    step = None if code is None else _code(mission, SCRIPT, code, where, attribute=True,
                                           scope=scope)
    free = []
    for port, expr in outputs:
        v = port_text(t, port)
        if expr != FREE or v is None or not (len(v) >= 3 and v[0] == "{" and v[-1] == "}"):
            continue
        name = v[1:-1]
        key = resolve(scope, name)
        d = mission.variable(key)
        if d is None:
            raise CompileError(f"{t.name} {port}={v!r}: outputs.{port} = \"*\" writes any value "
                               f"of {key!r}, which the mission's [blackboard] does not declare "
                               f"(declare its domain, e.g. {key} = {{ type = \"string\", "
                               f"values = [...] }})", **where)
        texts = [_literal(d, i) for i in range(min(d.size, MAX_FREE + 1))]
        if len(texts) > MAX_FREE or None in texts:
            why = (f"{d.size} values (at most {MAX_FREE}: one transition each)"
                   if len(texts) > MAX_FREE else "a value with a quote")
            raise CompileError(f"{t.name} {port}={v!r}: outputs.{port} = \"*\" over {key!r}: "
                               f"{why}; give an expression instead", **where)
        free.append(tuple(_code(mission, SCRIPT, f"{name} := {x}", where, attribute=True,
                                scope=scope) for x in texts))
    return step, tuple(free)


def _undeclared(code: str, name: str, key: str, scope: Scope | None) -> str:
    """The message for a script's name that reaches no declared variable."""
    path = through(scope, name)
    if "/" in key:
        return (f"script {code!r} names {name!r}, the <SubTree>'s own entry {key!r} (neither "
                f"remapped nor autoremapped), and it cannot be inferred; remap it to a "
                f"declared variable ({name}=\"{{{name}}}\" on the <SubTree>)")
    via = f" ({'; '.join(path)})" if path else ""
    return (f"script {code!r} names {name!r}{via}, which the mission's "
            f"[blackboard] does not declare (declare it, e.g. {key} = "
            f"\"bool\" or {key} = {{ type = \"int\", min = 0, max = 9 }})")


def _code(mission: Mission, kind: str, code: str, where: dict, attribute: bool = False,
          scope: Scope | None = ROOT):
    names_enum = enums(mission.blackboard or ())
    declared = {d.name for d in mission.blackboard or ()}
    if code == "" and not attribute:      # a node's cached empty script is never parsed
        return kind, None, (), ((OK,) if kind == SCRIPT else (ERROR,))
    written = parse_script(code, **where)
    script = rename(written, scope, frozenset(names_enum))
    used = []
    for name in sorted(A.names(written)):
        key = resolve(scope, name)
        if name in names_enum:
            continue
        if key not in declared:
            raise CompileError(_undeclared(code, name, key, scope), **where)
        used.append(key)
    decl = {d.name: d for d in mission.blackboard or ()}
    queues = [k for k in used if decl[k].type == "queue"]
    if queues:
        _queue_uses(script, code, set(queues), where)
        return kind, script, tuple(dict.fromkeys(used)), OUTCOMES[kind]
    outcomes = OUTCOMES[kind]
    if not any(_assigns(st) for st in script.statements):
        outcomes = tuple(o for o in outcomes if o != DOMAIN)
    decl = {d.name: d for d in mission.blackboard or ()}
    outcomes = possible(kind, script, decl, names_enum, outcomes)
    return kind, script, tuple(dict.fromkeys(used)), outcomes


def _queue_uses(script: A.Script, code: str, queues: set[str], where: dict) -> None:
    """A script may name a queue variable only to assign it a string literal, ``q :=
    '1;2;3'``, which the entry's converter parses (``convertFromString<SharedQueue<T>>``);
    any other use of a ``SharedQueue`` in a script is refused (not modelled)."""
    for st in script.statements:
        named = {n.lstrip("@") for n in A.names(st)} & queues
        if not named:
            continue
        if isinstance(st, A.Assign) and isinstance(st.target, A.Name) and \
                st.op in (":=", "=") and isinstance(st.value, A.Literal) and \
                isinstance(st.value.value, str) and named == {st.target.name.lstrip("@")}:
            continue
        raise CompileError(f"script {code!r} uses the queue variable {sorted(named)[0]!r}: a "
                           f"script may only assign it a string literal (q := '1;2;3'); "
                           f"other uses of a queue are not modelled", **where)


def switch_cases(mission: Mission, t: Node, params: dict, cases: int,
                 source: str | None, scope: Scope | None = ROOT) -> list:
    """Per case of a ``SwitchN``: True / False where the compiler decides it (a literal
    variable, an absent case, a case no value of the variable matches), else a match step
    over the variable (None without a [blackboard]: the environment's choice)."""
    where = _where(t, source)
    var = params["variable"]
    texts = [params[f"case_{i}"] for i in range(1, cases + 1)]
    for i, c in enumerate(texts, start=1):
        if isinstance(c, str) and c.startswith("{") and c.endswith("}"):
            raise CompileError(f"{t.kind} case_{i}={c!r}: a case read from the blackboard is "
                               f"not modelled yet (write the case's value)", **where)
    names_enum = enums(mission.blackboard or ())
    if not (var.startswith("{") and var.endswith("}")):
        return [c != () and switch_equal(var, c, names_enum) for c in texts]
    if mission.blackboard is None:
        return [False if c == () else None for c in texts]
    key = resolve(scope, var[1:-1])
    d = mission.variable(key)
    if d is None:
        raise CompileError(f"{t.kind} variable={var!r}: {key!r} is not a variable the "
                           f"mission's [blackboard] declares (declare it, e.g. {key} = "
                           f"{{ type = \"string\", values = [...] }})", **where)
    if d.type != "string":
        raise CompileError(f"{t.kind} variable={var!r}: {key} is a {d.type} variable; its "
                           f"port is a std::string, and BT.CPP refuses to create the tree on "
                           f"an entry of another type (declare {key} a string variable)",
                           **where)
    out: list = []
    for c in texts:
        values = () if c == () else tuple(v for v in d.values
                                          if switch_equal(v, c, names_enum))
        if not values or len(values) == d.size:
            out.append(bool(values))
        else:
            out.append((MATCH, (key, values), (key,), (TRUE, FALSE)))
    return out


def count_steps(mission: Mission, t: Node, port: str, value: str, uid: int,
                source: str | None,
                scope: Scope | None = ROOT) -> tuple[dict[str, Declared], dict[str, tuple]]:
    """A Repeat's or a Retry's count read from the blackboard (``num_cycles="{n}"``): two
    variables of its own beside the declared ones, the value read (BT.CPP's member
    ``num_cycles_``) and the counter (``repeat_count_``, kept at most the largest count: a
    count of -1 never ends, and beyond it every later comparison is the same), and the steps
    the rule runs on them (``read``, ``more``, ``inc``, ``reset``). Their outcomes are
    expressions over the variables: the count's range forks no control path."""
    where = _where(t, source)
    key = resolve(scope, value[1:-1])
    if mission.blackboard is None:
        raise CompileError(f"{t.kind} {port}={value!r}: a count read from the blackboard needs "
                           f"the mission's [blackboard] to declare {key!r}", **where)
    d = mission.variable(key)
    if d is None:
        raise CompileError(f"{t.kind} {port}={value!r}: {key!r} is not a variable the "
                           f"mission's [blackboard] declares (declare it, e.g. {key} = "
                           f"{{ type = \"int\", min = 0, max = 5 }})", **where)
    if d.type not in ("int", "enum"):
        raise CompileError(f"{t.kind} {port}={value!r}: {key} is a {d.type} variable; the "
                           f"port is an int (BT.CPP refuses a bool entry when it creates the "
                           f"tree; a string one is not modelled yet)", **where)
    lo, hi = int(d.values[0]) if d.type == "int" else 0, \
        int(d.values[-1]) if d.type == "int" else d.size - 1
    top = max(hi, 1)
    taken = {x.name for x in mission.blackboard}
    n, c = f"smtbt_{port}_{uid}", f"smtbt_count_{uid}"
    while n in taken or c in taken:
        n, c = n + "_", c + "_"
    decls = {n: declare(n, {"type": "int", "min": min(lo, 0), "max": max(hi, 0), "init": 0}),
             c: declare(c, {"type": "int", "min": 0, "max": top, "init": 0})}

    def step(kind: str, code: str, outcomes: tuple[str, ...], used: tuple[str, ...]):
        # the key may be a subtree's own variable (Sub/n): parsed as a placeholder
        script = substitute(parse_script(code, **where), lambda x: key if x == "KEY_" else x)
        return kind, script, used, outcomes
    steps = {"read": step(SCRIPT, f"{n} := KEY_", (OK,), (n, key)),
             "more": step(CONDITION, f"{c} < {n} || {n} == -1", (TRUE, FALSE), (c, n)),
             "inc": step(SCRIPT, f"{c} := {c} < {top} ? {c} + 1 : {top} + 0", (OK,), (c,)),
             "reset": step(SCRIPT, f"{c} := 0", (OK,), (c,))}
    return decls, steps


def effect(mission: Mission, steps: tuple[Step, ...], used: tuple[str, ...],
           index: dict[str, int], upto: int | None = None,
           extra: dict[str, Declared] | None = None,
           watch: dict[str, list[str]] | None = None,
           tick_end: int | None = None) -> Effect:
    """The effect of a path's steps over the variables they name (updates: of the first
    ``upto`` steps, None: all; ``extra``: the compiler's own variables, a count's;
    ``watch``: per entry, the "updated" bits of the WasEntryUpdated-like nodes that watch it,
    which a step writing the entry sets; ``tick_end``: where the event's tick ended among
    the steps, what a spec's data atoms read, kept only where a later step writes)."""
    decl = {d.name: d for d in mission.blackboard or ()}
    decl.update(extra or {})
    names = list(dict.fromkeys(used))
    pairs: list[tuple[str, str]] = []
    if watch and any(writes(st) for st in steps):
        for key in list(names):
            for bit in watch.get(key, ()):
                pairs.append((bit, key))
                if bit not in names:
                    names.append(bit)
    last = len(steps) if upto is None else upto
    if tick_end is not None and not any(writes(st) for st in steps[tick_end:last]):
        tick_end = None
    return Effect(steps, tuple((n, index[n], decl[n]) for n in names),
                  tuple(sorted(enums(mission.blackboard or ()).items())), upto, tuple(pairs),
                  tick_end)
