"""The parser evaluation: evalb-style brackets, the imperative verb, groups, recased gold."""

from __future__ import annotations

import pytest

from manualplan.parse.pcfg.evaluate import evaluate, evaluate_groups, imperative_verb, recased
from manualplan.trees import Tree

GOLD = Tree.from_ptb("(ROOT (S (VP (VB Fill) (NP (DT the) (NN jug)) (PP (IN with) (NP (NN water)))) (. .)))")
FLAT_PP = Tree.from_ptb("(ROOT (S (VP (VB Fill) (NP (NP (DT the) (NN jug)) (PP (IN with) (NP (NN water))))) (. .)))")


@pytest.mark.parametrize("ptb, verb", [
    ("(ROOT (S (VP (VB Press) (NP (DT the) (NN key))) (. .)))", 0),
    ("(ROOT (S (ADVP (RB Never)) (VP (VB touch) (NP (PRP it))) (. .)))", 1),
    ("(ROOT (S (NP (DT The) (JJ next) (NN day)) (, ,) (VP (VB drain) (NP (DT the) (NN tank))) (. .)))", 4),
    ("(ROOT (S (SBAR (IN If) (S (ADJP (JJ necessary)))) (, ,) (VP (VB repeat) (NP (PRP it))) (. .)))", 3),
    ("(ROOT (S (VP (VP (VB Rinse)) (CC and) (VP (VB dry) (NP (PRP it)))) (. .)))", 0),
    ("(ROOT (S (NP (PRP You)) (VP (MD should) (VP (VB descale) (NP (PRP it)))) (. .)))", None),
    ("(ROOT (S (VP (VBG Descaling) (NP (DT the) (NN kettle)))))", None),
    ("(ROOT (NP (NN Troubleshooting)))", None),
])
def test_imperative_verb(ptb, verb):
    assert imperative_verb(Tree.from_ptb(ptb)) == verb


def test_brackets_tags_and_the_imperative_verb_are_scored():
    result = evaluate("one", [GOLD], lambda words: (FLAT_PP, False))
    # gold S VP NP PP NP, test S VP NP NP PP NP (ROOT and preterminals are no brackets)
    assert (result.sentences, round(result.precision, 2), round(result.recall, 2)) == (1, 83.33, 100.0)
    assert result.tag_accuracy == 100.0 and result.exact_match == 0.0
    assert (result.imperatives, result.imperative_vb) == (1, 100.0)
    noun = Tree.from_ptb("(ROOT (NP (NP (NN Fill)) (NP (DT the) (NN jug)) (PP (IN with) (NP (NN water))) (. .)))")
    assert evaluate("noun", [GOLD], lambda words: (noun, True)).imperative_vb == 0.0


def test_groups_score_their_own_sentences_from_one_pass():
    other = Tree.from_ptb("(ROOT (S (VP (VB Wait)) (. .)))")
    calls = []

    def parse(words):
        calls.append(words)
        return (FLAT_PP if words[0] == "Fill" else other), False

    whole, fill, none = evaluate_groups("all", [GOLD, other], parse, {
        "fill": lambda t: t.words()[0] == "Fill", "none": lambda t: False})
    assert len(calls) == 2
    assert (whole.sentences, fill.sentences, none.sentences) == (2, 1, 0)
    assert fill.exact_match == 0.0 and whole.exact_match == 50.0
    assert fill.brief().startswith("fill: 1 sentences, F1 90.91, tags 100.00 %, exact 0.00 %")
    assert none.brief() == "none: 0 sentences, F1 0.00, tags 0.00 %, exact 0.00 %"


def test_recased_gold_trees():
    tree = Tree.from_ptb("(ROOT (S (VP (VB Fill) (NP (DT the) (NN jug)) (PRN (-LRB- -LRB-) (NP (NN max)) "
                         "(-RRB- -RRB-))) (. .)))")
    assert recased(tree, "capitals").words() == ["FILL", "THE", "JUG", "-LRB-", "MAX", "-RRB-", "."]
    assert recased(tree, "title").words() == ["Fill", "the", "Jug", "-LRB-", "Max", "-RRB-", "."]
    assert recased(tree, "title").labels[:3] == tree.labels[:3]
