"""`manualplan compile DIR_OR_MANUAL... -o OUTDIR [--jobs N] [--engine local|dask]`: a corpus.

`compile` turns into this mode when it is given several manuals, a directory, `--jobs`,
`--engine` or `--scheduler` (`run_if_corpus`). Each manual's plan goes to its own file under
OUTDIR, at the manual's path relative to the folder all the inputs share, with the format's
suffix added to its whole name (`a/x.txt` -> `OUTDIR/a/x.txt.json`), so two manuals never
write one file. A manual that fails is reported with its file and the rest go on; a summary
ends the run. The work itself is `manualplan.plan.corpus`.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

MANUAL_SUFFIXES = (".txt",)
FORMAT_SUFFIXES = {"json": ".json", "yaml": ".yaml", "table": ".table.txt"}


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Add the corpus mode's arguments to `compile`'s parser."""
    p.add_argument("more_manuals", nargs="*", metavar="MANUAL",
                   help="more manuals, or directories of them (their *.txt files, "
                   "subdirectories included, in sorted order): compiles them all, one plan "
                   "each, into -o OUTDIR")
    corpus = p.add_argument_group(
        "many manuals at once",
        "With several manuals, a directory, --jobs or --engine, -o names a directory: each "
        "manual's plan is written there at its path relative to the folder the inputs share, "
        "its whole name plus .json (.yaml, .table.txt with --format; JSON by default). A "
        "manual that fails is reported and the others go on; a summary follows. Exit 1 if "
        "any manual failed or has an error diagnostic.")
    corpus.add_argument("-j", "--jobs", type=_job_count, metavar="N",
                        help="compile N manuals at a time, each worker a process of its own "
                        "(default 1; 0: one per CPU); with --engine dask, the LocalCluster's "
                        "number of workers")
    corpus.add_argument("--engine", choices=["local", "dask"], default="local",
                        help="local: processes on this machine (default); dask: a Dask cluster "
                        "(pip install 'manualplan[dask]')")
    corpus.add_argument("--scheduler", metavar="ADDRESS",
                        help="with --engine dask: the scheduler's address (tcp://host:8786), "
                        "whose workers have manualplan installed; default: a LocalCluster here")
    # No default --format here: one manual is shown as a table, a corpus is written as JSON.
    p.set_defaults(format=None)


def _job_count(text: str) -> int:
    try:
        jobs = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of jobs: {text!r}") from None
    if jobs < 0:
        raise argparse.ArgumentTypeError("the number of jobs is 0 (one per CPU) or more")
    return jobs or os.cpu_count() or 1


def run_if_corpus(args: argparse.Namespace) -> int | None:
    """Compile the corpus `args` names and return the exit code; None when they name one
    manual (then `args.format` gets the one-manual default, table)."""
    wanted = (args.more_manuals or args.jobs is not None or args.engine != "local"
              or args.scheduler or Path(args.file).is_dir())
    if not wanted:
        args.format = args.format or "table"
        return None
    return run(args)


def run(args: argparse.Namespace) -> int:
    """Compile every manual `args` names into -o OUTDIR; the exit code."""
    from manualplan.errors import ManualplanError
    from manualplan.plan.corpus import ENGINES, CompileSettings, CorpusSummary, load_pipeline

    inputs = [args.file, *args.more_manuals]
    _check_arguments(args, inputs)
    out_dir = Path(args.output)
    manuals = _manuals(inputs, out_dir)
    outputs = _output_paths(inputs, manuals, out_dir, FORMAT_SUFFIXES[args.format or "json"])
    options = (("resources_dir", args.stanza_dir),) if args.parser == "stanza" and args.stanza_dir else ()
    settings = CompileSettings(rules_dir=args.rules, parser_name=args.parser,
                               parser_options=options, use_cache=not args.no_cache,
                               lexicon_path=args.lexicon)
    # A bad --rules or lexicon is one error before any manual, not the same one per manual.
    load_pipeline(settings)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ManualplanError(f"{out_dir}: cannot make the output directory: {e.strerror}") from None
    report = _Report(len(manuals), args.quiet)
    outcomes: list = []
    texts: dict[str, str] = {}      # the manuals handed out and not back yet

    def jobs():
        # Read as the engine asks, so only the manuals in flight are in memory.
        for manual in manuals:
            text = _read(manual, outcomes, report)
            if text is not None:
                texts[manual] = text
                yield manual, text
    workers = args.jobs or 1
    for outcome in ENGINES[args.engine](jobs(), settings, workers, args.scheduler):
        outcome = _write(outcome, texts.pop(outcome.source), outputs[outcome.source],
                         args.format)
        outcomes.append(outcome)
        report.done(outcome)
    summary = CorpusSummary.of(outcomes)
    report.close(summary, out_dir, _where(args.engine, workers, args.scheduler))
    return 1 if summary.failed or summary.errors else 0


def _where(engine: str, workers: int, scheduler: str | None) -> str:
    """How the summary says where the manuals were compiled."""
    if scheduler:
        return f"on the Dask scheduler at {scheduler}"
    plural = "s" if workers != 1 else ""
    return (f"a Dask LocalCluster of {workers} worker{plural}" if engine == "dask"
            else f"{workers} job{plural}")


def _check_arguments(args: argparse.Namespace, inputs: list[str]) -> None:
    from manualplan.errors import ManualplanError
    if not args.output:
        raise ManualplanError("compiling several manuals needs -o OUTDIR, the directory their "
                              "plans go to")
    if Path(args.output).exists() and not Path(args.output).is_dir():
        raise ManualplanError(f"-o {args.output}: is a file; with several manuals -o names a "
                              "directory")
    if "-" in inputs:
        raise ManualplanError("standard input holds one manual: compile it on its own")
    if args.explain:
        raise ManualplanError("--explain shows one manual: compile that one on its own")
    if args.scheduler and args.engine != "dask":
        raise ManualplanError("--scheduler is the address of a Dask scheduler: add --engine dask")


def _manuals(inputs: list[str], out_dir: Path) -> list[str]:
    """The manuals `inputs` name, each once, in order; a directory's *.txt files sorted,
    leaving out those under `out_dir` (a table format's plans end in .txt too)."""
    from manualplan.io import files_under
    out = out_dir.resolve()
    seen: set[Path] = set()
    manuals = []
    for name in inputs:
        found = (files_under(name, MANUAL_SUFFIXES, what="manuals") if Path(name).is_dir()
                 else [name])
        for manual in found:
            resolved = Path(manual).resolve()
            if resolved in seen or (Path(name).is_dir() and out in resolved.parents):
                continue
            seen.add(resolved)
            manuals.append(manual)
    return manuals


def _output_paths(inputs: list[str], manuals: list[str], out_dir: Path,
                  suffix: str) -> dict[str, Path]:
    """Where each manual's plan goes: its path relative to the folder every input lies in,
    under `out_dir`, with `suffix` after its whole name; an error if one would be an input."""
    from manualplan.errors import ManualplanError
    bases = [Path(i).resolve() if Path(i).is_dir() else Path(i).resolve().parent for i in inputs]
    root = Path(os.path.commonpath(bases))
    outputs = {}
    for manual in manuals:
        relative = Path(manual).resolve().relative_to(root)
        outputs[manual] = out_dir / relative.parent / (relative.name + suffix)
    written = {path.resolve(): manual for manual, path in outputs.items()}
    for manual in manuals:
        if Path(manual).resolve() in written:
            raise ManualplanError(f"the plan of {written[Path(manual).resolve()]} would "
                                  f"overwrite the manual {manual}: choose another -o")
    return outputs


def _read(manual: str, outcomes: list, report: "_Report") -> str | None:
    """The manual's text; None after recording why it cannot be read."""
    from manualplan.errors import ManualplanError
    from manualplan.io import read_text
    from manualplan.plan.corpus import ManualOutcome, failure_text
    try:
        return read_text(manual)
    except ManualplanError as e:
        outcome = ManualOutcome(manual, failure=failure_text(manual, e))
        outcomes.append(outcome)
        report.done(outcome)
        return None


def _write(outcome, text: str, path: Path, format_name: str | None):
    """Write the plan of `outcome` to `path`; the outcome, a failure if there is no plan to
    write (no sentences) or it cannot be written."""
    from dataclasses import replace

    from manualplan.api import NoSentencesError
    from manualplan.errors import ManualplanError
    from manualplan.io import write_text
    from manualplan.plan.corpus import failure_text
    plan = outcome.plan
    if plan is None:
        return outcome
    try:
        if not plan.sentences:      # an empty plan from an empty file would look like success
            raise NoSentencesError(outcome.source, plan.title, text)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ManualplanError(f"{path.parent}: cannot make the directory: {e.strerror}") from None
        write_text(path, _render(plan, text, format_name or "json"))
    except ManualplanError as e:
        return replace(outcome, plan=None, failure=failure_text(outcome.source, e))
    return outcome


def _render(plan, text: str, format_name: str) -> str:
    if format_name == "json":
        import json
        return json.dumps(plan.to_json(), indent=2, ensure_ascii=False) + "\n"
    if format_name == "yaml":
        import yaml
        return yaml.safe_dump(plan.to_json(), sort_keys=False, allow_unicode=True, width=100)
    from manualplan.cli.compile import render_table
    return render_table(plan, text)


class _Report:
    """The progress bar (on a terminal only), each failure and warning as it comes, and the
    summary at the end."""

    def __init__(self, total: int, quiet: bool):
        import time
        from contextlib import ExitStack

        from manualplan.cli.progress import Progress

        self._start = time.perf_counter()
        self._open = ExitStack()
        # No refresh thread: the local engine forks its workers from this process.
        self._progress = self._open.enter_context(
            Progress.for_command(quiet, refresh_thread=False))
        self._bar = self._open.enter_context(self._progress.task("compiling manuals", total))
        self._warned: set[str] = set()

    def done(self, outcome) -> None:
        """One manual finished: say how it failed, if it did, and move the bar on."""
        for warning in outcome.warnings:
            if warning not in self._warned:     # a cache that cannot be written, every time
                self._warned.add(warning)
                self._say(f"manualplan compile: warning: {warning}")
        if outcome.failure:
            self._say(outcome.failure)
        self._bar.advance()

    def _say(self, line: str) -> None:
        if self._progress.enabled:
            self._progress.note(line)
        else:
            print(line, file=sys.stderr)

    def close(self, summary, out_dir: Path, where: str) -> None:
        """Close the bar and print the summary, then the manuals that failed."""
        import time
        elapsed = time.perf_counter() - self._start
        self._open.close()
        print(f"{_count(summary.manuals, 'manual')}: {summary.compiled} compiled, "
              f"{summary.failed} failed; {_count(summary.steps, 'step')}, "
              f"{_count(summary.warnings, 'warning')}, {_count(summary.errors, 'error')}; "
              f"plans in {out_dir} ({elapsed:.1f} s, {where})")
        if summary.failed:
            print("failed:", file=sys.stderr)
            for source in sorted(o.source for o in summary.failures):
                print(f"  {source}", file=sys.stderr)


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}{'' if n == 1 else 's'}"
