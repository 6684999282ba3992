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
from ..limits import Budget, phase
from ..memo import Memo
from ..mission import Mission
from ..mission_loader import load_mission
from ..spec import parse_spec
from ..syntax.bt import parse_tree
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
                             f"drop --bt to check {args.mission} under an inferred mission")
        if getattr(args, "semantics", None) not in (None, "btcpp"):
            raise SmtbtError(f"--semantics {args.semantics}: the mission inferred from "
                             f"{args.mission} is a btcpp one (root events, may_fail); write "
                             f"it with smtbt init and edit it for another semantics")
        from ..init_mission import inferred_mission
        with phase(budget, "reading the mission", lambda: f"inferred from {args.mission}"):
            mission = inferred_mission(args.mission, getattr(args, "tree", None))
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
    return mission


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


def load_tree(value: str, mission: Mission | None = None,
              tree_id: str | None = None) -> tuple[Tree, str]:
    """A tree from ``--bt``: BT text, or @file with BT text or BehaviorTree.CPP XML."""
    text, source = read_arg_text(value, "tree")
    if source and is_tree_file(source):
        from ..syntax import btcpp_xml as btcpp
        return btcpp.parse_xml(text, source, mission, tree_id), source
    if tree_id is not None:
        raise SmtbtError("--tree picks a <BehaviorTree> of an XML file; --bt is not one")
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
    unmodelled = list(inputs.system().unmodelled)
    if unmodelled:
        out["unmodelled"] = unmodelled
    return out


def print_header(inputs: Inputs) -> None:
    d = describe(inputs)
    print(f"mission: {d['mission']} ({d['semantics']} semantics)")
    for key in ("tree", "spec"):
        print(f"{key + ':':<8} {d[key]}")
    if "unmodelled" in d:
        print(f"kept, not modelled: {', '.join(d['unmodelled'])}")  # type: ignore[arg-type]


def _what(value: str) -> str:
    """The tree argument, for a limit's line: the file (and its size) or ``--bt``."""
    if not value.startswith("@"):
        return f"--bt ({len(value)} characters)"
    try:
        return f"{value[1:]} ({Path(value[1:]).stat().st_size} bytes)"
    except (OSError, ValueError):
        return value[1:]


def tree_arg(args: argparse.Namespace) -> str:
    """``--bt``, or ``@FILE.xml`` when the mission argument is the tree (zero-config)."""
    if getattr(args, "bt", None) is not None:
        return args.bt
    if is_tree_file(args.mission):
        return "@" + args.mission
    raise SmtbtError(f"--bt is required with a mission (or give a tree FILE.xml alone: "
                     f"smtbt {args.command} FILE.xml)")


def load_inputs(args: argparse.Namespace) -> Inputs:
    budget = getattr(args, "budget", None)
    mission = mission_of(args)
    tree_text = tree_arg(args)
    with phase(budget, "reading the tree", lambda: _what(tree_text)):
        tree, tree_source = load_tree(tree_text, mission, getattr(args, "tree", None))
    if getattr(args, "spec", None):
        with phase(budget, "reading the spec"):
            spec_text, spec_source = spec_arg(args.spec, mission)
            formula = parse_spec(spec_text, mission, spec_source or "--spec")
    else:
        spec_text, formula = mission.spec_text, mission.spec
    inputs = Inputs(mission, tree, formula, spec_text, tree_source, budget)
    inputs.system()  # report unknown leaf names now, with their position
    return inputs
