"""The built-in parser: an unlexicalized PCFG in the manner of Klein & Manning (2003).

    from manualplan.parse.pcfg import PcfgParser
    parser = PcfgParser.load_default()
    outcome = parser.parse(["Press", "the", "button", "."])
    outcome.tree      # Tree rooted (ROOT ...)

Importing this package is cheap: the parser module is imported on first attribute access
(PEP 562), and the CKY kernels (numba) only when a model is loaded.
`PcfgParser.default_model_id()` gives the shipped model's identity without loading it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from manualplan.parse.pcfg.parser import MAX_CKY_TOKENS, ParseOutcome, PcfgParser

__all__ = ["MAX_CKY_TOKENS", "ParseOutcome", "PcfgParser"]


def __getattr__(name: str):
    if name in __all__:
        return getattr(importlib.import_module("manualplan.parse.pcfg.parser"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(list(globals()) + __all__)
