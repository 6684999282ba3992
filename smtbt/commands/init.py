"""``smtbt init``: write a commented mission skeleton for a BehaviorTree.CPP XML tree."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import SmtbtError
from ..init_mission import skeleton_toml
from .arguments import file_name
from .arguments import add_include_args
from .inputs import read_tree_file, registered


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
    add_include_args(p)
    p.set_defaults(run=run)


def refusal(toml: str, text: str, xml: str, tree_id: str | None,
            also: tuple[tuple[str, str], ...] = ()) -> str | None:
    """What ``smtbt check`` would refuse in this tree under its skeleton (a node or an
    attribute smtbt does not model), as the located line check prints; None if nothing."""
    from ..compiler import compile_system
    from ..mission_loader import parse_mission
    from ..syntax.btcpp_xml import parse_xml
    mission = parse_mission(toml, f"<skeleton of {xml}>")
    try:
        compile_system(mission, parse_xml(text, xml, mission, tree_id, also), xml)
    except SmtbtError as e:
        return str(e)
    return None


def run(args: argparse.Namespace) -> int:
    text = read_tree_file(args.xml)
    also = registered(args, None, args.xml)
    toml = skeleton_toml(text, args.xml, args.tree, also)
    refused = refusal(toml, text, args.xml, args.tree, also)
    if refused is not None:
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
    tree += "".join(f" --include {f}" for f in args.include)
    tree += "".join(f" --tree-dir {d}" for d in args.tree_dir)
    print(f"smtbt: mission written to {args.output}; next: smtbt check {args.output} "
          f"--bt @{args.xml}{tree}", file=sys.stderr)
    return 0
