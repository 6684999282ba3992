"""``smtbt monitor``: write a runtime monitor for the safety part of a spec (a Python module)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import logic as L
from ..errors import SmtbtError
from ..spec import parse_spec, refuse_data
from .arguments import SPEC_AT, add_mission_arg, file_name
from .inputs import mission_of, spec_arg


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("monitor", help="write a runtime monitor for a spec's safety part",
                       description="Write a Python module that watches a running tree "
                                   "(BehaviorTree.CPP through behaviortreepy, or py_trees) and "
                                   "reports the first event after which the spec can no longer "
                                   "hold, with its tick.")
    add_mission_arg(p)
    p.add_argument("--spec", metavar="LTL", help="the formula (default: the mission's spec); "
                                                 + SPEC_AT)
    p.add_argument("-o", "--output", required=True, metavar="FILE", type=file_name,
                   help="the module to write (.py)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    mission = mission_of(args)
    if args.spec:
        text, source = spec_arg(args.spec, mission)
        source = source or "--spec"
        formula = parse_spec(text, mission, source)
    else:
        formula = mission.spec
    refuse_data(formula, "smtbt monitor", source if args.spec else None)
    if not args.output.endswith(".py"):
        raise SmtbtError(f"{args.output}: the monitor is a Python module: name it *.py")
    try:
        from ..export.monitor_py import to_monitor     # networkx: only when it is used
        Path(args.output).write_text(to_monitor(mission, formula), encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write {args.output}: {e.strerror}") from None
    print(f"monitor for {L.to_text(formula)} written to {args.output}",
          file=sys.stderr)
    return 0
