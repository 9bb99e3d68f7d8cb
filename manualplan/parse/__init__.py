"""parse stage: sentences -> constituency trees, through a backend, a cache and fallbacks.

`manualplan.parse` is also the Python API's `parse`: `manualplan.parse(manual, ...)` calls
`manualplan.api.parse`. The package and the function share the attribute `parse` of
`manualplan` (importing a subpackage sets it), so the package itself is made callable.
"""

import sys
import types

from manualplan.parse.backend import PARSER_NAMES, ParseOutcome, ParserBackend, get_parser
from manualplan.parse.cache import ParseCache, ParseCacheWarning, default_cache_directory
from manualplan.parse.frontend import ParsedSentence, parse_document, parse_tokens

__all__ = ["PARSER_NAMES", "ParseCache", "ParseCacheWarning", "ParseOutcome", "ParsedSentence",
           "ParserBackend", "default_cache_directory", "get_parser", "parse_document",
           "parse_tokens"]


class _CallablePackage(types.ModuleType):
    def __call__(self, manual, **options):
        """The parsed sentences of `manual`: `manualplan.api.parse(manual, **options)`."""
        from manualplan.api import parse
        return parse(manual, **options)


sys.modules[__name__].__class__ = _CallablePackage
