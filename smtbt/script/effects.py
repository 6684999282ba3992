"""What the script nodes on one control path do to the blackboard: a guard and updates over
the start state, as *expressions*, never as a list of values.

The BT.CPP compiler runs a path's node rules once; each script node on it (``Script``,
``ScriptCondition``, ``SetBlackboard``) adds a :data:`Step`: what it runs and which of its
outcomes the path took (a script: ``ok`` or ``error``; a condition: ``true``, ``false`` or
``error``). The path's :class:`Effect` is the sequence. Its guard is "run from the start
state, each step has the outcome the path took", its updates "the values the steps leave";
each step sees what the earlier ones wrote, which is the substitution of earlier assignments.
A branch no start state takes is harmless: its guard is never true.

:meth:`Effect.apply` evaluates both on one concrete state with the exact evaluator
(:func:`~.evaluate.run`); the symbolic engine translates the same steps into terms
(:mod:`smtbt.verify.symbolic.scripts`).

An ``error`` outcome is BT.CPP's exception out of the tick; a ``domain`` outcome is smtbt's
own: the node left a variable outside its declared domain. Either way the tree stops there
(docs/blackboard.md, "Errors").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Union

from . import ast as A
from .domains import Declared
from .evaluate import Blackboard, Entry, Outcome, condition, key_of, run
from .values import Fault, Value, from_string

SCRIPT, CONDITION, SET = "script", "condition", "set"
MATCH = "match"        # a Switch's case: does the (string) variable hold one of these values
UNSET = "unset"        # UnsetBlackboard: erases a declared variable (its domain is left)
# WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate: was the entry written since the node
# last looked (its "updated" bit, a variable of the compiler's own), and clear the bit
UPDATED = "updated"
# a Loop* with a {queue} from the blackboard: pop the front element (in place: no sequence_id
# bump) into its value port's variable (set<T>: a write)
POP = "pop"
OK, TRUE, FALSE, ERROR, DOMAIN = "ok", "true", "false", "error", "domain"
# ERROR: BT.CPP's tick throws; DOMAIN: the node leaves a variable outside its declared domain
OUTCOMES = {SCRIPT: (OK, ERROR, DOMAIN), CONDITION: (TRUE, FALSE, ERROR, DOMAIN),
            SET: (OK, ERROR, DOMAIN), UNSET: (DOMAIN,), UPDATED: (TRUE, FALSE),
            POP: (TRUE, FALSE, DOMAIN)}
STOPS = (ERROR, DOMAIN)

# (kind, what it runs, outcome): a script's parsed code (None: ``code=""``); a SetBlackboard's
# (value attribute, output key)
Step = tuple[str, Union[A.Script, tuple[str, str], None], str]


def outcome_of(step_kind: str, payload, bb: Blackboard,
               enums: dict[str, int]) -> tuple[str, dict, Optional[str]]:
    """(outcome, blackboard after, error message) of one step run on ``bb``."""
    if step_kind == SET:
        return _set(payload, bb)
    if step_kind == UNSET:     # Blackboard::unset erases the entry: no value of the domain
        out = dict(bb)
        out[payload] = Entry(None, bb[payload].cpp_type, bb[payload].writes)
        return OK, out, None
    if step_kind == MATCH:
        key, values = payload
        return (TRUE if bb[key].value in values else FALSE), dict(bb), None
    if step_kind == POP:           # loop_node.h 68-87
        queue, value_key = payload
        out = dict(bb)
        e = bb[queue]
        if e.value is None:
            return ERROR, out, "Any::cast failed because it is empty"
        if not e.value:
            return FALSE, out, None
        out[queue] = Entry(e.value[1:], e.cpp_type, e.writes)
        if value_key is not None:
            dst = bb[value_key]
            out[value_key] = Entry(e.value[0], dst.cpp_type, dst.writes + 1)
        return TRUE, out, None
    if step_kind == UPDATED:       # the node takes the entry's sequence_id: the bit clears
        bit, _ = payload
        out = dict(bb)
        out[bit] = Entry(0, bb[bit].cpp_type, bb[bit].writes)
        return (TRUE if bb[bit].value == 1 else FALSE), out, None
    if payload is None:            # code="": Script succeeds, ScriptCondition throws
        if step_kind == SCRIPT:
            return OK, dict(bb), None
        return ERROR, dict(bb), "bad_function_call"
    out: Outcome = run(payload, bb, enums)
    if step_kind == SCRIPT:
        return (OK if out.ok else ERROR), out.blackboard, out.error
    truth = condition(out)
    if isinstance(truth, str):
        return ERROR, out.blackboard, truth
    return (TRUE if truth else FALSE), out.blackboard, None


def _set(payload: tuple[str, str], bb: Blackboard) -> tuple[str, dict, Optional[str]]:
    """SetBlackboardNode::tick (set_blackboard_node.h 50-104) and Blackboard::set<Any>
    (blackboard.h) on a declared output key, measured in BT.CPP 4.8.2:

    * the value is a ``{key}`` entry's value, or the literal string;
    * a string value into a typed entry (``bool``, ``int``) goes through the entry's string
      converter (it throws where the converter does); into an untyped entry (a string
      variable, ``AnyTypeAllowed``) the converter gives an *empty* value, and the entry is
      left empty;
    * a number from another entry into a typed entry must have the entry's C++ type ("once
      declared, the type of a port shall not change"); into an untyped one it is stored."""
    value, key = payload
    out = dict(bb)
    dst = out[key]
    if value.startswith("{") and value.endswith("}"):
        src = out.get(key_of(value[1:-1]))
        if src is None:
            return ERROR, out, "Can't find the port referred by [value]"
        new: Optional[Value] = src.value
        src_type = src.cpp_type
    else:
        new, src_type = value, None
    if isinstance(new, str):
        if dst.cpp_type is None:
            new = None
        else:
            try:
                new = from_string(dst.cpp_type, new)
            except Fault as f:
                return ERROR, out, f"Can't convert string [{new}]: {f}"
    elif dst.cpp_type is not None and src_type != dst.cpp_type:
        return ERROR, out, (f"Blackboard::set({key}): once declared, the type of a port shall "
                            f"not change")
    out[key] = Entry(new, dst.cpp_type, dst.writes + 1)
    return OK, out, None


def _index(d: Declared, bb: Blackboard, name: str) -> Optional[int]:
    """The domain index of variable ``name`` on ``bb`` (no entry: unset), None outside."""
    e = bb.get(name)
    return d.unset_index if e is None else d.index(e.value)


@dataclass(frozen=True)
class Effect:
    """The script steps of one transition, over the variables they name: (name, index of the
    system's variable, declaration)."""

    steps: tuple[Step, ...]
    vars: tuple[tuple[str, int, Declared], ...]
    enums: tuple[tuple[str, int], ...] = ()
    # the updates are what the first ``upto`` steps leave (None: all of them); the guard is
    # every step's. A transition into a halt takes the steps before the halt; the halt
    # event's transition the rest (the halt event sees the values of its moment)
    upto: Optional[int] = None
    # (bit, key): an "updated" bit of a WasEntryUpdated-like node watching entry ``key``; a
    # step that writes the entry (bumps BT.CPP's sequence_id, ``Entry.writes``) sets it
    watch: tuple[tuple[str, str], ...] = ()
    # where the transition's event ended a tick and the steps go on into the next one: the
    # first ``tick_end`` steps are the ending tick's, and a spec's data atoms read what they
    # leave (the blackboard when ``tickOnce`` returned; docs/semantics.md, reading 14). None:
    # the atoms read the updates (no step after the tick's end writes)
    tick_end: Optional[int] = None
    _cache: dict = field(default_factory=dict, compare=False, hash=False, repr=False)

    @property
    def indices(self) -> tuple[int, ...]:
        return tuple(i for _, i, _ in self.vars)

    @property
    def errors(self) -> bool:
        """Whether the path ends in an error outcome (the tree stops)."""
        return bool(self.steps) and self.steps[-1][2] in STOPS

    def apply(self, vals: tuple[int, ...]) -> Optional[tuple[tuple[int, int], ...]]:
        """None when the guard is false on ``vals``; else the (variable, new index) updates."""
        key = tuple(vals[i] for _, i, _ in self.vars)
        got = self._cache.get(key, 0)
        if got == 0:
            got = self._cache[key] = self._apply(key)[0]
        return got

    def ended(self, vals: tuple[int, ...]) -> tuple[int, ...]:
        """The values at the end of the tick (:attr:`tick_end`) from start values ``vals``
        on which the guard holds: what a spec's data atoms read after the event."""
        if self.tick_end is None:
            got = self.apply(vals) or ()
        else:
            key = tuple(vals[i] for _, i, _ in self.vars)
            got = self._cache.get(("end", key))
            if got is None:
                got = self._cache[("end", key)] = self._apply(key)[2] or ()
        if not got:
            return vals
        out = list(vals)
        for i, k in got:
            out[i] = k
        return tuple(out)

    def explain(self, vals: tuple[int, ...]) -> Optional[str]:
        """The error message of the failing step on ``vals`` (counterexamples), or None."""
        return self._apply(tuple(vals[i] for _, i, _ in self.vars))[1]

    def _apply(self, key: tuple[int, ...]):
        bb = {}
        for (name, _, d), v in zip(self.vars, key):
            e = d.entry(v)
            if e is not None:           # an unset (inferred) variable: no entry
                bb[name] = e
        enums = dict(self.enums)
        message = None
        upto = len(self.steps) if self.upto is None else self.upto
        kept = None                 # the blackboard after the first ``upto`` steps
        ended = None                # ... after the first ``tick_end`` steps
        for n, (kind, payload, want) in enumerate(self.steps):
            if n == upto:
                kept = bb
            if n == self.tick_end:
                ended = bb
            before = {k: bb[k].writes if k in bb else 0 for _, k in self.watch}
            got, bb, message = outcome_of(kind, payload, bb, enums)
            for bit, k in self.watch:       # a write bumped the entry's sequence_id
                if k in bb and bit in bb and bb[k].writes > before[k]:
                    bb[bit] = Entry(1, bb[bit].cpp_type, bb[bit].writes)
            if got != ERROR:
                bad = [name for name, _, d in self.vars if _index(d, bb, name) is None]
                if bad:
                    got = DOMAIN
                    message = (f"{bad[0]} = {bb[bad[0]].value!r} is outside its declared "
                               f"domain")
            if got != want:
                return None, None, None
            if got in STOPS:
                break
        return (self._changes(key, kept if kept is not None else bb), message,
                None if ended is None else self._changes(key, ended))

    def _changes(self, key: tuple[int, ...], bb: Blackboard) -> tuple[tuple[int, int], ...]:
        """The (variable, new index) pairs of ``bb`` against the start indices ``key``."""
        out = []
        for (name, i, d), old in zip(self.vars, key):
            new = _index(d, bb, name)
            if new is not None and new != old:
                out.append((i, new))
        return tuple(out)
