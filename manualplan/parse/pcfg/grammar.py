"""A binarized PCFG as integer arrays: symbols, binary and unary rules, the unary closure.

Rule probabilities are relative frequencies, P(A -> B C | A), unsmoothed as in K&M 2003
(the lexicon does the smoothing), their logarithms the same on every machine (`logprob`). The unary closure holds, for every pair A =>* B reached
by a chain of unary rules, the best chain's log-probability and its first step, so the
parser applies one closure step per cell instead of iterating unaries to a fixed point.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from manualplan.parse.pcfg.logprob import log_ratio, total
from manualplan.trees import Nested

ROOT = "ROOT"


@dataclass(frozen=True)
class Grammar:
    """A PCFG in arrays: binary and unary rules with log-probabilities, and the unary closure
    the CKY parser uses."""

    symbols: tuple[str, ...]
    tags: tuple[str, ...]           # preterminal symbols (a subset of `symbols`)
    binary: np.ndarray              # (rules, 3) int32: parent, left, right
    binary_score: np.ndarray        # (rules,) float64 log-probabilities
    unary: np.ndarray               # (rules, 2) int32: parent, child (direct rules)
    unary_score: np.ndarray
    closure: np.ndarray             # (pairs, 3) int32: parent, child, first step of the chain
    closure_score: np.ndarray

    @property
    def root(self) -> int:
        """The id of ROOT, or -1 in a grammar without one (a toy grammar: pass a goal)."""
        return self.symbols.index(ROOT) if ROOT in self.symbols else -1

    def symbol_id(self) -> dict[str, int]:
        """Each symbol's index in `symbols`."""
        return {s: i for i, s in enumerate(self.symbols)}

    @classmethod
    def train(cls, trees: Iterable[Nested], weights: Iterable[float] | None = None,
              min_binary_count: float = 0.0) -> "Grammar":
        """From binarized trees (leaves under preterminals); symbols sorted for determinism.

        Binary rules seen less than `min_binary_count` times (weighted) are dropped before
        normalizing: a smaller grammar to search, at the cost of rare constructions.
        """
        binary: Counter = Counter()
        unary: Counter = Counter()
        tags: set[str] = set()
        trees = list(trees)
        weight_list = list(weights) if weights is not None else [1.0] * len(trees)
        for tree, weight in zip(trees, weight_list):
            stack = [tree]
            while stack:
                label, kids = stack.pop()
                if len(kids) == 1 and isinstance(kids[0], str):
                    tags.add(label)
                    continue
                names = [k[0] for k in kids]
                if len(kids) == 1:
                    unary[label, names[0]] += weight
                elif len(kids) == 2:
                    binary[label, names[0], names[1]] += weight
                else:
                    raise ValueError(f"tree is not binarized: {label} has {len(kids)} children")
                stack.extend(kids)
        symbols = sorted({ROOT} | tags | {s for rule in binary for s in rule}
                         | {s for rule in unary for s in rule})
        if min_binary_count > 0:
            binary = Counter({k: c for k, c in binary.items() if c >= min_binary_count})
        return cls.from_counts(symbols, sorted(tags), binary, unary)

    @classmethod
    def from_counts(cls, symbols, tags, binary: Counter, unary: Counter) -> "Grammar":
        """The grammar of relative-frequency estimates from weighted rule counts."""
        ids = {s: i for i, s in enumerate(symbols)}
        b_rules = sorted(binary)
        u_rules = sorted(unary)
        counts_of: dict[str, list[float]] = {}
        for rules, counts in ((b_rules, binary), (u_rules, unary)):
            for rule in rules:
                counts_of.setdefault(rule[0], []).append(counts[rule])
        lhs_total = {a: total(counts) for a, counts in counts_of.items()}
        b = np.array([[ids[a], ids[l], ids[r]] for a, l, r in b_rules], dtype=np.int32).reshape(-1, 3)
        bs = np.array([log_ratio(binary[k], lhs_total[k[0]]) for k in b_rules], dtype=np.float64)
        u = np.array([[ids[a], ids[c]] for a, c in u_rules], dtype=np.int32).reshape(-1, 2)
        us = np.array([log_ratio(unary[k], lhs_total[k[0]]) for k in u_rules], dtype=np.float64)
        closure, closure_score = unary_closure(u, us)
        return cls(tuple(symbols), tuple(tags), b, bs, u, us, closure, closure_score)

    @classmethod
    def from_rules(cls, symbols, tags, binary: dict, unary: dict) -> "Grammar":
        """From explicit probabilities {(A, B, C): p} and {(A, B): p} (for tests and toy grammars)."""
        ids = {s: i for i, s in enumerate(symbols)}
        b_rules = sorted(binary)
        u_rules = sorted(unary)
        b = np.array([[ids[s] for s in k] for k in b_rules], dtype=np.int32).reshape(-1, 3)
        bs = np.log(np.array([binary[k] for k in b_rules], dtype=np.float64))
        u = np.array([[ids[s] for s in k] for k in u_rules], dtype=np.int32).reshape(-1, 2)
        us = np.log(np.array([unary[k] for k in u_rules], dtype=np.float64))
        closure, closure_score = unary_closure(u, us)
        return cls(tuple(symbols), tuple(tags), b, bs, u, us, closure, closure_score)


def unary_closure(unary: np.ndarray, score: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Best unary chains A =>+ B: (parent, child, first step) rows and their log-probabilities.

    Bellman-Ford relaxation from the direct rules; every rule has log-prob <= 0, so cycles
    never help and the relaxation stops.
    """
    best: dict[tuple[int, int], tuple[float, int]] = {}
    into: dict[int, list[tuple[int, float]]] = {}   # child -> [(parent, score)] direct rules
    for (a, b), s in zip(unary.tolist(), score.tolist()):
        if a != b and (s > best.get((a, b), (-np.inf, 0))[0]):
            best[a, b] = (s, b)
        into.setdefault(b, []).append((a, s))
    frontier = dict(best)
    while frontier:
        changed: dict[tuple[int, int], tuple[float, int]] = {}
        for (mid, child), (s_chain, _) in sorted(frontier.items()):
            for parent, s_rule in into.get(mid, ()):
                if parent == child:
                    continue
                cand = s_rule + s_chain
                if cand > best.get((parent, child), (-np.inf, 0))[0] + 1e-12:
                    best[parent, child] = (cand, mid)
                    changed[parent, child] = (cand, mid)
        frontier = changed
    keys = sorted(best)
    closure = np.array([[a, b, best[a, b][1]] for a, b in keys], dtype=np.int32).reshape(-1, 3)
    closure_score = np.array([best[k][0] for k in keys], dtype=np.float64)
    return closure, closure_score
