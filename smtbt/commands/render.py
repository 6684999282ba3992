"""``smtbt render``: draw a tree in the paper's style (Graphviz: .dot, .svg or .png)."""

from __future__ import annotations

import argparse

from ..export.files import PICTURE_FORMATS, format_of, write_tree
from .arguments import add_bt_arg, add_mission_arg, file_name
from .inputs import load_tree, mission_of, tree_arg


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("render", help="draw a tree as .svg, .png or .dot",
                       description="Draw a tree as the paper does: Sequence (\u2192) and Fallback "
                                   "(?) boxes, actions as grey rectangles, conditions as "
                                   "ellipses. .svg and .png need Graphviz's dot program.")
    add_mission_arg(p, xml_alone=True)
    add_bt_arg(p, required=False)
    p.add_argument("-o", "--output", required=True, metavar="FILE", type=file_name,
                   help=f"the picture to write ({', '.join(PICTURE_FORMATS)})")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    mission = mission_of(args)
    format_of(args.output, PICTURE_FORMATS)   # refuse .xml etc. before any work
    tree, source = load_tree(tree_arg(args, mission), mission, args.tree, args)
    write_tree(args.output, mission, tree, source=source)
    return 0
