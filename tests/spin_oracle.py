"""Spin as an independent oracle: export the system to Promela, ``spin -a``, gcc once, then
``./pan -a -N name`` per claim (Holzmann, *The SPIN Model Checker*, 2003).

A claim that pan cannot finish (search depth or memory limit, or any output we cannot read) is
an error, never "holds".
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from smtbt import logic as L
from smtbt.export.promela import NONE_ATOM, Names, shift, to_promela
from smtbt.export.script_tables import data_system
from smtbt.system import System

# -DNOREDUCE: the model is one process, so partial-order reduction buys nothing; turning it
# off removes one moving part. -DMEMLIM (MB): pan stops and says so rather than swap.
DEFINES = ["-DNOREDUCE", "-DMEMLIM=2048", "-DVECTORSZ=4096"]
# The C compiler for pan.c. pan's search is cheap next to compiling it: a 1,322-transition
# model's pan.c (6.7 MB with its tables) takes gcc -O0 10.8 s and tcc 0.25 s, and pan runs
# 0.03 s a claim. tcc (Debian `tcc`) is used where installed, gcc -O0 otherwise;
# SMTBT_SPIN_CC names one. test_promela checks that both give pan the same verdicts.
CC = os.environ.get("SMTBT_SPIN_CC") or ("tcc" if shutil.which("tcc") else "gcc")


def cflags(cc: str) -> list[str]:
    """The flags for compiling pan.c with ``cc`` (gcc: -O0, as -O2 costs more than it saves)."""
    return ["-w", *DEFINES] if cc == "tcc" else ["-O0", "-w", *DEFINES]
DEPTH = 200_000        # pan -m: deeper searches fail loudly ("max search depth too small")
HASH = 20              # pan -w: 2^20 slots; a collision costs time, never correctness
_ERRORS = re.compile(r"errors: (\d+)")
_VIOLATION = ("acceptance cycle", "assertion violated", "end state in claim reached")
_OWN_ASSERT = re.compile(r"assertion violated 0 ")
_INCOMPLETE = ("max search depth too small", "out of memory", "Search not completed",
               "aborting", "pan: reached -DMEMLIM bound")


class SpinFailed(AssertionError):
    """Spin, gcc or pan failed, or pan did not finish the search."""


def spin_available() -> bool:
    return shutil.which("spin") is not None and shutil.which(CC) is not None


def require_spin() -> None:
    if not spin_available():
        pytest.skip("spin or gcc is not installed")


def _run(cmd: list[str], cwd: Path, timeout: float) -> str:
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise SpinFailed(f"{' '.join(cmd)}: timed out after {timeout} s") from None
    out = p.stdout + p.stderr
    if p.returncode != 0:
        raise SpinFailed(f"{' '.join(cmd)} exited {p.returncode}:\n{out[-3000:]}")
    return out


def compile_model(model: str, workdir: Path, timeout: float = 300, cc: str = CC) -> Path:
    """Write ``model``, run ``spin -a`` and the C compiler in ``workdir``; return the pan
    binary."""
    (workdir / "model.pml").write_text(model)
    _run(["spin", "-a", "model.pml"], workdir, timeout)
    _run([cc, *cflags(cc), "-o", "pan", "pan.c"], workdir, timeout)
    return workdir / "pan"


def run_pan(workdir: Path, name: str, timeout: float = 300) -> subprocess.CompletedProcess:
    """pan's acceptance-cycle search for claim ``name``, as run_claim reads it."""
    try:
        return subprocess.run(["./pan", "-a", "-n", f"-m{DEPTH}", f"-w{HASH}", "-N", name],
                              cwd=workdir, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise SpinFailed(f"pan -N {name}: timed out after {timeout} s") from None


def run_claim(workdir: Path, name: str, timeout: float = 300) -> bool:
    """True iff pan finds no acceptance cycle for claim ``name`` (the claim holds)."""
    p = run_pan(workdir, name, timeout)
    out = p.stdout + p.stderr
    m = _ERRORS.findall(out)
    if len(m) != 1:
        raise SpinFailed(f"pan -N {name}: no single 'errors: N' line (exit {p.returncode}):\n"
                         f"{out[-3000:]}")
    errors = int(m[0])
    if errors:
        # An acceptance cycle, an assertion of a safety claim (Spin writes those as
        # assert(!(...))) or the end of the claim is a definite violation; pan stops there
        # ("Search not completed"). The model's own assert(false) ("no event enabled") means
        # the model is broken.
        if not any(k in out for k in _VIOLATION) or _OWN_ASSERT.search(out):
            raise SpinFailed(f"pan -N {name}: an error that is not an acceptance cycle:\n"
                             f"{out[-3000:]}")
        return False
    for bad in _INCOMPLETE:
        if bad in out:
            raise SpinFailed(f"pan -N {name} did not finish ({bad}):\n{out[-3000:]}")
    if p.returncode != 0:
        raise SpinFailed(f"pan -N {name} exited {p.returncode}:\n{out[-3000:]}")
    return errors == 0


def spot_never_claim(system: System, name: str, formula: L.Formula) -> str:
    """A named never claim for ``formula`` (moved to Spin's positions by the exporter's T),
    translated by Spot instead of Spin: for claims where Spin's own LTL translation is
    exponential (e.g. the negated alarm spec). pan still does the model checking."""
    from spot_oracle import spot  # imported with its SWIG warnings silenced

    names = Names(system)

    def text(f: L.Formula) -> str:
        if isinstance(f, L.Const):
            return "1" if f.value else "0"
        if isinstance(f, L.Atom):
            expr = "(ev == none)" if f == NONE_ATOM else names.atom(f.name)
            return '"' + expr + '"'
        if isinstance(f, L.Not):
            return f"!{text(f.arg)}"
        if isinstance(f, L.Binary) and f.op in ("&", "|", "U", "R"):
            return f"({text(f.left)} {f.op} {text(f.right)})"
        raise TypeError(f"not a shifted NNF formula: {f!r}")

    aut = spot.translate(spot.formula("!" + text(shift(formula))), "BA", "sbacc")
    claim = aut.to_str("spin")
    assert claim.startswith("never {"), claim[:40]
    return f"never {name} {{" + claim[len("never {"):]


def spin_verdicts(system: System, claims: dict[str, L.Formula], timeout: float = 300,
                  translator: str = "spin", cc: str = CC) -> dict[str, bool]:
    """Per claim name: True iff Spin says the formula holds on every run of ``system``.

    ``translator="spot"``: the never claims are made by Spot (:func:`spot_never_claim`) rather
    than by Spin's ``ltl`` translation; the model and pan's search are the same.
    """
    require_spin()
    # a data atom is a bool of the model, for Spin's translation and for Spot's
    system = data_system(system, claims, "the promela export")
    if translator == "spin":
        model = to_promela(system, claims)
    elif translator == "spot":
        model = to_promela(system, {}) + "".join(
            "\n" + spot_never_claim(system, n, f) for n, f in claims.items())
    else:
        raise ValueError(f"unknown translator {translator!r}")
    with tempfile.TemporaryDirectory(prefix="smtbt-spin-") as d:
        work = Path(d)
        compile_model(model, work, timeout, cc)
        return {name: run_claim(work, name, timeout) for name in claims}
