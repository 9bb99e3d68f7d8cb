"""Does `compile` stay linear in the manual's size? Time per sentence at 1k, 5k and 20k.

    NLTK_DATA=../shared/nltk_data .venv/bin/python benchmarks/bench_compile_scaling.py
        [--sizes 1000 5000 20000] [--repeat N] [--quiet]

Builds manuals of each size from the sentences of the regression manuals (tests/data/manuals,
cycled), warms a private parse cache with them first (so parsing is a cache hit, as when a
user recompiles after a rule edit), then times `compile_text` end to end: segmentation, the
cache, the rules, the compiler. Prints CPU seconds per sentence for each size and its ratio
to the smallest size, the peer measured in the same run: a linear compile keeps the ratio
near 1 (issue 11 asks for the 20k figure within 1.5x of the 1k one; it was quadratic, a
full rescan of the steps for each new step).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
os.environ.setdefault("NLTK_DATA", str(REPO.parent / "shared" / "nltk_data"))
os.environ.setdefault("OMP_NUM_THREADS", "1")

from manualplan.cli.progress import Progress  # noqa: E402
from manualplan.data import rules_dir  # noqa: E402
from manualplan.io import read_text  # noqa: E402
from manualplan.parse import ParseCache, get_parser  # noqa: E402
from manualplan.plan.lexicon import load_lexicon  # noqa: E402
from manualplan.plan.pipeline import compile_text  # noqa: E402
from manualplan.rules import load_rules  # noqa: E402
from manualplan.text import segment  # noqa: E402

MANUALS = REPO / "tests" / "data" / "manuals"


def sentence_pool() -> list[str]:
    """Every sentence of the regression manuals, in order."""
    pool = []
    for path in sorted(MANUALS.glob("*.txt")):
        pool.extend(s.text for s in segment(read_text(path), source=str(path)).sentences)
    return pool


def manual_of(pool: list[str], count: int) -> str:
    """A manual of `count` sentences, one a paragraph, cycling through `pool`."""
    return "\n\n".join(pool[i % len(pool)] for i in range(count)) + "\n"


def seconds_per_sentence(text: str, rules, parser, cache, lexicon, repeat: int) -> tuple[float, int]:
    best, steps = float("inf"), 0
    for _ in range(repeat):
        start = time.process_time()
        plan = compile_text(text, "bench.txt", rules=rules, parser=parser, cache=cache,
                            lexicon=lexicon).plan
        best = min(best, time.process_time() - start)
        steps = len(plan.steps)
    return best / len(plan.sentences), steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000, 20000])
    ap.add_argument("--repeat", type=int, default=1, help="best of N runs per size")
    ap.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = ap.parse_args(argv)

    pool = sentence_pool()
    rules, parser, lexicon = load_rules(rules_dir()), get_parser("pcfg"), load_lexicon()
    with tempfile.TemporaryDirectory(prefix="bench-scaling-") as tmp, \
            Progress.for_command(args.quiet) as progress:
        cache = ParseCache(Path(tmp) / "parses.sqlite3")
        with progress.task(f"parsing the {len(pool)} sentences once (the cache's warm-up)"):
            compile_text(manual_of(pool, len(pool)), "warm.txt", rules=rules, parser=parser,
                         cache=cache, lexicon=lexicon)
        print(f"{len(pool)} distinct sentences, parse cache warm; CPU time, best of {args.repeat}")
        print(f"{'sentences':>10} {'steps':>8} {'ms/sentence':>12} {'vs smallest':>12}")
        first = None
        for size in args.sizes:
            with progress.task(f"compiling {size:,} sentences"):
                per, steps = seconds_per_sentence(manual_of(pool, size), rules, parser, cache,
                                                  lexicon, args.repeat)
            first = first or per
            print(f"{size:>10,} {steps:>8,} {1000 * per:>12.3f} {per / first:>11.2f}x")
        cache.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
