"""``smtbt repair``: edits, the counterexample localisation, fewest edits, and the CLI end to end.

The localisation is a claim about the semantics (an edit that changes only nodes a
counterexample never ticks leaves the spec violated); it is tested here on random trees of
both semantics by verifying every such edit. The repaired trees are checked by Spin, which
shares no code with our engines beyond the exported Promela model.
"""

from __future__ import annotations

import json
import random

import pytest

import btcpp_gen as G
import randgen as R
from smtbt.cli import main
from smtbt.errors import SmtbtError
from smtbt.mission_loader import load_mission
from smtbt.repair.edits import Edit, apply, changed_nodes, describe
from smtbt.repair.localize import ticked
from smtbt.repair.neighbours import neighbours, vocabulary
from smtbt.repair.search import RepairOptions, repair
from smtbt.syntax.bt import parse_tree
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.compiler import compile_system
from smtbt.tree import Leaf, Node, to_text
from smtbt.verify import Options, Verdict, check

PICKUP = load_mission("pickup").with_semantics("paper")


def t(text: str):
    return parse_tree(text)


# -- edits ------------------------------------------------------------------------------------
@pytest.mark.parametrize("edit,after", [
    (Edit("replace-leaf", (1,), Leaf("GotoB")), "(-> GotoA GotoB (? AtB Place))"),
    (Edit("replace-node", (2,), Node("->", (Leaf("_"),))), "(-> GotoA Pickup (-> AtB Place))"),
    (Edit("wrap", (0,), Node("Inverter", (Leaf("_"),))), "(-> (Inverter GotoA) Pickup (? AtB Place))"),
    (Edit("delete", (2, 0)), "(-> GotoA Pickup (? Place))"),
    (Edit("insert", (2,), Leaf("GotoB"), index=1), "(-> GotoA Pickup (? AtB GotoB Place))"),
    (Edit("swap", (), index=0, other=1), "(-> Pickup GotoA (? AtB Place))"),
    (Edit("move", (0,), to=(1,), index=2), "(-> Pickup (? AtB Place GotoA))"),
    (Edit("move", (2, 1), to=(), index=0), "(-> Place GotoA Pickup (? AtB))"),
])
def test_each_edit_kind_applies(edit, after):
    before = t("(-> GotoA Pickup (? AtB Place))")
    assert apply(before, edit) == t(after)
    assert describe(edit, before)          # one readable line for every kind


def test_unwrap_and_misfit_edits():
    assert apply(t("(-> (Inverter GotoA) Place)"), Edit("unwrap", (0,))) == t("(-> GotoA Place)")
    with pytest.raises(ValueError):
        apply(t("(-> GotoA Place)"), Edit("unwrap", ()))           # two children
    with pytest.raises(ValueError):
        apply(t("(-> GotoA)"), Edit("delete", (0,)))               # an only child


def test_move_names_both_parents_in_the_tree_before():
    # moving child 0 into what is child 1 after the removal: that is child 2 before it
    e = Edit("move", (0,), to=(1,), index=0)
    assert changed_nodes(e) == [(), (2,)]


def test_paper_vocabulary_has_no_decorators_and_btcpp_keeps_the_trees_kinds():
    v = vocabulary(PICKUP, t("(-> GotoA Place)"))
    assert v.decorators == () and {c.kind for c in v.controls} == {"->", "?"}
    m = load_mission("nav2")
    tree = t("(PipelineSequence (RateController hz=1.0 ComputePathToPose) FollowPath)")
    v = vocabulary(m, tree)
    assert ("RateController", (("hz", "1.0"),)) in {(d.kind, d.attrs) for d in v.decorators}
    assert "PipelineSequence" in {c.kind for c in v.controls}


# -- localisation: an edit that changes no ticked node cannot repair ---------------------------
def _violated_cases(rng, n, btcpp_share=0.5):
    out = []
    while len(out) < n:
        if rng.random() < btcpp_share:
            m, tree = G.MISSION, G.random_tree(rng, 2 if btcpp_share == 1.0 else 3)
            f = G.random_spec(rng, tree)
        else:
            m = load_mission(rng.choice(["pickup", "charge", "patrol2"])).with_semantics("paper")
            tree = R.random_tree(rng, m, 5, holes=False)
            f = R.random_spec(rng, m, tree)
        try:
            s = compile_system(m, tree)
        except SmtbtError:
            continue
        r = check(s, f, "explicit", Options())
        if r.verdict is Verdict.VIOLATED:
            out.append((m, tree, f, s, r))
    return out


@pytest.mark.slow
def test_edits_off_the_counterexample_never_repair():
    rng = random.Random(7)
    checked = 0
    for m, tree, f, s, r in _violated_cases(rng, 40):
        tk = ticked(s, r.counterexample)
        for e, t2 in neighbours(tree, vocabulary(m, tree)):
            if any(p in tk for p in changed_nodes(e)):
                continue
            try:
                s2 = compile_system(m, t2)
            except SmtbtError:
                continue
            checked += 1
            assert check(s2, f, "explicit", Options()).verdict is Verdict.VIOLATED, \
                (to_text(tree), e, to_text(t2))
    assert checked > 200                    # the rule does leave edits out


def _memo_compile(monkeypatch) -> None:
    """The repair search compiles through a cache: the localised search's candidates are
    among the plain one's, and a tree's system does not depend on which search asks."""
    import smtbt.repair.search as search
    seen: dict = {}

    def compiled(mission, tree):
        key = (id(mission), tree)
        if key not in seen:
            try:
                seen[key] = compile_system(mission, tree)
            except SmtbtError as e:
                seen[key] = e
        if isinstance(seen[key], SmtbtError):
            raise seen[key]
        return seen[key]
    monkeypatch.setattr(search, "compile_system", compiled)


def _compare_with_plain(seed: int, n: int, btcpp_share: float, monkeypatch) -> int:
    _memo_compile(monkeypatch)
    rng = random.Random(seed)
    compared = 0
    for m, tree, f, s, r in _violated_cases(rng, n, btcpp_share):
        # a candidate limit, not a time limit, so that which cases compare is deterministic
        a = repair(m, tree, f, RepairOptions(max_edits=2, max_candidates=400))
        b = repair(m, tree, f, RepairOptions(max_edits=2, max_candidates=400, localize=False))
        if "limit" in (a.status, b.status):
            continue
        compared += 1
        assert a.status == b.status, to_text(tree)
        assert len(a.script) == len(b.script), to_text(tree)
    return compared


def test_localised_search_finds_as_few_edits_as_the_plain_one(monkeypatch):
    assert _compare_with_plain(3, 8, 0.0, monkeypatch) >= 5


@pytest.mark.slow
def test_localised_search_finds_as_few_edits_as_the_plain_one_btcpp(monkeypatch):
    assert _compare_with_plain(4, 16, 1.0, monkeypatch) >= 6


# -- the search --------------------------------------------------------------------------------
def test_a_holding_tree_is_left_alone():
    out = repair(PICKUP, t("(-> GotoA Pickup GotoB Place)"))
    assert out.status == "holds" and out.script == ()


def test_fewest_edits_and_the_answer_holds_in_spin():
    from spin_oracle import spin_verdicts
    broken = t("(-> GotoB Pickup Place)")
    out = repair(PICKUP, broken)
    assert out.status == "repaired" and len(out.script) == 2 and out.proved == 1
    cur = broken
    for e in out.script:
        cur = apply(cur, e)
    assert cur == out.tree
    assert spin_verdicts(compile_system(PICKUP, out.tree), {"spec": PICKUP.spec}) == \
        {"spec": True}
    one = repair(PICKUP, broken, options=RepairOptions(max_edits=1))
    assert one.status == "exhausted" and one.proved == 1


def test_no_vacuous_repair_by_switching_the_tree_off():
    from pathlib import Path

    from smtbt.repair.vacuity import ticked_nodes
    from smtbt.spec import parse_spec
    m = load_mission(Path(__file__).parents[1] / "corpus/real/btcpp/t01_build_your_first_tree.toml")
    f = parse_spec(dict(m.specs)["approach-with-battery"], m)
    broken = t("(SequenceWithMemory (Inverter CheckBattery) OpenGripper ApproachObject "
               "CloseGripper)")
    off = repair(m, broken, f, RepairOptions(allow_vacuous=True))
    assert off.status == "repaired" and len(off.script) == 1
    assert "ApproachObject" not in ticked_nodes(compile_system(m, off.tree),
                                                frozenset({"ApproachObject"}))[0]
    on = repair(m, broken, f)
    assert on.status == "repaired" and len(on.script) == 2 and on.counters.vacuous > 0
    assert ticked_nodes(compile_system(m, on.tree), frozenset({"ApproachObject"}))[0] == \
        {"ApproachObject"}


# -- the command line ----------------------------------------------------------------------------
XML = """<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- pick and place; do not touch this comment -->
  <BehaviorTree ID="Main">
    <Sequence name="main">
      <!-- go to A first -->
      <Action ID="GotoA" name="go_a"/>
      <Pickup/>
      <GotoA/>
      <Place/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Unused">
    <Fallback><GotoB/></Fallback>
  </BehaviorTree>
  <TreeNodesModel><Action ID="GotoA"/></TreeNodesModel>
</root>
"""


def test_cli_repairs_xml_and_keeps_the_rest(tmp_path, capsys):
    src = tmp_path / "tree.xml"
    src.write_text(XML)
    out = tmp_path / "fixed.xml"
    code = main(["repair", "pickup", "--semantics", "btcpp", "--bt", f"@{src}",
                 "--out", str(out)])
    text = capsys.readouterr().out
    assert code == 0
    assert "repaired with 1 edit" in text and "replace leaf GotoA" in text
    assert f"{src}:9:7" in text                       # the edited element's line and column
    fixed = out.read_text()
    old, new = XML.splitlines(), fixed.splitlines()
    changed = [i for i, (a, b) in enumerate(zip(old, new)) if a != b]
    assert len(old) == len(new) and changed == [8]    # only that line
    assert new[8] == "      <GotoB/>"
    m = load_mission("pickup").with_semantics("btcpp")
    r = check(compile_system(m, parse_xml(fixed, str(out), m)), m.spec, "explicit")
    assert r.verdict is Verdict.HOLDS


def test_cli_json(tmp_path, capsys):
    src = tmp_path / "tree.xml"
    src.write_text(XML)
    code = main(["repair", "pickup", "--semantics", "btcpp", "--bt", f"@{src}", "--json"])
    d = json.loads(capsys.readouterr().out)
    assert code == 0 and d["status"] == "repaired"
    assert d["tree"] == "(Sequence name=main (GotoA name=go_a) Pickup GotoB Place)"
    assert [e["kind"] for e in d["edits"]] == ["replace-leaf"]
    assert d["edits"][0]["location"] == f"{src}:9:7"
    assert d["verdicts"] == {"explicit": "holds", "symbolic": "holds"}
    for k in ("seconds", "candidates", "verified", "diff"):
        assert k in d


def test_cli_holds_changes_nothing(tmp_path, capsys):
    out = tmp_path / "fixed.bt"
    code = main(["repair", "pickup", "--semantics", "paper", "--bt",
                 "(-> GotoA Pickup GotoB Place)", "--out", str(out)])
    assert code == 0 and "already satisfies" in capsys.readouterr().out
    assert not out.exists()


def test_cli_no_repair_within_the_limit_exits_1(capsys):
    code = main(["repair", "pickup", "--semantics", "paper", "--bt", "(-> GotoB Pickup Place)",
                 "--max-edits", "1"])
    text = capsys.readouterr().out
    assert code == 1
    assert "no repair found" in text and "try --max-edits 2" in text


@pytest.mark.parametrize("argv,needle", [
    (["--bt", "(-> GotoA Pikup)"], "Pickup"),
    (["--bt", "(-> GotoA Pickup)", "--out", "x.png"], ".xml or .bt"),
    (["--bt", "(-> GotoA Pickup)", "--max-edits", "0"], "must be positive"),
    (["--bt", "@/nonexistent.xml"], "cannot read"),
])
def test_cli_bad_input_exits_2(argv, needle, capsys):
    try:
        code = main(["repair", "pickup"] + argv)
    except SystemExit as e:            # argparse's own errors
        code = e.code
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "Traceback" not in err


@pytest.mark.slow
def test_cli_checkpoint_and_resume_give_the_uninterrupted_answer(tmp_path, capsys):
    base = ["repair", "pickup", "--semantics", "paper", "--bt", "(-> GotoB Pickup Place)",
            "--json"]
    main(base)
    whole = json.loads(capsys.readouterr().out)
    ck = tmp_path / "r.ck"
    code = main(base + ["--max-candidates", "40", "--checkpoint", str(ck)])
    part = json.loads(capsys.readouterr().out)
    assert code == 1 and part["status"] == "limit" and ck.exists()
    code = main(base + ["--resume", str(ck)])
    resumed = json.loads(capsys.readouterr().out)
    assert code == 0 and resumed["tree"] == whole["tree"]
    assert resumed["edits"] == whole["edits"]
    code = main(["repair", "pickup", "--semantics", "paper", "--bt", "(-> GotoA Place)",
                 "--resume", str(ck)])
    assert code == 2 and "another repair" in capsys.readouterr().err


@pytest.mark.slow
def test_ctrl_c_stops_the_search_and_saves_it(tmp_path):
    import signal
    import subprocess
    import sys
    import time
    ck = tmp_path / "r.ck"
    # no tree satisfies this spec (two events at one position), so the search runs on
    p = subprocess.Popen([sys.executable, "-m", "smtbt.cli", "repair", "pickup", "--semantics",
                          "paper", "--bt", "(-> GotoA Pickup GotoB Place)", "--spec",
                          "F (GotoA_s & Pickup_s)", "--max-edits", "4", "--checkpoint",
                          str(ck)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(4)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 1, (out, err)
    assert "no repair found: interrupted" in out and "Traceback" not in err
    assert ck.exists()
