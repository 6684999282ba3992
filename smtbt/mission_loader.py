"""Mission files (``missions/*.toml``) -> :class:`smtbt.mission.Mission`.

Everything is checked when the file is read, and every error names the file, the line (where
TOML gives one or the key can be found) and the reason. The model itself, and the rules every
mission follows however it is built, live in :mod:`smtbt.mission`.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from . import logic as L
from .errors import MissionError, SmtbtError, did_you_mean
from .mission import (EVENT_SUFFIXES, MAX_RUNNING_BOUND, NAME_RE, RESERVED, ROOT, GOAL_READERS,
                      Action, ConditionModel, Lit, Mission, node_name_problem)
from .nodes.attributes import is_port_name
from .nodes.custom import read_custom_nodes, use_mission_nodes
from .resources import folder
from .script import parse_script
from .script.domains import DeclarationError, Declared, declare_all
from .semantics import DEFAULT, SEMANTICS, semantics_named
from .spec import parse_spec

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

TOP_KEYS = {"name", "description", "conditions", "spec", "running_bound", "volatile", "init",
            "actions", "grammar", "semantics", "instances", "specs", "root_events",
            "stop_on_completion", "goal", "path_writers", "blackboard", "tree_files",
            "tree_dirs", "btcpp_version", "nodes"}
ACTION_KEYS = {"requires", "results", "on_running", "on_failure", "running_bound", "may_fail",
               "outputs"}
# an [instances.NAME] table's own keys, beside an action's
INSTANCE_KEYS = {"action", "ports", "when"}
# an [instances.NAME] table of a condition (``condition = "C"``): all its keys
CONDITION_INSTANCE_KEYS = {"condition", "ports", "when", "holds"}


def bundled_names() -> list[str]:
    root = folder("missions")
    return sorted(p.name[:-5] for p in root.iterdir() if p.name.endswith(".toml"))


def load_mission(arg: str | Path) -> Mission:
    """Load a mission from a path, or a bundled mission by name (``pickup``)."""
    path = Path(arg)
    if path.is_file():
        try:
            data = path.read_bytes()
        except OSError as e:
            raise MissionError(f"cannot read mission: {e.strerror}", source=str(path)) from None
        return parse_mission(data, str(path))
    name = str(arg)
    if name in bundled_names():
        res = folder("missions").joinpath(name + ".toml")
        return parse_mission(res.read_bytes(), f"missions/{name}.toml")
    raise MissionError(f"no mission file {name!r} and no bundled mission of that name"
                       f"{did_you_mean(name, bundled_names())}; bundled: "
                       f"{', '.join(bundled_names())}")


def parse_mission(data: bytes | str, source: str = "<mission>") -> Mission:
    if isinstance(data, bytes):
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as e:
            raise MissionError(f"not UTF-8 text (byte {e.start})", source=source) from None
    else:
        text = data
    text = text.removeprefix("\ufeff")  # a byte-order mark some editors write
    if len(text) > 1_000_000:
        raise MissionError("mission file is too long", source=source)
    raw = read_toml(text, source)
    mission = _Builder(text, source).build(raw)
    use_mission_nodes(mission.custom_nodes, mission.rules.node_facts)  # its <NAME> elements, release
    return mission


def read_toml(text: str, source: str) -> dict[str, Any]:
    """The table of a TOML text; a syntax error is a :class:`MissionError` at its line and
    column (a mission's, or a project file's: :mod:`smtbt.commands.project`)."""
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
        if m:
            line, column = int(m.group(1)), int(m.group(2))
        else:  # "(at end of document)"
            lines = text.split("\n")
            line, column = len(lines), len(lines[-1]) + 1
        reason = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg).strip()
        raise MissionError(f"invalid TOML: {reason or 'syntax error'}", source=source,
                           line=line, column=column) from None
    except RecursionError:
        raise MissionError("invalid TOML: nested too deeply", source=source) from None
    return raw


class _Builder:
    def __init__(self, text: str, source: str) -> None:
        self.text = text
        self.source = source
        self.rules = DEFAULT

    def fail(self, message: str, key: str | None = None, section: str | None = None) -> MissionError:
        line, col = _locate(self.text, key, section) if key else (None, None)
        return MissionError(message, source=self.source, line=line, column=col)

    def build(self, raw: dict[str, Any]) -> Mission:
        """The mission of a TOML table, checked in file order, each error located."""
        self.check_keys(raw)
        name = self.string(raw, "name")
        description = self.string(raw, "description") if "description" in raw else ""
        conditions = tuple(self.names(raw, "conditions"))
        raw_actions = self.action_tables(raw, conditions)
        semantics = self.semantics(raw)
        actions = tuple(self.action(a, v, conditions) for a, v in raw_actions.items())
        bound = self.running_bound(raw)
        volatile = tuple(self.names(raw, "volatile")) if "volatile" in raw else ()
        for v in volatile:
            if v not in conditions:
                raise self.fail(f"volatile {v!r} is not a condition"
                                f"{did_you_mean(v, conditions)}", "volatile")
        init = self.init(raw, conditions)
        grammar = self.string(raw, "grammar") if "grammar" in raw else None
        if not self.rules.is_btcpp:
            self.check_paper_actions(raw, actions)
        instances, cond_instances = self.instances(raw, raw_actions, actions, conditions)
        spec_text = self.spec_text(raw["spec"])
        root_events, stop = self.root_keys(raw, conditions + tuple(raw_actions))
        goal = self.goal(raw, conditions, volatile)
        writers = self.path_writers(raw, raw_actions)
        board = self.blackboard(raw, conditions + tuple(raw_actions))
        mission = Mission(name, description, conditions, actions, init, volatile, bound,
                          L.TRUE, spec_text, self.source, grammar, semantics, instances,
                          self.named_specs(raw), root_events, stop, goal, writers, board,
                          tree_files=self.tree_paths(raw, "tree_files"),
                          tree_dirs=self.tree_paths(raw, "tree_dirs"),
                          btcpp_version=self.rules.release,
                          custom_nodes=self.custom_nodes(raw, conditions + tuple(raw_actions)),
                          instance_ports=self.instance_ports(raw),
                          instance_when=self.instance_when(raw),
                          condition_instances=cond_instances)
        return self.with_specs(mission, raw["spec"], spec_text)

    def custom_nodes(self, raw: dict[str, Any], leaves: tuple[str, ...]) -> tuple:
        """``[nodes.NAME]``: the project's control and decorator nodes (btcpp only)."""
        if "nodes" not in raw:
            return ()
        if not self.rules.is_btcpp:
            raise self.fail("[nodes.*] (custom control and decorator nodes) is a btcpp "
                            "mission key; the paper semantics has only -> and ?", "nodes")
        if isinstance(raw["nodes"], dict):
            for name in raw["nodes"]:
                self.check_name(name, "node", name, "nodes")
        return read_custom_nodes(raw["nodes"], leaves,
                                 lambda msg, key, section: self.fail(msg, key, section))

    def check_keys(self, raw: dict[str, Any]) -> None:
        """No unknown top-level key; the required ones are there."""
        for k in raw:
            if k not in TOP_KEYS:
                raise self.fail(f"unknown key {k!r}{did_you_mean(k, TOP_KEYS)} "
                                f"(known: {', '.join(sorted(TOP_KEYS))})", k)
        for k in ("name", "conditions", "spec"):
            if k not in raw:
                raise self.fail(f"missing key {k!r}")

    def action_tables(self, raw: dict[str, Any], conditions: tuple[str, ...]) -> dict[str, Any]:
        """The ``[actions.Name]`` tables, their names checked against the conditions' (and
        every condition's against the events')."""
        raw_actions = raw.get("actions", {})
        if not isinstance(raw_actions, dict):
            raise self.fail("'actions' must be a table of [actions.Name] sections", "actions")
        for a in raw_actions:
            self.check_name(a, "action", a, "actions")
            if a in conditions:
                raise self.fail(f"{a!r} is both an action and a condition", a, f"actions.{a}")
        events = {n + s for n in list(conditions) + list(raw_actions) for s in EVENT_SUFFIXES}
        for c in conditions:
            if c in events:
                raise self.fail(f"condition {c!r} has the name of an event", "conditions")
        return raw_actions

    def semantics(self, raw: dict[str, Any]) -> str:
        """The ``semantics`` key (default btcpp); its record becomes :attr:`rules`."""
        semantics = self.string(raw, "semantics") if "semantics" in raw else DEFAULT.name
        if semantics not in SEMANTICS:
            raise self.fail(f"'semantics' must be one of {', '.join(repr(x) for x in SEMANTICS)}"
                            f"{did_you_mean(semantics, SEMANTICS)}", "semantics")
        self.rules = semantics_named(semantics)
        if "btcpp_version" in raw:      # the release the robot runs, kept in the record
            try:
                self.rules = self.rules.at_release(self.string(raw, "btcpp_version"))
            except MissionError as err:
                raise self.fail(err.message, "btcpp_version") from None
        return semantics

    def running_bound(self, raw: dict[str, Any]) -> int:
        bound = raw.get("running_bound", 2)
        if not isinstance(bound, int) or isinstance(bound, bool) or not 0 <= bound <= MAX_RUNNING_BOUND:
            raise self.fail(f"'running_bound' must be an integer from 0 to {MAX_RUNNING_BOUND}",
                            "running_bound")
        return bound

    def init(self, raw: dict[str, Any], conditions: tuple[str, ...]) -> tuple[Lit, ...]:
        """``[init]``: condition = true | false, the conditions with a fixed initial value."""
        init_raw = raw.get("init", {})
        if not isinstance(init_raw, dict):
            raise self.fail("'init' must be a table of condition = true|false", "init")
        init = []
        for c, v in init_raw.items():
            if c not in conditions:
                raise self.fail(f"init: {c!r} is not a condition{did_you_mean(c, conditions)}",
                                c, "init")
            if not isinstance(v, bool):
                raise self.fail(f"init: {c!r} must be true or false", c, "init")
            init.append((c, v))
        return tuple(init)

    def check_paper_actions(self, raw: dict[str, Any], actions: tuple[Action, ...]) -> None:
        """The paper semantics has one running_bound for all actions and no instances."""
        for a in actions:
            if a.running_bound is not None or a.may_fail:
                key = "running_bound" if a.running_bound is not None else "may_fail"
                raise self.fail(f"action {a.name!r}: {key!r} is a btcpp mission key; the "
                                f"paper semantics has one running_bound for all actions",
                                key, f"actions.{a.name}")
        if "instances" in raw:
            raise self.fail("'instances' is a btcpp mission key (the paper semantics has "
                            "no node instances)", "instances")

    def instances(self, raw: dict[str, Any], raw_actions: dict[str, Any],
                  actions: tuple[Action, ...], conditions: tuple[str, ...]
                  ) -> tuple[tuple[tuple[str, Action], ...],
                             tuple[tuple[str, ConditionModel], ...]]:
        """``[instances.NAME]``: an action's table with keys of its own, per node instance
        (or per port text, ``ports``, or per value read, ``when``); or a condition's
        (``condition = "C"``, ``holds``: its answer)."""
        by_action = {a.name: a for a in actions}
        instances, cond = [], []
        raw_inst = raw.get("instances", {})
        if not isinstance(raw_inst, dict):
            raise self.fail("'instances' must be a table of [instances.NAME] sections", "instances")
        for iname, v in raw_inst.items():
            section = f"instances.{iname}"
            if isinstance(v, dict) and "condition" in v:
                cond.append((iname, self.condition_instance(iname, v, conditions, section)))
                continue
            if not isinstance(v, dict) or not isinstance(v.get("action"), str):
                raise self.fail(f"instance {iname!r} must be a table with action = \"ID\" (or "
                                f"condition = \"C\") and the keys of an action", iname,
                                "instances")
            base = by_action.get(v["action"])
            if base is None:
                raise self.fail(f"instance {iname!r}: {v['action']!r} is not an action"
                                f"{did_you_mean(v['action'], list(by_action))}", "action", section)
            if "when" in v and "running_bound" in v:
                raise self.fail(f"instance {iname!r}: a 'when' table cannot set running_bound "
                                f"(the node's RUNNING counter does not depend on a value it "
                                f"reads)", "running_bound", section)
            merged = {k: x for k, x in raw_actions[base.name].items()}
            merged.update({k: x for k, x in v.items() if k not in INSTANCE_KEYS})
            instances.append((iname, self.action(base.name, merged, conditions, section)))
        return tuple(instances), tuple(cond)

    def condition_instance(self, iname: str, v: dict, conditions: tuple[str, ...],
                           section: str) -> ConditionModel:
        """``[instances.NAME] condition = "C"``: where its ``ports`` / ``when`` say, condition
        node C answers SUCCESS iff every literal of ``holds`` holds."""
        name = v["condition"]
        if not isinstance(name, str) or name not in conditions:
            raise self.fail(f"instance {iname!r}: condition {name!r} is not a condition"
                            f"{did_you_mean(str(name), conditions)}", "condition", section)
        for k in v:
            if k not in CONDITION_INSTANCE_KEYS:
                raise self.fail(f"instance {iname!r}: unknown key {k!r} for a condition's table "
                                f"(known: {', '.join(sorted(CONDITION_INSTANCE_KEYS))})", k,
                                section)
        if "holds" not in v:
            raise self.fail(f"instance {iname!r}: a condition's table needs holds = [...], the "
                            f"literals whose conjunction it answers", "condition", section)
        items = v["holds"]
        if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
            raise self.fail(f"instance {iname!r}: 'holds' must be a list of literals like "
                            f"\"C\" or \"!C\"", "holds", section)
        out: dict[str, bool] = {}
        for item in items:
            neg = item.strip().startswith("!")
            c = item.strip()[1:].strip() if neg else item.strip()
            if c not in conditions or out.get(c) == neg:
                why = "is not a condition" if c not in conditions else "is both true and false"
                raise self.fail(f"instance {iname!r}: holds: {c!r} {why}"
                                f"{did_you_mean(c, conditions)}", "holds", section)
            out[c] = not neg
        return ConditionModel(name, tuple(out.items()))

    def instance_when(self, raw: dict[str, Any]) -> tuple[tuple[str, tuple], ...]:
        """``when = { goal = "kitchen" }`` of an ``[instances.NAME]`` table: the model applies
        at each tick where the node's port reads that value (a string, an integer or a
        bool, as BT.CPP's ``getInput`` returns it; the port names a blackboard entry or is a
        literal), to every node of its action whose ``ports`` (if given) match."""
        out = []
        for iname, when, section in _instance_key(raw, "when"):
            if not isinstance(when, dict) or not when:
                raise self.fail(f"instance {iname!r}: 'when' must be a table port = value "
                                f"(e.g. when = {{ goal = \"kitchen\" }})", "when", section)
            for port, value in when.items():
                if not isinstance(value, (str, int, bool)):
                    raise self.fail(f"instance {iname!r}: when.{port} must be a string, an "
                                    f"integer or a bool (the value the port reads), not "
                                    f"{type(value).__name__} {value!r}", "when", section)
                if not is_port_name(port):
                    raise self.fail(f"instance {iname!r}: when.{port}: not a port name",
                                    "when", section)
            if not self.rules.is_btcpp:
                raise self.fail(f"instance {iname!r}: 'when' is a btcpp key", "when", section)
            out.append((iname, tuple(when.items())))
        return tuple(out)

    def instance_ports(self, raw: dict[str, Any]) -> tuple[tuple[str, tuple], ...]:
        """``ports = { goal = "{kitchen}" }`` of an ``[instances.NAME]`` table: the model is
        that of every node of its action whose ports are written so (after a ``<SubTree>``'s
        remapping), rather than of the node named NAME. A value is the attribute's text: a
        literal, or ``{entry}``."""
        out = []
        for iname, ports, section in _instance_key(raw, "ports"):
            if not isinstance(ports, dict) or not ports:
                raise self.fail(f"instance {iname!r}: 'ports' must be a table port = \"value\" "
                                f"(e.g. ports = {{ goal = \"{{kitchen}}\" }})", "ports", section)
            for port, value in ports.items():
                if not isinstance(value, str):
                    raise self.fail(f"instance {iname!r}: ports.{port} must be a string, the "
                                    f"port's text in the XML (\"{{entry}}\" or a literal), not "
                                    f"{type(value).__name__} {value!r}", "ports", section)
                if not is_port_name(port):
                    raise self.fail(f"instance {iname!r}: ports.{port}: not a port name (BT.CPP's "
                                    f"IsAllowedPortName: a letter first, not name, ID or a "
                                    f"script attribute)", "ports", section)
            out.append((iname, tuple(sorted(ports.items()))))
        return tuple(out)

    def spec_text(self, spec_raw: Any) -> str:
        """``spec``: a formula, or a list of conjuncts."""
        if isinstance(spec_raw, list) and spec_raw and all(isinstance(s, str) for s in spec_raw):
            return " & ".join(f"({s})" for s in spec_raw)
        if isinstance(spec_raw, str):
            return spec_raw
        raise self.fail("'spec' must be an LTL formula (a string) or a list of conjuncts", "spec")

    def path_writers(self, raw: dict[str, Any],
                     raw_actions: dict[str, Any]) -> tuple[str, ...] | None:
        """``path_writers`` (btcpp only): actions whose success writes a new path."""
        if "path_writers" not in raw:
            return None
        writers = tuple(self.names(raw, "path_writers"))
        if not self.rules.is_btcpp:
            raise self.fail("'path_writers' is a btcpp mission key", "path_writers")
        for w in writers:
            if w not in raw_actions:
                raise self.fail(f"path_writers: {w!r} is not an action"
                                f"{did_you_mean(w, list(raw_actions))}", "path_writers")
        return writers

    def with_specs(self, mission: Mission, spec_raw: Any, spec_text: str) -> Mission:
        """The spec and the named specs parsed against the mission's names (an error is
        located at its key, and inside a one-line formula at its column)."""
        try:
            spec = parse_spec(spec_text, mission, infer=True)   # the tree may infer variables
        except SmtbtError as e:
            line, col = _locate(self.text, "spec", None)
            if line is not None and e.column is not None and e.line == 1 and isinstance(spec_raw, str):
                col = col + e.column  # column inside the quoted formula on the same line
            raise MissionError(f"spec: {e.message}", source=self.source, line=line,
                               column=col) from None
        for sname, text in mission.specs:
            try:
                parse_spec(text, mission, infer=True)
            except SmtbtError as e:
                line, col = _locate(self.text, sname, "specs")
                raise MissionError(f"specs.{sname}: {e.message}", source=self.source,
                                   line=line, column=col) from None
        return mission.with_spec(spec, spec_text)

    def root_keys(self, raw: dict[str, Any], names: tuple[str, ...]) -> tuple[bool, bool]:
        """``root_events`` and ``stop_on_completion`` (btcpp only; the second needs the first)."""
        out = []
        for key in ("root_events", "stop_on_completion"):
            v = raw.get(key, False)
            if not isinstance(v, bool):
                raise self.fail(f"{key!r} must be true or false", key)
            if v and not self.rules.is_btcpp:
                raise self.fail(f"{key!r} is a btcpp mission key (the paper semantics has no "
                                f"root status)", key)
            out.append(v)
        if out[1] and not out[0]:
            raise self.fail("'stop_on_completion' needs root_events = true (the run stays in "
                            "its root_s / root_f position)", "stop_on_completion")
        if out[0] and ROOT in names:
            raise self.fail(f"{ROOT!r} is a node of the mission: its events would be the "
                            f"root events of root_events = true", "root_events")
        return out[0], out[1]

    def goal(self, raw: dict[str, Any], conditions: tuple[str, ...],
             volatile: tuple[str, ...]) -> tuple[tuple[str, str], ...] | None:
        """``[goal]``: condition = "updated" | "globally_updated" (btcpp only)."""
        if "goal" not in raw:
            return None
        table = raw["goal"]
        if not isinstance(table, dict):
            raise self.fail("'goal' must be a table of condition = \"updated\" | "
                            "\"globally_updated\"", "goal")
        if not self.rules.is_btcpp:
            raise self.fail("'goal' is a btcpp mission key", "goal")
        for c, kind in table.items():
            if c not in conditions:
                raise self.fail(f"goal: {c!r} is not a condition{did_you_mean(c, conditions)}",
                                c, "goal")
            if kind not in GOAL_READERS:
                raise self.fail(f"goal: {c!r} must be one of "
                                f"{', '.join(repr(k) for k in GOAL_READERS)}", c, "goal")
            if c in volatile:
                raise self.fail(f"goal: {c!r} reads the goal, so it is not volatile (its "
                                f"value is what it last returned)", c, "goal")
        return tuple(table.items())

    def blackboard(self, raw: dict[str, Any],
                   names: tuple[str, ...]) -> tuple[Declared, ...] | None:
        """``[blackboard]``: variable = type name or table (btcpp only; smtbt.script.domains)."""
        if "blackboard" not in raw:
            return None
        table = raw["blackboard"]
        if not isinstance(table, dict):
            raise self.fail("'blackboard' must be a table of variable = type", "blackboard")
        if not self.rules.is_btcpp:
            raise self.fail("'blackboard' is a btcpp mission key", "blackboard")
        for var in table:
            self.check_name(var, "variable", var, "blackboard")
        try:
            return declare_all(table, names)
        except DeclarationError as e:
            raise self.fail(e.message, e.key, "blackboard") from None

    def tree_paths(self, raw: dict[str, Any], key: str) -> tuple[str, ...]:
        """``tree_files`` / ``tree_dirs``: the XML files / folders of trees the application
        registers (:mod:`smtbt.syntax.tree_files`), relative to the mission's folder; each
        must exist when the mission is read."""
        items = raw.get(key, [])
        if not isinstance(items, list) or not all(isinstance(x, str) and x for x in items):
            raise self.fail(f"{key!r} must be a list of paths (relative to the mission's "
                            f"folder)", key)
        base = Path(self.source).parent
        out = []
        for item in items:
            path = base / item
            folder = Path(str(path)[:-3]) if item.endswith("/**") else path
            dirs = key == "tree_dirs"
            if not (folder.is_dir() if dirs else path.is_file()):
                raise self.fail(f"{key}: {item!r} is not a {'folder' if dirs else 'file'} "
                                f"(looked for {path})", key)
            out.append(str(path))
        return tuple(out)

    def named_specs(self, raw: dict[str, Any]) -> tuple[tuple[str, str], ...]:
        table = raw.get("specs", {})
        if not isinstance(table, dict) or not all(isinstance(v, str) for v in table.values()):
            raise self.fail("'specs' must be a table of name = \"LTL\"", "specs")
        for sname in table:
            if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.-]*", sname):
                raise self.fail(f"spec name {sname!r} is not a name [A-Za-z_][A-Za-z0-9_.-]*",
                                sname, "specs")
        return tuple(table.items())

    def string(self, raw: dict, key: str) -> str:
        v = raw[key]
        if not isinstance(v, str):
            raise self.fail(f"{key!r} must be a string", key)
        return v

    def names(self, raw: dict, key: str) -> list[str]:
        v = raw[key]
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            raise self.fail(f"{key!r} must be a list of names", key)
        seen = set()
        for x in v:
            self.check_name(x, key[:-1] if key.endswith("s") else key, key)
            if x in seen:
                raise self.fail(f"{key}: {x!r} listed twice", key)
            seen.add(x)
        return v

    def check_name(self, name: str, what: str, key: str, section: str | None = None) -> None:
        """A variable's name is an identifier (scripts name it); a node's is any name BT.CPP
        accepts (:func:`smtbt.mission.node_name_problem`)."""
        if what == "variable":
            if not NAME_RE.match(name):
                raise self.fail(f"{what} name {name!r} is not an identifier "
                                f"[A-Za-z_][A-Za-z0-9_]*", key, section)
        elif (problem := node_name_problem(name)) is not None:
            raise self.fail(f"{what} name {name!r} {problem}", key, section)
        if name in RESERVED:
            raise self.fail(f"{what} name {name!r} is reserved", key, section)

    def action(self, name: str, v: Any, conditions: tuple[str, ...],
               section: str | None = None) -> Action:
        section = section or f"actions.{name}"
        if not isinstance(v, dict):
            raise self.fail(f"action {name!r} must be a table", name, "actions")
        for k in v:
            if k not in ACTION_KEYS:
                raise self.fail(f"action {name!r}: unknown key {k!r}"
                                f"{did_you_mean(k, ACTION_KEYS)} "
                                f"(known: {', '.join(sorted(ACTION_KEYS))})", k, section)

        def lits(key: str) -> tuple[Lit, ...]:
            items = v.get(key, [])
            if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
                raise self.fail(f"action {name!r}: {key!r} must be a list of literals like "
                                f"\"C\" or \"!C\"", key, section)
            out: dict[str, bool] = {}
            for item in items:
                text = item.strip()
                neg = text.startswith("!")
                c = text[1:].strip() if neg else text
                if c not in conditions:
                    raise self.fail(f"action {name!r}: {key}: {c!r} is not a condition"
                                    f"{did_you_mean(c, conditions)}", key, section)
                if c in out and out[c] == neg:
                    raise self.fail(f"action {name!r}: {key}: {c!r} is both required true and "
                                    f"false", key, section)
                out[c] = not neg
            return tuple(out.items())

        results = lits("results")
        # the paper's rule (section 4.1) clears the positive results; BT.CPP's leaves: no change
        reset = (tuple((c, False) for c, val in results if val)
                 if self.rules.resets_results else ())
        on_running = lits("on_running") if "on_running" in v else reset
        on_failure = lits("on_failure") if "on_failure" in v else reset
        bound = v.get("running_bound")
        if bound is not None and (not isinstance(bound, int) or isinstance(bound, bool)
                                  or not 0 <= bound <= MAX_RUNNING_BOUND):
            raise self.fail(f"action {name!r}: 'running_bound' must be an integer from 0 to "
                            f"{MAX_RUNNING_BOUND}", "running_bound", section)
        may_fail = v.get("may_fail", False)
        if not isinstance(may_fail, bool):
            raise self.fail(f"action {name!r}: 'may_fail' must be true or false", "may_fail",
                            section)
        return Action(name, lits("requires"), results, on_running, on_failure, bound, may_fail,
                      self.outputs(name, v, section))

    def outputs(self, name: str, v: dict, section: str) -> tuple[tuple[str, str], ...]:
        """``outputs = { port = "expression" }``: what the action's output ports write when it
        succeeds (a script expression; its syntax is checked here, its names when a tree uses
        the action)."""
        raw = v.get("outputs")
        if raw is None:
            return ()
        if not isinstance(raw, dict) or not raw:
            raise self.fail(f"action {name!r}: 'outputs' must be a table port = \"expression\" "
                            f"(e.g. outputs = {{ task = \"'A'\" }})", "outputs", section)
        for port, expr in raw.items():
            if not isinstance(expr, str):
                raise self.fail(f"action {name!r}: outputs.{port} must be a string, a script "
                                f"expression (\"'A'\", \"3\", \"battery - 1\"), not "
                                f"{type(expr).__name__} {expr!r}", "outputs", section)
            if not is_port_name(port):
                raise self.fail(f"action {name!r}: outputs.{port}: not a port name",
                                "outputs", section)
            if expr == "*":            # any value of the entry's domain
                continue
            try:
                parse_script(f"(\n{expr}\n)")
            except SmtbtError as e:
                raise self.fail(f"action {name!r}: outputs.{port}: {e.message}", "outputs",
                                section) from None
        if not self.rules.is_btcpp:
            raise self.fail(f"action {name!r}: 'outputs' is a btcpp key", "outputs", section)
        return tuple(raw.items())


def _locate(text: str, key: str | None, section: str | None) -> tuple[int | None, int | None]:
    """Best-effort line and column of ``key = `` (inside ``[section]`` when given)."""
    if key is None:
        return None, None
    lines = text.splitlines()
    start = 0
    if section:
        pat = re.compile(r"\s*\[\s*" + r"\s*\.\s*".join(map(re.escape, section.split("."))) + r"\s*\]")
        for i, ln in enumerate(lines):
            if pat.match(ln):
                start = i + 1
                break
    key_re = re.compile(r"\s*(\"?)" + re.escape(key) + r"\1\s*=")
    for i in range(start, len(lines)):
        m = key_re.match(lines[i])
        if m:
            eq = lines[i].index("=", m.end() - 1)
            rest = lines[i][eq + 1:]
            col = eq + 2 + (len(rest) - len(rest.lstrip()))
            return i + 1, col
    # ``[key]``, ``[actions.key]``, or a table under it (``[action.OpenDoor]``: a misspelt key)
    sec_re = re.compile(r"\s*\[\[?\s*" + r"(actions\s*\.\s*)?" + re.escape(key) + r"\s*[\].]")
    for i, ln in enumerate(lines):
        if sec_re.match(ln):
            return i + 1, 1
    return None, None


def _instance_key(raw: dict[str, Any], key: str) -> Iterator[tuple[str, Any, str]]:
    """(name, value, section) of each ``[instances.NAME]`` table that gives ``key``."""
    for iname, v in (raw.get("instances") or {}).items():
        value = v.get(key) if isinstance(v, dict) else None
        if value is not None:
            yield iname, value, f"instances.{iname}"
