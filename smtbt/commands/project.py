"""A project file: which trees ``smtbt check`` and ``smtbt lint`` check when no tree is named.

``smtbt.toml`` (or the ``[tool.smtbt]`` table of ``pyproject.toml``), found in the current
folder or the nearest folder above it that has one, lists ``[[trees]]`` entries; each maps
the XML files of its globs to a mission (default: the one ``smtbt init`` infers from each
tree) and to the specs to check (default: the mission's spec)::

    [[trees]]
    files = ["behavior_trees/*.xml"]      # globs, relative to this file's folder
    exclude = ["behavior_trees/old_*.xml"]
    mission = "missions/nav.toml"         # a path relative to this folder, or a bundled name
    specs = ["@reaches-goal", "G !(Collision)"]
    tree = "MainTree"                     # the <BehaviorTree ID> (default: main_tree_to_execute)

Every error in the file is one line with its file, line and column (exit status 2): a team's
CI that checks nothing because of a typo would pass silently, so a glob that matches no file
is an error too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import MissionError, SmtbtError, did_you_mean
from ..mission_loader import bundled_names, load_mission, read_toml

FILE_NAMES = ("smtbt.toml", "pyproject.toml")
PROJECT_KEYS = {"trees"}
TREE_KEYS = {"files", "exclude", "mission", "specs", "tree"}
# each key of a [[trees]] entry: (type, default) as docs/missions.md's table gives them
TREE_KEY_DOC = {
    "files": ("glob or list of globs", "required"),
    "exclude": ("glob or list of globs", "[]"),
    "mission": ("path or bundled name", "inferred from each tree"),
    "specs": ("list of `@NAME` or LTL", "the mission's spec"),
    "tree": ("string", "main_tree_to_execute"),
}


@dataclass(frozen=True)
class Entry:
    """One tree to check: its XML file, its mission (None: inferred from the tree), the
    specs (``--spec`` values; empty: the mission's spec) and the ``<BehaviorTree ID>``."""
    tree: str
    mission: str | None
    specs: tuple[str, ...]
    tree_id: str | None


@dataclass(frozen=True)
class Project:
    source: str
    entries: tuple[Entry, ...]

    @property
    def trees(self) -> list[str]:
        """The tree files, each once, in the file's order."""
        return list(dict.fromkeys(e.tree for e in self.entries))


def find_project(start: Path | None = None) -> Path | None:
    """The project file of ``start`` (default: the current folder) or of the nearest folder
    above it: its ``smtbt.toml``, else its ``pyproject.toml`` if that has ``[tool.smtbt]``."""
    here = (start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        own = folder / "smtbt.toml"
        if own.is_file():
            return own
        py = folder / "pyproject.toml"
        if py.is_file() and _has_tool_table(py):
            return py
    return None


def _has_tool_table(path: Path) -> bool:
    try:
        text = path.read_text("utf-8", errors="replace")
    except OSError:
        return False
    return re.search(r"^\s*\[\[?\s*tool\s*\.\s*smtbt\s*[.\]]", text, re.M) is not None


def _shown(path: Path) -> str:
    """A path as a report shows it: relative to the current folder (``../trees/a.xml`` from a
    subfolder), so that a CI report's locations are the repository's."""
    import os
    try:
        return os.path.relpath(path.resolve(), Path.cwd().resolve())
    except ValueError:       # another drive
        return str(path)


class _Reader:
    """The checks of one project file, each error located in its text."""

    def __init__(self, text: str, source: str, tool: bool) -> None:
        self.text, self.source, self.tool = text, source, tool
        self.lines = text.splitlines()

    def fail(self, message: str, where: tuple[int, int] | None = None) -> MissionError:
        line, col = where if where is not None else (None, None)
        return MissionError(message, source=self.source, line=line, column=col)

    def header(self) -> int:
        """The index of the first line of the project's table (0 for smtbt.toml)."""
        if not self.tool:
            return 0
        pat = re.compile(r"\s*\[\[?\s*tool\s*\.\s*smtbt\s*[.\]]")
        return next((i for i, ln in enumerate(self.lines) if pat.match(ln)), 0)

    def entry_span(self, k: int) -> tuple[int, int]:
        """The lines of the k-th ``[[trees]]`` table: from its header to the next header."""
        prefix = r"tool\s*\.\s*smtbt\s*\.\s*" if self.tool else ""
        pat = re.compile(r"\s*\[\[\s*" + prefix + r"trees\s*\]\]")
        heads = [i for i, ln in enumerate(self.lines) if pat.match(ln)]
        if k >= len(heads):      # an inline array: where `trees =` is
            key = self.key_at("trees", self.header(), len(self.lines))
            return (key[0] - 1 if key else 0), len(self.lines)
        start = heads[k]
        end = next((i for i in range(start + 1, len(self.lines))
                    if re.match(r"\s*\[", self.lines[i])), len(self.lines))
        return start, end

    def key_at(self, key: str, start: int, end: int) -> tuple[int, int] | None:
        """(line, column of the value) of ``key =`` in lines start..end, or None."""
        pat = re.compile(r"\s*(\"?)" + re.escape(key) + r"\1\s*=\s*")
        for i in range(start, end):
            m = pat.match(self.lines[i])
            if m:
                return i + 1, m.end() + 1
        return None

    def string_at(self, value: str, start: int, end: int) -> tuple[int, int] | None:
        """(line, column) of the quoted string ``value`` in lines start..end."""
        for quoted in (f'"{value}"', f"'{value}'"):
            for i in range(start, end):
                col = self.lines[i].find(quoted)
                if col >= 0:
                    return i + 1, col + 1
        return None

    def top_key(self, key: str) -> tuple[int, int] | None:
        start = self.header()
        found = self.key_at(key, start, len(self.lines))
        if found:
            return found
        prefix = r"tool\s*\.\s*smtbt\s*\.\s*" if self.tool else ""
        pat = re.compile(r"\s*\[\[?\s*" + prefix + re.escape(key) + r"\s*[.\]]")
        return next(((i + 1, 1) for i, ln in enumerate(self.lines) if pat.match(ln)), None)

    # -- the tables ---------------------------------------------------------------------
    def read(self, raw: dict[str, Any], folder: Path) -> tuple[Entry, ...]:
        for key in raw:
            if key not in PROJECT_KEYS:
                raise self.fail(f"unknown key {key!r}{did_you_mean(key, PROJECT_KEYS)} "
                                f"(known: {', '.join(sorted(PROJECT_KEYS))})", self.top_key(key))
        trees = raw.get("trees")
        if trees is None:
            table = "[[tool.smtbt.trees]]" if self.tool else "[[trees]]"
            raise self.fail(f"no {table} table: a project file lists the trees to check "
                            f"(docs/missions.md, 'A project file')", (self.header() + 1, 1))
        if not isinstance(trees, list) or not all(isinstance(t, dict) for t in trees):
            raise self.fail("'trees' must be [[trees]] tables (an array of tables)",
                            self.top_key("trees"))
        entries: list[Entry] = []
        for k, table in enumerate(trees):
            entries += self.entry(k, table, folder)
        return tuple(entries)

    def entry(self, k: int, table: dict[str, Any], folder: Path) -> list[Entry]:
        span = self.entry_span(k)
        at = lambda key: self.key_at(key, *span) or (span[0] + 1, 1)  # noqa: E731
        for key in table:
            if key not in TREE_KEYS:
                raise self.fail(f"unknown key {key!r} in a [[trees]] table"
                                f"{did_you_mean(key, TREE_KEYS)} (known: "
                                f"{', '.join(sorted(TREE_KEYS))})", at(key))
        if "files" not in table:
            raise self.fail("a [[trees]] table needs 'files' (a glob or a list of globs of "
                            "XML trees)", (span[0] + 1, 1))
        files = self.globs(table, "files", at)
        exclude = self.globs(table, "exclude", at) if "exclude" in table else []
        for key in ("mission", "tree"):
            if key in table and not (isinstance(table[key], str) and table[key]):
                raise self.fail(f"'{key}' must be a non-empty string", at(key))
        mission = self.mission(table.get("mission"), folder, at)
        specs = table.get("specs", [])
        if not isinstance(specs, list) or not all(isinstance(s, str) and s.strip()
                                                  for s in specs):
            raise self.fail("'specs' must be a list of specs: \"@NAME\" (a spec of the "
                            "mission's [specs]) or an LTL formula", at("specs"))
        self.check_specs(specs, mission, span, at)
        out = []
        excluded = {p for g in exclude for p in self.expand(folder, g)}
        for glob in files:
            where = self.string_at(glob, *span) or at("files")
            matched = self.expand(folder, glob)
            found = [p for p in matched if p not in excluded]
            if not found:
                raise self.fail(f"every file {glob!r} matches is excluded ('exclude')" if matched
                                else f"no file matches {glob!r} (in {_shown(folder)})", where)
            if mission is None:
                other = next((p for p in found if p.suffix.lower() != ".xml"), None)
                if other is not None:
                    raise self.fail(f"{_shown(other)} is not a BT.CPP XML file: an entry "
                                    f"without 'mission' takes FILE.xml trees (their mission "
                                    f"is inferred); narrow the glob, or give 'mission'", where)
            out += [Entry(_shown(p), mission, tuple(specs), table.get("tree")) for p in found]
        return out

    def globs(self, table: dict[str, Any], key: str, at) -> list[str]:
        value = table[key]
        items = [value] if isinstance(value, str) else value
        if not isinstance(items, list) or not items or \
                not all(isinstance(g, str) and g for g in items):
            raise self.fail(f"'{key}' must be a glob or a list of globs (\"trees/*.xml\", "
                            f"\"**/*.xml\"), relative to the project file's folder", at(key))
        for g in items:
            if Path(g).is_absolute():
                raise self.fail(f"{g!r}: a glob is relative to the project file's folder",
                                at(key))
        return items

    @staticmethod
    def expand(folder: Path, glob: str) -> list[Path]:
        return sorted(p for p in folder.glob(glob) if p.is_file())

    def mission(self, value: str | None, folder: Path, at) -> str | None:
        """The mission path as the command reads it (relative to the project's folder), or a
        bundled mission's name; loaded now, so that a bad mission is found at once."""
        if value is None:
            return None
        path = folder / value
        if path.is_file():
            load_mission(path)
            return _shown(path)
        if value in bundled_names():
            return value
        raise self.fail(f"'mission': no file {value} in {_shown(folder) or '.'} and no "
                        f"bundled mission of that name{did_you_mean(value, bundled_names())}",
                        at("mission"))

    def check_specs(self, specs: list[str], mission: str | None, span, at) -> None:
        """``@NAME`` must name a spec of the mission; an LTL formula must parse, with its
        error at its column in this file."""
        if mission is None:
            for s in specs:
                if s.startswith("@"):
                    raise self.fail(f"{s}: a named spec needs the entry's 'mission' (an "
                                    f"inferred mission has only its default spec)",
                                    self.string_at(s, *span) or at("specs"))
            return
        from ..spec import parse_spec
        m = load_mission(mission)
        named = dict(m.specs)
        for s in specs:
            where = self.string_at(s, *span) or at("specs")
            if s.startswith("@"):
                if s[1:] not in named:
                    which = f"its specs: {', '.join(named)}" if named else "it has no [specs]"
                    raise self.fail(f"{s}: mission {m.name!r} has no spec named {s[1:]!r}"
                                    f"{did_you_mean(s[1:], named)}; {which}", where)
                continue
            try:
                parse_spec(s, m, "spec")
            except SmtbtError as e:
                col = where[1] + (e.column or 1) if (e.line or 1) == 1 else where[1]
                raise self.fail(f"spec {s!r}: {e.message}", (where[0], col)) from None


def load_project(path: Path) -> Project:
    """The entries of a project file (smtbt.toml, or pyproject.toml's ``[tool.smtbt]``), every
    glob expanded; any error is one located :class:`MissionError`."""
    source = _shown(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise MissionError(f"cannot read project file: {e.strerror}", source=source) from None
    try:
        text = data.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError as e:
        raise MissionError(f"not UTF-8 text (byte {e.start})", source=source) from None
    raw = read_toml(text, source)
    tool = path.name == "pyproject.toml"
    reader = _Reader(text, source, tool)
    if tool:
        table = raw.get("tool", {}).get("smtbt") if isinstance(raw.get("tool"), dict) else None
        if not isinstance(table, dict):
            raise reader.fail("no [tool.smtbt] table", (1, 1))
        raw = table
    return Project(source, reader.read(raw, path.parent))
