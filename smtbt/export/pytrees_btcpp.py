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
"""

from __future__ import annotations

from .. import logic as L
from ..errors import SmtbtError
from ..nodes import LIBRARY, NodeType, lookup, parse_port
from ..system import System
from . import leaf_locations
from .pytrees import BLACKBOARD_HELPERS, _lits
from ..tree import Leaf, Node, Tree, to_text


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
RunOnce then_skip=true is not exported: its SKIPPED has no py_trees status. Draw it with `py-trees-render <module>.create_root`; tick it with
`create_tree(Environment(seed)).tick()`."""

_BTCPP_RUNTIME = '''
Status = py_trees.common.Status
SUCCESS, FAILURE, RUNNING, INVALID = (Status.SUCCESS, Status.FAILURE, Status.RUNNING,
                                      Status.INVALID)


class Environment:
    """What the models leave open, decided by a seeded RNG; records every event.

    Subclass it (or pass another ``rng``) to drive the tree from a simulator or a robot:
    ``outcome`` picks an action's outcome among those its model allows (its requirement
    holds), ``choose`` a condition's initial (when the mission leaves it open) or volatile value,
    ``script_holds`` a ScriptCondition's result, ``time_passed`` whether a Timeout's, Delay's or
    Sleep's time is up (``node.msec``; the verified semantics allows it at any later tick).
    """

    def __init__(self, seed=0, p_running=0.5, p_fail=0.3, rng=None):
        self.rng = rng if rng is not None else random.Random(seed)
        self.p_running = p_running
        self.p_fail = p_fail
        self.events = []
        self.ends = []
        self._tick_start = 0

    def outcome(self, action, allowed):
        """One of ``allowed``: "r" (RUNNING, below the bound), "s" (success), "f" (may_fail);
        ``action`` is the Action behaviour (``action.leaf``, ``action.name``, ``.progress``)."""
        if "r" in allowed and self.rng.random() < self.p_running:
            return "r"
        if "f" in allowed and self.rng.random() < self.p_fail:
            return "f"
        return "s"

    def choose(self, condition):
        return self.rng.random() < 0.5

    def script_holds(self, node):
        return self.rng.random() < 0.5

    def time_passed(self, node, what):
        return self.rng.random() < 0.5

    def emit(self, event):
        self.events.append(event)
        self.ends.append(False)

    def end_tick(self, blackboard):
        if len(self.events) == self._tick_start:
            self.emit("idle")            # no leaf was ticked or halted in this tick
        self.ends[-1] = True
        self._tick_start = len(self.events)
        for c in VOLATILE:
            blackboard.set("/" + c, self.choose(c))


''' + BLACKBOARD_HELPERS + '''

class Leaf(py_trees.behaviour.Behaviour):
    """A mission leaf: reads and writes the conditions on the blackboard."""

    def __init__(self, name, env, leaf):
        super().__init__(name=name)
        self.env = env
        self.leaf = leaf
        self.blackboard = self.attach_blackboard_client(name=name)
        for key in KEYS:
            self.blackboard.register_key(key=key, access=py_trees.common.Access.WRITE)


class Condition(Leaf):
    def update(self):
        ok = self.blackboard.get("/" + self.leaf)
        self.env.emit(self.leaf + ("_s" if ok else "_f"))
        return SUCCESS if ok else FAILURE


class Action(Leaf):
    """An action instance (BT.CPP's StatefulActionNode) with its own progress.

    ``keeps_status``: the first child of a two-child IfThenElse or of a WhileDoElse; ticked
    again after it completed (and was not reset) it returns that status, with no event.
    """

    def __init__(self, name, env, leaf, model, keeps_status=False):
        super().__init__(name, env, leaf)
        self.model = model
        self.keeps_status = keeps_status
        self.progress = 0              # RUNNING ticks since its start (onStart)
        self.kept = None               # the completed status it keeps, if it keeps one

    def update(self):
        if self.kept is not None:
            return self.kept
        requires, results, on_running, on_failure, bound, may_fail = ACTIONS[self.model]
        if not _holds(self.blackboard, requires):
            return self._done(on_failure, FAILURE, "_f")
        allowed = "s" + ("r" if self.progress < bound else "") + ("f" if may_fail else "")
        pick = self.env.outcome(self, allowed)
        if pick not in allowed:
            raise ValueError(f"{self.name}: outcome {pick!r} is not one of {allowed!r}")
        if pick == "r":
            _apply(self.blackboard, on_running)
            self.progress += 1
            self.env.emit(self.leaf + "_r")
            return RUNNING
        if pick == "f":
            return self._done(on_failure, FAILURE, "_f")
        return self._done(results, SUCCESS, "_s")

    def _done(self, sets, status, suffix):
        _apply(self.blackboard, sets)
        self.progress = 0
        if self.keeps_status:
            self.kept = status
        self.env.emit(self.leaf + suffix)
        return status

    def terminate(self, new_status):
        if new_status != INVALID:
            return
        if self.status == RUNNING:      # halted while running: onHalted, the progress is lost
            self.env.emit(self.leaf + "_h")
        self.progress = 0
        if self.kept is not None and not self.parent.keeps_first_status():
            self.kept = None


class ScriptCondition(py_trees.behaviour.Behaviour):
    """BT.CPP's ScriptCondition; the script is not read: the Environment decides."""

    def __init__(self, name, env):
        super().__init__(name=name)
        self.env = env

    def update(self):
        return SUCCESS if self.env.script_holds(self) else FAILURE


class Sleep(py_trees.behaviour.Behaviour):
    """BT.CPP's Sleep: RUNNING at its first tick, then done when the Environment says so."""

    def __init__(self, name, env, msec):
        super().__init__(name=name)
        self.env = env
        self.msec = msec
        self.running = False

    def update(self):
        if self.msec <= 0:
            return SUCCESS
        if not self.running:
            self.running = True
            return RUNNING
        if self.env.time_passed(self, "sleep over"):
            self.running = False
            return SUCCESS
        return RUNNING

    def terminate(self, new_status):
        if new_status == INVALID:
            self.running = False


class Rule:
    """A BT.CPP node written as smtbt's rule (``smtbt/nodes``), for py_trees.

    ``enter()`` and ``resume(i, status, was_idle)`` return a child index (tick that child
    next) or a Status (return it). ``stop(INVALID)`` is BT.CPP's halt: every child is halted,
    left to right, then the node's members go back to their initial values (``reset``).
    """

    def tick(self):
        if self.status != RUNNING:
            self.initialise()
        act = self.enter()
        while not isinstance(act, Status):
            child = self.children[act]
            was_idle = child.status != RUNNING
            self.current_child = child
            yield from child.tick()
            act = self.resume(act, child.status, was_idle)
        if act != RUNNING:
            self.stop(act)
        self.status = act
        yield self

    def stop(self, new_status=INVALID):
        if new_status == INVALID:
            for child in self.children:
                child.stop(INVALID)
            self.reset()
            self.current_child = None
        self.terminate(new_status)
        self.status = new_status
        self.iterator = self.tick()

    def update(self):                  # unused: tick() applies the rule
        return self.status

    def reset(self):
        pass

    def halt_child(self, i):
        self.children[i].stop(INVALID)

    def reset_children(self):
        for child in self.children:
            child.stop(INVALID)


def _threshold(value, n):
    return max(n + value + 1, 0) if value < 0 else value


class SequenceWithMemory(Rule, py_trees.composites.Composite):
    """Resumes at the running child, and after a failure at the child that failed."""

    def __init__(self, name, children):
        super().__init__(name, children)
        self.idx = 0                   # kept by a halt (BT.CPP's halt() leaves it)

    def enter(self):
        return self.idx

    def resume(self, i, status, was_idle):
        n = len(self.children)
        if status == RUNNING:
            return RUNNING
        if status == FAILURE:
            for j in range(i, n):
                self.halt_child(j)
            return FAILURE
        self.idx = i + 1
        if was_idle and i + 1 < n:
            return RUNNING             # emitWakeUpSignal(): the tick ends here
        if i + 1 < n:
            return i + 1
        self.reset_children()
        self.idx = 0
        return SUCCESS


class Parallel(Rule, py_trees.composites.Composite):
    """Ticks the children not yet done, in order, and stops as soon as a threshold is met."""

    def __init__(self, name, children, success_count, failure_count):
        super().__init__(name, children)
        n = len(self.children)
        self.need = _threshold(success_count, n)
        self.fail_at = _threshold(failure_count, n)
        self.reset()

    def reset(self):
        self.done = [False] * len(self.children)
        self.successes = 0
        self.failures = 0

    def enter(self):
        return self._from(0)

    def resume(self, i, status, was_idle):
        if status == SUCCESS:
            self.done[i] = True
            self.successes += 1
        elif status == FAILURE:
            self.done[i] = True
            self.failures += 1
        return self._after(i)

    def _from(self, i):
        while True:
            if not self.done[i]:
                return i
            act = self._after(i, visit=False)
            if act is not None:
                return act
            i += 1

    def _after(self, i, visit=True):
        n = len(self.children)
        if self.successes >= self.need:
            self.reset()
            self.reset_children()
            return SUCCESS
        if self.failures > n - self.need or self.failures == self.fail_at:
            self.reset()
            self.reset_children()
            return FAILURE
        if i + 1 < n:
            return self._from(i + 1) if visit else None
        return RUNNING


class ParallelAll(Rule, py_trees.composites.Composite):
    """Ticks the children not yet done until all are; fails if max_failures of them failed."""

    def __init__(self, name, children, max_failures):
        super().__init__(name, children)
        self.max_failures = _threshold(max_failures, len(self.children))
        self.reset()

    def reset(self):
        self.done = [False] * len(self.children)
        self.completed = 0
        self.failures = 0

    def enter(self):
        return self._from(0)

    def resume(self, i, status, was_idle):
        if status in (SUCCESS, FAILURE):
            self.done[i] = True
            self.completed += 1
            if status == FAILURE:
                self.failures += 1
        return self._from(i + 1)

    def _from(self, i):
        n = len(self.children)
        while i < n:
            if not self.done[i]:
                return i
            i += 1
        if self.completed < n:
            return RUNNING
        failed = self.failures >= self.max_failures
        for j in range(n):
            self.halt_child(j)
        self.reset()
        return FAILURE if failed else SUCCESS


class IfThenElse(Rule, py_trees.composites.Composite):
    """Ticks the first child; then the second if it succeeded, else the third (or fails)."""

    def __init__(self, name, children):
        super().__init__(name, children)
        self.branch = 0

    def reset(self):
        self.branch = 0

    def keeps_first_status(self):
        # not running: BT.CPP's haltChild() resets only the status of a node that is not
        # RUNNING, so the first child keeps the status it failed with
        return self.branch == 0

    def enter(self):
        return self.branch

    def resume(self, i, status, was_idle):
        if i == 0:
            if status == RUNNING:
                return RUNNING
            if status == SUCCESS:
                self.branch = 1
                return 1
            if len(self.children) == 3:
                self.branch = 2
                return 2
            return FAILURE             # no reset: the first child keeps its status
        if status == RUNNING:
            return RUNNING
        self.reset_children()
        self.branch = 0
        return status


class WhileDoElse(Rule, py_trees.composites.Composite):
    """Ticks the first child at every tick; the second while it succeeds, else the third."""

    def keeps_first_status(self):
        return False

    def enter(self):
        return 0

    def resume(self, i, status, was_idle):
        n = len(self.children)
        if i == 0:
            if status == RUNNING:
                return RUNNING
            if status == SUCCESS:
                if n == 3:
                    self.halt_child(2)
                return 1
            if n == 3:
                self.halt_child(1)
                return 2
            self.reset_children()
            return FAILURE
        if status == RUNNING:
            return RUNNING
        self.reset_children()
        return status


class Loop(Rule, py_trees.decorators.Decorator):
    """RetryUntilSuccessful (again after FAILURE) and Repeat (again after SUCCESS).

    The child is ticked again within the tick, unless it was idle before the attempt that
    just ended: then the node returns RUNNING (BT.CPP's wake-up signal ends the tick).
    """

    AGAIN = None

    def __init__(self, name, child, times):
        super().__init__(name=name, child=child)
        self.times = times             # -1: forever
        self.count = 0
        self.final = FAILURE if self.AGAIN == FAILURE else SUCCESS
        self.ends_on = SUCCESS if self.AGAIN == FAILURE else FAILURE

    def reset(self):
        self.count = 0

    def enter(self):
        return self.final if self.times == 0 else 0

    def resume(self, i, status, was_idle):
        if status == self.ends_on:
            self.count = 0
            self.reset_children()
            return status
        if status == RUNNING:
            return RUNNING
        more = self.times == -1 or self.count < self.times - 1
        self.count = self.count + 1 if more and self.times > 0 else 0
        self.reset_children()
        if not more:
            return self.final
        if was_idle:
            return RUNNING
        return 0


class RetryUntilSuccessful(Loop):
    AGAIN = FAILURE


class Repeat(Loop):
    AGAIN = SUCCESS


class Timeout(Rule, py_trees.decorators.Decorator):
    """Fails and halts its running child when its time is up (the Environment says when)."""

    def __init__(self, name, child, env, msec):
        super().__init__(name=name, child=child)
        self.env = env
        self.msec = msec
        self.started = False

    def reset(self):
        self.started = False

    def enter(self):
        if not self.started:
            self.started = True
            return 0
        if self.msec > 0 and self.env.time_passed(self, "timeout fires"):
            self.halt_child(0)
            self.started = False
            return FAILURE
        return 0

    def resume(self, i, status, was_idle):
        if status in (SUCCESS, FAILURE):
            self.started = False
            self.reset_children()
        return status


class Delay(Rule, py_trees.decorators.Decorator):
    """RUNNING until its time is up (the Environment says when), then ticks its child."""

    def __init__(self, name, child, env, msec):
        super().__init__(name=name, child=child)
        self.env = env
        self.msec = msec
        self.reset()

    def reset(self):
        self.started = False
        self.complete = False

    def enter(self):
        if not self.started:
            self.started = True
            self.complete = False
        if self.complete:
            return 0
        if self.env.time_passed(self, "delay over"):
            self.complete = True
            return 0
        return RUNNING

    def resume(self, i, status, was_idle):
        if status in (SUCCESS, FAILURE):
            self.reset()
            self.reset_children()
        return status


def _initialise(env):
    """Write the initial conditions on the blackboard."""
    bb = py_trees.blackboard.Client(name="smtbt-init")
    for key in KEYS:
        bb.register_key(key=key, access=py_trees.common.Access.WRITE)
    for c, v in INIT.items():
        bb.set("/" + c, env.choose(c) if v is None else v)
    return bb


def create_tree(env=None):
    """A ``py_trees.trees.BehaviourTree`` whose post-tick handler ends the tick for ``env``."""
    env = env if env is not None else Environment()
    bb = _initialise(env)
    tree = py_trees.trees.BehaviourTree(create_root(env, initialise=False))
    tree.add_post_tick_handler(lambda _tree: env.end_tick(bb))
    return tree
'''

# BT.CPP node -> (py_trees constructor, how the children and ports are passed)
_BUILTIN_CONTROLS = {
    "Sequence": ("py_trees.composites.Sequence", True),
    "Fallback": ("py_trees.composites.Selector", True),
    "ReactiveSequence": ("py_trees.composites.Sequence", False),
    "ReactiveFallback": ("py_trees.composites.Selector", False),
}
_BUILTIN_DECORATORS = {
    "Inverter": "py_trees.decorators.Inverter",
    "ForceSuccess": "py_trees.decorators.FailureIsSuccess",
    "ForceFailure": "py_trees.decorators.SuccessIsFailure",
    "KeepRunningUntilFailure": "py_trees.decorators.SuccessIsRunning",
    "SubTree": "py_trees.decorators.PassThrough",
    "GoalUpdater": "py_trees.decorators.PassThrough",    # nav2: the goal it writes: not modelled
}
_CUSTOM_CONTROLS = ("SequenceWithMemory", "IfThenElse", "WhileDoElse")
_BUILTIN_LEAVES = {"AlwaysSuccess": "Success", "Script": "Success", "SetBlackboard": "Success",
                   "UnsetBlackboard": "Success", "AlwaysFailure": "Failure"}


def _port_values(ntype: NodeType, t: Tree) -> dict:
    """The node's ports as the compiler reads them (the system compiled, so they parse)."""
    given = dict(t.attrs)
    return {p.name: parse_port(p, given[p.name]) if p.name in given else p.default
            for p in ntype.ports}


def _refuse(what: str, t: Tree) -> SmtbtError:
    pos = getattr(t, "pos", None)
    return SmtbtError(what, line=pos.line if pos else None, column=pos.column if pos else None)


def btcpp_module(system: System, formula: L.Formula | None) -> str:
    leaf_locations(system)               # a tree with holes is refused
    m = system.mission
    models: dict[str, tuple] = {}
    body = _btcpp_build(system, models)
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
                 "# action instance: (requires, results, on_running, on_failure, running bound, "
                 "may fail)",
                 "ACTIONS = {"]
    for key, (a, bound) in models.items():
        out.append(f"    {key!r}: ({_lits(a.requires)}, {_lits(a.results)}, "
                   f"{_lits(a.on_running)}, {_lits(a.on_failure)}, {bound}, {a.may_fail}),")
    out.append("}")
    out.append(_BTCPP_RUNTIME)
    out += ["", "def create_root(env=None, initialise=True):",
            '    """The root behaviour of the tree (leaves share ``env``)."""',
            "    env = env if env is not None else Environment()",
            "    if initialise:", "        _initialise(env)"]
    out += body
    out.append("")
    return "\n".join(out)


def _btcpp_build(system: System, models: dict[str, tuple]) -> list[str]:
    """Flat assignments in post-order (no nesting limit), the root last; fills ``models``."""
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
        if isinstance(t, Node):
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
            expr = _node_expr(ntype.name, _port_values(ntype, t), label, kids, t)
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
                params = _port_values(ntype, t)
                if t.name in _BUILTIN_LEAVES:
                    expr = f"py_trees.behaviours.{_BUILTIN_LEAVES[t.name]}(name={label!r})"
                elif t.name == "ScriptCondition":
                    expr = f"ScriptCondition({label!r}, env)"
                elif t.name == "Sleep":
                    expr = f"Sleep({label!r}, env, {params['msec']!r})"
                else:   # pragma: no cover - a library leaf added without an export
                    raise _refuse(f"the py_trees export does not know the library leaf "
                                  f"{t.name!r}", t)
        else:   # pragma: no cover - leaf_locations refused holes
            raise SmtbtError("a tree with holes cannot be exported: fill them first")
        lines.append(f"    {var} = {expr}")
        counter += 1
        names.append(var)
    lines.append(f"    return {names[-1]}")
    return lines


def _node_expr(kind: str, p: dict, label: str, kids: list[str], t: Tree) -> str:
    """The py_trees expression of one control or decorator node."""
    if kind in _BUILTIN_CONTROLS:
        cls, memory = _BUILTIN_CONTROLS[kind]
        return f"{cls}(name={label!r}, memory={memory}, children=[{', '.join(kids)}])"
    if kind in _CUSTOM_CONTROLS:
        return f"{kind}({label!r}, [{', '.join(kids)}])"
    if kind == "Parallel":
        return (f"Parallel({label!r}, [{', '.join(kids)}], {p['success_count']!r}, "
                f"{p['failure_count']!r})")
    if kind == "ParallelAll":
        return f"ParallelAll({label!r}, [{', '.join(kids)}], {p['max_failures']!r})"
    child = kids[0]
    if kind in _BUILTIN_DECORATORS:
        return f"{_BUILTIN_DECORATORS[kind]}(name={label!r}, child={child})"
    if kind == "RunOnce":
        if p["then_skip"]:
            raise _refuse("RunOnce with then_skip=true (its default) cannot be exported to "
                          "py_trees: once its child completed it returns SKIPPED, and py_trees "
                          "2.x has no such status (only SUCCESS, FAILURE, RUNNING, INVALID); "
                          "write then_skip=false, or use --format btcpp", t)
        return (f"py_trees.decorators.OneShot(name={label!r}, child={child}, "
                f"policy=py_trees.common.OneShotPolicy.ON_COMPLETION)")
    if kind == "RetryUntilSuccessful":
        return f"RetryUntilSuccessful({label!r}, {child}, {p['num_attempts']!r})"
    if kind == "Repeat":
        return f"Repeat({label!r}, {child}, {p['num_cycles']!r})"
    if kind == "Timeout":
        return f"Timeout({label!r}, {child}, env, {p['msec']!r})"
    if kind == "Delay":
        return f"Delay({label!r}, {child}, env, {p['delay_msec']!r})"
    ntype = lookup(kind)
    if ntype is not None and ntype.source.startswith("nav2_behavior_tree/"):
        raise _refuse(f"nav2's {kind} cannot be exported to py_trees: py_trees has no node "
                      f"that behaves as it does ({ntype.source}); use --format btcpp", t)
    raise _refuse(f"the py_trees export does not know the node {kind!r}", t)   # pragma: no cover
