"""Blackboard variables a mission does not declare, inferred from the tree's scripts (issue 18,
item 1), where that is exact: the tree only assigns the variable literals (``x := 3``,
``x = 'kitchen'``) and compares it (``x == 3``, ``x != 'door'``, ``x < y``). Its domain is then
the literals that occur, plus *unset*: the entry does not exist until a script's ``:=``
creates it, and reading it before throws ("Variable not found", BT.CPP 4.8.2's ``ExprName``,
``include/behaviortree_cpp/scripting/operators.hpp``), a reachable error like any other
(docs/blackboard.md, "Inferred variables").

An int literal set ``{0, 5}`` gives the range ``0..5`` (every value is one the literals can
reach or be compared with; a superset is sound); doubles give the doubles (``x := 0.5``),
strings the strings. Any other use (arithmetic, a bare truth value, ``+=``, an assignment from
an expression, assigned literals of two kinds, a SetBlackboard of it) is a located error that
names the variable, the script and the offset of the use, and says what to declare.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import CompileError
from . import ast as A
from .domains import MAX_DOMAIN, Declared


@dataclass
class _Var:
    literals: list = field(default_factory=list)     # every literal it meets
    assigned: list = field(default_factory=list)     # the literals assigned to it
    first: tuple | None = None         # (where, script text, offset) of the first use


def _bad(name: str, why: str, where: dict, text: str, offset: int,
         aliases: dict[str, str] | None = None) -> CompileError:
    via = f" ({aliases[name]})" if aliases and name in aliases else ""
    if "/" in name:     # a <SubTree>'s own entry (smtbt.compiler.scopes): not declarable
        own = name.rsplit("/", 1)[1]
        fix = (f"it is the <SubTree>'s own entry: remap it to a declared variable "
               f"({own}=\"{{{own}}}\" or _autoremap=\"true\" on the <SubTree>)")
    else:
        fix = (f"declare it, e.g. {name} = {{ type = \"int\", min = 0, max = 9 }} or "
               f"{name} = \"bool\"")
    return CompileError(
        f"cannot infer the blackboard variable {name!r}{via}: {why} in script {text!r} at offset "
        f"{offset} (a variable the [blackboard] does not declare is inferred only where the "
        f"tree assigns it literals and compares it); {fix}", **where)


def _key(name: str) -> str:
    return name[1:] if name.startswith("@") else name


def infer(scripts: list[tuple[A.Script, dict]], declared: set[str], enums: set[str],
          blocked: dict[str, str] | None = None,
          readable: frozenset[str] = frozenset(),
          aliases: dict[str, str] | None = None) -> tuple[Declared, ...]:
    """The inferred variables of ``scripts`` ((script, where) pairs: where is the attribute's
    ``source``, ``line``, ``column``), in order of first use; names in ``declared`` or
    ``enums`` are not inferred. ``blocked``: names a node other than a script reads or writes
    (a SetBlackboard, a Switch, a count, a port), with why,
    which cannot be inferred. ``readable``: names that may also be read as a value (a
    ``<SubTree>``'s literal port: it always holds one of its literals, never unset);
    ``aliases``: how a name inside a ``<SubTree>`` reaches a variable, for the errors."""
    found: dict[str, _Var] = {}

    def fresh(name: str) -> bool:
        return name not in enums and _key(name) not in declared

    def note(name: str, where: dict, text: str, offset: int, lit=None) -> None:
        v = found.setdefault(_key(name), _Var())
        if v.first is None:
            v.first = (where, text, offset)
        if lit is not None:
            v.literals.append(lit)

    def visit(e: A.Expr, where: dict, text: str) -> None:
        if isinstance(e, A.Name):
            if fresh(e.name) and _key(e.name) not in readable:
                raise _bad(_key(e.name), "it is read as a value, not compared", where, text,
                           e.pos, aliases)
            return
        if isinstance(e, A.Literal):
            return
        if isinstance(e, A.Assign):
            t = e.target
            if isinstance(t, A.Name) and fresh(t.name):
                if e.op not in (":=", "=") or not isinstance(e.value, A.Literal):
                    raise _bad(_key(t.name), f"it is assigned with {e.op!r} from an "
                               f"expression", where, text, e.pos, aliases)
                note(t.name, where, text, t.pos, e.value.value)
                found[_key(t.name)].assigned.append(e.value.value)
                return
            visit(t, where, text)
            visit(e.value, where, text)
            return
        if isinstance(e, A.Compare):
            for i, o in enumerate(e.operands):
                if isinstance(o, A.Name) and fresh(o.name):
                    note(o.name, where, text, o.pos)
                    near = [e.operands[j] for j in (i - 1, i + 1) if 0 <= j < len(e.operands)]
                    for other in near:
                        if isinstance(other, A.Literal):
                            note(o.name, where, text, o.pos, other.value)
                else:
                    visit(o, where, text)
            return
        for f in ("operand", "left", "right", "cond", "then", "else_"):
            if hasattr(e, f):
                visit(getattr(e, f), where, text)

    for script, where in scripts:
        for st in script.statements:
            visit(st, where, script.text)
    out = []
    for name, v in found.items():
        where, text, offset = v.first
        if blocked and name in blocked:
            raise _bad(name, f"{blocked[name]}, and it is used", where, text, offset, aliases)
        try:
            out.append(_domain(name, v, where, text, offset))
        except CompileError as e:
            if not aliases or name not in aliases:
                raise
            head = f"variable {name!r}:"
            raise CompileError(e.message.replace(head, f"variable {name!r} ({aliases[name]}):",
                                                 1), source=e.source, line=e.line,
                               column=e.column) from None
    return tuple(out)


def _kind(x) -> str:
    return "string" if isinstance(x, str) else "double" if isinstance(x, float) else "int"


def _domain(name: str, v: _Var, where: dict, text: str, offset: int) -> Declared:
    """The variable's domain. Its kind is the assigned literals' (BT.CPP's ``:=`` on a new
    entry stores the literal as it is, and the entry keeps that kind: a double then an int
    converts, an int then a double throws), or, never assigned, the compared ones'; compared
    literals of that kind (an int compared with a double: none) join the values."""
    assigned = {_kind(x) for x in v.assigned}
    if len(assigned) > 1:
        raise _bad(name, "it is assigned literals of two kinds", where, text, offset)
    compared = {_kind(x) for x in v.literals}
    kinds = assigned or compared
    if not kinds:
        raise _bad(name, "it is never assigned or compared with a literal", where, text,
                   offset)
    if len(kinds) > 1:
        raise _bad(name, "it is compared with literals of two kinds and never assigned",
                   where, text, offset)
    kind = kinds.pop()
    if kind == "double":
        lits = [float(x) for x in v.literals if _kind(x) in ("int", "double")]
    else:
        lits = [x for x in v.literals if _kind(x) == kind]
    if kind == "int":
        lo, hi = min(lits), max(lits)
        if hi - lo + 1 > MAX_DOMAIN:
            raise _bad(name, f"its literals span {hi - lo + 1} values (at most {MAX_DOMAIN})",
                       where, text, offset)
        values: tuple = tuple(range(lo, hi + 1))
    elif kind == "double":
        values = tuple(sorted(set(lits)))
    else:
        values = tuple(dict.fromkeys(lits))
    return Declared(name, kind, values, init=len(values), unset=True)
