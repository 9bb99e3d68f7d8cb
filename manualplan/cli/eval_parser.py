"""`manualplan eval-parser`: evalb-style scores on the WSJ and instruction test splits."""

from __future__ import annotations

import argparse

from manualplan.cli.shared import add_quiet


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan eval-parser` on its parser: what it does, its arguments, its `run`."""
    parser.description = (
        "Labelled-bracket P/R/F1 (evalb conventions: punctuation, ROOT and preterminals left "
        "out), tag accuracy, exact match and the imperative-verb rate on WSJ "
        "wsj_0170-wsj_0199 and on the instruction test split, the latter also written in "
        "capitals and in Title Case (as manuals set headings and warnings). Without the WSJ "
        "sample (nltk's 'treebank' corpus), --split all scores the instruction split and "
        "says WSJ was not scored.")
    parser.add_argument("--model", metavar="PATH", help="model file (default: the shipped one)")
    parser.add_argument("--max-length", type=_positive_int, default=25, metavar="N",
                        help="only WSJ sentences of at most N tokens (default 25)")
    parser.add_argument("--split", choices=("all", "wsj", "instructions"), default="all")
    parser.add_argument("--limit", type=_positive_int, default=None, metavar="N",
                        help="only the first N sentences of each split")
    parser.add_argument("--by-construction", action="store_true",
                        help="also score the instruction test trees of each construction the "
                             "treebank counts (telegraphic, list lines, fronted adverbials, ...)")
    add_quiet(parser)
    parser.set_defaults(run=run)


def _positive_int(text: str) -> int:
    """An argument that counts something: a whole number >= 1 (argparse exits 2 otherwise)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {value}")
    return value


def run(args: argparse.Namespace) -> int:
    """Run `manualplan eval-parser` with the parsed `args`; the exit code."""
    from manualplan.cli.progress import Progress
    from manualplan.errors import ManualplanError
    from manualplan.parse.pcfg import PcfgParser, corpus
    from manualplan.parse.pcfg.evaluate import recased
    from manualplan.parse.treebank.constructions import CONSTRUCTIONS
    from manualplan.trees import Tree

    with Progress.for_command(args.quiet) as progress:
        with progress.task("loading the parser and compiling its kernels"):
            parser = PcfgParser.load(args.model) if args.model else PcfgParser.load_default()
            parser.parse(["Warm", "up", "."])  # compile the kernels before timing
        print(f"model {parser.model}", flush=True)
        if args.split in ("all", "wsj"):
            wsj_name = f"WSJ 0170-0199 <= {args.max_length} tokens"
            try:
                with progress.task("reading WSJ 0170-0199"):
                    gold = [Tree(t) for t in corpus.wsj_trees(corpus.WSJ_TEST_FILES)]
            except ManualplanError as e:
                if args.split == "wsj":
                    raise
                # --split all: the instruction split is still worth scoring
                print(f"{wsj_name}: not scored: {e}", flush=True)
            else:
                gold = [t for t in gold if len(t.words()) <= args.max_length][:args.limit]
                if not gold:
                    raise ManualplanError(f"no WSJ test sentence has at most {args.max_length} tokens")
                score(wsj_name, gold, parser, progress)
        if args.split in ("all", "instructions"):
            gold = [Tree(t) for t in corpus.instruction_trees("test")][:args.limit]
            if not gold:
                raise ManualplanError("the instruction test split "
                                      "(manualplan/parse/treebank/instructions-test.mrg) is empty")
            score("instructions test", gold, parser, progress,
                  CONSTRUCTIONS if args.by_construction else {})
            for style, name in (("capitals", "in capitals"), ("title", "in Title Case")):
                score(f"instructions test {name}", [recased(t, style) for t in gold], parser,
                      progress)
    return 0


def score(name: str, gold: list, parser, progress, groups: dict | None = None) -> None:
    """Parse the words of the `gold` trees, each sentence counted on the progress display,
    and print the scores, then those of the trees each of `groups` selects."""
    from manualplan.parse.pcfg.evaluate import evaluate_groups

    with progress.task(f"parsing {name}", len(gold)) as task:
        def parse(tokens):
            outcome = parser.parse(tokens)
            task.advance()
            return outcome.tree, outcome.fallback
        whole, *parts = evaluate_groups(name, gold, parse, groups or {})
    print(whole.report(), flush=True)
    for part in parts:
        print(f"  {part.brief()}", flush=True)
