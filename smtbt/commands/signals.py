"""Signals in a long command: Ctrl-C noted and reported with what the engine was doing
(:class:`StatusLine`), or turned into a request to stop at the next iteration
(:func:`stop_on_signals`, for the searches)."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import sys
import threading
import time
from typing import Callable, Iterator

from ..limits import in_finalizer


def is_interrupt(e: BaseException) -> bool:
    """Ctrl-C, also when it struck while ctypes converted a Z3 call's arguments: ctypes then
    raises ``ArgumentError("argument N: KeyboardInterrupt: ")`` instead."""
    import ctypes
    return isinstance(e, KeyboardInterrupt) or (
        isinstance(e, ctypes.ArgumentError) and "KeyboardInterrupt" in str(e))


PLAIN_EVERY = 10.0     # seconds between two progress lines when stderr is not a terminal

# the engines' progress texts, in words for people (in status lines, and in the line of an
# interrupt or a limit; ``--json``'s limit keeps the phase's words too)
_PLAIN = (
    (r"explicit: (\d+) reachable states; translating the spec into an automaton",
     r"\1 states of the tree explored; preparing the spec"),
    (r"explicit: (\d+) reachable states", r"\1 states of the tree explored"),
    (r"explicit: (\d+) product states", r"\1 states explored against the spec"),
    (r"bmc: no lasso up to bound (\d+)", r"no counterexample of up to \1 steps"),
    (r"scc-induction: paths of (\d+) steps checked",
     r"looking for a proof (paths of \1 steps checked)"),
    (r"[a-z-]+: (proved|undecided|.*)$", r"looking for a proof"),
)


def plain(text: str) -> str:
    """An engine's progress text in plain words ("bmc: no lasso up to bound 12" -> "no
    counterexample of up to 12 steps")."""
    for pattern, words in _PLAIN:
        m = re.fullmatch(pattern, text)
        if m:
            return m.expand(words)
    return text


def plain_every() -> float:
    """Seconds between two plain progress lines (``SMTBT_PROGRESS_EVERY``, default
    :data:`PLAIN_EVERY`; the tests shorten it)."""
    try:
        return max(float(os.environ.get("SMTBT_PROGRESS_EVERY", PLAIN_EVERY)), 0.0)
    except ValueError:
        return PLAIN_EVERY


class PlainLines:
    """Progress for a log (stderr not a terminal): one plain line, at most every
    :func:`plain_every` seconds and only once that long has passed, with no carriage return
    nor escape sequence, so that a CI log shows a long run is alive."""

    def __init__(self, label: str) -> None:
        self.label = label
        self.every = plain_every()
        self.t0 = time.perf_counter()
        self.last = self.t0
        self.lock = threading.Lock()

    def __call__(self, text: Callable[[], str]) -> None:
        with self.lock:         # the engine and the ticking thread (StatusLine.ticking)
            now = time.perf_counter()
            if now - self.last >= self.every:
                self.last = now
                sys.stderr.write(f"{self.label}: {now - self.t0:.0f} s: {text()}\n")
                sys.stderr.flush()


class StatusLine:
    """What a long check is doing, as one line rewritten on a terminal's stderr, or as a
    plain line every 10 s (:class:`PlainLines`) when stderr is not a terminal.

    Called with the engine's progress texts (``Options.progress``); on a terminal writes at
    most ten times a second, and always remembers the last text, which an interrupted command
    reports.
    """

    def __init__(self, label: str) -> None:
        self.label = label
        self.noted = False          # a SIGINT arrived (see :meth:`noting_ctrl_c`)
        self.text = "starting"
        self.t0 = time.perf_counter()
        self.shown = 0.0
        self.tty = sys.stderr.isatty()
        self.lines = None if self.tty else PlainLines(label)

    def __call__(self, text: str) -> None:
        if self.noted:              # the interrupt was swallowed (a finalizer): raise it again
            raise KeyboardInterrupt
        self.text = text
        now = time.perf_counter()
        if self.tty and now - self.shown >= 0.1:
            self.shown = now
            sys.stderr.write(f"\r\033[K{self.label}: {now - self.t0:6.1f} s  {plain(text)}")
            sys.stderr.flush()
        elif self.lines is not None:
            self.lines(lambda: plain(text))

    def clear(self) -> None:
        if self.tty and self.shown:
            sys.stderr.write("\r\033[K")
            sys.stderr.flush()

    @contextlib.contextmanager
    def ticking(self) -> Iterator[None]:
        """For a log (stderr not a terminal): a plain line every :func:`plain_every` seconds
        for the duration of the block even while the engine is silent (one solver call of a
        symbolic check took 25 s without a report); on a terminal, nothing more. The lines
        are written from a daemon thread, which ends with the block."""
        if self.lines is None:
            yield
            return
        done = threading.Event()
        lines = self.lines

        def tick() -> None:
            while not done.wait(min(1.0, max(lines.every / 4, 0.01))):
                lines(lambda: plain(self.text))
        thread = threading.Thread(target=tick, name="smtbt-progress", daemon=True)
        thread.start()
        try:
            yield
        finally:
            done.set()
            thread.join()

    @contextlib.contextmanager
    def noting_ctrl_c(self) -> Iterator[None]:
        """Ctrl-C raises KeyboardInterrupt as usual, and is also noted here.

        Python drops an exception raised inside a finalizer ("Exception ignored in ...
        AstRef.__del__"): a SIGINT that lands while Z3 objects are freed is lost, and the
        check would go on. Noted, it is raised again at the engine's next progress report,
        and a check that returns after it counts as interrupted (``noted``). A SIGINT that
        lands inside a finalizer is delivered again 20 ms later (SIGALRM), outside it; after
        one, finalizers' errors are not printed (the process is being interrupted)."""
        if threading.current_thread() is not threading.main_thread():
            with self.ticking():
                yield
            return

        def handler(signum: int, frame) -> None:
            self.noted = True
            # Z3 objects the interrupt leaves half made print "Exception ignored ... has no
            # attribute 'ctx'" when freed: the one line saying "interrupted" is the report
            sys.unraisablehook = lambda unraisable: None
            if in_finalizer(frame):
                # raising here would be dropped: try again in 20 ms, outside it
                signal.setitimer(signal.ITIMER_REAL, 0.02)
                return
            raise KeyboardInterrupt

        old = signal.signal(signal.SIGINT, handler)
        old_alarm = signal.signal(signal.SIGALRM, handler)
        try:
            with self.ticking():
                yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGINT, old)
            signal.signal(signal.SIGALRM, old_alarm)

    def interrupted(self, phase: str | None = None, elapsed: float | None = None) -> int:
        """Report an interruption with the last thing the engine said, as every phase does
        (:meth:`smtbt.limits.Budget.interrupted_line`): "interrupted after 2.5 s while
        ``phase``: what the engine said"; ``elapsed``: since the command's start (default:
        since this status line's). Exit status 130."""
        self.clear()
        seconds = time.perf_counter() - self.t0 if elapsed is None else elapsed
        said = plain(self.text)
        where = f"while {phase}: {said}" if phase else f"({self.label}, {said})"
        print(f"smtbt: interrupted after {seconds:.1f} s {where}", file=sys.stderr)
        return 130


@contextlib.contextmanager
def stop_on_signals(stop: threading.Event) -> Iterator[None]:
    """SIGINT/SIGTERM set ``stop``: the search ends at the next iteration boundary, saves its
    checkpoint and reports the best candidate. A second signal interrupts at once."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: object) -> None:
        if stop.is_set():
            raise KeyboardInterrupt
        stop.set()

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)
