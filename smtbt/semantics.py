"""The semantics a mission is checked under, as one record each, in one registry.

A mission names its semantics (``semantics = "btcpp"``, or ``--semantics``); everything that
differs between the semantics (which compiler builds the system, which node kinds a tree and a
search grammar may use, how the XML reader reads a tree, what the exporters must map, which
pruning the search may do, which mission keys exist) is a field of its :class:`Semantics`, so
that no module compares names. ``docs/semantics.md`` states both semantics.

* ``paper``: the memoryless trees of Hong et al. (Sequence ``->`` and Fallback ``?`` re-tick
  from the left every tick; an action counts its RUNNING ticks up to the mission's bound);
* ``btcpp``: BehaviorTree.CPP 4.8.2 through the node library (:mod:`smtbt.nodes`).

This module sits below the mission and the compilers: a record names its compiler, and
:data:`smtbt.compiler.COMPILERS` maps that name to the compile function (a record holding the
function itself would make the mission import the compilers that import the mission).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

from .errors import MissionError
from .tree import FALLBACK, SEQUENCE

# Every released BehaviorTree.CPP tag from 3.8.0 (ROS 2 Humble's series) to the newest stored
# (BT.CPP's git tags; there is no 4.0.0 tag), oldest first: what ``btcpp_version`` accepts.
BTCPP_RELEASES: tuple[str, ...] = (
    "3.8.0", "3.8.1", "3.8.2", "3.8.3", "3.8.4", "3.8.5", "3.8.6", "3.8.7", "3.8.8",
    "4.0.1", "4.0.2", "4.1.0", "4.1.1", "4.2.0", "4.2.1",
    "4.3.0", "4.3.1", "4.3.2", "4.3.3", "4.3.4", "4.3.5", "4.3.6", "4.3.7", "4.3.8",
    "4.4.0", "4.4.1", "4.4.2", "4.4.3", "4.5.0", "4.5.1", "4.5.2", "4.6.0", "4.6.1", "4.6.2",
    "4.7.0", "4.7.1", "4.7.2", "4.7.3", "4.8.0", "4.8.1", "4.8.2", "4.8.3", "4.8.4",
    "4.9.0", "4.9.1", "4.10.0")

# The releases whose node rules smtbt models (:class:`NodeFacts`): each is lockstep-tested
# against its build from source (tests/reference/test_btcpp_versions.py). Another 4.x release
# is checked with the rules of ``btcpp_version`` (4.8.2), another 3.x release with those of
# the nearest modelled 3.8 release (:func:`rules_for`), and a command says so.
MODELLED_RELEASES: tuple[str, ...] = ("3.8.5", "3.8.6", "3.8.7", "4.3.5", "4.3.6", "4.8.2",
                                      "4.10.0")
# the 3.x releases built from source (tests/btcpp_builds.py), whose facts check the others
# of the branch
V3_BUILT: tuple[str, ...] = ("3.8.5", "3.8.6", "3.8.7")


def release_key(version: str) -> tuple[int, ...]:
    """``"4.3.10"`` -> ``(4, 3, 10)``: the one way releases are compared (a string
    comparison would put 4.10.0 before 4.3.5)."""
    return tuple(int(part) for part in version.split("."))


@dataclass(frozen=True, slots=True)
class NodeFacts:
    """What the node rules (:mod:`smtbt.nodes`) need to know of one BT.CPP release: the rows of
    docs/semantics.md's table "BT.CPP versions", each read from BT.CPP's git history (the
    commit and its first release at each field). A node entry's ``at_release`` reads these
    fields, never the release's name.
    """

    release: str
    # which children a RUNNING child of ReactiveSequence halts: "after" it (before c45c8ad4,
    # 4.3.1), "before" it (4.3.1-4.3.7), every "other" (53e1f153, 4.3.8)
    reactive_sequence_halts: str
    # the same of ReactiveFallback: "after" (before 4fec9893, 4.3.6), "before" (4.3.6-4.3.7),
    # "other" (53e1f153, 4.3.8)
    reactive_fallback_halts: str
    # ReactiveFallback resets its children whenever it returns FAILURE (4fec9893, 4.3.6);
    # before, only when every child failed (a FAILURE with a SKIPPED child keeps the others)
    reactive_fallback_resets_on_failure: bool
    # "[ReactiveSequence]: only a single child can return RUNNING": a LogicError when a child
    # other than the first that returned RUNNING does (1e27f646, 4.2.0; off by default from
    # 97a434d7, 4.6.0)
    reactive_sequence_throws: bool
    # the same check in ReactiveFallback (53e1f153, 4.3.8, to 4.6.0)
    reactive_fallback_throws: bool
    # that first RUNNING child (``running_child_``) is never forgotten; from 53e1f153 (4.3.8)
    # it is forgotten when the node is halted or ticked from IDLE
    reactive_running_child_sticky: bool
    # a halted SequenceWithMemory keeps its child index (f3a6c429, 4.4.1; 4.0.2-4.4.0 reset
    # it, 410e8885)
    sequence_with_memory_halt_keeps_index: bool
    # the XML the release reads and writes: 3 (the 3.x branch: no BTCPP_format, 3.8's node
    # names and ports, SubTree blackboards isolated unless __shared_blackboard, no scripting)
    # or 4 (docs/semantics.md, "BT.CPP 3.8 (version-3 XML)")
    xml_format: int = 4
    # RetryUntilSuccessful / Repeat return RUNNING after an attempt that completed from IDLE
    # and go on at the next root tick (4.0.1 on); 3.8 loops over the attempts inside one tick
    retry_yields: bool = True
    # WhileDoElse takes two or three children (74c7dd7d, 4.3.5); before, exactly three
    while_do_else_two_children: bool = True
    # the release whose factory's names apply: the one the robot runs, even where its rules
    # are not modelled (``release`` is then 4.8.2, or a 3.8 release)
    names_of: str = ""
    # -- the nav2 nodes (docs/nav2.md, "nav2 by distribution"): a 3.x release runs ROS 2
    # Humble's nav2 (navigation2 branch ``humble``, built on behaviortree_cpp_v3), a 4.x one
    # nav2's newest sources (``main``). The name is for messages; the rules read the flags
    nav2: str = "main"
    # RoundRobin has the port wrap_around, default false: a completion of its last child ends
    # it (FAILURE, a SUCCESS too) and halt() restarts it at the first (10ad099d9, #5308, on
    # main only); Humble's has no such port and always goes on from the last child to the first
    round_robin_wrap_port: bool = True
    # nav2 registers NonblockingSequence (fc8a642a8, #5325), PersistentSequence and
    # PauseResumeController (8e3aee684, #5247): main only; Humble has none of them
    nav2_newer_controls: bool = True

    def registers(self, since: str | None, until: str | None = None) -> bool:
        """Does the factory of :attr:`names_of` register a node registered from ``since`` on
        (None: from before every modelled release) to ``until`` (None: to the newest)?"""
        key = release_key(self.names_of or self.release)
        return (since is None or key >= release_key(since)) and (
            until is None or key <= release_key(until))

    @property
    def error_events(self) -> tuple[str, ...]:
        """The events of the LogicErrors this release's node rules may throw (the tree
        stops, as a script's error: docs/semantics.md, "BT.CPP versions")."""
        return tuple(f"{name}_error" for name, throws in (
            ("ReactiveSequence", self.reactive_sequence_throws),
            ("ReactiveFallback", self.reactive_fallback_throws)) if throws)


@lru_cache(maxsize=None)
def node_facts(release: str) -> NodeFacts:
    """The :class:`NodeFacts` of a release of :data:`BTCPP_RELEASES`. The 3.x branch and 4.x
    are separate lines of commits (a fix has one commit on each): a 3.x release's facts come
    from 3.8's history (docs/semantics.md, "BT.CPP versions")."""
    key = release_key(release)

    def since(version: str) -> bool:
        return key >= release_key(version)

    if key < (4,):
        # ReactiveSequence / ReactiveFallback: a RUNNING child halts the children after it
        # until 51f92c49 (3.8.6, before it), every other one from db25cfbd (3.8.7); 3.8 has
        # no SKIPPED, so "resets on failure" is the 4.x value; no LogicError by default
        # (db25cfbd adds throw_if_multiple_running = false). SequenceStar: #329 kept the index
        # over a halt in 3.8.0-3.8.1, ac72e9aa (3.8.2) reverted it
        halts = "other" if since("3.8.7") else "before" if since("3.8.6") else "after"
        return NodeFacts(
            release=release, reactive_sequence_halts=halts, reactive_fallback_halts=halts,
            reactive_fallback_resets_on_failure=True, reactive_sequence_throws=False,
            reactive_fallback_throws=False, reactive_running_child_sticky=False,
            sequence_with_memory_halt_keeps_index=not since("3.8.2"), xml_format=3,
            retry_yields=False, while_do_else_two_children=False,
            # ROS 2 Humble's nav2 (the one nav2 distribution built on BT.CPP 3)
            nav2="humble", round_robin_wrap_port=False, nav2_newer_controls=False)

    def halts(before_from: str) -> str:
        return "other" if since("4.3.8") else "before" if since(before_from) else "after"

    return NodeFacts(
        release=release,
        reactive_sequence_halts=halts("4.3.1"),
        reactive_fallback_halts=halts("4.3.6"),
        reactive_fallback_resets_on_failure=since("4.3.6"),
        reactive_sequence_throws=since("4.2.0") and not since("4.6.0"),
        reactive_fallback_throws=since("4.3.8") and not since("4.6.0"),
        reactive_running_child_sticky=not since("4.3.8"),
        sequence_with_memory_halt_keeps_index=since("4.4.1") or release == "4.0.1",
        while_do_else_two_children=since("4.3.5"))


def rules_for(release: str, default: str) -> str:
    """The release whose node rules check a robot running ``release``: itself if modelled;
    else, for a 3.x release, the nearest modelled release of the 3.x branch (3.8.5 for
    3.8.0-3.8.4, 3.8.7 for 3.8.8: 4.8.2's rules would not even read version-3 XML); else
    ``default`` (``btcpp_version``, 4.8.2)."""
    if release in MODELLED_RELEASES:
        return release
    key = release_key(release)
    if key >= (4,):
        return default
    branch = V3_BUILT
    at = BTCPP_RELEASES.index(release)
    return min(branch, key=lambda v: (abs(BTCPP_RELEASES.index(v) - at), -release_key(v)[2]))


@dataclass(frozen=True, slots=True)
class Semantics:
    """What one semantics decides, for every module that would otherwise compare its name."""

    name: str                      # the mission's ``semantics`` key, ``--semantics``
    compiler: str                  # its compile function in :data:`smtbt.compiler.COMPILERS`
    grammar: str                   # the default search grammar, a file in ``grammars/``
    # the BehaviorTree.CPP release whose semantics this is; None: not BT.CPP's own (the
    # paper's, which the XML and py_trees exporters map onto BT.CPP's nodes)
    btcpp_version: str | None
    # trees may use the node library's controls and decorators, with ports and SubTree nodes
    # (XML reader, search grammars, repair); False: ``->`` and ``?`` only, read from XML as
    # ReactiveSequence and ReactiveFallback without ports, SubTrees inlined
    node_library: bool
    # the system's variables are the paper's per-action RUNNING counters, each below the
    # mission's running_bound (else: the node-local state of BT.CPP's nodes)
    action_counters: bool
    # every leaf is one of the mission's and wholly given by it: conditions change only by
    # the actions' literals, whatever the tree (the search's back-chaining and symmetry)
    mission_leaves_only: bool
    # the search's pruning back-chains a disjunction of events too (off under the paper
    # semantics, so that its searches stay as published in docs/synthesis.md)
    backchains_disjunctions: bool
    # an action without on_running / on_failure clears its positive results then (the
    # paper's rule, its section 4.1); else those leave every condition as it is
    resets_results: bool
    # the (sequence, fallback) kinds a synthesis macro writes (smtbt.search.macros)
    macro_kinds: tuple[str, str]
    # the BT.CPP release the robot runs (mission key ``btcpp_version``, ``--btcpp-version``);
    # None: ``btcpp_version``. The node rules are that release's if it is one of
    # MODELLED_RELEASES (:attr:`node_facts`), else ``btcpp_version``'s
    release: str | None = None
    # the search's cover rule splits on the conditions whose free initial value no run
    # changes, and drops the events the constant conditions block (smtbt.search.constants;
    # off under the paper semantics, so that its searches stay as published)
    splits_constant_conditions: bool = False

    def at_release(self, version: str) -> "Semantics":
        """This semantics for a robot running BT.CPP ``version``, one of
        :data:`BTCPP_RELEASES`; else a one-line :class:`MissionError` giving the range."""
        if not self.is_btcpp:
            raise MissionError(f"btcpp_version is a key of the btcpp semantics (the {self.name} "
                               f"semantics is not BehaviorTree.CPP's)")
        if version not in BTCPP_RELEASES:
            raise MissionError(f"unknown BehaviorTree.CPP version {version!r} (supported: the "
                               f"releases {BTCPP_RELEASES[0]} to {BTCPP_RELEASES[-1]})")
        return replace(self, release=version)

    @property
    def runs_release(self) -> str | None:
        """The BT.CPP release the tree is checked for (None: not BT.CPP's semantics)."""
        return self.release or self.btcpp_version

    @property
    def models_release(self) -> bool:
        """Do the node rules model the release the tree is checked for?"""
        return self.runs_release == self.btcpp_version or self.runs_release in MODELLED_RELEASES

    @property
    def rules_release(self) -> str | None:
        """The release whose node rules the tree is compiled with: :attr:`runs_release` if
        modelled, else :func:`rules_for`'s (None: not BT.CPP's semantics)."""
        if self.runs_release is None or self.btcpp_version is None:
            return None
        return self.runs_release if self.models_release else rules_for(self.runs_release,
                                                                      self.btcpp_version)

    @property
    def node_facts(self) -> NodeFacts | None:
        """The facts the node rules read (None: not BT.CPP's semantics, the paper's)."""
        release = self.rules_release
        if release is None:
            return None
        facts = node_facts(release)
        return facts if self.runs_release == release else replace(facts,
                                                                  names_of=self.runs_release)

    @property
    def is_btcpp(self) -> bool:
        """BT.CPP's own semantics: its mission keys (per-action running_bound and may_fail,
        instances, root_events, [goal], path_writers) apply, the XML export needs no mapping
        and a replay test can run the tree in BehaviorTree.CPP."""
        return self.btcpp_version is not None


BTCPP = Semantics("btcpp", compiler="library", grammar="btcpp.grammar", btcpp_version="4.8.2",
                  node_library=True, action_counters=False, mission_leaves_only=False,
                  backchains_disjunctions=True, resets_results=False,
                  macro_kinds=("Sequence", "Fallback"), splits_constant_conditions=True)
PAPER = Semantics("paper", compiler="paper", grammar="paper.grammar", btcpp_version=None,
                  node_library=False, action_counters=True, mission_leaves_only=True,
                  backchains_disjunctions=False, resets_results=True,
                  macro_kinds=(SEQUENCE, FALLBACK))

REGISTRY: dict[str, Semantics] = {s.name: s for s in (BTCPP, PAPER)}
SEMANTICS: tuple[str, ...] = tuple(REGISTRY)      # the valid names, for ``--semantics``
DEFAULT = BTCPP                                    # a mission that names none


def semantics_named(name: str) -> Semantics:
    """The record of semantics ``name``; an unknown name is a :class:`MissionError` that lists
    the valid ones."""
    got = REGISTRY.get(name)
    if got is None:
        raise MissionError(f"unknown semantics {name!r} (valid: {', '.join(SEMANTICS)})")
    return got
