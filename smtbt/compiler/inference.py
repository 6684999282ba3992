"""The blackboard variables a tree's scripts infer (:mod:`smtbt.script.infer`), read off the
tree with every name resolved through the ``<SubTree>`` scopes (:mod:`.scopes`), and which
names are not inferred because a node other than a script reads or writes them."""

from __future__ import annotations

from dataclasses import replace

from ..errors import CompileError
from ..mission import Mission
from ..script import ast as A
from ..script import parse_script
from ..script.domains import enums
from ..script.infer import infer
from ..tree import Leaf, Node, located
from .scopes import Scopes, is_subtree, rename, resolve, scoped, through
from .scripts import ATTRS, KINDS, POST, PRE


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
    scripts, blocked, _, _ = _scripts(tree, None)
    return bool(scripts) or any(why != _PORT for why in blocked.values())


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


_NOT_INFERRED = {"SetBlackboard": ("value", "output_key"), "UnsetBlackboard": ("key",),
                 **{f"Switch{n}": ("variable",) for n in range(2, 7)}}
_COUNTS = {"Repeat": ("num_cycles",), "RetryUntilSuccessful": ("num_attempts",)}
# why a name is not inferred (the text of infer's error)
_WHY = {"SetBlackboard": "a SetBlackboard writes or reads it",
        "UnsetBlackboard": "an UnsetBlackboard erases it",
        **{f"Switch{n}": "a Switch reads it" for n in range(2, 7)},
        "Repeat": "a Repeat reads its count from it",
        "RetryUntilSuccessful": "a RetryUntilSuccessful reads its count from it"}
_PORT = ("a port names it (BT.CPP creates the entry with the tree, and smtbt does not model "
         "ports yet)")


def _scripts(tree, source: str | None, parse: bool = False, names_enum=frozenset()):
    """(the scripts of the tree's script nodes and pre/post attributes, as (code or parsed
    script, where) pairs, a parsed one's names resolved through the ``<SubTree>`` scopes
    (:mod:`.scopes`); the names read or written other than by a script -- SetBlackboard,
    UnsetBlackboard, a Switch's variable, a count read from the blackboard, a port -- with
    why they are not inferred; the subtrees' literal variables, with where they are set)."""
    scripts, blocked, via = [], {}, {}
    scopes = Scopes(source)
    for t, scope in scoped(tree, scopes):
        name = t.name if isinstance(t, Leaf) else t.kind
        where = located(t.pos, source)
        codes = [t.attr(key) for key in PRE + POST if t.attr(key)]
        # names read or written other than by a script: declared, never inferred
        for key in _NOT_INFERRED.get(name, ()) + _COUNTS.get(name, ()):
            v = t.attr(key) or ""
            if name in _NOT_INFERRED or (v.startswith("{") and v.endswith("}")):
                blocked[resolve(scope, v.strip("{}"))] = _WHY[name]
        # a port remapped to an entry ({goal}): BT.CPP creates the entry when it creates the
        # tree, so a script's "=" on it does not throw as on a missing one; ports are not
        # modelled yet, so such a name is declared, never inferred. A SubTree's remapping
        # creates no entry (recursivelyCreateSubtree, xml_parsing.cpp 980-995): modelled.
        script_attrs = set(PRE + POST) | set(ATTRS.get(name, ()) if name in KINDS else ())
        if not is_subtree(name):
            for key, v in t.attrs:
                if key not in script_attrs and v.startswith("{") and v.endswith("}"):
                    blocked.setdefault(resolve(scope, v.strip("{}")), _PORT)
        if name in KINDS and name not in _NOT_INFERRED and t.attr(ATTRS[name][0]):
            codes.insert(0, t.attr(ATTRS[name][0]))
        parsed = [parse_script(c, **where) for c in codes] if parse else []
        for sc in parsed:           # how a name inside a SubTree reaches its variable
            for n in A.names(sc):
                if scope is not None and n not in names_enum and through(scope, n):
                    via.setdefault(resolve(scope, n), f"{n!r} in the subtree: "
                                   + "; ".join(through(scope, n)))
        scripts += [(rename(sc, scope, names_enum), where) for sc in parsed] if parse else \
            [(c, where) for c in codes]
    literals = {k: (v, scopes.where[k]) for k, v in scopes.literals.items()}
    return scripts, blocked, literals, via


def inferred_variables(tree, declared: tuple, source: str | None = None) -> tuple:
    """The variables the tree's scripts infer beyond ``declared`` (:mod:`smtbt.script.infer`),
    or a located error naming one that cannot be inferred. A ``<SubTree>``'s literal
    (``c="text"``) is its own string variable that starts as the text (never unset), where a
    script inside uses it."""
    names_enum = frozenset(enums(declared))
    scripts, blocked, literals, via = _scripts(tree, source, parse=True,
                                               names_enum=names_enum)
    used = set().union(*(A.names(sc) for sc, _ in scripts)) if scripts else set()
    start = []
    for var, (text, where) in literals.items():
        if var in used:       # BT.CPP's new_bb->set(c, std::string(text)) before the tick
            key = var.rsplit("/", 1)[1]
            start.append((A.Script((A.Assign(":=", A.Name(var, 0), A.Literal(text, 0), 0),),
                                   f'{key}="{text}"'), where))
    found = infer(start + scripts, {d.name for d in declared}, set(names_enum), blocked,
                  frozenset(literals), via)
    out = []
    for d in found:
        if d.name in literals and d.name in used:
            text = literals[d.name][0]
            if d.type != "string":
                raise CompileError(f"the <SubTree>'s literal {d.name.rsplit('/', 1)[1]}="
                                   f"{text!r} is a string entry, and its scripts assign it "
                                   f"a {d.type} (not modelled)", **literals[d.name][1])
            d = replace(d, init=d.values.index(text), unset=False)
        out.append(d)
    return tuple(out)
