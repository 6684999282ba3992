"""Every node of the library has every facet, or says why not (``Without``); the vocabularies
that name nodes elsewhere agree with the facets."""

from __future__ import annotations

import random
import re

import pytest

from smtbt import resources
from smtbt.nodes import LIBRARY, Generate, PyTrees, Without
from smtbt.nodes.base import FAILURE, RUNNING, SUCCESS
from smtbt.nodes.controls import SEQUENCE_STAR, SEQUENCE_STAR_KEEPS, WHILE_DO_ELSE_THREE
from smtbt.nodes.custom import is_custom
from smtbt.nodes.decorators import REPEAT_V3, RETRY_V3, SUBTREE_V3
from smtbt.nodes.parallel import PARALLEL_V3
from smtbt.nodes.v3 import V3_ONLY
from smtbt.nodes.nav2_readers import (GOAL_UPDATED_CONTROLLER_READING,
                                      PATH_LONGER_ON_APPROACH_READING)
from smtbt.nodes.outcomes import may_return
from smtbt.repair.neighbours import BTCPP_CONTROLS, btcpp_decorators
from smtbt.search.grammar import NOT_IN_GRAMMARS, grammar_kinds

# the entries as 4.8.2 has them, nav2's readings, and BT.CPP 3.8's (in the library only
# under a 3.x release: smtbt.nodes.use_release)
ENTRIES = list(LIBRARY.values()) + [GOAL_UPDATED_CONTROLLER_READING,
                                    PATH_LONGER_ON_APPROACH_READING] + [
    SEQUENCE_STAR, SEQUENCE_STAR_KEEPS, PARALLEL_V3, RETRY_V3, REPEAT_V3, SUBTREE_V3,
    WHILE_DO_ELSE_THREE, *V3_ONLY]
STATUSES = {SUCCESS, FAILURE, RUNNING}


def _params(t) -> dict:
    fill = {"int": 2, "bool": False, "str": "x", "key": "{k}", "text": "{k}", "count": 2}
    return {p.name: fill[p.type] if p.default is None else p.default for p in t.ports}


def _children(t) -> int:
    if t.category == "leaf":
        return 0
    return max(2 if t.min_children >= 2 else 1, t.min_children)   # a Switch: cases + 1


@pytest.mark.parametrize("t", ENTRIES, ids=lambda t: t.name)
def test_every_facet_is_given_or_opted_out(t):
    assert t.category in ("control", "decorator", "leaf")
    assert t.source and t.description, t.name
    assert isinstance(t.pytrees, (PyTrees, Without)), f"{t.name}: no py_trees mapping"
    assert isinstance(t.generate, (Generate, Without)), f"{t.name}: no generator entry"
    for facet in (t.pytrees, t.generate):
        if isinstance(facet, Without):
            assert facet.reason.strip(), f"{t.name}: an opt-out says why"
    assert t.search_facts <= STATUSES
    assert isinstance(t.synthesis, bool)
    assert t.repair is None or all(isinstance(a, tuple) and len(a) == 2 for a in t.repair)
    if t.category == "leaf":
        assert t.leaf is not None and not t.synthesis and t.repair is None
    else:
        assert t.enter is not None and t.resume is not None


@pytest.mark.parametrize("t", ENTRIES, ids=lambda t: t.name)
def test_outcome_facts_are_derived_from_the_rules(t):
    """The rules run over abstract children: a result for every entry, in the statuses."""
    n = _children(t)
    anything = frozenset(STATUSES)
    out = may_return(t, _params(t), (anything,) * n)
    assert out and out <= STATUSES | {"skipped"}


@pytest.mark.parametrize("t", [t for t in ENTRIES if isinstance(t.pytrees, PyTrees)],
                         ids=lambda t: t.name)
def test_pytrees_mapping_formats(t):
    kids = [f"n{i}" for i in range(_children(t))]
    expr = t.pytrees.expr.format(label="x", kids=", ".join(kids),
                                 child=kids[0] if kids else None, p=_params(t))
    compile(expr, t.name, "eval")


@pytest.mark.parametrize("t", [t for t in ENTRIES if isinstance(t.generate, Generate)],
                         ids=lambda t: t.name)
def test_generator_entry_draws_valid_ports(t):
    rng = random.Random(1)
    for _ in range(20):
        attrs = dict(t.generate.attrs(rng, _children(t)))
        assert set(attrs) <= {p.name for p in t.ports} | ({"code"} if t.category == "leaf"
                                                          else set()) or t.open_ports


def test_grammars_name_only_kinds_synthesis_may_use():
    # a mission's [nodes.*] (in the library while that mission is the current one) are not
    # the library's own: a grammar may not name them
    own = {n: t for n, t in LIBRARY.items() if not is_custom(n)}
    allowed = {n for n, t in own.items() if t.category != "leaf" and t.synthesis}
    assert NOT_IN_GRAMMARS == {n for n, t in own.items()
                               if t.category != "leaf" and not t.synthesis}
    assert grammar_kinds("btcpp") - {"->", "?"} == allowed
    # the files under grammars/ (the worktree's, not an installed copy)
    from pathlib import Path
    root = Path(__file__).resolve().parents[2] / "grammars"
    for path in [root / "btcpp.grammar", *map(Path, map(str, resources.folder("grammars")
                                                         .iterdir()))]:
        if not str(path).endswith(".grammar"):
            continue
        text = re.sub(r"#[^\n]*", "", path.read_text())
        kinds = set(re.findall(r"\((\w+)", text))
        assert kinds <= allowed | {"->", "?"}, (path, kinds - allowed)


def test_repair_vocabulary_comes_from_the_repair_facet():
    assert btcpp_decorators() == (("Inverter", ()), ("ForceSuccess", ()), ("ForceFailure", ()),
                                  ("RetryUntilSuccessful", (("num_attempts", "3"),)))
    assert list(BTCPP_CONTROLS) == [n for n, t in LIBRARY.items()
                                    if t.category == "control" and t.repair is not None]
