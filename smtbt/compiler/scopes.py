"""A ``<SubTree>``'s blackboard, resolved when compiling: every name a script or a port uses
inside a subtree is the real variable it reaches, so a subtree adds no state of its own.

BehaviorTree.CPP 4.8.2 gives each ``<SubTree>`` a new blackboard whose parent is the
caller's (``XMLParser::PImpl::recursivelyCreateSubtree``, ``src/xml_parsing.cpp`` 919-995):

* ``a="{b}"`` (and ``a="{=}"``, which is ``a="{a}"``, 929-932): ``addSubtreeRemapping(a, b)``,
  so ``a`` inside is the caller's ``b``, resolved in the caller's own scope (981-987);
* ``c="text"``: ``new_bb->set(c, std::string(text))`` with autoremapping off (988-995): a
  string entry ``c`` of the subtree's own, in an untyped entry (``Blackboard::set``,
  ``include/behaviortree_cpp/blackboard.h`` 202-236);
* ``_autoremap="true"`` (``convertFromString<bool>``, 934-940): every other name not starting
  with ``_`` is the caller's;
* anything else is the subtree's own: a new entry the first ``:=`` creates there.

``Blackboard::getEntry`` (``src/blackboard.cpp`` 46-78) looks in the subtree's storage first,
then the remapping, then autoremapping; ``createEntryImpl`` (216-269) follows the same order,
so ``:=`` of a remapped or autoremapped name creates the entry in the caller's blackboard.
``@key`` is always the root blackboard's ``key`` (49-53, 144-158). The subtree's storage holds
only its literals and the names neither remapped nor autoremapped (an entry the first ``:=``
creates locally), so the order of look-up decides nothing else: the resolution is static.

A subtree's own variable is named by its path: ``Sub/x`` for ``x`` inside the first
``<SubTree ID="Sub">`` under the root, ``Sub#2/x`` in the second, ``Outer/Sub/x`` nested.
``/`` occurs in no script name, so no declared variable is ever one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Mapping

from ..errors import CompileError
from ..nodes import lookup
from ..script import ast as A
from ..tree import Leaf, Node, Tree, located

# convertFromString<bool> (src/basic_types.cpp): what _autoremap accepts
BOOL_TEXT = _BOOL = {"true": True, "TRUE": True, "True": True, "1": True,
         "false": False, "FALSE": False, "False": False, "0": False}


@dataclass(frozen=True)
class Scope:
    """One ``<SubTree>``'s blackboard: its remappings (name -> the caller's name as written,
    ``@`` kept), its literals (name -> the string), autoremapping, the caller's scope (None:
    the root) and the prefix of its own variables."""

    remaps: Mapping[str, str]
    literals: Mapping[str, str]
    autoremap: bool
    parent: "Scope | None"
    prefix: str
    where: dict = field(compare=False, hash=False, default_factory=dict)
    tree_id: str = ""


ROOT: Scope | None = None


def resolve(scope: Scope | None, name: str) -> str:
    """The variable a name reaches from ``scope`` (BT.CPP's ``getEntry`` look-up order)."""
    if name.startswith("@"):
        return name[1:]
    if scope is None:
        return name
    if name in scope.literals:
        return scope.prefix + name
    if name in scope.remaps:
        return resolve(scope.parent, scope.remaps[name])
    if scope.autoremap and not name.startswith("_"):
        return resolve(scope.parent, name)
    return scope.prefix + name


def through(scope: Scope | None, name: str) -> list[str]:
    """How ``name`` reaches its variable, for messages: one phrase per SubTree it crosses."""
    out = []
    while scope is not None and not name.startswith("@"):
        if name in scope.literals or (name not in scope.remaps and not (
                scope.autoremap and not name.startswith("_"))):
            break
        how = "remaps" if name in scope.remaps else "autoremaps"
        new = scope.remaps.get(name, name)
        line = scope.where.get("line")
        out.append(f"<SubTree ID={scope.tree_id!r}>{f' (line {line})' if line else ''} {how} "
                   f"{name!r} to {new!r}")
        name, scope = new, scope.parent
    return out


def local(scope: Scope | None, name: str) -> bool:
    """Does ``name`` reach a subtree's own entry (not the root's)?"""
    return scope is not None and "/" in resolve(scope, name)


def crosses(scope: Scope | None, name: str) -> bool:
    """Does ``name`` reach its entry through a remapping or autoremapping (a caller's entry
    seen from a subtree)? ``Blackboard::set`` then creates through ``createEntryImpl``, which
    a SetBlackboard inside a subtree is not modelled for."""
    return bool(through(scope, name))


class Scopes:
    """Makes the scope of each ``<SubTree>`` met in a walk (preorder, children in order, so
    two walks of one tree name the same variables) and collects the subtrees' literal
    variables."""

    def __init__(self, source: str | None = None) -> None:
        self.source = source
        self._count: dict[tuple[str, str], int] = {}
        self.literals: dict[str, str] = {}       # variable -> the string the SubTree sets
        self.where: dict[str, dict] = {}         # variable -> where its SubTree is

    def enter(self, scope: Scope | None, t: Node) -> Scope | None:
        """The scope inside SubTree node ``t`` called from ``scope`` (``scope`` itself for a
        3.8 ``<SubTree __shared_blackboard="true">``)."""
        where = located(t.pos, self.source)
        tid = t.attr("ID") or ""
        ntype = lookup(t.kind)
        how = ntype.blackboard if ntype is not None else "4"
        other = dict(ntype.other_ports) if ntype is not None else {}
        for key, value in t.attrs:
            if key in other:
                raise CompileError(f"<{t.kind} ID={tid!r}> {key}={value!r}: {key} is "
                                   f"{other[key]}", **where)
        if how == "3" and _bool(t, "__shared_blackboard", where):
            return scope
        outer = scope.prefix if scope is not None else ""
        n = self._count[(outer, tid)] = self._count.get((outer, tid), 0) + 1
        prefix = f"{outer}{tid}{'' if n == 1 else f'#{n}'}/"
        remaps, literals, auto = {}, {}, False
        if how != "4":
            remaps, literals, auto = _v3_blackboard(t, how, where)
        for key, value in t.attrs if how == "4" else ():
            if value == "{=}":
                value = "{" + key + "}"
            if key == "_autoremap":
                if value not in _BOOL:
                    raise CompileError(f"<SubTree ID={tid!r}> _autoremap={value!r}: not a bool "
                                       f"(BT.CPP's convertFromString<bool> takes true, false, "
                                       f"1, 0, TRUE, FALSE, True, False)", **where)
                auto = _BOOL[value]
                continue
            if not _port(key):
                continue
            if len(value) >= 3 and value.startswith("{") and value.endswith("}"):
                remaps[key] = value[1:-1]
            else:
                literals[key] = value
        out = Scope(remaps, literals, auto, scope, prefix, where, tid)
        for key, value in literals.items():
            self.literals[prefix + key] = value
            self.where[prefix + key] = where
        return out


def _bool(t: Node, key: str, where: dict) -> bool:
    """A SubTree's bool attribute as 3.8's ``convertFromString<bool>`` reads it (absent:
    False); a text it throws on is refused."""
    value = t.attr(key)
    if value is None:
        return False
    if value not in _BOOL:  # the same at 3.8.7 (src/basic_types.cpp 178-206)
        raise CompileError(f"<{t.kind} ID={t.attr('ID')!r}> {key}={value!r}: not a bool (BT.CPP "
                           f"3.8's convertFromString<bool> takes true, false, 1, 0, TRUE, "
                           f"FALSE, True, False)", **where)
    return _BOOL[value]


def _v3_blackboard(t: Node, how: str, where: dict) -> tuple[dict, dict, bool]:
    """(remaps, literals, autoremap) of a 3.8 ``<SubTree>`` (``how`` "3") or
    ``<SubTreePlus>`` ("3+"): 3.8.7 ``src/xml_parsing.cpp`` 677-745. Every attribute but
    ``ID``, ``name`` and ``_description`` (``IsReservedPortname``) is read: a SubTree's
    ``addSubtreeRemapping(name, value)`` names the caller's entry by the value as written,
    so ``goal="target"`` is the caller's ``target`` and ``goal="{target}"`` would be an entry
    named ``{target}``, refused here; a SubTreePlus remaps ``{key}``, sets a literal as a
    string entry of its own and reads ``__autoremap``."""
    remaps, literals, auto = {}, {}, False
    tid = t.attr("ID")
    for key, value in t.attrs:
        if key in ("ID", "name", "_description") or key == "__shared_blackboard":
            continue
        braces = len(value) >= 3 and value.startswith("{") and value.endswith("}")
        if how == "3":
            if braces:
                raise CompileError(
                    f"<SubTree ID={tid!r}> {key}={value!r}: BT.CPP 3.8's <SubTree> remaps "
                    f"{key} to the caller's entry named by the value as written, braces "
                    f"included; write {key}=\"{value[1:-1]}\" (or use <SubTreePlus>)", **where)
            remaps[key] = value
        elif key == "__autoremap":
            auto = _bool(t, key, where)
        elif braces:
            remaps[key] = value[1:-1]
        else:
            literals[key] = value
    return remaps, literals, auto


def is_subtree(kind: str) -> bool:
    """Is ``kind`` a node that gives its subtree a blackboard (SubTree, 3.8's SubTreePlus)?"""
    ntype = lookup(kind)
    return ntype is not None and bool(ntype.blackboard)


def scoped(tree: Tree, scopes: Scopes) -> Iterator[tuple[Leaf | Node, Scope | None]]:
    """Every node and leaf of ``tree`` in document order, with the blackboard scope it reads
    (a ``<SubTree>``'s children in the one ``scopes`` makes for it)."""
    stack: list = [(tree, ROOT)]
    while stack:
        t, scope = stack.pop()
        if not isinstance(t, (Leaf, Node)):
            continue
        yield t, scope
        if isinstance(t, Node):
            inner = scopes.enter(scope, t) if is_subtree(t.kind) else scope
            stack.extend((c, inner) for c in reversed(t.children))


def _port(key: str) -> bool:
    from ..nodes.attributes import is_port_name
    return is_port_name(key)


def rename(script: A.Script, scope: Scope | None, enums=frozenset()) -> A.Script:
    """``script`` with every name the variable it reaches (no ``@``: a resolved name is the
    root's or a subtree's own) but the scripting enums (``enums``: read before any entry);
    the root's scripts are left as written."""
    if scope is None:
        return script
    return substitute(script, lambda n: n if n in enums else resolve(scope, n))


def substitute(script: A.Script, new) -> A.Script:
    """``script`` with each name ``n`` replaced by ``new(n)``."""
    def go(e):
        if isinstance(e, A.Name):
            return A.Name(new(e.name), e.pos)
        if isinstance(e, A.Literal):
            return e
        if isinstance(e, A.Unary):
            return A.Unary(e.op, go(e.operand), e.pos)
        if isinstance(e, A.Binary):
            return A.Binary(e.op, go(e.left), go(e.right), e.pos)
        if isinstance(e, A.Compare):
            return A.Compare(e.ops, tuple(go(o) for o in e.operands), e.pos)
        if isinstance(e, A.Conditional):
            return A.Conditional(go(e.cond), go(e.then), go(e.else_), e.pos)
        return A.Assign(e.op, go(e.target), go(e.value), e.pos)
    return A.Script(tuple(go(s) for s in script.statements), script.text)
