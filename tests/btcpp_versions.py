"""Run a tree in a chosen BehaviorTree.CPP release: :mod:`btcpp_harness`'s interface, any version.

What it is for: the lockstep tests, parametrized over BT.CPP versions. ``run_tree(...,
version=V)`` is :func:`btcpp_harness.run_tree` with the same leaves, choosers, events and
``Run``; for 4.8.2 it is that function itself (PyPI ``behaviortreepy``), for another tag the
tree runs in ``btcpp_driver/driver.cpp`` built against that tag (:mod:`btcpp_builds`, cached
per machine) and every leaf callback crosses a pipe to the same Python leaves.

Why a driver of our own and not behaviortreepy's bindings rebuilt per tag: the bindings'
source is not in behaviortreepy's sdist (only the bundled BT.CPP is), they are written against
the 4.x API, and 3.8 differs (``tickRoot``, no ``tickExactlyOnce``, ``NodeConfiguration``,
a C++14 build); the driver is ~150 lines with one ``#if`` for 3.x, needs no pybind11, and
exposes exactly the four leaf callbacks the harness uses.

Like :mod:`btcpp_harness`, this knows nothing of smtbt: no smtbt import.
"""

from __future__ import annotations

import subprocess
import threading
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Callable

from btcpp_builds import TAGS, driver_for
from btcpp_harness import (ActionModel, BTCPPError, Models, RandomChooser, Run,  # noqa: F401
                           ScriptedChooser, ScriptTick, Tick, main_tree, models_from_mission)
from btcpp_harness import run_tree as run_tree_bundled

BUNDLED = "4.8.2"                 # the release behaviortreepy 0.1.4 bundles
VERSIONS = TAGS                   # the releases a lockstep test can run in

_LETTER = {"SUCCESS": "S", "FAILURE": "F", "RUNNING": "R"}
# leaf callbacks in one root tick past which the tick is taken not to end: BT.CPP 3.8's
# Retry / Repeat loop inside the tick (``<Repeat num_cycles="-1"><C1/></Repeat>`` ticks C1
# forever). The driver is then killed and the tick raises ENDLESS; no random tree of the
# lockstep tests makes a tick this long otherwise
TICK_CALLBACKS = 200
ENDLESS = "the tick did not return"
# seconds one root tick may take: a tick that loops without a leaf callback (3.8's
# ``<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>``) is killed then, with ENDLESS
TICK_SECONDS = 5.0


def run_tree(xml: str, actions: Models, conditions: list[str], init: dict[str, bool],
             volatile: list[str], chooser: Any, ticks: int, *, version: str = BUNDLED,
             driver: bool = False, **options: Any) -> Run:
    """:func:`btcpp_harness.run_tree` in BT.CPP ``version`` (a tag such as ``4.3.5``).

    4.8.2 runs in behaviortreepy unless ``driver`` (the driver built from the tag, to check
    the driver against the bindings). A driver is built on first use (minutes; see
    :mod:`btcpp_builds`). A ``blackboard`` is supported in behaviortreepy only."""
    if version == BUNDLED and not driver:
        return run_tree_bundled(xml, actions, conditions, init, volatile, chooser, ticks,
                                **options)
    if options.get("blackboard") is not None:
        raise TypeError(f"a blackboard is supported only under BT.CPP {BUNDLED}")
    path = driver_for(version)
    return run_tree_bundled(xml, actions, conditions, init, volatile, chooser, ticks,
                            factory=lambda: PipeFactory(path), **options)


class _Node:
    """A leaf as the harness's callbacks see it: ``name()`` and ``uid()``."""

    __slots__ = ("_name", "_uid")

    def __init__(self, name: str, uid: int) -> None:
        self._name, self._uid = name, uid

    def name(self) -> str:
        return self._name

    def uid(self) -> int:
        return self._uid


class PipeFactory:
    """The part of ``behaviortreepy.BehaviorTreeFactory`` the harness uses (the three leaf
    registrations and ``create_tree_from_text``), over one driver process. BT.CPP's refusals
    come back as ``RuntimeError`` with BT.CPP's message, as from the bindings."""

    def __init__(self, driver: Path) -> None:
        self._proc: subprocess.Popen[bytes] | None = subprocess.Popen(
            [str(driver)], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self._callbacks: dict[tuple[str, str], Callable[[Any], Any]] = {}

    def register_simple_action(self, aid: str, tick: Callable[[Any], Any]) -> None:
        self._register("S", aid, {"s": tick})

    def register_simple_stateful_action(self, aid: str, start: Callable[[Any], Any],
                                        running: Callable[[Any], Any],
                                        halted: Callable[[Any], Any]) -> None:
        self._register("A", aid, {"s": start, "r": running, "h": halted})

    def register_simple_condition(self, cid: str, tick: Callable[[Any], Any]) -> None:
        self._register("C", cid, {"c": tick})

    def create_tree_from_text(self, xml: str, blackboard: Any = None) -> "PipeTree":
        if blackboard is not None:
            raise TypeError("the driver takes no blackboard")
        data = xml.encode()
        self._send(f"X {len(data)}\n".encode() + data)
        self._expect_ok()
        return PipeTree(self)

    # -- plumbing
    def _register(self, kind: str, nid: str, callbacks: dict[str, Callable[[Any], Any]]) -> None:
        if any(c in nid for c in " \n"):
            raise RuntimeError(f"a leaf ID with whitespace: {nid!r}")
        self._send(f"{kind} {nid}\n".encode())
        self._expect_ok()
        for k, fn in callbacks.items():
            self._callbacks[(k, nid)] = fn

    def _send(self, data: bytes) -> None:
        assert self._proc is not None and self._proc.stdin is not None
        self._proc.stdin.write(data)
        self._proc.stdin.flush()

    def _line(self) -> str:
        assert self._proc is not None and self._proc.stdout is not None
        raw = self._proc.stdout.readline()
        if not raw:
            code = self._proc.wait()
            raise RuntimeError(f"the BT.CPP driver exited (status {code})")
        return raw.decode().rstrip("\n")

    def _expect_ok(self) -> None:
        answer = self._line()
        if answer != "OK":
            raise RuntimeError(answer.removeprefix("ERR "))

    def tick(self) -> SimpleNamespace:
        """One root tick, answering the leaf callbacks; the root's status (``.name``)."""
        self._send(b"T\n")
        calls = 0
        proc, fired = self._proc, []

        def fire() -> None:
            fired.append(True)
            if proc is not None:
                proc.kill()
        watchdog = threading.Timer(TICK_SECONDS, fire)
        watchdog.start()
        try:
            return self._answer(calls)
        except RuntimeError:
            if fired:
                self._kill()
                raise RuntimeError(f"{ENDLESS} in {TICK_SECONDS:g} s") from None
            raise
        finally:
            watchdog.cancel()

    def _answer(self, calls: int) -> SimpleNamespace:
        """The leaf callbacks of one tick, until it ends."""
        while True:
            line = self._line()
            kind, _, rest = line.partition(" ")
            if kind == "E":
                return SimpleNamespace(name=rest)
            if kind == "X":
                raise RuntimeError(rest)
            uid, nid, name = rest.split(" ", 2)
            calls += 1
            if calls > TICK_CALLBACKS:
                self._kill()
                raise RuntimeError(f"{ENDLESS} after {TICK_CALLBACKS} leaf callbacks")
            status = self._callbacks[(kind, nid)](_Node(name, int(uid)))
            self._send(b".\n" if kind == "h" else f"{_LETTER[status.name]}\n".encode())

    def _kill(self) -> None:
        """End a driver that is inside a tick at once (it waits for a callback's answer)."""
        proc, self._proc = self._proc, None
        if proc is not None:
            proc.kill()
            proc.wait()
            for pipe in (proc.stdin, proc.stdout):
                if pipe is not None:
                    pipe.close()

    def close(self) -> None:
        """End the driver without destroying the tree (its halts are not part of a run)."""
        proc, self._proc = self._proc, None
        if proc is None:
            return
        try:
            assert proc.stdin is not None
            proc.stdin.write(b"Q\n")
            proc.stdin.close()
        except OSError:
            pass
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()

    def __del__(self) -> None:
        self.close()


class PipeTree:
    """The tree built in a driver: ``tick_exactly_once()`` as in the bindings (under 3.x the
    driver's ``tickRoot()``, which ticks the root once)."""

    def __init__(self, factory: PipeFactory) -> None:
        self._factory = factory

    def tick_exactly_once(self) -> SimpleNamespace:
        return self._factory.tick()

    def __del__(self) -> None:
        self._factory.close()
