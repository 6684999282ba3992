"""Hints for common slips in trees and formulas, appended to the parser's one-line error.

Each hint recognises a slip people make (a file name without ``@``, an infix tree, Spin's
``[] <>``, English words for temporal operators) from the text alone; the error keeps the
parser's position, and text that shows none of them gets no hint.
"""

from __future__ import annotations

import re

_FILE = re.compile(r"\s*[\w./~-]+\.(bt|xml|py|txt|toml)\s*\Z")
_INFIX = re.compile(r"[\w)]\s*(->|\?)\s*[\w(]")
_WORDS = {"eventually": "F", "finally": "F", "always": "G", "globally": "G", "next": "X",
          "until": "U", "and": "&", "or": "|", "not": "!", "implies": "->"}


def tree_hint(text: str, source: str | None) -> str:
    if source and source.endswith(".py"):
        return ("; hint: a .py file is read only if smtbt exported it (a py_trees module is "
                "code): smtbt reads trees as .bt text, BehaviorTree.CPP .xml, or the py_trees "
                "modules it writes")
    if source in (None, "--bt") and _FILE.match(text):
        return f"; hint: to read the file, write @{text.strip()}"
    if _INFIX.search(text) and not text.lstrip().startswith("("):
        return ("; hint: trees are prefix s-expressions, the operator first: "
                "(-> GotoA Pickup), (? AtA GotoA)")
    return ""


def formula_hint(text: str) -> str:
    if "[]" in text or "<>" in text:
        return "; hint: Spin's [] is G and <> is F here (G F p for [] <> p)"
    words = [w for w in re.findall(r"[A-Za-z_]\w*", text) if w.lower() in _WORDS]
    if words:
        said = ", ".join(f"{_WORDS[w.lower()]} for {w}" for w in dict.fromkeys(words))
        return f"; hint: operators are symbols: {said}"
    if "=>" in text:
        return "; hint: implication is ->"
    return ""
