"""BehaviorTree.CPP 4.8.2's semantics: a tree of library nodes compiled into a system.

The compiler walks the tree once, asks the node library (:mod:`smtbt.nodes`) what each node
keeps and how it ticks, and turns the rules into guarded transitions:

* a *location* is where the next event happens: a mission leaf about to be ticked, a running
  action about to be halted (event ``Name_h``), or a tick in which nothing was ticked or
  halted (event ``idle``);
* a transition is one event followed by the control flow up to the next event, run on every
  path the node rules allow (:mod:`.paths`); where the flow halts several actions, one
  location per halt follows, in BehaviorTree.CPP's halting order (depth first, left to right);
* state belongs to node instances: each action instance counts its own RUNNING ticks and loses
  them when halted; each control or decorator keeps the members its BT.CPP class keeps.

``docs/semantics.md`` states the rules and cites the source file each follows.
"""

from __future__ import annotations

from ..errors import CompileError
from ..limits import Budget, phase
from ..mission import IDLE, ROOT, Lit, Mission
from ..nodes.base import RUNNING, SUCCESS
from ..nodes.custom import is_opaque
from ..system import (ACTION, DOMAIN, ERROR, HALT, HALTED, IDLE_TICK, ROOT_DONE,
                      TEST_OPS, Guard, Location, Start, StartPath, System, Transition,
                      Unlisted)
from ..tree import Hole, Node, Tree
from .flow import End, Run
from .inst import Inst
from .instances import Builder, where
from .paths import Infeasible, Path, TooManyPaths, Value, all_paths, chain_tests, simplify
from .inference import with_inferred
from .leaves import leaf_outcomes
from .scripts import effect, halt_tail
from .starts import free_variables, initial_states, too_many

MAX_TRANSITIONS = 100_000     # beyond this the tree is refused (docs/semantics.md)
BIG_RANGE = 10_000            # a limit's report names the largest counter from this size


class Compiler:
    """The dynamic part of one compilation: locations, found as transitions reach them, and
    the transitions out of each (the static part, instances and variables, is the
    :class:`~.instances.Builder`'s)."""

    def __init__(self, mission: Mission, tree: Tree, source: str | None,
                 budget: Budget | None = None) -> None:
        b = Builder(mission, tree, source)
        self.mission = mission
        self.source = source
        self.check = budget.check if budget is not None else None
        self.paths_run = 0            # control paths run so far (what a limit reports)
        self._simplified: dict[tuple, tuple | None] = {}   # simplify() by its tests
        self.running: Run | None = None   # the path being run: its node, for the report
        self.insts = b.insts
        self.vars = b.vars
        self.kept = b.kept
        self.status = b.status
        self.unmodelled = b.unmodelled
        self.goal_vars = b.goal       # set to 1 by a goal change between two ticks ([goal])
        self.path_vars = b.path       # set to 1 when a path writer succeeds (path_writers)
        self.sizes = [v.size for v in self.vars]
        self.instances = b            # what a Run reads: instances, halt plans (flow.py)
        self.locations: list[Location] = []
        self.loc_index: dict[tuple, int] = {}
        self.transitions: list[Transition] = []
        self.todo: list[tuple] = []
        self.initial_flows: list[tuple[int, tuple]] = []   # System.initial_flows
        self.initial_starts: list[tuple[int, tuple]] = []  # System.initial_starts
        self.start_paths: list[StartPath] = []             # System.start's paths
        self.start: Start | None = None                    # System.start

    def progress(self) -> str:
        """How far the compilation got, and the node whose rule it was running."""
        n = self.paths_run
        text = (f"{n} control path{'' if n == 1 else 's'} run, {len(self.locations)} "
                f"locations and {len(self.transitions)} transitions so far")
        node = self.running.node if self.running is not None else None
        size, inst = max(((self.sizes[v], i) for i in self.insts for v in i.vars.values()),
                         default=(0, None), key=lambda x: x[0])
        big = f"a counter of {size} values" if size >= BIG_RANGE else None
        if node is not None:
            text += f"; running node {self._named(node)}"
            if big and inst is node:
                text += f" ({big})"
        if big and inst is not None and inst is not node:   # what makes paths slow, likely
            text += f"; {big}: {self._named(inst)}"
        return text

    def _named(self, inst: Inst) -> str:
        head = inst.tree.kind if isinstance(inst.tree, Node) else inst.tree.name
        named = f" {inst.name!r}" if inst.name else ""
        at = where(inst.tree, self.source)
        pos = (f" at {at['source'] or 'the tree'}:{at['line']}:{at['column']}"
               if at["line"] is not None else "")
        return head + named + pos

    # -- locations ------------------------------------------------------------------------
    def location(self, key: tuple) -> int:
        got = self.loc_index.get(key)
        if got is not None:
            return got
        n = len(self.locations)
        kind, tick_start = key[0], key[-1]
        if kind == "leaf":
            inst = self.insts[key[1]]
            name = inst.tree.symbol if isinstance(inst.tree, Hole) else inst.tree.name
            loc = Location(n, name, inst.kind, inst.leaf_no, tick_start, inst.name)
        elif kind == "halt":
            halts, j = key[1], key[2]
            inst = self.insts[halts[j][0]]
            loc = Location(n, inst.tree.name, HALT, inst.leaf_no, tick_start, inst.name)
        elif kind == "root":
            loc = Location(n, ROOT, ROOT_DONE, -1, tick_start)
        elif kind == "error":        # (kind, event, domain, tick start)
            loc = Location(n, key[1], DOMAIN if key[2] else ERROR, -1, tick_start)
        else:
            loc = Location(n, IDLE, IDLE_TICK, -1, True)
        self.locations.append(loc)
        self.loc_index[key] = n
        self.todo.append(key)
        return n

    # -- the events of a location ---------------------------------------------------------
    def leaf_outcomes(self, inst: Inst) -> list[tuple]:
        """The events of leaf ``inst`` (:func:`.leaves.leaf_outcomes`)."""
        parent = self.insts[inst.parent] if inst.parent is not None else None
        return leaf_outcomes(inst, parent, self.instances.blackboard)

    def build(self) -> list[tuple[int, tuple[int, ...]]] | Unlisted:
        """Every location and transition reachable from the start; returns the initial
        (location, variable values) pairs (``System.initial``; :class:`Unlisted` where the
        start valuations are too many to list: :attr:`start` has them as a predicate)."""
        initial: list[tuple[int, tuple[int, ...]]] = []
        seen: dict[tuple[int, tuple[int, ...]], int] = {}     # entry -> its index in initial
        init_vals = [v.init for v in self.vars]
        board = set(self.instances.blackboard.values())
        pinned = tuple((k, "==", v) for k, v in enumerate(init_vals) if k not in board)
        starts = initial_states(self.mission, self.vars, self.instances.blackboard)
        for end, path, run in self.paths(None, None, pinned):
            # halts before the first event find nothing running (every action starts idle)
            ok = all(_holds(t, init_vals) for t in path.guard())
            if not ok:
                continue
            key = ("leaf", end.leaf, True) if end.leaf is not None else \
                ("root", end.root, True) if end.root is not None else \
                ("error", end.error, end.domain, False) if end.error is not None else \
                ("idle", True)
            eff = self.effect_of(path, run)
            updates = path.updates()
            taken = starts is None        # unlisted: the path's location is a start
            for start in starts or ():
                vals = list(start)
                for var, op, k in updates:
                    vals[var] = k if op == "=" else vals[var] + k
                if eff is not None:
                    got = eff.apply(tuple(start))
                    if got is None:
                        continue
                    for var, k in got:
                        vals[var] = k
                entry = (self.location(key), tuple(vals))
                taken = True
                at = seen.get(entry)
                if at is None:      # a dict: a free variable of 4096 values has as many
                    at = seen[entry] = len(initial)
                    initial.append(entry)
                self.initial_flows.append((at, tuple(run.flow)))
                if self.instances.blackboard:
                    self.initial_starts.append((at, tuple(start)))
            if taken and self.instances.blackboard:   # (a location no start reaches: none)
                self.start_paths.append(StartPath(self.location(key), tuple(updates), eff))
        while self.todo:
            key = self.todo.pop()
            self.events_of(key)
        if self.instances.blackboard:
            self.start = Start(tuple(init_vals), tuple(free_variables(
                self.mission, self.instances.blackboard)), tuple(self.start_paths))
        if starts is None:
            return Unlisted(too_many(self.mission, self.instances.blackboard),
                            self.mission.source)
        return initial

    def paths(self, start: Inst | None, status: str | None, prior: tuple,
              after: Value | None = None, var: int | None = None, was_idle: bool | None = None,
              count: int = 0, more: tuple = (), output: tuple | None = None):
        """Every control path after an event: (end, path, run). ``more``: (variable, value)
        pairs the event itself sets (a goal reader's); ``output``: the outputs the event
        writes where a per-value model chose them (None: the node's own)."""
        def go(path: Path):
            for v, op, k in prior:
                if not path.test(v, op, k):
                    raise Infeasible
            for v, k in more:
                path.set(v, k)
            if var is not None and after is not None:
                kind, k = after
                path.set(var, k) if kind == "=" else path.add(var, k)
            run = Run(self.instances, path)
            self.paths_run += 1
            self.running = run
            if start is not None and was_idle is not None:
                run.leaf_was_idle[start.id] = was_idle
            if start is not None and output is not None:
                run.leaf_output[start.id] = output
            run.count = count
            run.tick_ends = [0] * count     # the event's tick ended before this path
            end = run.run(start, status)
            return end, path, run
        return list(all_paths(self.sizes, go, check=self.check))

    def events_of(self, key: tuple) -> None:
        src = self.loc_index[key]
        if key[0] == "leaf":
            inst = self.insts[key[1]]
            if inst.goal is not None:
                self.goal_reader_events(src, inst)
                return
            writes = bool(self.path_vars) and inst.kind == ACTION and \
                inst.tree.name in (self.mission.path_writers or ())
            facts = self.instances.ticking_facts(inst)
            for event, status, guard, sets, after, idle, tests, output in \
                    self.leaf_outcomes(inst):
                var = inst.vars.get("progress")
                more = tuple((v, 1) for v in self.path_vars) if writes and status == SUCCESS \
                    else ()
                for end, path, run in self.paths(inst, status, facts + tests, after, var, idle,
                                                 more=more, output=output):
                    self.emit(src, event, status, guard, sets, path, run, end)
        elif key[0] == "idle":
            for end, path, run in self.paths(None, None, (), count=1):
                self.emit(src, IDLE, RUNNING, Guard(), (), path, run, end)
        elif key[0] == "error":
            # the tree stopped: the run stays, the same event again (no tick)
            target = self.location(("error", key[1], key[2], False))
            self._add(src, key[1], ERROR, Guard(), (), (), (), target, False)
        elif key[0] == "root":
            event = ROOT + ("_s" if key[1] == SUCCESS else "_f")
            if self.mission.stop_on_completion:
                # the run stays: the same event again, no tick (no volatile change)
                target = self.location(("root", key[1], False))
                self._add(src, event, key[1], Guard(), (), (), (), target, False)
                return
            for end, path, run in self.paths(None, None, (), count=1):
                self.emit(src, event, key[1], Guard(), (), path, run, end)
        else:
            self.halt_events(src, key)

    def goal_reader_events(self, src: int, inst: Inst) -> None:
        """A condition that reads the mission's goal (nav2's GoalUpdated, GlobalUpdatedGoal):
        its answer comes from its own variables, not from a free condition value; the
        condition is set to the answer, so a spec can read it as a state atom."""
        from ..nodes.nav2_readers import goal_reader_outcomes
        name = inst.tree.name
        for status, tests, updates in goal_reader_outcomes(inst.goal):
            prior = self.instances.ticking_facts(inst) + tuple(
                (inst.vars[v], op, k) for v, op, k in tests)
            more = tuple((inst.vars[v], k) for v, k in updates)
            event = name + ("_s" if status == SUCCESS else "_f")
            for end, path, run in self.paths(inst, status, prior, was_idle=True, more=more):
                self.emit(src, event, status, Guard(), ((name, status == SUCCESS),), path, run,
                          end)

    def effect_of(self, path: Path, run: Run, upto: int | None = None,
                  ends: bool = False):
        """The path's script steps as one effect (None: it ran no modelled script node);
        its updates those of the first ``upto`` steps (None: all); ``ends``: the event
        ended its tick, whose end the data atoms read (``Effect.tick_end``)."""
        steps = path.script_steps()
        if not steps:
            return None
        return effect(self.mission, steps, tuple(run.used), self.instances.blackboard, upto,
                      self.instances.synthetic, self.instances.watch,
                      run.tick_ends[0] if ends else None)

    def _tail(self, path: Path, run: Run, j: int) -> tuple:
        """The writing steps after the path's ``j``-th halt (:func:`.scripts.halt_tail`)."""
        return halt_tail(path.script_steps(), run.halts[j].steps,
                         tuple(h.steps for h in run.halts), tuple(run.used),
                         tuple(run.tick_ends))

    def _tail_effect(self, tail: tuple, lo: int, hi: int | None, tick: int | None = None):
        """The effect of steps ``lo:hi`` of a halt location's tail (None: none); ``tick``:
        the halt event's tick (its count), where the transition ends it."""
        steps = tail[0][lo:hi] if tail else ()
        end = tail[3][tick] if steps and tick is not None and tick < len(tail[3]) else None
        return effect(self.mission, steps, tail[2], self.instances.blackboard, None,
                      self.instances.synthetic, self.instances.watch,
                      None if end is None else end - lo) if steps else None

    def _target(self, end: End, prev_count: int) -> int:
        if end.error is not None:
            return self.location(("error", end.error, end.domain, end.count > prev_count))
        if end.root is not None:
            return self.location(("root", end.root, end.count > prev_count))
        if end.leaf is None:
            return self.location(("idle", True))
        return self.location(("leaf", end.leaf, end.count > prev_count))

    def emit(self, src: int, event: str, status: str, guard: Guard, sets: tuple[Lit, ...],
             path: Path, run: Run, end: End) -> None:
        """Transitions for one control path: straight to the next event, or into halts."""
        halts = tuple((h.inst, h.count, h.keep_done) for h in run.halts)
        eff = self.effect_of(path, run)
        ended: list = []        # the effect whose atoms read the event's tick end, made once

        def whole(ends: bool):
            """All the path's steps; where the event ends its tick, with its tick's end."""
            if not ends or eff is None:
                return eff
            if not ended:
                e = self.effect_of(path, run, None, True)
                ended.append(eff if e.tick_end is None else e)
            return ended[0]
        base_tests = path.guard()
        now = dict(path.now)
        for var, value in run.held.items():   # a halted action's progress: the halt resets it
            now[var] = value
        updates = path.updates(now)
        # which halted action is the first that is running (linear: first-running order).
        # Each halted action's test reads only its own variable, so the tests of "these are
        # idle, that one runs" are the pieces of each, worked out once (chain_tests per item)
        pieces = []
        for h in run.halts:
            e = self.insts[h.inst]
            pieces.append((e, chain_tests(path, [("idle", e.vars["progress"], h.value,
                                                  e.bound, h.keep_done)])))
        idle_tests: tuple = ()
        idle_resets: tuple = ()
        for j, h in enumerate(run.halts):
            if j > 0:
                before = pieces[j - 1][1]
                if before is None:      # an earlier halted action is never idle here
                    return
                idle_tests += before[0]
                idle_resets += before[1]
            inst = pieces[j][0]
            var = inst.vars["progress"]
            running = chain_tests(path, [("running", var, h.value, inst.bound, False)])
            if running is None:
                continue
            ts = h.count > 0
            tail = self._tail(path, run, j)
            target = self.location(("halt", halts, j, end.leaf, end.count, end.root,
                                    (end.error, end.domain), tail, ts))
            self._add(src, event, status, guard, sets, base_tests + idle_tests + running[0],
                      _merge(updates, idle_resets + running[1]), target, ts, tuple(run.flow),
                      self.effect_of(path, run, h.steps, ts) if tail else whole(ts))
        if pieces:
            last = pieces[-1][1]
            if last is None:
                return
            idle_tests += last[0]
            idle_resets += last[1]
        target = self._target(end, 0)
        ends = self.locations[target].tick_start
        self._add(src, event, status, guard, sets, base_tests + idle_tests,
                  _merge(updates, idle_resets), target, ends, tuple(run.flow), whole(ends))

    def halt_events(self, src: int, key: tuple) -> None:
        _, halts, j, leaf, end_count, root, error, tail, _ts = key
        inst = self.insts[halts[j][0]]
        var = inst.vars["progress"]
        base = ((var, "=", 0),)
        event = inst.tree.name + "_h"
        for k in range(j + 1, len(halts) + 1):
            tests: list = []
            resets: list = []
            for m in range(j + 1, min(k, len(halts))):
                e = self.insts[halts[m][0]]
                tests += _not_running(e)
                if e.keeps_status and not halts[m][2]:
                    resets.append((e.vars["progress"], "=", 0))
            if k < len(halts):
                e = self.insts[halts[k][0]]
                tests += [(e.vars["progress"], ">=", 1), (e.vars["progress"], "<=", e.bound)]
                ts = halts[k][1] > halts[j][1]
                cut = tail[1][k] if tail else 0
                rest = () if not tail or cut >= len(tail[0]) else \
                    (tail[0][cut:], tuple(max(0, m - cut) for m in tail[1]), tail[2],
                     tuple(max(0, m - cut) for m in tail[3]))
                script = self._tail_effect(tail, 0, cut, halts[j][1] if ts else None)
                target = self.location(("halt", halts, k, leaf, end_count, root, error, rest,
                                        ts))
            else:
                # none after j is running: on to the next leaf (or idle)
                for m in range(j + 1, len(halts)):
                    e = self.insts[halts[m][0]]
                    tests += _not_running(e)
                    if e.keeps_status and not halts[m][2]:
                        resets.append((e.vars["progress"], "=", 0))
                target = self._target(End(leaf, end_count, root, *error), halts[j][1])
                script = self._tail_effect(tail, 0, None, halts[j][1]
                                           if self.locations[target].tick_start else None)
            tests = simplify(tests, self.sizes)
            if tests is None:
                continue
            self._add(src, event, HALTED, Guard(tests=tuple(tests)), (),
                      (), base + tuple(resets), target, self.locations[target].tick_start,
                      (), script)

    def _add(self, src: int, event: str, status: str, guard: Guard, sets: tuple[Lit, ...],
             tests: tuple, updates: tuple, target: int, ends: bool, flow: tuple = (),
             script=None) -> None:
        key = tuple(guard.tests) + tuple(tests)
        got = self._simplified.get(key, 0)
        if got == 0:                  # many paths end in the same tests: simplified once
            plain = simplify(list(key), self.sizes)
            got = self._simplified[key] = None if plain is None else tuple(plain)
        if got is None:
            return
        g = Guard(guard.literals, guard.holds, got)
        if len(self.transitions) >= MAX_TRANSITIONS:
            raise TooManyPaths(f"more than {MAX_TRANSITIONS} transitions")
        self.transitions.append(Transition(src, event, status, g, sets, tuple(updates), target,
                                           ends, flow, script))
        if ends and self.goal_vars:
            # the goal may change before the next tick: every reader's "changed" becomes 1
            changed = _merge(tuple(updates), tuple((v, "=", 1) for v in self.goal_vars))
            if changed != tuple(updates):
                self.transitions.append(Transition(src, event, status, g, sets, changed,
                                                   target, ends, flow, script))


def _not_running(e: Inst) -> list:
    var = e.vars["progress"]
    if not e.keeps_status:
        return [(var, "==", 0)]
    return [(var, "!=", v) for v in range(1, e.bound + 1)]


def _holds(test: tuple, vals: list[int]) -> bool:
    var, op, k = test
    return TEST_OPS[op](vals[var], k)


def _merge(updates: tuple, extra: tuple) -> tuple:
    out = dict((u[0], u) for u in updates)
    for u in extra:
        out[u[0]] = u
    return tuple(out[k] for k in sorted(out))


def compile_library(mission: Mission, tree: Tree, source: str | None = None,
                    budget: Budget | None = None) -> System:
    """BT.CPP's semantics: the tree's nodes compiled through the node library, as the phase
    "compiling the tree" of ``budget`` (checked before each control path). Blackboard
    variables the tree's scripts use but the mission does not declare are inferred first
    (:func:`.scripts.with_inferred`); the system's mission has them."""
    mission = with_inferred(mission, tree, source)
    c = Compiler(mission, tree, source, budget)
    try:
        with phase(budget, "compiling the tree", c.progress):
            initial = c.build()
    except TooManyPaths as e:
        # nested Parallel nodes multiply the control paths of one step: not yet scalable
        types = [c.insts[i].type for i in range(len(c.insts))]
        opaque = any(is_opaque(t) for t in types)
        parallel = any(t is not None and "Parallel" in t.name for t in types)
        why = ("opaque custom nodes ([nodes.*] opaque = true) may do anything at each step, "
               "and several of them multiply the paths: give one like = \"...\" or a "
               "smaller ticks" if opaque else "nested Parallel nodes multiply them"
               if parallel else "the counts and child indices of its nodes multiply them")
        raise CompileError(f"the tree is too large for the btcpp compiler ({e}; {why})",
                           **where(tree, source)) from None
    init = tuple(mission.initial_value(x) for x in mission.conditions)
    return System(mission, tree, mission.conditions, init, mission.volatile, tuple(c.vars),
                  tuple(c.locations), tuple(c.transitions),
                  initial if isinstance(initial, Unlisted) else tuple(initial),
                  mission.semantics, tuple(c.unmodelled), tuple(c.initial_flows),
                  tuple(c.initial_starts), start=c.start)
