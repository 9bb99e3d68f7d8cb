"""From an NP's tokens (as a rule bound it) to an ObjectRef: head noun, modifiers, surface text.

The rules choose *which* NP is the object; this module only reads that NP's own
tokens: the head is its last noun, the modifiers are the compound words before
it (nouns, quoted names, capitalized words of a name such as "Hot Water"), and
never determiners, numbers or ordinary adjectives ("a flat surface" → surface).
"""

from __future__ import annotations

from collections.abc import Sequence

from manualplan.plan.model import ObjectRef

NOUN_TAGS = frozenset({"NN", "NNS", "NNP", "NNPS"})
# Tags that can still be part of a compound name in front of the head.
COMPOUND_TAGS = NOUN_TAGS | {"VBG", "FW", "SYM"}
NAME_TAGS = frozenset({"JJ", "VBN", "VB", "CD"})    # count only when written as a name (capitalized)
QUOTES = frozenset({"``", "''", "`", "'", '"'})
PRONOUNS = frozenset({"it", "them", "this", "that", "these", "those", "one"})


def detokenize(words: Sequence[str]) -> str:
    """Tokens back to readable text: quotes and punctuation re-attached."""
    out: list[str] = []
    glue_next = False
    for w in words:
        text = {"``": "“", "''": "”", "-LRB-": "(", "-RRB-": ")", "n't": "n't"}.get(w, w)
        attach = w in {",", ".", ":", ";", "''", "-RRB-", "n't", "'s", "%", "?", "!"} or glue_next
        if out and attach:
            out[-1] += text
        else:
            out.append(text)
        glue_next = w in {"``", "-LRB-", "$"}
    return " ".join(out)


def object_ref(words: Sequence[str], tags: Sequence[str]) -> ObjectRef | None:
    """The object an NP names, or None if it holds no noun (or pronoun)."""
    # A symbol the parser tagged as a noun ("Press < and > keys") names nothing, nor is it part
    # of a name (a tag no set here holds; SYM would count as a compound word).
    tags = [t if t in QUOTES or any(c.isalnum() for c in w) else "-SYMBOL-"
            for w, t in zip(words, tags)]
    head_at = _head_index(tags)
    if head_at is None:
        pronoun = next((w for w, t in zip(words, tags) if t == "PRP" and w.lower() in PRONOUNS), None)
        return ObjectRef(head=pronoun.lower(), text=detokenize(words)) if pronoun else None
    modifiers: list[str] = []
    i = head_at - 1
    in_quotes = False
    while i >= 0:
        w, t = words[i], tags[i]
        if w in QUOTES or t in QUOTES:
            in_quotes = not in_quotes
            i -= 1
            continue
        if in_quotes or t in COMPOUND_TAGS or (t in NAME_TAGS and w[:1].isupper() and i > 0):
            modifiers.append(w)
            i -= 1
            continue
        if t in NAME_TAGS and w[:1].isupper() and i == 0 and modifiers:
            # Sentence-initial capital says nothing; a name's first word does ("Hot Water").
            modifiers.append(w)
        break
    return ObjectRef(head=words[head_at].lower(), modifiers=tuple(reversed(modifiers)),
                     text=detokenize(words))


def _head_index(tags: Sequence[str]) -> int | None:
    """The last noun of the first run of nouns-and-their-modifiers (before any PP or clause)."""
    head = None
    for i, t in enumerate(tags):
        if t in NOUN_TAGS:
            head = i
        elif head is not None and t in {"IN", "TO", ",", "CC", "WDT", "WP", "VBZ", "VBD", "MD"}:
            break
    return head
