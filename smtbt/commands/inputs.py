"""What a subcommand reads: the mission, a tree (text or @file) and a spec, loaded from its
arguments into one :class:`Inputs`, and the header lines that say what was checked."""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from .. import logic as L
from ..errors import SmtbtError, did_you_mean
from ..result_text import count
from ..limits import Budget, phase
from ..memo import Memo
from ..mission import Mission
from ..mission_loader import load_mission
from ..compiler.inference import with_inferred
from ..spec import check_atoms, parse_spec
from ..syntax.bt import parse_tree
from ..semantics import DEFAULT, MODELLED_RELEASES
from ..system import System
from ..compiler import compile_system
from ..tree import Tree, to_text


@dataclass(frozen=True)
class Inputs:
    mission: Mission
    tree: Tree
    formula: L.Formula
    spec_text: str
    tree_source: str
    budget: Budget | None = field(default=None, compare=False, repr=False)
    # where the spec's positions are: "--spec" or its file; None for the mission's own spec
    spec_source: str | None = None
    memo: Memo = field(default_factory=Memo, init=False, compare=False, repr=False)

    def system(self) -> System:
        """The compiled system (compiled once: every caller reads the same object), under
        the command's limits."""
        return self.memo.get("system", lambda: compile_system(self.mission, self.tree,
                                                              self.tree_source, self.budget))


def is_tree_file(arg: str) -> bool:
    """A mission argument that names a BT.CPP XML tree (by its ``.xml`` suffix, as ``--bt``)."""
    return arg.lower().endswith(".xml")


def read_tree_file(path: str) -> str:
    """The text of a BT.CPP XML file named on the command line (``smtbt init FILE``)."""
    if path.lower().endswith(".toml"):
        raise SmtbtError("this is a mission file (.toml); smtbt init reads a BehaviorTree.CPP "
                         "XML tree", source=path)
    text, _ = read_arg_text("@" + path, "tree")
    return text


def _refuse_xml_text(arg: str) -> None:
    """A mission argument that is a file of XML without the ``.xml`` suffix: an error, never
    read as TOML nor silently taken for a tree."""
    path = Path(arg)
    try:
        head = path.read_bytes()[:200].decode("utf-8", "replace").lstrip("\ufeff \t\r\n")
    except OSError:
        return
    if head.startswith("<"):
        raise SmtbtError("this looks like XML, not a mission (TOML); a tree file is named "
                         "FILE.xml (then `smtbt check FILE.xml` infers its mission, and "
                         "`smtbt init FILE.xml` writes it)", source=arg, line=1, column=1)


def mission_of(args: argparse.Namespace) -> Mission:
    """The mission named on the command line, under ``--semantics`` when it is given.

    A tree ``FILE.xml`` in the mission's place (check and lint, with no ``--bt``) gives the
    mission ``smtbt init FILE.xml`` writes, built in memory, and says so on stderr; anywhere
    else it is an error, as is a file of XML without the ``.xml`` suffix.
    """
    budget = getattr(args, "budget", None)
    if is_tree_file(args.mission):
        if not getattr(args, "infer_mission", False):
            raise SmtbtError(f"{args.mission} is a tree (XML), not a mission: give a mission "
                             f"first (smtbt init {args.mission} -o mission.toml writes one)")
        if getattr(args, "bt", None) is not None:
            raise SmtbtError(f"{args.mission} is a tree (XML) and --bt gives the tree: give "
                             f"a mission first (smtbt init {args.mission} writes one), or "
                             f"drop --bt to read {args.mission} under an inferred mission")
        if getattr(args, "semantics", None) not in (None, "btcpp"):
            raise SmtbtError(f"--semantics {args.semantics}: the mission inferred from "
                             f"{args.mission} is a btcpp one (root events, may_fail); write "
                             f"it with smtbt init and edit it for another semantics")
        from ..init_mission import inferred_mission
        with phase(budget, "reading the mission", lambda: f"inferred from {args.mission}"):
            mission = inferred_mission(args.mission, getattr(args, "tree", None),
                                       registered(args, None, args.mission),
                                       checked_version(getattr(args, "btcpp_version", None)))
        if not getattr(args, "inferred_said", False):   # once per tree (check --all-specs)
            print(f"smtbt: no mission given: using one inferred from {args.mission} (smtbt "
                  f"init writes it)", file=sys.stderr)
    else:
        if Path(args.mission).is_file():
            _refuse_xml_text(args.mission)
        with phase(budget, "reading the mission", lambda: str(args.mission)):
            mission = load_mission(args.mission)
    if getattr(args, "semantics", None):
        mission = mission.with_semantics(args.semantics)
    if getattr(args, "btcpp_version", None):
        try:
            mission = mission.with_btcpp_version(args.btcpp_version)
        except SmtbtError as err:       # where the mission says what clashes, if it does
            raise SmtbtError(f"--btcpp-version: {err}") from None
    rules = mission.rules
    if not rules.models_release:
        print(f"smtbt: checked for BehaviorTree.CPP {rules.runs_release} with the node rules of "
              f"{rules.rules_release} ({rules.runs_release}'s are not modelled: only "
              f"{', '.join(MODELLED_RELEASES)}'s are; docs/semantics.md, 'BT.CPP versions' "
              f"lists what differs)", file=sys.stderr)
    return mission


def checked_version(version: str | None) -> str | None:
    """``--btcpp-version``'s value if it names a BT.CPP release smtbt knows (None: not
    given); else the one-line error, naming the flag."""
    if version is not None:
        try:
            DEFAULT.at_release(version)
        except SmtbtError as err:
            raise SmtbtError(f"--btcpp-version: {err.message}") from None
    return version


def read_arg_text(value: str, what: str) -> tuple[str, str | None]:
    """``@file`` -> (file text, file name); anything else -> (value, None)."""
    if not value.startswith("@"):
        return value, None
    if "\x00" in value:
        raise SmtbtError(f"{what} file name contains a NUL byte")
    path = Path(value[1:])
    try:
        data = path.read_bytes()
    except OSError as e:
        raise SmtbtError(f"cannot read {what} file: {e.strerror}", source=str(path)) from None
    try:
        return data.decode("utf-8"), str(path)
    except UnicodeDecodeError as e:
        raise SmtbtError(f"{what} file is not UTF-8 text (byte {e.start})",
                         source=str(path)) from None


def spec_arg(value: str, mission: Mission) -> tuple[str, str | None]:
    """``--spec``: an LTL formula, ``@NAME`` of a spec in the mission's ``[specs]``, or @FILE.

    ``@X`` is the mission's spec X when it has one, else the file X; both is an error (write
    ``./X`` for the file), and neither names the specs the mission has.
    """
    named = dict(mission.specs)
    if value.startswith("@") and value[1:] in named:
        if Path(value[1:]).exists():
            raise SmtbtError(f"--spec {value}: both a spec of mission {mission.name!r} and a "
                             f"file; write ./{value[1:]} for the file")
        return named[value[1:]], f"specs.{value[1:]}"
    if value.startswith("@") and "\x00" not in value and not Path(value[1:]).exists():
        name = value[1:]
        which = (f"its specs: {', '.join(named)}" if named else "it has no [specs] table")
        raise SmtbtError(f"--spec {value}: mission {mission.name!r} has no spec named {name!r}"
                         f"{did_you_mean(name, named)} and there is no file {name}; {which}")
    return read_arg_text(value, "spec")


def registered(args: argparse.Namespace, mission: Mission | None,
               tree_source: str | None) -> tuple[tuple[str, str], ...]:
    """The other XML files the application registers: ``--include`` and the mission's
    ``tree_files``, then the files of ``--tree-dir`` and the mission's ``tree_dirs``
    (:mod:`smtbt.syntax.tree_files`), without the tree's own file."""
    from ..syntax.tree_files import registered_files
    files = list(getattr(args, "include", None) or ()) + list(mission.tree_files if mission else ())
    dirs = list(getattr(args, "tree_dir", None) or ()) + list(mission.tree_dirs if mission else ())
    if not files and not dirs:
        return ()
    return registered_files(files, dirs, exclude=tree_source)


def load_tree(value: str, mission: Mission | None = None, tree_id: str | None = None,
              args: argparse.Namespace | None = None) -> tuple[Tree, str]:
    """A tree from ``--bt``: BT text, or @file with BT text or BehaviorTree.CPP XML; an XML
    tree's ``<SubTree>`` may call the trees of the files :func:`registered` names."""
    text, source = read_arg_text(value, "tree")
    if source and source.lower().endswith(".toml"):
        raise SmtbtError("this is a mission file (.toml), not a tree: --bt takes a tree, as "
                         "@FILE.xml (BehaviorTree.CPP XML), @FILE.bt or text like "
                         "'(Sequence A B)'; the mission is the first argument",
                         source=source, line=1, column=1)
    if source and is_tree_file(source):
        from ..syntax import btcpp_xml as btcpp
        also = registered(args, mission, source) if args is not None else ()
        return btcpp.parse_xml(text, source, mission, tree_id, also), source
    if tree_id is not None:
        raise SmtbtError("--tree picks a <BehaviorTree> of an XML file; --bt is not one")
    if args is not None and (getattr(args, "include", None) or getattr(args, "tree_dir", None)):
        raise SmtbtError("--include and --tree-dir register BehaviorTree.CPP XML files for an "
                         "XML tree (--bt @FILE.xml); this tree is not one")
    if source and source.endswith(".py"):
        exported = _EXPORTED_PY.match(text)
        if exported:    # a module smtbt exported: its docstring carries the tree's text
            return parse_tree(exported.group(1), source), source
    return parse_tree(text, source or "--bt"), source or "--bt"


# the first lines of a py_trees module written by ``smtbt export --format pytrees``
_EXPORTED_PY = re.compile(r'"""py_trees 2\.x module generated by smtbt for mission [^\n]*\n\n'
                          r'Tree: ([^\n]*)\n')


def describe(inputs: Inputs) -> dict[str, object]:
    """What was checked, for the first lines of a report and of its JSON.

    ``unmodelled``: the ports and attributes the tree keeps but the semantics does not read
    (blackboard remappings, leaf ports), so that a reader knows the verdict ignores them.
    """
    out: dict[str, object] = {"mission": inputs.mission.name,
                              "semantics": inputs.mission.semantics,
                              "tree": to_text(inputs.tree), "spec": L.to_text(inputs.formula)}
    release = inputs.mission.rules.runs_release
    if release is not None:         # the BT.CPP release checked for (btcpp_version)
        out["btcpp_version"] = release
    unmodelled = list(inputs.system().unmodelled)
    if unmodelled:
        out["unmodelled"] = unmodelled
    return out


FOLD = 300          # a header tree longer than this is folded (the JSON keeps it whole)
SHOWN_UNMODELLED = 3


def _nodes(tree: Tree) -> int:
    return 1 + sum(_nodes(c) for c in getattr(tree, "children", ()))


def folded_tree(inputs: Inputs, text: str) -> str:
    """The tree's text for the header: whole when short; else its start, with where it is
    and its size (a nav2 tree is 3,000 characters on one line)."""
    if len(text) <= FOLD:
        return text
    pos = getattr(inputs.tree, "pos", None)
    where = (f"{pos.source or inputs.tree_source}:{pos.line}:{pos.column}"
             if pos is not None and pos.line is not None else inputs.tree_source)
    return (f"{text[:FOLD].rstrip()} ... ({count(_nodes(inputs.tree), 'node')}, at {where}; "
            f"--json gives it whole)")


def print_header(inputs: Inputs) -> None:
    d = describe(inputs)
    release = f", BehaviorTree.CPP {d['btcpp_version']}" if "btcpp_version" in d else ""
    print(f"mission: {d['mission']} ({d['semantics']} semantics{release})")
    print(f"tree:    {folded_tree(inputs, str(d['tree']))}")
    print(f"spec:    {d['spec']}")
    if "unmodelled" in d:
        kept: list[str] = d["unmodelled"]  # type: ignore[assignment]
        if len(kept) <= SHOWN_UNMODELLED:
            print(f"kept, not modelled: {', '.join(kept)}")
        else:
            many = count(len(kept), "port or attribute", "ports and attributes")
            print(f"kept, not modelled: {many} the verdict does not read, as "
                  f"{', '.join(kept[:2])} (--json lists them all)")


def _what(value: str) -> str:
    """The tree argument, for a limit's line: the file (and its size) or ``--bt``."""
    if not value.startswith("@"):
        return f"--bt ({len(value)} characters)"
    try:
        return f"{value[1:]} ({Path(value[1:]).stat().st_size} bytes)"
    except (OSError, ValueError):
        return value[1:]


def tree_arg(args: argparse.Namespace, mission: Mission | None = None) -> str:
    """``--bt``, or ``@FILE.xml`` when the mission argument is the tree (zero-config), or, with
    ``--tree ID`` and registered files (``--include``, ``--tree-dir``, the mission's
    ``tree_files`` / ``tree_dirs``), the file that defines that tree: the application registers
    its library and calls ``createTree(ID)``."""
    if getattr(args, "bt", None) is not None:
        return args.bt
    if is_tree_file(args.mission):
        return "@" + args.mission
    tree_id = getattr(args, "tree", None)
    if tree_id is not None:
        files = registered(args, mission, None)
        if files:
            from ..syntax.btcpp_xml import declared_kinds
            for text, name in files:
                if any(d.kind == "tree" and d.name == tree_id and d.source == name
                       for d in declared_kinds(text, name)):
                    return "@" + name
            raise SmtbtError(f"--tree {tree_id}: no registered file defines <BehaviorTree "
                             f"ID={tree_id!r}> ({len(files)} file(s) read)")
    raise SmtbtError(f"--bt is required with a mission (or give a tree FILE.xml alone: "
                     f"smtbt {args.command} FILE.xml, or --tree ID with --include / "
                     f"--tree-dir)")


def load_inputs(args: argparse.Namespace) -> Inputs:
    budget = getattr(args, "budget", None)
    mission = mission_of(args)
    tree_text = tree_arg(args, mission)
    with phase(budget, "reading the tree", lambda: _what(tree_text)):
        tree, tree_source = load_tree(tree_text, mission, getattr(args, "tree", None), args)
    # the blackboard variables the tree's scripts infer are variables a data atom may read
    inferred = with_inferred(mission, tree, tree_source)
    spec_source = None
    if getattr(args, "spec", None):
        with phase(budget, "reading the spec"):
            spec_text, spec_source = spec_arg(args.spec, mission)
            spec_source = spec_source or "--spec"
            formula = parse_spec(spec_text, inferred, spec_source)
    else:
        spec_text, formula = mission.spec_text, mission.spec
        try:
            check_atoms(formula, inferred)
        except SmtbtError as e:
            raise SmtbtError(f"spec: {e.message}", source=mission.source) from None
    inputs = Inputs(mission, tree, formula, spec_text, tree_source, budget,
                    spec_source=spec_source)
    inputs.system()  # report unknown leaf names now, with their position
    return inputs
