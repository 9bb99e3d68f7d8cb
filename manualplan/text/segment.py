"""Splitting a pasted manual into a title and sentences.

The text is read as lines, grouped into blocks: a list item starts at a line
that begins with a step marker (`1.`, `1)`, `(1)`, `Step 1:`, `①`, a bullet)
and takes the unmarked lines after it (wrapped text); other lines group into
paragraphs separated by blank lines. Each block is tokenized and split into
sentences at final punctuation, and at a line break after an unpunctuated
line when the next line starts with a capital (lists pasted without periods).
A step pasted inline ("1. Press it. 2. Lift it.") is a marker when its number
comes next in sequence.

The title is the first line when it is not a list item, has no final
punctuation (a trailing `:` or leading `#` marks are dropped from it), is at
most 12 words long, and the next line, if in the same paragraph, neither
continues it in lower case nor belongs to a paragraph of unpunctuated lines.
A document of one such line is a title and no sentences.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field

from manualplan.text.model import Document, Sentence, Token
from manualplan.text.normalize import shadow
from manualplan.text.tokenize import tokenize

_BULLETS = ("-*\u2022\u00b7\u2023\u25e6\u25aa\u25cf\u25cb\u25a0\u25a1\u27a2\u27a4\u25ba\u25b8"
            "\u2013\u2014\u2713\u2714\u2192\u2043")   # - * • · ‣ ◦ ▪ ● ○ ■ □ ➢ ➤ ► ▸ – — ✓ ✔ → ⁃
_MARKER = re.compile(r"""
    (?P<stepword>(?i:step)[ ]*(?P<n1>\d{1,4})(?:[ ]*[:.)\-\u2013\u2014]|(?=[ ]|$)))
  | (?P<number>(?P<n2>\d{1,3})[.)](?=[ ]|$))
  | (?P<paren>\((?P<n3>\d{1,3})\)(?=[ ]|$))
  | (?P<letter>[A-Za-z]\)(?=[ ]|$))
  | (?P<bullet>[""" + re.escape(_BULLETS) + r"""](?=[ ]|$))
""", re.VERBOSE)
_CIRCLED = re.compile(r"[\u2460-\u2473\u24f5-\u24fe\u2776-\u2793]")

_FINAL = frozenset(".!?")
_CLOSERS = frozenset(["''", "'", "-RRB-", "-RSB-", "-RCB-", ".", "!", "?", "..."])
_SENTENCE_END = frozenset([".", "!", "?", "..."])
# A line ending in one of these words runs on into the next line.
_RUNS_ON = frozenset("""a an the and or but nor of to with in on into onto for from at by as
    than then your its their this that these those until unless while when if""".split())
TITLE_MAX_WORDS = 12


@dataclass
class _Block:
    marker: str | None
    step: int | None
    lines: list[tuple[int, int]] = field(default_factory=list)   # content spans


def segment(text: str, source: str = "<string>") -> Document:
    """The title and sentences of a manual's text, with offsets into `text`."""
    shade = shadow(text)
    blocks = _blocks(text, shade)
    title, title_span = _take_title(text, shade, blocks)
    sentences: list[Sentence] = []
    for block in blocks:
        for tokens, marker, step in _split_block(text, shade, block):
            span = (tokens[0].span[0], tokens[-1].span[1])
            sentences.append(Sentence(index=len(sentences) + 1, text=text[span[0]:span[1]],
                                      span=span, tokens=tuple(tokens), marker=marker, step=step))
    return Document(source=source, text=text, title=title, title_span=title_span,
                    sentences=tuple(sentences))


def _lines(text: str) -> list[tuple[int, int]]:
    """[start, end) of each line, without its line break."""
    spans, offset = [], 0
    for line in text.splitlines(keepends=True):
        body = line.rstrip("\r\n\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029")
        spans.append((offset, offset + len(body)))
        offset += len(line)
    return spans


def _blocks(text: str, shade: str) -> list[_Block]:
    blocks: list[_Block] = []
    current: _Block | None = None
    for lo, hi in _lines(text):
        start = _skip_spaces(shade, lo, hi)
        if start == hi:
            current = None          # a blank line ends the block
            continue
        marker = _marker_at(text, shade, start, hi)
        if marker is not None:
            label, step, body = marker
            current = _Block(label, step)
            blocks.append(current)
            body = _skip_spaces(shade, body, hi)
            if body < hi:
                current.lines.append((body, hi))
        elif current is None:
            current = _Block(None, None, [(start, hi)])
            blocks.append(current)
        else:
            current.lines.append((start, hi))
    return blocks


def _skip_spaces(shade: str, lo: int, hi: int) -> int:
    while lo < hi and shade[lo] == " ":
        lo += 1
    return lo


def _marker_at(text: str, shade: str, start: int, end: int) -> tuple[str, int | None, int] | None:
    """(marker as written, step number, offset after it) if the line starts with a marker."""
    if _CIRCLED.match(text, start) and (start + 1 == end or shade[start + 1] == " "):
        return text[start], int(unicodedata.numeric(text[start])), start + 1
    m = _MARKER.match(shade, start, end)
    if m is None:
        return None
    digits = m.group("n1") or m.group("n2") or m.group("n3")
    return text[m.start():m.end()], int(digits) if digits else None, m.end()


def _take_title(text: str, shade: str,
                blocks: list[_Block]) -> tuple[str | None, tuple[int, int] | None]:
    """The title (removed from `blocks`) and its span, if the first line is a heading."""
    if not blocks or blocks[0].marker is not None:
        return None, None
    first = blocks[0]
    lo, hi = first.lines[0]
    hi = len(text[lo:hi].rstrip()) + lo
    following = first.lines[1] if len(first.lines) > 1 else None
    if following is not None and (shade[following[0]].islower()
                                  or not _ends_punctuated(text, shade, first.lines[-1])):
        # The first line runs on in lower case, or the paragraph is a list of unpunctuated
        # lines: it is one of them, not a heading.
        return None, None
    body_lo = lo
    while body_lo < hi and text[body_lo] == "#":
        body_lo += 1
    body_lo = _skip_spaces(shade, body_lo, hi)
    body_hi = hi - 1 if hi > body_lo and shade[hi - 1] == ":" else hi
    body_hi = len(text[body_lo:body_hi].rstrip()) + body_lo
    words = tokenize(text, shade, body_lo, body_hi)
    last = _last_visible(words)
    if (not words or len(words) > TITLE_MAX_WORDS or last in _FINAL
            or not any(ch.isalnum() for t in words for ch in t.text)):
        return None, None
    first.lines.pop(0)
    if not first.lines:
        blocks.pop(0)
    return text[body_lo:body_hi], (body_lo, body_hi)


def _ends_punctuated(text: str, shade: str, line: tuple[int, int]) -> bool:
    return _last_visible(tokenize(text, shade, *line)) in _FINAL


def _last_visible(tokens: list[Token]) -> str:
    """The last character that is not a closing quote or bracket."""
    for t in reversed(tokens):
        if t.text not in _CLOSERS or t.text in _SENTENCE_END:
            return t.text[-1]
    return ""


def _split_block(text: str, shade: str,
                 block: _Block) -> list[tuple[list[Token], str | None, int | None]]:
    """The block's sentences, each with its marker and step (a block may hold inline steps)."""
    sentences: list[tuple[list[Token], str | None, int | None]] = []
    marker, step = block.marker, block.step
    current: list[Token] = []
    for line_no, (lo, hi) in enumerate(block.lines):
        tokens = tokenize(text, shade, lo, hi)
        if not tokens:
            continue
        if current and line_no > 0 and _line_break_ends(current[-1], tokens[0]):
            sentences.append((current, marker, step))
            current = []
        for token in tokens:
            if current and _ends_before(current, token):
                sentences.append((current, marker, step))
                current = []
            current.append(token)
            inline = _inline_step(shade, current, step, hi)
            if inline is not None:
                marker, step = text[current[0].span[0]:current[1].span[1]], inline
                current = []
    if current:
        sentences.append((current, marker, step))
    return sentences


def _inline_step(shade: str, current: list[Token], step: int | None, line_end: int) -> int | None:
    """The number of a step marker written inside a line ("... key. 2. Lift ..."), if
    `current` is one: the next number in sequence, then `.` or `)`, then a space."""
    if len(current) != 2:
        return None
    number, mark = current
    expected = 1 if step is None else step + 1
    if mark.text not in (".", "-RRB-") or mark.span[0] != number.span[1]:
        return None
    if mark.span[1] < line_end and shade[mark.span[1]] != " ":
        return None
    digits = shade[number.span[0]:number.span[1]]
    if not (digits.isdigit() and digits.isascii() and int(digits) == expected):
        return None
    return expected


def _ends_before(current: list[Token], token: Token) -> bool:
    """Does a sentence end between `current` and `token`?"""
    if token.text in _CLOSERS:
        return False        # closing quotes, brackets and further marks stay with the sentence
    k = len(current) - 1
    while k > 0 and current[k].text in _CLOSERS and current[k].text not in _SENTENCE_END:
        k -= 1
    if current[k].text not in _SENTENCE_END:
        return False
    if not token.original[:1].islower():
        return True
    # `"Is it on?" he asked.` and `Wait... then pour.` go on in lower case.
    return not (current[k].text == "..." or any(t.text in ("''", "'") for t in current[k + 1:]))


def _line_break_ends(last: Token, first: Token) -> bool:
    """A line break ends a sentence when an unpunctuated line meets a capitalized one."""
    if last.text in _SENTENCE_END or not first.original[:1].isupper():
        return False
    if last.text.lower() in _RUNS_ON or not last.original[-1:].isalnum():
        return False
    return True
