"""Missions: conditions, action models, the spec, the environment (the model).

A mission is the paper's "function description" (its Table 1) plus the LTL spec, under one
semantics (:mod:`smtbt.semantics`). Missions are read from TOML files by
:mod:`smtbt.mission_loader`, which locates every error in the file; what holds of every
mission however it is built (its semantics is a known one, and the paper semantics has none of
BT.CPP's keys) is checked here, at construction.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field, replace

from . import logic as L
from .errors import MissionError
from .script.domains import Declared
from .semantics import DEFAULT, Semantics, semantics_named

Lit = tuple[str, bool]                  # (condition, value)
EVENT_SUFFIXES = ("_s", "_f", "_r", "_h")
UNKNOWN = "unknown"
IDLE = "idle"                  # btcpp: a tick in which no leaf was ticked or halted
ROOT = "root"                  # btcpp, root_events: root_s / root_f, the root completed
ROOT_EVENTS = (ROOT + "_s", ROOT + "_f")
RESERVED = {"true", "false", "X", "F", "G", "U", "R", "W", "GF", "FG", UNKNOWN, IDLE}
NAME_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def node_name_problem(name: str) -> str | None:
    """Why ``name`` cannot name a mission's action or condition, or None if it can.

    BT.CPP registers a node under any string (``BehaviorTreeFactory::registerBuilder`` checks
    only that the ID is new), and the XML reaches it as an element name (tinyxml2's names:
    ``bt_demo_skills::Trigger``, ``a.b-c``) or as an ``ID`` attribute (anything:
    ``<Action ID="arm/close gripper"/>``). A mission may use any of these names; a spec writes
    one that is not an identifier in quotes (``"bt_demo_skills::Trigger_s"``). Refused: the
    empty name, control characters, spaces at either end, both quote characters (no quoting
    can hold it), a leading ``{`` (a blackboard entry's form) and a leading ``!`` (a negated
    literal in ``requires``)."""
    if not name:
        return "is empty"
    if any(ord(c) < 32 or ord(c) == 127 for c in name):
        return "has a control character"
    if name != name.strip():
        return "starts or ends with a space"
    if '"' in name and "'" in name:
        return "has both quote characters"
    if name.startswith("{"):
        return "starts with { (a blackboard entry)"
    if name.startswith("!"):
        return "starts with ! (a negated literal in requires and results)"
    return None
MAX_RUNNING_BOUND = 15
GOAL_READERS = ("updated", "globally_updated")   # nav2's goal conditions ([goal] table)
# btcpp with a [blackboard]: the terminal event of a script node whose tick throws (or leaves
# a variable outside its domain): the tree stops there (docs/blackboard.md, "Errors")
SCRIPT_NODES = ("Script", "ScriptCondition", "SetBlackboard", "Precondition", "UnsetBlackboard")
POST_ERROR = "Post_error"     # a post-condition attribute's script (_onSuccess ...) throws
PRE_ERROR = "Pre_error"       # a pre-condition attribute's script (_skipIf ...) throws
LOOP_ERROR = "Loop_error"     # a Loop* wrote an element outside its value's declared domain
ERROR_EVENTS = tuple(n + "_error" for n in SCRIPT_NODES) + (POST_ERROR, PRE_ERROR, LOOP_ERROR)


@dataclass(frozen=True, slots=True)
class Action:
    """An action's model: guard, and the literals applied on success, running and failure."""

    name: str
    requires: tuple[Lit, ...]
    results: tuple[Lit, ...]
    on_running: tuple[Lit, ...]
    on_failure: tuple[Lit, ...]
    running_bound: int | None = None     # None: the mission's running_bound
    may_fail: bool = False               # may fail even when its requirement holds
    # btcpp, with a [blackboard]: what the action's output ports write when it succeeds, as
    # (port, script expression); the node's port "{entry}" names the variable written
    outputs: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True, slots=True)
class ConditionModel:
    """A condition node's answer chosen by its ports (``[instances.NAME] condition = "C"``):
    SUCCESS iff every literal of ``holds`` holds (``()``: always SUCCESS)."""

    name: str
    holds: tuple[Lit, ...]


def custom_node_clash(nodes: tuple, rules: Semantics) -> str | None:
    """The first custom node (``[nodes.NAME]``) whose name the release of ``rules`` has in its
    own library only as an older release's node (SequenceStar under 3.8), else None."""
    from .nodes import only_older_release_registers
    facts = rules.node_facts
    return next((c.name for c in nodes if only_older_release_registers(c.name, facts)), None)


@dataclass(frozen=True)
class Mission:
    name: str
    description: str
    conditions: tuple[str, ...]
    actions: tuple[Action, ...]
    init: tuple[tuple[str, bool], ...]          # conditions with a fixed initial value
    volatile: tuple[str, ...]
    running_bound: int
    spec: L.Formula
    spec_text: str
    source: str = "<mission>"
    grammar: str | None = None                  # search grammar file, relative to the mission
    semantics: str = DEFAULT.name               # a name in smtbt.semantics.SEMANTICS
    # models of single node instances, by their XML ``name``: (instance, action model)
    instances: tuple[tuple[str, Action], ...] = ()
    # named specs (``[specs]``): (name, LTL text), checked like the spec when the file is read
    specs: tuple[tuple[str, str], ...] = ()
    # btcpp: a position ``root_s`` / ``root_f`` after each tick the root completes, and
    # whether the run then stays there (docs/semantics.md, "Root events")
    root_events: bool = False
    stop_on_completion: bool = False
    # btcpp, ``[goal]``: the goal may change between ticks and these conditions read it, as
    # (condition, "updated" | "globally_updated"); None: no goal model (docs/semantics.md)
    goal: tuple[tuple[str, str], ...] | None = None
    # btcpp: the actions whose SUCCESS writes a new path, read by PathLongerOnApproach; None:
    # no path model (the decorator's "path updated" is the environment's)
    path_writers: tuple[str, ...] | None = None
    # btcpp, ``[blackboard]``: the declared variables; None: scripts are not modelled (a
    # ScriptCondition is the environment's choice, a Script succeeds)
    blackboard: tuple[Declared, ...] | None = None
    # the other BT.CPP XML files and folders of trees the application registers (``tree_files``,
    # ``tree_dirs``: paths as the loader resolved them; smtbt.syntax.tree_files)
    tree_files: tuple[str, ...] = ()
    tree_dirs: tuple[str, ...] = ()
    # btcpp: the BT.CPP release the robot runs (``btcpp_version``); None: the semantics'
    # own (4.8.2). Kept in :attr:`rules` (``Semantics.release``)
    btcpp_version: str | None = None
    # btcpp, ``[nodes.NAME]``: the project's own control and decorator nodes
    # (:class:`smtbt.nodes.custom.CustomNode`), ``like`` a library node or opaque
    custom_nodes: tuple = ()
    # btcpp: the ``[instances.NAME]`` tables that select their nodes by ports rather than by
    # XML name: (instance, ((port, text as written), ...))
    instance_ports: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = ()
    # btcpp: the ``[instances.NAME]`` tables that apply where the node's ports READ these
    # values when it is ticked (``when = { goal = "kitchen" }``): (instance, ((port, value),
    # ...)), value a str, int or bool as the TOML writes it
    instance_when: tuple[tuple[str, tuple[tuple[str, object], ...]], ...] = ()
    # btcpp: ``[instances.NAME] condition = "C"`` tables: (instance, ConditionModel)
    condition_instances: tuple[tuple[str, ConditionModel], ...] = ()
    _by_name: dict = field(default_factory=dict, compare=False, hash=False, repr=False)

    def __post_init__(self) -> None:
        try:
            rules = self.rules
        except MissionError as err:
            raise MissionError(err.message, source=self.source) from None
        if not rules.is_btcpp and (self.root_events or self.goal is not None
                                   or self.path_writers is not None
                                   or self.blackboard is not None):
            raise MissionError("the mission has root_events, [goal], path_writers or "
                               "[blackboard], btcpp "
                               "mission keys the paper semantics has not", source=self.source)
        self._by_name.update({a.name: a for a in self.actions})

    def action(self, name: str) -> Action | None:
        return self._by_name.get(name)

    def instance_action(self, name: str, instance: str | None,
                        ports: dict[str, str] | None = None) -> Action | None:
        """The model of one node instance: the first ``[instances.NAME]`` table with ``ports``
        whose every port the node writes so (``ports``: the node's port attributes, a
        ``<SubTree>``'s remapping resolved), else its own by XML name, else its action's.
        Tables with ``when`` are not static models (:meth:`value_models`)."""
        return self._static(self.instances, name, instance, ports) or self.action(name)

    def condition_model(self, name: str, instance: str | None,
                        ports: dict[str, str] | None = None) -> ConditionModel | None:
        """A condition node's model chosen as :meth:`instance_action` chooses an action's;
        None: the condition answers its own value."""
        return self._static(self.condition_instances, name, instance, ports)

    def _static(self, tables, name: str, instance: str | None, ports: dict[str, str] | None):
        by_ports = dict(self.instance_ports)
        when = dict(self.instance_when)
        if ports is not None:
            for iname, model in tables:
                want = by_ports.get(iname)
                if want and iname not in when and model.name == name and \
                        all(ports.get(k) == v for k, v in want):
                    return model
        if instance is not None:
            for iname, model in tables:
                if iname == instance and model.name == name and iname not in by_ports \
                        and iname not in when:
                    return model
        return None

    def value_models(self, name: str,
                     ports: dict[str, str]) -> tuple[tuple[str, tuple, object], ...]:
        """The ``when`` tables of node ``name`` (an action's or a condition's) whose
        ``ports``, if any, the node writes so, in file order: (instance, ((port, value),
        ...), Action | ConditionModel). Each applies at a tick where the node's ports read
        those values; the first that matches wins (docs/blackboard.md, "Models by port
        value")."""
        by_ports = dict(self.instance_ports)
        out = []
        for iname, when in self.instance_when:
            model = dict(self.instances).get(iname) or dict(self.condition_instances).get(iname)
            if model is None or model.name != name:
                continue
            if all(ports.get(k) == v for k, v in by_ports.get(iname, ())):
                out.append((iname, when, model))
        return tuple(out)

    def bound_of(self, action: Action) -> int:
        """How many ticks in a row ``action`` may return RUNNING."""
        return self.running_bound if action.running_bound is None else action.running_bound

    @property
    def rules(self) -> Semantics:
        """The record of the mission's semantics (what the name decides), at the BT.CPP
        release the mission names (``btcpp_version``)."""
        rules = semantics_named(self.semantics)
        return rules if self.btcpp_version is None else rules.at_release(self.btcpp_version)

    def with_semantics(self, semantics: str) -> "Mission":
        """The mission under another semantics (checked as at construction)."""
        return replace(self, semantics=semantics, _by_name={})

    def with_btcpp_version(self, version: str) -> "Mission":
        """The mission for a robot running BT.CPP ``version`` (checked as at construction;
        a ``[nodes.NAME]`` that the release's own library has is an error, as BT.CPP's
        factory refuses a second registration of a name)."""
        mission = replace(self, btcpp_version=version, _by_name={})
        clash = custom_node_clash(self.custom_nodes, mission.rules)
        if clash is not None:
            raise MissionError(f"[nodes.{clash}]: {clash} is a node of BehaviorTree.CPP "
                               f"{version}'s own library: remove the table to check it as "
                               f"that release's {clash}", source=self.source)
        return mission

    def is_action(self, name: str) -> bool:
        return name in self._by_name

    def is_condition(self, name: str) -> bool:
        return name in self.conditions

    def goal_reader(self, name: str) -> str | None:
        """How condition ``name`` reads the goal (``[goal]``), or None."""
        return dict(self.goal or ()).get(name)

    @property
    def node_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.actions) + self.conditions

    @functools.cached_property
    def events(self) -> tuple[str, ...]:
        """Every event a spec may name: ``Name_s/_f/_r/_h`` per node name, ``unknown``, ``idle``
        (and ``root_s``, ``root_f`` with ``root_events``).

        Computed once per mission (the search and every check ask for it)."""
        root = ROOT_EVENTS if self.root_events else ()
        errors = ERROR_EVENTS if self.blackboard is not None else ()
        facts = self.rules.node_facts        # the LogicErrors of the release's node rules
        thrown = facts.error_events if facts is not None else ()
        return tuple(n + s for n in self.node_names for s in EVENT_SUFFIXES) + (UNKNOWN, IDLE) \
            + root + errors + thrown

    def variable(self, name: str) -> Declared | None:
        """The declared blackboard variable ``name`` (``@name`` too), or None."""
        key = name[1:] if name.startswith("@") else name
        for d in self.blackboard or ():
            if d.name == key:
                return d
        return None

    def initial_value(self, cond: str) -> bool | None:
        return dict(self.init).get(cond)

    def with_spec(self, spec: L.Formula, text: str | None = None) -> "Mission":
        return replace(self, spec=spec, spec_text=text or L.to_text(spec), _by_name={})
