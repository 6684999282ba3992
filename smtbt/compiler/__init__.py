"""The two compilers of (mission, tree) pairs into a :class:`smtbt.system.System`.

:func:`compile_system` is the one entry: the mission's semantics record
(:mod:`smtbt.semantics`) names its compiler in :data:`COMPILERS`. The package sits above
:mod:`smtbt.system` (the types), which imports no compiler.
"""

from __future__ import annotations

from typing import Callable

from ..limits import Budget
from ..mission import Mission
from ..nodes.custom import use_mission_nodes
from ..system import System
from ..tree import Tree
from .library import compile_library
from .paper import compile_paper

Compile = Callable[[Mission, Tree, "str | None", "Budget | None"], System]

# by :attr:`smtbt.semantics.Semantics.compiler`
COMPILERS: dict[str, Compile] = {"paper": compile_paper, "library": compile_library}


def compile_system(mission: Mission, tree: Tree, source: str | None = None,
                   budget: Budget | None = None) -> System:
    """Compile a tree for a mission under its semantics; bad trees are a :class:`CompileError`.

    ``budget``: the command's limits (:mod:`smtbt.limits`); the compiler runs as its phase
    "compiling the tree" and checks it as it goes (:class:`~smtbt.limits.LimitReached`)."""
    use_mission_nodes(mission.custom_nodes, mission.rules.node_facts)   # its [nodes.*], release
    return COMPILERS[mission.rules.compiler](mission, tree, source, budget)

