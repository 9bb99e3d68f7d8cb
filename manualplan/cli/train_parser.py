"""`manualplan train-parser`: train the PCFG model reproducibly (by default to a user path)."""

from __future__ import annotations

import argparse

from manualplan.cli.shared import add_quiet


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan train-parser` on its parser: what it does, its arguments, its `run`."""
    parser.description = (
        "Train the unlexicalized PCFG on WSJ wsj_0001-wsj_0169 (nltk's treebank sample, "
        "downloaded if missing) and the instruction treebank's train split. The same inputs "
        "give the same model, bit for bit, on any machine. To rebuild the shipped model, "
        "name it: --out manualplan/parse/pcfg/model/pcfg-en-instructions.npz.")
    parser.add_argument("--out", metavar="PATH",
                        help="where to write the model (default: "
                             "$XDG_DATA_HOME/manualplan/pcfg-en-instructions.npz, else under "
                             "~/.local/share; the shipped model is replaced only when named here)")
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
    import math
    import sys
    import time
    from pathlib import Path

    from manualplan.cli.progress import Progress
    from manualplan.errors import ManualplanError
    from manualplan.parse.pcfg.model import model_id, user_model_path
    from manualplan.parse.pcfg.train import TrainingSettings, train_model, training_set

    settings = TrainingSettings()
    changes = {k: v for k, v in (("instruction_weight", args.instruction_weight),
                                 ("imperative_weight", args.imperative_weight)) if v is not None}
    if any(not (math.isfinite(v) and v >= 0) for v in changes.values()):
        raise ManualplanError("weights must be finite numbers >= 0")
    settings = dataclasses.replace(settings, **changes)
    out = Path(args.out) if args.out else user_model_path()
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
    print(f"wrote {out} ({out.stat().st_size // 1024} KiB, model {model_id(out)}); "
          f"score it with `manualplan eval-parser --model {out}`")
    return 0
