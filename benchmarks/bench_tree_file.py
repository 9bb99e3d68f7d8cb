"""Peak memory and time of `manualplan match --count` on a big tree file, streamed, against
reading the same file whole first (what `match` did before), in the same run.

    .venv/bin/python benchmarks/bench_tree_file.py [--mb 100] [--pattern 'VP < NP'] [--no-peer] [--quiet]

The file is the instruction treebank (`manualplan/parse/treebank/instructions-train.mrg`)
repeated, once one tree per line and once indented, until it is --mb megabytes. Both runs are
whole processes; peak memory is each one's own maximum resident set size (`wait4`). They
must count the same matches (checked). The peer holds the text and every tree at once, so at
100 MB it needs several GB and minutes: `--no-peer` leaves it out.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
from manualplan.cli.progress import Progress  # noqa: E402

TREEBANK = REPO / "manualplan" / "parse" / "treebank" / "instructions-train.mrg"

# The peer: the same count with the file read whole, then parsed whole, then matched.
WHOLE_FILE = """
import sys
from manualplan.io import read_text
from manualplan.rules.tregex import compile_pattern
from manualplan.trees.ptb import read_trees
pattern = compile_pattern(sys.argv[1])
trees = read_trees(read_text(sys.argv[2]), sys.argv[2])
print(sum(1 for tree in trees for _ in pattern.matches(tree)))
"""


def make_tree_file(path: Path, megabytes: float) -> int:
    """Write the treebank over and over to `path` until it holds `megabytes`; its size."""
    from manualplan.trees.ptb import read_tree_file
    trees = read_tree_file(TREEBANK)
    block = ("".join(t.to_ptb() + "\n" for t in trees)
             + "".join(t.pretty() + "\n" for t in trees)).encode("utf-8")
    size = 0
    with path.open("wb") as out:
        while size < megabytes * 1e6:
            out.write(block)
            size += len(block)
    return size


def run(argv: list[str]) -> tuple[float, float, str]:
    """(wall seconds, peak resident MB, stdout) of the process `argv`; exits if it fails."""
    with tempfile.TemporaryFile() as out:
        start = time.perf_counter()
        child = subprocess.Popen(argv, stdout=out, stderr=subprocess.PIPE, cwd=REPO)
        _, status, usage = os.wait4(child.pid, 0)
        elapsed = time.perf_counter() - start
        out.seek(0)
        printed = out.read().decode()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(argv)} failed:\n{child.stderr.read().decode()}")
    return elapsed, usage.ru_maxrss / 1024, printed.strip()


def main() -> int:
    """Make the file, run both, print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mb", type=float, default=100.0, help="size of the tree file (100)")
    parser.add_argument("--pattern", default="VP < NP")
    parser.add_argument("--no-peer", action="store_true", help="leave out the whole-file run")
    parser.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="manualplan-bench-trees-") as tmp, \
            Progress.for_command(args.quiet) as progress:
        path = Path(tmp) / "trees.mrg"
        with progress.task(f"writing {args.mb:g} MB of trees"):
            size = make_tree_file(path, args.mb)
        runs = {"match --count (streamed)": [sys.executable, "-m", "manualplan", "match",
                                             "--count", args.pattern, str(path)]}
        if not args.no_peer:
            runs["read whole, then match"] = [sys.executable, "-c", WHOLE_FILE, args.pattern,
                                              str(path)]
        results = {}
        for name, argv in runs.items():
            with progress.task(name):
                results[name] = run(argv)
    counts = sorted({printed for _, _, printed in results.values()})
    agree = len(counts) == 1
    print(f"{args.pattern!r} over {size / 1e6:.1f} MB of trees: {' vs '.join(counts)} matches"
          + ("" if agree else "  -- THE RUNS DISAGREE"))
    print(f"  {'how':<26} {'wall s':>7} {'peak MB':>8} {'peak / file':>12}")
    for name, (seconds, peak, _) in results.items():
        print(f"  {name:<26} {seconds:7.1f} {peak:8.0f} {peak / (size / 1e6):11.2f}x")
    if len(results) == 2:
        (s_t, s_m, _), (w_t, w_m, _) = results.values()
        print(f"  streamed / whole: time {s_t / w_t:.2f}x, peak memory {s_m / w_m:.3f}x")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
