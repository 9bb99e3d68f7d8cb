"""Penn Treebank label conventions, as Stanford's PennTreebankLanguagePack has them."""

from __future__ import annotations

from functools import lru_cache

# Characters that start an annotation (function tag, index, parent mark) after a category.
ANNOTATION_CHARS = frozenset("-=|#^~_[")
PUNCTUATION_TAGS = frozenset({"''", "``", "-LRB-", "-RRB-", ".", ":", ","})


@lru_cache(maxsize=65536)
def basic_category(label: str) -> str:
    """`NP-SBJ-1` -> `NP`; a label that starts with an annotation character keeps up to the
    same character again (`-NONE-`, `-LRB-` stay whole), as Stanford's basicCategory does."""
    opening = ""
    for i, ch in enumerate(label):
        if ch in ANNOTATION_CHARS:
            if i == 0:
                opening = ch
            elif opening and ch == opening:
                opening = ""
            else:
                return label[:i]
    return label
