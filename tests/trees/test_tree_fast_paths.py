"""`Tree.from_preorder`, the fast constructor the surgeon uses, builds exactly what
`Tree(nested)` builds, and deep trees need no recursion; `to_ptb` of a subtree, cut from the
whole tree's brackets, is the brackets of that subtree made a tree of its own."""

from __future__ import annotations

import pytest

from manualplan.trees.tree import Tree

FIELDS = ("labels", "parent", "children", "end", "depth", "leaf_lo", "leaf_hi", "child_index",
          "leaf_nodes")


def _preorder(tree: Tree) -> tuple[list[str], list[int]]:
    return list(tree.labels), [len(k) for k in tree.children]


def test_from_preorder_builds_the_same_tree_as_nested(sample_trees):
    for tree in sample_trees:
        rebuilt = Tree.from_preorder(*_preorder(tree))
        for name in FIELDS:
            assert getattr(rebuilt, name) == getattr(tree, name), (name, tree.to_ptb())
        assert rebuilt == tree and hash(rebuilt) == hash(tree)
        assert rebuilt.to_ptb() == tree.to_ptb()


ODD_TREES = [Tree(("A", ["a b", ("B (x)", ["c)"]), ("C", [])])), Tree("word"),
             Tree.from_ptb("(A (B) (C (D)))"), Tree.from_ptb("(X (Y (Z w)))"),
             Tree(("", ["N"])), Tree(("A", [("", ["b", "c"])]))]


def test_subtree_brackets_are_the_subtrees_own(sample_trees):
    for tree in list(sample_trees) + ODD_TREES:
        for node in range(len(tree)):
            alone = Tree(tree.to_nested(node))        # no brackets shared with `tree`
            assert tree.to_ptb(node) == alone.to_ptb(), (tree.to_ptb(), node)
    assert ODD_TREES[0].to_ptb() == "(A a_b (B_-LRB-x-RRB- c-RRB-) C)"
    assert ODD_TREES[0].to_ptb(2) == "(B_-LRB-x-RRB- c-RRB-)"


def test_deep_tree_needs_no_recursion():
    depth = 5000
    nested: object = "leaf"
    for _ in range(depth):
        nested = ("X", [nested])
    tree = Tree(nested)
    assert tree.depth[-1] == depth and tree.end[0] == depth + 1
    assert Tree.from_preorder(*_preorder(tree)) == tree
    assert tree.to_ptb(depth - 1) == "(X leaf)"


@pytest.mark.parametrize("labels, counts, why", [
    (["A", "b"], [2, 0], "awaits 1 more"),             # a child missing
    (["A", "b", "c"], [1, 0, 0], "after the root"),     # two roots
    (["A"], [0, 0], "one child count per label"),
    ([], [], "at least one node"),
])
def test_from_preorder_rejects_inconsistent_counts(labels, counts, why):
    with pytest.raises(ValueError, match=why):
        Tree.from_preorder(labels, counts)


def test_a_word_first_under_a_phrase_without_label_reads_back_as_a_word():
    # `( N)` would read N as the label: the word is written in brackets of its own.
    for tree in (Tree(("", ["N"])), Tree(("A", [("", ["b", ("C", ["c"])])]))):
        assert Tree.from_ptb(tree.to_ptb()) == tree
    assert Tree(("", ["N", "M"])).to_ptb() == "( (N) M)"
    assert Tree.from_ptb("( (S (NP x)))").to_ptb() == "( (S (NP x)))"
