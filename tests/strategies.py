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

# attributes: keys are identifiers, values any text without a newline (quotes, spaces,
# parentheses, braces, backslashes included: the printer must quote and escape them)
_ATTRS = st.lists(st.tuples(st.sampled_from(["name", "num_attempts", "goal", "_x", "code"]),
                            st.text(st.characters(blacklist_characters="\n\r",
                                                  blacklist_categories=("Cs",)), max_size=8)),
                  max_size=3, unique_by=lambda kv: kv[0]).map(tuple)

library_trees = st.recursive(
    st.one_of(NAMES.map(Leaf), st.builds(Leaf, NAMES, _ATTRS.filter(bool))),
    lambda kids: st.builds(lambda k, a, cs: Node(k, tuple(cs), a),
                           st.sampled_from([SEQUENCE, "Sequence", "RetryUntilSuccessful",
                                            "Parallel"]),
                           _ATTRS, st.lists(kids, min_size=1, max_size=3)),
    max_leaves=12)

formulas = st.recursive(
    st.one_of(st.sampled_from([L.TRUE, L.FALSE]), st.sampled_from(
        ["GotoA_s", "AtA", "unknown", "Picked_f"]).map(L.Atom)),
    lambda sub: st.one_of(
        st.builds(L.Not, sub), st.builds(L.Next, sub), st.builds(L.Finally, sub),
        st.builds(L.Globally, sub),
        st.builds(L.Binary, st.sampled_from(L.BINARY_OPS), sub, sub)),
    max_leaves=12)
