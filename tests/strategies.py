"""Hypothesis strategies for trees and formulas."""

from hypothesis import strategies as st

from smtbt import logic as L
from smtbt.tree import FALLBACK, SEQUENCE, Hole, Leaf, Node

NAMES = st.sampled_from(["GotoA", "GotoB", "AtA", "Picked", "x_1", "_y"])

trees = st.recursive(
    st.one_of(NAMES.map(Leaf), st.sampled_from(["Root", "A", "C"]).map(Hole)),
    lambda kids: st.builds(lambda k, cs: Node(k, tuple(cs)), st.sampled_from([SEQUENCE, FALLBACK]),
                           st.lists(kids, min_size=1, max_size=4)),
    max_leaves=20)

formulas = st.recursive(
    st.one_of(st.sampled_from([L.TRUE, L.FALSE]), st.sampled_from(
        ["GotoA_s", "AtA", "unknown", "Picked_f"]).map(L.Atom)),
    lambda sub: st.one_of(
        st.builds(L.Not, sub), st.builds(L.Next, sub), st.builds(L.Finally, sub),
        st.builds(L.Globally, sub),
        st.builds(L.Binary, st.sampled_from(L.BINARY_OPS), sub, sub)),
    max_leaves=12)
