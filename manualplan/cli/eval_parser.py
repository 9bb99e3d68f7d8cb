"""`manualplan eval-parser`: evalb-style scores on the WSJ and instruction test splits."""

from __future__ import annotations

import argparse

from manualplan.cli.shared import add_quiet


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan eval-parser` on its parser: what it does, its arguments, its `run`."""
    parser.description = (
        "Labelled-bracket P/R/F1 (evalb conventions: punctuation, ROOT and preterminals left "
        "out), tag accuracy, exact match and the imperative-verb rate on WSJ "
        "wsj_0170-wsj_0199 and on the instruction test split.")
    parser.add_argument("--model", metavar="PATH", help="model file (default: the shipped one)")
    parser.add_argument("--max-length", type=int, default=25, metavar="N",
                        help="only WSJ sentences of at most N tokens (default 25)")
    parser.add_argument("--split", choices=("all", "wsj", "instructions"), default="all")
    parser.add_argument("--limit", type=int, default=None, metavar="N",
                        help="only the first N sentences of each split")
    add_quiet(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan eval-parser` with the parsed `args`; the exit code."""
    from manualplan.cli.progress import Progress
    from manualplan.errors import ManualplanError
    from manualplan.parse.pcfg import PcfgParser, corpus
    from manualplan.trees import Tree

    with Progress.for_command(args.quiet) as progress:
        with progress.task("loading the parser and compiling its kernels"):
            parser = PcfgParser.load(args.model) if args.model else PcfgParser.load_default()
            parser.parse(["Warm", "up", "."])  # compile the kernels before timing
        print(f"model {parser.model}", flush=True)
        if args.split in ("all", "wsj"):
            with progress.task("reading WSJ 0170-0199"):
                gold = [Tree(t) for t in corpus.wsj_trees(corpus.WSJ_TEST_FILES)]
            gold = [t for t in gold if len(t.words()) <= args.max_length][:args.limit]
            score(f"WSJ 0170-0199 <= {args.max_length} tokens", gold, parser, progress)
        if args.split in ("all", "instructions"):
            gold = [Tree(t) for t in corpus.instruction_trees("test")][:args.limit]
            if not gold:
                raise ManualplanError("the instruction test split "
                                      "(manualplan/parse/treebank/instructions-test.mrg) is empty")
            score("instructions test", gold, parser, progress)
    return 0


def score(name: str, gold: list, parser, progress) -> None:
    """Parse the words of the `gold` trees, each sentence counted on the progress display,
    and print the scores."""
    from manualplan.parse.pcfg.evaluate import evaluate

    with progress.task(f"parsing {name}", len(gold)) as task:
        def parse(tokens):
            outcome = parser.parse(tokens)
            task.advance()
            return outcome.tree, outcome.fallback
        evaluation = evaluate(name, gold, parse)
    print(evaluation.report(), flush=True)
