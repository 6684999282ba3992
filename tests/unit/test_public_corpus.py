"""tests/corpus/public (public projects' BT.CPP trees, scripts/corpus_share.py): every file is
well-formed XML except the ones SOURCES.md lists as not, and SOURCES.md and NODES.json name
every project folder (with its commit and licence), so that no tree's origin is unknown."""

import json
import re
from pathlib import Path
from xml.etree.ElementTree import ParseError

import defusedxml.ElementTree as ET

PUBLIC = Path(__file__).resolve().parents[1] / "corpus" / "public"
SOURCES = (PUBLIC / "SOURCES.md").read_text()
ROW = re.compile(r"^\| `([^`]+)` \| https://github\.com/(\S+) \| `([0-9a-f]{40})` \| ([^|]+) \| (\d+) \|",
                 re.M)
FOLDERS = sorted(p.name for p in PUBLIC.iterdir() if p.is_dir())


def test_every_file_parses_but_the_listed_malformed_ones():
    listed = set(re.findall(r"^- `([^`]+\.xml)`: not well-formed", SOURCES, re.M))
    files = sorted(PUBLIC.rglob("*.xml"))
    assert len(files) >= 200
    refused = set()
    for path in files:
        try:
            ET.parse(path)
        except ParseError:
            refused.add(path.relative_to(PUBLIC).as_posix())
    assert refused == listed


def test_sources_lists_every_project_with_commit_licence_and_count():
    rows = {m.group(1): m for m in ROW.finditer(SOURCES)}
    assert sorted(rows) == FOLDERS
    for folder, m in rows.items():
        assert m.group(2).replace("/", "__", 1) == folder
        assert re.search(r"Apache-2\.0|BSD|MIT", m.group(4)), m.group(4)
        assert int(m.group(5)) == len(list((PUBLIC / folder).rglob("*.xml"))), folder
    assert json.loads((PUBLIC / "NODES.json").read_text()).keys() >= {
        r.group(2) for r in rows.values()}
