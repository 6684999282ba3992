"""The per-action and per-instance tables of a mission file (``[actions.NAME]``,
``[instances.NAME]``): read and checked as :mod:`smtbt.mission_loader` reads the rest, each
error located. A mixin of the loader's builder, which gives ``fail`` (a located
:class:`~smtbt.errors.MissionError`) and ``rules`` (the mission's semantics, read first).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from .errors import MissionError, SmtbtError, did_you_mean
from .mission import MAX_RUNNING_BOUND, Action, ConditionModel, Lit
from .nodes.attributes import is_port_name
from .script import parse_script
from .semantics import Semantics

ACTION_KEYS = {"requires", "results", "on_running", "on_failure", "running_bound", "may_fail",
               "outputs"}
# an [instances.NAME] table's own keys, beside an action's
INSTANCE_KEYS = {"action", "ports", "when"}
# an [instances.NAME] table of a condition (``condition = "C"``): all its keys
CONDITION_INSTANCE_KEYS = {"condition", "ports", "when", "holds"}


class TableReader:
    """The readers of ``[actions.NAME]`` and ``[instances.NAME]`` tables."""

    rules: Semantics

    def fail(self, message: str, key: str | None = None,
             section: str | None = None) -> MissionError:   # pragma: no cover - the loader's
        raise NotImplementedError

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


def _instance_key(raw: dict[str, Any], key: str) -> Iterator[tuple[str, Any, str]]:
    """(name, value, section) of each ``[instances.NAME]`` table that gives ``key``."""
    for iname, v in (raw.get("instances") or {}).items():
        value = v.get(key) if isinstance(v, dict) else None
        if value is not None:
            yield iname, value, f"instances.{iname}"
