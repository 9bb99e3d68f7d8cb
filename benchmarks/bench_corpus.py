"""Compiling a corpus: `manualplan compile DIR -o OUT` with --jobs 1, --jobs N and a Dask
LocalCluster of N workers, and the speed-up of each over --jobs 1, measured in the same run.

    NLTK_DATA=../shared/nltk_data .venv/bin/python benchmarks/bench_corpus.py
        [--manuals 200] [--jobs 2] [--no-dask] [--quiet]

The corpus is the regression manuals (`tests/data/manuals/*.txt`) copied over and over into
folders of their own until there are --manuals of them, compiled with the parse cache off
(`--no-cache`), so every copy is parsed again. Each run is a whole `manualplan` process, so
the figures include what a user waits for: start-up, loading the rules and the parser in each
worker, a Dask cluster's start and stop. Every run must compile every manual and write the
same plans (checked).
"""

from __future__ import annotations

import argparse
import filecmp
import importlib.util
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
from manualplan.cli.progress import Progress  # noqa: E402

MANUALS = REPO / "tests" / "data" / "manuals"


def make_corpus(root: Path, count: int) -> int:
    """`count` manuals under `root`, copy NNN/NAME.txt of the regression manuals; their bytes."""
    originals = sorted(MANUALS.glob("*.txt"))
    size = 0
    for i in range(count):
        source = originals[i % len(originals)]
        target = root / f"copy{i // len(originals):03d}" / source.name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
        size += source.stat().st_size
    return size


def compile_corpus(corpus: Path, out: Path, extra: list[str]) -> tuple[float, float, float]:
    """(wall seconds, CPU seconds of it and its children, the 1-minute load average before it)
    of one `manualplan compile corpus -o out --no-cache EXTRA`; exits if it fails or leaves a
    manual uncompiled."""
    argv = [sys.executable, "-m", "manualplan", "compile", str(corpus), "-o", str(out),
            "--no-cache", *extra]
    load = os.getloadavg()[0]
    cpu_before = _children_cpu()
    start = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, cwd=REPO)
    elapsed = time.perf_counter() - start
    if done.returncode != 0 or " 0 failed" not in done.stdout:
        sys.exit(f"{' '.join(argv)} failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return elapsed, _children_cpu() - cpu_before, load


def _children_cpu() -> float:
    # The CPU time of every finished child (the command, and its workers once it has waited
    # for them): parallel runs do more work in all (each worker loads the parser).
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def same_plans(a: Path, b: Path) -> bool:
    """Whether the two output folders hold the same files with the same bytes."""
    names = sorted(p.relative_to(a) for p in a.rglob("*.json"))
    if names != sorted(p.relative_to(b) for p in b.rglob("*.json")):
        return False
    # Each plan names its own source, and the sources are the same paths: bytes must match.
    return all(filecmp.cmp(a / n, b / n, shallow=False) for n in names)


def main() -> int:
    """Build the corpus, time each way of compiling it, print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--manuals", type=int, default=200, help="how many manuals (200)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes to compare (2)")
    parser.add_argument("--no-dask", action="store_true", help="leave the Dask run out")
    parser.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = parser.parse_args()
    if args.manuals < 1 or args.jobs < 2:
        parser.error("--manuals must be 1 or more and --jobs 2 or more")
    dask = not args.no_dask and importlib.util.find_spec("distributed") is not None
    with tempfile.TemporaryDirectory(prefix="manualplan-bench-corpus-") as tmp, \
            Progress.for_command(args.quiet) as progress:
        root = Path(tmp)
        size = make_corpus(root / "corpus", args.manuals)
        ways = {"--jobs 1": ["--jobs", "1"],
                f"--jobs {args.jobs}": ["--jobs", str(args.jobs)]}
        if dask:
            ways[f"--engine dask ({args.jobs} workers)"] = ["--engine", "dask", "--jobs",
                                                            str(args.jobs)]
        times, outs = {}, {}
        for name, extra in ways.items():
            outs[name] = root / f"out{len(outs)}"
            with progress.task(f"compiling the corpus with {name}"):
                times[name] = compile_corpus(root / "corpus", outs[name], extra)
        first = next(iter(outs.values()))
        agree = all(same_plans(first, out) for out in outs.values())
    print(f"{args.manuals} manuals ({size / 1e3:.0f} kB, the regression set repeated), "
          f"parse cache off, {os.cpu_count()} CPUs; whole processes. A speed-up needs idle "
          "CPUs: the load average before each run says how many others were using.")
    print(f"  {'how':<28} {'wall s':>7} {'manuals/s':>10} {'speed-up':>9} {'CPU s':>7} "
          f"{'load':>5}")
    base = times["--jobs 1"][0]
    for name, (seconds, cpu, load) in times.items():
        print(f"  {name:<28} {seconds:7.1f} {args.manuals / seconds:10.1f} "
              f"{base / seconds:8.2f}x {cpu:7.1f} {load:5.1f}")
    if not dask:
        print("  (Dask left out: " + ("--no-dask" if args.no_dask else
                                       "not installed, pip install 'manualplan[dask]'") + ")")
    print(f"  same plans from every run: {'yes' if agree else 'NO'}")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
