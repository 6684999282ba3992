"""The other XML files an application registers before it creates its tree.

A BT.CPP application may register more than the file it runs: each
``factory.registerBehaviorTreeFromFile(path)`` call adds every ``<BehaviorTree>`` of that file
(and of its ``<include>`` files) to the factory's parser, and ``createTree(ID)`` then builds a
tree whose ``<SubTree ID>`` nodes may call any registered tree (BT.CPP 4.8.2,
``src/bt_factory.cpp`` and ``XMLParser::loadFromFile`` in ``src/xml_parsing.cpp``; the
examples t07 and t14 register two and three documents). ``--include FILE`` and the mission key
``tree_files`` name such files one by one.

A project folder: BT.CPP 4.8.2 has no call that registers a folder (``bt_factory.cpp`` has
``registerBehaviorTreeFromFile`` and ``registerBehaviorTreeFromText`` only); the applications
that load a tree library walk the folder themselves with ``std::filesystem::directory_iterator``
(not recursive) and register each entry whose extension is ``.xml``. ``--tree-dir DIR`` and
the mission key ``tree_dirs`` do the same: every regular file directly in DIR whose name ends in
``.xml`` (exactly: ``std::filesystem::path::extension() == ".xml"`` is case-sensitive), in name
order, subfolders not entered (``DIR/**`` enters them: smtbt's spelling of a
``recursive_directory_iterator``). A Groot2 project file (``.btproj``) is not a tree file.

Every file is read whole and its XML errors are located in that file; one file named twice (or
the tree's own file inside a registered folder) is read once, as registering it twice would
only replace its trees by themselves. ``--include`` takes any file name, as
``registerBehaviorTreeFromFile`` does: a Groot2 project file (``project.btproj``) whose
``<include>`` elements name the tree files registers them all.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable

from ..errors import SmtbtError

__all__ = ["folder_files", "registered_files"]


def folder_files(folder: str) -> list[str]:
    """The tree files of a folder, as an application registers them: every regular file
    directly in ``folder`` whose name ends in ``.xml``, sorted by name. ``DIR/**`` also takes
    those of every subfolder (a ``recursive_directory_iterator``), sorted by path. A folder
    that does not exist, or has no such file, is an error (a library of no tree is a
    mistake)."""
    recursive = folder.endswith(("/**", "\\**"))
    path = Path(folder[:-3] if recursive else folder)
    if not path.is_dir():
        what = "is not a folder" if path.exists() else "does not exist"
        raise SmtbtError(f"--tree-dir {folder}: {what}", source=folder)
    try:
        found = path.rglob("*.xml") if recursive else path.iterdir()
        files = sorted(p for p in found if p.suffix == ".xml" and p.is_file())
    except OSError as e:
        raise SmtbtError(f"--tree-dir {folder}: cannot list it: {e.strerror}",
                         source=folder) from None
    if not files:
        raise SmtbtError(f"--tree-dir {folder}: no .xml file in it" + (
            "" if recursive else " (subfolders are searched with DIR/**)"), source=folder)
    return [str(p) for p in files]


def registered_files(files: Iterable[str], folders: Iterable[str] = (),
                     exclude: str | None = None) -> tuple[tuple[str, str], ...]:
    """``(text, file name)`` of each file to register, in order: ``files`` first, then the
    tree files of each folder (:func:`folder_files`). A file named twice, or the same file as
    ``exclude`` (the tree's own file), is read once / not at all. An unreadable file is an
    error naming it."""
    seen: set[Path] = set()
    if exclude is not None:
        seen.add(_key(exclude))
    out: list[tuple[str, str]] = []
    names = list(files)
    for folder in folders:
        names.extend(folder_files(folder))
    for name in names:
        key = _key(name)
        if key in seen:
            continue
        seen.add(key)
        out.append((_read(name), name))
    return tuple(out)


def _key(name: str) -> Path:
    try:
        return Path(name).resolve()
    except (OSError, RuntimeError):
        return Path(name)


def _read(name: str) -> str:
    if "\x00" in name:
        raise SmtbtError("a tree file name contains a NUL byte")
    if name.lower().endswith(".toml"):
        raise SmtbtError(f"{name} is a mission (TOML), not a file of trees", source=name)
    try:
        data = Path(name).read_bytes()
    except OSError as e:
        raise SmtbtError(f"cannot read tree file: {e.strerror}", source=name) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SmtbtError(f"tree file is not UTF-8 text (byte {e.start})", source=name) from None
