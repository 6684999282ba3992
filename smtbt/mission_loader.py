"""Mission files (``missions/*.toml``) -> :class:`smtbt.mission.Mission`.

Everything is checked when the file is read, and every error names the file, the line (where
TOML gives one or the key can be found) and the reason. The model itself, and the rules every
mission follows however it is built, live in :mod:`smtbt.mission`.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

from . import logic as L
from .errors import MissionError, SmtbtError, did_you_mean
from .mission import (EVENT_SUFFIXES, MAX_RUNNING_BOUND, NAME_RE, RESERVED, ROOT, GOAL_READERS,
                      Action, Lit, Mission, node_name_problem)
from .nodes import use_release
from .nodes.custom import read_custom_nodes, use_mission_nodes
from .resources import folder
from .mission_tables import ACTION_KEYS, CONDITION_INSTANCE_KEYS, INSTANCE_KEYS, TableReader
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


class _Builder(TableReader):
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
        use_release(self.rules.node_facts)   # the names the mission's release has already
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
    sec_re = re.compile(r"\s*\[\[?\s*" + r"((actions|nodes|instances)\s*\.\s*)?" + re.escape(key)
                        + r"\s*[\].]")
    for i, ln in enumerate(lines):
        if sec_re.match(ln):
            return i + 1, 1
    return None, None
