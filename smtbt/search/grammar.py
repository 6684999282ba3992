"""Search grammars: files of BT productions (``grammars/*.grammar``) bound to a mission.

The paper's search space (Hong et al., Fig. 2) is a context-free grammar whose terminals are
the mission's actions and conditions; candidates are sentential forms, i.e. trees with holes
(:class:`smtbt.tree.Hole`). The grammar is data, so a user can change the search space, and a
mission may name its own file (the ``grammar`` key). The format is documented at the top of
``grammars/paper.grammar`` and ``grammars/btcpp.grammar``.

A term may name any node kind of the library (:mod:`smtbt.nodes`) that :func:`grammar_kinds`
allows for the mission's semantics, with ports written ``key=value``:
``(RetryUntilSuccessful num_attempts=3 Root)``. Kinds, ports, their values and the number of
children are checked against the library; each error names file:line:col. The paper semantics
knows only ``->`` and ``?``, so a grammar naming another kind is refused for a paper mission.
A grammar in which a symbol derives itself through single-child nodes without adding a leaf
(``Root ::= (Inverter Root)``) is refused too: the leaf bound would not make the space finite.

Besides parsing, this module offers one language-preserving transformation, :func:`inline`:
non-terminals whose productions are all single terminals (``A``, ``C``) are substituted into
the other rules, so ``Root ::= (? C Root)`` becomes one production per condition. The language
is unchanged; what changes is that the search never builds (and never verifies) the
intermediate candidates ``(? <C> <Root>)``.
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass, field
from pathlib import Path

import lark
from lark.exceptions import UnexpectedInput

from ..errors import MissionError, SyntaxError_, did_you_mean
from ..mission import Mission
from ..nodes import LIBRARY, lookup, parse_port
from ..resources import folder
from ..semantics import REGISTRY, semantics_named
from ..tree import FALLBACK, SEQUENCE, Hole, Leaf, Node, Tree, holes

DEFAULT_GRAMMAR = "paper.grammar"
DEFAULT_GRAMMARS = {s.name: s.grammar for s in REGISTRY.values()}
# library entries a search grammar may not name: SubTree refers to another <BehaviorTree>,
# Precondition needs a script over the blackboard
NOT_IN_GRAMMARS = frozenset({"SubTree", "Precondition"} | {f"Switch{n}" for n in range(2, 7)}
                            | {"SkipUnlessUpdated", "WaitValueUpdate", "ManualSelector",
                               "AsyncSequence", "AsyncFallback"}
                            | {f"Loop{t}" for t in ("Int", "Bool", "Double", "String")})

_LARK = r"""
start: rule*
rule: NAME "::=" alt ("|" alt)*
?alt: "(" head port* alt+ ")"  -> node
    | NAME                     -> name
    | CLASS                    -> klass
head: OP | NAME
port: NAME "=" VALUE
OP: "->" | "?"
CLASS: "@actions" | "@conditions"
NAME: /[A-Za-z_][A-Za-z0-9_]*/
VALUE: /-?[A-Za-z0-9_.]+/ | /"[^"\n]*"/
COMMENT: /#[^\n]*/
%import common.WS
%ignore WS
%ignore COMMENT
"""


def grammar_kinds(semantics: str) -> frozenset[str]:
    """The node kinds a search grammar may name under ``semantics``: ``->`` and ``?`` for
    ``paper``; for ``btcpp`` also every control and decorator of the node library
    (:data:`smtbt.nodes.LIBRARY`) but SubTree."""
    paper = frozenset({SEQUENCE, FALLBACK})
    if not semantics_named(semantics).node_library:
        return paper
    return paper | frozenset(n for n, t in LIBRARY.items()
                             if t.category != "leaf" and n not in NOT_IN_GRAMMARS
                             and t.synthesis        # not a mission's [nodes.*]
                             and not t.refused)     # nor one the release does not register


def default_grammar(semantics: str) -> str:
    """The file name (in ``grammars/``) of the default search grammar of a semantics."""
    return DEFAULT_GRAMMARS.get(semantics, DEFAULT_GRAMMAR)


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
    # the interchangeable indices of the mission (smtbt.search.symmetry), set by the search
    symmetry: object = field(default=None, compare=False)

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
        head, rest = children[0], children[1:]
        ports = tuple(c[1:] for c in rest if c[0] == "port")
        kids = tuple(c for c in rest if c[0] != "port")
        return ("node", str(head), head.line, head.column, ports, kids)

    def head(self, children: list):
        return children[0]

    def port(self, children: list) -> tuple:
        k, v = children
        value = str(v)
        if value.startswith('"'):
            value = value[1:-1]
        return ("port", str(k), value, k.line, k.column)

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
    from ..syntax.common import lark_cache
    return lark.Lark(_LARK, parser="lalr", propagate_positions=True,
                     cache=lark_cache("search-grammar"))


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
        kind, attrs = _check_node(item, mission, source)
        options = [alts(c) for c in item[5]]
        return [Node(kind, combo, attrs) for combo in itertools.product(*options)]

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
    _check_unit_cycles(g, {s: (line, col) for s, line, col, _ in raw}, source)
    unproductive = [s for s, n in g.min_leaves.items() if n >= 10 ** 9]
    if unproductive:
        raise SyntaxError_(f"grammar: {', '.join(unproductive)} derive no finite tree",
                           source=source)
    return g


def _check_node(item: tuple, mission: Mission, source: str) -> tuple[str, tuple]:
    """The kind and attributes of a parsed node term, checked against the node library."""
    _, kind, line, col, ports, kids = item

    def fail(message: str, at_line: int = line, at_col: int = col) -> SyntaxError_:
        return SyntaxError_(f"grammar: {message}", source=source, line=at_line, column=at_col)

    allowed = grammar_kinds(mission.semantics)
    if kind not in allowed:
        if kind in LIBRARY and kind not in NOT_IN_GRAMMARS:
            raise fail(f"({kind} ...) is a BT.CPP node; mission {mission.name!r} has the "
                       f"{mission.semantics} semantics, which knows only -> and ? (use the "
                       f"paper grammar, or --semantics btcpp)")
        raise fail(f"unknown node kind {kind!r}{did_you_mean(kind, allowed)} (a grammar may "
                   f"name: {', '.join(sorted(allowed))})")
    ntype = lookup(kind)
    assert ntype is not None
    known = {p.name: p for p in ntype.ports}
    params: dict = {}
    seen: set[str] = set()
    for key, value, pl, pc in ports:
        if key in seen:
            raise fail(f"{kind}: port {key!r} given twice", pl, pc)
        seen.add(key)
        port = known.get(key)
        if port is None:
            raise fail(f"{kind}: unknown port {key!r}{did_you_mean(key, known)} (its ports: "
                       f"{', '.join(sorted(known)) or 'none'})", pl, pc)
        try:
            params[key] = parse_port(port, value)
        except ValueError as e:
            raise fail(f"{kind}: {e}", pl, pc) from None
    for port in ntype.ports:
        if port.name not in params:
            if port.default is None:
                raise fail(f"{kind} needs the port {port.name!r}")
            params[port.name] = port.default
    n = len(kids)
    if n < ntype.min_children or (ntype.max_children is not None and n > ntype.max_children):
        want = (f"exactly {ntype.min_children}" if ntype.min_children == ntype.max_children
                else f"at least {ntype.min_children}")
        raise fail(f"{kind} needs {want} child(ren), not {n}")
    problem = ntype.check(n, params, [False] * n)
    if problem:
        raise fail(f"{kind}: {problem}")
    attrs = tuple((k, v) for k, v, _, _ in ports)
    return kind, attrs


def _check_unit_cycles(g: Grammar, where: dict[str, tuple[int, int]], source: str) -> None:
    """Refuse a symbol that derives itself through productions that add no leaf (only
    single-child nodes above one hole): the leaf bound would leave the space infinite."""
    unit: dict[str, set[str]] = {}
    for s, prods in g.rules:
        for p in prods:
            hs = holes(p.rhs)
            if len(hs) == 1 and not any(isinstance(x, Leaf) for x in _tree_leaves(p.rhs)):
                unit.setdefault(s, set()).add(hs[0].symbol)
    for s in g.symbols:
        seen, stack = set(), list(unit.get(s, ()))
        while stack:
            t = stack.pop()
            if t == s:
                line, col = where[s]
                raise SyntaxError_(f"grammar: {s!r} derives itself without adding a leaf "
                                   f"(through single-child nodes): the leaf bound would not "
                                   f"make the search space finite", source=source, line=line,
                                   column=col)
            if t not in seen:
                seen.add(t)
                stack.extend(unit.get(t, ()))


def _tree_leaves(t: Tree):
    if isinstance(t, Node):
        for c in t.children:
            yield from _tree_leaves(c)
    else:
        yield t


def load_grammar(mission: Mission, path: str | Path | None = None) -> Grammar:
    """The mission's grammar: ``path``, else the mission's ``grammar`` key, else the default
    of its semantics (:func:`default_grammar`: the paper's, or ``btcpp.grammar``)."""
    if path is None and mission.grammar:
        base = Path(mission.source).parent
        path = base / mission.grammar
    if path is None:
        name = default_grammar(mission.semantics)
        text = folder("grammars").joinpath(name).read_text("utf-8")
        return parse_grammar(text, mission, f"grammars/{name}")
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
            return [Node(t.kind, c, t.attrs)
                    for c in itertools.product(*(subst(x) for x in t.children))]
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


# The paper's kinds and BT.CPP's reading of them (docs/semantics.md: under ``btcpp`` ``->``
# and ``?`` are ReactiveSequence and ReactiveFallback)
PAPER_SHAPED = frozenset({SEQUENCE, FALLBACK, "ReactiveSequence", "ReactiveFallback"})


def paper_shaped(g: Grammar) -> Grammar | None:
    """The sub-grammar of ``g`` whose productions use only the kinds of :data:`PAPER_SHAPED`,
    without ports: the paper's search space as ``g`` writes it (btcpp.grammar: its reactive
    productions and the leaves). None when that is all of ``g`` (the paper grammar: nothing
    to search first) or leaves some symbol without a finite tree (``g`` has no such core).
    Its language is a part of ``g``'s, so its answers are answers of ``g``."""

    def shaped(t: Tree) -> bool:
        if isinstance(t, Node):
            return t.kind in PAPER_SHAPED and not t.attrs and all(map(shaped, t.children))
        return True

    rules = tuple((s, tuple(p for p in prods if shaped(p.rhs))) for s, prods in g.rules)
    if all(len(a) == len(b) for (_, a), (_, b) in zip(rules, g.rules)):
        return None
    core = Grammar(g.start, rules, g.source + " (paper-shaped part)", g.symmetry)
    if any(not prods for _, prods in rules) or \
            any(n >= 10 ** 9 for n in core.min_leaves.values()):
        return None
    return core
