"""The share of the corpus's BT.CPP trees for which ``smtbt init`` + ``smtbt check`` gives a
verdict, with no hand-written mission, against the share that BehaviorTree.CPP itself loads.

For each XML file under tests/corpus/real, tests/corpus/nav2 and tests/corpus/lint:

* **BT.CPP loads**: BehaviorTree.CPP 4.8.2 (PyPI ``behaviortreepy``) builds the tree from the
  file alone, with every leaf of the skeleton registered (its actions as simple actions, its
  conditions as simple conditions, their port attributes stripped: the bindings cannot
  declare ports) and, for a file of several trees without
  ``main_tree_to_execute``, the ID its example's C++ passes to ``createTree`` (INDEX.toml's
  ``main``). nav2's control and decorator nodes are nav2 plugins, which bare BT.CPP lacks:
  its shipped trees are counted as loading (nav2 runs them).
* **init** writes a mission (``smtbt init FILE [--tree ID] [--include F ...] -o M``), then
  **check** runs ``smtbt check M --bt @FILE [--tree ID] [--include F ...] --time-limit SEC``
  (default engine; ``--include``: the other documents INDEX.toml's ``also`` lists, which the
  example's C++ registers first, and BT.CPP registers them too) on its default
  spec: a verdict (HOLDS / VIOLATED), UNKNOWN, or a one-line located refusal (exit 2: what
  smtbt does not model, or a file BT.CPP refuses too).

Usage: ``python scripts/init_share.py [--time-limit SEC] [--engine NAME] [--verbose]``
"""

from __future__ import annotations

import argparse
import contextlib
import io
import re
import shutil
import sys
import tempfile
import tomllib
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus"
sys.path.insert(0, str(ROOT))

from smtbt.cli import main  # noqa: E402
from smtbt.mission_loader import load_mission  # noqa: E402

INDEX = {e["xml"]: e for e in tomllib.loads((CORPUS / "real" / "INDEX.toml").read_text())["tree"]}
FOLDERS = ("real", "nav2", "lint")


def tree_id(path: Path) -> tuple[str, ...]:
    text = path.read_text()
    if text.count("<BehaviorTree") < 2 or "main_tree_to_execute" in text:
        return ()
    return ("--tree", INDEX[path.relative_to(CORPUS / "real").as_posix()]["main"])


def includes(path: Path) -> tuple[str, ...]:
    """``--include F`` for each other document the example's C++ registers first (INDEX.toml's
    ``also``: t07_a, t14_b)."""
    try:
        rel = path.relative_to(CORPUS / "real").as_posix()
    except ValueError:
        return ()
    out: tuple[str, ...] = ()
    for other in INDEX.get(rel, {}).get("also", []):
        out += ("--include", str(CORPUS / "real" / other))
    return out


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(argv))
    return code, out.getvalue(), err.getvalue()


_KEEP = re.compile(r'\s(?:name|ID)\s*=\s*"[^"]*"')


def strip_leaf_ports(text: str, leaves: set[str]) -> str:
    """The XML with the port attributes of the mission's leaves removed (the bindings cannot
    declare a Python leaf's ports; tests/corpus/real/README.md does the same)."""
    def tag(m: re.Match) -> str:
        name = m.group(1)
        if name in ("Action", "Condition"):
            ident = re.search(r'\sID\s*=\s*"([^"]*)"', m.group(2))
            name = ident.group(1) if ident else name
        if name not in leaves:
            return m.group(0)
        return f"<{m.group(1)}{''.join(_KEEP.findall(m.group(2)))}{m.group(3)}>"
    return re.sub(r"<([A-Za-z_][\w.-]*)((?:\s[^>]*?)?)(/?)>", tag, text)


def btcpp_loads(path: Path, mission_path: Path | None, tree: tuple[str, ...],
                also: tuple[str, ...] = ()) -> bool:
    import behaviortreepy as bt
    factory = bt.BehaviorTreeFactory()
    text = path.read_text()
    leaves: set[str] = set()
    if mission_path is not None:
        m = load_mission(mission_path)
        for a in m.actions:
            factory.register_simple_action(a.name, lambda node: bt.NodeStatus.SUCCESS)
        for c in m.conditions:
            factory.register_simple_condition(c, lambda node: bt.NodeStatus.SUCCESS)
        leaves = {a.name for a in m.actions} | set(m.conditions)
    try:
        with tempfile.TemporaryDirectory() as tmp:   # a copy, so that <include> paths resolve
            copy = Path(tmp) / "d"
            shutil.copytree(path.parent, copy)
            for other in copy.rglob("*.xml"):
                other.write_text(strip_leaf_ports(other.read_text(), leaves))
            others = [Path(a) for a in also[1::2]]        # registered before the tree
            if tree or others:  # (the bindings' _from_file takes no str; includes: the cwd)
                with contextlib.chdir(copy):
                    for other in others:
                        factory.register_behavior_tree_from_text((copy / other.name).read_text())
                    factory.register_behavior_tree_from_text((copy / path.name).read_text())
                    factory.create_tree(tree[1] if tree else _only_tree(path))
            else:
                factory.create_tree_from_file(str(copy / path.name))
    except Exception:                       # BT.CPP's own refusal, whatever its type
        return False
    return True


def _only_tree(path: Path) -> str:
    m = re.search(r'<BehaviorTree\s+ID\s*=\s*"([^"]*)"', path.read_text())
    return m.group(1) if m else "BehaviorTree_0"


def measure(path: Path, folder: str, time_limit: float, engine: str,
            work: Path) -> dict[str, object]:
    tree = tree_id(path) + includes(path)
    mission = work / (path.stem + ".toml")
    code, _, err = run("init", str(path), "-o", str(mission), "--force", *tree)
    wrote = code == 0
    loads = True if folder == "nav2" else btcpp_loads(path, mission if wrote else None,
                                                      tree_id(path), includes(path))
    row: dict[str, object] = {"file": path.relative_to(CORPUS).as_posix(), "folder": folder,
                              "loads": loads, "init": wrote, "outcome": "init refused",
                              "why": err.strip().splitlines()[-1] if not wrote else ""}
    if not wrote:
        return row
    code, out, err = run("check", str(mission), "--bt", f"@{path}", *tree, "--time-limit",
                         str(time_limit), "--engine", engine)
    row["outcome"] = {0: "verdict", 1: "verdict", 4: "unknown"}.get(code, "refused")
    row["why"] = (next((ln for ln in out.splitlines() if ln.startswith("verdict:")), "")
                  if code in (0, 1, 4) else err.strip())
    return row


def kind_agreement() -> tuple[int, list[str]]:
    """How many leaves of tests/corpus/real get the kind their hand-written mission (INDEX.toml)
    gives them, and the others (leaf, guessed kind, why)."""
    from smtbt.errors import SmtbtError
    from smtbt.init_mission import infer_leaves
    agree, other = 0, []
    for rel, entry in INDEX.items():
        path = CORPUS / "real" / rel
        tid = tree_id(path)
        try:
            _, leaves = infer_leaves(path.read_text(), str(path), tid[1] if tid else None)
        except SmtbtError:
            continue
        m = load_mission(CORPUS / "real" / entry["mission"])
        for g in leaves:
            truth = ("action" if m.is_action(g.name) else
                     "condition" if m.is_condition(g.name) else None)
            if truth == g.kind:
                agree += 1
            elif truth is not None:
                other.append(f"{rel}: {g.name} guessed {g.kind} ({g.why}), the mission says "
                             f"{truth}")
    return agree, other


def main_(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--engine", default="auto")
    ap.add_argument("--verbose", action="store_true", help="one line per file")
    args = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for folder in FOLDERS:
            for path in sorted((CORPUS / folder).rglob("*.xml")):
                rows.append(measure(path, folder, args.time_limit, args.engine, Path(tmp)))
    if args.verbose:
        for r in rows:
            print(f"{r['file']}: loads={r['loads']} {r['outcome']}: {str(r['why'])[:160]}")
        print()
    print("| corpus | trees | BT.CPP loads | init writes a mission | check gives a verdict "
          "| unknown | refused, located |")
    print("|---|---|---|---|---|---|---|")
    total: Counter = Counter()
    for folder in FOLDERS + ("all",):
        sel = [r for r in rows if folder in ("all", r["folder"])]
        loaded = [r for r in sel if r["loads"]]
        c = Counter(r["outcome"] for r in loaded)
        n = len(loaded)
        pct = (lambda k: f"{k} ({100 * k / n:.0f}%)") if n else str
        print(f"| {folder} | {len(sel)} | {len(loaded)} | {pct(sum(r['init'] for r in loaded))} "
              f"| {pct(c['verdict'])} | {pct(c['unknown'])} "
              f"| {pct(c['refused'] + c['init refused'])} |")
        total += c
    print()
    print("Columns after 'BT.CPP loads' count the trees BT.CPP loads; refused: one located line "
          "(exit 2) naming what smtbt does not model.")
    agree, other = kind_agreement()
    print(f"\nLeaf kinds: {agree} of {agree + len(other)} leaves of tests/corpus/real get the kind "
          f"their hand-written mission gives them.")
    for line in other if args.verbose else ():
        print(f"  {line}")


if __name__ == "__main__":
    main_()
