"""The built-in parser: an unlexicalized PCFG in the manner of Klein & Manning (2003).

    from manualplan.parse.pcfg import PcfgParser
    parser = PcfgParser.load_default()
    outcome = parser.parse(["Press", "the", "button", "."])
    outcome.tree      # Tree rooted (ROOT ...)
"""

from manualplan.parse.pcfg.parser import MAX_CKY_TOKENS, ParseOutcome, PcfgParser

__all__ = ["MAX_CKY_TOKENS", "ParseOutcome", "PcfgParser"]
