"""The shared tree type and its Penn Treebank text form."""

from manualplan.trees.ptb import TreeSyntaxError, read_tree, read_tree_file, read_trees
from manualplan.trees.tree import Nested, Tree

__all__ = ["Nested", "Tree", "TreeSyntaxError", "read_tree", "read_tree_file", "read_trees"]
