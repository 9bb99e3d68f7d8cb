"""Exact Viterbi CKY over a binarized PCFG, compiled with numba.

Why numba and this loop order: the annotated grammar has ~3,000 symbols and ~10,000 binary
rules, but in a cell only a few hundred symbols have a finite score. Dense max-plus over
the rule tensor (numpy) touches every rule at every split point; here each split walks only
the finite left-child symbols of the left cell and, through a rule index by left child, only
the rules they start, reading the right cell's score directly. Nothing with a finite score
is skipped, so the result is the exact Viterbi parse (no beam). The work is sparse and
data-dependent, which numpy cannot vectorize without doing the dense work, hence a compiled
loop. Measured alternatives that lost: a split-major layout with a vectorized max over split
points (1.7x slower: scattered rows), walking whichever side of a split starts fewer rules
(10 % slower), an exact bound-based pruning (even with the true best score as the bound,
half the items survive).

Scores are log-probabilities in the dtype of the lexical scores passed in. The chart keeps
two layers per cell: `inside` (after binary rules or the lexicon) and `outside` (after the
cell's unary-closure step: "outside" the unary chain, not the outside score of
inside-outside). Back-pointers are not stored but recomputed top-down for the few cells of
the best tree, which keeps memory at two score arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from manualplan.parse.pcfg.grammar import Grammar

NEG_INF = -np.inf


@dataclass(frozen=True)
class CompiledGrammar:
    """The grammar's rules in the index layouts the kernels read."""

    n_symbols: int
    root: int
    # binary rules sorted by left child, with a CSR pointer per symbol
    by_left_ptr: np.ndarray
    by_left_right: np.ndarray
    by_left_parent: np.ndarray
    by_left_score: np.ndarray
    # binary rules sorted by parent (for back-tracing)
    by_parent_ptr: np.ndarray
    by_parent_left: np.ndarray
    by_parent_right: np.ndarray
    by_parent_score: np.ndarray
    # unary closure sorted by child (for the chart) and by parent (for back-tracing)
    closure_by_child_ptr: np.ndarray
    closure_by_child_parent: np.ndarray
    closure_by_child_score: np.ndarray
    closure_by_parent_ptr: np.ndarray
    closure_by_parent_child: np.ndarray
    closure_by_parent_score: np.ndarray
    closure_step: dict

    @classmethod
    def of(cls, grammar: Grammar, dtype=np.float64) -> "CompiledGrammar":
        """Index layouts for `grammar`, with scores in `dtype` (the chart's dtype)."""
        n = len(grammar.symbols)
        b, bs = grammar.binary, grammar.binary_score.astype(dtype)
        # by left child, then right: each left symbol's rules read the right cell in order
        order = np.lexsort((b[:, 0], b[:, 2], b[:, 1]))
        left_sorted = b[order]
        by_parent = np.lexsort((b[:, 2], b[:, 1], b[:, 0]))
        parent_sorted = b[by_parent]
        c, cs = grammar.closure, grammar.closure_score.astype(dtype)
        by_child = np.lexsort((c[:, 0], c[:, 1]))
        by_cparent = np.lexsort((c[:, 1], c[:, 0]))
        return cls(
            n_symbols=n, root=grammar.root,
            by_left_ptr=_csr(left_sorted[:, 1], n),
            by_left_right=np.ascontiguousarray(left_sorted[:, 2]),
            by_left_parent=np.ascontiguousarray(left_sorted[:, 0]),
            by_left_score=np.ascontiguousarray(bs[order]),
            by_parent_ptr=_csr(parent_sorted[:, 0], n),
            by_parent_left=np.ascontiguousarray(parent_sorted[:, 1]),
            by_parent_right=np.ascontiguousarray(parent_sorted[:, 2]),
            by_parent_score=np.ascontiguousarray(bs[by_parent]),
            closure_by_child_ptr=_csr(c[by_child, 1], n),
            closure_by_child_parent=np.ascontiguousarray(c[by_child, 0]),
            closure_by_child_score=np.ascontiguousarray(cs[by_child]),
            closure_by_parent_ptr=_csr(c[by_cparent, 0], n),
            closure_by_parent_child=np.ascontiguousarray(c[by_cparent, 1]),
            closure_by_parent_score=np.ascontiguousarray(cs[by_cparent]),
            closure_step={(int(a), int(bb)): int(s) for a, bb, s in c.tolist()},
        )


def _csr(keys: np.ndarray, n: int) -> np.ndarray:
    """Row pointers for an array sorted by `keys` (ints in 0..n-1)."""
    counts = np.bincount(keys.astype(np.int64), minlength=n)
    ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(counts, out=ptr[1:])
    return ptr


@njit(cache=True, inline="always")
def _cell(i, j, n):
    return i * n - (i * (i - 1)) // 2 + (j - i - 1)


@njit(cache=True)
def _close_cell(inside, outside, finite, n_finite, c, cptr, cparent, cscore, left_capable):
    """One unary-closure step over cell c, and the list of its finite left-child symbols."""
    row_in = inside[c]
    row_out = outside[c]
    n_symbols = row_in.shape[0]
    for a in range(n_symbols):
        row_out[a] = row_in[a]
    for b in range(n_symbols):
        sb = row_in[b]
        if sb == NEG_INF:
            continue
        for e in range(cptr[b], cptr[b + 1]):
            v = sb + cscore[e]
            a = cparent[e]
            if v > row_out[a]:
                row_out[a] = v
    count = 0
    for a in range(n_symbols):
        if row_out[a] != NEG_INF and left_capable[a]:
            finite[c, count] = a
            count += 1
    n_finite[c] = count


@njit(cache=True)
def fill_chart(lex, lptr, lright, lparent, lscore, cptr, cparent, cscore):
    """The Viterbi chart for a sentence with lexical scores `lex` (n, S).

    Returns (inside, outside): per cell(i, j), the best score of each symbol before and
    after the cell's unary step.
    """
    n, n_symbols = lex.shape
    cells = n * (n + 1) // 2
    # The chart has the dtype of `lex` (float32 in the parser: half the memory traffic,
    # ~15 % faster; float64 where exact agreement with another parser is checked).
    inside = np.empty((cells, n_symbols), dtype=lex.dtype)
    inside[:] = NEG_INF
    outside = np.empty((cells, n_symbols), dtype=lex.dtype)
    finite = np.empty((cells, n_symbols), dtype=np.int32)
    n_finite = np.zeros(cells, dtype=np.int64)
    left_capable = np.zeros(n_symbols, dtype=np.bool_)
    for b in range(n_symbols):
        left_capable[b] = lptr[b + 1] > lptr[b]
    for i in range(n):
        c = _cell(i, i + 1, n)
        inside[c] = lex[i]
        _close_cell(inside, outside, finite, n_finite, c, cptr, cparent, cscore, left_capable)
    for length in range(2, n + 1):
        for i in range(n - length + 1):
            j = i + length
            c = _cell(i, j, n)
            row = inside[c]
            for k in range(i + 1, j):
                lc = _cell(i, k, n)
                right_row = outside[_cell(k, j, n)]
                left_row = outside[lc]
                for f in range(n_finite[lc]):
                    b = finite[lc, f]
                    sb = left_row[b]
                    for r in range(lptr[b], lptr[b + 1]):
                        # Branch-free: an impossible right child gives -inf, which max ignores;
                        # a data-dependent branch here mispredicts about half the time.
                        v = sb + right_row[lright[r]] + lscore[r]
                        a = lparent[r]
                        row[a] = max(row[a], v)
            _close_cell(inside, outside, finite, n_finite, c, cptr, cparent, cscore, left_capable)
    return inside, outside


@njit(cache=True)
def best_split(outside, i, j, a, n, pptr, pleft, pright, pscore):
    """(k, left, right) of the best binary expansion of `a` over (i, j)."""
    best = NEG_INF
    bk, bl, br = -1, -1, -1
    for k in range(i + 1, j):
        lrow = outside[_cell(i, k, n)]
        rrow = outside[_cell(k, j, n)]
        for r in range(pptr[a], pptr[a + 1]):
            v = lrow[pleft[r]] + rrow[pright[r]] + pscore[r]
            if v > best:
                best = v
                bk, bl, br = k, pleft[r], pright[r]
    return bk, bl, br


@njit(cache=True)
def best_unary_child(inside, c, a, cptr, cchild, cscore):
    """The symbol `a` reaches through its best unary chain in cell c, or `a` itself."""
    best = inside[c, a]
    child = a
    for e in range(cptr[a], cptr[a + 1]):
        v = inside[c, cchild[e]] + cscore[e]
        if v > best:
            best = v
            child = cchild[e]
    return child


def viterbi(g: CompiledGrammar, lex: np.ndarray, goal: int | None = None):
    """The best tree over lexical scores `lex` (n, S) as nested (symbol id, children, (i, j)).

    Returns (log-probability, tree) or (-inf, None) when no parse reaches the goal symbol.
    Leaves of the returned tree are token positions (ints).
    """
    n = lex.shape[0]
    goal = g.root if goal is None else goal
    inside, outside = fill_chart(lex, g.by_left_ptr, g.by_left_right, g.by_left_parent,
                                 g.by_left_score, g.closure_by_child_ptr,
                                 g.closure_by_child_parent, g.closure_by_child_score)
    top = outside[_cell(0, n, n), goal]
    if top == NEG_INF:
        return NEG_INF, None
    return float(top), _build(g, inside, outside, n, 0, n, goal)


def _build(g: CompiledGrammar, inside, outside, n: int, i: int, j: int, a: int):
    """The best subtree for symbol `a` over (i, j) after the cell's unary step.

    Plain module functions, not closures: mutually recursive closures form a reference
    cycle that keeps each sentence's chart alive until the cyclic GC happens to run.
    """
    c = _cell(i, j, n)
    child = best_unary_child(inside, c, a, g.closure_by_parent_ptr,
                             g.closure_by_parent_child, g.closure_by_parent_score)
    chain = [a]
    while chain[-1] != child:
        chain.append(g.closure_step[chain[-1], child])
    if j == i + 1:
        node = (child, [i])
    else:
        k, left, right = best_split(outside, i, j, child, n, g.by_parent_ptr, g.by_parent_left,
                                    g.by_parent_right, g.by_parent_score)
        node = (child, [_build(g, inside, outside, n, i, k, left),
                        _build(g, inside, outside, n, k, j, right)])
    for sym in reversed(chain[:-1]):
        node = (sym, [node])
    return node
