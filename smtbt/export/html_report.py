"""``--report out.html``: one self-contained HTML file of a check, a comparison or a synthesis.

The page needs no network: CSS and JavaScript are inline (``report_template.html``), the tree is
an inline SVG drawn by Graphviz's ``dot -Tsvg`` when ``dot`` is on PATH, else a nested list;
either way every tree node is an element with the id ``<prefix>n<k>`` (``k``: the node's
preorder number, as in :mod:`.dot`), which the script highlights.

A counterexample is a timeline of events grouped by tick, the loop's start marked, stepped
through with buttons or the Left/Right keys. Each step shows the ticked node and the status
its event returned, the status of every leaf the tick has ticked (or halted) so far and the
inner nodes on their paths, the conditions and counters after the event (the Result's
:class:`~smtbt.verify.result.Step`),
and the failing part of the spec (:func:`smtbt.verify.why.why`) with its truth at that
position (:func:`smtbt.verify.lasso.truth`) and its witness positions marked in the timeline.
Nothing here re-derives the semantics: statuses come from the compiled system's transitions,
states from the lasso. An inner node's own return status is not part of a run (under
``btcpp`` a RetryUntilSuccessful returns RUNNING when its child fails, a Sequence has not
returned while it moves to its next child), so the page does not guess it: inner nodes are
only marked as ticked.

The builders (:func:`check_report`, :func:`compare_report`, :func:`synth_report`) return the
page's text and only read their arguments (no clock); :func:`write_report` writes the file.
"""

from __future__ import annotations

import html
import json
import re
import shutil
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from .. import logic as L
from ..errors import SmtbtError
from ..result_text import AGAIN, LOOP, count, reason_text, shown, tick_board, ticks
from ..system import HALTED, System
from ..tree import size as tree_size, to_text
from ..verify.lasso import truth
from ..verify.result import Lasso, Result
from ..verify.why import why
from .dot import STATUS_COLOURS, leaf_of, step_sources, step_status, tree_dot, tree_shapes

__all__ = ["check_report", "compare_report", "synth_report", "write_report", "check_target",
           "counterexample_data", "tree_markup"]

_e = html.escape


# -- the tree ----------------------------------------------------------------------------------
def tree_markup(system: System, prefix: str, use_dot: bool | None = None) -> str:
    """The tree as inline SVG (Graphviz) or, without ``dot``, as a nested list; node ``k`` is
    the element with id ``{prefix}n{k}``. ``use_dot=None``: SVG when ``dot`` is on PATH and
    works (a failing ``dot`` then gives the list, not an error)."""
    if use_dot is None:
        if shutil.which("dot") is None:
            return _tree_list(system, prefix)
        try:
            return _tree_svg(system, prefix)
        except SmtbtError:
            return _tree_list(system, prefix)
    return _tree_svg(system, prefix) if use_dot else _tree_list(system, prefix)


def _tree_svg(system: System, prefix: str) -> str:
    from .files import render_dot
    dot = tree_dot(system, "", ids=prefix)
    svg = render_dot(dot, "svg").decode("utf-8")
    svg = svg[svg.index("<svg"):]                # no XML declaration, no DOCTYPE (a URL)
    svg = re.sub(r"<!--.*?-->\n?", "", svg, flags=re.S)
    return '<div class="bt bt-svg">' + svg.strip() + "</div>"


def _tree_list(system: System, prefix: str) -> str:
    shapes = tree_shapes(system)
    kids: dict[int | None, list] = {}
    for s in shapes:
        kids.setdefault(s.parent, []).append(s)

    def item(s) -> str:
        label = "<br>".join(_e(line) for line in s.label.split("\n"))
        inner = f'<span class="node kind-{_e(s.kind)}" id="{prefix}n{s.id}">{label}</span>'
        if s.id in kids:
            inner += "<ul>" + "".join(item(k) for k in kids[s.id]) + "</ul>"
        return f"<li>{inner}</li>"

    return '<div class="bt bt-list"><ul>' + item(shapes[0]) + "</ul></div>"


# -- a counterexample --------------------------------------------------------------------------
def counterexample_data(system: System, lasso: Lasso, formula: L.Formula) -> dict[str, Any]:
    """What the page's script shows, per step of the lasso (positions from 1)."""
    shapes = tree_shapes(system)
    node_of_leaf = {s.leaf: s.id for s in shapes if s.leaf is not None}
    parent = {s.id: s.parent for s in shapes}
    steps = lasso.prefix + lasso.loop
    sources = step_sources(system, lasso)
    reason = why(formula, lasso)
    table = truth(lasso)
    witness = set(reason.positions) if reason else set()
    out: list[dict[str, Any]] = []
    ended = tick_board(system, lasso)   # the blackboard when each tick returned
    tick, done = 1, {}               # leaf statuses the current tick has produced so far
    path: set[int] = set()           # the inner nodes above the leaves ticked so far
    for i, step in enumerate(steps):
        pc = sources[i]
        status = step_status(system, pc, step)
        leaf = leaf_of(system, pc)
        node = node_of_leaf.get(leaf) if leaf is not None else None
        if node is not None:
            done[node] = status
            k = parent[node] if status != HALTED else None   # a halt ticks no ancestor
            while k is not None:
                path.add(k)
                k = parent[k]
        entry: dict[str, Any] = {
            "pos": i + 1, "tick": tick, "event": step.event, "status": status, "node": node,
            "leaf": system.locations[pc].name, "conditions": sorted(step.conditions),
            "counters": _board(system, step, ended.get(i)),
            "ends_tick": step.ends_tick, "loop": i >= len(lasso.prefix),
            "witness": i + 1 in witness, "statuses": {str(n): s for n, s in done.items()},
            "path": sorted(path)}
        if reason is not None:
            entry["conjunct_holds"] = table(reason.conjunct)[i]
            entry["sub_holds"] = table(reason.subformula)[i]
        out.append(entry)
        if step.ends_tick:
            tick, done, path = tick + 1, {}, set()
    return {"steps": out, "loop_start": len(lasso.prefix),
            "nodes": [s.id for s in shapes],
            "labels": {str(s.id): s.label.replace("\n", " ") for s in shapes},
            "why": reason.to_json() if reason else None}


def _board(system: System, step, values: tuple[int, ...] | None = None) -> dict[str, str]:
    """The blackboard after ``step`` (``values``: at its tick's end instead, where the event
    ended a tick: :func:`~smtbt.result_text.tick_board`), by the mission's variable names:
    the page shows no compiler counter (``RoundRobin[RecoveryActions]@31.idx``,
    ``GoThrough@4``), which no reader of the tree can act on (issue 20); ``--json`` of check
    keeps the run itself."""
    names = system.var_names
    counters = step.counters if values is None else values
    return {d.name: d.show(counters[names.index(d.name)])
            for d in system.mission.blackboard or ()}


def _timeline(lasso: Lasso, data: dict[str, Any]) -> str:
    steps = data["steps"]
    rows, i, last = [], 0, ""
    for label, group in ticks(lasso):
        if label == LOOP:
            rows.append('<li class="loop-mark">\u27f2 loop: from here on the run repeats '
                        'forever</li>')
            continue
        if label == AGAIN:
            rows.append(f'<li class="loop-mark">\u27f2 back to the loop\'s start: its first '
                        f'line ends {_e(last)}</li>')
            continue
        last = label.split(",")[0]
        buttons = []
        for _ in group:
            s = steps[i]
            cls = f"ev st-{s['status']}" + (" witness" if s["witness"] else "")
            buttons.append(f'<button type="button" class="{cls}" data-i="{i}" '
                           f'title="position {i + 1}">{i + 1}: {_e(s["event"])}</button>')
            i += 1
        rows.append(f'<li class="tick"><span class="tick-label">{_e(label)}</span> '
                    + " ".join(buttons) + "</li>")
    return '<ol class="timeline">' + "".join(rows) + "</ol>"


def _spec_markup(formula: L.Formula, reason: dict | None) -> str:
    """The spec's text with the failing conjunct and its failing part marked (when they read
    as parts of it)."""
    text = L.to_text(formula)
    if not reason:
        return f"<code>{_e(text)}</code>"
    sub, conj = reason["subformula"], reason["conjunct"]
    at = text.find(conj)
    if at < 0:
        return f"<code>{_e(text)}</code>"
    inner = conj.find(sub)
    conj_html = (_e(conj[:inner]) + f'<mark class="sub">{_e(sub)}</mark>'
                 + _e(conj[inner + len(sub):])) if inner >= 0 else _e(conj)
    return (f"<code>{_e(text[:at])}<mark class=\"conjunct\">{conj_html}</mark>"
            f"{_e(text[at + len(conj):])}</code>")


def _cex_section(k: int, title: str, system: System, lasso: Lasso, formula: L.Formula,
                 use_dot: bool | None) -> tuple[str, dict[str, Any]]:
    data = counterexample_data(system, lasso, formula)
    data["prefix"] = f"c{k}_"
    reason = data["why"]
    why_html = ""
    if reason:
        pos = (f"witness positions {', '.join(map(str, reason['positions']))} (framed red "
               f"in the timeline)" if reason["positions"] else
               "no witness position: what should happen never does")
        # the failing conjunct and part, each only where it is not already the text above
        # it (a long spec was printed four times: header, spec line, conjunct, part)
        conj, sub = reason["conjunct"], reason["subformula"]
        parts = ([f"failing conjunct <code>{_e(conj)}</code>"]
                 if conj != L.to_text(formula) else []) + \
            ([f"failing part <code>{_e(sub)}</code>"] if sub != conj else [])
        why_html = (f'<p class="why">why: {_e(reason["text"])}</p>'
                    f'<p>{", ".join(parts + [_e(pos)])}</p>')
    n, pre = len(lasso), len(lasso.prefix)
    body = f"""
<section class="cex" data-cex="{k}" id="cex{k}" tabindex="-1">
  <h2>{_e(title)}</h2>
  <p>{count(n, "event")}, {pre} before the loop; the loop starts at position {pre + 1}. Step with the
  buttons or the \u2190/\u2192 keys; after the last event the run goes back to the loop.</p>
  <p class="spec-line">spec: {_spec_markup(formula, reason)}</p>
  {why_html}
  <div class="controls">
    <button type="button" class="first">\u00ab first</button>
    <button type="button" class="prev">\u2190 prev</button>
    <button type="button" class="next">next \u2192</button>
    <button type="button" class="last">last \u00bb</button>
    <span class="where"></span>
  </div>
  <div class="cex-grid{' wide' if tree_size(system.tree) > 12 else ''}">
    <div class="tree-pane">{tree_markup(system, data["prefix"], use_dot)}</div>
    <div class="detail" data-position="" data-node="" data-status="">
      <table>
        <tr><th>position</th><td class="d-pos"></td></tr>
        <tr><th>tick</th><td class="d-tick"></td></tr>
        <tr><th>event</th><td class="d-event"></td></tr>
        <tr><th>ticked node</th><td class="d-node"></td></tr>
        <tr><th>status</th><td class="d-status"></td></tr>
        <tr><th>conditions after</th><td><ul class="d-conds"></ul></td></tr>
        <tr><th>blackboard after</th><td class="d-counters"></td></tr>
        <tr><th>spec here</th><td class="d-spec"></td></tr>
      </table>
    </div>
  </div>
  <h3>timeline</h3>
  {_timeline(lasso, data)}
</section>"""
    return body, data


# -- the page ----------------------------------------------------------------------------------
_VERDICT_CLASS = {"holds": "ok", "violated": "bad", "unknown": "unk"}


def _verdict(v: str) -> str:
    return f'<span class="verdict {_VERDICT_CLASS.get(v, "unk")}">{_e(v.upper())}</span>'


def _header_rows(describe: Mapping[str, object]) -> list[tuple[str, str]]:
    rows = [("mission", _e(str(describe["mission"]))),
            ("semantics", _e(str(describe["semantics"]))),
            ("tree", _fold(str(describe["tree"]), code=True)),
            ("spec", f"<code>{_e(str(describe['spec']))}</code>")]
    if describe.get("unmodelled"):
        kept = list(map(str, describe["unmodelled"]))  # type: ignore[arg-type]
        rows.append(("kept, not modelled", _fold(", ".join(kept), f"{len(kept)} attributes")))
    return rows


def _fold(text: str, summary: str | None = None, code: bool = False, limit: int = 160) -> str:
    """Short text as it is; long text (a nav2-sized tree) folded under its first words."""
    body = f"<code>{_e(text)}</code>" if code else _e(text)
    if len(text) <= limit:
        return body
    head = summary or text[:limit].rsplit(" ", 1)[0] + " \u2026"
    return f'<details><summary>{_e(head)}</summary>{body}</details>'



def _table(rows: list[tuple[str, str]], cls: str = "facts") -> str:
    return f'<table class="{cls}">' + "".join(f"<tr><th>{_e(k)}</th><td>{v}</td></tr>"
                                             for k, v in rows) + "</table>"


# an engine's statistics in words (the keys stay in check --json)
STAT_WORDS = {"states": "states of the tree", "automaton_states": "states of the spec's automaton",
              "product_states": "states checked against the spec",
              "variables": "solver variables", "clauses": "solver clauses"}


def _result_rows(r: Result) -> list[tuple[str, str]]:
    rows = [("verdict", _verdict(r.verdict.value)), ("engine", _e(r.engine)),
            ("how", _e(shown(r)))]           # the method's name and bound: check --json
    rows.append(("time", f"{r.seconds * 1000:.1f} ms"))
    stats = {k: v for k, v in r.stats.items() if isinstance(v, (int, float, str))}
    if stats:
        rows.append(("statistics", _e(", ".join(f"{v} {STAT_WORDS.get(k, k.replace('_', ' '))}"
                                                for k, v in stats.items()))))
    if r.reason:
        rows.append(("reason", _e(reason_text(r.reason))))
    return rows


_KEY = ('<p class="key">colours: ' + "".join(f'<span class="st-{s}">{s}</span>' for s in
                                            ("success", "failure", "running", "halted"))
        + " (the leaves' statuses in this tick); bold frame: an inner node ticked in this tick "
          "(its own return status is not part of the run); faded: not ticked yet in this tick; "
          "dark frame: the node ticked at this step; red frame in the timeline: a position "
          "that witnesses why the spec fails.</p>")


def _page(title: str, body: str, data: dict[str, Any]) -> str:
    template = resources.files(__package__).joinpath("report_template.html").read_text("utf-8")
    blob = json.dumps(data, sort_keys=True).replace("</", "<\\/").replace("<!--", "<\\!--")
    colours = "".join(f".st-{k}{{--st:{v}}}" for k, v in STATUS_COLOURS.items())
    values = {"TITLE": _e(title), "BODY": body, "DATA": blob, "COLOURS": colours,
              "KEY": _KEY if data["cexs"] else ""}
    return re.sub(r"\{\{([A-Z]+)\}\}", lambda m: values[m.group(1)], template)


def check_report(describe: Mapping[str, object], system: System, formula: L.Formula,
                 result: Result, use_dot: bool | None = None) -> str:
    """The page of ``smtbt check``: header, verdict, and the counterexample's timeline (or
    the tree, when there is none)."""
    parts = [f"<h1>smtbt check: {_e(str(describe['mission']))}</h1>",
             _table(_header_rows(describe) + _result_rows(result))]
    cexs = []
    if result.counterexample is not None:
        sec, d = _cex_section(0, f"counterexample ({result.engine})", system,
                              result.counterexample, formula, use_dot)
        parts.append(sec)
        cexs.append(d)
    else:
        parts.append('<section class="tree-only"><h2>the tree</h2>'
                     + tree_markup(system, "t_", use_dot) + "</section>")
    return _page(f"smtbt check {describe['mission']}", "\n".join(parts),
                 {"kind": "check", "cexs": cexs, "verdict": result.verdict.value})


def compare_report(describe: Mapping[str, object], system: System, formula: L.Formula,
                   results: Mapping[str, Result], use_dot: bool | None = None) -> str:
    """The page of ``smtbt compare``: both engines side by side, then their counterexamples
    (one section when they found the same run)."""
    names = list(results)
    head = "<tr><th></th>" + "".join(f"<th>{_e(n)}</th>" for n in names) + "</tr>"
    per = {n: dict(_result_rows(r)) for n, r in results.items()}
    keys = [k for k in ("verdict", "method", "bound", "time", "statistics", "reason")
            if any(k in p for p in per.values())]
    lens = "".join(f"<td>{r.length if r.length is not None else '-'}</td>"
                   for r in results.values())
    rows = "".join(f"<tr><th>{k}</th>" + "".join(f"<td>{per[n].get(k, '-')}</td>"
                                                 for n in names) + "</tr>" for k in keys)
    side = (f'<table class="side-by-side">{head}{rows}<tr><th>cex length</th>{lens}</tr>'
            f"</table>")
    parts = [f"<h1>smtbt compare: {_e(str(describe['mission']))}</h1>",
             _table(_header_rows(describe)), side]
    cexs: list[dict[str, Any]] = []
    seen: dict[Lasso, list[str]] = {}
    for n, r in results.items():
        if r.counterexample is not None:
            seen.setdefault(r.counterexample, []).append(n)
    for lasso, engines in seen.items():
        sec, d = _cex_section(len(cexs), f"counterexample ({' and '.join(engines)})", system,
                              lasso, formula, use_dot)
        parts.append(sec)
        cexs.append(d)
    if not cexs:
        parts.append('<section class="tree-only"><h2>the tree</h2>'
                     + tree_markup(system, "t_", use_dot) + "</section>")
    return _page(f"smtbt compare {describe['mission']}", "\n".join(parts),
                 {"kind": "compare", "cexs": cexs,
                  "verdicts": {n: r.verdict.value for n, r in results.items()}})


def synth_report(mission_name: str, semantics: str, spec: L.Formula, result: Any,
                 system: System | None = None, use_dot: bool | None = None) -> str:
    """The page of ``smtbt synth``: the answer (drawn when ``system``, its compiled system, is
    given), the search statistics and a plot of the best value over time.

    ``result`` is a :class:`smtbt.search.synthesis.SynthResult`."""
    from .report_plot import best_value_plot
    st = result.stats
    answer = to_text(result.tree) if result.tree is not None else None
    rows = [("mission", _e(mission_name)), ("semantics", _e(semantics)),
            ("spec", f"<code>{_e(L.to_text(spec))}</code>"),
            ("verdict", _verdict("holds") + " a tree was found" if result.found
             else _verdict("unknown") + f" no tree found ({_e(result.reason)})"),
            ("answer", f"<code>{_e(answer)}</code>" if answer else "-"),
            ("best candidate", f"<code>{_e(to_text(result.best))}</code>"
             if result.best is not None else "-"),
            ("re-verified", _e(", ".join(f"{k} {v}" for k, v in result.reverified.items())
                               or "no")),
            ("time", f"{result.seconds:.3f} s (search {result.search_seconds:.3f} s, "
                     f"re-verification {result.reverify_seconds:.3f} s)"),
            ("candidates", str(st.generated)), ("sent to the verifier", str(st.verified)),
            ("verifier calls", f"{st.calls} ({st.verifier_seconds:.3f} s)"),
            ("ruled out", f"{st.pruned_determined} violating, {st.pruned_refuted} refuted, "
                          f"{st.pruned_structure} by shape; {st.cache_hits} seen before"),
            ("space", _e(f"at most {count(result.bound.get('max_leaves'), 'leaf', 'leaves')}, "
                         f"{result.grammar}"))]
    parts = [f"<h1>smtbt synth: {_e(mission_name)}</h1>",
             '<section class="synth">' + _table(rows, "facts synth-stats") + "</section>",
             '<section class="plot"><h2>best value over time</h2>'
             + best_value_plot(result.history, result.search_seconds) + "</section>"]
    if system is not None:
        parts.append('<section class="tree-only"><h2>the answer</h2>'
                     + tree_markup(system, "t_", use_dot) + "</section>")
    return _page(f"smtbt synth {mission_name}", "\n".join(parts),
                 {"kind": "synth", "cexs": [], "found": result.found,
                  "history": [[t, v] for t, v in result.history]})


def check_target(path: str | Path) -> None:
    """Refuse, before a long run, a report path that cannot be written (a directory, or in a
    directory that does not exist)."""
    p = Path(path)
    if p.is_dir():
        raise SmtbtError(f"cannot write {str(path)!r}: it is a directory")
    if not p.parent.is_dir():
        raise SmtbtError(f"cannot write {str(path)!r}: no directory {str(p.parent)!r}")


def write_report(path: str | Path, text: str) -> None:
    """Write the page; an unwritable path is one clear error."""
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as e:
        raise SmtbtError(f"cannot write {str(path)!r}: {e.strerror}") from None
