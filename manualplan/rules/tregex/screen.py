"""Which of many patterns may match a tree, answered for all of them at once.

A rule set tries some fifty patterns on every tree, and most cannot match there: the tree
lacks a label one of them needs (a `PRT`, a verb `/^(?i:switch|turn)$/`). `Pattern.may_match`
finds that out pattern by pattern, label test by label test. A `PatternScreen` gives every
label test its patterns need one bit; a tree's labels give the mask of the tests some node of
it passes (one lookup per distinct label, each label's bits remembered across trees), and a
pattern may match where one of its alternatives has all its bits in that mask.
"""

from __future__ import annotations

import functools
import operator
from collections.abc import Iterable, Sequence

from manualplan.rules.tregex.matcher import _CACHE_LIMIT, Pattern
from manualplan.trees.tree import Tree

__all__ = ["PatternScreen"]


class _LabelBits(dict):
    """label -> the bits of the label tests it passes, filled on first sight."""

    __slots__ = ("tables",)

    def __init__(self, tables: Sequence):
        super().__init__()
        self.tables = tables

    def __missing__(self, label: str) -> int:
        if len(self) > _CACHE_LIMIT:  # words are unbounded; labels are not
            self.clear()
        bits = 0
        for bit, table in enumerate(self.tables):
            if table[label]:
                bits |= 1 << bit
        self[label] = bits
        return bits


class PatternScreen:
    """The patterns of a rule set, screened together by the labels a tree holds: a pattern
    the screen rules out surely matches nothing in the tree (the converse does not hold)."""

    def __init__(self, patterns: Sequence[Pattern]):
        bit_of: dict[object, int] = {}      # a label table's token -> its bit
        tables: list = []
        common: list[int] = []              # per pattern, the bits all its alternatives need
        alternatives: dict[int, tuple[int, ...]] = {}   # each alternative's, where several
        for index, pattern in enumerate(patterns):
            masks = []
            for alternative in pattern.label_needs or ():
                mask = 0
                for table in alternative:
                    bit = bit_of.get(table.token)
                    if bit is None:
                        bit = bit_of[table.token] = len(tables)
                        tables.append(table)
                    mask |= 1 << bit
                masks.append(mask)
            shared = functools.reduce(operator.and_, masks) if masks else 0
            common.append(shared)
            if any(mask != shared for mask in masks):
                alternatives[index] = tuple(masks)
        self._common = tuple(common)
        self._alternatives = alternatives
        self._bits = _LabelBits(tuple(tables))
        self._token = object()              # this screen's key in a tree's memo

    def passed(self, tree: Tree) -> int:
        """The mask of the label tests some node of `tree` passes (kept on the tree)."""
        return tree.memo(self._token, self._passed)

    def _passed(self, tree: Tree) -> int:
        bits = self._bits
        mask = 0
        for label in tree.label_index():
            mask |= bits[label]
        return mask

    def admitted(self, passed: int, indexes: Iterable[int]) -> list[int]:
        """Those of the patterns `indexes` (places in the sequence the screen was made from)
        that may match a tree whose `passed(tree)` is `passed`, in the order given."""
        common = self._common
        found = [i for i in indexes if common[i] & passed == common[i]]
        if self._alternatives:
            alternatives = self._alternatives
            found = [i for i in found if i not in alternatives
                     or any(mask & passed == mask for mask in alternatives[i])]
        return found
