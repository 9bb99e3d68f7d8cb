"""The Tregex relation reference in `rules/README.md`, written from the relation table.

    python -m manualplan.rules.tregex.reference            # print the reference
    python -m manualplan.rules.tregex.reference --write    # put it into rules/README.md
    python -m manualplan.rules.tregex.reference --check    # exit 1 if the README's is stale

Each example of the table is run on its tree, and the reference shows what it matched, so
the reference cannot claim a match the matcher does not make. The README keeps the section
between the BEGIN and END markers; a test fails when it differs from what this writes.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

from manualplan.errors import ManualplanError
from manualplan.io import read_text, write_text
from manualplan.rules.tregex.matcher import compile_pattern
from manualplan.rules.tregex.relations import RELATIONS, RelationDef, spellings
from manualplan.trees import Tree

BEGIN = ("<!-- BEGIN relation reference: written by `python -m manualplan.rules.tregex.reference"
         " --write` from manualplan/rules/tregex/relations.py; do not edit by hand -->")
END = "<!-- END relation reference -->"


def reference() -> str:
    """The reference section: the example trees, then one table row per relation."""
    trees = list(dict.fromkeys(r.example_tree for r in RELATIONS))
    names = {text: f"T{i}" for i, text in enumerate(trees, 1)}
    lines = [BEGIN, "", "The examples run on these trees:", ""]
    lines += [f"- {names[text]}: `{text}`" for text in trees]
    lines += ["", "| relation | meaning | example | matches |", "|---|---|---|---|"]
    for relation in RELATIONS:
        spelled = ", ".join(f"`{_cell(s)}`" for s in spellings(relation))
        lines.append(f"| {spelled} | {_cell(relation.meaning)} | `{_cell(relation.example)}` "
                     f"on {names[relation.example_tree]} | {_cell(matched(relation))} |")
    lines += ["", END]
    return "\n".join(lines)


def matched(relation: RelationDef) -> str:
    """What the relation's example matches in its tree: each node's label and words, in
    match order, with the number of matches where there are several."""
    tree = Tree.from_ptb(relation.example_tree)
    found = Counter(m.node for m in compile_pattern(relation.example).matches(tree))
    if not found:
        raise ValueError(f"the example {relation.example!r} of relation {relation.operators[0]!r} "
                         f"matches nothing in {relation.example_tree}")
    return "; ".join(f"{tree.labels[n]} *{' '.join(tree.words(n))}*"
                     + (f" ({k} matches)" if k > 1 else "") for n, k in found.items())


def _cell(text: str) -> str:
    # A `|` would end a Markdown table cell.
    return text.replace("|", "\\|")


def replace_section(readme: str, section: str) -> str:
    """`readme` with its reference section replaced by `section`."""
    start, end = readme.find(BEGIN), readme.find(END)
    if start < 0 or end < start:
        raise ValueError(f"no relation reference section (a line {BEGIN!r}, then {END!r})")
    return readme[:start] + section + readme[end + len(END):]


def default_readme() -> Path:
    """The README of the shipped rule files (rules/README.md in a checkout)."""
    from manualplan.data import rules_dir
    return rules_dir() / "README.md"


def main(argv: list[str] | None = None) -> int:
    """Print the reference, write it into the README, or check that the README has it."""
    parser = argparse.ArgumentParser(prog="python -m manualplan.rules.tregex.reference",
                                     description=__doc__.split("\n\n")[0])
    action = parser.add_mutually_exclusive_group()
    action.add_argument("--write", action="store_true", help="update the README's section")
    action.add_argument("--check", action="store_true",
                        help="exit 1 if the README's section is not what would be written")
    parser.add_argument("--readme", type=Path, default=None,
                        help="the README to write or check (default: rules/README.md)")
    args = parser.parse_args(argv)
    path = args.readme or default_readme()
    try:
        section = reference()
    except ValueError as e:     # an example that matches nothing
        print(f"error: {e}", file=sys.stderr)
        return 2
    if not (args.write or args.check):
        print(section)
        return 0
    try:
        text = read_text(path)
        updated = replace_section(text, section)
    except ManualplanError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ValueError as e:     # a README without the section
        print(f"{path}: error: {e}", file=sys.stderr)
        return 2
    if args.check and updated != text:
        print(f"{path}: the relation reference is stale; run "
              "manualplan rules reference --write", file=sys.stderr)
        return 1
    if args.write and updated != text:
        try:
            write_text(path, updated)
        except ManualplanError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    return 0

if __name__ == "__main__":
    sys.exit(main())
