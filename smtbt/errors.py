"""One exception base for everything a user can get wrong, one subclass per phase.

The CLI turns any ``SmtbtError`` into a one-line message and exit status 2.
"""

from __future__ import annotations

import difflib
from typing import Iterable


class SmtbtError(Exception):
    """Base of all user-facing errors: ``str(err)`` is the one-line message."""

    def __init__(self, message: str, *, source: str | None = None,
                 line: int | None = None, column: int | None = None) -> None:
        self.message = message
        self.source = source
        self.line = line
        self.column = column
        super().__init__(self.format())

    def format(self) -> str:
        where = ""
        if self.source:
            where = self.source
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            where += ": "
        elif self.line is not None:
            where = f"line {self.line}" + (f", column {self.column}" if self.column else "") + ": "
        return where + self.message


class SyntaxError_(SmtbtError):
    """A tree, formula or grammar text does not parse."""


class MissionError(SmtbtError):
    """A mission file is malformed or inconsistent."""


class CompileError(SmtbtError):
    """A tree or formula does not fit its mission (unknown names, ...)."""


class EngineError(SmtbtError):
    """An engine was misused (unknown engine name, unsupported formula, ...)."""


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """`` (did you mean X?)`` for the choice closest to a misspelt ``name``, or ``""``.

    A match that differs only in case wins; otherwise difflib's closest match, if close.
    """
    choices = sorted(set(choices))
    folded = [c for c in choices if c.lower() == name.lower()]
    close = folded or difflib.get_close_matches(name, choices, n=1, cutoff=0.75)
    return f" (did you mean {close[0]}?)" if close else ""
