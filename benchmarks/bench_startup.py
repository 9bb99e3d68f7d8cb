"""Start-up time of `manualplan --help` and `manualplan match`, as whole processes, against
pytregex doing the same in the same run.

    .venv/bin/python benchmarks/bench_startup.py [--runs N] [--pattern P] [--treefile F]
        [--no-bytecode] [--check] [--quiet]

Each command runs N times as a fresh process (round robin, so a busy machine slows all of
them alike); the table gives the median and the fastest wall time, and the ratios
manualplan / pytregex. `python -c pass` is the floor: the interpreter's own start.

The peer is pytregex (`python -m pytregex pattern P -C FILE`): a Tregex implementation in
Python with its own command line, so the two processes do the same job from the same
interpreter, pattern language and tree file, and must print the same count (checked).
nltk.tgrep has no command line; a script around it would mostly time `import nltk`.

By default the children start as an installed package does, with compiled bytecode (pip
writes it at install time): PYTHONDONTWRITEBYTECODE is cleared and a private
PYTHONPYCACHEPREFIX is filled by one warm-up run, so the checkout gets no __pycache__.
`--no-bytecode` keeps the environment as it is; with PYTHONDONTWRITEBYTECODE=1 (as on this
machine) every start then also compiles manualplan's source.
`--check` exits 1 when a manualplan command's median is over the 0.3 s budget.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BUDGET_S = 0.3
PYTHON = sys.executable


def commands(pattern: str, treefile: str) -> dict[str, list[str]]:
    """The processes to time, by the name the table shows."""
    return {
        "python -c pass": [PYTHON, "-c", "pass"],
        "manualplan --help": [PYTHON, "-m", "manualplan", "--help"],
        "pytregex --help": [PYTHON, "-m", "pytregex", "--help"],
        "manualplan match --count": [PYTHON, "-m", "manualplan", "match", pattern, treefile,
                                     "--count"],
        "pytregex pattern -C": [PYTHON, "-m", "pytregex", "pattern", pattern, "-C", treefile],
    }


def child_environment(bytecode: bool, pycache: str) -> dict[str, str]:
    """The environment the timed processes run in."""
    env = dict(os.environ)
    if bytecode:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = pycache
    return env


def run_once(argv: list[str], env: dict[str, str]) -> tuple[float, str]:
    """(wall seconds, stdout) of one run; exits with the error if the command fails."""
    start = time.perf_counter()
    done = subprocess.run(argv, env=env, capture_output=True, text=True, cwd=REPO)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed ({done.returncode}):\n{done.stderr}")
    return elapsed, done.stdout


def measure(cmds: dict[str, list[str]], runs: int, env: dict[str, str],
            progress) -> dict[str, list[float]]:
    """Wall times of `runs` runs of each command, interleaved (each round counted on the
    progress display)."""
    times: dict[str, list[float]] = {name: [] for name in cmds}
    for _ in progress.track(range(runs), f"rounds of the {len(cmds)} commands"):
        for name, argv in cmds.items():
            times[name].append(run_once(argv, env)[0])
    return times


def over_budget(times: dict[str, list[float]]) -> list[str]:
    """The manualplan commands whose median is not under the budget."""
    return [name for name, t in times.items()
            if name.startswith("manualplan") and statistics.median(t) >= BUDGET_S]


def report(times: dict[str, list[float]], runs: int, mode: str) -> list[str]:
    """The table: median and fastest of each command, its time over the interpreter's own
    start, the budget verdict of manualplan's, and the ratios against pytregex."""
    median = {name: statistics.median(t) for name, t in times.items()}
    floor = median["python -c pass"]
    over = over_budget(times)
    lines = [f"start-up, whole process, {runs} runs each, {mode}",
             f"  {'command':<28} {'median':>8} {'fastest':>8} {'over python':>12}"]
    for name, t in times.items():
        budget = ""
        if name.startswith("manualplan"):
            budget = f"  budget {BUDGET_S} s: {'OVER' if name in over else 'ok'}"
        lines.append(f"  {name:<28} {median[name]:7.3f}s {min(t):7.3f}s "
                     f"{median[name] - floor:+11.3f}s{budget}")
    lines.append("  ratio manualplan / pytregex (medians): "
                 f"--help {median['manualplan --help'] / median['pytregex --help']:.2f}x, "
                 f"match {median['manualplan match --count'] / median['pytregex pattern -C']:.2f}x")
    return lines


def main() -> int:
    """Time the commands and print the table; with --check, 1 if over budget."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--pattern", default="VP < (VB $+ NP)")
    parser.add_argument("--treefile", default=str(REPO / "benchmarks/data/paper_text2.gold.ptb"))
    parser.add_argument("--no-bytecode", action="store_true",
                        help="don't give the children a bytecode cache (see the module doc)")
    parser.add_argument("--check", action="store_true",
                        help=f"exit 1 if a manualplan command's median is {BUDGET_S} s or more")
    parser.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be 1 or more")

    cmds = commands(args.pattern, args.treefile)
    pycache = tempfile.mkdtemp(prefix="manualplan-bench-pyc-")
    try:
        env = child_environment(not args.no_bytecode, pycache)
        # Warm-up: fills the bytecode cache and the OS's file cache; checks the two tools agree.
        ours = run_once(cmds["manualplan match --count"], env)[1].strip()
        peer = run_once(cmds["pytregex pattern -C"], env)[1].strip()
        if ours != peer:
            sys.exit(f"the tools disagree on {args.pattern!r}: manualplan {ours}, "
                     f"pytregex {peer} matches")
        for argv in cmds.values():
            run_once(argv, env)
        from manualplan.cli.progress import Progress
        with Progress.for_command(args.quiet) as progress:
            times = measure(cmds, args.runs, env, progress)
    finally:
        shutil.rmtree(pycache, ignore_errors=True)

    mode = ("environment as is" + (" (PYTHONDONTWRITEBYTECODE=1: no bytecode cache)"
                                   if os.environ.get("PYTHONDONTWRITEBYTECODE") else "")
            if args.no_bytecode else "with compiled bytecode, as installed")
    print(f"pattern {args.pattern!r} on {args.treefile}: {ours} matches")
    print("\n".join(report(times, args.runs, mode)))
    return 1 if args.check and over_budget(times) else 0


if __name__ == "__main__":
    sys.exit(main())
