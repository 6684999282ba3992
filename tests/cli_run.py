"""The CLI run in-process, as the command-line tests run it."""

from __future__ import annotations

from smtbt.cli import main


def run(capsys, *argv) -> tuple[int, str, str]:
    """(exit status, stdout, stderr) of ``smtbt ARGV``; arguments may be paths."""
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err
