"""What ``smtbt repair`` prints: the edit script, the repaired tree, verdicts, counters."""

from __future__ import annotations

from typing import Any

from ..tree import Tree, to_text
from .edits import apply, describe
from .search import Outcome

WHY = {"exhausted": "every script of at most {k} edits was tried",
       "time": "time limit reached", "limit": "candidate limit reached (--max-candidates)",
       "interrupted": "interrupted"}


def script_steps(out: Outcome) -> list[tuple[Any, Tree]]:
    """(edit, the tree it applies to) for each edit of the script, in order."""
    steps, t = [], out.original
    for e in out.script:
        steps.append((e, t))
        t = apply(t, e)
    return steps


def outcome_json(out: Outcome, inputs, verdicts: dict[str, str], diff: str | None,
                 max_edits: int) -> dict[str, Any]:
    src = inputs.tree_source
    d: dict[str, Any] = {
        "status": out.status, "repaired": out.status == "repaired",
        "original": to_text(inputs.tree), "tree": to_text(out.tree),
        "edits": [e.to_json(before, src) for e, before in script_steps(out)],
        "verdicts": verdicts, "seconds": round(out.seconds, 4),
        "max_edits": max_edits, "level": out.level, "fewest_proved": out.proved,
        **out.counters.as_dict()}
    if diff is not None:
        d["diff"] = diff
    return d


def outcome_text(out: Outcome, inputs, header: dict[str, object], verdicts: dict[str, str],
                 diff: str | None, max_edits: int, written: str | None) -> str:
    """The report's text; ``header`` says what was repaired (the CLI's ``describe``)."""
    d = header
    release = f", BehaviorTree.CPP {d['btcpp_version']}" if "btcpp_version" in d else ""
    lines = [f"mission: {d['mission']} ({d['semantics']} semantics{release})",
             f"tree:    {d['tree']}", f"spec:    {d['spec']}"]
    c = out.counters
    if out.status == "holds":
        lines.append("the tree already satisfies the spec: nothing to repair"
                     + (f" ({written} not written)" if written else ""))
        return "\n".join(lines)
    if out.status == "repaired":
        n = len(out.script)
        lines.append(f"repaired with {n} edit{'s' if n != 1 else ''}:")
        for i, (e, before) in enumerate(script_steps(out), 1):
            lines.append(f"  {i}. {describe(e, before, inputs.tree_source)}")
        lines.append(f"repaired: {to_text(out.tree)}")
        if out.proved >= n - 1 and n > 1:
            lines.append(f"# fewest: no script of at most {_edits(n - 1)} repairs it "
                         "(searched through)")
        if verdicts:
            lines.append("# re-verified: " + ", ".join(f"{k} {v}" for k, v in verdicts.items()))
        if diff:
            lines.append(diff.rstrip("\n"))
        if written:
            lines.append(f"# written to {written}")
    else:
        lines.append(f"no repair found: {WHY.get(out.status, out.status).format(k=max_edits)}"
                     f" after {out.seconds:.2f} s")
        if out.proved:
            lines.append(f"# no script of at most {_edits(out.proved)} repairs it (searched "
                         "through)" + (f": try --max-edits {max_edits + 1}"
                                       if out.status == "exhausted" else ""))
    lines.append(f"# {c.candidates} candidate trees, {c.verified} verifier calls "
                 f"({c.verifier_seconds:.2f} s), {c.seen} seen before, {c.invalid} refused by "
                 f"the compiler; {out.seconds:.2f} s")
    return "\n".join(lines)


def _edits(n: int) -> str:
    return f"{n} edit" + ("" if n == 1 else "s")


def repaired_xml(text: str, inputs, tree: Tree, tree_id: str | None,
                 also: tuple[tuple[str, str], ...] = ()) -> str:
    """The tree's XML file with the repair written in (``also``: the other files registered,
    whose trees its ``<SubTree>`` nodes call)."""
    from .xml_patch import patch
    return patch(text, inputs.tree_source, inputs.tree, tree, inputs.mission, tree_id, also)
