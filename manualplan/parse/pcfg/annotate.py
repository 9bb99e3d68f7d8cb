"""Klein & Manning (2003) state splits on plain Penn-Treebank trees, and their removal.

An annotated label is `BASE^PARENT~MARK~MARK`: `^` carries the parent's base label
(vertical markovization, order 2, on phrases and on tags), `~` the extra splits. Neither
character occurs in Penn-Treebank labels, so `base_label` recovers the original exactly.

Splits (K&M's names): TAG-PA, UNARY-INTERNAL (~U), UNARY-DT, UNARY-RB, SPLIT-AUX (~BE,
~HAVE, and ours ~LET: "let" takes a bare clause, "Let the oil cool", which a verb with an
object and a predicate, "Wipe the tray dry", would otherwise swallow; instruction F1 95.91
-> 96.41, WSJ 85.31 -> 85.36), SPLIT-CC (~BUT, ~AMP), SPLIT-% (~PCT), SPLIT-VP (VP by its head verb's tag),
POSS-NP (~POS), BASE-NP (~B), DOMINATES-V (~V), GAPPED-S (~G: an S with no NP subject,
which is exactly what imperatives and purpose clauses look like); and one of ours, ~PPC on a
preposition whose complement is a PP ("up to the line", "out of the tank"): without it the
particles of manuals ("push the lever down", "switch the heater off at the wall") took
those words as particles too (instruction F1 95.62 -> 96.00, WSJ unchanged).
"""

from __future__ import annotations

from manualplan.trees import Nested

_BE = frozenset("be is are was were am been being 's 're 'm ai".split())
_HAVE = frozenset("have has had having 've 'd".split())
_LET = frozenset("let lets letting".split())
_VERB_TAGS = frozenset("VB VBD VBG VBN VBP VBZ MD".split())
_FINITE = frozenset("VBD VBP VBZ".split())
# Phrases whose "dominates a verb" bit K&M found informative.
_DOMINATES_V = frozenset("NP PP ADJP ADVP SBAR S SINV SQ UCP FRAG PRN QP".split())


def base_label(label: str) -> str:
    """The Penn-Treebank label an annotated one came from: `NP^S~B` -> `NP`."""
    for i, ch in enumerate(label):
        if ch == "^" or ch == "~":
            return label[:i]
    return label


def is_preterminal(node: Nested) -> bool:
    """Whether a nested node is a tag over a single word."""
    return not isinstance(node, str) and len(node[1]) == 1 and isinstance(node[1][0], str)


def annotate(tree: Nested, vertical: int = 2) -> Nested:
    """`tree` (rooted ROOT, plain labels) with every split applied; leaves unchanged.

    `vertical` is the markov order of phrases: 2 adds the parent, 3 also the grandparent.
    """
    label, kids = tree
    return (label, [_annotate(k, label, "", vertical) for k in kids])


def _annotate(node: Nested, parent: str, grandparent: str, vertical: int) -> Nested:
    if isinstance(node, str):
        return node
    label, kids = node
    if is_preterminal(node):
        return (_tag_label(label, kids[0], parent, grandparent, only_child=False), kids)
    only_child = len(kids) == 1
    # Marks the corpus reader already made (NP~TMP) come first.
    marks: list[str] = label.split("~")[1:]
    label = base_label(label)
    temporal_head = _temporal_head(kids) if "TMP" in marks else -1
    if label == "VP":
        head = _vp_head_tag(kids)
        if head:
            marks.append(head)
    if label == "NP":
        if not isinstance(kids[-1], str) and kids[-1][0] == "POS":
            marks.append("POS")
        elif all(is_preterminal(k) for k in kids):
            marks.append("B")

    if label == "S" and not any(not isinstance(k, str) and k[0] == "NP" for k in kids):
        marks.append("G")
    if only_child and not is_preterminal(kids[0]):
        marks.append("U")
    if label in _DOMINATES_V and _dominates_verb(node):
        marks.append("V")
    # A preposition whose complement is a PP ("up to the line", "out of the tank"): a few
    # words, which an ordinary preposition's counts would drown.
    takes_pp = label == "PP" and any(not isinstance(k, str) and k[0] == "PP" for k in kids)
    new_kids = []
    for index, k in enumerate(kids):
        if is_preterminal(k):
            tag = _tag_label(k[0], k[1][0], label, parent, only_child)
            if takes_pp and k[0] == "IN":
                tag += "~PPC"
            new_kids.append((tag + "~TMP" if index == temporal_head else tag, k[1]))
        else:
            new_kids.append(_annotate(k, label, parent, vertical))
    context = f"^{parent}^{grandparent}" if vertical >= 3 and grandparent else f"^{parent}"
    annotated = label + context + "".join("~" + m for m in marks)
    return (annotated, new_kids)


def _tag_label(tag: str, word: str, parent: str, grandparent: str, only_child: bool) -> str:
    marks: list[str] = []
    lower = word.lower()
    if tag == "IN" and grandparent:
        # SPLIT-IN: a preposition of a noun's PP, a verb's PP, a subordinator, ...
        marks.append(grandparent)
    if tag.startswith("VB") or tag == "AUX":
        if lower in _BE:
            marks.append("BE")
        elif lower in _HAVE:
            marks.append("HAVE")
        elif lower in _LET:
            marks.append("LET")
    elif tag == "CC":
        if lower == "but":
            marks.append("BUT")
        elif word == "&":
            marks.append("AMP")
    elif word == "%":
        marks.append("PCT")
    if only_child and tag in ("DT", "RB"):
        marks.append("U")
    return f"{tag}^{parent}" + "".join("~" + m for m in marks)


def _temporal_head(kids: list[Nested]) -> int:
    """The head noun of a temporal NP (its last noun child), marked too in K&M's TMP-NP."""
    for index in range(len(kids) - 1, -1, -1):
        if is_preterminal(kids[index]) and kids[index][0].startswith("NN"):
            return index
    return -1


def _vp_head_tag(kids: list[Nested]) -> str | None:
    """The VP's head verb class: the leftmost verb/TO/MD child (finite tags collapse to VBF)."""
    for k in kids:
        if isinstance(k, str):
            continue
        tag = k[0]
        if tag in _VERB_TAGS or tag == "TO":
            return "VBF" if tag in _FINITE else tag
    for k in kids:
        if not isinstance(k, str) and k[0] == "VP":
            return _vp_head_tag(k[1])
    return None


def _dominates_verb(node: Nested) -> bool:
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, str):
            continue
        if is_preterminal(n):
            if n[0] in _VERB_TAGS:
                return True
            continue
        stack.extend(n[1])
    return False


def deannotate(tree: Nested) -> Nested:
    """Every label back to its Penn-Treebank base (binarization nodes must be removed first)."""
    if isinstance(tree, str):
        return tree
    label, kids = tree
    return (base_label(label), [deannotate(k) for k in kids])
