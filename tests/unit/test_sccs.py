"""smtbt.ltl.sccs (Tarjan's SCCs, shared by the automata's pruning, SCC induction and the
abstract product) against networkx's strongly connected components on random graphs."""

from __future__ import annotations

import random

import networkx as nx

from smtbt.ltl.sccs import sccs


def test_the_components_are_networkx_ones_each_once_in_reverse_topological_order():
    for seed in range(300):
        rng = random.Random(seed)
        n = rng.randint(1, 40)
        succ = [sorted(rng.sample(range(n), rng.randint(0, min(n, 4)))) for _ in range(n)]
        got = sccs(range(n), lambda v: succ[v])
        graph = nx.DiGraph([(v, w) for v in range(n) for w in succ[v]])
        graph.add_nodes_from(range(n))
        assert sorted(map(sorted, got)) == sorted(map(sorted,
                                                      nx.strongly_connected_components(graph)))
        # Tarjan completes a component after every component it reaches
        done: set[int] = set()
        for comp in got:
            assert all(w in done or w in comp for v in comp for w in succ[v]), seed
            done |= set(comp)
