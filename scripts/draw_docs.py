#!/usr/bin/env python3
"""Screenshots of the HTML report (``--report``) for the docs, in headless Chromium.

Writes ``docs/img/report-check.png`` (a check with a counterexample, stepped to the position
that witnesses why the spec fails), ``docs/img/report-synth.png`` (a synthesis: statistics and
the plot of the best value over time) and ``docs/img/report-large-<name>.png`` for each entry of
``LARGE`` (the largest real trees with a failing spec; add a nav2 tree there). Each report is
made by the real CLI (``smtbt check|synth ... --report``), loaded from a file:// URL, stepped
with the Right key like a user would, and photographed; the script fails if a PNG is 400 KB
or more.

Needs ``chromium`` and ``chromedriver`` (Debian: ``apt-get install chromium chromium-driver``),
``selenium`` (``pip install '.[test]'``) and Graphviz's ``dot``.

    python scripts/draw_docs.py                 # all pictures
    python scripts/draw_docs.py --only large    # names starting with "large"
"""

from __future__ import annotations

import argparse
import contextlib
import io
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REAL = "tests/corpus/real/btcpp"
OUT = ROOT / "docs" / "img"
MAX_BYTES = 400_000
sys.path.insert(0, str(ROOT))     # draw with this checkout's smtbt, installed or not

# -- what is drawn (data: add a tree here) ----------------------------------------------------
# A check with a counterexample: BT.CPP's ReactiveSequence halts MoveBase when the battery
# fails, which this spec forbids. "step": "witness" steps to the first witness position.
CHECK = {"name": "check", "mission": f"{REAL}/t04_reactive_sequence_b.toml",
         "bt": f"@{REAL}/t04_reactive_sequence_b.xml", "tree": None,
         "spec": "G !MoveBase_h", "step": "witness"}
# A synthesis of a bundled mission.
SYNTH = {"name": "synth", "mission": "pickup", "seed": 1, "time_limit": 60}
# Large counterexamples: the largest tree of tests/corpus/real/ that imports and whose mission
# has a spec that fails (t05, 11 nodes: RetryUntilSuccessful, a SubTree, an Inverter). A nav2
# tree goes here as another entry (its mission, its XML, --tree ID, a failing --spec).
LARGE = [
    {"name": "large-t05", "mission": f"{REAL}/t05_crossdoor.toml",
     "bt": f"@{REAL}/t05_crossdoor.xml", "tree": "MainTree", "spec": "@eventually-through",
     "step": 6},
    # nav2's default tree (38 nodes): a goal update is followed by FollowPath on the old path
    {"name": "large-nav2", "mission": "nav2",
     "bt": "@tests/corpus/nav2/navigate_to_pose_w_replanning_and_recovery.xml", "tree": None,
     "spec": "@replan-after-goal-update", "step": "witness"},
]
WIDTH = 1100


def check_argv(entry: dict, report: Path) -> list[str]:
    argv = ["check", entry["mission"], "--bt", entry["bt"], "--report", str(report)]
    if entry.get("tree"):
        argv += ["--tree", entry["tree"]]
    if entry.get("spec"):
        argv += ["--spec", entry["spec"]]
    return argv


def run_cli(argv: list[str]) -> int:
    from smtbt.cli import main
    with contextlib.redirect_stdout(io.StringIO()):
        return main(argv)


def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    binary = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome")
                   if shutil.which(b)), None)
    driver = shutil.which("chromedriver")
    if binary is None or driver is None:
        sys.exit("draw_docs: needs chromium and chromedriver (apt-get install chromium "
                 "chromium-driver)")
    opts = Options()
    opts.binary_location = binary
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
              f"--window-size={WIDTH},900", "--hide-scrollbars"):
        opts.add_argument(a)
    return webdriver.Chrome(options=opts, service=Service(driver))


def photograph(driver, page: Path, out: Path, step: int | str | None) -> None:
    """Load ``page``, press Right until ``step`` (a position, or the first witness), and save
    the whole page (the tree pane unclipped) to ``out``."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    driver.get(page.as_uri())
    assert driver.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "1"
    body = driver.find_element(By.TAG_NAME, "body")
    if step is not None:
        if step == "witness":
            framed = driver.find_elements(By.CSS_SELECTOR, "section.cex .ev.witness")
            step = int(framed[0].get_attribute("data-i")) + 1 if framed else 1
        for _ in range(int(step) - 1):
            body.send_keys(Keys.ARROW_RIGHT)
        shown = driver.find_element(By.CSS_SELECTOR, "section.cex .detail")
        assert shown.get_attribute("data-position") == str(step), "the page did not step"
    driver.execute_script("document.querySelectorAll('.tree-pane').forEach("
                          "function (e) { e.style.maxHeight = 'none'; });")
    height = driver.execute_script("return document.documentElement.scrollHeight")
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": WIDTH, "height": min(int(height), 4000),
                            "deviceScaleFactor": 1, "mobile": False})
    driver.execute_script("window.scrollTo(0, 0);")
    driver.save_screenshot(str(out))
    size = out.stat().st_size
    print(f"{out.relative_to(ROOT)}: {size // 1000} KB")
    if size >= MAX_BYTES:
        sys.exit(f"draw_docs: {out} is {size} bytes (limit {MAX_BYTES})")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", default="", help="draw only the pictures whose name starts so")
    args = ap.parse_args(argv)
    OUT.mkdir(parents=True, exist_ok=True)
    driver = browser()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for entry in [CHECK, *LARGE]:
                if not entry["name"].startswith(args.only):
                    continue
                page = Path(tmp) / f"{entry['name']}.html"
                code = run_cli(check_argv(entry, page))
                if code != 1:
                    sys.exit(f"draw_docs: {entry['name']}: expected a violation, exit {code}")
                photograph(driver, page, OUT / f"report-{entry['name']}.png", entry["step"])
            if SYNTH["name"].startswith(args.only):
                page = Path(tmp) / "synth.html"
                code = run_cli(["synth", SYNTH["mission"], "--seed", str(SYNTH["seed"]),
                                "--time-limit", str(SYNTH["time_limit"]), "--report",
                                str(page)])
                if code != 0:
                    sys.exit(f"draw_docs: synth {SYNTH['mission']}: no tree (exit {code})")
                photograph(driver, page, OUT / f"report-{SYNTH['name']}.png", None)
    finally:
        driver.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
