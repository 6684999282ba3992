"""``smtbt export``: write the compiled system of a (mission, tree) pair in another tool's format.

``--format promela`` gives a Spin model with the spec as the ``ltl`` claim ``spec``; the other
formats are those of :data:`smtbt.export.EXPORTERS`. The text goes to stdout, or to ``-o FILE``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import SmtbtError
from ..export import EXPORTERS, export
from .arguments import add_tree_args, file_name
from .inputs import load_inputs


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="write the tree's model in another tool's format",
                       description="Write the (mission, tree) model in FORMAT: promela (Spin, "
                                   "with the spec as ltl claim 'spec'; check it with "
                                   "spin -a FILE && gcc -O2 -o pan pan.c && ./pan -a), "
                                   "or another exporter's format.")
    add_tree_args(p)
    p.add_argument("--format", required=True, choices=sorted(EXPORTERS),
                   help="output format")
    p.add_argument("-o", "--output", metavar="FILE", type=file_name, help="write to FILE instead of stdout")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    inputs = load_inputs(args)
    # a data atom of --spec that the format cannot write: refused at its column
    system = inputs.system()
    try:
        text = export(args.format, system, inputs.formula, inputs.spec_source)
    except SmtbtError as e:     # a refusal at a node of the tree: in the tree's file
        if e.source is None and e.line is not None:
            raise SmtbtError(e.message, source=inputs.tree_source, line=e.line,
                             column=e.column) from None
        raise
    if args.output:
        try:
            Path(args.output).write_text(text, encoding="utf-8")
        except OSError as e:
            raise SmtbtError(f"cannot write {args.output}: {e.strerror}") from None
    else:
        sys.stdout.write(text)
    return 0
