"""The share of public projects' BT.CPP trees (tests/corpus/public) that ``smtbt init`` +
``smtbt check`` decide with no hand-written mission, by project (issues 20 and 23).

For each XML file under tests/corpus/public/<owner>__<repo>/ (SOURCES.md lists where each
came from):

* the tree: ``main_tree_to_execute``, else the file's only ``<BehaviorTree>``, else its first
  one (``--tree ID``: the application names the tree it creates);
* ``--tree-dir`` the file's own folder when the tree calls a ``<SubTree ID>`` that the file
  does not define (the project registers that folder as its tree library);
* **init** writes a mission (``smtbt init FILE [--tree ID] [--tree-dir D] -o M``), then
  **check** runs ``smtbt check M --bt @FILE [--tree ID] [--tree-dir D] --time-limit SEC`` on
  its default spec, each file in a forked child killed after SEC + 15 s (``limit``).
* **BT.CPP-loadable** (no plugin is built, so it is decided): BehaviorTree.CPP 4.8.2's own
  XML parser (``behaviortreepy``, tinyxml2) reads the file; every node the tree (and the
  SubTrees it calls, found in its folder) uses is a BT.CPP built-in (BT.CPP itself is asked),
  a node the project's public sources register (NODES.json: the IDs that appear quoted, as a
  class name or as a registration macro's argument in its C++/Python/YAML) or a nav2
  behavior-tree node (nav2's registrations, NODES.json too); and BT.CPP then builds the tree
  with each project node replaced by a built-in stand-in of its shape (its ports, structure
  and SubTree IDs checked). A project whose node plugins are not public (MoveIt Pro's core
  behaviours) is ``n/a``. ``--table`` recomputes this column (it does not depend on smtbt).

Outcomes: ``verdict`` (HOLDS / VIOLATED), ``unknown`` (exit 4: a limit inside smtbt),
``limit`` (killed by the hard limit), ``refused`` (exit 2 from init or check: one located
line; its reason is normalised for the top-reasons list).

Usage: ``python scripts/corpus_share.py [--smtbt DIR] [--time-limit SEC] [--json OUT]``;
``python scripts/corpus_share.py --table BEFORE.json AFTER.json`` prints the combined table.
``--smtbt DIR`` imports smtbt from another checkout (the "before" commit).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import multiprocessing as mp
import os
import re
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PUBLIC = ROOT / "tests" / "corpus" / "public"
CLOSED = {"PickNikRobotics__moveit_pro_example_ws"}   # core behaviours not public

_TAG = re.compile(r"<([A-Za-z_][\w:.-]*)((?:\s[^>]*?)?)/?>", re.S)
_NOT_NODES = {"root", "BehaviorTree", "TreeNodesModel", "include", "input_port",
              "output_port", "inout_port", "description", "MetadataFields", "Metadata"}


def tree_ids(text: str) -> list[str]:
    return re.findall(r'<BehaviorTree\b[^>]*?\bID\s*=\s*"([^"]*)"', text, re.S)


def main_tree(text: str) -> str | None:
    m = re.search(r'main_tree_to_execute\s*=\s*"([^"]*)"', text)
    if m and m.group(1) in tree_ids(text):
        return m.group(1)
    ids = tree_ids(text)
    return ids[0] if ids else None


def nodes_and_subtrees(text: str) -> tuple[set[str], set[str]]:
    """The node IDs and the SubTree IDs a document uses (its TreeNodesModel left out)."""
    text = re.sub(r"<!--.*?-->", "", text, flags=re.S)
    text = re.sub(r"<TreeNodesModel\b.*?</TreeNodesModel>", "", text, flags=re.S)
    nodes, subs = set(), set()
    for m in _TAG.finditer(text):
        tag, attrs = m.group(1), m.group(2)
        ident = re.search(r'\bID\s*=\s*"([^"]*)"', attrs)
        if tag in _NOT_NODES:
            continue
        if tag == "SubTree" or (tag == "SubTreePlus"):
            if ident:
                subs.add(ident.group(1))
        elif tag in ("Action", "Condition", "Decorator", "Control"):
            if ident:
                nodes.add(ident.group(1))
        else:
            nodes.add(tag)
    return nodes, subs


def folder_library(folder: Path) -> dict[str, Path]:
    """Tree ID -> file, for the XML files directly in ``folder`` (as --tree-dir reads it)."""
    lib: dict[str, Path] = {}
    for p in sorted(folder.glob("*.xml")):
        for ident in tree_ids(p.read_text(errors="replace")):
            lib.setdefault(ident, p)
    return lib


_BUILTIN: dict[str, bool] = {}


def btcpp_builtin(name: str) -> bool:
    """Whether BT.CPP 4.8.2 knows ``name`` with nothing registered: its XML check says
    'Node not recognized' otherwise."""
    if name not in _BUILTIN:
        import behaviortreepy as bt
        xml = (f'<root BTCPP_format="4"><BehaviorTree ID="T"><{name}/></BehaviorTree></root>')
        try:
            bt.BehaviorTreeFactory().register_behavior_tree_from_text(xml)
            _BUILTIN[name] = True
        except Exception as e:   # noqa: BLE001 - BT.CPP's refusal, whatever its type
            _BUILTIN[name] = "not recognized" not in str(e)
    return _BUILTIN[name]


def tinyxml_reads(text: str) -> bool:
    import behaviortreepy as bt
    try:
        bt.BehaviorTreeFactory().register_behavior_tree_from_text(text)
    except Exception as e:   # noqa: BLE001
        return "Error parsing the XML" not in str(e)
    return True


def loadable(path: Path, project: str, registered: set[str]) -> tuple[str, str]:
    """('yes' | 'no' | 'n/a', why) by the rule of the module docstring, in a forked child
    (BT.CPP prints its format warnings on the process's own stdout, and may abort)."""
    return _forked(_loadable, path, project, registered)


def _loadable(path: Path, project: str, registered: set[str]) -> tuple[str, str]:
    text = path.read_text(errors="replace")
    if not tinyxml_reads(text):
        return "no", "tinyxml2 cannot parse the file"
    if project in CLOSED:
        return "n/a", "plugins not public"
    lib = folder_library(path.parent)
    seen, todo, missing = set(), [path], []
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        nodes, subs = nodes_and_subtrees(p.read_text(errors="replace"))
        missing += [n for n in sorted(nodes) if n not in registered and not btcpp_builtin(n)]
        for s in subs:
            if s in lib:
                todo.append(lib[s])
            else:
                missing.append(f"SubTree {s}")
    if missing:
        return "no", "not registered: " + ", ".join(sorted(set(missing))[:4])
    return stand_in_loads(path, lib, seen)


def _forked(fn, *args) -> tuple[str, str]:
    """``fn(*args)`` in a forked child: BT.CPP may abort the process (an exception thrown
    through the bindings, e.g. by a Script whose blackboard entry the application would
    set before creating the tree); that counts as loadable, said so."""
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    def run() -> None:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        child.send(fn(*args))

    proc = ctx.Process(target=run)
    proc.start()
    child.close()
    try:
        got = parent.recv() if parent.poll(60) else ("yes", "the stand-in check timed out")
    except EOFError:
        got = ("yes", "the stand-in check aborted inside BT.CPP (a script needs a blackboard "
                      "entry that the application sets)")
    proc.kill()
    proc.join()
    return got


def _stand_in(elem) -> None:
    """Replace, in place, every node BT.CPP does not know by a built-in of the same shape
    (leaf: AlwaysSuccess, one child: Inverter, more: Sequence), without its attributes."""
    for child in list(elem):
        _stand_in(child)
    tag = elem.tag
    if tag in _NOT_NODES or tag == "SubTree" or not isinstance(tag, str):
        return
    name = elem.get("ID") if tag in ("Action", "Condition", "Decorator", "Control") else tag
    if name is None or btcpp_builtin(name):
        return
    kept = {k: v for k, v in elem.attrib.items() if k == "name"}
    elem.attrib.clear()
    elem.attrib.update(kept)
    elem.tag = ("AlwaysSuccess", "Inverter")[len(elem)] if len(elem) < 2 else "Sequence"


def stand_in_loads(path: Path, lib: dict[str, Path], files: set[Path]) -> tuple[str, str]:
    """BT.CPP 4.8.2 itself builds the tree (and the SubTrees it calls from its folder) with
    each project node replaced by a built-in stand-in of its shape: this checks the built-in
    nodes' ports and attributes, the structure and the SubTree resolution that the name rule
    cannot. A file expat cannot read (tinyxml2 can) keeps the name rule's 'yes'."""
    import xml.etree.ElementTree as StdET

    import behaviortreepy as bt
    factory = bt.BehaviorTreeFactory()
    texts = []
    for p in sorted(files):
        try:
            root = StdET.fromstring(p.read_bytes())
        except StdET.ParseError:
            return "yes", "by the name rule (expat cannot read the file for the stand-in check)"
        for model in root.findall("TreeNodesModel"):
            root.remove(model)
        for inc in root.findall("include"):
            root.remove(inc)
        _stand_in(root)
        texts.append(StdET.tostring(root, encoding="unicode"))
    try:
        for text in texts:
            factory.register_behavior_tree_from_text(text)
        factory.create_tree(main_tree(path.read_text(errors="replace")) or "")
    except Exception as e:   # noqa: BLE001 - BT.CPP's refusal, whatever its type
        return "no", "BT.CPP: " + str(e).splitlines()[0][:160]
    return "yes", ""


def _run(main, *argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(argv))
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 2
    return code, out.getvalue(), err.getvalue()


def _child(path: str, args: list[str], limit: float, work: str, conn) -> None:
    try:
        _measure_child(path, args, limit, work, conn)
    except BaseException as e:  # noqa: BLE001 - a traceback is an outcome to count
        conn.send(("crash", f"{type(e).__name__}: {e}"[:300]))


def _measure_child(path: str, args: list[str], limit: float, work: str, conn) -> None:
    from smtbt.cli import main
    mission = str(Path(work) / "m.toml")
    code, _, err = _run(main, "init", path, "-o", mission, "--force", *args)
    if code != 0:
        conn.send(("refused", "init: " + (err.strip().splitlines() or ["?"])[-1]))
        return
    code, out, err = _run(main, "check", mission, "--bt", f"@{path}", *args,
                          "--time-limit", str(limit))
    if code in (0, 1):
        line = next((ln for ln in out.splitlines() if "HOLDS" in ln or "VIOLATED" in ln), "")
        conn.send(("verdict", line.strip()))
    elif code == 4:
        conn.send(("unknown", (err.strip() or out.strip()).splitlines()[-1:]))
    else:
        conn.send(("refused", "check: " + (err.strip().splitlines() or ["?"])[-1]))


def measure(path: Path, limit: float, hard: float) -> tuple[str, str, float]:
    text = path.read_text(errors="replace")
    args: list[str] = []
    ident = main_tree(text)
    if ident and not re.search(r'main_tree_to_execute\s*=\s*"' + re.escape(ident), text):
        if len(tree_ids(text)) > 1:
            args += ["--tree", ident]
    _, subs = nodes_and_subtrees(text)
    if subs - set(tree_ids(text)):
        args += ["--tree-dir", str(path.parent)]
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as work:
        proc = ctx.Process(target=_child, args=(str(path), args, limit, work, child))
        proc.start()
        child.close()       # so that a child that dies without an answer reads as EOF
        try:
            got = parent.recv() if parent.poll(hard) else ("limit", f"killed after {hard:.0f} s")
        except EOFError:
            got = ("crash", f"the child died (exit {proc.join(1) or proc.exitcode})")
        proc.kill()
        proc.join()
    outcome, why = got
    return outcome, str(why), time.monotonic() - t0


def reason(why: str) -> str:
    """A refusal's message with names, numbers and places taken out, for counting."""
    why = re.sub(r"^(init|check): ", "", why)
    why = re.sub(r"^smtbt: error: ", "", why)
    why = re.sub(r"^\S+?:\d+:\d+: ", "", why)          # file:line:col
    why = re.sub(r"<(/?[\w:.-]+)[^>]*>", r"<\1>", why)              # a tag, not its attributes
    why = re.sub(r"(?<![\w<])/\S+", "FILE", why)
    why = re.sub(r"'[^']*'|\"[^\"]*\"|`[^`]*`", "…", why)
    why = re.sub(r"\d+", "N", why)
    return why.split(";")[0].split(" (")[0].strip()[:90]


def collect(limit: float, hard: float, verbose: bool, only: str | None = None) -> list[dict]:
    nodes = json.loads((PUBLIC / "NODES.json").read_text())
    nav2 = set(nodes.get("ros-navigation/navigation2", []))
    rows = []
    for project in sorted(p for p in PUBLIC.iterdir() if p.is_dir()):
        if only and only not in project.name:
            continue
        repo = project.name.replace("__", "/", 1)
        registered = set(nodes.get(repo, [])) | nav2
        for path in sorted(project.rglob("*.xml")):
            if "<BehaviorTree" not in path.read_text(errors="replace"):
                continue
            load, lwhy = loadable(path, project.name, registered)
            outcome, why, secs = measure(path, limit, hard)
            row = {"project": project.name, "file": path.relative_to(PUBLIC).as_posix(),
                   "loadable": load, "load_why": lwhy, "outcome": outcome, "why": why,
                   "seconds": round(secs, 2)}
            rows.append(row)
            if verbose:
                print(f"{row['file']}: {load} {outcome} {secs:.1f}s {why[:150]}", flush=True)
    return rows


def relabel(rows: list[dict]) -> None:
    nodes = json.loads((PUBLIC / "NODES.json").read_text())
    nav2 = set(nodes.get("ros-navigation/navigation2", []))
    for r in rows:
        registered = set(nodes.get(r["project"].replace("__", "/", 1), [])) | nav2
        r["loadable"], r["load_why"] = loadable(PUBLIC / r["file"], r["project"], registered)


def table(runs: list[tuple[str, list[dict]]]) -> str:
    """One row per project: trees, loadable, then per run verdict / refused / limit."""
    head = "| project | trees | BT.CPP-loadable |"
    sep = "|---|---|---|"
    for name, _ in runs:
        head += f" {name}: verdict | {name}: refused | {name}: limit reached |"
        sep += "---|---|---|"
    lines = [head, sep]
    projects = sorted({r["project"] for _, rows in runs for r in rows}, key=str.lower)
    for proj in projects + ["all"]:
        base = [r for r in runs[0][1] if proj in ("all", r["project"])]
        load = Counter(r["loadable"] for r in base)
        ld = f"{load['yes']}" + (f" (+{load['n/a']} n/a)" if load["n/a"] else "")
        line = f"| {proj.replace('__', '/')} | {len(base)} | {ld} |"
        for _, rows in runs:
            sel = [r for r in rows if proj in ("all", r["project"])]
            c = Counter(r["outcome"] for r in sel)
            pct = (lambda k: f"{k} ({100 * k / len(sel):.0f}%)") if sel else str
            line += (f" {pct(c['verdict'])} | {pct(c['refused'] + c['crash'])} "
                     f"| {c['limit'] + c['unknown']} |")
        lines.append(line)
    for name, rows in runs:
        sel = [r for r in rows if r["loadable"] == "yes"]
        v = sum(r["outcome"] == "verdict" for r in sel)
        lines.append(f"\n{name}: of the {len(sel)} BT.CPP-loadable trees, {v} get a verdict.")
    for name, rows in runs:
        lines.append(f"\nTop refusal reasons, {name}:\n")
        for why, n in Counter(reason(r["why"]) for r in rows
                              if r["outcome"] in ("refused", "crash")).most_common(12):
            lines.append(f"- {n} × {why}")
    return "\n".join(lines)


def main_(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--smtbt", type=Path, default=ROOT, help="checkout to import smtbt from")
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--json", type=Path, help="write the rows here")
    ap.add_argument("--table", type=Path, nargs="+", help="print the table of saved runs")
    ap.add_argument("--only", help="only the projects whose folder name contains this")
    ap.add_argument("--verbose", action="store_true", help="one line per file")
    args = ap.parse_args(argv)
    if args.table:   # the loadable column is recomputed: it does not depend on smtbt
        runs = [(p.stem, json.loads(p.read_text())) for p in args.table]
        relabel([r for _, rows in runs for r in rows])
        print(table(runs))
        return
    sys.path.insert(0, str(args.smtbt.resolve()))
    import smtbt  # noqa: F401  (imported once, before the children fork)
    import smtbt.cli  # noqa: F401
    print(f"smtbt from {Path(smtbt.__file__).parent}", file=sys.stderr)
    rows = collect(args.time_limit, args.time_limit + 15, args.verbose, args.only)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    print(table([("run", rows)]))


if __name__ == "__main__":
    main_()
