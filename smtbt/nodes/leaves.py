"""BehaviorTree.CPP 4.8.2's built-in leaves, used where the mission does not model them.

They have no effect on the mission's conditions and emit no event: what they do shows only in
the control flow. ``Script``, ``ScriptCondition`` and ``SetBlackboard`` run their scripts
(and ``UnsetBlackboard`` erases its entry) through ``Ctx.script`` when the mission declares a
``[blackboard]`` (docs/blackboard.md);
without one their scripts are kept on the tree and reported as not modelled, and a
``ScriptCondition``'s result is the environment's choice. ``Sleep`` with ``msec > 0`` is RUNNING at its first tick and then ends at any tick
(time is abstracted as for ``Delay``).
"""

from __future__ import annotations

from .base import FAILURE, RUNNING, SUCCESS, Ctx, Generate, NodeType, Port, PyTrees, Var, Without

SUCCEEDS = PyTrees("py_trees.behaviours.Success(name={label!r})")
AS_ALWAYS_SUCCESS = Without("it behaves as AlwaysSuccess here, which the generator draws")


def _const(status: str):
    return lambda c: status


def _script_condition(c: Ctx) -> str:
    return SUCCESS if c.script("condition") else FAILURE


def _script(c: Ctx) -> str:
    c.script("script")
    return SUCCESS


def _set_blackboard(c: Ctx) -> str:
    c.script("set")
    return SUCCESS


def _sleep(c: Ctx) -> str:
    if c.param("msec") <= 0:
        return SUCCESS
    if c.test("running", "==", 0):
        c.set("running", 1)
        return RUNNING
    if c.choose("sleep over"):
        c.set("running", 0)
        return SUCCESS
    return RUNNING


def _leaf(name: str, source: str, rule, description: str, **kw) -> NodeType:
    kw.setdefault("synthesis", False)             # a grammar names mission leaves only
    return NodeType(name, "leaf", source, leaf=rule, description=description, **kw)


_ACTIONS = "include/behaviortree_cpp/actions/"
ALWAYS_SUCCESS = _leaf("AlwaysSuccess", _ACTIONS + "always_success_node.h", _const(SUCCESS),
                       "succeeds", pytrees=SUCCEEDS, generate=Generate())
ALWAYS_FAILURE = _leaf("AlwaysFailure", _ACTIONS + "always_failure_node.h", _const(FAILURE),
                       "fails", pytrees=PyTrees("py_trees.behaviours.Failure(name={label!r})"),
                       generate=Generate())
SCRIPT = _leaf("Script", _ACTIONS + "script_node.h", _script,
               "runs a script: SUCCESS, or the tree stops with Script_error (without a "
               "[blackboard]: not modelled, it succeeds)", pytrees=SUCCEEDS,
               generate=AS_ALWAYS_SUCCESS, since="4.0.1")
SET_BLACKBOARD = _leaf("SetBlackboard", _ACTIONS + "set_blackboard_node.h", _set_blackboard,
                       "writes value into output_key (without a [blackboard]: not modelled, "
                       "it succeeds)",
                       pytrees=SUCCEEDS, generate=AS_ALWAYS_SUCCESS)
UNSET_BLACKBOARD = _leaf("UnsetBlackboard", _ACTIONS + "unset_blackboard_node.h",
                         _script, "erases the entry key (with a [blackboard]: the variable "
                         "leaves its declared domain, a stop; without one: not modelled, it "
                         "succeeds)",
                         pytrees=SUCCEEDS, generate=AS_ALWAYS_SUCCESS,
                         since="4.4.3")           # ceb25a7f, src/bt_factory.cpp
SCRIPT_CONDITION = _leaf("ScriptCondition", _ACTIONS + "script_condition.h", _script_condition,
                         "SUCCESS / FAILURE by the script's cast to bool, or the tree stops "
                         "(without a [blackboard]: not modelled, either result)",
                         pytrees=PyTrees("ScriptCondition({label!r}, env)"),
                         generate=Generate(attrs=lambda rng, n: (("code", "true"),)),
                         since="4.3.1")         # 4a0e337b
SLEEP = _leaf("Sleep", "src/actions/sleep_node.cpp", _sleep,
              "RUNNING for msec milliseconds (here: any number of ticks), then succeeds",
              ports=(Port("msec", "int", None, minimum=0),),
              variables=lambda n, p, kids: [Var("running", 2)],
              pytrees=PyTrees("Sleep({label!r}, env, {p[msec]!r})"),
              generate=Without("time: BT.CPP sleeps in real time, which a lockstep run does "
                               "not choose"), since="4.3.0")     # 1ec2b503

LEAVES = (ALWAYS_SUCCESS, ALWAYS_FAILURE, SCRIPT, SET_BLACKBOARD, UNSET_BLACKBOARD,
          SCRIPT_CONDITION, SLEEP)
