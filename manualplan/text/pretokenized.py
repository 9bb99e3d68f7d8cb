"""Documents given already tokenized: one sentence per line, tokens between spaces."""

from __future__ import annotations

import re

from manualplan.text.model import Document, Sentence, Token
from manualplan.text.normalize import escape_brackets

_TOKEN = re.compile(r"\S+")


def pretokenized(text: str, source: str = "<string>") -> Document:
    """Each non-blank line is a sentence; its tokens are taken as written (brackets escaped)."""
    sentences: list[Sentence] = []
    offset = 0
    for line in text.splitlines(keepends=True):
        tokens = tuple(Token(escape_brackets(m.group()), m.group(),
                             (offset + m.start(), offset + m.end()))
                       for m in _TOKEN.finditer(line))
        if tokens:
            span = (tokens[0].span[0], tokens[-1].span[1])
            sentences.append(Sentence(len(sentences) + 1, text[span[0]:span[1]], span, tokens))
        offset += len(line)
    return Document(source, text, None, None, tuple(sentences))
