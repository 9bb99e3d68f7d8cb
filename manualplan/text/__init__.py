"""text stage: a manual's text -> title, sentences and PTB tokens with offsets."""

from manualplan.text.model import Document, Sentence, Token
from manualplan.text.pretokenized import pretokenized
from manualplan.text.segment import segment

__all__ = ["Document", "Sentence", "Token", "pretokenized", "segment"]
