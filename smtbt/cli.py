"""The ``smtbt`` command line: argparse -> library calls -> text or JSON.

Every error a user can cause becomes one line on stderr and exit status 2; a time or memory
limit that stops a phase (:mod:`smtbt.limits`), one line saying where and exit status 4.
"""

from __future__ import annotations

import time

STARTED = time.monotonic()      # --time-limit counts from here: the command's whole run

import argparse  # noqa: E402
import importlib  # noqa: E402
import sys  # noqa: E402

from . import __version__  # noqa: E402
from .commands import COMMANDS  # noqa: E402
from .commands.arguments import add_memory_arg  # noqa: E402
from .errors import SmtbtError  # noqa: E402
from .limits import EXIT_LIMIT, Budget, LimitReached, default_max_memory  # noqa: E402

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    """argparse that keeps ``--opt=--`` as the text ``--``.

    Python 3.11's argparse strips ``--`` from option values too, so ``--bt=--`` became an
    empty list that later code either crashed on or took for "option absent".
    """

    def _get_values(self, action, arg_strings):  # type: ignore[override]
        if action.option_strings and action.nargs is None and arg_strings == ["--"]:
            value = self._get_value(action, "--")
            self._check_value(action, value)
            return value
        return super()._get_values(action, arg_strings)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="smtbt",
        description="Synthesize and verify Behavior Trees against LTL specifications.")
    p.add_argument("--version", action="version", version=f"smtbt {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMANDS:
        try:
            module = importlib.import_module(f".commands.{name}", __package__)
        except ModuleNotFoundError as e:
            if e.name == f"{__package__}.commands.{name}":
                continue  # a command still being built
            raise
        module.register(sub)
    for command in sub.choices.values():
        if "--max-memory" not in command._option_string_actions:
            add_memory_arg(command)
    return p


def limit_json(args: argparse.Namespace, e: LimitReached, budget: Budget) -> None:
    """With ``--json``, a limit is one JSON object too (``check``'s verdict: unknown; synth's
    and repair's reason: time or memory)."""
    if not (getattr(args, "json", False) or getattr(args, "format", None) == "json"):
        return
    import json
    out: dict[str, object] = {"verdict": "unknown"} if args.command == "check" else \
        {"found": False} if args.command == "synth" else {}
    out.update(reason=str(e), seconds=round(budget.elapsed(), 4),
               limit={"kind": e.kind, "limit": e.limit, "phase": e.phase, "how_far": e.how_far})
    print(json.dumps(out))


def budget_of(args: argparse.Namespace, start: float | None = None) -> Budget:
    """The command's limits: its ``--time-limit`` (if it has one) from ``start``, and
    ``--max-memory`` (default: half the machine's memory)."""
    memory = getattr(args, "max_memory", None)
    return Budget(getattr(args, "time_limit", None),
                  memory if memory is not None else default_max_memory(),
                  start=start)


def main(argv: list[str] | None = None) -> int:
    start = STARTED if argv is None else time.monotonic()
    parser = build_parser()
    args = parser.parse_args(argv)
    args.budget = budget = budget_of(args, start)
    with budget.watch(hard_exit=argv is None):
        return _run(args, budget)


def _run(args: argparse.Namespace, budget: Budget) -> int:
    try:
        return int(args.run(args) or 0)
    except LimitReached as e:
        limit_json(args, e, budget)
        print(f"smtbt: {e}", file=sys.stderr)
        return EXIT_LIMIT
    except SmtbtError as e:
        print(f"smtbt: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(budget.interrupted_line(), file=sys.stderr)
        return EXIT_INTERRUPTED
    except RecursionError:
        print("smtbt: error: input nested too deeply", file=sys.stderr)
        return EXIT_BAD_INPUT
    except MemoryError:
        if budget.max_memory is not None:     # the budget refused an allocation
            print(f"smtbt: {budget.memory_error()}", file=sys.stderr)
            return EXIT_LIMIT
        print("smtbt: error: out of memory", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:
        return 0
    except Exception as e:  # an internal error: still one line, still status 2
        from .commands.signals import is_interrupt
        if budget.fired is not None:   # the backstop's raise, surfacing as another error
            print(f"smtbt: {budget.fired}", file=sys.stderr)   # (ctypes wraps it in Z3 calls)
            return EXIT_LIMIT
        if is_interrupt(e):   # Ctrl-C inside a Z3 call's argument conversion
            print(budget.interrupted_line(), file=sys.stderr)
            return EXIT_INTERRUPTED
        print(f"smtbt: internal error: {type(e).__name__}: {e} "
              f"(please report it with the command line)", file=sys.stderr)
        return EXIT_BAD_INPUT


def entry() -> None:
    """The ``smtbt`` command: :func:`main`; after an interrupt, quiet about the finalizers the
    interrupt left half done (Z3's ``AstRef.__del__`` at shutdown prints "Exception ignored
    in ..." with a traceback; the one line already said what happened). Not in :func:`main`,
    which a program may call and go on. The collector is tuned for one run
    (:mod:`smtbt.collector`)."""
    from . import collector
    collector.for_one_run()
    code = main()
    if code == EXIT_INTERRUPTED:
        sys.unraisablehook = lambda unraisable: None
    if code == EXIT_LIMIT:
        # a limit stopped a phase midway: what it built is garbage, and freeing it object by
        # object (GBs of them, or Z3's) could take longer than the limit itself
        import os
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


if __name__ == "__main__":  # pragma: no cover
    entry()
