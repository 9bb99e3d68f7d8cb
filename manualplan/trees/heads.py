"""Head finding with Collins' (1999) head rules, as Stanford's CollinsHeadFinder has them.

Tregex's default head finder; `head_children(tree)` gives, per node, the index of its head
child (-1 for leaves), computed once per tree and cached on it.
"""

from __future__ import annotations

from manualplan.trees.labels import PUNCTUATION_TAGS, basic_category
from manualplan.trees.tree import Tree

# category -> ordered rules; a rule is (direction, categories). Directions: "left" and
# "right" search by category, then by position; "leftdis"/"rightdis" by position first.
COLLINS_RULES: dict[str, tuple[tuple[str, tuple[str, ...]], ...]] = {
    "ADJP": (("left", ("NNS", "QP", "NN", "$", "ADVP", "JJ", "VBN", "VBG", "ADJP", "JJR", "NP",
                       "JJS", "DT", "FW", "RBR", "RBS", "SBAR", "RB")),),
    "ADVP": (("right", ("RB", "RBR", "RBS", "FW", "ADVP", "TO", "CD", "JJR", "JJ", "IN", "NP",
                        "JJS", "NN")),),
    "CONJP": (("right", ("CC", "RB", "IN")),),
    "FRAG": (("right", ()),),
    "INTJ": (("left", ()),),
    "LST": (("right", ("LS", ":")),),
    "NAC": (("left", ("NN", "NNS", "NNP", "NNPS", "NP", "NAC", "EX", "$", "CD", "QP", "PRP", "VBG",
                      "JJ", "JJS", "JJR", "ADJP", "FW")),),
    "NX": (("left", ()),),
    "PP": (("right", ("IN", "TO", "VBG", "VBN", "RP", "FW")),),
    "PRN": (("left", ()),),
    "PRT": (("right", ("RP",)),),
    "QP": (("left", ("$", "IN", "NNS", "NN", "JJ", "RB", "DT", "CD", "NCD", "QP", "JJR", "JJS")),),
    "RRC": (("right", ("VP", "NP", "ADVP", "ADJP", "PP")),),
    "S": (("left", ("TO", "IN", "VP", "S", "SBAR", "ADJP", "UCP", "NP")),),
    "SBAR": (("left", ("WHNP", "WHPP", "WHADVP", "WHADJP", "IN", "DT", "S", "SQ", "SINV", "SBAR",
                       "FRAG")),),
    "SBARQ": (("left", ("SQ", "S", "SINV", "SBARQ", "FRAG")),),
    "SINV": (("left", ("VBZ", "VBD", "VBP", "VB", "MD", "VP", "S", "SINV", "ADJP", "NP")),),
    "SQ": (("left", ("VBZ", "VBD", "VBP", "VB", "MD", "VP", "SQ")),),
    "UCP": (("right", ()),),
    "VP": (("left", ("TO", "VBD", "VBN", "MD", "VBZ", "VB", "VBG", "VBP", "AUX", "AUXG", "VP",
                     "ADJP", "NN", "NNS", "NP")),),
    "WHADJP": (("left", ("CC", "WRB", "JJ", "ADJP")),),
    "WHADVP": (("right", ("CC", "WRB")),),
    "WHNP": (("left", ("WDT", "WP", "WP$", "WHADJP", "WHPP", "WHNP")),),
    "WHPP": (("right", ("IN", "TO", "FW")),),
    "X": (("right", ()),),
    "NP": (("rightdis", ("NN", "NNP", "NNPS", "NNS", "NX", "POS", "JJR")), ("left", ("NP",)),
           ("rightdis", ("$", "ADJP", "PRN")), ("right", ("CD",)),
           ("rightdis", ("JJ", "JJS", "RB", "QP"))),
    "TYPO": (("left", ()),),
    "EDITED": (("left", ()),),
    "XS": (("right", ("IN",)),),
}
# Stanford's CollinsHeadFinder raises for a category without rules; a matcher must not,
# so such phrases (ROOT, the unlabelled root, odd parser labels) take their leftmost child.
DEFAULT_RULE = ("left", ())


def _locate(cats: list[str], direction: str, wanted: tuple[str, ...]) -> int:
    n = len(cats)
    if direction == "left":
        for c in wanted:
            for i in range(n):
                if cats[i] == c:
                    return i
    elif direction == "right":
        for c in wanted:
            for i in range(n - 1, -1, -1):
                if cats[i] == c:
                    return i
    elif direction == "leftdis":
        for i in range(n):
            if cats[i] in wanted:
                return i
    elif direction == "rightdis":
        for i in range(n - 1, -1, -1):
            if cats[i] in wanted:
                return i
    return -1


def _coordination_fix(head: int, tree: Tree, kids: tuple[int, ...], cats: list[str]) -> int:
    # Collins: a head right after CC/CONJP moves to the conjunct before it, unless that
    # one is punctuation (Stanford's loop never advances, so punctuation just blocks it).
    if head >= 2 and cats[head - 1] in ("CC", "CONJP"):
        candidate = kids[head - 2]
        if not (tree.is_preterminal(candidate) and tree.labels[candidate] in PUNCTUATION_TAGS):
            return head - 2
    return head


def head_child_position(tree: Tree, node: int) -> int:
    """Position (0-based, among the children) of `node`'s head child; -1 for a leaf."""
    kids = tree.children[node]
    if not kids:
        return -1
    if len(kids) == 1:
        return 0
    mother = basic_category(tree.labels[node])
    if mother.startswith("@"):
        mother = mother[1:]
    rules = COLLINS_RULES.get(mother, (DEFAULT_RULE,))
    cats = [basic_category(tree.labels[k]) for k in kids]
    for r, (direction, wanted) in enumerate(rules):
        i = _locate(cats, direction, wanted)
        if i >= 0:
            return _coordination_fix(i, tree, kids, cats)
        if r == len(rules) - 1:
            return 0 if direction.startswith("left") else len(kids) - 1
    return 0  # pragma: no cover - every rule list is non-empty


_UNKNOWN = -2


def _head_table(tree: Tree) -> list[int]:
    return [_UNKNOWN] * len(tree.labels)


def head_child(tree: Tree, node: int) -> int:
    """The node index of `node`'s head child (-1 for a leaf), worked out on first use and
    cached on the tree (a pattern usually asks about a few phrases, not all of them)."""
    table = tree.memo("collins_heads", _head_table)
    h = table[node]
    if h == _UNKNOWN:
        p = head_child_position(tree, node)
        h = table[node] = -1 if p < 0 else tree.children[node][p]
    return h


def head_children(tree: Tree) -> tuple[int, ...]:
    """Per node, the node index of its head child (-1 for leaves)."""
    return tuple(head_child(tree, n) for n in range(len(tree.labels)))


def head_word(tree: Tree, node: int) -> int:
    """The leaf reached by following head children down from `node`."""
    h = head_child(tree, node)
    while h >= 0:
        node, h = h, head_child(tree, h)
    return node
