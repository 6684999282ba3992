"""What to say of a node kind the library does not have: an older BT.CPP's name, or a slip.

Trees written for BehaviorTree.CPP 3 (ROS 2 Humble ships 3.8) use names that 4.8.2's factory
does not register. Each gets a one-line hint naming the node BT.CPP 4 has instead; the facts
are docs/semantics.md's "Names by release" table, read from ``src/bt_factory.cpp`` at every
tag (3.8.7's registers SequenceStar, SubTreePlus and the four BlackboardCheck nodes; 4.8.2's
SequenceStar only under ``USE_BTCPP3_OLD_NAMES``; none since 3.6.1, commit 4b87a8e5,
registers the misspelt RetryUntilSuccesful). Any other unknown kind gets the closest known
names (the shared :func:`smtbt.errors.did_you_mean`) and the doc that lists the library,
instead of the whole list.
"""

from __future__ import annotations

import difflib
from typing import Iterable

from ..errors import did_you_mean

_CHECK = "check with --btcpp-version 3.8.7"
# BT.CPP 3 (or 2) name -> what BT.CPP 4.x (and smtbt under 4.x) has instead. Under a 3.8
# release the first, SubTreePlus and the BlackboardCheck nodes are library nodes
# (:mod:`smtbt.nodes.v3`); the others no release from 3.8.0 on registers.
OLD_NAMES: dict[str, str] = {
    "SequenceStar": f"BT.CPP 3's name; in 4.x it is SequenceWithMemory (their halts differ: "
                    f"docs/semantics.md, 'BT.CPP versions'); {_CHECK}",
    "FallbackStar": "BT.CPP 2's name; BT.CPP 3 and 4 call it Fallback",
    "RetryUntilSuccesful": "a misspelling no BT.CPP release registers since 3.6.1; the node "
                           "is RetryUntilSuccessful",
    "SubTreePlus": f"BT.CPP 3's node (removed in 4.0.1); in 4.x, SubTree remaps its ports "
                   f"itself (and _autoremap=\"true\"); {_CHECK}",
    **{f"BlackboardCheck{t}": f"BT.CPP 3's node (removed in 4.0.1); in 4.x, a <Precondition "
                              f"if=\"A == B\" else=\"FAILURE\"> around the child; {_CHECK}"
       for t in ("Int", "Double", "String", "Bool")},
}

# BT.CPP 4 name -> what BT.CPP 3.8 has instead, for the refusal under a 3.8 release
NEW_NAMES: dict[str, str] = {
    "SequenceWithMemory": "in 3.8 it is SequenceStar",
    "Precondition": "in 3.8, BlackboardCheckInt/Double/String/Bool compare two values",
}

WHERE = ("smtbt's nodes: docs/semantics.md, 'btcpp'; a node of your project: a "
         "[nodes.{kind}] table (docs/missions.md)")


# what ``smtbt init`` says instead of _CHECK (its skeleton is read by the release it was
# written for: the mission must be written again for 3.8)
INIT_ADVICE = "for a robot on BT.CPP 3.8, write the mission with smtbt init --btcpp-version 3.8.7"


def old_name_hint(kind: str, advice: str = _CHECK) -> str:
    """The one-line hint for an older BT.CPP's name of a node, or ``""``; ``advice``: what to
    do about a 3.8 node (default: check with --btcpp-version)."""
    return OLD_NAMES.get(kind, "").replace(_CHECK, advice)


def new_name_hint(kind: str) -> str:
    """What BT.CPP 3.8 has instead of a 4.x node, or ``""``."""
    return NEW_NAMES.get(kind, "")


def unknown_kind(kind: str, known: Iterable[str]) -> str:
    """The message for an inner node ``kind`` that is none of ``known``: the BT.CPP 4 node
    for an older name; else the closest known names (one if it is clearly a slip, up to
    three if some are near), and where the library and custom nodes are documented."""
    old = old_name_hint(kind)
    if old:
        return f"{kind} is {old}"
    known = sorted(set(known))
    close = did_you_mean(kind, known)
    if not close:
        near = difflib.get_close_matches(kind, known, n=3, cutoff=0.6)
        close = f" (the closest: {', '.join(near)})" if near else ""
    return f"unknown node {kind!r}{close}; {WHERE.format(kind=kind)}"
