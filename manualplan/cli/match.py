"""`manualplan match PATTERN TREEFILE...`: every Tregex match over files of PTB trees.

The flags are Stanford's TregexPattern command line where it has one (`-h NAME`, `-w`, `-t`,
`-u`, `-s`, `-n`, `-f`, `-o`, `-v`, `-x`, `-e`, `-C`), and grep's where it has none (`-l`,
exit 1 when nothing matched). Files are read as a stream, one tree at a time.
"""

from __future__ import annotations

import argparse
import sys

_STDIN_NAME = "<stdin>"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan match` on its parser: what it does, its arguments, its `run`."""
    from manualplan.trees.ptb import TREE_SUFFIXES
    parser.description = (
        "Print every match of a Tregex pattern over files of Penn Treebank trees, one "
        "matched subtree per line, in Tregex's order and multiplicity. Exit 0 if anything "
        "matched, 1 if nothing did, 2 on an error (a bad pattern or tree file; the other "
        "files are still searched).")
    parser.epilog = (
        "A pattern that starts with '-' (such as -NONE- > NP) goes after '--': manualplan "
        "match -- '-NONE- > NP' trees.mrg. As in Stanford's Tregex, -h names a node, so "
        "help is --help.")
    parser.add_argument("pattern", help="a Tregex pattern, e.g. 'VP < (VB $+ NP=obj)'")
    parser.add_argument("treefiles", nargs="+", metavar="TREEFILE",
                        help="a file of bracketed trees (any whitespace between them), - for "
                        "standard input, or a directory: its files named *"
                        + ", *".join(TREE_SUFFIXES) + " (see -e), subdirectories included, "
                        "in sorted order")
    # Stanford's -h NAME takes the place of argparse's -h (--help stays): a group made after
    # this takes the parser's "resolve" and so may take -h over.
    parser.conflict_handler = "resolve"
    what = parser.add_argument_group("what to print")
    what.add_argument("-h", dest="handles", action="append", metavar="NAME",
                      help="the node named NAME (=NAME in the pattern) instead of the matched "
                      "node; repeat it to print several, in the order given")
    what.add_argument("-w", dest="whole_tree", action="store_true",
                      help="the whole tree the match is in (once per match)")
    what.add_argument("-v", dest="nonmatching", action="store_true",
                      help="the trees with no match, instead of matches")
    what.add_argument("-o", dest="once_per_node", action="store_true",
                      help="each node once, however many ways the pattern matches there")
    only = what.add_mutually_exclusive_group()
    only.add_argument("-C", "--count", action="store_true",
                      help="only the number of matches (with -v: of trees without one)")
    only.add_argument("-l", "--files-with-matches", action="store_true",
                      help="only the name of each file with a match (grep's -l)")
    only.add_argument("-x", dest="codes", action="store_true",
                      help="each match as tgrep2's code TREE:NODE (both from 1, the nodes in "
                      "preorder, words included)")
    only.add_argument("--json", action="store_true",
                      help="one JSON object per match: file, tree index (from 0), leaf span, "
                      "label, named nodes")
    how = parser.add_argument_group("how to print a tree or node")
    form = how.add_mutually_exclusive_group()
    form.add_argument("-t", dest="words", action="store_true",
                      help="only its words (of the whole tree with -w)")
    form.add_argument("-u", dest="label_only", action="store_true", help="only its label")
    form.add_argument("-s", dest="one_line", action="store_true",
                      help="on one line: the default here (Stanford's default is --pretty)")
    form.add_argument("--pretty", action="store_true",
                      help="indented brackets, one phrase per line")
    how.add_argument("-n", dest="numbers", action="store_true",
                     help="the tree's number in its file (from 1) before each match")
    how.add_argument("-f", dest="file_names", action="store_true",
                     help="a line '# FILE' before each match")
    files = parser.add_argument_group("which files")
    files.add_argument("-e", dest="extensions", action="append", metavar="EXT",
                       help="in a directory, read the files ending in EXT (.txt or txt) "
                       "instead; repeat it for several")
    parser.add_argument("--max-matches", type=int, metavar="N",
                        help="stop with an error (exit 3) when one tree has more than N matches "
                             "(default 100,000, or $MANUALPLAN_MAX_MATCHES)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan match` with the parsed `args`; the exit code."""
    from manualplan.cli.main import error_text
    from manualplan.errors import ManualplanError
    from manualplan.rules.tregex import compile_pattern
    from manualplan.trees.ptb import TREE_SUFFIXES, iter_tree_file, tree_files

    _check_flags(args)
    pattern = compile_pattern(args.pattern, source="<pattern>")
    if args.max_matches is not None:
        if args.max_matches < 1:
            raise ManualplanError(f"--max-matches {args.max_matches}: give 1 or more")
        pattern.max_matches = args.max_matches
    missing = [h for h in args.handles or () if h not in pattern.names]
    if missing:
        named = ", ".join(sorted(pattern.names)) or "none"
        raise ManualplanError(f"-h {missing[0]}: the pattern names no node {missing[0]!r} "
                              f"(its names: {named})")
    suffixes = (tuple("." + e.lstrip(".") for e in args.extensions) if args.extensions
                else TREE_SUFFIXES)
    search = _searcher(args, pattern)
    total = 0
    found = False
    failed = 0      # the highest exit code of a file that could not be searched

    def report(error: ManualplanError) -> None:     # and go on with the other files
        nonlocal failed
        failed = max(failed, error.exit_code)
        print(error_text(error, "match"), file=sys.stderr)
    for argument in args.treefiles:
        try:
            paths = list(tree_files([argument], suffixes))
        except ManualplanError as e:    # a directory without tree files
            report(e)
            continue
        for path in paths:
            try:
                hits = search(_STDIN_NAME if path == "-" else path, iter_tree_file(path))
            except ManualplanError as e:
                report(e)
                continue
            total += hits
            found = found or hits > 0
    # A total over the files that could be read would look complete: print none.
    if args.count and not failed:
        sys.stdout.write(f"{total}\n")
    return failed or (0 if found else 1)


def _check_flags(args: argparse.Namespace) -> None:
    from manualplan.errors import ManualplanError
    if args.whole_tree and args.handles:
        raise ManualplanError("-w and -h: print either the whole tree or the named nodes")
    if args.nonmatching:
        clash = [flag for flag, on in (("--json", args.json), ("-x", args.codes),
                                       ("-l", args.files_with_matches), ("-h", args.handles),
                                       ("-o", args.once_per_node)) if on]
        if clash:
            raise ManualplanError(f"-v prints trees without a match, so {clash[0]} has no "
                                  "match to work on")


def _searcher(args: argparse.Namespace, pattern):
    """search(file name, trees) -> how many matches (with -v: trees without one) it found,
    writing what the flags ask for each."""
    write = sys.stdout.write
    show = _node_printer(args)
    count_only, handles = args.count, args.handles
    if args.json:
        import json     # here, not at the top: the other outputs needn't pay to load it

    def search(name: str, trees) -> int:
        hits = 0
        for index, tree in enumerate(trees):
            if args.nonmatching:
                if pattern.first_match(tree) is None:
                    hits += 1
                    if not count_only:
                        write(_prefix(args, name, index) + show(tree, 0) + "\n")
                continue
            if count_only and not args.once_per_node:
                hits += pattern.count(tree)     # counted, not enumerated, where it can be
                continue
            matches = pattern.matches(tree)
            for m in _first_per_node(matches) if args.once_per_node else matches:
                hits += 1
                if count_only:
                    continue
                if args.files_with_matches:
                    write(name + "\n")
                    return hits
                if args.json:
                    write(json.dumps(_json_row(name, index, tree, m), ensure_ascii=False) + "\n")
                elif args.codes:
                    write(f"{index + 1}:{m.node + 1}\n")
                else:
                    # A name under `?` or in one side of `|` may be unbound in this match.
                    nodes = ([0] if args.whole_tree else [m.names[h] for h in handles if h in m.names]
                             if handles else [m.node])
                    if nodes:
                        write(_prefix(args, name, index)
                              + "\n".join(show(tree, n) for n in nodes) + "\n")
        return hits
    return search


def _first_per_node(matches):
    """The matches each at a node the one before was not at (-o): Tregex gives a node's
    ways one after another."""
    last = None
    for m in matches:
        if m.node != last:
            last = m.node
            yield m


def _prefix(args: argparse.Namespace, name: str, index: int) -> str:
    return ((f"# {name}\n" if args.file_names else "")
            + (f"{index + 1}: " if args.numbers else ""))


def _node_printer(args: argparse.Namespace):
    """show(tree, node) -> the text printed for `node`, as -t, -u, --pretty ask."""
    if args.words:
        return lambda tree, n: " ".join(tree.words(n))
    if args.label_only:
        return lambda tree, n: tree.labels[n]
    if args.pretty:
        return lambda tree, n: tree.pretty(n)
    return lambda tree, n: tree.to_ptb(n)


def _span(tree, node: int) -> list:
    return [tree.leaf_lo[node], tree.leaf_hi[node]]


def _json_row(name: str, index: int, tree, m) -> dict:
    row = {"file": name, "tree": index, "node": _span(tree, m.node), "label": tree.labels[m.node],
           "names": {k: _span(tree, v) + [tree.labels[v]] for k, v in m.names.items()}}
    if m.variables:
        row["variables"] = m.variables
    return row
