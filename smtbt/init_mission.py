"""A mission skeleton from a BehaviorTree.CPP XML tree: what ``smtbt init`` writes, and what
``smtbt check tree.xml`` / ``smtbt lint tree.xml`` use when no mission is given.

Every leaf of the tree that the node library does not model (``smtbt.nodes.LIBRARY``) must be
an action or a condition of the mission (docs/missions.md). Its kind is guessed by
``smtbt.init_leaves``, from the first of these that says something, and the choice is written
beside it as a TOML comment:

1. Groot2's ``<TreeNodesModel>`` (``<Action ID="X">``, ``<Condition ID="X">``, with ports);
2. the element that names it in a tree (``<Condition ID="X"/>``);
3. what the node is in BehaviorTree.CPP 4.8.2 (``WasEntryUpdated`` is a ``SyncActionNode``) or
   in nav2's plugins (the bundled ``missions/nav2.toml`` models each of them);
4. the name (``IsDoorOpen``, ``HasGoal``, ``BatteryOK``, ``PathAvailable``: a condition);
5. otherwise an action.

Nothing in the XML says what an action changes, so the skeleton claims the least: each action
``may_fail``, may return RUNNING for a tick (``running_bound = 1``; 0 for a known
``SyncActionNode``), and sets nothing; so every condition is ``volatile`` (no action sets it:
the world may give it either value before each tick). The default spec says the tree keeps
completing (``G F (root_s | root_f)``, with ``root_events``), and ``[specs]`` holds the questions
a user asks first (does it ever fail, is an action halted, does the last action happen, is an
action done only while the condition checked before it holds).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from .errors import MissionError, SmtbtError, SyntaxError_, did_you_mean
from . import logic as L
from .mission import Mission
from .mission_loader import parse_mission
from .compiler.inference import has_scripts, set_blackboard
from .nodes import inner_names
from .nodes.old_names import INIT_ADVICE, old_name_hint
from .init_blackboard import Count, count_note, count_writes, counts, guess
from .init_leaves import DEFAULT_BOUND, LeafGuess, infer_leaves, leaves_of, unmodelled_inner
from .syntax.btcpp_xml import declared_kinds
from .tree import Leaf, Node, Tree

__all__ = ["LeafGuess", "infer_leaves", "skeleton_toml", "inferred_mission", "unmodelled_inner"]

SEQUENCES = ("Sequence", "ReactiveSequence", "SequenceWithMemory")
MAX_GUARD_SPECS = 8


def _guards(tree: Tree, kinds: dict[str, str]) -> list[tuple[str, str, bool]]:
    """(action, condition, value): a condition (or its Inverter) checked before an action
    among the children of one sequence; the action runs only after that check."""
    out: list[tuple[str, str, bool]] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if not isinstance(t, Node):
            continue
        stack.extend(t.children)
        if t.kind not in SEQUENCES:
            continue
        checked: list[tuple[str, bool]] = []
        for c in t.children:
            if isinstance(c, Leaf) and kinds.get(c.name) == "condition":
                checked.append((c.name, True))
            elif (isinstance(c, Node) and c.kind == "Inverter" and isinstance(c.children[0], Leaf)
                  and kinds.get(c.children[0].name) == "condition"):
                checked.append((c.children[0].name, False))
            else:
                for leaf in leaves_of(c):
                    if kinds.get(leaf.name) == "action":
                        out += [(leaf.name, cond, val) for cond, val in checked
                                if (leaf.name, cond, val) not in out]
    return out[:MAX_GUARD_SPECS]


def blackboard_entries(tree: Tree) -> list[str]:
    """The blackboard entries the tree's ports name (``goal="{goal}"``), in document order."""
    out: list[str] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        for _, v in getattr(t, "attrs", ()):
            m = re.fullmatch(r"\s*\{([^{}=]+)\}\s*", v)
            if m and m.group(1).strip() not in out:
                out.append(m.group(1).strip())
        if isinstance(t, Node):
            stack.extend(reversed(t.children))
    return out


def _q(text: str) -> str:
    return json.dumps(text)


def _key(name: str) -> str:
    """A TOML key for a node name: bare when TOML allows it, else quoted
    (``[actions."bt_demo_skills::Trigger"]``)."""
    return name if re.fullmatch(r"[A-Za-z0-9_-]+", name) else _q(name)


def _ev(name: str, suffix: str) -> str:
    """An event atom of a spec, quoted when it is not an identifier."""
    return L.to_text(L.Atom(name + suffix))


def _cond(name: str) -> str:
    return L.to_text(L.Atom(name))


def _spec_name(text: str) -> str:
    """A node name inside a spec name (``[A-Za-z_][A-Za-z0-9_.-]*``)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "-", text)


def _comment(text: str, width: int = 96) -> list[str]:
    text = " ".join(text.split())
    lines, cur = [], ""
    for word in text.split(" "):
        if cur and len(cur) + 1 + len(word) > width:
            lines.append("# " + cur)
            cur = word
        else:
            cur = f"{cur} {word}" if cur else word
    return lines + (["# " + cur] if cur else [])


def skeleton_toml(text: str, source: str | None = None, tree_id: str | None = None,
                  also: tuple[tuple[str, str], ...] = (), btcpp_version: str | None = None) -> str:
    """The commented mission TOML for the tree of a BT.CPP XML text (``smtbt init``), read
    as BT.CPP ``btcpp_version`` reads it (then the mission says ``btcpp_version``; default
    4.8.2, unsaid).

    The text is checked before it is returned: it loads as a mission and its specs parse.
    """
    tree, leaves = infer_leaves(text, source, tree_id, also, btcpp_version)
    file = Path(source).name if source else "the XML"
    stem = Path(source).stem if source else "tree"
    actions = [g for g in leaves if g.kind == "action"]
    conditions = [g for g in leaves if g.kind == "condition"]
    out = [f"# Mission skeleton written by `smtbt init` from {file}"
           + (f" (tree {tree_id})" if tree_id else "") + ".",
           *_comment("Every choice below is a guess from the XML, said in a comment. What the "
                     "XML cannot say is left open: what each action needs (requires) and "
                     "changes (results), and which conditions stay put between ticks. Fill "
                     "those in to check more than the tree's shape (docs/missions.md, 'Your "
                     "first check')."),
           f"# Check it: smtbt check THIS_FILE --bt @{file}"
           + (f" --tree {tree_id}" if tree_id else "") + " [--spec @NAME]", "",
           f"name = {_q(stem)}",
           f"description = {_q(f'inferred by smtbt init from {file}')}",
           'semantics = "btcpp"',
           *([f"btcpp_version = {_q(btcpp_version)}   # the BehaviorTree.CPP release the robot "
              f"runs"] if btcpp_version else []),
           "", "# The tree's leaves that smtbt's node library does not model:"]
    if not leaves:
        out.append("# none (every leaf is a BT.CPP node smtbt models), so no action and no "
                   "condition.")
    out.append(f"conditions = [{', '.join(_q(g.name) for g in conditions)}]")
    if conditions:
        out += _comment("No action sets a condition (the skeleton's actions have no results), "
                        "so the world may give each one either value before every tick: "
                        "volatile. Remove one from this list once an action's results set it.")
    out.append(f"volatile = [{', '.join(_q(g.name) for g in conditions)}]")
    found = counts(tree, source)
    for c in found:         # a condition's port is no mission output: it is not modelled
        c.others += [f"the condition {leaf}'s port {port}" for leaf, port in c.writers
                     if leaf not in {g.name for g in actions}]
    board = _blackboard(tree, source, found)
    entries = [e for e in blackboard_entries(tree) if "[blackboard]" not in board
               or not any(c.name == e and c.declared for c in found)]    # declared below
    if entries:
        out += _comment(f"Blackboard entries the tree's ports name: {', '.join(entries)}. smtbt "
                        f"keeps them but does not model them; a Boolean one that a condition "
                        f"reads can become a condition that the actions writing it set.")
    out.append(f"running_bound = {DEFAULT_BOUND}           # ticks in a row an action may "
               f"return RUNNING")
    out += ["", "# root_s / root_f: the root returned SUCCESS / FAILURE (docs/semantics.md, "
                "reading 11)", "root_events = true",
            "# the default spec: the tree keeps completing (it never runs forever)",
            'spec = "G F (root_s | root_f)"']
    out += board
    writes = count_writes(found, {g.name: g.ports for g in actions}) \
        if "[blackboard]" in board else {}
    for g in conditions:
        out += ["", f"# condition {g.name} (line {g.line}): {g.why}"]
        out += _details(g)
    for g in actions:
        out += ["", f"# action {g.name} (line {g.line}): {g.why}"]
        out += _details(g)
        out += [f"[actions.{_key(g.name)}]",
                "may_fail = true                # it may fail whatever the world is",
                f"running_bound = {g.running_bound}"
                + ("              # it may return RUNNING for a tick first"
                   if g.running_bound else "              # synchronous: it never returns "
                                                           "RUNNING"),
                "# requires = []               # conditions it fails without",
                "# results = []                # conditions its success sets (\"C\", \"!C\")"]
        if g.name in writes:
            out += _comment(f"its port{'s' if len(writes[g.name]) > 1 else ''} "
                            f"{', '.join(writes[g.name])} name{'' if len(writes[g.name]) > 1 else 's'} "
                            f"a count the blackboard declares: when it succeeds it may write "
                            f"any value of that domain")
            out.append("outputs = { " + ", ".join(f'{_key(p)} = "*"' for p in writes[g.name])
                       + " }")
    out += ["", *_specs(tree, actions, conditions)]
    out += _custom_nodes(tree, text, source, also)
    toml = "\n".join(out) + "\n"
    try:
        parse_mission(toml, f"<skeleton of {file}>")
    except MissionError as e:   # a name the XML allows and a mission does not
        raise SyntaxError_(f"cannot model this tree as a mission: {e.message}",
                           source=source) from None
    return toml


def _custom_nodes(tree: Tree, text: str, source: str | None,
                  also: tuple[tuple[str, str], ...]) -> list[str]:
    """``[nodes.NAME]`` tables, opaque, for the inner nodes the library does not have (a
    project's own controls and decorators): a decorator where the XML declares one or every
    use has one child, else a control."""
    uses: dict[str, list[Node]] = {}
    for n in unmodelled_inner(tree):
        uses.setdefault(n.kind, []).append(n)
    if not uses:
        return []
    declared = {d.name: d.kind for d in declared_kinds(text, source, also)
                if d.kind in ("control", "decorator")}
    out = ["", *_comment("The tree's inner nodes that smtbt's library does not have (the "
                         "project's own). Each is opaque: checked as any behaviour BT.CPP "
                         "allows a node of its kind (docs/semantics.md, 'Opaque custom "
                         "nodes'), so a verdict HOLDS holds whatever the node does. One that "
                         "behaves as a library node can say so instead, like = \"Repeat\" "
                         "(its ports mapped by name), and is then checked as that node.")]
    for name, nodes in uses.items():
        kind = declared.get(name) or ("decorator" if all(len(n.children) == 1 for n in nodes)
                                      else "control")
        first = nodes[0].pos
        why = (f"declared <{kind.capitalize()}>" if name in declared else
               "one child at every use" if kind == "decorator" else "several children")
        old = old_name_hint(name)
        slip = did_you_mean(name, inner_names())      # a misspelt library node
        old = old.replace("check with --btcpp-version", "for a robot on BT.CPP 3.8, write "
                          "the mission with smtbt init --btcpp-version")   # not this table
        hint = (f"{name} is {old}" if old else f"{name}{slip}: BT.CPP loads this tree only "
                f"if the project registers a node {name}" if slip else "")
        out += ["", f"# {name} (line {first.line if first else '?'}, {len(nodes)} use"
                    f"{'s' if len(nodes) != 1 else ''}): a {kind}, {why}",
                *(_comment(hint) if hint else ()),
                f"[nodes.{_key(name)}]", f"kind = {_q(kind)}",
                "opaque = true                  # or: like = \"LibraryNode\""]
    return out


def _count_lines(found: list[Count]) -> list[str]:
    """The ``[blackboard]`` declarations of the counts the tree reads, each after its comment
    (:func:`.init_blackboard.count_note`); only the comment for one that is not declared."""
    out: list[str] = []
    for c in found:
        out += _comment(count_note(c))
        if c.declared:
            out.append(c.declaration())
    return out


def _blackboard(tree: Tree, source: str | None, read_counts: list[Count] = ()) -> list[str]:
    """A ``[blackboard]`` for a tree with script nodes, where every variable its scripts use
    can be inferred (each listed in a comment with its domain; it starts unset); else a
    comment saying which cannot and what to declare, and no table (the scripts are then not
    modelled, as without one). The counts a Repeat or RetryUntilSuccessful reads from the
    blackboard (``read_counts``) are declared in it, with a small domain."""
    if not has_scripts(tree):
        return []
    try:
        if set_blackboard(tree):
            raise SmtbtError(f"a SetBlackboard writes {set_blackboard(tree)[0]!r}, and "
                             f"only script variables are inferred")
        guesses, found, refused = guess(tree, source, read_counts)
        if refused is not None:
            raise refused
    except SmtbtError as e:
        return ["", *_comment(f"The tree's scripts are not modelled: {e.message}. Add a "
                              f"[blackboard] table declaring the variables to model them "
                              f"(docs/missions.md, 'The blackboard').")]
    out = ["", *_comment("The tree's scripts run over the blackboard (docs/blackboard.md). "
                         "Every variable they use is inferred from them: only assigned "
                         "literals and compared, so its values are the literals, or unset "
                         "until a script's := creates it (reading it unset throws, as in "
                         "BT.CPP). Declare one here instead if the application writes it "
                         "before the first tick."),
           "[blackboard]", *_count_lines(read_counts)]
    for g in guesses:
        out += [*_comment(g.why), f"{g.declared.name} = {g.toml}"]
    for d in found:
        shown = ", ".join(d.show(i) for i in range(len(d.values)))
        kind = f"{d.type} {d.values[0]}..{d.values[-1]}" if d.type == "int" else d.type
        decl = (f'{{ type = "int", min = {d.values[0]}, max = {d.values[-1]} }}'
                if d.type == "int" else
                f'{{ type = "double", values = [{", ".join(str(v) for v in d.values)}] }}'
                if d.type == "double" else
                f'{{ type = "string", values = [{", ".join(_q(str(v)) for v in d.values)}] }}')
        out += _comment(f"{d.name}: inferred, {kind} ({shown}) or unset; to declare it: "
                        f"{d.name} = {decl}")
    return out


def _details(g: LeafGuess) -> list[str]:
    out: list[str] = []
    if g.ports:
        out += _comment(f"ports (TreeNodesModel): {', '.join(g.ports)}")
    if g.uses:
        out += _comment(f"in the tree: {', '.join(g.uses)[:300]} (kept, not modelled)")
    if g.count > 1 and g.instances:
        out += _comment(f"used as {', '.join(g.instances)}: an [instances.NAME] table models "
                        f"one of them apart (docs/missions.md)")
    return out


def _specs(tree: Tree, actions: list[LeafGuess],
           conditions: list[LeafGuess]) -> list[str]:
    out = ["# Named specs: smtbt check THIS_FILE --bt @TREE.xml --spec @NAME", "[specs]",
           "# the tree keeps completing (the default spec)",
           'keeps-completing = "G F (root_s | root_f)"',
           "# the tree completes at least once", 'completes = "F (root_s | root_f)"',
           "# the root never returns FAILURE", 'never-fails = "G !root_f"',
           "# the root returns SUCCESS at some tick", 'succeeds = "F root_s"']
    running = [g.name for g in actions if g.running_bound > 0]
    if running:
        out += ["# no RUNNING action is ever halted (interrupted by a reactive node, a "
                "timeout, ...)",
                f"never-halted = {_q('G !(' + ' | '.join(_ev(n, '_h') for n in running) + ')')}"]
    kinds = {g.name: g.kind for g in actions + conditions}
    last_leaves = [leaf.name for leaf in leaves_of(tree) if kinds.get(leaf.name) == "action"]
    if last_leaves:
        last = last_leaves[-1]
        out += [f"# the tree's last action ({last}) succeeds at some tick: often its goal",
                f"reaches-{_spec_name(last)} = {_q('F ' + _ev(last, '_s'))}"]
    for action, cond, val in _guards(tree, kinds):
        lit = _cond(cond) if val else f"!{_cond(cond)}"
        out += [*_comment(f"{action} succeeds only while {lit} holds ({cond} is checked before "
                          f"it in a sequence; a Sequence does not check it again while {action} "
                          f"runs, a ReactiveSequence does)"),
                f"{_spec_name(action)}-only-while-{'' if val else 'not-'}{_spec_name(cond)} = "
                f"{_q('G (' + _ev(action, '_s') + ' -> ' + lit + ')')}"]
    return out


def inferred_mission(path: str, tree_id: str | None = None,
                     also: tuple[tuple[str, str], ...] = (),
                     btcpp_version: str | None = None) -> Mission:
    """The skeleton of the XML file ``path`` as a mission, in memory (``smtbt check tree.xml``
    with no mission; ``btcpp_version``: its ``--btcpp-version``); a located ``SmtbtError``
    when the file cannot be read or modelled."""
    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise SmtbtError(f"cannot read tree file: {e.strerror}", source=path) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SmtbtError(f"tree file is not UTF-8 text (byte {e.start})", source=path) from None
    return parse_mission(skeleton_toml(text, path, tree_id, also, btcpp_version),
                         f"<mission inferred from {path}>")
