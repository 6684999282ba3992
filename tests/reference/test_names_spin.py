"""Node names that are not identifiers (tests/corpus/names: ``bt_demo_skills::Trigger``,
``arm/close gripper``) survive the Promela export: Spin, given the exported model and its
claims, agrees with smtbt's verdict on each named spec of the mission."""

from __future__ import annotations

from pathlib import Path

from spin_oracle import spin_verdicts
from smtbt.compiler import compile_system
from smtbt.mission_loader import load_mission
from smtbt.spec import parse_spec
from smtbt.syntax.btcpp_xml import parse_xml
from smtbt.verify import Verdict, check

DIR = Path(__file__).resolve().parents[1] / "corpus" / "names"


def test_spin_agrees_on_the_skills_mission():
    mission = load_mission(DIR / "skills.toml")
    tree = parse_xml((DIR / "skills.xml").read_text(), str(DIR / "skills.xml"), mission)
    system = compile_system(mission, tree)
    claims = {name.replace("-", "_"): parse_spec(text, mission) for name, text in mission.specs}
    spin = spin_verdicts(system, claims)
    ours = {name: check(system, f, "explicit").verdict == Verdict.HOLDS
            for name, f in claims.items()}
    assert spin == ours == {"trigger_only_closed": True, "triggers": False,
                            "closes_armed": True}
