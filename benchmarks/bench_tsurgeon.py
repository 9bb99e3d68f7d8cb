"""Tsurgeon speed on the WSJ sample: time per application and trees per second.

    NLTK_DATA=../shared/nltk_data .venv/bin/python benchmarks/bench_tsurgeon.py [--trees N]
        [--repeat R] [--profile] [--quiet]

Runs a few surgeries typical of manualplan's rules (prune a purpose clause, relabel every
NN, prune traces, excise a unary NP) over the 3,914 trees of nltk's Penn Treebank sample.
Each surgery is applied as the rules stage applies it (match, operate, match again until
no match). Times are CPU seconds (the machine is shared), best of R runs. The first line,
a pattern that never matches, is the cost of a surgery that does not fire: one match.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
os.environ.setdefault("NLTK_DATA", str(REPO.parent / "shared" / "nltk_data"))

from manualplan.cli.progress import Progress  # noqa: E402
from manualplan.rules.tregex import compile_pattern  # noqa: E402
from manualplan.rules.tsurgeon import compile_surgery, parse_operations  # noqa: E402
from manualplan.trees import Tree  # noqa: E402

SURGERIES = [
    ("never matches", "ZZZ=z", "prune z"),
    ("prune purpose clause", "S=s < (VP < TO)", "prune s"),
    ("relabel every NN", "NN=n", "relabel n NOUN"),
    ("prune traces", "-NONE-=n", "prune n"),
    ("excise unary NP over NP", "NP=a <: NP=b", "excise a a"),
    ("insert marker under VP", "VP=v !< MARK", "insert (MARK x) >1 v"),
]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", type=int, default=0, help="use only the first N trees")
    ap.add_argument("--repeat", type=int, default=3, help="runs per surgery; the best is shown")
    ap.add_argument("--profile", action="store_true", help="cProfile the relabel surgery")
    ap.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = ap.parse_args()
    with Progress.for_command(args.quiet) as progress:
        return measure(args, progress)


def measure(args, progress) -> int:
    """Each surgery on fresh copies of the trees, best of --repeat runs: a row each."""
    from nltk.corpus import treebank
    with progress.task("reading the WSJ trees"):
        trees = [Tree.from_nltk(t) for t in treebank.parsed_sents()]
    if args.trees:
        trees = trees[:args.trees]
    nodes = sum(len(t) for t in trees)
    print(f"{len(trees)} trees, {nodes / len(trees):.0f} nodes per tree on average")
    print(f"{'surgery':26s} {'CPU s':>7s} {'apps':>7s} {'us/app':>8s} {'trees/s':>9s}")
    for title, pattern, operation in progress.track(SURGERIES, "surgeries"):
        surgery = compile_surgery(compile_pattern(pattern), parse_operations(operation), name=title)
        best, applications = float("inf"), 0
        for _ in range(args.repeat):
            # Fresh trees each run, so per-tree caches are counted every time.
            run_trees = [Tree(t.to_nested()) for t in trees]
            start = time.process_time()
            applications = sum(surgery.apply(t).applications for t in run_trees)
            best = min(best, time.process_time() - start)
        per_app = f"{1e6 * best / applications:8.0f}" if applications else f"{'-':>8s}"
        print(f"{title:26s} {best:7.2f} {applications:7d} {per_app} {len(trees) / best:9.0f}")
    if args.profile:
        surgery = compile_surgery(compile_pattern("NN=n"), parse_operations("relabel n NOUN"))
        profiler = cProfile.Profile()
        profiler.enable()
        for t in trees:
            surgery.apply(t)
        profiler.disable()
        pstats.Stats(profiler).sort_stats("tottime").print_stats(12)
    return 0


if __name__ == "__main__":
    sys.exit(main())
