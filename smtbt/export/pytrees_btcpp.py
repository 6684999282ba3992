"""The py_trees export of the ``btcpp`` semantics (the entry point is :mod:`.pytrees`).

``btcpp`` (BehaviorTree.CPP 4.8.2, the rules of :mod:`smtbt.nodes`): a node is one of py_trees'
own classes where that class behaves exactly as the BT.CPP node, checked against the py_trees
2.6 sources (including how it stops children and what it does with a child that already
completed); otherwise a small class of the generated module that implements the node's rule
from :mod:`smtbt.nodes` (the same rule, written for py_trees):

* Sequence: ``composites.Sequence(memory=True)``; Fallback: ``composites.Selector(memory=True)``
* ReactiveSequence (``->``): ``composites.Sequence(memory=False)``; ReactiveFallback (``?``):
  ``composites.Selector(memory=False)``
* Inverter: ``decorators.Inverter``; ForceSuccess: ``decorators.FailureIsSuccess``;
  ForceFailure: ``decorators.SuccessIsFailure``; KeepRunningUntilFailure:
  ``decorators.SuccessIsRunning``; RunOnce with then_skip=false:
  ``decorators.OneShot(policy=ON_COMPLETION)``; SubTree and nav2's GoalUpdater (a pass-through
  whose goal writing is not modelled): ``decorators.PassThrough``
* AlwaysSuccess, Script, SetBlackboard, UnsetBlackboard: ``behaviours.Success``;
  AlwaysFailure: ``behaviours.Failure``
* SequenceWithMemory, Parallel, ParallelAll, IfThenElse, WhileDoElse (``Composite``
  subclasses), RetryUntilSuccessful, Repeat, Timeout, Delay (``Decorator`` subclasses),
  ScriptCondition, Sleep (``Behaviour`` subclasses): the module's own classes
* mission actions and conditions: the module's ``Action`` and ``Condition``
* RunOnce with then_skip=true (the default): refused, see below
* nav2's other controls and decorators: refused with a located error (py_trees has no class
  that behaves as they do, and the module's own classes cover BT.CPP's nodes only)

Why the module classes: py_trees' ``Parallel`` ticks every child before it decides (BT.CPP
stops at the threshold) and knows no failure count; its ``Retry``/``Repeat`` return RUNNING
after every attempt (BT.CPP loops within the tick unless the child was idle, then yields);
nothing in py_trees resumes at a failed child (SequenceWithMemory) or branches (IfThenElse,
WhileDoElse); its ``Timeout`` reads a wall clock after ticking the child. The differences the
built-in classes do have are unobservable: BT.CPP resets a completed child at once, py_trees
when its parent starts again or is stopped; a completed child is at rest either way (no action
below it runs, its members are back at their initial values), so the reset emits nothing and
changes nothing that is read before it.

Actions are instances with their own progress (the RUNNING ticks since their start, at most
the instance's running bound); ``terminate(INVALID)`` while RUNNING is BT.CPP's halt: it records
``Name_h`` and the progress is lost. A halt is ``stop(INVALID)`` everywhere, in BT.CPP's order
(depth first, left to right). The first child of a two-child IfThenElse, and of a WhileDoElse,
keeps its completed status where BT.CPP does (ticked again it returns it, with no event).
Time (a Timeout firing, a Delay or Sleep ending) and ScriptCondition's script are the
``Environment``'s choices, as the verified semantics abstracts them: the module's classes for
them are faithful, not refused. A tick in which no mission leaf was ticked or halted records
``idle``. RunOnce with then_skip=true returns SKIPPED, which py_trees 2.x has no status for: it is
refused with an :class:`~smtbt.errors.SmtbtError` (use then_skip=false, or ``--format btcpp``).

With a ``[blackboard]`` the script nodes run on the py_trees blackboard by tables of values
(:mod:`.pytrees_board`), and what it does not write is refused at the node.
"""

from __future__ import annotations

from .. import logic as L
from ..errors import SmtbtError
from ..compiler.instances import LOOPS, SWITCHES
from ..nodes import LIBRARY, NodeType, PyTrees, lookup, parse_port
from ..script.values import split_queue
from ..system import System
from ..tree import Leaf, Node, Tree, to_text
from . import leaf_locations
from .pytrees_board import (POST_WRITTEN, PRE_WRITTEN, attribute_entries, board, check_node,
                            count_entries, is_script_node, loop_entries, outputs_of,
                            script_entry, switch_entries)
from .pytrees_board import refuse as _refuse
from .pytrees_common import lits, runtime


_BTCPP_DOC = """\
Semantics btcpp: BehaviorTree.CPP 4.8.2, one `tree.tick()` is one root tick. Node mapping:
  Sequence -> composites.Sequence(memory=True); Fallback -> composites.Selector(memory=True)
  ReactiveSequence (->) -> composites.Sequence(memory=False)
  ReactiveFallback (?) -> composites.Selector(memory=False)
  Inverter -> decorators.Inverter; ForceSuccess -> decorators.FailureIsSuccess
  ForceFailure -> decorators.SuccessIsFailure
  KeepRunningUntilFailure -> decorators.SuccessIsRunning
  RunOnce then_skip=false -> decorators.OneShot(ON_COMPLETION); SubTree, nav2's GoalUpdater ->
  decorators.PassThrough
  AlwaysSuccess, Script, SetBlackboard, UnsetBlackboard -> behaviours.Success
  AlwaysFailure -> behaviours.Failure
  SequenceWithMemory, Parallel, ParallelAll, IfThenElse, WhileDoElse, RetryUntilSuccessful,
  Repeat, Timeout, Delay, ScriptCondition, Sleep -> this module's classes of the same name:
  py_trees has no class that behaves as they do (they follow smtbt's node rules, which follow
  BT.CPP's sources). Mission leaves -> Action / Condition.
Actions are instances with their own progress; stop(INVALID) while RUNNING is BT.CPP's halt and
records Name_h. Time (Timeout firing, Delay or Sleep ending) and ScriptCondition are the
Environment's choices, as in the verified semantics; a tick with no leaf event records idle.
RunOnce then_skip=true is not exported: its SKIPPED has no py_trees status. With a
[blackboard]: the variables are /bb/<name> on the py_trees blackboard; Script, ScriptCondition,
SetBlackboard, UnsetBlackboard -> ScriptNode, a table of values (SCRIPTS) smtbt computed with
its engines' evaluator; a throw or a value outside its domain records <Node>_error and raises
Stopped (the verified system stops there). With root_events: root_s / root_f when the root
completes (and with stop_on_completion, Stopped: the run ends there). Draw it with `py-trees-render <module>.create_root`; tick it with
`create_tree(Environment(seed)).tick()`."""

def _port_values(ntype: NodeType, t: Tree) -> dict:
    """The node's ports as the compiler reads them (the system compiled, so they parse)."""
    given = dict(t.attrs)
    return {p.name: parse_port(p, given[p.name]) if p.name in given else p.default
            for p in ntype.ports}


def btcpp_module(system: System, formula: L.Formula | None) -> str:
    leaf_locations(system)               # a tree with holes is refused
    m = system.mission
    models: dict[str, tuple] = {}
    codes: dict[str, str] = {}
    scripts: dict[str, tuple] = {}
    body = _btcpp_build(system, models, codes, scripts)
    doc = [f'"""py_trees 2.x module generated by smtbt for mission {m.name!r}.', "",
           f"Tree: {to_text(system.tree)}"]
    if formula is not None:
        doc.append(f"Spec: {L.to_text(formula)}")
    doc += ["", _BTCPP_DOC, '"""']
    init = ", ".join(f"{c!r}: {v!r}" for c, v in zip(system.conditions, system.init))
    out = doc + ["", "import random", "", "import py_trees", "",
                 f"INIT = {{{init}}}  # None: any value",
                 f"VOLATILE = {tuple(system.volatile)!r}  # may change before every tick",
                 f"KEYS = {tuple('/' + c for c in system.conditions)!r}",
                 f"ROOT_EVENTS = {m.root_events!r}  # root_s / root_f when the root completes",
                 f"STOP_ON_COMPLETION = {m.stop_on_completion!r}  # then the run stops",
                 "# blackboard variable: (values in index order, initial index or None: any)",
                 f"BOARD = {board(system)!r}",
                 "# action instance: (requires, results, on_running, on_failure, running bound, "
                 "may fail)",
                 "ACTIONS = {"]
    for key, (a, bound) in models.items():
        out.append(f"    {key!r}: ({lits(a.requires)}, {lits(a.results)}, "
                   f"{lits(a.on_running)}, {lits(a.on_failure)}, {bound}, {a.may_fail}),")
    out.append("}")
    if scripts:
        out.append("# script node: (stop event, variables read, {values read: (outcome, writes)})")
        out.append("SCRIPTS = {")
        out += [f"    {k!r}: {v!r}," for k, v in scripts.items()]
        out.append("}")
    out += ["", runtime("btcpp.py.in")]
    if system.mission.blackboard is not None:
        out.append(runtime("scripts.py.in"))
    out += [code for code in codes.values()]          # classes of nodes the runtime lacks
    out += ["", "def create_root(env=None, initialise=True):",
            '    """The root behaviour of the tree (leaves share ``env``)."""',
            "    env = env if env is not None else Environment()",
            "    if initialise:", "        _initialise(env)"]
    out += body
    out.append("")
    return "\n".join(out)


def _btcpp_build(system: System, models: dict[str, tuple], codes: dict[str, str],
                 scripts: dict[str, tuple]) -> list[str]:
    """Flat assignments in post-order (no nesting limit), the root last; fills ``models``,
    ``codes`` (the extra classes, by node name) and, with a ``[blackboard]``, ``scripts``
    (the script nodes' tables, :mod:`.pytrees_board`)."""
    m = system.mission
    lines: list[str] = []
    names: list[str] = []
    counter = 0
    # (tree, keeps its completed status, is the root, children done)
    stack: list[tuple[Tree, bool, bool, bool]] = [(system.tree, False, True, False)]
    while stack:
        t, keeps, is_root, done = stack.pop()
        var = f"n{counter}"
        label = t.attr("name") or (t.kind if isinstance(t, Node)  # type: ignore[union-attr]
                                   else t.name)                    # type: ignore[union-attr]
        if is_root and isinstance(t, Node):
            label = f"{m.name} {label}"
        if m.blackboard is not None and not done:
            check_node(system, t)
        if isinstance(t, Leaf) and m.blackboard is not None and is_script_node(t):
            key = f"s{len(scripts)}"
            scripts[key] = script_entry(system, t)
            expr = f"ScriptNode({label!r}, env, {key!r})"
        elif isinstance(t, Node):
            ntype = lookup(t.kind)
            assert ntype is not None, t.kind     # the system compiled
            if not done:
                stack.append((t, keeps, is_root, True))
                n = len(t.children)
                stack.extend((c, isinstance(c, Leaf) and m.is_action(c.name)
                              and ntype.keeps_child_status(n, i), False, False)
                             for i, c in reversed(list(enumerate(t.children))))
                continue
            kids = names[len(names) - len(t.children):]
            del names[len(names) - len(t.children):]
            board_expr = None if m.blackboard is None else _board_control(
                system, t, ntype, label, kids, scripts)
            expr = board_expr if board_expr is not None else ""
            if board_expr is None:
                expr = _node_expr(ntype, _port_values(ntype, t), label, kids, t, codes)
        elif isinstance(t, Leaf):
            if m.is_condition(t.name):
                expr = f"Condition({label!r}, env, {t.name!r})"
            elif m.is_action(t.name):
                a = m.instance_action(t.name, t.attr("name"))
                assert a is not None
                key = t.name if a == m.action(t.name) else f"{t.name}[{t.attr('name')}]"
                models[key] = (a, m.bound_of(a))
                expr = f"Action({label!r}, env, {t.name!r}, {key!r}, {keeps})"
            else:
                ntype = LIBRARY[t.name]
                expr = _node_expr(ntype, _port_values(ntype, t), label, [], t, codes)
        else:   # pragma: no cover - leaf_locations refused holes
            raise SmtbtError("a tree with holes cannot be exported: fill them first")
        if m.blackboard is not None and (any(k in dict(PRE_WRITTEN) or k in POST_WRITTEN
                                             for k, _ in t.attrs) or outputs_of(system, t)):
            expr = _attributes(system, t, label, expr, scripts)
        lines.append(f"    {var} = {expr}")
        counter += 1
        names.append(var)
    lines.append(f"    return {names[-1]}")
    return lines


def _board_control(system: System, t: Node, ntype: NodeType, label: str, kids: list[str],
                   scripts: dict[str, tuple]) -> str | None:
    """With a ``[blackboard]``: the expression of a control or decorator whose scripts the
    runtime's blackboard classes run (:mod:`.pytrees_board` makes their tables, added to
    ``scripts``), or None where the library entry's own facet writes (or refuses) it."""
    def add(entry: tuple) -> str:
        key = f"s{len(scripts)}"
        scripts[key] = entry
        return key
    p = _port_values(ntype, t)
    if is_script_node(t):                                  # Precondition
        otherwise = "SUCCESS" if p["else"] == "SUCCESS" else "FAILURE"
        return (f"Precondition({label!r}, {kids[0]}, env, {add(script_entry(system, t))!r}, "
                f"{otherwise})")
    count = _board_count(ntype, p)
    if count is not None:
        entry = count_entries(system, t, *count)
        ops = {op: add(step) for op, step in entry["steps"].items()}
        return f"Board{t.kind}({label!r}, {kids[0]}, env, {ops!r}, {entry['own']!r})"
    if t.kind in LOOPS:
        entries = loop_entries(system, t, p)
        keys = None if entries is None else [add(e) for e in entries]
        size = len(split_queue(p["queue"]))
        return (f"QueueLoop({label!r}, {kids[0]}, env, {size}, {keys!r}, "
                f"{'FAILURE' if p['if_empty'] == 'FAILURE' else 'SUCCESS'})")
    if t.kind in SWITCHES:
        cases = [repr(e) if isinstance(e, bool) else repr(add(e))
                 for e in switch_entries(system, t, p, SWITCHES[t.kind])]
        return f"Switch({label!r}, [{', '.join(kids)}], env, [{', '.join(cases)}])"
    return None


def _board_count(ntype: NodeType, p: dict) -> tuple[str, str] | None:
    """(port, text) of a count the node reads from the blackboard, where the shipped runtime
    has the node's class for it (BT.CPP 4's Retry and Repeat, whose rule yields after an
    attempt from IDLE: ``uses_prev_status``; 3.8's loop within one tick has none); else
    None."""
    if not ntype.uses_prev_status:
        return None
    for port in ntype.ports:
        if port.type == "count" and isinstance(p.get(port.name), str):
            return port.name, p[port.name]
    return None


def _attributes(system: System, t: Tree, label: str, expr: str,
                scripts: dict[str, tuple]) -> str:
    """``expr`` inside an ``Attributes`` wrapper running the node's pre/post-condition
    attributes (:mod:`.pytrees_board`; the refused ones were refused by ``check_node``)."""
    pre, post, outputs = attribute_entries(system, t)

    def add(entry: tuple) -> str:
        key = f"s{len(scripts)}"
        scripts[key] = entry
        return key
    keys = {attribute: add(entry) for attribute, entry in list(pre.items()) + list(post.items())}
    pre_steps = ", ".join(f"({keys[a]!r}, {status})" for a, status in PRE_WRITTEN if a in pre)
    post_steps = ", ".join(f"{a!r}: {keys[a]!r}" for a in post)
    out = ()
    if outputs:
        step, free = outputs
        out = (None if step is None else add(step), tuple(tuple(add(e) for e in steps)
                                                          for steps in free))
    return (f"Attributes({label!r}, {expr}, env, ({pre_steps}{',' if pre_steps else ''}), "
            f"{{{post_steps}}}, {out!r})")


def _node_expr(ntype: NodeType, p: dict, label: str, kids: list[str], t: Tree,
               codes: dict[str, str]) -> str:
    """The py_trees expression of one library node, as its entry's ``pytrees`` facet says."""
    how = ntype.pytrees
    if not isinstance(how, PyTrees):
        reason = how.reason if how is not None else (     # pragma: no cover - the library test
            f"the py_trees export does not know the node {ntype.name!r}")
        raise _refuse(reason, t)
    why = how.refuse(p)
    if why is not None:
        raise _refuse(why, t)
    if how.code:
        codes.setdefault(ntype.name, how.code)
    return how.expr.format(label=label, kids=", ".join(kids), child=kids[0] if kids else None,
                           p=p)
