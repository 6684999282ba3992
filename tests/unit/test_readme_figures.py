"""README.md's figures (the blocks between ``<!-- figure: NAME -->`` and ``<!-- /figure -->``)
are what their commands print now: ``scripts/readme_figures.py`` regenerates them."""

from __future__ import annotations

import bench_scripts

figures = bench_scripts.load("readme_figures")


def test_every_figure_has_its_block_in_the_readme():
    assert set(figures.blocks(figures.README.read_text("utf-8"))) == set(figures.FIGURES)


def test_the_quick_starts_counterexample_is_what_check_prints():
    assert figures.main(["--only", "check-counterexample", "--check"]) == 0


def test_the_synthesis_tables_charge_row_is_what_synth_prints():
    """charge's search takes 0.1 s; pickup, patrol1 and patrol2 are checked by
    test_first_hour_fixes, and alarm's (about 15 s) by the script itself (--check)."""
    _, lines = figures.blocks(figures.README.read_text("utf-8"))["synthesis-table"]
    assert figures.synthesis_row("charge") in lines


def test_a_stale_block_is_found_and_rewritten(tmp_path, monkeypatch):
    readme = tmp_path / "README.md"
    text = figures.README.read_text("utf-8")
    stale = text.replace("why: G !Place_s fails", "why: G !Place_s failed", 1)
    assert stale != text
    readme.write_text(stale)
    monkeypatch.setattr(figures, "README", readme)
    assert figures.main(["--only", "check-counterexample", "--check"]) == 1
    assert figures.main(["--only", "check-counterexample", "--write"]) == 0
    assert figures.TIME.sub("MS", readme.read_text()) == figures.TIME.sub("MS", text)
