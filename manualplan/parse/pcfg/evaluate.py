"""Parser evaluation with evalb's conventions (COLLINS.prm).

Labelled brackets (label, start, end) over the non-punctuation tokens, as a multiset;
the root and preterminals are not brackets; punctuation tokens (gold tags `` '' . , :)
are deleted before spans are counted. Tag accuracy counts every token; exact match means
identical bracket multisets.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from manualplan.trees import Tree

PUNCTUATION_TAGS = frozenset({"``", "''", ".", ",", ":"})
ROOT_LABELS = frozenset({"ROOT", "TOP", ""})


def brackets(tree: Tree, punctuation: Sequence[bool]) -> Counter:
    """The labelled brackets of `tree`; `punctuation[k]` marks tokens evalb deletes."""
    # index of each token among the kept (non-punctuation) tokens
    kept_before = [0]
    for is_punct in punctuation:
        kept_before.append(kept_before[-1] + (0 if is_punct else 1))
    out: Counter = Counter()
    for i in range(len(tree)):
        if tree.is_leaf(i) or tree.is_preterminal(i) or tree.labels[i] in ROOT_LABELS:
            continue
        start = kept_before[tree.leaf_lo[i]]
        end = kept_before[tree.leaf_hi[i] + 1]
        if end > start:
            out[tree.labels[i], start, end] += 1
    return out


@dataclass(frozen=True)
class SentenceScore:
    """One sentence's counts against its gold tree: matched, gold and test brackets, tags,
    exact match."""

    matched: int
    gold: int
    test: int
    tags_correct: int
    tokens: int
    exact: bool
    imperative_verb: str | None    # the test tree's tag of the gold imperative verb, if any


def score_sentence(gold: Tree, test: Tree) -> SentenceScore:
    """Score `test` against `gold` (same words) by evalb's conventions."""
    gold_tags = [t for _, t in gold.tagged_words()]
    test_tags = [t for _, t in test.tagged_words()]
    if gold.words() != test.words():
        raise ValueError(f"tokens differ: {gold.words()} vs {test.words()}")
    punctuation = [t in PUNCTUATION_TAGS for t in gold_tags]
    g = brackets(gold, punctuation)
    t = brackets(test, punctuation)
    matched = sum((g & t).values())
    verb = imperative_verb(gold)
    return SentenceScore(matched, sum(g.values()), sum(t.values()),
                         sum(a == b for a, b in zip(gold_tags, test_tags)), len(gold_tags),
                         g == t, None if verb is None else test_tags[verb])


@dataclass(frozen=True)
class Evaluation:
    """A parser's scores on a test set: bracket P/R/F1, tag accuracy, exact match, speed."""

    name: str
    sentences: int
    precision: float
    recall: float
    f1: float
    tag_accuracy: float
    exact_match: float
    imperatives: int           # sentences whose gold tree is an imperative (`imperative_verb`)
    imperative_vb: float       # ... of which the parser tagged the imperative verb VB
    fallbacks: int
    seconds: float             # wall clock, parsing and scoring
    cpu_seconds: float = 0.0   # this process's CPU time (steadier on a shared machine)

    def report(self) -> str:
        """The scores as one line of text."""
        return (f"{self.name}: {self.sentences} sentences, P {self.precision:.2f} "
                f"R {self.recall:.2f} F1 {self.f1:.2f}, tags {self.tag_accuracy:.2f} %, "
                f"exact {self.exact_match:.2f} %{self._verbs()}, fallbacks {self.fallbacks}, "
                f"{self.sentences / max(self.seconds, 1e-9):.1f} sentences/s wall, "
                f"{self.sentences / max(self.cpu_seconds, 1e-9):.1f} /s CPU")

    def brief(self) -> str:
        """The accuracy figures alone, as one line (for a subset of a scored set)."""
        return (f"{self.name}: {self.sentences} sentences, F1 {self.f1:.2f}, "
                f"tags {self.tag_accuracy:.2f} %, exact {self.exact_match:.2f} %{self._verbs()}")

    def _verbs(self) -> str:
        # A set without imperatives (WSJ) has no such figure, not a score of 0 %.
        return (f", imperative verb VB {self.imperative_vb:.2f} % of {self.imperatives}"
                if self.imperatives else "")


def imperative_verb(gold: Tree) -> int | None:
    """The word index of a sentence's imperative verb, or None if it is no imperative.

    An imperative here is a root clause whose first VP (the first conjunct of a coordination)
    is headed by a VB: "Press the button", "Never touch it", "The next day, drain the tank",
    "If necessary, repeat the cycle"; not "You should descale it" (headed by MD).
    """
    clause = gold.children[0][0] if gold.children[0] else 0
    vp = next((k for k in gold.children[clause] if gold.labels[k] == "VP"), None)
    while vp is not None:
        head = gold.children[vp][0]
        if gold.labels[head] == "VP":
            vp = head
        elif gold.labels[head] == "VB" and gold.is_preterminal(head):
            return gold.leaf_lo[head]
        else:
            return None
    return None


def is_imperative(gold: Tree) -> bool:
    """Whether the gold tree is an imperative (see `imperative_verb`)."""
    return imperative_verb(gold) is not None


def evaluate(name: str, gold_trees: Sequence[Tree], parse: Callable[[list[str]], tuple[Tree, bool]]
             ) -> Evaluation:
    """Score `parse(tokens) -> (tree, fell_back)` against `gold_trees`."""
    return evaluate_groups(name, gold_trees, parse, {})[0]


def evaluate_groups(name: str, gold_trees: Sequence[Tree],
                    parse: Callable[[list[str]], tuple[Tree, bool]],
                    groups: dict[str, Callable[[Tree], bool]]) -> list[Evaluation]:
    """Score `parse` against `gold_trees` once: the whole set's Evaluation, then one for the
    gold trees each of `groups` selects (the constructions of a treebank, say), in order."""
    scores: list[tuple[SentenceScore, bool]] = []
    start, cpu_start = time.perf_counter(), time.process_time()
    for gold in gold_trees:
        tree, fell_back = parse(gold.words())
        scores.append((score_sentence(gold, tree), bool(fell_back)))
    seconds = time.perf_counter() - start
    cpu_seconds = time.process_time() - cpu_start
    out = [_summary(name, scores, seconds, cpu_seconds)]
    for group, selects in groups.items():
        chosen = [score for gold, score in zip(gold_trees, scores) if selects(gold)]
        share = len(chosen) / max(len(scores), 1)
        out.append(_summary(group, chosen, seconds * share, cpu_seconds * share))
    return out


def _summary(name: str, sentence_scores: Sequence[tuple[SentenceScore, bool]], seconds: float,
             cpu_seconds: float) -> Evaluation:
    scores = [s for s, _ in sentence_scores]
    fallbacks = sum(fell_back for _, fell_back in sentence_scores)
    imperatives = [s.imperative_verb for s in scores if s.imperative_verb is not None]
    matched = sum(s.matched for s in scores)
    gold_n = sum(s.gold for s in scores)
    test_n = sum(s.test for s in scores)
    p = 100.0 * matched / test_n if test_n else 0.0
    r = 100.0 * matched / gold_n if gold_n else 0.0
    f1 = 2 * p * r / (p + r) if p + r else 0.0
    tokens = sum(s.tokens for s in scores)
    return Evaluation(
        name, len(scores), p, r, f1,
        100.0 * sum(s.tags_correct for s in scores) / tokens if tokens else 0.0,
        100.0 * sum(s.exact for s in scores) / len(scores) if scores else 0.0,
        len(imperatives),
        100.0 * imperatives.count("VB") / len(imperatives) if imperatives else 0.0,
        fallbacks, seconds, cpu_seconds)


def recased(tree: Tree, style: str) -> Tree:
    """`tree` with its words as a manual in "capitals" or "title" case would write them
    (PTB's escaped brackets kept): the gold trees of the case-robustness figures."""
    from manualplan.parse.casing import MINOR_WORDS, PTB_ESCAPES

    def recase(position: int, word: str) -> str:
        if word in PTB_ESCAPES:
            return word
        if style == "capitals":
            return word.upper()
        if position > 0 and word.lower() in MINOR_WORDS:
            return word.lower()
        return word[:1].upper() + word[1:]

    words = iter(recase(i, w) for i, w in enumerate(tree.words()))

    def walk(node):
        if isinstance(node, str):
            return next(words)
        return (node[0], [walk(kid) for kid in node[1]])

    return Tree(walk(tree.to_nested()))
