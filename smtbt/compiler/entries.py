"""The compiler's side of BehaviorTree.CPP 4.8.2's nodes that read an entry's sequence id
(``WasEntryUpdated``, ``SkipUnlessUpdated``, ``WaitValueUpdate``) and of the ``Loop*``
decorators' queues: the variables of the compiler's own they need beside the declared ones,
and the script steps their rules run (docs/blackboard.md, "Entry updates and loops").

An updated-node keeps BT.CPP's ``sequence_id_`` (``decorators/updated_decorator.h`` 40,
``actions/updated_action.h`` 39), the entry's sequence id when it last looked. What its rule
can observe is one bit, "the entry was written since this node last looked": every
assignment, ``SetBlackboard`` or output port bumps the entry's ``sequence_id``
(``blackboard.h`` 234, 254, 309; ``scripting/operators.hpp`` 605, 661), the value
written is never compared, and the node copies the id when it looks. So the bit is a
variable ``smtbt_updated_<node>`` (0 / 1) that every step writing the entry sets
(:class:`~smtbt.script.effects.Effect`'s ``watch``) and the node's step clears.
"""

from __future__ import annotations

from ..errors import CompileError
from ..mission import Mission
from ..script import parse_script
from ..script.domains import Declared, declare
from ..script.effects import DOMAIN, FALSE, OK, POP, SCRIPT, TRUE, UNSET, UPDATED
from ..script.values import Fault, from_string, split_queue
from ..tree import Leaf, Node, located
from .scopes import ROOT, Scope, resolve, substitute

UPDATED_NODES = ("WasEntryUpdated", "SkipUnlessUpdated", "WaitValueUpdate")


def entry_key(text: str, scope: Scope | None = ROOT) -> str:
    """The variable an ``entry`` port reaches: ``{key}`` or the bare key
    (``isBlackboardPointer`` strips the braces, updated_decorator.cpp 24-38), ``@`` the root
    blackboard's, inside a ``<SubTree>`` through its blackboard (the node's
    ``config().blackboard->getEntry``, ``src/blackboard.cpp`` 46-78: :func:`.scopes.resolve`)."""
    if text.startswith("{") and text.endswith("}"):
        text = text[1:-1]
    return resolve(scope, text)


def _write(key: str, literal: str, where: dict):
    """The script ``key := literal`` for a variable that may be a subtree's own (``Sub/x``,
    no script name): parsed with a placeholder, as the count steps are."""
    return substitute(parse_script(f"KEY_ := {literal}", **where),
                      lambda x: key if x == "KEY_" else x)


def updated_step(mission: Mission, t: Leaf | Node, uid: int, source: str | None,
                 scope: Scope | None = ROOT) -> tuple[dict[str, Declared], str, str, tuple]:
    """(the node's bit variable declared, its name, the entry's key, the step that reads
    and clears it) of a WasEntryUpdated-like node with a ``[blackboard]``, or a located
    error: an entry the mission neither declares nor infers (nothing smtbt models writes
    it). The bit starts at 1 for a declared variable (the application set it before the
    first tick, so its sequence id is past the node's 0: "true, the first time") and at 0
    for an inferred one (no entry: ``getEntry`` fails and the node says "not updated"
    without taking an id, until a script's ``:=`` creates and writes it)."""
    where = located(t.pos, source)
    name = t.name if isinstance(t, Leaf) else t.kind
    key = entry_key(t.attr("entry") or "", scope)
    if not t.attr("entry"):       # the constructor throws (updated_decorator.cpp 24-28)
        raise CompileError(f"{name} needs a non-empty attribute 'entry' (BT.CPP: \"Missing "
                           f"port 'entry'\")", **where)
    d = mission.variable(key)
    if d is None:
        raise CompileError(f"{name} entry={t.attr('entry')!r}: {key!r} is not a variable the "
                           f"mission's [blackboard] declares or the tree's scripts infer "
                           f"(declare it, e.g. {key} = \"int\"; an entry only a leaf's port "
                           f"writes is not modelled yet)", **where)
    taken = {x.name for x in mission.blackboard or ()}
    bit = f"smtbt_updated_{uid}"
    while bit in taken:
        bit += "_"
    decl = declare(bit, {"type": "int", "min": 0, "max": 1, "init": 0 if d.unset else 1})
    return {bit: decl}, bit, key, (UPDATED, (bit, key), (bit,), (TRUE, FALSE))


def loop_steps(mission: Mission, t: Node, params: dict, source: str | None,
               set_keys: frozenset[str] = frozenset(), scope: Scope | None = ROOT):
    """What a ``Loop*`` runs: for a literal queue, per element the step that writes it into
    the ``value`` port's variable (a list; None: nothing modelled writes, without a
    [blackboard] or a ``value``); for a ``{q}`` queue the step that pops it (None without a
    [blackboard]: whether it is empty is the environment's choice). A located error: a part
    ``convertFromString<T>`` refuses (BT.CPP throws when it creates the tree), a ``{q}``
    that is not a queue variable of the element's type, a ``value`` that is not a declared
    variable of that type. A LoopString's ``value`` may write a string variable that no
    SetBlackboard writes: its ``set<std::string>`` makes the untyped entry typed, which only
    a later SetBlackboard of a string would see (docs/blackboard.md). Inside a ``<SubTree>``
    (``scope``) both names reach their variables through its blackboard: the pop's
    ``getLockedPortContent`` is a ``getEntry``, ``setOutput``'s ``Blackboard::set<T>`` finds
    the caller's entry through ``createEntryImpl`` (``src/blackboard.cpp`` 216-269) and
    stores the value there, measured in BT.CPP."""
    from ..nodes.loops import ELEMENT
    where = located(t.pos, source)
    queue, value = params["queue"], params["value"]
    element = ELEMENT[t.kind]
    from_board = queue.startswith("{") and queue.endswith("}")
    values = []
    for i, part in enumerate(() if from_board else split_queue(queue), start=1):
        try:
            values.append(part if element == "string" else from_string(element, part))
        except Fault as f:
            raise CompileError(f"{t.kind} queue={queue!r}: element {i} {part!r}: {f} (BT.CPP "
                               f"throws when it creates the tree)", **where) from None
    if mission.blackboard is None:
        return None
    q = None
    if from_board:
        q = mission.variable(resolve(scope, queue[1:-1]))
        if q is None or q.type != "queue" or q.of != element:
            what = "not a variable the mission's [blackboard] declares" if q is None else \
                f"a {q.type}{' of ' + q.of if q.type == 'queue' else ''} variable"
            raise CompileError(f"{t.kind} queue={queue!r}: {queue[1:-1]!r} is {what}; declare "
                               f"it a queue of {element}, e.g. {queue[1:-1].lstrip('@')} = {{ "
                               f"type = \"queue\", of = \"{element}\", "
                               f"{'min = 0, max = 3, ' if element == 'int' else ''}"
                               f"max_length = 3 }} (LoopInt and LoopBool only)", **where)
    key = d = None
    if value != "":
        if not (value.startswith("{") and value.endswith("}")):
            raise CompileError(f"{t.kind} value={value!r}: an output port names a blackboard "
                               f"entry, value=\"{{name}}\"", **where)
        key = resolve(scope, value[1:-1])
        d = mission.variable(key)
        typed = None if d is None or d.unset else d.cpp_type
        if typed is not None and typed != element:
            # the port's type is T and the entry the application set is another: BT.CPP
            # refuses to create the tree (xml_parsing.cpp 800-822); measured in behaviortreepy
            raise CompileError(f"{t.kind} value={value!r}: {key!r} is a {d.type} variable (an "
                               f"entry of type {typed}) and the port's type is {element}: "
                               f"BT.CPP refuses to create the tree (\"The creation of the "
                               f"tree failed because the port [{key.rsplit('/', 1)[-1]}] was "
                               f"initially created with type [{typed}] and, later type "
                               f"[{element}] was used somewhere else\")", **where)
        into_string = d is not None and d.type == "string" and not d.unset
        if d is None or d.type != element and not into_string:
            what = "not a variable the mission's [blackboard] declares" if d is None else \
                f"a {d.type} variable"
            raise CompileError(f"{t.kind} value={value!r}: {key!r} is {what}; smtbt models a "
                               f"LoopInt writing an int variable, a LoopBool a bool one, a "
                               f"LoopString a string one, and any Loop writing a string "
                               f"variable (an untyped entry: a number or bool leaves its "
                               f"domain); no declared type holds a double yet", **where)
        if element == "string" and (key in set_keys or value[1:-1] in set_keys):
            raise CompileError(f"{t.kind} value={value!r}: a SetBlackboard also writes {key!r}; "
                               f"the Loop's set<std::string> makes the entry typed, which "
                               f"changes what a later SetBlackboard of a string does, and "
                               f"smtbt does not model that yet", **where)
    if q is not None:
        elements = {x for v in q.values for x in v}
        outside = d is not None and any(d.index(x) is None for x in elements)
        return (POP, (q.name, key), (q.name,) + ((key,) if key else ()),
                (TRUE, FALSE, DOMAIN) if outside else (TRUE, FALSE))
    if key is None:
        return None
    if element != d.type:
        # a number or bool into a string variable: set<T> on the untyped entry stores it
        # (Blackboard::set, measured), outside the declared strings: every pop stops the
        # run there, as UnsetBlackboard's step does (its one outcome: the domain is left)
        return [(UNSET, key, (key,), (DOMAIN,)) for _ in values]
    steps = []
    for v in values:
        outcome = (OK,) if d.index(v) is not None else (DOMAIN,)
        if element == "string":       # the script's string literal: no escapes
            if "'" in v and '"' in v:
                raise CompileError(f"{t.kind} queue={queue!r}: an element with both quote "
                                   f"characters is not modelled", **where)
            v = f"'{v}'" if "'" not in v else f'"{v}"'
        steps.append((SCRIPT, _write(key, str(v), where), (key,), outcome))
    return steps
