"""BehaviorTree.CPP 4.8.2's control nodes (``src/controls/*.cpp``), as tick rules.

Each rule follows the named source file line by line; ``docs/semantics.md`` gives the reading
in words. The asynchronous variants ``AsyncSequence`` and ``AsyncFallback`` are the same
classes with ``asynch_`` (``src/bt_factory.cpp`` 42, 44): after a child that was IDLE
completes with the status that goes on, they emit the wake-up signal and return RUNNING
(``sequence_node.cpp`` 66-72, ``fallback_node.cpp`` 57-63). ``Switch2`` ... ``Switch6`` are
in ``switch.py``.
"""

from __future__ import annotations

from dataclasses import replace

from .base import (FAILURE, RUNNING, SKIPPED, SUCCESS, Action, Ctx, Generate, NodeType,
                   PyTrees, Return, Tick, Var, Without, all_may_skip)
from .parallel import PARALLEL, PARALLEL_ALL, runtime_control

# what synthesis may rely on of the Sequence/Fallback kinds' derived outcomes: all of it
ALL_FACTS = frozenset({SUCCESS, FAILURE, RUNNING})


def _composite(cls: str, memory: bool) -> PyTrees:
    """py_trees' own Sequence / Selector, with or without memory."""
    return PyTrees(f"py_trees.composites.{cls}(name={{label!r}}, memory={memory}, "
                   "children=[{kids}])")


# -- Sequence / Fallback: resume at the running child (sequence_node.cpp, fallback_node.cpp) --

def _memory(go_on: str, stop: str, keep_on_stop: bool, yield_after_sync: bool):
    """Sequence (go_on=SUCCESS), Fallback (go_on=FAILURE), SequenceWithMemory (keep_on_stop).

    ``stop`` is the status that ends the node early; ``keep_on_stop``: SequenceWithMemory
    keeps its index on failure and halts the children from the current one; the others reset.
    """
    def enter(c: Ctx) -> Action:
        if c.child_can_skip_any:
            if c.test("active", "==", 0):      # !isStatusActive(status())
                c.set("skipped", 0)
            c.set("active", 1)
        return Tick(c.get("idx"))

    def reset(c: Ctx) -> None:
        """resetChildren() as the node completes: the children before the current one
        completed, the current one just did, the later ones were not ticked since the last
        reset (IDLE); none is RUNNING, so BT.CPP resets their status only. A SKIPPED child
        keeps the status it had (tree_node.cpp), so with one that may skip, they are halted."""
        if c.child_can_skip_any or keep_on_stop:
            c.reset_children()
            return
        for j in range(c.children):
            c.reset_child_status(j)

    def finish(c: Ctx) -> Action:
        all_skipped = c.child_can_skip_any and c.test("skipped", "==", c.children)
        reset(c)
        c.set("idx", 0)
        if c.child_can_skip_any:
            c.set("skipped", 0)
        return Return(SKIPPED if all_skipped else go_on)

    def resume(c: Ctx, i: int, status: str) -> Action:
        if status == RUNNING:
            return Return(RUNNING)
        if status == stop:
            if keep_on_stop:
                for j in range(i, c.children):
                    c.halt_child(j)
            else:
                reset(c)
                c.set("idx", 0)
            return Return(stop)
        c.set("idx", i + 1)
        if status == SKIPPED:
            c.add("skipped", 1)
        elif yield_after_sync and c.child_was_idle(i) and i + 1 < c.children:
            return Return(RUNNING)        # emitWakeUpSignal(): the root is ticked again
        if i + 1 < c.children:
            return Tick(i + 1)
        return finish(c)

    return enter, resume


def _halt_resets_index(enter, resume):
    """The rule of a node whose halt() sets its index to 0 (SequenceWithMemory 4.0.2-4.4.0).

    BT.CPP calls halt() only on a RUNNING node (``haltChild``); a halt of a node that failed
    and kept its index (its parent's resetChildren()) leaves the index. The compiler's halt
    resets a node's members whether it ran or not, so the index is kept over halts and the
    rule forgets it at its next tick if it was halted while RUNNING: ``ran`` (kept over halts)
    says it last returned RUNNING, ``live`` (reset by every halt) that no halt came since."""
    def enter_(c: Ctx) -> Action:
        if c.test("ran", "==", 1) and c.test("live", "==", 0):
            c.set("idx", 0)
        return enter(c)

    def resume_(c: Ctx, i: int, status: str) -> Action:
        act = resume(c, i, status)
        if isinstance(act, Return):
            running = 1 if act.status == RUNNING else 0
            c.set("ran", running)
            c.set("live", running)
        return act

    return enter_, resume_


def _memory_vars(kept: bool, halt_resets: bool = False):
    def variables(n: int, p: dict, kids: list[bool]) -> list[Var]:
        out = [Var("idx", n, kept_on_halt=kept)]
        if any(kids):
            out += [Var("skipped", n + 1), Var("active", 2, status=True)]
        if halt_resets:
            out += [Var("ran", 2, kept_on_halt=True), Var("live", 2)]
        return out
    return variables


def _memory_type(name: str, source: str, go_on: str, stop: str, keep: bool, yields: bool,
                 description: str, halt_resets: bool = False, **facets) -> NodeType:
    """``halt_resets``: a halt of the RUNNING node sets its index to 0 (SequenceWithMemory
    4.0.2-4.4.0; from 4.4.1 its index is kept, as it is on a failure)."""
    enter, resume = _memory(go_on, stop, keep, yields)
    if halt_resets:
        enter, resume = _halt_resets_index(enter, resume)
    return NodeType(name, "control", source, min_children=1, max_children=None,
                    variables=_memory_vars(keep, halt_resets), enter=enter, resume=resume,
                    uses_prev_status=yields, can_skip=all_may_skip, description=description,
                    **facets)


SEQUENCE = _memory_type("Sequence", "src/controls/sequence_node.cpp", SUCCESS, FAILURE, False,
                        False, "ticks its children in order, resuming at the running one; "
                        "a failure resets it", pytrees=_composite("Sequence", True),
                        search_facts=ALL_FACTS, repair=(), generate=Generate())
FALLBACK = _memory_type("Fallback", "src/controls/fallback_node.cpp", FAILURE, SUCCESS, False,
                        False, "tries its children in order, resuming at the running one",
                        pytrees=_composite("Selector", True), search_facts=ALL_FACTS,
                        repair=(), generate=Generate())
_ASYNC_PY = Without("py_trees' composites do not return RUNNING after a child's success to "
                    "yield, and the shipped runtime has no such class")
_ASYNC_GEN = Without("drawn by tests/blackboard_gen.py's entry seeds (the btcpp pool's trees "
                     "stay as they were)")
ASYNC_SEQUENCE = _memory_type(
    "AsyncSequence", "src/controls/sequence_node.cpp", SUCCESS, FAILURE, False, True,
    "like Sequence, but after a child that was IDLE succeeds it returns RUNNING (the root is "
    "ticked again) before the next child", synthesis=False, pytrees=_ASYNC_PY,
    generate=_ASYNC_GEN, since="4.2.0")        # 1e27f646, src/bt_factory.cpp
ASYNC_FALLBACK = _memory_type(
    "AsyncFallback", "src/controls/fallback_node.cpp", FAILURE, SUCCESS, False, True,
    "like Fallback, but after a child that was IDLE fails it returns RUNNING (the root is "
    "ticked again) before the next child", synthesis=False, pytrees=_ASYNC_PY,
    generate=_ASYNC_GEN, since="4.2.0")
_SWM_FACETS = dict(pytrees=runtime_control("SequenceWithMemory"), repair=(),
                   generate=Generate(), since="4.0.1")   # 3.8's SequenceStar
_SWM_DESCRIPTION = ("like Sequence, but a failure keeps its place: the next tick resumes at "
                    "the child that failed")


def _swm_at_release(facts) -> NodeType:
    """SequenceWithMemory as a release has it: 4.0.2-4.4.0's halt() resets the child index
    (410e8885), 4.4.1's keeps it (f3a6c429, "don't reset SequenceWithMemory when halted")."""
    return SEQUENCE_WITH_MEMORY if facts.sequence_with_memory_halt_keeps_index else \
        _SWM_HALT_RESETS


SEQUENCE_WITH_MEMORY = _memory_type(
    "SequenceWithMemory", "src/controls/sequence_with_memory_node.cpp", SUCCESS, FAILURE, True,
    True, _SWM_DESCRIPTION, at_release=_swm_at_release, **_SWM_FACETS)
_STAR_FACETS = dict(
    pytrees=Without("SequenceStar as BT.CPP 3.8 has it (a halt resets its index, no RUNNING "
                    "after a synchronous success) is no class of the shipped py_trees "
                    "runtime"), repair=(), generate=Generate(), synthesis=False,
    until="3.8.8")


def _star_at_release(facts) -> NodeType:
    """SequenceStar as a 3.8 release has it: #329 kept the index over a halt (3.8.0-3.8.1),
    ac72e9aa (3.8.2) resets it again (``sequence_star_node.cpp``, ``halt()``)."""
    return SEQUENCE_STAR_KEEPS if facts.sequence_with_memory_halt_keeps_index else SEQUENCE_STAR


_STAR_DESCRIPTION = ("BT.CPP 3's SequenceWithMemory: a failure keeps its place, a halt starts "
                     "it over; no RUNNING after a synchronous success")
# 3.8.7 sequence_star_node.cpp: the while loop goes on after a success (no wake-up signal),
# a failure halts the children from the current one and keeps the index, halt() resets it
SEQUENCE_STAR = _memory_type(
    "SequenceStar", "src/controls/sequence_star_node.cpp (3.8)", SUCCESS, FAILURE, True,
    False, _STAR_DESCRIPTION, halt_resets=True, at_release=_star_at_release, **_STAR_FACETS)
SEQUENCE_STAR_KEEPS = _memory_type(
    "SequenceStar", "src/controls/sequence_star_node.cpp (3.8.0-3.8.1)", SUCCESS, FAILURE,
    True, False, _STAR_DESCRIPTION, at_release=_star_at_release, **_STAR_FACETS)
_SWM_HALT_RESETS = _memory_type(
    "SequenceWithMemory", "src/controls/sequence_star_node.cpp (4.0.2-4.4.0)", SUCCESS,
    FAILURE, True, True, _SWM_DESCRIPTION, halt_resets=True, at_release=_swm_at_release,
    **{**_SWM_FACETS, "pytrees": Without(
        "SequenceWithMemory as BT.CPP 4.0.2-4.4.0 has it (a halt resets its index) is not the "
        "shipped runtime's class: export under --btcpp-version 4.8.2")})


# -- ReactiveSequence / ReactiveFallback (reactive_sequence.cpp, reactive_fallback.cpp) -----
#
# 4.8.2's rule is the default; ``at_release`` builds an earlier release's from its NodeFacts
# (smtbt.semantics; docs/semantics.md, "BT.CPP versions"): which children a RUNNING child
# halts, whether ReactiveFallback resets its children on every FAILURE, and the LogicError on
# a second RUNNING child.

def _reactive(name: str, go_on: str, stop: str, halts: str, resets_on_go_on: bool,
              throws: bool):
    """``halts``: the children a RUNNING child halts ("other", "before", "after" it);
    ``resets_on_go_on``: resetChildren() whenever the node returns ``go_on`` (False: only
    when no child returned SKIPPED, 4.3.5's ``failure_count == childrenCount()``);
    ``throws``: a RUNNING child other than ``running_child_`` throws a LogicError."""
    def halted(i: int, j: int) -> bool:
        return j != i and (halts == "other" or (j < i) == (halts == "before"))

    def enter(c: Ctx) -> Action:
        if c.child_can_skip_any:
            c.set("notskipped", 0)
            if not resets_on_go_on:
                c.set("skips", 0)
        return Tick(0)

    def resume(c: Ctx, i: int, status: str) -> Action:
        if status == RUNNING:
            for j in range(c.children):
                if halted(i, j):
                    c.halt_child(j)
            if throws:
                if c.test("running_child", "==", 0):
                    c.set("running_child", i + 1)
                elif c.test("running_child", "!=", i + 1):
                    c.throw(f"{name}_error")
            return Return(RUNNING)
        if c.child_can_skip_any and status != SKIPPED:
            c.set("notskipped", 1)
        if status == stop:
            c.reset_children()
            return Return(stop)
        if status == SKIPPED:
            c.halt_child(i)
            if not resets_on_go_on:
                c.set("skips", 1)
        if i + 1 < c.children:
            return Tick(i + 1)
        all_skipped = c.child_can_skip_any and c.test("notskipped", "==", 0)
        if resets_on_go_on or not c.child_can_skip_any or c.test("skips", "==", 0):
            c.reset_children()
        return Return(SKIPPED if all_skipped else go_on)

    return enter, resume


def _reactive_vars(resets_on_go_on: bool, throws: bool, sticky: bool):
    def variables(n: int, p: dict, kids: list[bool]) -> list[Var]:
        out = [Var("notskipped", 2)] if any(kids) else []
        if any(kids) and not resets_on_go_on:
            out.append(Var("skips", 2))
        if throws:
            # running_child_ + 1 (0: -1); 4.2.0-4.3.7 never reset it, 4.3.8 on when halted
            # or ticked from IDLE (part of the status)
            out.append(Var("running_child", n + 1, kept_on_halt=sticky, status=not sticky))
        return out
    return variables


_REACTIVE_ENTRIES: dict[tuple, NodeType] = {}


def _reactive_type(name: str, source: str, go_on: str, stop: str, description: str,
                   pytrees: PyTrees | Without, halts: str = "other", resets_on_go_on: bool = True,
                   throws: bool = False, sticky: bool = False) -> NodeType:
    """The entry for one combination of the release facts (one object per combination)."""
    key = (name, halts, resets_on_go_on, throws, sticky and throws)
    if key in _REACTIVE_ENTRIES:
        return _REACTIVE_ENTRIES[key]
    enter, resume = _reactive(name, go_on, stop, halts, resets_on_go_on, throws)
    sequence = go_on == SUCCESS

    def at_release(facts) -> NodeType:
        return _reactive_type(
            name, source, go_on, stop, description, pytrees,
            halts=facts.reactive_sequence_halts if sequence else facts.reactive_fallback_halts,
            resets_on_go_on=sequence or facts.reactive_fallback_resets_on_failure,
            throws=(facts.reactive_sequence_throws if sequence
                    else facts.reactive_fallback_throws),
            sticky=facts.reactive_running_child_sticky)

    if (halts, resets_on_go_on, throws) != ("other", True, False):
        also = ", a second RUNNING child throws" if throws else ""
        pytrees = Without(f"{name} as this BT.CPP release has it (a RUNNING child halts the "
                          f"children {halts} it{also}) is no py_trees composite: export "
                          f"under --btcpp-version 4.8.2")
    # a child before the RUNNING one that 4.3.5's ReactiveFallback does not halt, or a
    # FAILURE it does not reset, keeps its status and is ticked again
    keeps = (lambda n, i: True) if halts == "after" or not resets_on_go_on else \
        (lambda n, i: False)
    entry = NodeType(name, "control", source, min_children=1, max_children=None,
                     variables=_reactive_vars(resets_on_go_on, throws, sticky),
                     enter=enter, resume=resume, can_skip=all_may_skip,
                     keeps_child_status=keeps, description=description,
                     search_facts=ALL_FACTS, repair=(), generate=Generate(), pytrees=pytrees,
                     at_release=at_release)
    _REACTIVE_ENTRIES[key] = entry
    return entry


REACTIVE_SEQUENCE = _reactive_type(
    "ReactiveSequence", "src/controls/reactive_sequence.cpp", SUCCESS, FAILURE,
    "re-ticks every child from the first at each tick; a running child halts the others",
    pytrees=_composite("Sequence", False))
REACTIVE_FALLBACK = _reactive_type(
    "ReactiveFallback", "src/controls/reactive_fallback.cpp", FAILURE, SUCCESS,
    "re-tries every child from the first at each tick; a running child halts the others",
    pytrees=_composite("Selector", False))


# -- IfThenElse (if_then_else_node.cpp) ----------------------------------------------------

def _ite_enter(c: Ctx) -> Action:
    for k in (1, 2):
        if k < c.children and c.test("branch", "==", k):
            return Tick(k)
    return Tick(0)


def _ite_resume(c: Ctx, i: int, status: str) -> Action:
    if i == 0:
        if status == RUNNING:
            return Return(RUNNING)
        if status == SUCCESS:
            c.set("branch", 1)
            return Tick(1)
        if c.children == 3:
            c.set("branch", 2)
            return Tick(2)
        return Return(FAILURE)       # no reset: the condition child keeps its status
    if status == RUNNING:
        return Return(RUNNING)
    c.reset_children()
    c.set("branch", 0)
    return Return(status)


def _two_or_three(name: str):
    def check(n: int, p: dict, kids: list[bool]) -> str | None:
        if n not in (2, 3):
            return f"{name} must have 2 or 3 children, not {n}"
        if kids[0]:
            return (f"{name}'s first child may return SKIPPED (RunOnce): BT.CPP then throws "
                    f"a logic error")
        return None
    return check


IF_THEN_ELSE = NodeType(
    "IfThenElse", "control", "src/controls/if_then_else_node.cpp", min_children=2,
    max_children=3, variables=lambda n, p, kids: [Var("branch", 3)], enter=_ite_enter,
    resume=_ite_resume, keeps_child_status=lambda n, i: i == 0 and n == 2,
    can_skip=lambda p, kids: any(kids[1:]), check=_two_or_three("IfThenElse"),
    description="ticks the first child once; then the second if it succeeded, else the third",
    pytrees=runtime_control("IfThenElse"), generate=Generate(branch=True))


# -- WhileDoElse (while_do_else_node.cpp) --------------------------------------------------

def _wde_enter(c: Ctx) -> Action:
    return Tick(0)


def _wde_resume(c: Ctx, i: int, status: str) -> Action:
    if i == 0:
        if status == RUNNING:
            return Return(RUNNING)
        if status == SUCCESS:
            if c.children == 3:
                c.halt_child(2)
            return Tick(1)
        if c.children == 3:
            c.halt_child(1)
            return Tick(2)
        c.reset_children()
        return Return(FAILURE)
    if status == RUNNING:
        return Return(RUNNING)
    c.reset_children()
    return Return(status)


def _exactly_three(n: int, p: dict, kids: list[bool]) -> str | None:
    if n != 3:
        return (f"WhileDoElse must have 3 children, not {n}, before BT.CPP 4.3.5 (74c7dd7d "
                f"allows 2; 3.8's tick throws 'WhileDoElse must have 3 children')")
    return _two_or_three("WhileDoElse")(n, p, kids)


WHILE_DO_ELSE = NodeType(
    "WhileDoElse", "control", "src/controls/while_do_else_node.cpp", min_children=2,
    max_children=3, enter=_wde_enter, resume=_wde_resume,
    keeps_child_status=lambda n, i: i == 0, can_skip=lambda p, kids: any(kids[1:]),
    check=_two_or_three("WhileDoElse"),
    description="ticks the first child at every tick; the second while it succeeds, else "
                "the third, halting the other",
    pytrees=runtime_control("WhileDoElse"), generate=Generate(branch=True),
    at_release=lambda facts: WHILE_DO_ELSE if facts.while_do_else_two_children
    else WHILE_DO_ELSE_THREE)
WHILE_DO_ELSE_THREE = replace(WHILE_DO_ELSE, check=_exactly_three)


# in the order the lockstep generator and the repair vocabulary draw them
CONTROLS = (SEQUENCE, FALLBACK, ASYNC_SEQUENCE, ASYNC_FALLBACK, REACTIVE_SEQUENCE,
            REACTIVE_FALLBACK, SEQUENCE_WITH_MEMORY,
            PARALLEL, PARALLEL_ALL, IF_THEN_ELSE, WHILE_DO_ELSE)
