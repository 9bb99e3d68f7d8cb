"""Binarization, annotation and corpus preprocessing: round trips and exact outputs."""

from __future__ import annotations

import pytest

from manualplan.parse.pcfg.annotate import annotate, base_label, deannotate
from manualplan.parse.pcfg.binarize import (
    binarize,
    binarize_head_outward,
    head_index,
    unbinarize,
)
from manualplan.parse.pcfg.corpus import clean_label, normalize_root, preprocess_wsj
from manualplan.parse.pcfg.signatures import signature
from manualplan.trees import Tree
from tests.support import WSJ_MISSING, has_wsj

TREES = [
    "(ROOT (S (VP (VB Press) (NP (DT the) (`` ``) (NNP Lock/Unlock) ('' '') (NN key)) (ADVP (RB once))) (. .)))",
    "(ROOT (S (NP (DT The) (NN company) (POS 's)) (VP (VBZ has) (VP (VBN sold) (NP (NNS cars)))) (. .)))",
    "(ROOT (S (VP (VB Do) (RB not) (VP (VB remove) (CC or) (VB puncture) (NP (DT the) (NN lid)))) (. .)))",
    "(ROOT (FRAG (NP (NN x))))",
]


def nested(ptb: str):
    return Tree.from_ptb(ptb).to_nested()


@pytest.fixture(scope="module")
def wsj_sample():
    from manualplan.parse.pcfg import corpus
    if not has_wsj():
        pytest.skip(WSJ_MISSING)
    return corpus.wsj_trees(corpus.WSJ_TRAIN_FILES[:3])


def test_binarize_h2_exact_shape():
    tree = nested("(X (A a) (B b) (C c) (D d))")
    assert Tree(binarize(tree, 2)).to_ptb() == (
        "(X (A a) (@X|A (B b) (@X|A_B (C c) (D d))))")
    assert Tree(binarize(tree, 1)).to_ptb() == "(X (A a) (@X|A (B b) (@X|B (C c) (D d))))"


BINARIZERS = {
    "left-to-right": binarize,
    "head-outward": binarize_head_outward,
    "head-outward+head": lambda tree, h: binarize_head_outward(tree, h, keep_head=True),
}


@pytest.mark.parametrize("name", sorted(BINARIZERS))
@pytest.mark.parametrize("h", [0, 1, 2, 3])
def test_binarize_round_trip_and_is_binary(wsj_sample, h, name):
    for tree in wsj_sample + [nested(t) for t in TREES]:
        binary = BINARIZERS[name](tree, h)
        t = Tree(binary)
        assert all(len(k) <= 2 for k in t.children)
        assert Tree(unbinarize(binary)) == Tree(tree)


def test_head_outward_shape():
    tree = nested("(NP (DT the) (JJ big) (NN cup) (PP (IN of) (NP (NN tea))))")
    assert head_index("NP^S~V", ["DT^NP", "JJ^NP", "NN^NP", "PP^NP"]) == 2
    assert head_index("VP", ["VB", "NP", "PP"]) == 0
    assert head_index("PP", ["ADVP", "IN", "NP"]) == 1
    # head (NN cup) first, then its right sibling, then the left ones nearest first
    assert Tree(binarize_head_outward(tree, 1, keep_head=True)).to_ptb() == (
        "(NP (DT the) (@NP|NN__JJ (JJ big) (@NP|NN__PP (NN cup) (PP (IN of) (NP (NN tea))))))")


def test_annotation_round_trip(wsj_sample):
    for tree in wsj_sample + [nested(t) for t in TREES]:
        for vertical in (2, 3):
            annotated = annotate(tree, vertical)
            assert Tree(annotated).words() == Tree(tree).words()
            assert Tree(deannotate(annotated)) == Tree(tree)
            assert Tree(deannotate(unbinarize(binarize(annotated, 1)))) == Tree(tree)


def test_annotation_splits():
    t = Tree(annotate(nested(TREES[1])))
    labels = set(t.labels)
    assert "NP^S~POS" in labels            # possessive NP
    assert "VBZ^VP~HAVE" in labels         # auxiliary split
    assert "VP^S~VBF~V" in labels or "VP^S~VBF" in labels  # VP by its head verb class
    imperative = Tree(annotate(nested(TREES[0])))
    assert "S^ROOT~G~V" in imperative.labels  # gapped S (no subject)
    assert "VB^VP" in imperative.labels
    assert "RB^ADVP~U" in imperative.labels  # only child
    assert base_label("NP^S~B~V") == "NP" and base_label("-LRB-^NP") == "-LRB-"


def test_prepositions_taking_a_pp_and_let_are_split():
    up_to = Tree(annotate(nested(
        "(ROOT (S (VP (VB Fill) (NP (DT the) (NN jug)) (PP (IN up) (PP (TO to) (NP (DT the) (NN line))))"
        " (PP (IN with) (NP (NN water)))) (. .)))")))
    ins = {label for label in up_to.labels if label.startswith("IN")}
    assert ins == {"IN^PP~VP~PPC", "IN^PP~VP"}    # "up" takes a PP, "with" an NP
    let = Tree(annotate(nested(
        "(ROOT (S (VP (VB Let) (S (NP (DT the) (NN oil)) (VP (VB cool)))) (. .)))")))
    assert "VB^VP~LET" in let.labels and "VB^VP" in let.labels     # "cool" is a plain VB
    assert Tree(deannotate(let.to_nested())).to_ptb().startswith("(ROOT (S (VP (VB Let)")


def test_clean_label_and_preprocess():
    import nltk
    assert clean_label("NP-SBJ-1") == "NP" and clean_label("PP=2") == "PP"
    assert clean_label("-NONE-") == "-NONE-" and clean_label("-LRB-") == "-LRB-"
    raw = nltk.Tree.fromstring(
        "(S (NP-SBJ (-NONE- *-1)) (VP (VBD said) (SBAR (-NONE- 0) (S (-NONE- *T*-2)))) (. .))")
    assert Tree(preprocess_wsj(raw)).to_ptb() == "(ROOT (S (VP (VBD said)) (. .)))"
    tmp = nltk.Tree.fromstring("(S (NP-TMP (NN today)) (VP (VBD left)))")
    assert Tree(preprocess_wsj(tmp, keep_temporal=True)).labels[2] == "NP~TMP"
    assert normalize_root(("", [("S", ["x"])]))[0] == "ROOT"


@pytest.mark.parametrize("word,position,expected", [
    ("BREWNOW", 3, "UNK-ALLC"),
    ("K-Cup", 2, "UNK-CAPS-DASH"),
    ("Lock/Unlock", 2, "UNK-CAPS-SLASH"),
    ("Depress", 0, "UNK-INITC"),
    ("descaling", 4, "UNK-LC-ing"),
    ("B60", 1, "UNK-CAPS-DIG"),
    ("1,200", 1, "UNK-NUM"),
    ("gizmos", 1, "UNK-LC-s"),
    ("glass", 1, "UNK-LC"),
    ("½", 1, "UNK-NUM"),
    ("→", 1, "UNK-SYM"),
])
def test_signatures(word, position, expected):
    assert signature(word, position) == expected
