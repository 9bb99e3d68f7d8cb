"""A bigram HMM tagger over plain Penn tags, for flat fallback trees and `PcfgParser.tag`.

Emissions come from the plain-tag `Lexicon` (so unknown words use the same signatures as
the parser); transitions are add-k smoothed tag bigrams. Viterbi over ~45 tags is a few
numpy operations per token.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from manualplan.parse.pcfg.lexicon import Lexicon
from manualplan.parse.pcfg.logprob import log_ratio, total

TRANSITION_SMOOTHING = 0.1


@dataclass(frozen=True)
class Tagger:
    """A bigram HMM part-of-speech tagger over the lexicon's tags (Viterbi decoding)."""

    lexicon: Lexicon
    start: np.ndarray        # (T,) log P(t | <s>)
    transition: np.ndarray   # (T, T) log P(t_j | t_i)

    @classmethod
    def train(cls, tag_sequences: Iterable[Sequence[str]], lexicon: Lexicon,
              weights: Iterable[float] | None = None) -> "Tagger":
        """The tagger estimated from tag sequences (weighted) and the lexicon's emissions."""
        index = {t: i for i, t in enumerate(lexicon.tags)}
        n = len(lexicon.tags)
        start = np.full(n, TRANSITION_SMOOTHING)
        trans = np.full((n, n), TRANSITION_SMOOTHING)
        sequences = list(tag_sequences)
        weight_list = list(weights) if weights is not None else [1.0] * len(sequences)
        for tags, weight in zip(sequences, weight_list):
            ids = [index[t] for t in tags]
            if ids:
                start[ids[0]] += weight
            for a, b in zip(ids, ids[1:]):
                trans[a, b] += weight
        return cls(lexicon, _log_normalized(start), np.stack([_log_normalized(row) for row in trans]))

    def tag(self, tokens: Sequence[str]) -> list[str]:
        """The most likely tags for `tokens`."""
        if not tokens:
            return []
        emit = np.stack([self.lexicon.log_emission(w, i) for i, w in enumerate(tokens)])
        score = self.start + emit[0]
        back = np.zeros((len(tokens), len(self.lexicon.tags)), dtype=np.int64)
        for i in range(1, len(tokens)):
            cand = score[:, None] + self.transition
            back[i] = np.argmax(cand, axis=0)
            score = cand[back[i], np.arange(cand.shape[1])] + emit[i]
        best = [int(np.argmax(score))]
        for i in range(len(tokens) - 1, 0, -1):
            best.append(int(back[i, best[-1]]))
        return [self.lexicon.tags[t] for t in reversed(best)]


def _log_normalized(counts: np.ndarray) -> np.ndarray:
    """log(counts / their sum), the same on every machine (see `logprob`)."""
    whole = total(counts.tolist())
    return np.array([log_ratio(c, whole) for c in counts.tolist()], dtype=np.float64)
