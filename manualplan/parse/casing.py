"""The ordinary-case view of a line written in capitals, for tagging and parsing.

Manuals set headings, warnings and whole steps in capitals ("NEVER RUN THE MOTOR WITHOUT
THE JAR") or in Title Case ("Never Run the Motor Without the Jar in Place"). Parsers learn
from ordinary text, where a capital marks a name: read as written, every word of such a line
looks like a proper noun and the verb is lost. A parser parses the view
`ordinary_case(tokens)` instead and puts the original words back as the tree's leaves, so
the line parses as its ordinary-case form while the tree still shows what was written.

An ordinary line is left alone, and so are the capitals inside it ("Press the POWER
button"): only a line that is capitals or Title Case throughout is rewritten, and a line
that starts in lower case (a list item whose capital was lost) gets its capital back.
"""

from __future__ import annotations

from collections.abc import Sequence

# Words that Title Case leaves in lower case; they say nothing about the line's case.
MINOR_WORDS = frozenset(
    "a an the and or nor but so yet as at by for from in into of off on onto out over per "
    "to up via with without than then if".split())
# PTB's escaped brackets are capitals that are not words.
PTB_ESCAPES = frozenset({"-LRB-", "-RRB-", "-LSB-", "-RSB-", "-LCB-", "-RCB-"})


def _is_word(token: str) -> bool:
    return token not in PTB_ESCAPES and any(c.isalpha() for c in token)


def _all_capitals(token: str) -> bool:
    return not any(c.islower() for c in token)


def case_style(tokens: Sequence[str]) -> str:
    """How a line is cased: "capitals", "title", "lower" (its first word lower case) or
    "ordinary"."""
    words = [t for t in tokens if _is_word(t)]
    long_words = [w for w in words if sum(c.isalpha() for c in w) >= 2]
    if len(long_words) >= 2 and all(_all_capitals(w) for w in words):
        return "capitals"
    content = [w for w in words[1:] if w.lower() not in MINOR_WORDS and len(w) >= 2]
    if (len(content) >= 2 and all(w[0].isupper() for w in content)
            and any(not _all_capitals(w) for w in content)):
        return "title"
    if words and words[0] == tokens[0] and words[0].isalpha() and words[0].islower():
        return "lower"
    return "ordinary"


def ordinary_case(tokens: Sequence[str]) -> list[str]:
    """`tokens` as an ordinary sentence would write them (same number, same order)."""
    tokens = list(tokens)
    style = case_style(tokens)
    if style == "ordinary":
        return tokens
    if style == "lower":
        return [tokens[0].capitalize()] + tokens[1:]
    first = next(i for i, t in enumerate(tokens) if _is_word(t))
    out = []
    for i, token in enumerate(tokens):
        if not _is_word(token) or i < first or (style == "title" and _all_capitals(token)
                                                 and len(token) >= 2):
            out.append(token)       # in Title Case, capitals stay: a key name (the OK Button)
        elif i == first:
            out.append(token[0] + token[1:].lower())
        else:
            out.append(token.lower())
    return out
