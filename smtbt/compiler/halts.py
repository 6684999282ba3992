"""What halting a node instance touches: the actions below it, the variables its halt()
resets, and the gates of the nodes that detach (BT.CPP's ``haltNode`` order). Worked out once
per instance, from the instances alone; the compiler's :class:`~.instances.Builder` has it
(a mixin), and a :class:`~.flow.Run` asks it."""

from __future__ import annotations

from typing import NamedTuple

from ..system import ACTION, StateVar
from .inst import Inst


class HaltPlan(NamedTuple):
    """What halting an instance touches (:meth:`Builder.halt_plan`): the actions below and
    the (variable, initial value, gate) resets; ``gates``, the gate variables in the order
    the halt tests them; ``plain_actions`` and ``plain_resets`` (variable -> its value after
    the halt, as :attr:`.paths.Path.now` keeps it), the same without gates (what the halt
    does when no node below detaches)."""
    actions: list[tuple[Inst, tuple[int, ...]]]
    resets: list[tuple[int, int, tuple[int, ...]]]
    gates: tuple[int, ...]
    plain_actions: list[Inst]
    plain_resets: dict[int, tuple[str, int]]


class HaltPlans:
    """The halt plans of a builder's instances (``insts``, ``vars``, ``kept``)."""

    insts: list[Inst]
    vars: list[StateVar]
    kept: list[bool]
    _plans: dict[int, HaltPlan]
    _scripts: dict[int, list | None]

    def halt_plan(self, k: int) -> HaltPlan:
        """What halting instance ``k`` touches, worked out once: the action instances below it
        (depth first, left to right: BT.CPP's halting order) and the (variable, initial value)
        pairs its halt() resets (all but the members BT.CPP keeps). Each comes with its gate:
        the ``running`` variables of the nodes above it (``k`` included) that
        :attr:`~smtbt.nodes.base.NodeType.detaches`; the halt reaches it only if all are 1."""
        plan = self._plans.get(k)
        if plan is None:
            actions: list[tuple[Inst, tuple[int, ...]]] = []
            resets: list[tuple[int, int, tuple[int, ...]]] = []
            stack: list[tuple[int, tuple[int, ...]]] = [(k, ())]
            while stack:
                i, gate = stack.pop()
                inst = self.insts[i]
                if inst.kind == ACTION:
                    actions.append((inst, gate))
                    continue
                resets += [(var, self.vars[var].init, gate) for var in inst.vars.values()
                           if not self.kept[var]]
                detaches = _detaches(inst)
                below = gate + (inst.vars["running"],) if detaches else gate
                if inst.type is None or inst.type.halts_child:
                    stack.extend((c, below) for c in reversed(inst.children))
            gates = tuple(dict.fromkeys([g for _, _, gate in resets for g in gate]
                                        + [g for _, gate in actions for g in gate]))
            plan = self._plans[k] = HaltPlan(actions, resets, gates,
                                             [inst for inst, _ in actions],
                                             {var: ("=", init) for var, init, _ in resets})
        return plan

    def ticking_facts(self, inst: Inst) -> tuple:
        """Tests that hold whenever leaf ``inst`` is ticked: each ancestor's
        :attr:`~smtbt.nodes.base.NodeType.ticking` facts for the child the leaf is under (a
        Parallel ticks only a child that is not done). Assumed at the start of the leaf's
        control paths, they drop the paths of configurations no run reaches."""
        out: list = []
        child = inst
        while child.parent is not None:
            parent = self.insts[child.parent]
            for name, op, k in parent.type.ticking(len(parent.children), child.index):
                out.append((parent.vars[name], op, k))
            child = parent
        return tuple(out)

    def halt_scripts(self, k: int) -> list[tuple[Inst, tuple[int, ...]]] | None:
        """Where the subtree of ``k`` has ``_onHalted`` scripts (or a count read from the
        blackboard, whose halt() resets it): its action instances and the other nodes with
        them, in the order BT.CPP's halt reaches them (post-order:
        ``haltNode`` halts the children before it runs the node's script), with their gates
        (as :meth:`halt_plan`'s); None where it has none."""
        got = self._scripts.get(k, 0)
        if got == 0:
            out: list[tuple[Inst, tuple[int, ...]]] = []
            any_script = False

            def walk(i: int, gate: tuple[int, ...]) -> None:
                nonlocal any_script
                inst = self.insts[i]
                halted = "_onHalted" in inst.params.get("post", {}) or \
                    "count_steps" in inst.params      # halt() resets a count read
                any_script = any_script or halted
                if inst.kind == ACTION:
                    out.append((inst, gate))
                    return
                detaches = _detaches(inst)
                below = gate + (inst.vars["running"],) if detaches else gate
                for c in inst.children if inst.type is None or inst.type.halts_child else ():
                    walk(c, below)
                if halted:
                    out.append((inst, gate))
            walk(k, ())
            got = self._scripts[k] = out if any_script else None
        return got


def _detaches(inst: Inst) -> bool:
    """Does the instance detach (``NodeType.detaches``, for its parameters), with the status
    variable that gates the halts below it?"""
    d = inst.type.detaches if inst.type is not None else False
    return bool(d(inst.params) if callable(d) else d) and "running" in inst.vars
