"""A mission skeleton from a BehaviorTree.CPP XML tree: what ``smtbt init`` writes, and what
``smtbt check tree.xml`` / ``smtbt lint tree.xml`` use when no mission is given.

Every leaf of the tree that the node library does not model (``smtbt.nodes.LIBRARY``) must be
an action or a condition of the mission (docs/missions.md). Its kind is taken from the first
of these that says something, and the choice is written beside it as a TOML comment:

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
from dataclasses import dataclass, field
from pathlib import Path

from .errors import MissionError, SmtbtError, SyntaxError_, did_you_mean
from . import logic as L
from .mission import EVENT_SUFFIXES, RESERVED, ROOT, Mission, node_name_problem
from .mission_loader import load_mission, parse_mission
from .compiler.inference import has_scripts, inferred_variables, set_blackboard
from .nodes import inner_names, lookup
from .nodes.custom import use_mission_nodes
from .nodes.old_names import old_name_hint
from .semantics import DEFAULT
from .init_blackboard import Count, count_note, count_writes, counts, guess
from .syntax.btcpp_xml import Declared, declared_kinds, parse_xml
from .tree import Leaf, Node, Tree, located

__all__ = ["LeafGuess", "infer_leaves", "skeleton_toml", "inferred_mission", "unmodelled_inner"]

# BT.CPP 4.8.2's built-in leaves that the node library does not model (bt_factory.cpp)
BTCPP_LEAVES = {"WasEntryUpdated": ("action", 0, "BT.CPP's EntryUpdatedAction, a "
                                                 "SyncActionNode")}
_COND_PREFIX = re.compile(r"(Is|Are|Has|Have|Can|Could|Should|Was|Were|Would|Does|Did|Check|"
                          r"Need|Needs)(?=[A-Z_0-9])")
_COND_SUFFIX = re.compile(r"(Available|Reached|Received|Present|Detected|Valid|Invalid|OK|Ok|"
                          r"Empty|Full|Low|High|Open|Closed|Ready|Exists|Near|Nearby|Expired|"
                          r"Updated|Visible|Found|Free|Clear|Charged|Charging|Active|Enabled|"
                          r"Locked|Unlocked|Safe|Done)$")
SEQUENCES = ("Sequence", "ReactiveSequence", "SequenceWithMemory")
DEFAULT_BOUND = 1
MAX_GUARD_SPECS = 8


@dataclass
class LeafGuess:
    """One mission leaf of the tree: its kind, why, and what the XML says about it."""

    name: str
    kind: str                        # "action" | "condition"
    why: str
    line: int
    column: int
    running_bound: int = DEFAULT_BOUND
    ports: list[str] = field(default_factory=list)       # declared in <TreeNodesModel>
    uses: list[str] = field(default_factory=list)        # attributes, as the tree writes them
    instances: list[str] = field(default_factory=list)   # XML name= attributes
    count: int = 0                                       # how many nodes of the tree


def _nav2() -> Mission:
    return load_mission("nav2")


def _name_hint(name: str) -> str | None:
    name = re.split(r"::|/|\.", name)[-1]      # bt_demo_skills::IsArmed: its last part
    m = _COND_PREFIX.match(name)
    if m:
        return f"its name starts with {m.group(1)!r}"
    m = _COND_SUFFIX.search(name)
    if m and len(name) > len(m.group(1)):
        return f"its name ends with {m.group(1)!r}"
    return None


def unmodelled_inner(tree: Tree) -> list[Node]:
    """The nodes with children that the node library does not model (``Precondition``,
    ``LoopDouble``, a plugin's control node): a check refuses them, each at its line."""
    out: list[Node] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Node):
            if lookup(t.kind) is None:
                out.append(t)
            stack.extend(reversed(t.children))
    return out


def _leaves(tree: Tree) -> list[Leaf]:
    out: list[Leaf] = []
    stack = [tree]
    while stack:
        t = stack.pop()
        if isinstance(t, Leaf):
            if lookup(t.name) is None:
                out.append(t)
        elif isinstance(t, Node):
            stack.extend(reversed(t.children))
    return out


def _where(d: Declared) -> str:
    return f"{Path(d.source).name if d.source else 'the file'}:{d.line}"


def _declared(decls: list[Declared]) -> dict[str, Declared]:
    """The one kind each name is declared with; two kinds for one name is a located error."""
    first: dict[str, Declared] = {}
    for d in decls:
        seen = first.setdefault(d.name, d)
        if seen.kind != d.kind:
            raise SyntaxError_(f"<{d.kind.capitalize()} ID={d.name!r}>: {d.name!r} is also "
                               f"declared <{seen.kind.capitalize()}> ({_where(seen)}); a node "
                               f"is one kind", source=d.source, line=d.line, column=d.column)
    return first


def _at(leaf: Leaf, source: str | None) -> dict:
    """The location keywords of an error at ``leaf`` (in its own file, when another
    registered file holds it)."""
    return located(leaf.pos, source)


def _check_name(leaf: Leaf, source: str | None) -> None:
    at = _at(leaf, source)
    problem = node_name_problem(leaf.name)
    if problem is not None:
        raise SyntaxError_(f"<{leaf.name}>: a mission leaf's name {problem}; this one needs "
                           f"another ID", **at)
    if leaf.name in RESERVED or leaf.name == ROOT:
        raise SyntaxError_(f"<{leaf.name}>: {leaf.name!r} is a reserved word of smtbt's specs; "
                           f"this leaf needs another ID to be modelled", **at)


def infer_leaves(text: str, source: str | None = None, tree_id: str | None = None,
                 also: tuple[tuple[str, str], ...] = (),
                 btcpp_version: str | None = None) -> tuple[Tree, list[LeafGuess]]:
    """The tree of a BT.CPP XML text and its mission leaves in document order, each with its
    guessed kind; a located ``SmtbtError`` when the XML does not give one tree or a leaf
    cannot be a mission leaf (two kinds, a name that is not an identifier).
    ``btcpp_version``: the release whose XML and node library the text is read by (default
    4.8.2)."""
    rules = DEFAULT if btcpp_version is None else DEFAULT.at_release(btcpp_version)
    nav2 = _nav2()       # loading it sets the library: before the release's is set below
    use_mission_nodes((), rules.node_facts)   # no mission yet: the library's own inner nodes
    tree = parse_xml(text, source, None, tree_id, also, rules)   # also: files registered first
    decls = declared_kinds(text, source, also)
    trees = {d.name: d for d in decls if d.kind == "tree"}
    declared = _declared([d for d in decls if d.kind != "tree"])
    guesses: dict[str, LeafGuess] = {}
    inner = {n.kind: n for n in unmodelled_inner(tree)}
    for leaf in _leaves(tree):
        _check_name(leaf, source)
        if leaf.name in trees:
            raise SyntaxError_(f"<{leaf.name}/> names a <BehaviorTree> ({_where(trees[leaf.name])})"
                               f": a tree is called with <SubTree ID=\"{leaf.name}\"/> (BT.CPP "
                               f"refuses this leaf unless a node of that name is registered)",
                               **_at(leaf, source))
        if leaf.name in inner:
            at = inner[leaf.name].pos
            raise SyntaxError_(f"<{leaf.name}> is a leaf here and has children at line "
                               f"{at.line if at else '?'}: a node is a leaf or not (BT.CPP "
                               f"refuses it too)", **_at(leaf, source))
        line, col = (leaf.pos.line, leaf.pos.column) if leaf.pos else (0, 0)
        g = guesses.get(leaf.name)
        if g is None:
            g = guesses[leaf.name] = _guess(leaf.name, declared.get(leaf.name), nav2, line, col,
                                            source)
        attrs = [f"{k}={json.dumps(v)}" for k, v in leaf.attrs
                 if k not in ("name", "_description")]
        g.uses.extend(a for a in attrs if a not in g.uses)
        g.count += 1
        iname = dict(leaf.attrs).get("name")
        if iname and iname != leaf.name and iname not in g.instances:
            g.instances.append(iname)
    events = {n + s for n in guesses for s in EVENT_SUFFIXES}
    for g in guesses.values():
        if g.name in events:
            raise SyntaxError_(f"<{g.name}>: its name is an event of another leaf "
                               f"({g.name[:-2]}); this leaf needs another ID", source=source,
                               line=g.line, column=g.column)
    return tree, list(guesses.values())


def _guess(name: str, decl: Declared | None, nav2: Mission, line: int, col: int,
           source: str | None) -> LeafGuess:
    if decl is not None and decl.kind not in ("action", "condition"):
        raise SyntaxError_(f"<{name}> is a leaf here but declared <{decl.kind.capitalize()}> "
                           f"({_where(decl)}): smtbt does not model this {decl.kind}",
                           source=source, line=line, column=col)
    if decl is not None:
        how = ("Groot2's <TreeNodesModel> declares" if decl.origin == "model"
               else "the tree writes")
        g = LeafGuess(name, decl.kind, f"{how} <{decl.kind.capitalize()} ID=\"{name}\"> "
                                       f"({_where(decl)})", line, col)
        g.ports = [f"{d.split('_')[0]} {p}" for d, p in decl.ports]
    elif name in BTCPP_LEAVES:
        kind, bound, what = BTCPP_LEAVES[name]
        g = LeafGuess(name, kind, what, line, col, bound)
    elif nav2.is_action(name) or nav2.is_condition(name):
        kind = "action" if nav2.is_action(name) else "condition"
        g = LeafGuess(name, kind, f"nav2's {kind} plugin of that name (missions/nav2.toml)",
                      line, col)
    else:
        hint = _name_hint(name)
        g = LeafGuess(name, "condition" if hint else "action",
                      f"{hint}, so a condition" if hint else
                      "nothing says it is a condition, so an action", line, col)
    if g.kind == "action" and nav2.is_action(name):
        model = next(a for a in nav2.actions if a.name == name)
        if model.running_bound == 0:
            g.running_bound = 0
            g.why += "; nav2's SyncActionNode: running_bound = 0"
    return g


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
                for leaf in _leaves(c):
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
        if d.type == "double":      # a mission declares no double type (yet)
            out += _comment(f"{d.name}: inferred, double ({shown}) or unset")
            continue
        decl = (f'{{ type = "int", min = {d.values[0]}, max = {d.values[-1]} }}'
                if d.type == "int" else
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
    last_leaves = [leaf.name for leaf in _leaves(tree) if kinds.get(leaf.name) == "action"]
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
