#!/usr/bin/env python3
"""Regenerate the figures README.md quotes from command output, print them, and check them.

A figure is a block of README.md between ``<!-- figure: NAME -->`` and ``<!-- /figure -->``
(Markdown shows neither line), written from what a command prints: the quick start's
counterexample (``smtbt check``) and the synthesis table of the paper's missions (``smtbt
synth MISSION --seed 1``, the first line of each). The commands run in this process, through
:func:`smtbt.cli.main`. Times (``0.8 ms``) vary from run to run and are not compared.

    python scripts/readme_figures.py              # print every figure
    python scripts/readme_figures.py --check      # exit 1 naming each README block that differs
    python scripts/readme_figures.py --write      # rewrite README.md's blocks
    python scripts/readme_figures.py --only check-counterexample --check

The synthesis table runs five searches (alarm's takes about 15 s); ``--only`` picks figures.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import re
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
BLOCK = re.compile(r"^(?P<indent>[ \t]*)<!-- figure: (?P<name>[\w-]+) -->\n(?P<body>.*?)"
                   r"^[ \t]*<!-- /figure -->$", re.M | re.S)
TIME = re.compile(r"\d+(?:\.\d+)? ms\b")
MISSIONS = ("charge", "patrol1", "patrol2", "pickup", "alarm")


def smtbt(*argv: str) -> tuple[int, str]:
    """``smtbt ARGV`` in this process: (exit status, standard output)."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from smtbt.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(argv))
    return code, out.getvalue()


@dataclass(frozen=True)
class Figure:
    name: str
    what: str
    lines: Callable[[], list[str]]      # the block's lines, without the indentation


CHECK = ("check", "pickup", "--bt", "(-> GotoA Pickup GotoB Place)", "--spec", "G !Place_s")


def check_counterexample() -> list[str]:
    """The quick start's counterexample: the command line, then what it prints."""
    code, out = smtbt(*CHECK)
    if code != 1:
        raise SystemExit(f"readme_figures: {shlex.join(('smtbt',) + CHECK)} exited {code}, "
                         f"not 1 (violated)")
    return ["```", f"$ {shlex.join(('smtbt',) + CHECK)}", *out.rstrip("\n").splitlines(), "```"]


def synthesis_row(mission: str) -> str:
    """A mission's row: the first line ``smtbt synth MISSION --seed 1`` prints (its tree) and
    its picture."""
    code, out = smtbt("synth", mission, "--seed", "1")
    if code != 0:
        raise SystemExit(f"readme_figures: smtbt synth {mission} --seed 1 found no tree")
    return f"| {mission} | `{out.splitlines()[0]}` | ![{mission}](docs/img/{mission}-smtbt.svg) |"


def synthesis_table() -> list[str]:
    """The paper's missions, one row each (:func:`synthesis_row`)."""
    return ["| mission | tree | picture |", "|---|---|---|", *map(synthesis_row, MISSIONS)]


FIGURES = {f.name: f for f in (
    Figure("check-counterexample", "smtbt check, the quick start's counterexample",
           check_counterexample),
    Figure("synthesis-table", "smtbt synth --seed 1 on the paper's five missions",
           synthesis_table),
)}


def blocks(text: str) -> dict[str, tuple[str, list[str]]]:
    """README's figure blocks: name -> (indentation, lines without it)."""
    out = {}
    for m in BLOCK.finditer(text):
        indent = m.group("indent")
        out[m.group("name")] = (indent, [ln[len(indent):] if ln.startswith(indent) else ln
                                         for ln in m.group("body").rstrip("\n").split("\n")])
    return out


def same(a: list[str], b: list[str]) -> bool:
    """The same lines, the times aside."""
    return [TIME.sub("MS", x) for x in a] == [TIME.sub("MS", x) for x in b]


def rewrite(text: str, made: dict[str, list[str]]) -> str:
    def put(m: re.Match) -> str:
        name, indent = m.group("name"), m.group("indent")
        if name not in made:
            return m.group(0)
        body = "".join(f"{indent}{ln}\n" if ln else "\n" for ln in made[name])
        return f"{indent}<!-- figure: {name} -->\n{body}{indent}<!-- /figure -->"
    return BLOCK.sub(put, text)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--only", action="append", choices=sorted(FIGURES),
                   help="this figure only (repeatable)")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--check", action="store_true",
                     help="compare with README.md; exit 1 if a block differs")
    how.add_argument("--write", action="store_true", help="rewrite README.md's blocks")
    args = p.parse_args(argv)
    text = README.read_text("utf-8")
    quoted = blocks(text)
    made, differ = {}, []
    for name in args.only or FIGURES:
        if name not in quoted:
            print(f"readme_figures: README.md has no block <!-- figure: {name} -->",
                  file=sys.stderr)
            return 2
        made[name] = FIGURES[name].lines()
        if not same(made[name], quoted[name][1]):
            differ.append(name)
        if not args.check:
            print(f"## {name}: {FIGURES[name].what}\n" + "\n".join(made[name]) + "\n")
    if args.write:
        README.write_text(rewrite(text, made), "utf-8")
        print(f"README.md: {len(differ)} block(s) rewritten ({', '.join(differ) or 'none'})")
    elif args.check:
        for name in differ:
            print(f"README.md's figure {name!r} is not what the command prints now "
                  f"(python scripts/readme_figures.py --only {name} --write)")
        return 1 if differ else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
