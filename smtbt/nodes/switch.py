"""BehaviorTree.CPP 4.8.2's ``Switch2`` ... ``Switch6`` (``controls/switch_node.h``).

``SwitchN`` has N ``case_i`` ports and N + 1 children, the last the default. At every tick it
reads ``variable`` and the cases as strings and ticks the first child whose case equals the
variable by ``details::CheckStringEquality`` (``src/controls/switch_node.cpp``: the same
string, or both integers by ``std::stoi``, or both reals by ``std::stod`` within float's
epsilon), else the default; a case port that is absent matches nothing. When the match
differs from the child that was RUNNING, that child is halted first. A child's SUCCESS or
FAILURE resets the children; SKIPPED does not.

The rule asks ``Ctx.script("match", i)`` whether the variable matches case ``i``: with a
``[blackboard]`` a step over the variable (:mod:`smtbt.compiler.scripts`), without one the
environment's choice, and a literal ``variable`` is decided when the tree is compiled.
"""

from __future__ import annotations

from .base import (COMPLETED, RUNNING, SKIPPED, Action, Ctx, Generate, NodeType, Port,
                   Return, Tick, Var, Without)

ABSENT = ()          # the default of a case port: getInput fails, the case matches nothing


def _enter(cases: int):
    def enter(c: Ctx) -> Action:
        match = cases                                  # the default child
        for i in range(cases):
            if c.script("match", i):
                match = i
                break
        for j in range(cases + 1):                     # halt the one running earlier
            if j != match and c.test("child", "==", j + 1):
                c.halt_child(j)
        return Tick(match)
    return enter


def _resume(c: Ctx, i: int, status: str) -> Action:
    if status == SKIPPED:
        c.set("child", 0)
        return Return(SKIPPED)
    if status == RUNNING:
        c.set("child", i + 1)
        return Return(RUNNING)
    assert status in COMPLETED
    c.reset_children()
    c.set("child", 0)
    return Return(status)


def _switch(cases: int) -> NodeType:
    return NodeType(
        f"Switch{cases}", "control", "include/behaviortree_cpp/controls/switch_node.h",
        ports=(Port("variable", "text"),) + tuple(Port(f"case_{i}", "text", ABSENT)
                                                 for i in range(1, cases + 1)),
        min_children=cases + 1, max_children=cases + 1,
        # running_child_ + 1 (0: none); halt() sets it to -1
        variables=lambda n, p, kids: [Var("child", cases + 2)],
        enter=_enter(cases), resume=_resume, can_skip=lambda p, kids: any(kids),
        description=f"ticks the child of the first of its {cases} cases that equals its "
                    f"variable (else the last, the default), halting the one that ran before",
        synthesis=False,
        pytrees=Without("py_trees has no script language; a Switch reads the blackboard"),
        generate=Without("its variable is a blackboard entry: drawn by "
                         "tests/blackboard_gen.py"))


SWITCHES = tuple(_switch(n) for n in range(2, 7))
