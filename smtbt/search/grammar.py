"""Search grammars: files of BT productions (``grammars/*.grammar``) bound to a mission.

The paper's search space (Hong et al., Fig. 2) is a context-free grammar whose terminals are
the mission's actions and conditions; candidates are sentential forms, i.e. trees with holes
(:class:`smtbt.tree.Hole`). The grammar is data, so a user can change the search space, and a
mission may name its own file (the ``grammar`` key). The format is documented at the top of
``grammars/paper.grammar``.

Besides parsing, this module offers one language-preserving transformation, :func:`inline`:
non-terminals whose productions are all single terminals (``A``, ``C``) are substituted into
the other rules, so ``Root ::= (? C Root)`` becomes one production per condition. The language
is unchanged; what changes is that the search never builds (and never verifies) the
intermediate candidates ``(? <C> <Root>)``.
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass
from pathlib import Path

import lark
from lark.exceptions import UnexpectedInput

from ..errors import MissionError, SyntaxError_
from ..mission import Mission
from ..resources import folder
from ..tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Tree, holes

DEFAULT_GRAMMAR = "paper.grammar"

_LARK = r"""
start: rule*
rule: NAME "::=" alt ("|" alt)*
?alt: "(" OP alt+ ")"  -> node
    | NAME             -> name
    | CLASS            -> klass
OP: "->" | "?"
CLASS: "@actions" | "@conditions"
NAME: /[A-Za-z_][A-Za-z0-9_]*/
COMMENT: /#[^\n]*/
%import common.WS
%ignore WS
%ignore COMMENT
"""


@dataclass(frozen=True, slots=True)
class Production:
    """``symbol ::= rhs``; ``rhs`` is a tree whose holes are the non-terminals it introduces."""

    symbol: str
    rhs: Tree

    @property
    def terminal(self) -> bool:
        """A non-terminal -> terminal rule (the paper's V2 "terminal expansion")."""
        return not holes(self.rhs)


@dataclass(frozen=True)
class Grammar:
    """A search grammar bound to a mission's names: productions per non-terminal."""

    start: str
    rules: tuple[tuple[str, tuple[Production, ...]], ...]
    source: str = "<grammar>"

    def productions(self, symbol: str) -> tuple[Production, ...]:
        return self._by_symbol[symbol]

    @property
    def symbols(self) -> tuple[str, ...]:
        return tuple(s for s, _ in self.rules)

    @functools.cached_property
    def _by_symbol(self) -> dict[str, tuple[Production, ...]]:
        return dict(self.rules)

    @property
    def min_leaves(self) -> dict[str, int]:
        """Fewest leaves of any terminal tree derived from each symbol (a fixpoint)."""
        return self._minimal[0]

    def smallest(self, symbol: str) -> Production:
        """A production starting a smallest derivation (strict improvements only: acyclic)."""
        return self._minimal[1][symbol]

    @functools.cached_property
    def _minimal(self) -> tuple[dict[str, int], dict[str, Production]]:
        inf = 10 ** 9
        best = {s: inf for s in self.symbols}
        arg: dict[str, Production] = {}
        changed = True
        while changed:
            changed = False
            for s, prods in self.rules:
                for p in prods:
                    n = _leaf_cost(p.rhs, best)
                    if n < best[s]:
                        best[s], arg[s], changed = n, p, True
        return best, arg


def _leaf_cost(t: Tree, best: dict[str, int]) -> int:
    if isinstance(t, Hole):
        return best[t.symbol]
    if isinstance(t, Leaf):
        return 1
    return sum(_leaf_cost(c, best) for c in t.children)


class _Build(lark.Transformer):
    def node(self, children: list) -> tuple:
        return ("node", str(children[0]), tuple(children[1:]))

    def name(self, children: list) -> tuple:
        t = children[0]
        return ("name", str(t), t.line, t.column)

    def klass(self, children: list) -> tuple:
        t = children[0]
        return ("class", str(t)[1:], t.line, t.column)

    def rule(self, children: list) -> tuple:
        t = children[0]
        return (str(t), t.line, t.column, tuple(children[1:]))

    def start(self, children: list) -> list:
        return children


@functools.cache
def _parser() -> lark.Lark:
    return lark.Lark(_LARK, parser="lalr", propagate_positions=True)


def parse_grammar(text: str, mission: Mission, source: str = "<grammar>") -> Grammar:
    """Parse a grammar file and bind it to ``mission``; errors name the line and the cause."""
    try:
        raw = _Build().transform(_parser().parse(text))
    except UnexpectedInput as e:
        raise SyntaxError_(f"grammar: unexpected input {e.get_context(text).splitlines()[0]!r}",
                           source=source, line=e.line if e.line > 0 else None,
                           column=e.column if e.column > 0 else None) from None
    if not raw:
        raise SyntaxError_("grammar: no rules", source=source)
    symbols = [r[0] for r in raw]
    for (s, line, col, _), seen in zip(raw, itertools.accumulate(([x] for x in symbols),
                                                                 initial=[])):
        if s in seen:
            raise SyntaxError_(f"grammar: {s!r} has two rules", source=source, line=line,
                               column=col)
        if mission.is_action(s) or mission.is_condition(s):
            raise SyntaxError_(f"grammar: non-terminal {s!r} is a node name of mission "
                               f"{mission.name!r}", source=source, line=line, column=col)
    nonterminals = set(symbols)

    def alts(item: tuple) -> list[Tree]:
        tag = item[0]
        if tag == "class":
            names = ([a.name for a in mission.actions] if item[1] == "actions"
                     else list(mission.conditions))
            return [Leaf(n) for n in names]
        if tag == "name":
            n = item[1]
            if n in nonterminals:
                return [Hole(n)]
            if not (mission.is_action(n) or mission.is_condition(n)):
                raise SyntaxError_(f"grammar: {n!r} is neither a non-terminal nor a node of "
                                   f"mission {mission.name!r}", source=source, line=item[2],
                                   column=item[3])
            return [Leaf(n)]
        kind = SEQUENCE if item[1] == "->" else FALLBACK
        options = [alts(c) for c in item[2]]
        return [Node(kind, combo) for combo in itertools.product(*options)]

    rules = []
    for s, line, col, items in raw:
        prods: list[Production] = []
        for item in items:
            for rhs in alts(item):
                p = Production(s, rhs)
                if p not in prods:
                    prods.append(p)
        if not prods:
            raise SyntaxError_(f"grammar: {s!r} has no productions (no actions or conditions?)",
                               source=source, line=line, column=col)
        rules.append((s, tuple(prods)))
    g = Grammar(symbols[0], tuple(rules), source)
    unproductive = [s for s, n in g.min_leaves.items() if n >= 10 ** 9]
    if unproductive:
        raise SyntaxError_(f"grammar: {', '.join(unproductive)} derive no finite tree",
                           source=source)
    return g


def load_grammar(mission: Mission, path: str | Path | None = None) -> Grammar:
    """The mission's grammar: ``path``, else the mission's ``grammar`` key, else the paper's."""
    if path is None and mission.grammar:
        base = Path(mission.source).parent
        path = base / mission.grammar
    if path is None:
        text = folder("grammars").joinpath(DEFAULT_GRAMMAR).read_text("utf-8")
        return parse_grammar(text, mission, f"grammars/{DEFAULT_GRAMMAR}")
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise MissionError(f"cannot read grammar file: {e}", source=str(path)) from None
    return parse_grammar(text, mission, str(path))


def inline(g: Grammar) -> Grammar:
    """Substitute terminal-only non-terminals (``A``, ``C``) into every other rule.

    Derivations of the result correspond one to one to derivations of ``g`` with the
    terminal-only steps taken eagerly, so the language is unchanged. The start symbol is never
    inlined.
    """
    simple = {s: [p.rhs for p in prods] for s, prods in g.rules
              if s != g.start and all(p.terminal for p in prods)}
    if not simple:
        return g

    def subst(t: Tree) -> list[Tree]:
        if isinstance(t, Hole) and t.symbol in simple:
            return list(simple[t.symbol])
        if isinstance(t, Node):
            return [Node(t.kind, c) for c in itertools.product(*(subst(x) for x in t.children))]
        return [t]

    rules = []
    for s, prods in g.rules:
        if s in simple:
            continue
        out: list[Production] = []
        for p in prods:
            for rhs in subst(p.rhs):
                q = Production(s, rhs)
                if q not in out:
                    out.append(q)
        rules.append((s, tuple(out)))
    return Grammar(g.start, tuple(rules), g.source + " (inlined)")
