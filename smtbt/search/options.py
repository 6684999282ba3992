"""The options of a synthesis search (:class:`SearchOptions`), in a module of their own so
that the CLI can build its parser without importing the search (``smtbt check`` starts
faster: every command's parser is built at start-up)."""

from __future__ import annotations

from dataclasses import dataclass

from .value import Weights


@dataclass(frozen=True)
class SearchOptions:
    """Every constant of the search; the defaults are measured by ``scripts/bench_synth.py``
    (``docs/synthesis.md``)."""

    seed: int = 1
    time_limit: float = 60.0
    max_leaves: int = 12
    deepen: bool = True                # iterative deepening on the leaves (deepen.py)
    engine: str = "explicit"
    values: str = "default"            # "default" | "paper" | "simulator" (a baseline)
    weights: Weights = Weights()
    uct_c: float = 0.1
    penalty: float | None = 0.0
    refute: bool = True
    prefixes: bool = True              # refute by bad prefixes before the holes too
    static: bool = True
    transposition: bool = True
    stutter: bool = True
    lookahead: bool = True             # expand a child valued without a verifier call at once
    cover: bool = True                 # prune candidates that cannot hold the spec's nodes
    inline: bool = True
    macros: bool = True                # add backchained subtrees as productions (macros.py)
    symmetry: bool = True              # one candidate per renaming of indices (symmetry.py)
    split: bool = True                 # the cover rule's case split (constants.py)
    phases: bool = True                # the grammar's paper-shaped part in turns (deepen.py)
    slice: int = 64                    # iterations per turn of the whole grammar's deepening
    part_slice: int = 512              # ... and of its paper-shaped part's (cheaper ones)
    jobs: int = 1
    progress: float = 1.0              # weight of simulate.fits in the children's prior
    width: int | None = 1              # children simulated per visit (None: all, the paper)
    max_candidates: int | None = None  # stop after this many generated candidates
    solver_timeout: float | None = None  # seconds per Z3 query (symbolic engine)
    max_states: int = 2_000_000        # explicit engine: states before it says unknown
    backend: str = "local"             # where jobs > 1 run: "local" (loky) | "dask"
    scheduler: str | None = None       # dask: the scheduler's address (tcp://, tls://)
