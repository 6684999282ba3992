"""The blackboard rules of lint (issue 18, item 7), with a ``[blackboard]``:

* ``written-never-read``: a variable some node writes (a script's assignment, SetBlackboard,
  UnsetBlackboard) that no node of the tree reads: no script, pre/post attribute, Switch,
  count, SetBlackboard value or leaf port. Read off the tree, with every name resolved
  through the ``<SubTree>`` scopes (:mod:`smtbt.compiler.scopes`), so a subtree's own entry
  that only it writes is found, and a write through a remapping counts for the caller's. A
  root variable may still be read by the application after the tick, or by a spec's data
  atom: the message says so.
* ``read-before-write``: a variable that starts unset (an inferred one, or a subtree's own)
  is read before any write in a reachable run: BT.CPP throws "Variable not found" (or "The
  blackboard entry [x] doesn't exist, yet" for ``=``). Witnessed by the exploration
  (:mod:`.reach` records the first run whose step throws so), so it survives a cut-short walk.
"""

from __future__ import annotations

from ..compiler.scopes import Scopes, is_subtree, resolve
from ..compiler.scripts import ATTRS, KINDS, POST, PRE
from ..nodes.attributes import is_port_name
from ..script import ast as A
from ..script import parse_script
from ..script.domains import enums
from ..system import System
from ..tree import Leaf, Node
from .findings import Finding, NodeInfo

DATA_RULES = ("written-never-read", "read-before-write")
_COUNTS = {"Repeat": "num_cycles", "RetryUntilSuccessful": "num_attempts"}


def _script_uses(script: A.Script, reads: set, writes: set) -> None:
    def go(e, target: bool = False) -> None:
        if isinstance(e, A.Name):
            (writes if target else reads).add(e.name)
        elif isinstance(e, A.Assign):
            if isinstance(e.target, A.Name):
                writes.add(e.target.name)
                if e.op not in (":=", "="):
                    reads.add(e.target.name)
            else:
                go(e.target)
            go(e.value)
        else:
            for f in ("operand", "left", "right", "cond", "then", "else_"):
                if hasattr(e, f):
                    go(getattr(e, f))
            for o in getattr(e, "operands", ()):
                go(o)
    for st in script.statements:
        go(st)


def uses(system: System, nodes: list[NodeInfo]) -> dict[int, tuple[set[str], set[str]]]:
    """Per node id: (the variables it reads, those it writes), names resolved."""
    names_enum = frozenset(enums(system.mission.blackboard or ()))
    scopes = Scopes()
    inner: dict[int, object] = {}
    out: dict[int, tuple[set[str], set[str]]] = {}
    for n in nodes:                       # preorder: a parent before its children
        scope = inner.get(n.parent) if n.parent is not None else None
        t = n.tree
        if not isinstance(t, (Leaf, Node)):
            continue
        name = t.name if isinstance(t, Leaf) else t.kind
        reads: set[str] = set()
        writes: set[str] = set()
        codes = [t.attr(k) for k in PRE + POST if t.attr(k)]
        if name in KINDS and name not in ("SetBlackboard", "UnsetBlackboard") and \
                t.attr(ATTRS[name][0]):
            codes.append(t.attr(ATTRS[name][0]))
        for code in codes:
            try:
                script = parse_script(code)
            except Exception:            # noqa: BLE001 - the compiler located it already
                continue
            r, w = set(), set()
            _script_uses(script, r, w)
            reads |= {resolve(scope, x) for x in r if x not in names_enum}
            writes |= {resolve(scope, x) for x in w if x not in names_enum}
        if name == "SetBlackboard":
            key, value = t.attr("output_key") or "", t.attr("value") or ""
            writes.add(resolve(scope, key.strip("{}")))
            if value.startswith("{") and value.endswith("}"):
                reads.add(resolve(scope, value[1:-1]))
        elif name == "UnsetBlackboard":
            writes.add(resolve(scope, (t.attr("key") or "").strip("{}")))
        elif not is_subtree(name):
            mission = system.mission
            action = mission.instance_action(t.name, t.attr("name")) \
                if isinstance(t, Leaf) and mission.is_action(t.name) else None
            outputs = dict(action.outputs) if action is not None else {}
            for _, _, model in mission.value_models(t.name, {}) if action is not None else ():
                outputs.update(dict(model.outputs))  # a per-value model's outputs too
            for port, expr in outputs.items():      # the mission's outputs: written
                value = t.attr(port) or ""
                value = "{" + port + "}" if value in ("{=}", "=") else value
                if len(value) >= 3 and value.startswith("{") and value.endswith("}"):
                    writes.add(resolve(scope, value[1:-1]))
                    if expr == "*":                 # any value: reads nothing
                        continue
                    r: set[str] = set()
                    _script_uses(parse_script(f"({expr})"), r, set())
                    reads |= {resolve(scope, x) for x in r if x not in names_enum}
            for key, value in t.attrs:     # a Switch's variable, a count, a leaf's port
                if key in outputs:
                    continue
                if (is_port_name(key) or key == _COUNTS.get(name)) and len(value) >= 3 \
                        and value.startswith("{") and value.endswith("}"):
                    reads.add(resolve(scope, value[1:-1]))
        if isinstance(t, Node):
            inner[n.id] = scopes.enter(scope, t) if is_subtree(name) else scope
        out[n.id] = (reads, writes)
    return out


def data_findings(system: System, nodes: list[NodeInfo], unset_reads: dict) -> list[Finding]:
    """The findings of :data:`DATA_RULES` (none without a ``[blackboard]``)."""
    if system.mission.blackboard is None:
        return []
    known = {d.name for d in system.mission.blackboard}
    used = uses(system, nodes)
    read = set().union(*(r for r, _ in used.values())) if used else set()
    out, seen = [], set()
    for n in nodes:
        _, writes = used.get(n.id, (set(), set()))
        for var in sorted(writes - read - seen):
            if var not in known:
                continue
            seen.add(var)
            where = ("a subtree's own entry: nobody else can read it" if "/" in var else
                     "unless the application reads it after the tick, or a spec's data atom "
                     "does, the write is dead")
            out.append(Finding("written-never-read", n.location, n.path,
                               f"blackboard entry {var!r} is written here and no node of the "
                               f"tree reads it ({where})"))
    first_read = {}
    for n in nodes:
        for var in used.get(n.id, (set(), set()))[0]:
            first_read.setdefault(var, n)
    for var, run in sorted(unset_reads.items()):
        n = first_read.get(var, nodes[0])
        out.append(Finding("read-before-write", n.location, n.path,
                           f"blackboard entry {var!r} is read before any write in a reachable "
                           f"run: BT.CPP throws (Variable not found) and the tree stops",
                           run))
    return out
