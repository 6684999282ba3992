"""The lint rules: findings read off the reachable runs (:mod:`.reach`).

Every rule is a judgement on :class:`~.reach.Facts`, the statuses each node returned and the
leaves ticked in *every* reachable state; only the witnessed rule (two children RUNNING
together) survives an exploration cut short by the budget, because "never" needs all states.
``docs/lint.md`` states each rule and why it is a defect.

* ``unreachable``: a node that is never ticked, the topmost of its dead subtree;
* ``action-never-ticked``: a mission action that is never ticked;
* ``never-succeeds`` / ``never-fails``: a node that is ticked but never returns SUCCESS /
  FAILURE although its type can (:mod:`.outcomes`), reported at the lowest node that explains
  it (see :func:`_outcome_rules`);
* ``parallel-threshold``: a Parallel whose success or failure threshold is never met;
* ``retry-livelock``: RetryUntilSuccessful with ``num_attempts=-1`` around a child that never
  succeeds: it retries forever;
* ``constant-condition``: a condition node whose condition no reachable step changes and that
  is not volatile: it always answers as it did at the start;
* ``reactive-multiple-running``: a child of a ReactiveSequence/ReactiveFallback returns
  RUNNING while another child is RUNNING (BehaviorTree.CPP issue #573).
"""

from __future__ import annotations

from ..nodes import lookup
from ..system import ACTION, CONDITION, FAILURE, HALT, RUNNING, SUCCESS, System
from ..tree import Leaf, Node
from .data import DATA_RULES, data_findings
from .findings import Finding, NodeInfo
from .outcomes import returns_over, type_returns
from .reach import Facts

REACTIVE_TYPES = ("ReactiveSequence", "ReactiveFallback")
# Parallel nodes and the port that sets each threshold (the node library's port names)
THRESHOLDS = {"Parallel": {SUCCESS: "success_count", FAILURE: "failure_count"},
              "ParallelAll": {FAILURE: "max_failures"}}
WORD = {SUCCESS: "succeeds", FAILURE: "fails"}
RULES = ("unreachable", "action-never-ticked", "never-succeeds", "never-fails",
         "parallel-threshold", "retry-livelock", "constant-condition",
         "reactive-multiple-running") + DATA_RULES
# reported even when the exploration stops early (a run seen, or the tree's text)
WITNESSED = ("reactive-multiple-running", "read-before-write", "written-never-read")


def library_name(n: NodeInfo) -> str | None:
    """The node library's name of an inner node (``->`` is ReactiveSequence), else None."""
    if isinstance(n.tree, Node):
        t = lookup(n.tree.kind)
        return t.name if t is not None else None
    return None


def reactive_nodes(nodes: list[NodeInfo]) -> frozenset[int]:
    return frozenset(n.id for n in nodes if library_name(n) in REACTIVE_TYPES)


def _set(statuses) -> str:
    order = (SUCCESS, FAILURE, RUNNING, "skipped")
    got = [s for s in order if s in statuses]
    return "{" + ", ".join(got) + "}" if got else "nothing"


class Judge:
    """Applies the rules to the facts of one system."""

    def __init__(self, system: System, nodes: list[NodeInfo], facts: Facts) -> None:
        self.system, self.nodes, self.facts = system, nodes, facts
        # the stand-ins that say what a node type can return follow the mission's release
        self.release = system.mission.btcpp_version
        self.kind: dict[int, str] = {}   # leaf id -> ACTION | CONDITION | HOLE | "" (library)
        self.order = {n.path: n.id for n in nodes}
        self.leaf_can: dict[int, frozenset[str]] = {}
        by_leaf = {n.leaf_no: n.id for n in nodes if n.leaf_no >= 0}
        mission = system.mission
        for n in nodes:             # a leaf never reached has no location: ask the mission
            if isinstance(n.tree, Leaf):
                self.kind[n.id] = ACTION if mission.is_action(n.tree.name) else \
                    CONDITION if mission.is_condition(n.tree.name) else ""
        for loc in system.locations:
            if loc.leaf >= 0 and loc.kind != HALT:
                k = by_leaf[loc.leaf]
                self.kind[k] = loc.kind
                self.leaf_can[k] = self.leaf_can.get(k, frozenset()) | {
                    t.status for t in system.outgoing(loc.index)}

    # -- what each node did ----------------------------------------------------------------
    def ticked(self, n: NodeInfo) -> bool:
        return bool(self.facts.events[n.id] or self.facts.statuses[n.id])

    def did(self, n: NodeInfo) -> set[str]:
        return self.facts.statuses[n.id] | self.facts.events[n.id]

    def can(self, n: NodeInfo) -> frozenset[str]:
        """What the node's type (or the leaf's model) can return at all."""
        if n.id in self.leaf_can:
            return self.leaf_can[n.id]
        return type_returns(n.tree, self.release)

    # -- the rules -------------------------------------------------------------------------
    def findings(self, complete: bool) -> list[Finding]:
        out = self._together() + data_findings(self.system, self.nodes, self.facts.unset_reads)
        if complete:
            out += self._dead() + self._outcome_rules() + self._constant()
        out.sort(key=lambda f: (self.order[f.path], RULES.index(f.rule)))
        return out

    def _finding(self, rule: str, n: NodeInfo, message: str, witness=()) -> Finding:
        return Finding(rule, n.location, n.path, message, witness)

    def _together(self) -> list[Finding]:
        out = []
        for r, (i, j, run) in sorted(self.facts.together.items()):
            ni, nj, nr = self.nodes[i], self.nodes[j], self.nodes[r]
            out.append(self._finding(
                "reactive-multiple-running", nr,
                f"children {ni.index} ({ni.label}) and {nj.index} ({nj.label}) are RUNNING "
                f"together: {ni.label} returned RUNNING while {nj.label} was still running, "
                f"in a run of {sum(map(len, run))} events (BehaviorTree.CPP issue #573)", run))
        return out

    def _dead(self) -> list[Finding]:
        out = []
        elsewhere = {n.tree.name for n in self.nodes
                     if self.kind.get(n.id) == ACTION and self.ticked(n)}
        for n in self.nodes:
            if self.ticked(n):
                continue
            # an action ticked at another place of the tree has events: this place is dead
            is_action = self.kind.get(n.id) == ACTION and n.tree.name not in elsewhere
            if is_action:
                out.append(self._finding("action-never-ticked", n,
                                         f"action {n.tree.name} is never ticked: its events "
                                         f"never happen"))
            p = self.nodes[n.parent] if n.parent is not None else None
            if is_action or (p is not None and not self.ticked(p)):
                continue
            if p is not None and n.index > 0 and \
                    not self.ticked(self.nodes[p.children[n.index - 1]]):
                continue          # dead for the same reason as the sibling before it
            out.append(self._finding("unreachable", n, self._why_dead(n, p)))
        return out

    def _why_dead(self, n: NodeInfo, p: NodeInfo | None) -> str:
        if p is None:
            return "never ticked"
        before = [self.nodes[c] for c in p.children[:n.index]]
        if not before:
            return f"never ticked: its parent {p.label} (returns {_set(self.did(p))}) never " \
                   f"ticks it"
        return (f"never ticked: its parent {p.label} never gets to it (the children before "
                f"it return " + ", ".join(f"{k.label} {_set(self.did(k))}" for k in before)
                + ")")

    def _outcome_rules(self) -> list[Finding]:
        """never-succeeds / never-fails, and their Parallel and Retry forms.

        A *candidate* (n, S): n is ticked, never returns S, and its type can. It is reported
        when n itself is the cause: its children's statuses would let it return S and it
        still never does (the interplay of its children), or -- for SUCCESS -- even children
        returning everything their own types allow do not let it (its structure). It is
        *explained* by its children when giving them back the statuses they could return but
        never do (the reported or explained ones) would let it return S: then the report is
        lower. A mission action that never fails is not reported: the tree established its
        requirement, which is what a tree is for; nor is a node that never succeeds because a
        child runs on by design (KeepRunningUntilFailure, ``Repeat num_cycles=-1``): the tree
        is meant to run until something fails.
        """
        out = []
        lacking: dict[int, set[str]] = {}     # node -> the missing statuses that explain
        self.forever: set[int] = set()        # nodes that run on instead of succeeding
        for n in reversed(self.nodes):        # children before parents
            if not self.ticked(n):
                continue
            did, can = self.did(n), self.can(n)
            lacking[n.id] = set()
            if SUCCESS not in can and RUNNING in can and self._runs_on(n):
                self.forever.add(n.id)        # KeepRunningUntilFailure, Repeat -1, a hole
            for s in (SUCCESS, FAILURE):
                if s in did or s not in can:
                    continue
                reason = self._cause(n, s, lacking)
                if reason == "forever" and not self._special(n, s):
                    self.forever.add(n.id)    # runs on by design: not a defect
                    continue
                if reason is None and not self._special(n, s):
                    lacking[n.id].add(s)      # explained by a child's report
                    continue
                if s == FAILURE and self.kind.get(n.id) == ACTION:
                    continue                  # its requirement always holds when ticked
                if reason == "structure" and s == FAILURE:
                    continue                  # a subtree that cannot fail is robust, not wrong
                lacking[n.id].add(s)
                out.append(self._outcome_finding(n, s, reason))
        return out

    def _runs_on(self, n: NodeInfo) -> bool:
        """The node runs on by its type: it returns RUNNING even when no child does
        (KeepRunningUntilFailure, ``Repeat num_cycles=-1``), unlike ForceFailure, which only
        passes a child's RUNNING on and is meant to fail."""
        if not isinstance(n.tree, Node):
            return True
        done = frozenset({SUCCESS, FAILURE})
        return RUNNING in returns_over(n.tree, [done] * len(n.children), self.release)

    def _special(self, n: NodeInfo, s: str) -> bool:
        """A Parallel threshold never met, a Retry that never ends: reported where they are,
        even when a child's finding explains them (the consequence is the defect to see)."""
        name = library_name(n)
        if name in THRESHOLDS and s in THRESHOLDS[name]:
            return True
        return (name == "RetryUntilSuccessful" and s == SUCCESS
                and (n.tree.attr("num_attempts") or "").strip() == "-1"
                and SUCCESS not in self.did(self.nodes[n.children[0]]))

    def _cause(self, n: NodeInfo, s: str, lacking: dict[int, set[str]]) -> str | None:
        """"leaf", "interplay", "structure", "forever" (a child that runs on instead of
        succeeding, by its type, is why), or None when a child's finding explains it."""
        if not isinstance(n.tree, Node):
            return "leaf"
        kids = [self.nodes[c] for c in n.children]
        now = [frozenset(self.did(k)) for k in kids]
        if s in returns_over(n.tree, now, self.release):
            return "interplay"
        more = [frozenset(self.did(k)) | lacking.get(k.id, set()) for k in kids]
        if more != now and s in returns_over(n.tree, more, self.release):
            return None
        if s == SUCCESS and any(k.id in self.forever for k in kids):
            return "forever"      # a child runs on by design (the idiom "run until failure")
        return "structure"

    def _outcome_finding(self, n: NodeInfo, s: str, reason: str) -> Finding:
        name = library_name(n)
        kids = [self.nodes[c] for c in n.children]
        did = _set(self.did(n))
        if name in THRESHOLDS and s in THRESHOLDS[name]:
            port = THRESHOLDS[name][s]
            value = n.tree.attr(port)
            able = [k for k in kids if s in self.did(k)]
            return self._finding(
                "parallel-threshold", n,
                f"{port}={value if value is not None else 'default'} is never met: "
                f"{len(able)} of its {len(kids)} children ever "
                f"{'succeed' if s == SUCCESS else 'fail'}"
                f"{', never enough in one activation' if reason == 'interplay' else ''}"
                f" (it returns only {did})")
        if name == "RetryUntilSuccessful" and self._special(n, s):
            return self._finding(
                "retry-livelock", n,
                f"num_attempts=-1 around {kids[0].label}, which never succeeds (it returns "
                f"only {_set(self.did(kids[0]))}): it retries forever")
        if reason == "leaf":
            what = {ACTION: "action", CONDITION: "condition"}.get(self.kind.get(n.id, ""),
                                                                  "node")
            extra = {("action", SUCCESS): ": its requirement never holds when it is ticked",
                     ("condition", SUCCESS): ": it is false whenever it is ticked",
                     ("condition", FAILURE): ": it is true whenever it is ticked"}.get(
                         (what, s), "")
            return self._finding(_rule(s), n, f"{what} {n.label} never {WORD[s]} (returns "
                                              f"only {did}){extra}")
        if reason == "interplay":
            why = "its children's statuses allow it, but never together"
        else:
            why = "given what its children return: " + ", ".join(
                f"{k.label} {_set(self.did(k))}" for k in kids)
        return self._finding(_rule(s), n, f"{n.label} never {WORD[s]} (returns only {did}): "
                                          f"{why}")

    def _constant(self) -> list[Finding]:
        out = []
        system = self.system
        volatile = set(system.volatile)
        # a condition an [instances] table models answers other literals: not its own
        modelled = {m.name for _, m in system.mission.condition_instances}
        for n in self.nodes:
            if self.kind.get(n.id) != CONDITION or not self.ticked(n):
                continue
            c = n.tree.name
            if c in modelled:
                continue
            bit = 1 << system.conditions.index(c)
            if c in volatile or self.facts.changed & bit:
                continue
            writers = [a.name for a in system.mission.actions
                       if any(x == c for x, _ in a.results + a.on_running + a.on_failure)]
            reads = system.mission.goal_reader(c)
            how = (f"it reads the goal ([goal] {c} = \"{reads}\"), which no run changes "
                   f"before it is ticked again" if reads is not None else
                   "no action writes it" if not writers else
                   f"{', '.join(writers)} could write it but never change it in a run")
            init = system.mission.initial_value(c)
            start = "its initial value" if init is None else f"initially {str(init).lower()}"
            out.append(self._finding(
                "constant-condition", n,
                f"condition {c} never changes ({how}; not volatile): it always answers "
                f"{start}"))
        return out


def _rule(s: str) -> str:
    return "never-succeeds" if s == SUCCESS else "never-fails"
