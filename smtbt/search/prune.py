"""Cheap, sound structural facts about a candidate, read off its compiled system.

Nothing here re-derives BT semantics from the tree: every rule reads the guarded transitions of
:func:`smtbt.compiler.compile_system` (THE semantics) and over-approximates their behaviour.

* :func:`live_locations` is an abstract interpretation (Cousot and Cousot, POPL 1977) of the
  system over the three-valued domain {true, false, either} per condition, ignoring counters:
  the least fixpoint from the initial valuations, where a transition fires only if its guard is
  consistent with the abstract valuation, refines the valuation by the guard, and applies its
  assignments; volatile conditions become "either" at each tick start. Every concretely
  reachable program counter is abstractly reachable, so a location it calls dead is dead.
  A candidate whose holes are all dead is *determined* (the paper's ``G !unknown``) without a
  verifier call, and the search never expands a dead hole: all its completions behave alike.
  This subsumes the paper's "redundant structure" example (end of its section 4.2): in
  ``(? Picked (-> AtPos <A>) <Root>)`` the ``<A>`` hole is dead while nothing sets ``AtPos``, so
  it is not expanded until some completion to its right can make it live.
* :func:`stutter_duplicate` finds a condition leaf ticked right after another occurrence of
  the same condition in the same tick (adjacent siblings of one control node once same-kind
  nesting is flattened, e.g. ``(? c (? c R))``). The second occurrence always returns what the
  first did and changes nothing, so its event repeats the previous position's label: removing
  it gives a stutter-equivalent run. Only the kinds of :data:`.space.ASSOCIATIVE` count (the
  paper's, and BT.CPP's Sequence, Fallback and their reactive forms): there the second
  occurrence is ticked only right after the first, in the same tick (a condition never
  returns RUNNING, so no index rests on it); a Parallel's thresholds count its children. For specs without ``X`` (stutter-invariant, Peled and
  Wilke 1997) the smaller tree satisfies exactly the same specs, and it is in the search space
  whenever the grammar derives ``(K C Root)`` for that kind (checked by the caller).
* :func:`cannot_cover` reads the spec, not the tree's behaviour: a spec such as
  ``G F GotoA_s`` can only hold on a tree with a ``GotoA`` leaf (:func:`required_nodes`); a
  candidate that lacks such nodes and has too few leaves left under the size bound to add
  them is pruned without a verifier call (a complete tree lacking one is simply violated).
"""

from __future__ import annotations

import itertools

from .. import logic as L
from ..mission import EVENT_SUFFIXES, Mission
from ..system import HOLE, System, Transition
from ..tree import Leaf, Node, Tree, holes, leaves
from ..nodes import lookup
from ..tree import Hole
from . import constants
from .grammar import Grammar
from .space import ASSOCIATIVE, flatten

# Abstract valuation: (may_be_true mask, may_be_false mask) over System.conditions.
Abs = tuple[int, int]


def _admits(t: Transition, a: Abs, bit: dict[str, int]) -> Abs | None:
    """The abstract valuation after ``t``'s guard (refined), or None if the guard is infeasible."""
    mt, mf = a
    lits = t.guard.literals
    if t.guard.holds:
        for c, v in lits:
            b = bit[c]
            if v:
                if not mt & b:
                    return None
                mf &= ~b
            else:
                if not mf & b:
                    return None
                mt &= ~b
        return mt, mf
    # A negated conjunction: infeasible only if every literal is certainly true.
    certain = all((not (mf & bit[c])) if v else (not (mt & bit[c])) for c, v in lits)
    if certain:
        return None
    if len(lits) == 1:
        c, v = lits[0]
        b = bit[c]
        return (mt & ~b, mf) if v else (mt, mf & ~b)
    return mt, mf


def analyse(system: System) -> list[Abs | None]:
    """The abstract valuation at each program counter (None: unreachable)."""
    bit = {c: 1 << i for i, c in enumerate(system.conditions)}
    mt = mf = 0
    for c, v in zip(system.conditions, system.init):
        if v is None or v:
            mt |= bit[c]
        if v is None or not v:
            mf |= bit[c]
    vol = sum(bit[c] for c in system.volatile)
    at: list[Abs | None] = [None] * len(system.locations)
    work = []
    for pc, _ in system.initial:      # every location a run may start at
        at[pc] = (mt, mf)
        work.append(pc)
    while work:
        pc = work.pop()
        a = at[pc]
        assert a is not None
        for t in system.outgoing(pc):
            b = _admits(t, a, bit)
            if b is None:
                continue
            bt, bf = b
            for c, v in t.sets:
                if v:
                    bt, bf = bt | bit[c], bf & ~bit[c]
                else:
                    bt, bf = bt & ~bit[c], bf | bit[c]
            if t.ends_tick:
                bt, bf = bt | vol, bf | vol
            old = at[t.target]
            new = (bt, bf) if old is None else (old[0] | bt, old[1] | bf)
            if new != old:
                at[t.target] = new
                work.append(t.target)
    return at


def live_locations(system: System) -> frozenset[int]:
    """Program counters that some run may reach (an over-approximation)."""
    return frozenset(i for i, a in enumerate(analyse(system)) if a is not None)


def live_holes(system: System) -> list[int]:
    """Indices (among the tree's holes, left to right) of the holes some run may reach."""
    from ..tree import Hole, leaves
    live = live_locations(system)
    reached = {loc.leaf for loc in system.locations if loc.kind == HOLE and loc.index in live}
    hole_leaves = [i for i, t in enumerate(leaves(system.tree)) if isinstance(t, Hole)]
    return [k for k, leaf in enumerate(hole_leaves) if leaf in reached]


def stutter_duplicate(tree: Tree, conditions: frozenset[str] | set[str]) -> bool:
    """Does the tree tick some condition twice in a row, as adjacent siblings (after flattening)?"""
    stack = [flatten(tree)]
    while stack:
        t = stack.pop()
        if not isinstance(t, Node):
            continue
        prev: Tree | None = None
        for c in t.children:
            if (t.kind in ASSOCIATIVE and isinstance(c, Leaf) and isinstance(prev, Leaf)
                    and c.name == prev.name and c.name in conditions and not c.attrs):
                return True
            prev = c
            stack.append(c)
    return False


def required_nodes(formula: L.Formula, mission: Mission, mission_leaves: bool = False,
                   split: bool = True) -> tuple[frozenset[str], ...]:
    """Sets of node names, at least one of each must occur in every tree satisfying the spec.

    Where the semantics says so (``Semantics.splits_constant_conditions``) and the tree's
    leaves are the mission's, the spec is first specialised per case of the conditions no
    run changes (:mod:`.constants`: the events they block are false) and the sets of every
    case are required (``split=False``: not); see :func:`_required` for one case."""
    if (split and (mission.rules.mission_leaves_only or mission_leaves) and
            mission.rules.splits_constant_conditions and constants.applies(mission)):
        out: list[frozenset[str]] = []
        for case in constants.cases(mission):
            f = constants.specialise(formula, case)
            if f == L.FALSE:
                continue        # no tree satisfies the spec (the impossible-goal analysis' job)
            for s in _required(f, case, mission_leaves):
                if s not in out:
                    out.append(s)
        return tuple(out)
    return _required(formula, mission, mission_leaves)


def _required(formula: L.Formula, mission: Mission,
              mission_leaves: bool = False) -> tuple[frozenset[str], ...]:
    """The required sets of :func:`required_nodes`, for one mission and spec.

    An event ``X_s``/``X_f``/``X_r`` can only be emitted by a leaf ``X``. Over the negation
    normal form, ``nec(f)`` is what must hold for ``f`` to be true somewhere: an event atom
    needs its node; ``&`` needs both sides; ``|`` needs a node of either side; ``X a``,
    ``b U a`` and ``a R b`` need what ``a`` resp. ``b`` needs; conditions, negated atoms and
    constants need nothing.

    Two refinements (issue 12, the planning prior made a sound pruning rule):

    * *an environment assumption*: in ``a | b``, when ``a`` reads only volatile conditions
      that no action writes and whose initial value is free, and ``a`` is false on some
      constant word, every tree has a run on
      which ``a`` is false (the environment picks that valuation at every tick), so ``b``'s
      needs are the disjunction's (``F G !LowBattery -> G F GotoA_s`` needs ``GotoA``);
    * *backchaining* (as PA-BT does, Colledanchise et al. 2019): ``X_s`` and ``X_r`` need
      ``X``'s requirement; a required literal ``c = v`` of a non-volatile condition whose
      initial value is ``!v`` needs an action that can make it true (one that applies it on
      success, running or failure), recursively when that action is the only one. Sound
      where conditions change only by the actions' literals: under the paper semantics, and
      under ``btcpp`` for trees whose leaves are all the mission's (``mission_leaves``: the
      search's trees; a halt sets no condition, and no library leaf such as SetBlackboard
      writes one), not with per-instance action models (``instances``).
    """
    writes = {c for a in mission.actions for c, _ in a.results + a.on_running + a.on_failure}
    # the environment may hold these at any one value from the start (a fixed initial value
    # would make position 0 differ: ``c | G F a_s`` holds on every tree when c starts true)
    free = frozenset(c for c in mission.volatile if mission.initial_value(c) is None) - writes

    def node_of(name: str) -> tuple[str, str] | None:
        for suf in EVENT_SUFFIXES:
            if name.endswith(suf) and name[:-len(suf)] in mission.node_names:
                return name[:-len(suf)], suf
        return None

    def nec(f: L.Formula) -> list[frozenset[str]]:
        if isinstance(f, L.Atom):
            hit = node_of(f.name)
            return [frozenset({f.name})] if hit else []
        if isinstance(f, L.Next):
            return nec(f.arg)
        if isinstance(f, L.Binary):
            if f.op == "&":
                return nec(f.left) + nec(f.right)
            if f.op == "|":
                a, b = nec(f.left), nec(f.right)
                if a and b:
                    return [frozenset().union(*a, *b)]
                if _assumption(f.left, free):
                    return b
                if _assumption(f.right, free):
                    return a
                return []
            if f.op == "U":
                return nec(f.right)
            if f.op == "R":
                return nec(f.right)
        return []

    out: list[frozenset[str]] = []

    def add(nodes: frozenset[str]) -> None:
        if nodes not in out:
            out.append(nodes)

    events = nec(L.nnf(formula))
    for s in events:
        add(frozenset(n for n, _ in filter(None, map(node_of, s))))
    if (mission.rules.mission_leaves_only or mission_leaves) and not mission.instances:
        seen: set[str] = set()
        for s in events:
            if len(s) == 1:
                hit = node_of(next(iter(s)))
                if hit and hit[1] in ("_s", "_r"):
                    _backchain(hit[0], mission, add, seen)
            elif mission.rules.backchains_disjunctions:
                _backchain_any(s, node_of, mission, add)
    return tuple(out)


def _backchain_any(events: frozenset[str], node_of, mission: Mission, add) -> None:
    """One of several ``X_s``/``X_r`` must occur (``F (DoTaskA_s | DoTaskB_s)``): the one that
    does needs its requirement, so some achiever of one literal of each ``X``'s requirement
    that the initial state lacks is needed: their union is a required set. Nothing when some
    ``X`` lacks no literal. (Sound under both semantics; used under ``btcpp`` only, so that
    the paper missions' searches stay as published in this document's tables.)"""
    union: set[str] = set()
    for e in events:
        hit = node_of(e)
        action = mission.action(hit[0]) if hit else None
        if action is None or hit[1] not in ("_s", "_r"):
            return
        options = []
        for c, v in action.requires:
            if c in mission.volatile or mission.initial_value(c) in (None, v):
                continue
            options.append({a.name for a in mission.actions
                            if (c, v) in a.results + a.on_running + a.on_failure})
        if not options:
            return
        union |= min(options, key=len)
    add(frozenset(union))


def _backchain(name: str, mission: Mission, add, seen: set[str]) -> None:
    """Add the achievers of each requirement of action ``name`` the initial state lacks."""
    action = mission.action(name)
    if action is None or name in seen:
        return
    seen.add(name)
    for c, v in action.requires:
        if c in mission.volatile or mission.initial_value(c) in (None, v):
            continue
        by_success = [a for a in mission.actions if (c, v) in a.results + a.on_running]
        by_failure = [a for a in mission.actions if (c, v) in a.on_failure]
        achievers = frozenset(a.name for a in by_success + by_failure)
        add(achievers)           # empty: the requirement never holds, nothing satisfies
        if len(achievers) == 1 and by_success:
            _backchain(by_success[0].name, mission, add, seen)


def _assumption(f: L.Formula, free: frozenset[str]) -> bool:
    """``f`` (NNF) reads only the conditions ``free`` (volatile, written by no action) and is
    false on some constant word, so the environment can falsify it under any tree."""
    names = {a.name for a in L.atoms(f)}
    if not names or not names <= free:
        return False
    ordered = sorted(names)
    for bits in itertools.product((False, True), repeat=len(ordered)):
        if not _on_constant(f, dict(zip(ordered, bits))):
            return True
    return False


def _on_constant(f: L.Formula, val: dict[str, bool]) -> bool:
    """The truth of ``f`` on the word that repeats one valuation forever: every suffix is
    the word itself, so ``X a = a``, ``a U b = b``, ``a R b = b``."""
    if isinstance(f, L.Const):
        return f.value
    if isinstance(f, L.Atom):
        return val[f.name]
    if isinstance(f, L.Not):
        return not _on_constant(f.arg, val)
    if isinstance(f, (L.Next, L.Finally, L.Globally)):
        return _on_constant(f.arg, val)
    if isinstance(f, L.Binary):
        a, b = _on_constant(f.left, val), _on_constant(f.right, val)
        return {"&": a and b, "|": a or b, "->": (not a) or b, "<->": a == b,
                "U": b, "R": b, "W": a or b}[f.op]
    raise TypeError(f"not a formula: {f!r}")


def missing_nodes(tree: Tree, required: tuple[frozenset[str], ...]) -> int:
    """The fewest leaves a completion must add to meet every required set (a hitting set)."""
    present = {x.name for x in leaves(tree) if isinstance(x, Leaf)}
    open_sets = [s for s in required if not s & present]
    if not open_sets:
        return 0
    universe = sorted(frozenset().union(*open_sets))
    for k in range(1, len(open_sets) + 1):
        for pick in itertools.combinations(universe, k):
            chosen = set(pick)
            if all(s & chosen for s in open_sets):
                return k
    return len(open_sets)


def cannot_cover(tree: Tree, required: tuple[frozenset[str], ...], max_leaves: int,
                 room: bool | None = None) -> bool:
    """Too few leaves left (within the size bound) to add the nodes the spec needs.

    Every completion keeps the candidate's terminal leaves, so it adds at most ``max_leaves``
    minus their number; a complete tree adds none. ``room``: whether the candidate can still
    receive leaves at all (default: it has holes; the search passes whether a hole is live,
    since a dead hole is filled minimally and adds nothing the spec can use)."""
    terminals = sum(1 for x in leaves(tree) if isinstance(x, Leaf))
    if room is None:
        room = bool(holes(tree))
    budget = max_leaves - terminals if room else 0
    return missing_nodes(tree, required) > budget


def grammar_wraps_conditions(g: Grammar) -> bool:
    """Does every bare condition leaf of the grammar come from ``Start -> (K c <Start>)``
    with ``K`` a kind of :data:`.space.ASSOCIATIVE`?

    Then (flattening merges only the same kind) two adjacent occurrences of a condition ``c``
    arise only as ``(K c (K c R))``, and the smaller tree of the stutter rule, ``(K c R)``, is
    derived by the same productions: it is part of the search space. A condition inside a
    decorator (``(Inverter c)``) has no sibling and does not count.
    """
    conds = set()
    sub = {s: {p.rhs.name for p in ps if isinstance(p.rhs, Leaf)} for s, ps in g.rules
           if all(isinstance(p.rhs, Leaf) for p in ps)}

    def wrapper(r: Tree) -> bool:
        return (isinstance(r, Node) and r.kind in ASSOCIATIVE and not r.attrs
                and len(r.children) == 2 and r.children[1] == Hole(g.start))

    for p in g.productions(g.start):
        r = p.rhs
        if wrapper(r):
            first = r.children[0]
            names = ({first.name} if isinstance(first, Leaf)
                     else sub.get(first.symbol, set()) if isinstance(first, Hole) else set())
            conds |= names
    if not conds:
        return False
    # ... and conditions occur nowhere else as bare leaves with siblings.
    for s, ps in g.rules:
        if s in sub:
            continue
        for p in ps:
            r = p.rhs
            rest = r.children[1:] if s == g.start and wrapper(r) else (r,)
            for t in rest:
                for x, parent in _leaves(t, None):
                    if parent is not None and lookup(parent.kind) is not None and \
                            lookup(parent.kind).category == "decorator":
                        continue
                    if isinstance(x, Leaf) and x.name in conds:
                        return False
                    if isinstance(x, Hole) and sub.get(x.symbol, set()) & conds:
                        return False
    return True


def _leaves(t: Tree, parent: Node | None):
    """Leaves and holes of ``t``, each with its parent node (None at the top)."""
    if isinstance(t, Node):
        for c in t.children:
            yield from _leaves(c, t)
    else:
        yield t, parent
