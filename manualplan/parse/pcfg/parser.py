"""`PcfgParser`: tokens in, a `(ROOT ...)` Penn-Treebank tree out.

Order of attempts: the annotated grammar (exact Viterbi CKY over each word's plausible tags,
see TAG_PRUNING, then over all tags if that finds nothing); if it finds no parse, the plain
grammar; if that fails too, or the sentence is longer than MAX_CKY_TOKENS, a flat
`(ROOT (FRAG (TAG w) ...))` tagged by the HMM tagger. Every fallback says so in `warnings`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from manualplan.errors import ManualplanError
from manualplan.parse.backend import ParseOutcome
from manualplan.parse.casing import ordinary_case
from manualplan.parse.pcfg.annotate import deannotate
from manualplan.parse.pcfg.binarize import unbinarize
from manualplan.parse.pcfg.grammar import Grammar
from manualplan.parse.pcfg.listlines import PERIOD, has_final_punctuation, without_last_word
from manualplan.parse.pcfg.lexicon import Lexicon
from manualplan.parse.pcfg.model import DEFAULT_MODEL_PATH, ParserModel, model_id
from manualplan.trees import Nested, Tree

if TYPE_CHECKING:
    from manualplan.parse.pcfg.cky import CompiledGrammar

# CKY is cubic: at 70 tokens one parse already takes seconds; longer input is not a
# sentence a manual means, so it gets the flat tagged tree at once.
MAX_CKY_TOKENS = 70
# float32 scores: same trees as float64 except where two parses' log-probabilities agree to
# ~1e-6 (then either is a best parse at that precision), ~15 % faster.
CHART_DTYPE = np.float32
# Tags a word almost never has (P(base tag | w) below this fraction of its likeliest base
# tag's) are left out of the chart: fewer live symbols in every cell above. The only
# approximation in the search; if the pruned chart has no parse, the full one is tried.
# WSJ <= 25 F1 / sentences/s CPU: 0 85.23 / 40, 1e-5 85.23 / 50, 3e-5 85.18 / 56,
# 1e-4 85.11 / 63, 1e-3 84.33 / 95; instruction F1 95.25 down to 3e-5, 95.19 at 1e-4.
TAG_PRUNING = 3e-5


@dataclass(frozen=True)
class _Stage:
    grammar: Grammar
    compiled: "CompiledGrammar"
    lexicon: Lexicon
    tag_symbols: np.ndarray   # symbol id of each lexicon tag

    @classmethod
    def of(cls, grammar: Grammar, lexicon: Lexicon) -> "_Stage":
        # cky imports numba (~0.4 s): only a parser that is really loaded pays for it.
        from manualplan.parse.pcfg.cky import CompiledGrammar
        ids = grammar.symbol_id()
        return cls(grammar, CompiledGrammar.of(grammar, CHART_DTYPE), lexicon,
                   np.array([ids[t] for t in lexicon.tags], dtype=np.int64))

    def lexical_scores(self, tokens: Sequence[str], dtype=np.float64,
                       min_ratio: float = 0.0) -> np.ndarray:
        lex = np.full((len(tokens), len(self.grammar.symbols)), -np.inf, dtype=dtype)
        for i, word in enumerate(tokens):
            lex[i, self.tag_symbols] = self.lexicon.log_emission(word, i, min_ratio)
        return lex

    def parse(self, view: Sequence[str], words: Sequence[str]) -> Nested | None:
        """The best tree for the tokens `view` (what the grammar reads) with `words` (what
        was written, one per token) as its leaves; None if the grammar has no parse."""
        from manualplan.parse.pcfg.cky import viterbi
        score, best = viterbi(self.compiled, self.lexical_scores(view, CHART_DTYPE, TAG_PRUNING))
        if best is None and TAG_PRUNING > 0:
            score, best = viterbi(self.compiled, self.lexical_scores(view, CHART_DTYPE))
        if best is None:
            return None
        symbols = self.grammar.symbols

        def build(node) -> Nested:
            sym, kids = node
            return (symbols[sym], [words[k] if isinstance(k, int) else build(k) for k in kids])

        return deannotate(unbinarize(build(best)))


class PcfgParser:
    """The built-in `pcfg` parser backend: a Klein & Manning annotated PCFG, CKY in numba,
    falling back to the plain grammar, then to a flat tree."""

    name = "pcfg"
    max_tokens = MAX_CKY_TOKENS

    def __init__(self, model: ParserModel, version: str):
        self.model = version
        self.settings = model.settings
        self._annotated = _Stage.of(model.annotated, model.annotated_lexicon)
        self._plain = _Stage.of(model.plain, model.plain_lexicon)
        self._tagger = model.tagger

    @classmethod
    def load(cls, path: str | Path) -> "PcfgParser":
        """The parser with the model file at `path`."""
        path = Path(path)
        model = ParserModel.load(path)
        return cls(model, model_id(path))

    @staticmethod
    def default_model_id() -> str:
        """The shipped model's identity (`p.model` of `load_default()`) without loading it:
        a parse cache can be checked before the grammar and numba are loaded."""
        return model_id(DEFAULT_MODEL_PATH)

    @classmethod
    def load_default(cls, model_path: str | Path | None = None) -> "PcfgParser":
        """The shipped model (loaded once per process), or the model at `model_path`."""
        global _default
        if model_path is not None:
            return cls.load(model_path)
        if _default is None:
            _default = cls.load(DEFAULT_MODEL_PATH)
        return _default

    def tag(self, tokens: Sequence[str]) -> list[str]:
        """The HMM tagger's tags for `tokens` (read in ordinary case, see `casing`)."""
        return self._tagger.tag(ordinary_case(tokens))

    def parse(self, tokens: Sequence[str]) -> ParseOutcome:
        """A (ROOT ...) tree over `tokens`; warnings and `fallback` set when no grammar
        parses them. A line in capitals or Title Case is parsed as its ordinary-case form
        (`casing.ordinary_case`), a line without final punctuation as if it had a period
        (`listlines`); the tree's leaves are the tokens as given."""
        tokens = list(tokens)
        if not tokens:
            raise ManualplanError("cannot parse an empty sentence (no tokens)")
        bad = [t for t in tokens if not isinstance(t, str) or not t or any(c.isspace() for c in t)]
        if bad:
            raise ManualplanError(f"cannot parse tokens {bad!r}: a token must be a non-empty "
                                  "string without whitespace")
        if len(tokens) > MAX_CKY_TOKENS:
            return self._flat(tokens, f"sentence has {len(tokens)} tokens (more than "
                              f"{MAX_CKY_TOKENS}): not parsed, returned a flat tagged tree")
        view, words = ordinary_case(tokens), tokens
        list_line = not has_final_punctuation(tokens)
        if list_line:
            view, words = view + [PERIOD], words + [PERIOD]
        for stage, warnings in ((self._annotated, ()),
                                (self._plain, ("the annotated grammar found no parse; "
                                               "used the plain grammar",))):
            tree = stage.parse(view, words)
            if tree is not None:
                return ParseOutcome(_rooted(without_last_word(tree) if list_line else tree),
                                    warnings, bool(warnings))
        return self._flat(tokens, "no grammar found a parse; returned a flat tagged tree")

    def _flat(self, tokens: list[str], warning: str) -> ParseOutcome:
        tags = self.tag(tokens)
        tree = ("ROOT", [("FRAG", [(t, [w]) for w, t in zip(tokens, tags)])])
        return ParseOutcome(Tree(tree), (warning,), True)


_default: PcfgParser | None = None


def _rooted(tree: Nested) -> Tree:
    if tree[0] != "ROOT":
        tree = ("ROOT", [tree])
    return Tree(tree)
