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

# BT.CPP 3 (or 2) name -> what BT.CPP 4.8.2 (and smtbt) has instead
OLD_NAMES: dict[str, str] = {
    "SequenceStar": "BT.CPP 3's name; BT.CPP 4 calls it SequenceWithMemory (their halts "
                    "differ: docs/semantics.md, 'BT.CPP versions')",
    "FallbackStar": "BT.CPP 2's name; BT.CPP 3 and 4 call it Fallback",
    "RetryUntilSuccesful": "a misspelling no BT.CPP release registers since 3.6.1; the node "
                           "is RetryUntilSuccessful",
    "SubTreePlus": "BT.CPP 3 only; in BT.CPP 4, SubTree remaps its ports itself (and "
                   "_autoremap=\"true\")",
    **{f"BlackboardCheck{t}": "BT.CPP 3 only (removed in 4.0); in BT.CPP 4, a <Precondition "
                              "if=\"A == B\" else=\"FAILURE\"> around the child (else: "
                              "its return_on_mismatch)"
       for t in ("Int", "Double", "String", "Bool")},
}

WHERE = ("smtbt's nodes: docs/semantics.md, 'btcpp'; a node of your project: a "
         "[nodes.{kind}] table (docs/missions.md)")


def old_name_hint(kind: str) -> str:
    """The one-line hint for an older BT.CPP's name of a node, or ``""``."""
    return OLD_NAMES.get(kind, "")


def unknown_kind(kind: str, known: Iterable[str]) -> str:
    """The message for an inner node ``kind`` that is none of ``known``: the BT.CPP 4 node
    for an older name; else the closest known names (one if it is clearly a slip, up to
    three if some are near), and where the library and custom nodes are documented."""
    old = old_name_hint(kind)
    if old:
        return f"unknown node {kind!r}: {old}"
    known = sorted(set(known))
    close = did_you_mean(kind, known)
    if not close:
        near = difflib.get_close_matches(kind, known, n=3, cutoff=0.6)
        close = f" (the closest: {', '.join(near)})" if near else ""
    return f"unknown node {kind!r}{close}; {WHERE.format(kind=kind)}"
