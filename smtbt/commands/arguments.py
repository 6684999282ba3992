"""The arguments the subcommands share: argparse types (a file name, a positive number) and
the mission, tree and spec arguments."""

from __future__ import annotations

import argparse
import math
import re

from ..semantics import MODELLED_RELEASES, SEMANTICS


def file_name(text: str) -> str:
    """argparse type: a file name the system can open (no NUL byte)."""
    if "\x00" in text:
        raise argparse.ArgumentTypeError("a file name cannot contain a NUL byte")
    return text


def positive_int(text: str) -> int:
    """argparse type: an integer > 0."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if v <= 0:
        raise argparse.ArgumentTypeError(f"must be positive: {text!r}")
    return v


def finite_float(text: str) -> float:
    """argparse type: a finite number (``inf`` and ``nan`` are not)."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be a finite number: {text!r}")
    return v


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0 (a time in seconds, say)."""
    v = finite_float(text)
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be positive: {text!r}")
    return v


def add_mission_arg(p: argparse.ArgumentParser, infer: bool = False,
                    xml_alone: bool = False) -> None:
    """The mission positional. ``xml_alone``: it may be a BT.CPP XML tree instead, whose
    mission is then inferred (``smtbt init``'s skeleton) and which is then the tree (export,
    compare, render, repair); ``infer``: so, and it may be left out for the project file's
    trees (check, lint)."""
    from ..mission_loader import bundled_names
    alone = infer or xml_alone
    p.add_argument("mission", nargs="?" if infer else None, default=None,
                   help="a mission file, or the name of a bundled mission "
                                   f"({', '.join(bundled_names())})"
                                   + ("; or a BT.CPP tree FILE.xml with no --bt: read under "
                                      "the mission `smtbt init FILE.xml` would write"
                                      if alone else "")
                                   + ("; none: every tree of the project file (smtbt.toml, "
                                      "or [tool.smtbt] in pyproject.toml)" if infer else ""))
    p.set_defaults(infer_mission=alone)
    p.add_argument("--semantics", choices=SEMANTICS, default=None,
                   help="btcpp (BehaviorTree.CPP 4.8.2's nodes, halts, memory) or paper (the "
                        "paper's memoryless trees); default: what the mission says (btcpp if "
                        "it says nothing)")
    p.add_argument("--btcpp-version", metavar="X.Y.Z", default=None,
                   help="the BehaviorTree.CPP release the robot runs (3.8.0 to 4.10.0; "
                        "default: the mission's btcpp_version, else 4.8.2); the node rules "
                        f"are the release's for {', '.join(MODELLED_RELEASES)}, else the "
                        "nearest 3.8 one's for 3.x, 4.8.2's for 4.x; 3.x reads version-3 XML "
                        "(docs/semantics.md, 'BT.CPP versions')")


def add_bt_arg(p: argparse.ArgumentParser, required: bool = True) -> None:
    p.add_argument("--bt", required=required, default=None, metavar="TREE",
                   help="the tree, as text like '(-> GotoA Pickup)', or @FILE (.bt text or "
                        ".xml)" + ("" if required else "; required unless the mission "
                                                       "argument is the tree's .xml file"))
    p.add_argument("--tree", metavar="ID", default=None,
                   help="XML: the <BehaviorTree ID> to verify (default: main_tree_to_execute)")
    add_include_args(p)


def add_include_args(p: argparse.ArgumentParser) -> None:
    """``--include FILE`` and ``--tree-dir DIR`` (both repeatable): the other XML files of
    trees the application registers, as the mission keys ``tree_files`` and ``tree_dirs``."""
    p.add_argument("--include", metavar="FILE", action="append", type=file_name, default=[],
                   help="XML: register this file's trees too, as the application's "
                        "registerBehaviorTreeFromFile does (repeatable; added to the mission's "
                        "tree_files)")
    p.add_argument("--tree-dir", metavar="DIR", action="append", type=file_name, default=[],
                   help="XML: register every *.xml file directly in DIR (DIR/**: and in its "
                        "subfolders), as an application registers its tree library "
                        "(repeatable; added to the mission's tree_dirs)")


SPEC_AT = ("@NAME: the mission's spec NAME (its [specs] table) if it has one, else the file NAME "
           "(both: an error; write ./NAME for the file)")


def add_tree_args(p: argparse.ArgumentParser, infer: bool = False,
                  xml_alone: bool = True) -> None:
    """The mission, the tree and an optional spec: what check, compare, export and repair
    read (the mission may be the tree's XML file; ``infer``: or none, as for check)."""
    add_mission_arg(p, infer, xml_alone)
    add_bt_arg(p, required=not (infer or xml_alone))
    p.add_argument("--spec", metavar="LTL", help="check this formula instead of the mission's "
                                                 "spec; " + SPEC_AT)


_SIZE = re.compile(r"\s*(\d+(?:\.\d*)?|\.\d+)\s*([KMGT]?)(?:i?B)?\s*", re.IGNORECASE)
_UNIT = {"": 1 << 20, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}


def memory_size(text: str) -> int:
    """argparse type: a memory size in bytes, written ``4G``, ``512M``, ``1.5GiB`` or ``800``
    (a plain number is in MiB)."""
    m = _SIZE.fullmatch(text)
    if not m:
        raise argparse.ArgumentTypeError(f"not a memory size (like 4G or 512M): {text!r}")
    n = int(float(m.group(1)) * _UNIT[m.group(2).upper()])
    if n <= 0:
        raise argparse.ArgumentTypeError(f"must be positive: {text!r}")
    return n


def add_memory_arg(p: argparse.ArgumentParser) -> None:
    """``--max-memory``: every command has it (the CLI adds it; :mod:`smtbt.limits`)."""
    p.add_argument("--max-memory", type=memory_size, default=None, metavar="SIZE",
                   help="stop (exit status 4, saying in which phase) once the process's "
                        "resident memory passes SIZE, like 4G or 512M (a plain number is in "
                        "MiB; default: half of the machine's memory)")


def add_time_limit_arg(p: argparse.ArgumentParser, default: float | None = None,
                       what: str = "give up") -> None:
    """``--time-limit``: the whole command's seconds, every phase included."""
    p.add_argument("--time-limit", type=positive_float, default=default, metavar="SEC",
                   help=f"{what} after SEC seconds, counted from the command's start "
                        "(parsing and compiling included; a limit reached before an answer: "
                        "exit status 4"
                        + (f"; default {default:g})" if default is not None else ")"))
