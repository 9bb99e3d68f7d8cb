"""Property tests: segmentation never raises and its offsets always point into the text."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from manualplan.text import Document, pretokenized, segment

# Text made to hit the interesting paths: markers, quotes, clitics, odd spaces and forms.
PIECES = st.sampled_from([
    "1.", "2)", "(3)", "Step 4:", "•", "-", "*", "①", "Press", "the", "K-Cup", "Lock/Unlock",
    "Don't", "can’t", "users'", "“", "”", '"', "'", "‘", "’", "(", ")", "[", "]", ".", ",", "!",
    "?", "...", "…", "e.g.", "No.", "etc.", "1.5", "10,000", "—", "–", "\u00a0", "\u3000",
    "\u200b", "\u00ad", "ﬁ", "Ｐｒｅｓｓ", "\u0301", "\r\n", "\n", "\n\n", "\t", " ", "#", ":",
    "\x07", "\ue000", "🙂", "¨", "⑴", "⓵", "❶", "١.", "\u0085", "\u2028",
])
MANUALS = st.lists(st.one_of(PIECES, st.text(max_size=6)), max_size=40).map(" ".join)
ANY_TEXT = st.text(max_size=200)


def check(doc: Document, text: str) -> None:
    assert doc.text == text
    previous_start = previous_end = 0
    for n, s in enumerate(doc.sentences, start=1):
        assert s.index == n
        assert s.tokens, "a sentence has at least one token"
        assert 0 <= s.span[0] < s.span[1] <= len(text)
        assert s.span[0] >= previous_start, "sentences are in order"
        previous_start = s.span[0]
        if text[s.span[0]:s.span[1]] != s.text:
            # A table's cell read down its column: its pieces, one a line, each in the text.
            assert all(piece in text[s.span[0]:s.span[1]] for piece in s.text.split("\n"))
        else:
            assert s.span[0] >= previous_end, "only a table's cells read down a column overlap"
            previous_end = s.span[1]
        last = s.span[0]
        for n, t in enumerate(s.tokens):
            if t.original == "":
                assert n == len(s.tokens) - 1 and t.text == "." and t.span == (s.span[1],) * 2, \
                    "an added token is the period closing its sentence"
                continue
            assert s.span[0] <= t.span[0] < t.span[1] <= s.span[1]
            assert t.span[0] >= last, "tokens are in order and do not overlap"
            last = t.span[1]
            assert text[t.span[0]:t.span[1]] == t.original
            assert t.text and not any(c.isspace() for c in t.text)
            assert not any(c in "()" for c in t.text), "brackets are -LRB- / -RRB-"
    if doc.title is not None:
        lo, hi = doc.title_span
        assert text[lo:hi] == doc.title and doc.title.strip() == doc.title
        assert all(s.span[0] >= hi for s in doc.sentences)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(MANUALS)
def test_segment_manual_like_text(text):
    check(segment(text), text)


@settings(max_examples=300, deadline=None)
@given(ANY_TEXT)
def test_segment_any_text(text):
    check(segment(text), text)


@settings(max_examples=100, deadline=None)
@given(ANY_TEXT)
def test_pretokenized_any_text(text):
    doc = pretokenized(text)
    check(doc, text)
    assert [t.original for s in doc.sentences for t in s.tokens] == text.split()
