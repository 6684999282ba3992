"""One budget per command: a deadline (``--time-limit``) and a memory budget (``--max-memory``)
that every phase answers to, and the one line that says where a limit stopped it.

A :class:`Budget` is made once by the CLI and handed down (``args.budget``; the compiler and
lint take it as a parameter): nothing here is global. Each phase runs inside
:meth:`Budget.phase`, which names it ("compiling the tree") and says how far it got (a
callable, asked only when a line is printed). Inside, :meth:`Budget.check` is the cheap test a
loop calls: one clock read, and the process's resident memory (``/proc/self/statm``) at most
every :data:`MEMORY_EVERY` seconds; past a limit it raises :class:`LimitReached`.

Not every loop can check (one step of a phase may itself be long: a control path over a huge
counter range, a Z3 call), so :meth:`Budget.watch` adds a backstop: a thread that looks at the
clock and the memory every :data:`MEMORY_EVERY` seconds and, :data:`GRACE` seconds past the
deadline (or at once past the memory budget), raises the same :class:`LimitReached` in the main
thread through a signal (SIGUSR1); if the command is still alive :data:`HARD_GRACE` seconds
after that (stuck in C code), the line is printed and the process exits with status 4. The
backstop fires only inside a phase: printing a verdict that was reached in time is not cut.

The engines keep their own ``Options.time_limit`` (they stop with verdict *unknown* and say
so): a command gives them :meth:`Budget.remaining`.
"""

from __future__ import annotations

import contextlib
import gc
import os
import signal
import sys
import threading
import time
from typing import Callable, Iterator

from .errors import SmtbtError

EXIT_LIMIT = 4            # the exit status of a command a limit stopped (docs: README)
MEMORY_EVERY = 0.1        # seconds between two reads of the resident memory
GRACE = 0.3               # the backstop fires this long after the deadline
HARD_GRACE = 2.0          # ... and exits the process this long after firing, if still alive
MEMORY_SHARE = 0.5        # the default --max-memory: this share of the machine's memory

Progress = Callable[[], str]


class LimitReached(SmtbtError):
    """A time or memory limit stopped a phase: ``kind`` ("time" or "memory"), the limit as
    text, the phase and how far it got. The CLI prints it as one line, exit status 4."""

    def __init__(self, kind: str, limit: str, phase: str, how_far: str = "") -> None:
        self.kind = kind
        self.limit = limit
        self.phase = phase
        self.how_far = how_far
        super().__init__(f"{kind} limit ({limit}) reached while {phase}"
                         + (f": {how_far}" if how_far else ""))


def memory_total() -> int | None:
    """The machine's memory in bytes (``MemTotal`` of ``/proc/meminfo``), None if unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def default_max_memory() -> int | None:
    """``--max-memory``'s default: :data:`MEMORY_SHARE` of the machine's memory."""
    total = memory_total()
    return None if total is None else int(total * MEMORY_SHARE)


_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def resident_memory() -> int | None:
    """This process's resident memory in bytes (``/proc/self/statm``), None if unknown."""
    try:
        with open("/proc/self/statm", encoding="ascii") as f:
            return int(f.read().split()[1]) * _PAGE
    except (OSError, ValueError, IndexError):
        return None


def seconds_text(s: float) -> str:
    return f"{s:g} s"


def bytes_text(n: int) -> str:
    for unit, size in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n} B"


def in_finalizer(frame) -> bool:
    """Whether Python code is running inside a ``__del__`` (Z3 frees its objects there) or a
    garbage-collector callback (``gc.callbacks``: hypothesis times collections there), where
    an exception is printed as "Exception ignored" and dropped."""
    callbacks = {getattr(callback, "__code__", None) for callback in gc.callbacks}
    while frame is not None:
        if frame.f_code.co_name == "__del__" or frame.f_code in callbacks:
            return True
        frame = frame.f_back
    return False


class Budget:
    """The limits of one command and where it is: see the module doc.

    ``time_limit`` seconds from ``start`` (default: now; the CLI passes the time it started),
    ``max_memory`` bytes of resident memory; None: no such limit. ``clock`` is for tests.
    """

    def __init__(self, time_limit: float | None = None, max_memory: int | None = None, *,
                 start: float | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self.start = clock() if start is None else start
        self.time_limit = time_limit
        self.deadline = None if time_limit is None else self.start + time_limit
        self.max_memory = max_memory
        self._phases: list[tuple[str, Progress | None]] = []
        self._next_memory = 0.0
        self.where_stopped: str | None = None   # the phase an exception left, with how far
        self.fired: LimitReached | None = None  # what the backstop raised, if it did
        self._raised = False

    # -- where the command is -------------------------------------------------------------
    @contextlib.contextmanager
    def phase(self, name: str, progress: Progress | None = None) -> Iterator[Budget]:
        """Run a phase under the limits: ``name`` says what it does ("compiling the tree"),
        ``progress()`` how far it got. The innermost phase an exception leaves is kept
        (:attr:`where_stopped`) for the line that reports an interrupt."""
        self._phases.append((name, progress))
        try:
            self.check()            # a phase begun past a limit stops at once, named
            yield self
        except BaseException:
            if self.where_stopped is None:
                self.where_stopped = self.where()
            raise
        finally:
            self._phases.pop()

    @property
    def current(self) -> str | None:
        top = self._phases[-1:]
        return top[0][0] if top else None

    def where(self) -> str:
        """The current phase and how far it got, as "compiling the tree: 12 locations"."""
        top = self._phases[-1:]
        if not top:
            return "starting"
        name, progress = top[0]
        how = _ask(progress)
        return name + (f": {how}" if how else "")

    def elapsed(self) -> float:
        return self.clock() - self.start

    def remaining(self) -> float | None:
        """Seconds left before the deadline (never below 0), None without a time limit."""
        return None if self.deadline is None else max(self.deadline - self.clock(), 0.0)

    # -- the limits -----------------------------------------------------------------------
    def check(self) -> None:
        """Raise :class:`LimitReached` past the deadline or the memory budget (cheap: call it
        in a loop; the memory is read at most every :data:`MEMORY_EVERY` seconds)."""
        if self.fired is not None:           # the backstop's raise was swallowed somewhere
            raise self.fired
        now = self.clock()
        if self.deadline is not None and now >= self.deadline:
            raise self.reached("time")
        if self.max_memory is not None and now >= self._next_memory:
            self._next_memory = now + MEMORY_EVERY
            rss = resident_memory()
            if rss is not None and rss > self.max_memory:
                raise self.reached("memory")

    def reached(self, kind: str) -> LimitReached:
        """The :class:`LimitReached` for the current phase."""
        limit = seconds_text(self.time_limit or 0) if kind == "time" else \
            bytes_text(self.max_memory or 0)
        top = self._phases[-1:]           # one read: the backstop's thread asks too
        name, progress = top[0] if top else ("running", None)
        return LimitReached(kind, limit, name, _ask(progress))

    def over(self, grace: float = 0.0) -> str | None:
        """Which limit is passed ("time" ``grace`` seconds after the deadline, "memory"), if
        any."""
        if self.deadline is not None and self.clock() >= self.deadline + grace:
            return "time"
        if self.max_memory is not None:
            rss = resident_memory()
            if rss is not None and rss > self.max_memory:
                return "memory"
        return None

    def interrupted_line(self) -> str:
        """What Ctrl-C prints: when, in which phase and how far it got."""
        where = self.where_stopped or self.where()
        return f"smtbt: interrupted after {self.elapsed():.1f} s while {where}"

    # -- the backstop ---------------------------------------------------------------------
    @contextlib.contextmanager
    def watch(self, hard_exit: bool = True) -> Iterator[Budget]:
        """The backstop (module doc) for the duration of the block; only in the main thread,
        and only if there is a limit. ``hard_exit``: exit the process when the raise did not
        end the phase in time (the CLI's choice; a library caller passes False)."""
        if (self.deadline is None and self.max_memory is None) or \
                threading.current_thread() is not threading.main_thread():
            yield self
            return
        done = threading.Event()
        main = threading.main_thread().ident

        def handler(signum: int, frame) -> None:
            if self._raised or self.fired is None or not self._phases:
                return
            if in_finalizer(frame):          # would be dropped: the watcher sends it again
                return
            self._raised = True
            raise self.fired

        def watcher() -> None:
            fired_at = None
            while not done.wait(MEMORY_EVERY):
                if not self._phases and self.fired is None:
                    continue
                if self.fired is None:
                    kind = self.over(GRACE)
                    if kind is None:
                        continue
                    self.fired = self.reached(kind)
                    fired_at = time.monotonic()
                if not self._phases:
                    continue
                if not self._raised:
                    signal.pthread_kill(main, signal.SIGUSR1)
                elif hard_exit and fired_at is not None and \
                        time.monotonic() - fired_at > HARD_GRACE:
                    sys.stderr.write(f"smtbt: {self.fired}\n")
                    sys.stderr.flush()
                    os._exit(EXIT_LIMIT)

        old = signal.signal(signal.SIGUSR1, handler)
        thread = threading.Thread(target=watcher, name="smtbt-limits", daemon=True)
        thread.start()
        try:
            with _data_limit(self.max_memory):
                yield self
        finally:
            done.set()
            thread.join()
            signal.signal(signal.SIGUSR1, old)

    def memory_error(self) -> LimitReached:
        """What a MemoryError under the memory budget means (the allocation that
        :func:`_data_limit` refused), at the phase it left."""
        where = self.where_stopped or self.where()
        name, _, how = where.partition(": ")
        return LimitReached("memory", bytes_text(self.max_memory or 0), name, how)


@contextlib.contextmanager
def _data_limit(max_memory: int | None) -> Iterator[None]:
    """The kernel refuses allocations past ``max_memory`` of data (RLIMIT_DATA: the heap and
    private writable mappings, at least the resident memory): a single allocation in C, which
    no check and no signal handler can interrupt, then fails with MemoryError instead of
    swapping. Restored afterwards."""
    try:
        import resource
        soft, hard = resource.getrlimit(resource.RLIMIT_DATA)
    except (ImportError, OSError, ValueError):
        yield
        return
    lower = max_memory is not None and (soft == resource.RLIM_INFINITY or max_memory < soft)
    if lower and hard != resource.RLIM_INFINITY:
        lower = max_memory <= hard
    if lower:
        try:
            resource.setrlimit(resource.RLIMIT_DATA, (max_memory, hard))
        except (OSError, ValueError):
            lower = False
    try:
        yield
    finally:
        if lower:
            resource.setrlimit(resource.RLIMIT_DATA, (soft, hard))


def phase(budget: Budget | None, name: str, progress: Progress | None = None):
    """``budget.phase(name, progress)``, or nothing without a budget (a library call)."""
    if budget is None:
        return contextlib.nullcontext()
    return budget.phase(name, progress)


def _ask(progress: Progress | None) -> str:
    if progress is None:
        return ""
    try:
        return progress()
    except Exception:   # a progress text is never worth a second error
        return ""
