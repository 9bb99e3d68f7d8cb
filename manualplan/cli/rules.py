"""`manualplan rules check|test|trace`: tools for people who write `.rules` files."""

from __future__ import annotations

import argparse
import json
import sys


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan rules` on its parser: what it does, its arguments, its `run`."""
    parser.description = "Tools for .rules files (see rules/README.md for the language)."
    sub = parser.add_subparsers(dest="rules_command", metavar="ACTION")
    sub.required = True

    check = sub.add_parser("check", help="validate rule files; print every problem found",
                           description="Validate rule files: syntax, includes, stages, "
                           "patterns, operations, emit names, examples. Exit 2 on any error.")
    check.add_argument("paths", nargs="+", metavar="FILE",
                       help="a .rules file, or a directory of them")
    check.set_defaults(rules_run=run_check)

    test = sub.add_parser("test", help="run the examples the rules carry",
                          description="Run every rule's examples; show a diff for each that "
                          "fails. Exit 1 if any failed, 2 if the files have errors.")
    test.add_argument("paths", nargs="+", metavar="FILE",
                      help="a .rules file, or a directory of them")
    test.add_argument("-q", "--quiet", action="store_true", help="print failures only")
    test.add_argument("-k", dest="select", metavar="TEXT",
                      help="only rules whose id (file.rules:rule) contains TEXT")
    test.set_defaults(rules_run=run_test)

    trace = sub.add_parser("trace", help="show which rule fired on which subtree",
                           description="Run the rules on each tree of TREEFILE and show, stage "
                           "by stage, which rule fired on which subtree and what it made.")
    trace.add_argument("rules", nargs="+", metavar="RULES",
                       help="a .rules file, or a directory of them")
    trace.add_argument("treefile", metavar="TREEFILE",
                       help="PTB trees, one or more ('-' reads standard input)")
    trace.add_argument("--json", action="store_true", help="one JSON object per tree")
    trace.set_defaults(rules_run=run_trace)

    reference = sub.add_parser(
        "reference", help="print, write or check the Tregex relation reference",
        description="The Tregex relation reference of rules/README.md, made from the relation "
        "table with each example run: printed, written into the README (--write), or checked "
        "against it (--check: exit 1 when the README's is stale).")
    action = reference.add_mutually_exclusive_group()
    action.add_argument("--write", action="store_true", help="update the README's section")
    action.add_argument("--check", action="store_true",
                        help="exit 1 if the README's section is not what --write would write")
    reference.add_argument("--readme", metavar="FILE",
                           help="the README to write or check (default: the shipped rules/README.md)")
    reference.set_defaults(rules_run=run_reference)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan rules SUBCOMMAND` (check, test, trace, reference); the exit code."""
    return args.rules_run(args)


def run_check(args: argparse.Namespace) -> int:
    """`manualplan rules check`: load the rule files and report every error; 2 if any."""
    from manualplan.rules import check_rules
    ruleset, errors = check_rules(args.paths)
    if errors:
        for e in errors:
            print(e, file=sys.stderr)
        print(f"{len(errors)} error{'s' if len(errors) != 1 else ''}", file=sys.stderr)
        return 2
    n_rules, n_stages = len(ruleset.rules), len(ruleset.stages)
    print(f"ok: {n_rules} rule{'s' if n_rules != 1 else ''} in "
          f"{n_stages} stage{'s' if n_stages != 1 else ''}")
    return 0


def run_test(args: argparse.Namespace) -> int:
    """`manualplan rules test`: run the rules' own examples; 1 if one fails."""
    from manualplan.errors import ManualplanError
    from manualplan.rules import load_rules
    ruleset = load_rules(args.paths)
    chosen = [r for r in ruleset.rules if not args.select or args.select in r.id]
    if not chosen:
        raise ManualplanError(f"no rule id contains {args.select!r}")
    outcomes = [ruleset.check_example(r, ex) for r in chosen for ex in r.examples]
    failed = [o for o in outcomes if not o.passed]
    for o in outcomes:
        if o.passed and args.quiet:
            continue
        head = f"{o.where}: {'PASS' if o.passed else 'FAIL'} {o.rule.id} example {o.example.number}"
        print(head)
        if o.diff:
            print("\n".join("    " + line for line in o.diff.splitlines()))
    untested = [r.id for r in chosen if not r.examples]
    summary = f"{len(outcomes) - len(failed)} passed, {len(failed)} failed"
    if untested:
        summary += f"; {len(untested)} rule{'s' if len(untested) != 1 else ''} without examples: "
        summary += ", ".join(untested)
    print(summary)
    return 1 if failed else 0


def run_trace(args: argparse.Namespace) -> int:
    """`manualplan rules trace`: which rule fired where on each tree, and what it made."""
    from manualplan.rules import load_rules
    from manualplan.trees.ptb import iter_tree_file
    ruleset = load_rules(args.rules)
    # A stream: each tree is traced as it is read, so a treebank of any size fits in memory.
    for number, tree in enumerate(iter_tree_file(args.treefile), 1):
        result = ruleset.run(tree)
        if args.json:
            print(json.dumps(_trace_json(number, result), ensure_ascii=False))
        else:
            print("\n".join(_trace_lines(number, result)))
    return 0


def run_reference(args: argparse.Namespace) -> int:
    """`manualplan rules reference`: the relation reference's own command line does it."""
    from manualplan.rules.tregex.reference import main

    argv = ["--write"] if args.write else ["--check"] if args.check else []
    return main(argv + (["--readme", args.readme] if args.readme else []))


def _trace_lines(number: int, result) -> list[str]:
    lines = [f"tree {number}: {result.tree.to_ptb()}"]
    if not result.fired and not result.skipped:
        lines.append("  no rule fired")
    stages = list(dict.fromkeys([f.stage for f in result.fired] + [s.stage for s in result.skipped]))
    for stage in stages:
        lines.extend(_stage_lines([f for f in result.fired if f.stage == stage],
                                  [s for s in result.skipped if s.stage == stage]))
    lines.append(f"  result: {'nothing (pruned away)' if result.pruned is None else result.pruned.to_ptb()}")
    for r in result.records:
        fields = ", ".join(f"{k}={_field_text(v)}" for k, v in r.fields.items())
        lines.append(f"  record: {r.type}({fields})  [{r.rule}]")
    return lines


def _stage_lines(fired, skipped) -> list[str]:
    lines = []
    for f in fired:
        lines.append(f"  {f.stage}: {f.rule} fired on {f.span.describe()}")
        if f.record is not None:
            lines.append(f"      on:     {f.before}")
            lines.append(f"      emit:   {f.after}")
        else:
            lines.append(f"      before: {f.before}")
            lines.append(f"      after:  {'nothing (the whole tree is pruned away)' if f.after is None else f.after}")
    for s in skipped:
        lines.append(f"  {s.stage}: {s.rule} skipped {s.span.describe()}: {s.reason}")
    return lines


def _field_text(value) -> str:
    from manualplan.rules import NodeSpan
    if isinstance(value, NodeSpan):
        return value.describe()
    return "none" if value is None else json.dumps(value, ensure_ascii=False)


def _span_json(span) -> dict:
    return {"label": span.label, "node": span.node, "first_leaf": span.first_leaf,
            "last_leaf": span.last_leaf, "words": list(span.words), "tags": list(span.tags),
            "ptb": span.ptb}


def _trace_json(number: int, result) -> dict:
    from manualplan.rules import NodeSpan

    def value(v):
        return _span_json(v) if isinstance(v, NodeSpan) else v
    return {
        "tree": number,
        "input": result.tree.to_ptb(),
        "pruned": None if result.pruned is None else result.pruned.to_ptb(),
        "fired": [{"stage": f.stage, "rule": f.rule, "span": _span_json(f.span),
                   "before": f.before, "after": f.after} for f in result.fired],
        "skipped": [{"stage": s.stage, "rule": s.rule, "span": _span_json(s.span),
                     "reason": s.reason} for s in result.skipped],
        "records": [{"type": r.type, "rule": r.rule, "stage": r.stage,
                     "anchor": _span_json(r.anchor),
                     "fields": {k: value(v) for k, v in r.fields.items()}}
                    for r in result.records],
    }
