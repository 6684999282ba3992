"""Files shipped with the package: grammars and bundled missions.

Installed, they are the packages ``smtbt.grammars`` and ``smtbt.missions`` (mapped from the
top-level ``grammars/`` and ``missions/`` folders); run from a source checkout without
installing, they are those folders themselves.
"""

from __future__ import annotations

from importlib import resources
from importlib.abc import Traversable
from pathlib import Path


def folder(name: str) -> Traversable:
    """``grammars`` or ``missions``, wherever they are."""
    try:
        return resources.files(f"smtbt.{name}")
    except ModuleNotFoundError:
        return Path(__file__).resolve().parent.parent / name
