"""Seeded random blackboards, script nodes and trees: the pieces of the blackboard lockstep's
mixed generator (``tests/blackboard_mixed.py``, run by ``tests/reference/
test_blackboard_btcpp.py``) and the cases of the other data tests (Spin, the engines, data
specs: :func:`random_case`, :func:`random_leading_case`).

A case is a random ``[blackboard]`` (1 to 3 variables: bool, a small int range, a string set;
each with an ``init`` or free), the lockstep mission (``btcpp_gen.MISSION_TEXT``) with it, and a
random tree of the BT.CPP library whose leaves are the mission's and script nodes
(``Script``, ``ScriptCondition``, ``SetBlackboard``, ``Precondition`` decorators, the
pre-condition attributes ``_skipIf`` / ``_successIf`` / ``_failureIf`` / ``_while`` and the
post-condition attributes ``_onSuccess`` / ``_onFailure`` / ``_post`` / ``_onHalted`` on any
node) with random code over the
variables:
mostly well typed, some that throw in BT.CPP (a string into an int, a cast of 2 to bool, a
copy between types), some that leave the declared domain (``x := x + 1`` at the top).
"""

from __future__ import annotations

import random

from btcpp_gen import MISSION_LEAVES, MISSION_TEXT, random_tree
from smtbt.mission_loader import parse_mission
from smtbt.tree import Leaf, Node, Tree, to_text

STRINGS = ["a", "b", "kitchen"]
PLACEHOLDERS = {"_S": "Script", "_C": "ScriptCondition", "_B": "SetBlackboard",
                "_U": "UnsetBlackboard", "_W": "WasEntryUpdated"}
# seeds from here on also draw the fourth slice's nodes: WasEntryUpdated, SkipUnlessUpdated,
# WaitValueUpdate, the Loops (the seeds below keep the trees they always had)
ENTRY_SEEDS = 100_000
COUNTED = {"Repeat": "num_cycles", "RetryUntilSuccessful": "num_attempts"}
# a Switch's cases: values of the string variables, and strings that match none of them
CASES = STRINGS + ["zz", " a", "5", "kitchen "]


def random_board(rng: random.Random) -> list[tuple[str, str, dict]]:
    """(name, type, table) per variable."""
    out = []
    for i in range(rng.randint(1, 3)):
        t = rng.choice(["bool", "int", "int", "string"])
        name = f"{t[0]}{i}"
        if t == "bool":
            table: dict = {"type": "bool"}
            if rng.random() < 0.5:
                table["init"] = rng.random() < 0.5
        elif t == "int":
            lo = rng.randint(-3, 1)
            hi = lo + rng.randint(1, 5)
            table = {"type": "int", "min": lo, "max": hi}
            if rng.random() < 0.6:
                table["init"] = rng.randint(lo, hi)
        else:
            values = rng.sample(STRINGS, rng.randint(2, 3))
            table = {"type": "string", "values": values}
            if rng.random() < 0.5:
                table["init"] = rng.choice(values)
        out.append((name, t, table))
    return out


def _toml(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    return str(v)


def mission_text(board) -> str:
    lines = ["[blackboard]"]
    for name, _, table in board:
        lines.append(f"{name} = {{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in table.items())
                     + " }")
    return MISSION_TEXT + "\n".join(lines) + "\n"


def _literal(rng: random.Random, t: str, table: dict) -> str:
    if t == "double":       # a declared value, a near miss, or an int (1 into a double: 1.0)
        return rng.choice([str(rng.choice(table["values"]))] * 4 + ["0.25", "4.0", "1", "2"])
    if t == "bool":
        return rng.choice(["true", "false", "1", "0"])
    if t == "int":
        return str(rng.randint(table["min"] - 1, table["max"] + 1)
                   if rng.random() < 0.2 else rng.randint(table["min"], table["max"]))
    return "'" + rng.choice(table["values"] + (["zz"] if rng.random() < 0.15 else [])) + "'"


def _truth(rng: random.Random, board) -> str:
    """A condition over one or two variables (mostly castable to bool)."""
    name, t, table = rng.choice(board)
    if t == "double":       # a bare double: cast<bool> (non-zero; a negative one throws)
        op = rng.choice(["<", "<=", "==", "!=", ">", ">="])
        atom = rng.choice([f"{name} {op} {_literal(rng, t, table)}",
                           f"{name} + 0.5 {op} {_literal(rng, t, table)}", name])
    elif t == "bool":
        atom = rng.choice([name, f"{name} == true", f"{name} != 0", f"!{name}"])
    elif t == "int":
        op = rng.choice(["<", "<=", "==", "!=", ">", ">="])
        atom = rng.choice([f"{name} {op} {rng.randint(table['min'], table['max'])}",
                           f"{name} + 1 {op} {rng.randint(table['min'], table['max'])}",
                           name])      # an int: 0 / 1 cast, else it throws
    else:
        atom = f"{name} {rng.choice(['==', '!='])} {_literal(rng, t, table)}"
    if rng.random() < 0.25:
        other = _truth(rng, board)
        if "!" not in other and "+" not in other and "!" not in atom and "+" not in atom:
            return f"{atom} {rng.choice(['&&', '||'])} {other}"
    return atom


def random_condition(rng: random.Random, board) -> str:
    """A random condition over the board, as ScriptCondition nodes get (the specs' data atoms
    of tests/reference/test_data_specs_btcpp.py)."""
    return _truth(rng, board)


def _assignment(rng: random.Random, board) -> str:
    name, t, table = rng.choice(board)
    r = rng.random()
    if t == "double" and r < 0.4:    # arithmetic in double; a string through stod
        return rng.choice([f"{name} += 0.5", f"{name} -= 1", f"{name} := {name} * 2",
                           f"{name} = '{rng.choice(table['values'])}'",
                           f"{name} = '{rng.choice(table['values'])}x'", f"{name} = 'x'"])
    if t == "int" and r < 0.35:
        return rng.choice([f"{name} += 1", f"{name} -= 1", f"{name} := {name} + 1",
                           f"{name} := {name} * 2", f"{name} = {name} - 1"])
    if t == "bool" and r < 0.35:
        return f"{name} := {_truth(rng, board)}"
    if r < 0.1:      # another type's literal: BT.CPP throws or converts
        return f"{name} := {_literal(rng, rng.choice(['bool', 'string']), {'values': STRINGS})}"
    return f"{name} {rng.choice([':=', '='])} {_literal(rng, t, table)}"


def _safe(rng: random.Random, board) -> str | None:
    """An assignment BT.CPP never throws on, for an ``_onHalted`` script: ``:=`` of a literal
    into a bool or int variable (``:=`` creates an erased entry again; a string entry that
    SetBlackboard emptied refuses a string). ~Tree() halts every node, running every
    ``_onHalted`` (haltTree's visitor, bt_factory.cpp 489-504), and a throw there aborts the
    process. None: the board has only strings."""
    numbers = [(name, t, table) for name, t, table in board if t != "string"]
    if not numbers:
        return None
    name, t, table = rng.choice(numbers)
    return f"{name} := {_literal(rng, t, table)}"


def random_node(rng: random.Random, kind: str, board) -> Leaf:
    if kind == "Script":
        code = "; ".join(_assignment(rng, board) for _ in range(rng.randint(1, 2)))
        return Leaf("Script", (("code", code),))
    if kind == "ScriptCondition":
        return Leaf("ScriptCondition", (("code", _truth(rng, board)),))
    if kind == "UnsetBlackboard":
        return Leaf("UnsetBlackboard", (("key", rng.choice(board)[0]),))
    if kind == "WasEntryUpdated":
        return Leaf("WasEntryUpdated", (("entry", _entry(rng, board)),))
    name, t, table = rng.choice(board)
    if rng.random() < 0.25:
        value = "{" + rng.choice(board)[0] + "}"
    else:
        value = _literal(rng, t, table).strip("'")
        if t == "bool":
            value = rng.choice(["true", "false", "1", "0", "yes"])
    return Leaf("SetBlackboard", (("value", value), ("output_key", name)))


def _entry(rng: random.Random, board) -> str:
    """An ``entry`` port: a variable, as ``{name}`` or ``name``."""
    name = rng.choice(board)[0]
    return "{" + name + "}" if rng.random() < 0.5 else name


def _queue(rng: random.Random, t: str, table: dict | None) -> str:
    """A literal queue of 0 to 3 elements of type ``t`` (an int's mostly within its domain)."""
    out = []
    for _ in range(rng.choice([0, 1, 2, 2, 3, 3])):
        if t == "string":
            out.append(rng.choice(STRINGS + ["zz"]))
        elif t == "double":
            out.append(rng.choice(["1", "2.5", "-0", "1e2", "0.25"]))
        elif t == "bool":
            out.append(rng.choice(["true", "false", "1", "0"]))
        elif table is None:
            out.append(str(rng.randint(-2, 4)))
        else:
            out.append(str(rng.randint(table["min"] - (rng.random() < 0.1), table["max"])))
    return ";".join(out)


def _entry_nodes(rng: random.Random, out: Tree, board) -> Tree:
    """The fourth slice's nodes: a Sequence or Fallback made asynchronous, and decorators
    around ``out``: SkipUnlessUpdated, WaitValueUpdate, a LoopInt / LoopBool / LoopString /
    LoopDouble writing a variable of its type, a string variable, or none."""
    r = rng.random()
    if r < 0.16:
        kind = rng.choice(["SkipUnlessUpdated", "WaitValueUpdate"])
        return Node(kind, (out,), (("entry", _entry(rng, board)),))
    if r < 0.26:
        kind = rng.choice(["LoopInt", "LoopBool", "LoopString", "LoopDouble"])
        t = {"LoopInt": "int", "LoopBool": "bool", "LoopString": "string",
             "LoopDouble": "double"}[kind]
        typed = [(name, table) for name, ty, table in board if ty == t]
        if t != "string" and (not typed or rng.random() < 0.2):
            # a number or bool into a string variable (an untyped entry): it leaves the
            # domain (a LoopDouble has no other target: no variable holds a double)
            typed = [(name, None) for name, ty, _ in board if ty == "string"]
        attrs = []
        if typed and rng.random() < 0.8:
            name, table = rng.choice(typed)
            attrs.append(("value", "{" + name + "}"))
        else:
            table = None
        attrs.insert(0, ("queue", _queue(rng, t, table)))
        if rng.random() < 0.3:
            attrs.append(("if_empty", rng.choice(["SUCCESS", "FAILURE", "SKIPPED"])))
        return Node(kind, (out,), tuple(attrs))
    return out


def _switch(rng: random.Random, children: tuple, board) -> Node:
    """A SwitchN over a string variable (else a literal variable) with the children, padded
    with mission leaves to N + 1 (N from 2 to 6); each case a value, a near miss or absent."""
    kids = list(children)
    while len(kids) < 3:
        kids.append(Leaf(rng.choice(MISSION_LEAVES)))
    strings = [name for name, t, _ in board if t == "string"]
    var = "{" + rng.choice(strings) + "}" if strings and rng.random() < 0.9 else \
        rng.choice(CASES)
    attrs = [("variable", var)]
    for i in range(1, len(kids)):
        if rng.random() < 0.9:
            attrs.append((f"case_{i}", rng.choice(CASES)))
    return Node(f"Switch{len(kids) - 1}", tuple(kids), tuple(attrs))


def _fill(t: Tree, rng: random.Random, board, entries: bool = False) -> Tree:
    if isinstance(t, Leaf):
        out: Tree = random_node(rng, PLACEHOLDERS[t.name], board) \
            if t.name in PLACEHOLDERS else t
    else:
        kids = tuple(_fill(c, rng, board, entries) for c in t.children)
        attrs = t.attrs
        ints = [name for name, ty, _ in board if ty == "int"]
        if t.kind in COUNTED and ints and rng.random() < 0.6:   # a count from the board
            attrs = ((COUNTED[t.kind], "{" + rng.choice(ints) + "}"),)
        kind = t.kind
        if entries and kind in ("Sequence", "Fallback") and rng.random() < 0.3:
            kind = "Async" + kind
        out = _switch(rng, kids, board) if rng.random() < 0.15 and len(kids) < 7 and \
            t.kind not in ("IfThenElse", "WhileDoElse") else Node(kind, kids, attrs)
    if rng.random() < 0.15:      # a post-condition attribute on it
        key = rng.choice(["_onSuccess", "_onFailure", "_post", "_onHalted", "_onHalted"])
        code = _safe(rng, board) if key == "_onHalted" else None
        if code is None:
            key, code = key.replace("_onHalted", "_post"), _assignment(rng, board)
        post = ((key, code),)
        out = Leaf(out.name, out.attrs + post) if isinstance(out, Leaf) else \
            Node(out.kind, out.children, out.attrs + post)
    if rng.random() < 0.14:      # a pre-condition attribute on it
        key = rng.choice(["_skipIf", "_successIf", "_failureIf", "_while", "_while"])
        pre = ((key, _truth(rng, board)),)
        out = Leaf(out.name, out.attrs + pre) if isinstance(out, Leaf) else \
            Node(out.kind, out.children, out.attrs + pre)
    ints = [name for name, ty, _ in board if ty == "int"]
    if ints and rng.random() < 0.05:      # a count read from the board around it
        kind = rng.choice(sorted(COUNTED))
        out = Node(kind, (out,), ((COUNTED[kind], "{" + rng.choice(ints) + "}"),))
    if rng.random() < 0.12:      # a Precondition decorator around it
        out = Node("Precondition", (out,), (("if", _truth(rng, board)),
                                            ("else", rng.choice(["SUCCESS", "FAILURE",
                                                                 "SKIPPED"]))))
    if entries:
        out = _entry_nodes(rng, out, board)
    return out


def random_case(seed: int):
    """(board, mission, tree) of one seed."""
    rng = random.Random(seed)
    board = random_board(rng)
    mission = parse_mission(mission_text(board), "blackboard.toml")
    pool = MISSION_LEAVES + ["AlwaysSuccess"] + ["_S", "_C", "_B"] * 2 + ["_U"]
    entries = seed >= ENTRY_SEEDS
    if entries:
        pool = pool + ["_W"] * 2
    tree = _fill(random_tree(rng, rng.randint(1, 3), pool), rng, board, entries)
    return board, mission, tree


# roots that run their first children again at the next tick, or resume after a yield
LEADING_ROOTS = ["Sequence", "Sequence", "SequenceWithMemory", "SequenceWithMemory",
                 "AsyncSequence", "AsyncSequence", "Fallback", "AsyncFallback"]


def random_leading_case(seed: int):
    """(board, mission, tree) of one seed: a random tree (:func:`random_case`'s nodes) under a
    root whose first children are Script nodes (and maybe a ScriptCondition), and maybe one
    after it, so each tick runs scripts before its first event; 1 in 6 has no mission leaf at
    all (every tick is idle): ``(SequenceWithMemory (Script code="p := 1") (Script code="p
    := 3"))`` and the like. The case where a tick's end and the next tick's start differ
    (docs/semantics.md, reading 14). A stream of its own."""
    rng = random.Random(f"leading-{seed}")
    board = random_board(rng)
    mission = parse_mission(mission_text(board), "blackboard.toml")
    pool = MISSION_LEAVES + ["AlwaysSuccess"] + ["_S", "_C", "_B"] * 2
    lead = [random_node(rng, "Script", board) for _ in range(rng.randint(1, 2))]
    if rng.random() < 0.3:
        lead.append(random_node(rng, "ScriptCondition", board))
    if rng.random() < 1 / 6:
        body: list[Tree] = [random_node(rng, "Script", board)]
    else:
        body = [_fill(random_tree(rng, rng.randint(1, 2), pool), rng, board)]
    if rng.random() < 0.4:
        body.append(random_node(rng, "Script", board))
    tree = Node(rng.choice(LEADING_ROOTS), tuple(lead + body))
    return board, mission, tree


def start_values(rng: random.Random, board) -> dict:
    """A start value for every variable: its init, else a random value of its domain."""
    out = {}
    for name, t, table in board:
        if "init" in table:
            out[name] = float(table["init"]) if t == "double" else table["init"]
        elif t == "double":
            out[name] = float(rng.choice(table["values"]))
        elif t == "bool":
            out[name] = rng.random() < 0.5
        elif t == "int":
            out[name] = rng.randint(table["min"], table["max"])
        else:
            out[name] = rng.choice(table["values"])
    return out


# -- SubTree blackboards (issue 18, item 4): remapping, literals, _autoremap, @ ----------------

# a subtree's literal remappings: strings its scripts compare (and copy into string variables)
SUB_LITERALS = ["a", "kitchen", "5", "zz"]


def _scope(rng: random.Random, board, depth: int):
    """(the SubTree's attributes, the board its scripts see by their own names, its literal
    ports): each variable of the caller's ``board`` remapped (``p="{v}"``, ``v="{=}"``), reached
    by ``_autoremap``, or by ``@v`` (a root variable, ``depth`` 0 only, where the caller's board
    is the root's), or not at all; and maybe a literal port."""
    attrs, inner, literals = [], [], []
    auto = rng.random() < 0.3
    if auto:
        attrs.append(("_autoremap", rng.choice(["true", "1", "True"])))
    for name, t, table in board:
        r = rng.random()
        if auto and r < 0.5:
            inner.append((name, t, table))
        elif r < 0.55:
            port = f"p{depth}{name.lstrip('@')}"
            attrs.append((port, "{" + name + "}"))
            inner.append((port, t, table))
        elif r < 0.7 and not name.startswith("@"):
            attrs.append((name, "{=}"))
            inner.append((name, t, table))
        elif r < 0.85 and depth == 0:
            inner.append(("@" + name, t, table))
    if rng.random() < 0.5:
        port = f"c{depth}"
        attrs.append((port, rng.choice(SUB_LITERALS)))
        literals.append(port)
    return attrs, inner, literals


def _own(rng: random.Random, inner, literals, board=()) -> list[Leaf]:
    """Leaves over the subtree's own entries: a local ``l`` (assigned a literal and compared:
    read before any write it throws, "Variable not found"), the literal ports, and a
    caller's variable the subtree does not reach (so its own, never written: it throws)."""
    out = []
    reached = {n.lstrip("@") for n, _, _ in inner}
    hidden = [(n, t, table) for n, t, table in board if n not in reached and "@" not in n]
    if hidden and rng.random() < 0.5:
        name, t, table = rng.choice(hidden)
        lit = f"'{rng.choice(table['values'])}'" if t == "string" else "1"
        out.append(Leaf("ScriptCondition", (("code", f"{name} == {lit}"),)))
    if rng.random() < 0.5:
        out += [Leaf("Script", (("code", f"l := {rng.randint(0, 2)}"),)),
                Leaf("ScriptCondition", (("code", f"l {rng.choice(['==', '!='])} 1"),))]
    for c in literals:
        out.append(Leaf("ScriptCondition", (("code", f"{c} {rng.choice(['==', '!='])} "
                                             f"'{rng.choice(SUB_LITERALS)}'"),)))
        strings = [n for n, t, _ in inner if t == "string"]
        if strings and rng.random() < 0.5:     # a copy into a caller's string variable
            out.append(Leaf("Script", (("code", f"{rng.choice(strings)} := {c}"),)))
    rng.shuffle(out)
    return out[:2]


def _subtree(rng: random.Random, board, depth: int, ids: list, entries: bool = False) -> Node:
    """A ``<SubTree>`` node (its own ID) over a random tree of script nodes and mission
    leaves (no SetBlackboard or UnsetBlackboard: not modelled on a caller's entry), maybe
    with a SubTree of its own inside; ``entries``: the fourth slice's nodes too
    (WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate, the Loops, the async Sequence and
    Fallback), their entries named as the subtree sees them."""
    attrs, inner, literals = _scope(rng, board, depth)
    ids.append(f"S{len(ids)}")
    sid = ids[-1]
    pool = MISSION_LEAVES + ["_S", "_C"] * 2 + (["_W"] * 2 if entries else [])
    body = _fill(random_tree(rng, 1, pool), rng, inner, entries) if inner else \
        Leaf(rng.choice(MISSION_LEAVES))
    kids = [body] + _own(rng, inner, literals, board)
    if depth == 0 and inner and rng.random() < 0.3:
        kids.insert(rng.randint(0, len(kids)), _subtree(rng, inner, 1, ids, entries))
    root = Node(rng.choice(["Sequence", "Fallback"]), tuple(kids)) \
        if len(kids) > 1 else kids[0]
    return Node("SubTree", (root,), (("ID", sid),) + tuple(attrs))


def _size(t: Tree) -> int:
    return 1 + sum(_size(c) for c in t.children) if isinstance(t, Node) else 1


# -- Action output ports (issue 18, item 4): setOutput of a literal or of any value -----------

WRITER = '''[actions.Put]
running_bound = 1
may_fail = true
'''


def _output(rng: random.Random, t: str, table: dict) -> tuple[str, list]:
    """(the mission's outputs text, the values BT.CPP may write): a literal of the variable's
    type (1 in 7 outside its domain), or ``"*"``, any value of it."""
    if rng.random() < 0.35:
        values = [False, True] if t == "bool" else \
            list(range(table["min"], table["max"] + 1)) if t == "int" else list(table["values"])
        return "*", values
    if t == "bool":
        v = rng.random() < 0.5
        return ("true" if v else "false"), [v]
    if t == "int":
        v = rng.randint(table["min"], table["max"] + (1 if rng.random() < 0.15 else 0))
        return str(v), [v]
    v = rng.choice(table["values"] + (["zz"] if rng.random() < 0.15 else []))
    return f"'{v}'", [v]


# -- cases of the py_trees export's lockstep (tests/reference/test_pytrees_btcpp.py) ----------

def random_subtree_case(seed: int, entries: bool = False):
    """(board, mission, tree) of one seed: a :func:`random_case`-like tree in which some
    leaves' places hold ``<SubTree>`` nodes (:func:`_subtree`). A stream of its own: the draws
    of :func:`random_case` are unchanged. ``entries``: the subtrees hold the entry-updated
    nodes and the Loops too (a stream of its own again)."""
    rng = random.Random(f"subtree-{seed}" + ("-entries" if entries else ""))
    board = random_board(rng)
    mission = parse_mission(mission_text(board), "blackboard.toml")
    while True:      # small trees without Parallel nodes: their control paths stay cheap
        tree = _subtree_tree(rng, board, entries)
        if _size(tree) <= 14 and "Parallel" not in to_text(tree):
            return board, mission, tree


def _subtree_tree(rng: random.Random, board, entries: bool = False) -> Tree:
    pool = MISSION_LEAVES + ["_S", "_C", "_T"]
    ids: list[str] = []

    def place(t: Tree) -> Tree:
        if isinstance(t, Leaf):
            if t.name != "_T":
                return t
            sub = _subtree(rng, board, 0, ids, entries)  # its pre/post attributes: the caller's
            return Node(sub.kind, sub.children, sub.attrs + t.attrs)
        return Node(t.kind, tuple(place(c) for c in t.children), t.attrs)
    tree = place(_fill(random_tree(rng, 1, pool[:-1]), rng, board))
    if not ids:
        tree = Node("Sequence", (tree, _subtree(rng, board, 0, ids, entries)))
    return tree


def random_output_case(seed: int):
    """(board, mission, tree, outputs) of one seed: a random tree of mission leaves, Script
    and ScriptCondition nodes and writers ``<Put name="wI" o="{v}"/>`` (an action whose output
    port ``o`` writes a random literal or any value, ``[instances.wI] outputs``), some inside
    a ``<SubTree>`` that remaps the port's entry (``p="{v}"`` over ``o="{p}"``). ``outputs``:
    instance name -> (the port's XML text, the variable's type, the values it may write). A
    random stream of its own."""
    rng = random.Random(f"outputs-{seed}")
    board = random_board(rng)
    pool = MISSION_LEAVES + ["Put"] * 3 + ["_S", "_C"]
    tree = _fill(random_tree(rng, rng.randint(1, 3), pool), rng, board)
    outputs: dict[str, tuple[str, str, list]] = {}
    tables: list[str] = []
    subs: list[str] = []

    def place(t: Tree) -> Tree:
        if isinstance(t, Node):
            return Node(t.kind, tuple(place(c) for c in t.children), t.attrs)
        if t.name != "Put":
            return t
        name, typ, table = rng.choice(board)
        text, values = _output(rng, typ, table)
        inst = f"w{len(outputs)}"
        tables.append(f'[instances.{inst}]\naction = "Put"\noutputs = {{ o = "{text}" }}\n')
        if rng.random() < 0.3:        # inside a SubTree that remaps its entry
            subs.append(f"O{len(subs)}")
            outputs[inst] = ("{p}", typ, values)
            leaf = Leaf("Put", (("name", inst), ("o", "{p}")))
            return Node("SubTree", (leaf,), (("ID", subs[-1]), ("p", "{" + name + "}")))
        outputs[inst] = ("{" + name + "}", typ, values)
        return Leaf("Put", (("name", inst), ("o", "{" + name + "}")))
    tree = place(tree)
    if not outputs:
        tree = place(Node("Sequence", (Leaf("Put"), tree)))
    text = mission_text(board).replace("[blackboard]", WRITER + "".join(tables) + "[blackboard]")
    return board, parse_mission(text, "outputs.toml"), tree, outputs


# -- declared doubles (issue 18: a double with a declared finite set of values) --------------

DOUBLES = [-1.5, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]


def random_double_case(seed: int):
    """(board, mission, tree) of one seed: a ``double`` variable ``d0`` (3 to 6 values of
    DOUBLES, an init or free) beside 0 or 1 variables of :func:`random_board`, and a random
    tree of mission leaves, Script, ScriptCondition and SetBlackboard nodes (with pre/post
    attributes and Preconditions) over them. A random stream of its own."""
    rng = random.Random(f"double-{seed}")
    values = sorted(rng.sample(DOUBLES, rng.randint(3, 6)))
    table: dict = {"type": "double", "values": values}
    if rng.random() < 0.5:
        table["init"] = rng.choice(values)
    board = [("d0", "double", table)] + random_board(rng)[:rng.randint(0, 1)]
    mission = parse_mission(mission_text(board), "double.toml")
    pool = MISSION_LEAVES + ["_S", "_S", "_C", "_C", "_B", "_B"]
    while True:
        tree = _fill(random_tree(rng, rng.randint(1, 3), pool), rng, board)
        if _size(tree) <= 12 and "Parallel" not in to_text(tree):
            return board, mission, tree
