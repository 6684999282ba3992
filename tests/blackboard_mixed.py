"""One seeded random generator that mixes every data node kind of the blackboard lockstep in
each tree (issue 18, "What it must show"), for ``tests/reference/test_blackboard_btcpp.py``.

A case is a random ``[blackboard]`` (``blackboard_gen.random_board``: 1 to 3 bool, int and
string variables, each with an ``init`` or free, so the start blackboard is random) and a
random tree of the BT.CPP library (depth 1 to 3) whose places hold, drawn together:

* ``Script``, ``ScriptCondition``, ``SetBlackboard``, ``UnsetBlackboard`` and
  ``WasEntryUpdated`` leaves with random code (mostly well typed, some that throw, some that
  leave the declared domain), the pre/post attributes on any node, ``Precondition``,
  ``Switch2`` ... ``Switch6``, ``Repeat`` / ``RetryUntilSuccessful`` counts read from the
  blackboard, ``SkipUnlessUpdated``, ``WaitValueUpdate``, ``LoopInt`` / ``LoopBool`` /
  ``LoopString`` / ``LoopDouble`` over literal queues, ``AsyncSequence`` / ``AsyncFallback``
  (``blackboard_gen._fill`` with its entry nodes);
* ``<SubTree>`` nodes (``blackboard_gen._subtree``): ports remapped ``p="{v}"`` and
  ``v="{=}"``, literal ports, ``_autoremap``, ``@v``, the subtree's own entries, a SubTree in a
  SubTree, the entry nodes and Loops inside naming their entries as the subtree sees them;
* output-port writers ``<Put name="wI" o="{v}"/>`` (an action whose port writes a literal,
  sometimes outside the domain, or any value of the variable: ``[instances.wI] outputs``),
  some inside a ``<SubTree>`` that remaps the entry (``p="{v}"`` over ``o="{p}"``).

Every tree holds at least one SubTree and one writer (added in a Sequence where the draw has
none); trees beyond :data:`MAX_SIZE` nodes are drawn again (their control paths cost the
compiler and BT.CPP more than the rest together). A random stream of its own: the other
generators' draws are unchanged.
"""

from __future__ import annotations

import random

from blackboard_gen import WRITER, _fill, _output, _size, _subtree, mission_text, random_board
from btcpp_gen import MISSION_LEAVES, random_tree
from smtbt.mission_loader import parse_mission
from smtbt.tree import Leaf, Node, Tree

POOL = MISSION_LEAVES + ["AlwaysSuccess"] + ["_S", "_C", "_B"] * 2 + \
    ["_U", "_W", "_W", "_T", "Put", "Put"]
MAX_SIZE = 10
BESIDE = ["Sequence", "Sequence", "Fallback", "Fallback", "AsyncSequence", "AsyncFallback"]
# the data node kinds (nodes, attributes, port forms) the mixed trees are made of, as
# patterns of their text (smtbt.tree.to_text): the test counts how many trees hold each
KINDS = (r"\(Script ", r"\(ScriptCondition ", r"\(SetBlackboard ", r"\(UnsetBlackboard ",
         r"\(WasEntryUpdated ", r"\(Precondition ", r"\b_(skipIf|successIf|failureIf|while)=",
         r"\b_(onSuccess|onFailure|post|onHalted)=", r"\(Switch\d ",
         r"\b(num_cycles|num_attempts)=\"?\{", r"\((SkipUnlessUpdated|WaitValueUpdate) ",
         r"\(Loop(Int|Bool|String|Double) ", r"\(Async(Sequence|Fallback) ", r"\(SubTree ",
         r"\b_autoremap=", r"@\w", r"=\"?\{=\}", r"\bp\d\w*=\"?\{", r"\bc\d=", r"\(Put ")


def random_mixed_case(seed: int):
    """(board, mission, tree, outputs) of one seed; ``outputs``: writer instance -> (the
    port's XML text, the variable's type, the values BT.CPP may write)."""
    board, tree, outputs, put = mixed_tree(seed)
    return board, mixed_mission(board, put), tree, outputs


def mixed_tree(seed: int):
    """(board, tree, outputs, what each writer writes) of one seed, without parsing the
    mission (the cheap part: a test that only counts node kinds)."""
    rng = random.Random(f"mixed-{seed}")
    board = random_board(rng)
    while True:
        tree, outputs, put = _draw(rng, board)
        if _size(tree) <= MAX_SIZE and not _has(tree, "Parallel"):
            return board, tree, outputs, put


def mixed_mission(board, put: dict[str, str]):
    """The lockstep mission with the board and a ``Put`` instance per writer (``put``:
    instance -> what its port writes, ``outputs = { o = TEXT }``)."""
    tables = "".join(f'[instances.{inst}]\naction = "Put"\noutputs = {{ o = "{text}" }}\n'
                     for inst, text in put.items())
    text = mission_text(board).replace("[blackboard]", WRITER + tables + "[blackboard]")
    return parse_mission(text, "mixed.toml")


def literal_case(board, tree: str, outputs: dict, put: dict[str, str]):
    """A case written out (a tree the lockstep once found a difference on, kept as text so
    that later changes to the generator leave it as it was): as :func:`random_mixed_case`."""
    from smtbt.syntax.bt import parse_tree
    return board, mixed_mission(board, put), parse_tree(tree), outputs


def _has(t: Tree, kind: str) -> bool:
    return isinstance(t, Node) and (t.kind.startswith(kind) or
                                    any(_has(c, kind) for c in t.children))


def _draw(rng: random.Random, board):
    outputs: dict[str, tuple[str, str, list]] = {}
    put: dict[str, str] = {}
    ids: list[str] = []       # the SubTree IDs: S<n> (random subtrees), O<n> (a writer's)

    def writer(attrs: tuple = ()) -> Tree:
        name, typ, table = rng.choice(board)
        text, values = _output(rng, typ, table)
        inst = f"w{len(outputs)}"
        put[inst] = text
        if rng.random() < 0.3:        # inside a SubTree that remaps its entry
            ids.append(f"O{len(ids)}")
            outputs[inst] = ("{p}", typ, values)
            leaf = Leaf("Put", (("name", inst), ("o", "{p}")))
            return Node("SubTree", (leaf,), (("ID", ids[-1]), ("p", "{" + name + "}")) + attrs)
        outputs[inst] = ("{" + name + "}", typ, values)
        # name and o first: the test strips o="..." from the XML with a regular expression
        return Leaf("Put", (("name", inst), ("o", "{" + name + "}")) + attrs)

    def place(t: Tree) -> Tree:
        if isinstance(t, Node):
            return Node(t.kind, tuple(place(c) for c in t.children), t.attrs)
        if t.name == "Put":
            return writer(t.attrs)          # its pre/post attributes kept
        if t.name == "_T":
            sub = _subtree(rng, board, 0, ids, entries=True)
            return Node(sub.kind, sub.children, sub.attrs + t.attrs)
        return t

    tree = place(_fill(random_tree(rng, rng.randint(1, 2), POOL), rng, board, entries=True))
    if not any(i.startswith("S") for i in ids):
        tree = _beside(rng, tree, _subtree(rng, board, 0, ids, entries=True))
    if not outputs:
        tree = _beside(rng, tree, writer())
    return tree, outputs, put


def _beside(rng: random.Random, tree: Tree, extra: Tree) -> Tree:
    """``tree`` and ``extra`` under a new Sequence or Fallback (1 in 3 asynchronous: the
    child index they keep multiplies the states, so no more often), in a random order."""
    kids = (tree, extra) if rng.random() < 0.5 else (extra, tree)
    return Node(rng.choice(BESIDE), kids)
