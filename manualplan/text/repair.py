"""Mending what layout did to a manual's words, so the parser reads the sentence a reader does.

- Debris is dropped: footnote marks (`buttons*`, `†`), symbols a parser has no tag for
  (`⏻`, `↻`, `▲`, `®`, `�`, private-use glyphs) and the brackets they leave empty (`( )`).
- A callout to a figure is dropped too: `(A)`, `(Fig. 7)`, `(see above)`.
- `+` and `&` between words are the conjunction they stand for on a card ("Empty tank + base").
- A word hyphenated across a line break becomes one token again (`re-` / `lease`), keeping
  its hyphen only where the document writes the word with one elsewhere (`pre-filter`).
- A ligature that PDF extraction put on a line of its own ("the" / "fi" / "lter") joins the
  word it begins on the next line.
- A sentence without final punctuation (a list line, a bullet) is closed with a period, as
  the treebanks the parser learnt from always are.

Tokens keep their offsets into the original text: a rejoined word's `original` holds both
halves and the line break; an added period has an empty `original` and an empty span.
"""

from __future__ import annotations

import re
import unicodedata

from manualplan.text.model import Token

# Marks that separate two pieces of a card's line ("Turn knob → mist starts", "A · B",
# "cause | remedy"): each piece is a sentence of its own.
SEPARATORS = frozenset("\u2192\u21d2\u27f6\u27f9\u21e8\u25b6\u25b8\u25ba\u00b7\u2022|")
_FOOTNOTE_MARKS = frozenset("*\u2020\u2021")
_SYMBOL_CATEGORIES = frozenset(("So", "Sm", "Co", "Cn"))
# Symbols that carry meaning in an instruction ("60 °C", "~30 s", "< and > keys", "2 x 3").
_MEANINGFUL = frozenset("°<=>~±×÷^")
_CONJUNCTIONS = frozenset("+&")
_EMPTY_BRACKETS = {("-LRB-", "-RRB-"), ("-LSB-", "-RSB-"), ("-LCB-", "-RCB-")}
_FINAL = frozenset([".", "!", "?", "..."])
_CLOSERS = frozenset(["''", "'", "-RRB-", "-RSB-", "-RCB-"])
# After these a period would not close anything: the line goes on elsewhere or is a lead-in.
_NO_PERIOD_AFTER = frozenset([":", ";", ",", "--", "-"])
_TIDY = re.compile(r"[A-Za-z0-9 ,.;:!?'\"/-]*")
_HYPHENATED = re.compile(r"\w+(?:[-\u2010\u2011]\w+)+")


def clean_line_tokens(tokens: list[Token], text: str, shade: str,
                      line: tuple[int, int]) -> list[Token]:
    """The tokens of one line without debris, with `+`/`&` read as "and"."""
    if _TIDY.fullmatch(text, *line):
        return tokens           # letters, digits and common punctuation: nothing to mend
    kept: list[Token] = []
    for t in tokens:
        if t.original[0].isalnum():     # a word or a number: nothing to mend
            kept.append(t)
            continue
        if t.original in _CONJUNCTIONS and _spaced(shade, t.span, line):
            t = Token("and", t.original, t.span)
        elif _is_debris(t):
            continue
        if kept and (kept[-1].text, t.text) in _EMPTY_BRACKETS:
            kept.pop()
            continue
        kept.append(t)
    return _without_callouts(kept) if "-LRB-" in (t.text for t in kept) else kept


def _without_callouts(tokens: list[Token]) -> list[Token]:
    """`tokens` without bracketed references to a figure: "(A)", "(Fig. 7)", "(see above)"."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        if tokens[k].text == "-LRB-":
            close = next((j for j in range(k + 1, min(k + 6, len(tokens)))
                          if tokens[j].text == "-RRB-"), None)
            if close is not None and _is_callout([t.original for t in tokens[k + 1:close]]):
                k = close + 1
                continue
        out.append(tokens[k])
        k += 1
    return out


def _is_callout(words: list[str]) -> bool:
    if len(words) == 1 and len(words[0]) == 1 and words[0].isupper():
        return True                                         # (A)
    first = words[0].lower().rstrip(".") if words else ""
    return first in ("fig", "figure", "see", "illus", "ill") and len(words) <= 4


def _is_debris(token: Token) -> bool:
    chars = token.original
    if chars.isascii():         # the common case: no symbol outside ASCII to look up
        return chars.strip("*+") == "" and chars != ""
    if chars in SEPARATORS:
        return False
    if all(c in _FOOTNOTE_MARKS for c in chars):
        return True
    return all(unicodedata.category(c) in _SYMBOL_CATEGORIES and c not in _MEANINGFUL
               or c == "\ufffd" for c in chars)


def _spaced(shade: str, span: tuple[int, int], line: tuple[int, int]) -> bool:
    before = shade[span[0] - 1] if span[0] > line[0] else " "
    after = shade[span[1]] if span[1] < line[1] else " "
    return before == " " and after == " "


class Dehyphenator:
    """Rejoins words hyphenated across line breaks, judging by the document's own spelling."""

    def __init__(self, text: str):
        self._text = text
        self._compounds: frozenset[str] | None = None   # built on first need, in one pass

    def join(self, before: list[Token], after: list[Token]) -> Token | None:
        """The word that a line break split, if `before` (a line's tokens) ends in its first
        half and a hyphen ("re", "-") and `after` (the next line's) begins with the rest."""
        if not before or not after:
            return None
        tail = after[0]
        if before[-1].original.endswith("\u00ad"):     # a soft hyphen is part of its word
            head, hyphen = before[-1], None
        elif len(before) >= 2 and before[-1].original in ("-", "\u2010") \
                and before[-2].span[1] == before[-1].span[0]:
            head, hyphen = before[-2], before[-1]
        else:
            return None
        if not (head.original[:1].isalpha() and tail.original.isalpha()
                and tail.original[:1].islower()):
            return None
        compound = f"{head.text}-{tail.text}"
        keep = hyphen is not None and compound.lower() in self._hyphenated_words()
        span = (head.span[0], tail.span[1])
        return Token(compound if keep else head.text + tail.text,
                     self._text[span[0]:span[1]], span)

    def _hyphenated_words(self) -> frozenset[str]:
        if self._compounds is None:
            self._compounds = frozenset(unicodedata.normalize("NFKC", m.group()).lower()
                                        for m in _HYPHENATED.finditer(self._text))
        return self._compounds


_LIGATURE_FRAGMENTS = frozenset(["fi", "fl", "ff", "ffi", "ffl", "ft", "st"])


def rejoin_split_ligatures(text: str, lines: list[list[Token]]) -> list[list[Token]]:
    """The tokens of consecutive lines, with a line holding only a ligature's letters ("fi")
    joined to the word it begins at the start of the next line ("lter" → "filter")."""
    out = [list(tokens) for tokens in lines]
    for k in range(len(out) - 1):
        tokens, after = out[k], out[k + 1]
        if len(tokens) == 1 and tokens[0].original.lower() in _LIGATURE_FRAGMENTS and after \
                and after[0].original[:1].islower() and after[0].original.isalpha():
            span = (tokens[0].span[0], after[0].span[1])
            out[k + 1][0] = Token(tokens[0].text + after[0].text, text[span[0]:span[1]], span)
            out[k] = []
    return out


def close_sentence(tokens: list[Token]) -> list[Token]:
    """`tokens` with a period added at the end if nothing closes the sentence."""
    k = len(tokens) - 1
    while k > 0 and tokens[k].text in _CLOSERS:
        k -= 1
    last = tokens[k].text
    if last in _FINAL or last in _NO_PERIOD_AFTER:
        return tokens
    end = tokens[-1].span[1]
    return [*tokens, Token(".", "", (end, end))]
