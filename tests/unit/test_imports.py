"""The package's import graph, read with ``ast`` (function-level imports included): no circle
between modules, no arrow from a layer up to a higher one, and no private name taken from
another module. The layers are the ones ``docs/architecture.md`` draws; a test keeps the two
lists the same.

A circle or an upward arrow is what makes a change in one place break a far one (and a lazy
import inside a function is still a circle); a private name imported elsewhere is an API that
nobody declared.
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "smtbt"

# Lowest first. A unit is a top-level module or subpackage of smtbt; a module may import from
# its own unit and from units of lower layers only.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("smtbt", "collector", "errors", "memo", "resources", "tree"),
    ("limits",),
    ("logic", "nodes", "script", "semantics"),
    ("mission", "ltl"),
    ("syntax", "system"),
    ("spec", "compiler", "explore", "mission_tables"),
    ("mission_loader", "verify", "init_blackboard"),
    ("init_leaves",),
    ("runs", "result_text", "init_mission"),
    ("export", "lint"),
    ("search",),
    ("repair",),
    ("commands",),
    ("cli",),
)


def _modules() -> dict[str, tuple[Path, bool]]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        is_package = parts[-1] == "__init__"
        if is_package:
            parts = parts[:-1]
        out[".".join(parts)] = (path, is_package)
    return out


def _imports(name: str, path: Path, is_package: bool, modules) -> list[tuple[str, str]]:
    """(target module, imported name) for every import of an smtbt module in ``path``."""
    package = name if is_package else name.rsplit(".", 1)[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text("utf-8"), str(path))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == "smtbt" or target.startswith("smtbt."):
                for alias in node.names:
                    sub = f"{target}.{alias.name}"
                    found.append((sub if sub in modules else target, alias.name))
        elif isinstance(node, ast.Import):
            found += [(a.name, "") for a in node.names if a.name.split(".")[0] == "smtbt"]
    return found


def _graph() -> tuple[nx.DiGraph, list[tuple[str, str, str]]]:
    modules = _modules()
    graph, private = nx.DiGraph(), []
    for name, (path, is_package) in modules.items():
        graph.add_node(name)
        for target, imported in _imports(name, path, is_package, modules):
            assert target in modules, f"{name} imports {target}, which is not a module of smtbt"
            if target != name:
                graph.add_edge(name, target)
            if imported.startswith("_") and not imported.startswith("__"):
                private.append((name, target, imported))
    return graph, private


def _unit(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "smtbt"


def _rank() -> dict[str, int]:
    return {unit: i for i, layer in enumerate(LAYERS) for unit in layer}


def test_the_layers_name_every_unit_once():
    units = [u for layer in LAYERS for u in layer]
    assert len(units) == len(set(units))
    present = {_unit(m) for m in _modules()}
    assert present == set(units), (present - set(units), set(units) - present)


def test_no_circle_between_modules():
    graph, _ = _graph()
    cycle = next(nx.simple_cycles(graph), None)
    assert cycle is None, "import circle: " + " -> ".join(cycle + cycle[:1])


def test_no_arrow_up_the_layers():
    graph, _ = _graph()
    rank = _rank()
    up = [(a, b) for a, b in graph.edges() if rank[_unit(a)] < rank[_unit(b)]]
    same = [(a, b) for a, b in graph.edges()
            if _unit(a) != _unit(b) and rank[_unit(a)] == rank[_unit(b)]]
    assert not up, f"imports up the layers of docs/architecture.md: {up}"
    assert not same, f"imports between two units of one layer: {same}"


def test_no_private_name_crosses_modules():
    _, private = _graph()
    assert not private, f"private names imported from another module: {private}"


def test_architecture_page_draws_these_layers():
    """docs/architecture.md lists the layers, highest first, one numbered line each."""
    text = (ROOT / "docs" / "architecture.md").read_text("utf-8")
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    drawn = [tuple(re.findall(r"`smtbt(?:\.(\w+))?`", line))
             for line in section.splitlines() if re.match(r"\d+\. ", line)]
    drawn = [tuple(u or "smtbt" for u in layer) for layer in drawn]
    assert tuple(reversed(drawn)) == LAYERS


def test_the_checker_sees_circles_arrows_and_private_names(tmp_path, monkeypatch):
    """The reader itself: a relative import, a lazy one inside a function, a private name."""
    pkg = tmp_path / "smtbt"
    (pkg / "verify").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "tree.py").write_text("def f():\n    from .verify.engine import _step\n")
    (pkg / "verify" / "__init__.py").write_text("")
    (pkg / "verify" / "engine.py").write_text("from ..tree import f\n_step = 1\n")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", pkg)
    graph, private = _graph()
    assert {("smtbt.tree", "smtbt.verify.engine"), ("smtbt.verify.engine", "smtbt.tree")} \
        <= set(graph.edges())
    assert next(nx.simple_cycles(graph), None) is not None
    assert private == [("smtbt.tree", "smtbt.verify.engine", "_step")]
