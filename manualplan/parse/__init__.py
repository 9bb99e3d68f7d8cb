"""parse stage: sentences -> constituency trees, through a backend, a cache and fallbacks."""

from manualplan.parse.backend import PARSER_NAMES, ParseOutcome, ParserBackend, get_parser
from manualplan.parse.cache import ParseCache, ParseCacheWarning, default_cache_directory
from manualplan.parse.frontend import ParsedSentence, parse_document, parse_tokens

__all__ = ["PARSER_NAMES", "ParseCache", "ParseCacheWarning", "ParseOutcome", "ParsedSentence",
           "ParserBackend", "default_cache_directory", "get_parser", "parse_document",
           "parse_tokens"]
