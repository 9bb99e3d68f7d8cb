"""The method's own action-object extraction (Hung & Yoshimi), as a peer to measure against.

    from seed_method import extract_from_tree
    pairs = extract_from_tree(nltk_tree)      # [ActionObject(action="Place", nouns=("cup",)), ...]

A faithful reimplementation of the paper's algorithm ("Removing Indirect Action", "Searching
Action and Object", "Action-Object Extraction Algorithm"), independent of manualplan's rules:

1. Prune every subtree matching the Tsurgeon pattern `S=node >> VP` (an S dominated by a VP:
   the dependent clause "to fill with hot water"). As Tsurgeon's `prune`, a parent left with no
   children is pruned too.
2. In the top-level VP subtree, every verb leaf (a preterminal tagged VB*) in order is an
   action; its word as written is the action.
3. Its object: the last noun (NN*) of the first NP among the verb's following siblings, else
   the first noun in the first PP sibling that has one, else none.
4. The paper's improvement: an NP object keeps its last two nouns ("coffee", "cup"); the last
   is the head.

Where the paper is silent, the simplest reading is taken, and said here:
- "the top-level VP" is the shallowest VP (the leftmost on a tie), so a VP inside an SBAR before
  the main clause ("If it is on, press...") is not taken for it.
- a verb's siblings are those after it ("its following noun").
- every VB* leaf of the VP counts, participles too ("filtered or bottled water" tagged VBN gives
  two more actions): the algorithm loops over "each verb_leaf_node found in VP_subtree".
- labels are compared exactly, as a Tregex label without `@`: `S-ADV` is not `S`.
It works on nltk trees (the method used Stanford's); `to_plan` turns its pairs into a
manualplan Plan so that both tools are scored by the same `manualplan.plan.evaluate`.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from nltk import Tree as NltkTree

NOUN_TAGS = frozenset({"NN", "NNS", "NNP", "NNPS"})
VERB_TAGS = frozenset({"VB", "VBD", "VBG", "VBN", "VBP", "VBZ"})
OBJECT_NOUNS = 2          # the paper's two-noun improvement; 1 is the algorithm as first given


@dataclass(frozen=True)
class ActionObject:
    """One extracted pair: the verb as written and the object's nouns (head last; () = none)."""

    action: str
    nouns: tuple[str, ...] = ()

    @property
    def head(self) -> str | None:
        return self.nouns[-1] if self.nouns else None


# -- step 1: remove indirect actions ------------------------------------------------------

def prune_dependent_clauses(tree: NltkTree) -> NltkTree | None:
    """A copy of `tree` without its `S=node >> VP` subtrees; None if nothing is left."""
    def rebuild(node, under_vp: bool):
        if isinstance(node, str):
            return node
        label = node.label()
        if under_vp and label == "S":
            return None
        inside = under_vp or label == "VP"
        kids = [k for k in (rebuild(child, inside) for child in node) if k is not None]
        if not kids and len(node):
            return None           # Tsurgeon prunes a parent its prune leaves empty
        return NltkTree(label, kids)
    return rebuild(tree, False)


# -- steps 2-4: search actions and objects ------------------------------------------------

def top_level_vp(tree: NltkTree) -> NltkTree | None:
    """The shallowest VP subtree (leftmost on a tie), or None."""
    queue = deque([tree])
    while queue:
        node = queue.popleft()
        if node.label() == "VP":
            return node
        queue.extend(child for child in node if isinstance(child, NltkTree))
    return None


def _is_preterminal(node) -> bool:
    return isinstance(node, NltkTree) and len(node) == 1 and isinstance(node[0], str)


def _nouns(node: NltkTree) -> list[str]:
    return [sub[0] for sub in node.subtrees(_is_preterminal) if sub.label() in NOUN_TAGS]


def object_nouns(following: Sequence, keep: int = OBJECT_NOUNS) -> tuple[str, ...]:
    """The object among a verb's following siblings: NP's last nouns, else a PP's first noun."""
    subtrees = [s for s in following if isinstance(s, NltkTree)]
    for sibling in subtrees:
        if sibling.label() == "NP":
            nouns = _nouns(sibling)
            if nouns:
                return tuple(nouns[-keep:])
            break             # only the first NP sibling is looked at
    for sibling in subtrees:
        if sibling.label() == "PP":
            nouns = _nouns(sibling)
            if nouns:
                return (nouns[0],)
    return ()


def extract_action_objects(tree: NltkTree, keep: int = OBJECT_NOUNS) -> list[ActionObject]:
    """Every (verb, object) pair of the top-level VP of an already pruned tree."""
    vp = top_level_vp(tree)
    if vp is None:
        return []
    pairs = []
    for position in vp.treepositions():
        node = vp[position]
        if not (_is_preterminal(node) and node.label() in VERB_TAGS):
            continue
        parent = vp[position[:-1]] if position else None
        following = list(parent)[position[-1] + 1:] if parent is not None else []
        pairs.append(ActionObject(node[0], object_nouns(following, keep)))
    return pairs


def extract_from_tree(tree: NltkTree, keep: int = OBJECT_NOUNS) -> list[ActionObject]:
    """The whole method on one parse tree: prune, then search."""
    pruned = prune_dependent_clauses(tree)
    return [] if pruned is None else extract_action_objects(pruned, keep)


# -- scoring with manualplan's own evaluator ---------------------------------------------

def to_plan(pairs_by_sentence: Iterable[tuple[int, Sequence[ActionObject]]], source: str):
    """The pairs as a manualplan Plan (action = the verb lowercased, object head = last noun),
    so that `manualplan.plan.evaluate.score_plan` scores the peer exactly as it scores us."""
    from manualplan.plan.model import ActionKind, ObjectRef, Plan, Step

    steps = []
    for sentence, pairs in pairs_by_sentence:
        for n, pair in enumerate(pairs, 1):
            obj = None
            if pair.nouns:
                obj = ObjectRef(head=pair.head.lower(), modifiers=tuple(pair.nouns[:-1]),
                                text=" ".join(pair.nouns))
            steps.append(Step(id=f"{sentence}.{n}", sentence=sentence, action=pair.action.lower(),
                              kind=ActionKind.OTHER, verb=pair.action, object=obj,
                              rule="seed_method"))
    return Plan(source=source, title=None, steps=tuple(steps),
                parser={"name": "seed_method", "model": ""})
