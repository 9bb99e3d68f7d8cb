"""`manualplan train-parser`: rebuild the shipped PCFG model, reproducibly."""

from __future__ import annotations

import argparse

from manualplan.cli.shared import add_quiet


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan train-parser` on its parser: what it does, its arguments, its `run`."""
    parser.description = (
        "Train the unlexicalized PCFG on WSJ wsj_0001-wsj_0169 (nltk's treebank sample, "
        "downloaded if missing) and the instruction treebank's train split. The same inputs "
        "give a byte-identical model file.")
    parser.add_argument("--out", metavar="PATH",
                        help="where to write the model (default: the packaged model file)")
    parser.add_argument("--instruction-weight", type=float, default=None, metavar="W",
                        help="how often each hand-checked instruction tree counts")
    parser.add_argument("--imperative-weight", type=float, default=None, metavar="W",
                        help="weight of imperatives generated from WSJ (0 = not used)")
    parser.add_argument("--no-download", action="store_true",
                        help="fail instead of downloading a missing WSJ corpus")
    add_quiet(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan train-parser` with the parsed `args`; the exit code."""
    import dataclasses
    import sys
    import time
    from pathlib import Path

    from manualplan.cli.progress import Progress
    from manualplan.errors import ManualplanError
    from manualplan.parse.pcfg.model import DEFAULT_MODEL_PATH, file_digest
    from manualplan.parse.pcfg.train import TrainingSettings, train_model, training_set

    settings = TrainingSettings()
    changes = {k: v for k, v in (("instruction_weight", args.instruction_weight),
                                 ("imperative_weight", args.imperative_weight)) if v is not None}
    if any(v < 0 for v in changes.values()):
        raise ManualplanError("weights must be >= 0")
    settings = dataclasses.replace(settings, **changes)
    out = Path(args.out) if args.out else DEFAULT_MODEL_PATH
    start = time.perf_counter()
    with Progress.for_command(args.quiet) as progress:
        with progress.task("reading the training trees"):
            trees, weights, counts = training_set(settings, download=not args.no_download)
        with progress.task(f"training on {len(trees)} trees"):
            model = train_model(trees, weights, settings, counts)
        with progress.task(f"writing {out}"):
            try:
                model.save(out)
            except OSError as e:
                raise ManualplanError(f"{out}: cannot write the model: {e.strerror or e}") from None
    print(f"trained on {counts['wsj']} WSJ trees, {counts['instructions']} instruction trees, "
          f"{counts['imperatives']} generated imperatives: {model.settings['annotated_symbols']} "
          f"symbols, {model.settings['annotated_binary_rules']} binary rules, "
          f"{time.perf_counter() - start:.1f} s", file=sys.stderr)
    print(f"wrote {out} ({out.stat().st_size // 1024} KiB, sha256 {file_digest(out)[:12]})")
    return 0
