"""`Tree` <-> `nltk.Tree`: the same trees both ways, nltk's subclasses, deep trees, and a clear
error for what is not a tree."""

from __future__ import annotations

import nltk
import pytest

from manualplan.trees import Tree


def test_round_trip_keeps_every_tree(sample_trees):
    for tree in sample_trees:
        converted = tree.to_nltk()
        if isinstance(converted, str):         # a tree that is one word: its str
            assert len(tree) == 1 and tree.labels[0] == converted
            continue
        assert Tree.from_nltk(converted) == tree


def test_nltk_reads_what_we_print_as_we_read_it(sample_trees):
    for tree in sample_trees[:120]:       # the treebank trees (the odd shapes come after)
        assert tree.to_nltk() == nltk.Tree.fromstring(tree.to_ptb())
        assert Tree.from_nltk(nltk.Tree.fromstring(tree.to_ptb())) == tree


def test_subtrees_and_nltk_tree_classes():
    tree = Tree.from_ptb("(ROOT (S (VP (VB Press) (NP (DT the) (NN key))) (. .)))")
    assert tree.to_nltk(5) == nltk.Tree.fromstring("(NP (DT the) (NN key))")
    assert tree.to_nltk(4) == "Press"                          # a word node is its word
    parented = tree.to_nltk(tree_class=nltk.ParentedTree)
    assert isinstance(parented, nltk.ParentedTree)
    assert parented[0, 0, 1].parent().label() == "VP"
    assert Tree.from_nltk(parented) == tree
    assert Tree.from_nltk(nltk.ImmutableTree.convert(parented)) == tree


def test_deep_trees_need_no_recursion():
    depth = 20_000                               # far past Python's recursion limit
    text = "(X " * depth + "w" + ")" * depth
    tree = Tree.from_ptb(text)
    converted = tree.to_nltk()
    node = converted
    for _ in range(depth - 1):
        node = node[0]
    assert node == nltk.Tree("X", ["w"])
    assert Tree.from_nltk(converted) == tree


def test_a_childless_nltk_node_is_a_word_as_ptb_reads_it():
    assert Tree.from_nltk(nltk.Tree("A", [nltk.Tree("B", []), "c"])) == Tree.from_ptb("(A (B) c)")


@pytest.mark.parametrize("value, message", [
    (nltk.Tree("NP", [("cup", "NN")]), "node at path (0,) is a tuple, not a subtree or a word "
                                        "(str); a chunk tree's (word, tag) leaves"),
    (nltk.Tree("S", [nltk.Tree("NP", ["a", 3])]), "node at path (0, 1) is a int"),
    (nltk.Tree(("NP", 1), ["a"]), "node at path () has the label ('NP', 1): a label must be a str"),
    (["NP", "a"], "node at path () is a list"),
])
def test_what_is_not_a_tree_is_a_type_error_that_says_where(value, message):
    with pytest.raises(TypeError) as error:
        Tree.from_nltk(value)
    assert message in str(error.value)
