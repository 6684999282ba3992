"""Repair: the tree with the fewest edits to a given one that satisfies the spec (issue 11).

:func:`repair` searches edit scripts (:mod:`.edits`) by number of edits, guided by where the
counterexamples run (:mod:`.localize`); :mod:`.xml_patch` writes the result back into the
user's XML file, changing only the edited elements.
"""

from .edits import Edit, apply, describe
from .search import Outcome, RepairOptions, repair

__all__ = ["Edit", "Outcome", "RepairOptions", "apply", "describe", "repair"]
