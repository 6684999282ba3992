"""Run a BehaviorTree.CPP v4 XML tree in the real BehaviorTree.CPP, with model-driven Python leaves.

What it is for: lockstep tests of smtbt's compiled BT.CPP semantics against the real executor.
A test runs the same tree in smtbt and here, with the same leaf choices, and compares the leaf
events per root tick. So this module must stay independent of smtbt: it never imports
``smtbt.system`` (or any other smtbt module) and knows nothing of smtbt's tree semantics.
All control flow -- which leaf is ticked, halted, skipped, re-ticked, in which order, and what
the root returns -- is BT.CPP's own (PyPI ``behaviortreepy`` 0.1.4, which bundles BT.CPP 4.8.2).

Only the leaves are ours, and they follow the mission's *leaf model* of an action (its
``requires``, ``results``, ``on_running``, ``on_failure``, running bound and ``may_fail``), with one
state per node instance (``TreeNode.uid()``):

* An action is a ``StatefulActionNode`` (``register_simple_stateful_action``), or, when its
  running bound is 0, a ``SyncActionNode`` (``register_simple_action``: run at every tick), with a progress
  counter ``k``. ``onStart`` sets ``k = 0``, ``onRunning`` keeps it; then both do the same: if
  ``requires`` does not hold in the world it emits ``ID_f``, applies ``on_failure`` and returns
  FAILURE. Otherwise the chooser picks one of the allowed outcomes: ``"s"`` (always), ``"r"``
  (only while ``k < running_bound``) and ``"f"`` (only if ``may_fail``). ``"r"``: ``k += 1``,
  apply ``on_running``, emit ``ID_r``, return RUNNING; ``"s"``: apply ``results``, emit ``ID_s``,
  return SUCCESS; ``"f"``: apply ``on_failure``, emit ``ID_f``, return FAILURE.
  ``onHalted`` emits ``ID_h``. BT.CPP calls it only when it halts the action while it is
  RUNNING, and the action's next tick is an ``onStart`` again (so ``k`` restarts) -- both are
  BT.CPP's doing, the harness merely records them.
* A condition (``register_simple_condition``) emits ``C_s``/``C_f`` and returns SUCCESS/FAILURE
  from the world's value of ``C``.
* Every other node (Sequence, Fallback, Parallel, decorators, AlwaysSuccess, Script, ...) is
  BT.CPP's built-in; the harness does not register it.

The world is a valuation of the conditions, starting from ``init``. Before every root tick but
the first, the chooser gives the volatile conditions new values. Each root tick is exactly one
``Tree.tick_exactly_once()``: ``tick_once()`` would re-tick the root inside the same call after a
node's wake-up signal (SequenceWithMemory, RetryUntilSuccessful, Repeat yield RUNNING after a
child completed synchronously), merging several root ticks into one.

Events are ``(instance, event)`` pairs: the instance is ``node.name()`` (the XML ``name``
attribute, defaulting to the ID), the event ``ID_x`` with x in s/r/f/h.

The compact text form used by ``Run.compact()`` and ``ScriptTick.parse()`` writes one root tick
as ``"A_s nav:GotoA_r|RUNNING"``: the events in order, ``inst:ID_x`` when the instance name is
not the ID, then ``|`` and the root status (the status is optional in a script).
"""

from __future__ import annotations

import random
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, Union

import behaviortreepy as bt

Lit = tuple[str, bool]
Event = tuple[str, str]          # (instance name, event name such as "GotoA_s")
OUTCOMES = ("s", "r", "f")       # the choices of an action, in the order offered to a chooser
STATUSES = ("SUCCESS", "FAILURE", "RUNNING", "SKIPPED")
EVENT_RE = re.compile(r"^(?P<id>[A-Za-z_][\w.-]*)_(?P<x>[srfh])$")


# ---------------------------------------------------------------------------------------------
# Leaf models


@dataclass
class ActionModel:
    """The leaf model of one action node instance."""

    requires: list[Lit] = field(default_factory=list)     # conjunction of (condition, value)
    results: list[Lit] = field(default_factory=list)      # applied on success
    on_running: list[Lit] = field(default_factory=list)   # applied when it returns RUNNING
    on_failure: list[Lit] = field(default_factory=list)   # applied on failure
    running_bound: int = 0    # RUNNING at most this many ticks in a row since its onStart
    may_fail: bool = False    # may fail even when `requires` holds
    outputs: list["OutputPort"] = field(default_factory=list)   # written on success

    @classmethod
    def from_action(cls, action: Any, running_bound: int) -> "ActionModel":
        """The model of a mission action (duck-typed: ``requires``, ``results``, ``on_running``,
        ``on_failure`` and optional ``running_bound``/``may_fail`` attributes, as in
        ``smtbt.mission.Action``). ``running_bound`` is the mission's default bound."""
        own = getattr(action, "running_bound", None)
        return cls(requires=[(c, bool(v)) for c, v in action.requires],
                   results=[(c, bool(v)) for c, v in action.results],
                   on_running=[(c, bool(v)) for c, v in action.on_running],
                   on_failure=[(c, bool(v)) for c, v in action.on_failure],
                   running_bound=running_bound if own is None else int(own),
                   may_fail=bool(getattr(action, "may_fail", False)))

    def literals(self) -> Iterable[Lit]:
        return [*self.requires, *self.results, *self.on_running, *self.on_failure]


@dataclass
class OutputPort:
    """An output port the action writes when it succeeds, as ``TreeNode::setOutput`` does
    (``include/behaviortree_cpp/tree_node.h`` 571-600, BT.CPP 4.8.2): the port's XML text
    (``remap``: ``{key}``, or ``{=}`` / ``=`` for the key named as the port) gives the key,
    then ``config().blackboard->set<T>(key, value)`` on the node's own blackboard (a
    SubTree's, whose remapping BT.CPP follows). ``kind`` is T (``string``, ``int``, ``bool``,
    ``double``: behaviortreepy's ``Blackboard.set_<kind>``); ``values``: what it may write,
    the chooser's pick (``Chooser.value``) when there are several.

    behaviortreepy 0.1.4's ``register_simple_action`` declares no ports, and BT.CPP refuses a
    port attribute the manifest lacks, so the caller leaves the attribute out of the XML it
    gives BT.CPP and passes its text here; the write itself is BT.CPP's ``Blackboard::set``."""

    port: str
    remap: str
    kind: str
    values: list

    def key(self) -> str:
        if self.remap in ("{=}", "="):
            return self.port
        if not (self.remap.startswith("{") and self.remap.endswith("}")):
            raise ValueError(f"setOutput requires a blackboard pointer, not {self.remap!r}")
        return self.remap[1:-1]


Models = Mapping[str, Union[ActionModel, Mapping[str, ActionModel]]]


def models_from_mission(mission: Any) -> dict[str, ActionModel | dict[str, ActionModel]]:
    """``run_tree``'s ``actions`` for a mission (duck-typed like ``smtbt.mission.Mission``:
    ``actions``, ``running_bound`` and optional ``instances`` of (name, action))."""
    bound = int(mission.running_bound)
    out: dict[str, ActionModel | dict[str, ActionModel]] = {
        a.name: ActionModel.from_action(a, bound) for a in mission.actions}
    for inst, a in getattr(mission, "instances", ()):
        per = out[a.name]
        if isinstance(per, ActionModel):
            per = out[a.name] = {"*": per}
        per[inst] = ActionModel.from_action(a, bound)
    return out


# ---------------------------------------------------------------------------------------------
# Choosers


class Chooser(Protocol):
    """Who decides the nondeterministic choices of a run."""

    def action(self, instance: str, allowed: list[str]) -> str:
        """The outcome of one action tick: one of ``allowed`` (a subset of s, r, f; s always)."""
        ...

    def volatile(self, tick: int, conds: dict[str, bool], volatile: list[str]) -> dict[str, bool]:
        """New values of (some of) the volatile conditions before root tick ``tick`` (>= 1).
        A volatile condition left out keeps its value."""
        ...

    def value(self, instance: str, port: str, values: list) -> Any:
        """What an output port with several possible values writes (one of ``values``); only
        asked of a chooser whose models have such ports."""
        ...


class Observer(Protocol):
    """Optional hooks: a chooser that defines them is told every event and tick end."""

    def on_event(self, tick: int, instance: str, event: str) -> None: ...

    def on_tick_end(self, tick: int, status: str) -> None: ...


class RandomChooser:
    """Seeded random choices: RUNNING with ``p_running`` when allowed, else failure with
    ``p_fail`` when allowed, else success; each volatile condition true with ``p_true``."""

    def __init__(self, rng: random.Random, p_running: float = 0.5, p_fail: float = 0.3,
                 p_true: float = 0.5) -> None:
        self.rng, self.p_running, self.p_fail, self.p_true = rng, p_running, p_fail, p_true

    def action(self, instance: str, allowed: list[str]) -> str:
        if "r" in allowed and self.rng.random() < self.p_running:
            return "r"
        if "f" in allowed and self.rng.random() < self.p_fail:
            return "f"
        return "s"

    def volatile(self, tick: int, conds: dict[str, bool], volatile: list[str]) -> dict[str, bool]:
        return {c: self.rng.random() < self.p_true for c in volatile}

    def value(self, instance: str, port: str, values: list) -> Any:
        return self.rng.choice(values)


@dataclass
class ScriptTick:
    """The script of one root tick: its expected leaf events, in order, halts included
    (exactly what ``Tick.events`` records); optionally the expected root status; and the
    volatile values to set before it (ignored for tick 0, which starts from ``init``)."""

    events: list[Event] = field(default_factory=list)
    status: str | None = None
    volatile: dict[str, bool] = field(default_factory=dict)

    @classmethod
    def parse(cls, text: str) -> "ScriptTick":
        """Compact form: ``"Alarm=1 A_s nav:GotoA_r|RUNNING"``. Whitespace-separated tokens;
        ``C=1``/``C=0`` (or true/false) set a volatile condition before the tick; ``ID_x``
        is an event of the instance named ``ID``, ``inst:ID_x`` one of instance ``inst``;
        ``|STATUS`` at the end (optional) is the expected root status."""
        body, _, status = text.partition("|")
        tick = cls(status=status.strip() or None)
        if tick.status is not None and tick.status not in STATUSES:
            raise ValueError(f"unknown root status {tick.status!r} in {text!r}")
        for tok in body.split():
            if "=" in tok:
                cond, _, val = tok.partition("=")
                tick.volatile[cond] = _parse_bool(val, text)
            else:
                tick.events.append(parse_event(tok))
        return tick


ScriptLike = Union[ScriptTick, str]


class ScriptedChooser:
    """Replays a script: one ``ScriptTick`` (or its compact string) per root tick.

    The script lists every expected leaf event of every tick -- condition ticks, forced
    failures (``requires`` false), chosen outcomes and halts -- in BT.CPP's order, like the
    ``Run`` it should produce. ``action()`` returns the outcome of the next scripted event
    (the ``x`` of ``ID_x``). Through the ``Observer`` hooks the chooser follows every event the
    harness emits, so it knows which script entry is next and checks the whole run against the
    script. The first disagreement is recorded in ``mismatch`` (never raised): an event or
    instance differs, an outcome is not allowed, a tick ends early or late or with another root
    status, or the run is longer than the script. After a mismatch the chooser stops checking
    and answers ``"s"`` (always allowed) to every later ``action()``.
    """

    def __init__(self, script: Sequence[ScriptLike]) -> None:
        self.script = [t if isinstance(t, ScriptTick) else ScriptTick.parse(t) for t in script]
        self.mismatch: str | None = None
        self._tick = 0      # the root tick in progress
        self._pos = 0       # the next expected event in it

    # -- Chooser
    def action(self, instance: str, allowed: list[str]) -> str:
        want = self._expected()
        if self.mismatch is not None or want is None:
            self._miss(f"no scripted event left for the tick of {instance!r}")
            return "s"
        inst, event = want
        outcome = event.rpartition("_")[2]
        if inst != instance:
            self._miss(f"ticked instance {instance!r}, script expects {inst}:{event}")
            return "s"
        if outcome not in allowed:
            self._miss(f"{inst}:{event} scripted but {instance!r} allows only {allowed}")
            return "s"
        return outcome

    def volatile(self, tick: int, conds: dict[str, bool], volatile: list[str]) -> dict[str, bool]:
        self._tick, self._pos = tick, 0
        if tick >= len(self.script):
            self._miss(f"the run is longer than the script's {len(self.script)} ticks")
            return {}
        values = self.script[tick].volatile
        bad = sorted(set(values) - set(volatile))
        if bad:
            self._miss(f"script sets non-volatile conditions {bad}")
        return {c: v for c, v in values.items() if c in volatile}

    # -- Observer
    def on_event(self, tick: int, instance: str, event: str) -> None:
        self._tick = tick
        want = self._expected()
        if want is None:
            self._miss(f"unexpected extra event {instance}:{event}")
        elif want != (instance, event):
            self._miss(f"event {instance}:{event}, script expects {want[0]}:{want[1]}")
        self._pos += 1

    def on_tick_end(self, tick: int, status: str) -> None:
        self._tick = tick
        if tick < len(self.script):
            st = self.script[tick]
            if self._pos < len(st.events):
                nxt = st.events[self._pos]
                self._miss(f"tick ended ({status}), script expects {nxt[0]}:{nxt[1]} next")
            elif st.status is not None and st.status != status:
                self._miss(f"root returned {status}, script expects {st.status}")
        self._tick, self._pos = tick + 1, 0

    # -- helpers
    def _expected(self) -> Event | None:
        if self._tick >= len(self.script):
            return None
        events = self.script[self._tick].events
        return events[self._pos] if self._pos < len(events) else None

    def _miss(self, what: str) -> None:
        if self.mismatch is None:
            self.mismatch = f"tick {self._tick}, event {self._pos}: {what}"


# ---------------------------------------------------------------------------------------------
# Runs


@dataclass
class Tick:
    """One root tick: its leaf events in BT.CPP's order and the root's status."""

    events: list[Event]
    status: str                                            # SUCCESS/FAILURE/RUNNING/SKIPPED
    before: dict[str, bool] = field(default_factory=dict)  # world at its start (volatile set)
    after: dict[str, bool] = field(default_factory=dict)   # world at its end

    def compact(self) -> str:
        return " ".join(format_event(i, e) for i, e in self.events) + "|" + self.status


@dataclass
class Run:
    init: dict[str, bool]                               # the world before tick 0
    volatile: list[str] = field(default_factory=list)   # the conditions reset between ticks
    ticks: list[Tick] = field(default_factory=list)
    error: str | None = None     # stop_on_error: BT.CPP's exception that ended the last tick

    def compact(self) -> list[str]:
        """One ``"A_s nav:GotoA_r|RUNNING"`` string per tick."""
        return [t.compact() for t in self.ticks]

    def events(self) -> list[Event]:
        """All events, flattened."""
        return [e for t in self.ticks for e in t.events]

    def statuses(self) -> list[str]:
        return [t.status for t in self.ticks]

    def script(self) -> list[ScriptTick]:
        """This run as a script (events, statuses and the volatile values before each tick):
        replaying it with a ``ScriptedChooser`` must reproduce the run."""
        return [ScriptTick(list(t.events), t.status,
                           {c: t.before[c] for c in self.volatile} if i else {})
                for i, t in enumerate(self.ticks)]


class BTCPPError(RuntimeError):
    """BT.CPP raised: while building the tree, registering a leaf, or during a root tick."""


def format_event(instance: str, event: str) -> str:
    return event if event.rpartition("_")[0] == instance else f"{instance}:{event}"


def parse_event(token: str) -> Event:
    inst, sep, event = token.rpartition(":")
    m = EVENT_RE.match(event)
    if m is None:
        raise ValueError(f"malformed event {token!r} (want ID_x or instance:ID_x, x in srfh)")
    return (inst if sep else m["id"], event)


def _parse_bool(text: str, where: str) -> bool:
    low = text.lower()
    if low in ("1", "true", "t"):
        return True
    if low in ("0", "false", "f"):
        return False
    raise ValueError(f"bad truth value {text!r} in {where!r}")


def btcpp_loads(xml: str) -> bool:
    """Does BT.CPP's factory (with its own nodes only) build a tree from this XML text?"""
    try:
        bt.BehaviorTreeFactory().create_tree_from_text(xml)
    except RuntimeError:
        return False
    return True


def main_tree(body: str, tree_id: str = "Main") -> str:
    """A BT.CPP v4 document holding one tree whose root is the XML ``body``."""
    return (f'<root BTCPP_format="4" main_tree_to_execute="{tree_id}">'
            f'<BehaviorTree ID="{tree_id}">{body}</BehaviorTree></root>')


# ---------------------------------------------------------------------------------------------
# The leaves


@dataclass
class _Instance:
    id: str
    name: str
    model: ActionModel
    k: int = 0
    node: Any = None          # the BT.CPP node of the latest callback (its blackboard)


class _Leaves:
    """The world and the per-instance leaf states behind the registered callbacks.

    A Python exception escaping a callback into pybind11 comes back garbled (a TypeError about
    tick_exactly_once's arguments), so callbacks never raise: the first error is kept in
    ``error``, every later callback of the tick returns FAILURE without acting, and
    ``run_tree`` re-raises the error once BT.CPP returns."""

    def __init__(self, models: Models, world: dict[str, bool], chooser: Chooser) -> None:
        self.models, self.world, self.chooser = models, world, chooser
        self.instances: dict[int, _Instance] = {}
        self.tick = 0
        self.events: list[Event] = []
        self.error: BaseException | None = None
        self.closed = False     # after the run: the tree's destructor halts RUNNING nodes
        self._on_event: Callable[[int, str, str], None] | None = getattr(chooser, "on_event", None)

    # -- callbacks
    def condition(self, cid: str) -> Callable[[Any], Any]:
        def tick(node: Any) -> Any:
            return self._guard(lambda: self._condition(cid, node))
        return tick

    def on_start(self, aid: str) -> Callable[[Any], Any]:
        def start(node: Any) -> Any:
            return self._guard(lambda: self._start(aid, node))
        return start

    def on_running(self, aid: str) -> Callable[[Any], Any]:
        def running(node: Any) -> Any:
            return self._guard(lambda: self._step(self._instance(aid, node)))
        return running

    def on_halted(self, aid: str) -> Callable[[Any], None]:
        def halted(node: Any) -> None:
            self._guard(lambda: self._emit(self._instance(aid, node), "h"))
        return halted

    # -- the leaf model
    def _condition(self, cid: str, node: Any) -> Any:
        ok = self.world[cid]
        self._emit_raw(node.name(), cid + ("_s" if ok else "_f"))
        return bt.NodeStatus.SUCCESS if ok else bt.NodeStatus.FAILURE

    def _start(self, aid: str, node: Any) -> Any:
        inst = self._instance(aid, node)
        inst.k = 0
        return self._step(inst)

    def _step(self, inst: _Instance) -> Any:
        m = inst.model
        if not all(self.world[c] == v for c, v in m.requires):
            return self._outcome(inst, "f")
        allowed = [x for x in OUTCOMES
                   if x == "s" or (x == "r" and inst.k < m.running_bound) or (x == "f" and m.may_fail)]
        choice = self.chooser.action(inst.name, allowed)
        if choice not in allowed:
            raise ValueError(f"chooser answered {choice!r} for {inst.name!r}, allowed {allowed}")
        return self._outcome(inst, choice)

    def _outcome(self, inst: _Instance, x: str) -> Any:
        if x == "r":
            inst.k += 1
        self._apply({"s": inst.model.results, "r": inst.model.on_running,
                     "f": inst.model.on_failure}[x])
        self._emit(inst, x)
        if x == "s":        # inside the tick, after the event's snapshot: setOutput
            for out in inst.model.outputs:
                value = out.values[0] if len(out.values) == 1 else \
                    self.chooser.value(inst.name, out.port, list(out.values))
                try:
                    getattr(inst.node.config().blackboard, f"set_{out.kind}")(out.key(), value)
                except (RuntimeError, ValueError) as err:
                    # Blackboard::set throws (the entry now holds another type, which cannot
                    # parse the value): so does setOutput, and the action's tick with it
                    raise BTCPPError(f"BT.CPP raised during root tick {self.tick}: "
                                     f"setOutput({out.port!r}): {err}") from err
        return {"s": bt.NodeStatus.SUCCESS, "r": bt.NodeStatus.RUNNING,
                "f": bt.NodeStatus.FAILURE}[x]

    def _apply(self, lits: Iterable[Lit]) -> None:
        for c, v in lits:
            self.world[c] = v

    # -- plumbing
    def _instance(self, aid: str, node: Any) -> _Instance:
        uid = node.uid()
        inst = self.instances.get(uid)
        if inst is None:
            inst = self.instances[uid] = _Instance(aid, node.name(), self._model(aid, node.name()))
        inst.node = node
        return inst

    def _model(self, aid: str, name: str) -> ActionModel:
        per = self.models[aid]
        if isinstance(per, ActionModel):
            return per
        model = per.get(name, per.get("*"))
        if model is None:
            raise KeyError(f"no model for instance {name!r} of action {aid!r} (and no '*')")
        return model

    def _emit(self, inst: _Instance, x: str) -> None:
        self._emit_raw(inst.name, f"{inst.id}_{x}")

    def _emit_raw(self, instance: str, event: str) -> None:
        self.events.append((instance, event))
        if self._on_event is not None:
            self._on_event(self.tick, instance, event)

    def _guard(self, body: Callable[[], Any]) -> Any:
        if self.closed or self.error is not None:
            return bt.NodeStatus.FAILURE
        try:
            return body()
        except BaseException as err:  # noqa: BLE001 -- re-raised by run_tree after the tick
            self.error = err
            return bt.NodeStatus.FAILURE


# ---------------------------------------------------------------------------------------------
# run_tree


def run_tree(xml: str, actions: Models, conditions: list[str], init: dict[str, bool],
             volatile: list[str], chooser: Chooser, ticks: int, blackboard: Any = None,
             stop_on_error: bool = False, factory: Callable[[], Any] | None = None) -> Run:
    """Build ``xml`` in BT.CPP with model-driven leaves and tick its root ``ticks`` times
    (``tick_exactly_once``), recording the leaf events and root status of every tick.

    ``actions`` maps each action ID to its model, or to ``{instance name: model}`` with ``"*"``
    as the default. ``init`` must value every condition; ``volatile`` lists the conditions the
    chooser resets before every tick but the first. Raises ``BTCPPError`` with BT.CPP's message
    if BT.CPP rejects the tree or raises during a tick; an exception raised in a leaf (chooser,
    missing model) propagates as itself after BT.CPP returns from that tick.

    ``blackboard``: a ``behaviortreepy.Blackboard`` the tree is created on (the caller fills
    and reads it). ``stop_on_error``: an exception BT.CPP raises during a tick (a script's)
    ends the run instead: the tick's events so far are its last ``Tick``, with status
    ``"ERROR"``, and ``Run.error`` is the message. ``factory``: makes the BT.CPP factory the
    leaves are registered in (default ``behaviortreepy.BehaviorTreeFactory``; another
    release's, over a pipe: :mod:`btcpp_versions`).
    """
    def create(factory: Any) -> Any:
        return (factory.create_tree_from_text(xml) if blackboard is None else
                factory.create_tree_from_text(xml, blackboard))
    return _run(create, actions, conditions, init, volatile, chooser, ticks, stop_on_error,
                factory)


def run_registered(texts: Sequence[str], tree_id: str, actions: Models, conditions: list[str],
                   init: dict[str, bool], volatile: list[str], chooser: Chooser,
                   ticks: int) -> Run:
    """:func:`run_tree` for a tree spread over files, as an application builds it: the XML
    text of each file registered in order, then ``createTree(tree_id)``.

    Texts, not file names: behaviortreepy 0.1.4's ``register_behavior_tree_from_file`` takes
    no Python path (its ``std::filesystem::path`` argument has no type caster), so each file's
    text goes to ``register_behavior_tree_from_text``. BT.CPP's ``loadFromFile`` is
    ``LoadFile`` plus the folder an ``<include path>`` is relative to, so the two agree on
    files without an ``<include>``."""
    def create(factory: Any) -> Any:
        for text in texts:
            factory.register_behavior_tree_from_text(text)
        return factory.create_tree(tree_id)
    return _run(create, actions, conditions, init, volatile, chooser, ticks, False)


def _run(create: Callable[[Any], Any], actions: Models, conditions: list[str],
         init: dict[str, bool], volatile: list[str], chooser: Chooser, ticks: int,
         stop_on_error: bool, make: Callable[[], Any] | None = None) -> Run:
    world = _initial_world(actions, conditions, init, volatile)
    leaves = _Leaves(actions, world, chooser)
    factory = _factory(actions, conditions, leaves, make or bt.BehaviorTreeFactory)
    try:
        tree = create(factory)
    except RuntimeError as err:
        raise BTCPPError(f"BT.CPP rejected the tree: {err}") from err
    run = Run(init=dict(world), volatile=list(volatile))
    try:
        for t in range(ticks):
            try:
                run.ticks.append(_root_tick(tree, t, leaves, chooser, volatile))
            except BTCPPError as err:
                if not stop_on_error:
                    raise
                run.ticks.append(Tick(leaves.events, "ERROR"))
                run.error = str(err)
                on_error = getattr(chooser, "on_error", None)
                if on_error is not None:   # before ~Tree(), whose halts run _onHalted
                    on_error(t)
                break
    finally:
        leaves.closed = True    # ~Tree() halts RUNNING nodes: not part of the run
        del tree
    return run


def _initial_world(actions: Models, conditions: list[str], init: Mapping[str, bool],
                   volatile: list[str]) -> dict[str, bool]:
    conds = set(conditions)
    if len(conds) != len(conditions):
        raise ValueError(f"duplicate conditions in {conditions}")
    if clash := sorted(conds & set(actions)):
        raise ValueError(f"names both an action and a condition: {clash}")
    if missing := [c for c in conditions if c not in init]:
        raise ValueError(f"init gives no value to conditions {missing}")
    unknown = (set(init) | set(volatile) | {c for m in _all_models(actions) for c, _ in m.literals()})
    if unknown := sorted(unknown - conds):
        raise ValueError(f"unknown conditions {unknown}")
    return {c: bool(init[c]) for c in conditions}


def _all_models(actions: Models) -> list[ActionModel]:
    return [m for per in actions.values()
            for m in ([per] if isinstance(per, ActionModel) else per.values())]


def _factory(actions: Models, conditions: list[str], leaves: _Leaves,
             make: Callable[[], Any]) -> Any:
    factory = make()
    try:
        for aid in actions:
            per = actions[aid]
            models = [per] if isinstance(per, ActionModel) else list(per.values())
            if all(m.running_bound == 0 for m in models):
                # synchronous (running_bound 0): a SyncActionNode, run at every tick
                factory.register_simple_action(aid, leaves.on_start(aid))
            else:
                factory.register_simple_stateful_action(
                    aid, leaves.on_start(aid), leaves.on_running(aid), leaves.on_halted(aid))
        for cid in conditions:
            factory.register_simple_condition(cid, leaves.condition(cid))
    except RuntimeError as err:
        raise BTCPPError(f"BT.CPP refused to register a leaf: {err}") from err
    return factory


def _root_tick(tree: Any, t: int, leaves: _Leaves, chooser: Chooser, volatile: list[str]) -> Tick:
    if t > 0:
        _set_volatile(leaves.world, chooser.volatile(t, dict(leaves.world), list(volatile)),
                      volatile)
    before = dict(leaves.world)
    leaves.tick, leaves.events = t, []
    try:
        status = tree.tick_exactly_once()
    except (RuntimeError, ValueError) as err:   # ValueError: a std::invalid_argument (stod)
        if leaves.error is not None:
            raise leaves.error from err
        raise BTCPPError(f"BT.CPP raised during root tick {t}: {err}") from err
    if leaves.error is not None:
        err = leaves.error
        if hasattr(err, "add_note"):
            err.add_note(f"(raised in a leaf callback during root tick {t})")
        raise err
    tick = Tick(leaves.events, status.name, before, dict(leaves.world))
    end = getattr(chooser, "on_tick_end", None)
    if end is not None:
        end(t, tick.status)
    return tick


def _set_volatile(world: dict[str, bool], values: Mapping[str, bool], volatile: list[str]) -> None:
    if bad := sorted(set(values) - set(volatile)):
        raise ValueError(f"chooser.volatile set non-volatile conditions {bad}")
    world.update({c: bool(v) for c, v in values.items()})
