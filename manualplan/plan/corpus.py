"""Compiling a corpus: many manuals, one plan each, in parallel processes or on a Dask cluster.

The caller reads the manuals and writes the plans (I/O stays at the edges); what runs in a
worker is `compile_manual(source, text, settings)`, a pure function of the manual's text that
never raises: a manual that cannot be compiled comes back as a `ManualOutcome` with its
failure, so one bad file never stops the rest. A worker process loads the rules and the
parser once (`load_pipeline`), for every manual it is given.

Engines (`ENGINES`): `local` runs the manuals in this process (1 job) or in a pool of worker
processes (`concurrent.futures`); `dask` hands them to a Dask cluster (the `dask` extra):
the scheduler at an address, or a `LocalCluster` of worker processes on this machine. Only
text goes to a worker and only a plan comes back, so a cluster needs no shared file system.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache

from manualplan.errors import ManualplanError
from manualplan.plan.model import Plan


@dataclass(frozen=True)
class CompileSettings:
    """How every manual of a corpus is compiled (sent to each worker with each manual)."""

    rules_dir: str | None = None
    parser_name: str = "pcfg"
    parser_options: tuple[tuple[str, str], ...] = ()
    use_cache: bool = True
    lexicon_path: str | None = None


@dataclass(frozen=True)
class ManualOutcome:
    """One manual's result: its plan, or why there is none, and the warnings on the way."""

    source: str
    plan: Plan | None = None
    failure: str | None = None
    warnings: tuple[str, ...] = ()
    seconds: float = 0.0

    @property
    def steps(self) -> int:
        """How many steps the plan has (0 without one)."""
        return len(self.plan.steps) if self.plan else 0

    def diagnostics(self, severity: str) -> int:
        """How many of the plan's diagnostics have `severity` ("warning" or "error")."""
        return sum(d.severity == severity for d in self.plan.diagnostics) if self.plan else 0


@dataclass(frozen=True)
class CorpusSummary:
    """What `compile` reports after a corpus: counts over every manual's outcome."""

    manuals: int = 0
    compiled: int = 0
    failed: int = 0
    steps: int = 0
    warnings: int = 0
    errors: int = 0
    failures: tuple[ManualOutcome, ...] = field(default=(), repr=False)

    @classmethod
    def of(cls, outcomes: Iterable[ManualOutcome]) -> "CorpusSummary":
        """The summary of `outcomes`."""
        outcomes = list(outcomes)
        failures = tuple(o for o in outcomes if o.plan is None)
        return cls(manuals=len(outcomes), compiled=len(outcomes) - len(failures),
                   failed=len(failures), steps=sum(o.steps for o in outcomes),
                   warnings=sum(o.diagnostics("warning") for o in outcomes),
                   errors=sum(o.diagnostics("error") for o in outcomes), failures=failures)


def compile_manual(source: str, text: str, settings: CompileSettings) -> ManualOutcome:
    """Compile one manual's `text` (read from `source`); never raises."""
    import warnings

    from manualplan.errors import ManualplanWarning
    start = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ManualplanWarning)
        try:
            plan = _compile(source, text, settings)
            failure = None
        except ManualplanError as e:
            plan, failure = None, failure_text(source, e)
        except Exception as e:      # a bug, but one manual's bug must not stop the corpus
            plan, failure = None, failure_text(source, ManualplanError(
                f"internal error ({type(e).__name__}: {e}); please report it"))
    said = tuple(str(w.message) for w in caught if issubclass(w.category, ManualplanWarning))
    return ManualOutcome(source, plan, failure, said, time.perf_counter() - start)


def _compile(source: str, text: str, settings: CompileSettings) -> Plan:
    from manualplan.plan.pipeline import compile_text
    compiler = load_pipeline(settings)
    cache = _cache() if settings.use_cache else None
    return compile_text(text, source, rules=compiler.rules, parser=compiler.parser,
                        cache=cache, lexicon=compiler.lexicon).plan


@lru_cache(maxsize=4)
def load_pipeline(settings: CompileSettings):
    """The rules, parser and verb lexicon `settings` name (a `Compiler` without a parse
    cache: each process opens its own), loaded once per process; a ManualplanError if one of
    them cannot be (call it first to stop on that at once)."""
    from manualplan.plan.pipeline import Compiler
    return Compiler.load(rules=settings.rules_dir, lexicon=settings.lexicon_path,
                         parser=settings.parser_name,
                         parser_options=dict(settings.parser_options), use_cache=False)


@lru_cache(maxsize=1)
def _cache():
    from manualplan.parse import ParseCache
    return ParseCache.default()


def failure_text(source: str, error: ManualplanError) -> str:
    """The line that reports `error` for the manual `source`: a positioned error as it is
    (file:line:col: error: ...), any other as `source: error: message`."""
    from manualplan.errors import SourceError
    if isinstance(error, SourceError):
        return str(error)
    message = str(error)
    if message.startswith(f"{source}: "):   # read_text's errors start with the path already
        message = message[len(source) + 2:]
    return f"{source}: error: {message}"


# -- engines ------------------------------------------------------------------------------
Job = tuple[str, str]       # (source, text)
Engine = Callable[[Iterable[Job], CompileSettings, int, "str | None"], Iterator[ManualOutcome]]

# Manuals handed out per worker before one comes back: enough to keep every worker busy,
# few enough that a corpus of any size is never all in memory (texts are read as they go).
_IN_FLIGHT_PER_WORKER = 4


def run_local(jobs: Iterable[Job], settings: CompileSettings, workers: int,
              address: str | None = None) -> Iterator[ManualOutcome]:
    """The outcome of each job as it finishes: in this process for one worker, else in a pool
    of `workers` processes."""
    if address:
        raise ManualplanError("--scheduler needs --engine dask: the local engine runs here")
    jobs = iter(jobs)
    context = _worker_context()
    if workers <= 1 or context.get_start_method() == "fork":
        # The first manual compiles here: it loads the rules, the parser and numba's code,
        # which forked workers then share instead of each loading its own (~3 s each).
        first = next(jobs, None)
        if first is None:
            return
        yield compile_manual(*first, settings)
    if workers <= 1:
        for source, text in jobs:
            yield compile_manual(source, text, settings)
        return
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool
    with ProcessPoolExecutor(max_workers=workers, mp_context=context,
                             initializer=_forget_parse_cache) as pool:
        def submit(source: str, text: str):
            return pool.submit(compile_manual, source, text, settings)

        def wait_first(futures):
            return wait(futures, return_when=FIRST_COMPLETED).done
        for source, future in _as_they_finish(jobs, submit, wait_first,
                                              workers * _IN_FLIGHT_PER_WORKER):
            try:
                yield future.result()
            except BrokenProcessPool:
                # A worker died (killed, out of memory): what it held cannot be told apart
                # from what was queued, so every manual still open is reported, none lost.
                yield ManualOutcome(source, failure=failure_text(source, ManualplanError(
                    "the worker process compiling it died (killed, or out of memory?)")))


def _as_they_finish(jobs: Iterator[Job], submit, wait_first, window: int):
    """(source, finished future) for each job, in the order they finish, with at most
    `window` submitted and not yet finished at any time. `submit(source, text)` gives a
    future, `wait_first(futures)` the ones among them that are done, once one is."""
    from itertools import islice
    pending: dict = {}
    while True:
        for source, text in islice(jobs, window - len(pending)):
            pending[submit(source, text)] = source
        if not pending:
            return
        for future in wait_first(list(pending)):
            yield pending.pop(future), future


def _worker_context():
    """Fork on Linux (fast, and shares what the parent loaded; the parent starts no threads
    that hold locks: the progress display runs without its refresh thread), spawn elsewhere
    (macOS's system libraries do not survive a fork)."""
    import multiprocessing
    import sys
    return multiprocessing.get_context("fork" if sys.platform == "linux" else "spawn")


def _forget_parse_cache() -> None:
    """In a new worker: open a parse cache of its own (an SQLite connection must not cross a
    fork)."""
    _cache.cache_clear()


def run_dask(jobs: Iterable[Job], settings: CompileSettings, workers: int,
             address: str | None = None) -> Iterator[ManualOutcome]:
    """The outcome of each job as it finishes on a Dask cluster: the scheduler at `address`,
    or a LocalCluster of `workers` single-threaded processes started here (and stopped)."""
    try:
        from distributed import Client, LocalCluster, wait
    except ImportError:
        raise ManualplanError("--engine dask needs Dask's distributed scheduler: pip install "
                              "'manualplan[dask]'") from None
    import logging
    from contextlib import ExitStack
    with ExitStack() as stack:
        if address:
            client = stack.enter_context(_connect(Client, address))
        else:
            # Quiet: Dask's own log lines (a worker slow to stop) would bury the report.
            cluster = stack.enter_context(LocalCluster(
                n_workers=max(1, workers), threads_per_worker=1, processes=True,
                dashboard_address=None, silence_logs=logging.ERROR))
            client = stack.enter_context(Client(cluster))
        slots = sum(client.nthreads().values()) or 1

        def submit(source: str, text: str):
            return client.submit(compile_manual, source, text, settings, pure=False)

        def wait_first(futures):
            return wait(futures, return_when="FIRST_COMPLETED").done
        for source, future in _as_they_finish(iter(jobs), submit, wait_first,
                                              slots * _IN_FLIGHT_PER_WORKER):
            try:
                yield future.result()
            except Exception as e:      # the scheduler gave up on it (KilledWorker, ...)
                yield ManualOutcome(source, failure=failure_text(source, ManualplanError(
                    f"the Dask cluster could not compile it ({type(e).__name__}: {e})")))
            future.release()


def _connect(client_class, address: str):
    # How long to try is Dask's own setting, distributed.comm.timeouts.connect (30 s).
    try:
        return client_class(address)
    except (OSError, TimeoutError) as e:
        raise ManualplanError(f"cannot reach the Dask scheduler at {address}: {e}") from None


ENGINES: dict[str, Engine] = {"local": run_local, "dask": run_dask}
