"""Export a compiled :class:`~smtbt.system.System` as a CSP# model for PAT, in the style of the
paper's Fig. 4 (Hong et al., section 4.1), with the spec as ``#assert P |= ...;``.

As in the figure, every ticked leaf is one guarded event with a program,
``[guard] Event{assignments} -> next``, alternatives are joined by external choice ``[]``, a
condition is a variable (1: holds), each action has a running counter ``n_A`` bounded by the
constant ``N``, and the process ``BT`` is one tick from the root, recursing at the tick's end.
The events, guards, assignments and targets are the system's transitions, nothing else: the
continuation after an event that does not end the tick is written inline, as in the figure,
unless several events lead to the same leaf, which then gets its own process ``L<pc>``.

What the figure leaves out: conditions with no fixed initial value are chosen by ``tau`` events
before the first tick (process ``P``), and volatile conditions by ``tau`` events before every
later tick (process ``Tick``), so that neither is a position of the run. LTL atoms that are
conditions become ``#define`` propositions. ``W`` is written with ``R`` (``a W b = b R (a | b)``).

The ``btcpp`` semantics maps the same way, location by location: every state variable
(``Sequence@3.idx``, an action's progress, ...) is a ``var`` named as an identifier
(``Sequence_3_idx``, its range in a comment), a guard's variable tests join its condition
literals, a transition's updates join its program, and ``BT``/``L<pc>`` is location 0/``pc``.
Every tick-start location has its own process, entered after an event through ``Tick<pc>_0 ...``
(the volatile conditions' choice, as ``Tick`` above; ``Tick`` itself when the tick starts at a
single location). The run starts, after the free conditions' choice, in one of
``System.initial`` (process ``Start``, when there are several; the ``var`` values are the first's).
Halts (``A_h``) and ``idle`` are events like any other; nothing of the system is left out.

With a ``[blackboard]``, the blackboard variables are ``var`` declarations like the nodes'
(PAT's global variables rather than process parameters: every process reads and writes them,
as every node counter; a variable's value is the index of its value in the declared domain),
and a transition's script steps, which CSP# has no language for, are a table of values
(:func:`.script_tables.script_table`, the one evaluator the engines read): one alternative per
row, the row's start values joining the guard (``[... && battery == 3]``) and its writes the
program, after the updates. A spec's data atom (``{battery} < 20``) is a ``var data<k>``
(1: holds) that every event's program assigns, as Promela's bool: each alternative is split
on the atom's value after the event, a test over the state before it (the row fixes the values
its steps leave, or at a tick's end the values the ending tick left, ``Effect.tick_end``; no
step writes the atom's other variables), so ``[... && (battery <= 19)] e{...; data0 = 1;}``
and ``[... && !(battery <= 19)] e{...; data0 = 0;}``; at most :data:`MAX_SPLIT` atoms.

PAT was not available to test this output; the tests interpret it with a small CSP# reader and
compare its traces with the system's.
"""

from __future__ import annotations

import re

from .. import logic as L
from ..errors import SmtbtError
from ..system import System, Transition
from ..tree import to_text
from .script_tables import after_values, atom_cases, data_system, script_table

__all__ = ["to_csp", "export", "Names"]

_RESERVED = frozenset("""
    var if else while case default Skip Stop tau true false channel define assert atomic
    include import alphabet enum call new ifa ifb X U R V G F BT P Tick Init Start
    deadlockfree nonterminating divergencefree deterministic reaches refines with
""".split())
_INLINE_LIMIT = 300     # more locations than this: one process per location, no inlining
MAX_SPLIT = 4           # data atoms of one spec (each doubles an event's alternatives)


class Names:
    """PAT identifiers of conditions, variables (``counters``), events and condition
    propositions: a name that is not an identifier has its other characters replaced by ``_``."""

    def __init__(self, system: System) -> None:
        taken = set(_RESERVED)

        def fresh(name: str) -> str:
            out = re.sub(r"[^A-Za-z0-9_]", "_", name)
            out = out if re.match(r"[A-Za-z_]", out) else "v" + out
            while out in taken or re.fullmatch(r"L\d+|Init\d+|Tick\d+(_\d+)?", out):
                out += "_"
            taken.add(out)
            return out

        derived = {c for c, _ in system.derived}
        self.conds = {}
        for c in system.conditions:      # a data atom ({battery} < 20) is a var data<k>
            self.conds[c] = fresh(f"data{len(self.conds)}" if c in derived else c)
        self.counters = [fresh(v.name) for v in system.variables]
        self.events = {e: fresh(e) for e in system.events}
        self.props = {c: fresh((self.conds[c] if c in derived else c) + "_holds")
                      for c in system.conditions}
        self.bound = fresh("N")


def _bound(system: System) -> int:
    """The paper's N: every counter ranges over 0..N."""
    return system.mission.running_bound


def _guard(t: Transition, system: System, names: Names, script: tuple = ()) -> str:
    lits = [f"{names.conds[c]} == {1 if v else 0}" for c, v in t.guard.literals]
    parts = []
    if t.guard.holds:
        parts += lits
    elif lits:
        parts.append("!(" + " && ".join(lits) + ")")
    else:
        parts.append("false")
    paper = system.rules.action_counters
    tests = [f"{names.counters[k]} < {names.bound}" if paper and op == "<" and
             v == _bound(system) else f"{names.counters[k]} {op} {v}"
             for k, op, v in t.guard.tests]
    tests += [f"{names.counters[k]} {op} {v}" for k, op, v in script]
    return " && ".join(tests + parts) or "true"


def _program(t: Transition, names: Names, script: tuple = (), atoms: str = "") -> str:
    out = [f"{names.conds[c]} = {1 if v else 0};" for c, v in t.sets]
    for k, op, v in t.updates:
        n = names.counters[k]
        out.append(f"{n} = {n} + {v};" if op == "+" else f"{n} = {v};")
    out += [f"{names.counters[k]} = {v};" for k, v in script]   # after the updates
    if atoms:
        out.append(atoms.strip())                               # the data atoms after it
    return "{" + " ".join(out) + "}" if out else ""


def _atom_splits(t: Transition, system: System, names: Names, row, cache: dict
                 ) -> list[tuple[str, str]]:
    """Per combination of the data atoms' values after ``t`` (one row): the guard that
    selects it (over the state before the event) and the program that writes it."""
    splits = [("", "")]
    fixed = after_values(t, system, row) if system.derived else {}
    for c, e in system.derived:
        at = {i: v for i, v in fixed.items() if i in e.indices}
        key = (c, tuple(sorted(at.items())))
        if key not in cache:
            cache[key] = atom_cases(e, system, at, names.counters.__getitem__)
        expr = cache[key]
        var = names.conds[c]
        ways = [("", 1)] if expr == "true" else [("", 0)] if expr == "false" else \
            [(f" && ({expr})", 1), (f" && !({expr})", 0)]
        splits = [(g + w, p + f" {var} = {v};") for g, p in splits for w, v in ways]
    return splits


def to_csp(system: System, formula: L.Formula | None = None,
           spec_source: str | None = None) -> str:
    """The CSP# text of ``system`` (with ``#assert P |= formula;``); pure, deterministic.
    A data atom of ``formula`` over too many valuations is refused at its position in
    ``spec_source``."""
    if formula is not None:
        system = data_system(system, {"spec": formula}, "the csp export", spec_source)
        if len(system.derived) > MAX_SPLIT:
            raise SmtbtError(f"the csp export splits every event on the value of each data "
                             f"atom, and the spec has {len(system.derived)} (more than "
                             f"{MAX_SPLIT}): use --format promela")
    names = Names(system)
    paper = system.rules.action_counters
    starts = [loc.index for loc in system.locations if loc.tick_start]
    rows = {id(t): script_table(t, system, "the csp export") for t in system.transitions}
    cache: dict = {}
    incoming = [0] * len(system.locations)
    for t in system.transitions:
        if not system.locations[t.target].tick_start:
            incoming[t.target] += len(rows[id(t)])
    share_all = len(system.locations) > _INLINE_LIMIT
    own = {pc for pc, _ in system.initial} | set(starts)   # processes of their own
    shared = {pc for pc in range(1, len(system.locations))
              if share_all or incoming[pc] > 1 or pc in own}

    def proc(pc: int) -> str:
        return "BT" if pc == 0 else f"L{pc}"

    def enter(pc: int) -> str:
        """The process a transition into tick-start location ``pc`` continues with."""
        if not system.volatile:
            return proc(pc)
        return "Tick" if len(starts) == 1 else f"Tick{pc}_0"

    def body(pc: int, indent: int) -> str:
        pad = " " * indent
        alts = []
        for t in system.outgoing(pc):
            if not rows[id(t)]:      # script steps no start values satisfy: never fires
                continue
            if system.locations[t.target].tick_start:
                nxt = enter(t.target)
            elif t.target in shared or t.target == 0:    # (0: BT, a stop at the root)
                nxt = proc(t.target)
            else:
                inner = indent + 4
                nxt = "\n" + " " * inner + "(" + body(t.target, inner + 1) + ")"
            arrow = "->" if nxt.startswith("\n") else "-> "
            for row in rows[id(t)]:
                tests, writes = row
                for guard, sets in _atom_splits(t, system, names, row, cache):
                    alts.append(f"([{_guard(t, system, names, tests)}{guard}] "
                                f"{names.events[t.event]}{_program(t, names, writes, sets)} "
                                f"{arrow}{nxt})")
        return f"\n{pad}[] ".join(alts)

    m = system.mission
    if paper:
        out = [f"// CSP# model for PAT, generated by smtbt for mission {m.name!r}",
               f"// in the style of Hong et al., Fig. 4. Tree: {to_text(system.tree)}",
               "// A condition variable is 1 when the condition holds; n_A counts the ticks the",
               "// action A has been running. BT is one tick from the root.", ""]
    else:
        out = [f"// CSP# model for PAT, generated by smtbt for mission {m.name!r}",
               f"// under the {system.semantics} semantics, in the style of Hong et al., Fig. 4. "
               f"Tree: {to_text(system.tree)}",
               "// A condition variable is 1 when the condition holds; the other variables are",
               "// the nodes' state. L<n> (BT: n = 0) offers the events of location n."]
        if system.unmodelled:
            out.append("// Not modelled: " + ", ".join(system.unmodelled))
        out.append("")
    derived = dict(system.derived)
    for c, init in zip(system.conditions, system.init):
        note = "any initial value, chosen in P" if init is None else "condition"
        if c in derived:
            note = f"the data atom {c}, after each event"
        if c in system.volatile:
            note += "; volatile: may change before every tick"
        out.append(f"var {names.conds[c]} = {1 if init else 0}; // {note}")
    first = system.initial[0][1]
    board = {d.name for d in m.blackboard or ()}
    for k, v in enumerate(system.variables):
        note = f"ticks {v.name[2:]} has been running" if paper else f"{v.name}: 0..{v.size - 1}"
        if v.name in board:
            note += " (a blackboard variable: the index of its value)"
        out.append(f"var {names.counters[k]} = {first[k]}; // {note}")
    if paper:
        out.append(f"#define {names.bound} {_bound(system)}; // an action runs at most "
                   f"{names.bound} ticks in a row")
    out.append("")
    for pc in [0] + sorted(shared):
        out.append(f"{proc(pc)} = " + body(pc, len(proc(pc)) + 1) + ";")
        out.append("")
    start = proc(system.initial[0][0]) if len(system.initial) == 1 else "Start"
    free = [names.conds[c] for c, v in zip(system.conditions, system.init) if v is None]
    if free:
        out += _choices("Init", free, start) + [""]
    if start == "Start":
        alts = []
        for pc, values in system.initial:
            sets = " ".join(f"{names.counters[k]} = {x};"
                            for k, x in enumerate(values) if x != first[k])
            alts.append(f"(tau{{{sets}}} -> {proc(pc)})" if sets else f"(tau -> {proc(pc)})")
        out += ["// the run starts in one of the system's initial states",
                "Start = " + "\n      [] ".join(alts) + ";", ""]
    vol = [names.conds[c] for c in system.volatile]
    if vol and len(starts) == 1:
        out.append("Tick = Tick0; // a tick starts: volatile conditions take any value")
        out += _choices("Tick", vol, proc(starts[0])) + [""]
    elif vol and starts:
        out.append("// Tick<n>_0: a tick starts at L<n>: volatile conditions take any value")
        for pc in starts:
            out += _choices(f"Tick{pc}_", vol, proc(pc))
        out.append("")
    out.append(f"P = {'Init0' if free else start};")
    if formula is not None:
        used = sorted({a.name for a in L.atoms(formula) if a.name in names.conds})
        out.append("")
        for c in used:
            out.append(f"#define {names.props[c]} ({names.conds[c]} == 1);")
        out.append(f"#assert P |= {pat_ltl(formula, names)};")
    return "\n".join(out) + "\n"


def _choices(prefix: str, variables: list[str], then: str) -> list[str]:
    """Processes ``prefix0, prefix1, ...`` choosing each variable's value by tau events, then
    ``then``."""
    out = []
    for i, v in enumerate(variables):
        nxt = f"{prefix}{i + 1}" if i + 1 < len(variables) else then
        out.append(f"{prefix}{i} = (tau{{{v} = 0;}} -> {nxt}) [] (tau{{{v} = 1;}} -> {nxt});")
    return out


_BIN = {"&": "&&", "|": "||", "->": "->", "<->": "<->", "U": "U", "R": "R"}


def _p(text: str) -> str:
    """Parenthesise a subformula unless it is an atom or a negated atom."""
    return text if re.fullmatch(r"!?\w+", text) else f"({text})"


def pat_ltl(f: L.Formula, names: Names) -> str:
    """PAT's spelling of an LTL formula (``[]``, ``<>``, ``X``, ``U``, ``R``)."""
    if isinstance(f, L.Const):
        return "true" if f.value else "false"
    if isinstance(f, L.Atom):
        if f.name in names.events:
            return names.events[f.name]
        if f.name in names.props:
            return names.props[f.name]
        raise SmtbtError(f"atom {f.name!r} is neither an event nor a condition of the mission")
    if isinstance(f, L.Not):
        return f"!{_p(pat_ltl(f.arg, names))}"
    if isinstance(f, L.Next):
        return f"X {_p(pat_ltl(f.arg, names))}"
    if isinstance(f, L.Finally):
        return f"<> {_p(pat_ltl(f.arg, names))}"
    if isinstance(f, L.Globally):
        return f"[] {_p(pat_ltl(f.arg, names))}"
    if isinstance(f, L.Binary):
        a, b = _p(pat_ltl(f.left, names)), _p(pat_ltl(f.right, names))
        if f.op == "W":
            return f"{b} R ({a} || {b})"
        if f.op not in _BIN:
            raise SmtbtError(f"internal: unknown LTL operator {f.op!r}")
        return f"{a} {_BIN[f.op]} {b}"
    raise SmtbtError(f"internal: not a formula: {f!r}")


def export(system: System, formula: L.Formula, spec_source: str | None = None) -> str:
    """The registry's entry point: the model with ``#assert P |= formula;``."""
    return to_csp(system, formula, spec_source)
