"""The blackboard variables ``smtbt init`` declares: counts read from the blackboard, and the
script variables that cannot be inferred, each with a small domain said in a comment.

``Repeat num_cycles="{n}"`` and ``RetryUntilSuccessful num_attempts="{n}"`` read their count
from an entry that the application (or a leaf's output port) writes; the compiler refuses such
a tree unless the mission's ``[blackboard]`` declares ``n`` (docs/blackboard.md, "Counts read
from the blackboard"). Init declares each one as a free int of :data:`LOW` .. :data:`HIGH`:
-1 (forever), 0 (the node returns at once without ticking its child) and 1 to 3 ticks of the
child, every value a possible start, so a verdict covers each of those counts (a count's range
costs the compiler no transitions; its values multiply the start states). A leaf whose port
names the entry may write it: its action gets ``outputs = { port = "*" }`` (any value of the
domain when it succeeds), unless Groot2's ``<TreeNodesModel>`` says the port is an input.

An entry is left undeclared, with the reason, where anything else names it: a script (a
script assigning a count outside the domain would stop the run), another library node
(SetBlackboard, a Loop, ...), or where it is a ``<SubTree>``'s own entry, which no application
writes before the first tick.

A script variable that inference (:mod:`smtbt.script.infer`) refuses (``msg := @msg``,
``prev = event_id``, a name a leaf's port also names) is declared too where the tree's scripts
give it literals of one kind, each the whole right side of an assignment or one side of a
comparison, and every assignment to it is a literal or a variable's value (:func:`guess`): a string gets those strings and :data:`OTHER`, an int their range
and one more, a Boolean both values; the application is assumed to write it before the first
tick, with any of them. One whose values come only from expressions (``text := 'a' + name``)
is not guessed: its refusal stands, located, with inference's reason.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

from .compiler.inference import inferred_variables
from .compiler.scopes import Scopes, is_subtree, resolve, scoped
from .errors import SmtbtError
from .nodes import lookup
from .script.domains import Declared, declare
from .tree import Leaf, Node, Tree

COUNT_PORTS = {"Repeat": "num_cycles", "RetryUntilSuccessful": "num_attempts"}
LOW, HIGH = -1, 3
_ENTRY = re.compile(r"\s*\{([^{}]+)\}\s*")
_WORD = re.compile(r"@?[A-Za-z_][\w]*")


@dataclass
class Count:
    """One entry a Repeat or RetryUntilSuccessful reads as its count."""

    name: str                                   # the entry, through the SubTree remappings
    readers: list[str] = field(default_factory=list)     # "Repeat num_cycles (line 6)"
    writers: list[tuple[str, str]] = field(default_factory=list)   # (leaf, port) naming it
    others: list[str] = field(default_factory=list)       # what else names it: not declared

    @property
    def declared(self) -> bool:
        return not self.others

    def declaration(self) -> str:
        return f'{self.name} = {{ type = "int", min = {LOW}, max = {HIGH} }}'


def counts(tree: Tree, source: str | None = None) -> list[Count]:
    """The count entries of ``tree``, in document order, each with the leaves whose ports name
    it and anything else that names it."""
    found: dict[str, Count] = {}
    named: list[tuple[str, str, str, str | None]] = []   # (entry or word, how, node, port)
    for t, scope in scoped(tree, Scopes(source)):
        kind = t.name if isinstance(t, Leaf) else t.kind
        line = f" (line {t.pos.line})" if t.pos else ""
        mission_leaf = isinstance(t, Leaf) and lookup(t.name) is None
        for key, value in t.attrs:
            m = _ENTRY.fullmatch(value)
            if m:
                entry = resolve(scope, key if m.group(1).strip() == "=" else m.group(1).strip())
                if COUNT_PORTS.get(kind) == key and isinstance(t, Node):
                    found.setdefault(entry, Count(entry)).readers.append(
                        f"{kind} {key}{line}")
                elif not is_subtree(kind):       # a remapping is no use of the entry
                    named.append((entry, f"{kind}.{key}{line}", kind,
                                  key if mission_leaf else None))
            elif not (mission_leaf or key in ("name", "ID")):
                # a script, a library node's key (SetBlackboard output_key="n"): any word
                for word in _WORD.findall(value):
                    named.append((resolve(scope, word), f"{kind}.{key}{line}", kind, None))
    for entry, how, kind, port in named:
        c = found.get(entry)
        if c is None:
            continue
        if port is not None:
            c.writers.append((kind, port))
        else:
            c.others.append(how)
    for c in found.values():
        if "/" in c.name:
            c.others.insert(0, "it is a <SubTree>'s own entry")
    return list(found.values())


def count_note(c: Count) -> str:
    """The comment init writes before a count's declaration (or instead of it)."""
    readers = ", ".join(c.readers)
    if not c.declared:
        return (f"{c.name}: read as a count by {readers}; not declared, as "
                f"{'; '.join(c.others)} names it too: declare it, e.g. {c.declaration()}")
    writers = (f"; {', '.join(f'{leaf}.{port}' for leaf, port in c.writers)} may write it"
               if c.writers else "")
    return (f"{c.name}: read as a count by {readers}{writers}. A small domain, any of it at "
            f"the start: {LOW} (forever), 0 (the node returns at once) and 1 to {HIGH}; widen "
            f"max to check larger counts (docs/blackboard.md, 'Counts read from the "
            f"blackboard')")


def count_writes(found: list[Count], ports: dict[str, list[str]]) -> dict[str, list[str]]:
    """Per mission action (``ports``: each action's ``<TreeNodesModel>`` ports, as "input x",
    "output y", "inout z"), its ports that name a declared count and may write it: all but
    those the model declares input ports only."""
    out: dict[str, list[str]] = {}
    for c in found:
        if not c.declared:
            continue
        for leaf, port in c.writers:
            declared = ports.get(leaf)
            if declared is None or (f"input {port}" in declared
                                    and not {f"output {port}", f"inout {port}"} & set(declared)):
                continue
            if port not in out.setdefault(leaf, []):
                out[leaf].append(port)
    return out


OTHER = "(another value)"      # a guessed string variable's value that no literal names
MAX_GUESSES = 12
_LIT = r"('[^']*'|-?\d+(?:\.\d+)?|true|false)"
_REFUSED = re.compile(r"cannot infer the blackboard variable '([^'/]+)'")


@dataclass(frozen=True)
class Guess:
    """A declaration init guessed from the tree's literals: its TOML value and its reason."""

    declared: Declared
    toml: str
    why: str


def _texts(tree: Tree) -> list[str]:
    out, stack = [], [tree]
    while stack:
        t = stack.pop()
        out += [v for _, v in getattr(t, "attrs", ())]
        if isinstance(t, Node):
            stack.extend(reversed(t.children))
    return out


def literals(name: str, texts: list[str]) -> list[str]:
    """The literals the tree's scripts give ``name``: each the whole right side of an
    assignment, or a side of a comparison with it."""
    v = rf"(?<![\w@])@?{re.escape(name)}(?![\w])"
    patterns = (rf"{v}\s*(?::=|=(?!=))\s*{_LIT}\s*(?=;|&&|\|\||$)",
                rf"{v}\s*(?:==|!=|<=|>=|<|>)\s*{_LIT}",
                rf"{_LIT}\s*(?:==|!=|<=|>=|<|>)\s*{v}")
    out: list[str] = []
    for text in texts:
        for p in patterns:
            out += re.findall(p, text, re.M)
    return out


def plain(name: str, texts: list[str]) -> bool:
    """Whether every assignment to ``name`` assigns a literal or a variable's value (no
    ``+=``, no ``n := n + 1``, which would leave any guessed domain)."""
    v = rf"(?<![\w@])@?{re.escape(name)}\s*"
    for text in texts:
        if re.search(v + r"(?:\+=|-=|\*=|/=)", text):
            return False
        for rhs in re.findall(v + r"(?::=|=(?!=))([^;]*)", text):
            if not re.fullmatch(rf"\s*(?:{_LIT}|@?[A-Za-z_]\w*)\s*", rhs):
                return False
    return True


def _declaration(name: str, lits: list[str], count: Count | None) -> tuple[str, object] | None:
    """(the comment's domain, the TOML value) for ``name`` from its literals, or None when
    they are none, of several kinds, or doubles."""
    kinds = {"string" if x.startswith("'") else "bool" if x in ("true", "false")
             else "double" if "." in x else "int" for x in lits}
    if count is not None:
        kinds |= {"int"}
    if len(kinds) != 1 or kinds == {"double"}:
        return None
    kind = kinds.pop()
    if kind == "string":
        values = sorted({x[1:-1] for x in lits}) + [OTHER]
        return (f"the strings the scripts name and {OTHER!r}",
                {"type": "string", "values": values})
    if kind == "bool":
        return "true or false", "bool"
    ints = [int(x) for x in lits] + ([LOW, HIGH] if count is not None else [])
    lo, hi = min(ints), max(ints) + (0 if count is not None else 1)
    return f"{lo} to {hi}", {"type": "int", "min": lo, "max": hi}


def guess(tree: Tree, source: str | None, found: list[Count] = ()
          ) -> tuple[tuple[Guess, ...], tuple, SmtbtError | None]:
    """(the guessed declarations, the variables then inferred, None), or ((), (), the error
    that stops inference) when a refused variable cannot be guessed. ``found``: the tree's
    counts, whose guess keeps their domain."""
    counts_by = {c.name: c for c in found if c.declared}
    undeclared = {c.name for c in found if not c.declared}    # their comment says why
    texts = _texts(tree)
    guesses: list[Guess] = [Guess(declare(c.name, {"type": "int", "min": LOW, "max": HIGH}),
                                  c.declaration().split(" = ", 1)[1], "") for c in found
                            if c.declared]
    for _ in range(MAX_GUESSES):
        try:
            return (tuple(g for g in guesses if g.why),
                    inferred_variables(tree, tuple(g.declared for g in guesses), source), None)
        except SmtbtError as e:
            m = _REFUSED.search(e.message)
            name = m.group(1) if m else None
            made = _declaration(name, literals(name, texts), counts_by.get(name)) \
                if name and plain(name, texts) else None
            if made is None or name in undeclared or any(g.declared.name == name and g.why
                                                         for g in guesses):
                return (), (), e
            domain, raw = made
            toml = _inline(raw) if isinstance(raw, dict) else json.dumps(raw)
            guesses = [g for g in guesses if g.declared.name != name]
            guesses.append(Guess(declare(name, raw), toml,
                                 f"{name}: declared by init, as it cannot be inferred "
                                 f"({e.message.split(': ', 1)[1].split(' (a variable')[0]}); "
                                 f"its values, guessed from the tree's scripts: {domain}. The "
                                 f"application is assumed to write it before the first tick"))
    return (), (), SmtbtError("too many blackboard variables to guess")


def _inline(raw: dict) -> str:
    """A TOML inline table: ``{ type = "int", min = 0, max = 3 }``."""
    return "{ " + ", ".join(f"{k} = {json.dumps(v)}" for k, v in raw.items()) + " }"
