"""The counts a tree reads from the blackboard, as ``smtbt init`` declares them.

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
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .compiler.scopes import ROOT, Scopes, resolve
from .nodes import lookup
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
    scopes = Scopes(source)
    stack: list = [(tree, ROOT)]
    while stack:
        t, scope = stack.pop()
        if not isinstance(t, (Leaf, Node)):
            continue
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
                elif kind != "SubTree":          # a remapping is no use of the entry
                    named.append((entry, f"{kind}.{key}{line}", kind,
                                  key if mission_leaf else None))
            elif not (mission_leaf or key in ("name", "ID")):
                # a script, a library node's key (SetBlackboard output_key="n"): any word
                for word in _WORD.findall(value):
                    named.append((resolve(scope, word), f"{kind}.{key}{line}", kind, None))
        if isinstance(t, Node):
            inner = scopes.enter(scope, t) if kind == "SubTree" else scope
            stack.extend((c, inner) for c in reversed(t.children))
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
