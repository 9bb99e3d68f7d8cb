"""List lines: sentences without final punctuation, read as if they had a period.

Manuals write steps as list lines ("Press the Start button", "Fill pot with water") that
end without a period. The grammar is trained on sentences that end with one, and teaching
it period-less sentences as a construction of their own cost WSJ accuracy (0.3 F1: the
root's expansions shift for every sentence). Instead both sides agree on one view: a
training tree without final punctuation gets a period under its top phrase, and a line to
parse gets one appended, which is taken out of the tree again before it is returned.
"""

from __future__ import annotations

from collections.abc import Sequence

from manualplan.trees import Nested, Tree

PERIOD = "."
# Tokens that end a sentence; closing quotes and brackets may follow them ("Start." '').
FINAL_PUNCTUATION = frozenset({".", "!", "?", ":", ";", "..."})
CLOSERS = frozenset({"''", "'", "-RRB-", "-RSB-", "-RCB-"})


def has_final_punctuation(words: Sequence[str]) -> bool:
    """Whether the words end a sentence with punctuation (closing quotes and brackets aside)."""
    for word in reversed(words):
        if word not in CLOSERS:
            return word in FINAL_PUNCTUATION
    return False


def punctuated(tree: Nested) -> Nested:
    """A (ROOT (X ...)) training tree whose words lack final punctuation, with (. .) as the
    last child of X; any other tree unchanged."""
    label, kids = tree
    if len(kids) != 1 or isinstance(kids[0], str) or has_final_punctuation(Tree(tree).words()):
        return tree
    top_label, top_kids = kids[0]
    return (label, [(top_label, list(top_kids) + [(PERIOD, [PERIOD])])])


def without_last_word(tree: Nested) -> Nested:
    """`tree` without its last word (and the phrases that held only that word)."""
    label, kids = tree
    last = kids[-1]
    if isinstance(last, str):
        return (label, kids[:-1])
    rest = without_last_word(last)
    return (label, kids[:-1] + ([rest] if rest[1] else []))

