"""``smtbt init``: write a commented mission skeleton for a BehaviorTree.CPP XML tree."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from ..errors import SmtbtError
from ..init_mission import skeleton_toml
from ..limits import Budget, LimitReached
from .arguments import add_include_args, add_time_limit_arg, file_name
from .inputs import checked_version, read_tree_file, registered

# seconds init spends compiling the tree under its skeleton to tell whether check refuses it
# (nested opaque nodes can take minutes to reach the compiler's path bound); --time-limit
TRIAL_SECONDS = 5.0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("init", help="write a mission skeleton for a BT.CPP XML tree",
                       description="Write a commented mission (TOML) for a BehaviorTree.CPP XML "
                                   "tree: each leaf smtbt does not model becomes an action or a "
                                   "condition (from Groot2's <TreeNodesModel>, the element, the "
                                   "node's BT.CPP or nav2 kind, or its name, each choice said "
                                   "in a comment), with a default spec and named [specs]. "
                                   "`smtbt check MISSION --bt @TREE.xml` then runs as it is "
                                   "(docs/missions.md, 'Your first check'). Exit status: 0 "
                                   "written, 2 bad input.")
    p.add_argument("xml", metavar="TREE.xml", type=file_name, help="the BT.CPP XML file")
    p.add_argument("-o", "--output", metavar="FILE", type=file_name, default=None,
                   help="write the mission to FILE (default: standard output); an existing "
                        "FILE is not overwritten without --force")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    p.add_argument("--tree", metavar="ID", default=None,
                   help="the <BehaviorTree ID> to model (default: main_tree_to_execute)")
    p.add_argument("--btcpp-version", metavar="X.Y.Z", default=None,
                   help="the BehaviorTree.CPP release the robot runs (3.8.0 to 4.10.0): the "
                        "XML is read as that release reads it (3.x: version-3 XML and its "
                        "nodes, ROS 2 Humble's nav2) and the mission says btcpp_version "
                        "(default: 4.8.2, unsaid)")
    add_include_args(p)
    add_time_limit_arg(p, what=f"stop compiling the tree to tell whether check refuses it "
                               f"(the mission is written all the same; default "
                               f"{TRIAL_SECONDS:g} s)")
    p.set_defaults(run=run)


def refusal(toml: str, text: str, xml: str, tree_id: str | None,
            also: tuple[tuple[str, str], ...] = (), source: str | None = None,
            seconds: float | None = None, start: float | None = None) -> str | None:
    """What ``smtbt check`` would refuse in this tree under its skeleton (a node or an
    attribute smtbt does not model), as the located line check prints; None if nothing.
    ``seconds``: how long the command may take, counted from ``start`` (``time.monotonic()``;
    default: now), the trial compilation included (None: no limit); past it, what the compiler
    got to, as a note that check may refuse the tree or need time."""
    from ..compiler import compile_system
    from ..mission_loader import parse_mission
    from ..syntax.btcpp_xml import parse_xml
    # source: where the mission will live (its tree_files are relative to it)
    mission = parse_mission(toml, source or f"<skeleton of {xml}>")
    tree = parse_xml(text, xml, mission, tree_id, also)
    try:
        compile_system(mission, tree, xml,
                       None if seconds is None else Budget(seconds, start=start))
    except LimitReached as e:
        return (f"compiling the tree took more than {e.limit} ({e.how_far}): it may be too "
                f"large for the btcpp compiler, or need a larger --time-limit")
    except SmtbtError as e:
        return str(e)
    return None


def with_registered(toml: str, args: argparse.Namespace) -> str:
    """The skeleton with ``tree_files`` / ``tree_dirs`` for the ``--include`` / ``--tree-dir``
    given, relative to the folder the mission is written to (the mission's own rule), so that
    ``smtbt check MISSION --bt @TREE.xml`` needs no flag."""
    if not args.include and not args.tree_dir:
        return toml
    base = Path(args.output).resolve().parent if args.output else Path.cwd()

    def rel(p: str) -> str:      # relative when below the mission's folder, else absolute
        tail = "/**" if p.endswith("/**") else ""
        path = Path(p[:-3] if tail else p).resolve()
        r = Path(os.path.relpath(path, base)).as_posix()
        return (path.as_posix() if r.startswith("../") else r) + tail
    lines = ["", "# the other XML files of trees the application registers before the tree's "
                 "own", "# (smtbt init --include / --tree-dir; relative to this file's folder)"]
    if args.include:
        lines.append(f"tree_files = [{', '.join(json.dumps(rel(f)) for f in args.include)}]")
    if args.tree_dir:
        lines.append(f"tree_dirs = [{', '.join(json.dumps(rel(d)) for d in args.tree_dir)}]")
    head, sep, rest = toml.partition('semantics = "btcpp"\n')
    return head + sep + "\n".join(lines[1:]) + "\n" + rest if sep else toml


def run(args: argparse.Namespace) -> int:
    version = checked_version(args.btcpp_version)
    text = read_tree_file(args.xml)
    also = registered(args, None, args.xml)
    toml = with_registered(skeleton_toml(text, args.xml, args.tree, also, version), args)
    source = str(Path(args.output)) if args.output else "mission.toml"
    budget = getattr(args, "budget", None)
    refused = refusal(toml, text, args.xml, args.tree, also, source,
                      args.time_limit if args.time_limit is not None else TRIAL_SECONDS,
                      budget.start if budget is not None else None)
    if refused is not None and refused.startswith("compiling the tree took more than"):
        print(f"smtbt: note: the mission is written; whether smtbt check accepts the tree is "
              f"not known: {refused}", file=sys.stderr)
    elif refused is not None:
        print(f"smtbt: note: the mission is written, but smtbt check will refuse the tree: "
              f"{refused}", file=sys.stderr)
    if args.output is None:
        sys.stdout.write(toml)
        return 0
    out = Path(args.output)
    if out.exists() and not args.force:
        raise SmtbtError(f"{args.output} exists; smtbt init does not overwrite it (--force does)")
    try:
        out.write_text(toml, encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write {args.output}: {e.strerror}") from None
    tree = f" --tree {args.tree}" if args.tree else ""
    print(f"smtbt: mission written to {args.output}; next: smtbt check {args.output} "
          f"--bt @{args.xml}{tree}", file=sys.stderr)
    return 0
