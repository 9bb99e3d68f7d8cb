"""rules stage: Tregex patterns, Tsurgeon operations, and `.rules` files that combine them.

    from manualplan.rules import load_rules
    result = load_rules("rules/").run(tree)    # RuleResult: pruned tree, records, trace
"""

from manualplan.rules.engine import RuleSet, check_rules, load_rules
from manualplan.rules.records import Firing, NodeSpan, Record, RuleResult, Skip

__all__ = ["Firing", "NodeSpan", "Record", "RuleResult", "RuleSet", "Skip", "check_rules",
           "load_rules"]
