"""Progress on the terminal for the long commands (simulate, eval-parser, train-parser,
eval-compile) and the benchmarks: a line per piece of work with a spinner, its count and a
clock, and notes (a finished simulation step) that stay above it.

It is drawn on stderr, only when stderr is a terminal and `--quiet` is not given, and it is
gone when the work ends: stdout and output files never see it, and a pipe or a log gets
nothing. rich draws it rather than tqdm because rich's display refreshes itself: a piece of
work that is one long call (training a grammar, building a Drake scene, a 30-second
pick-and-place) still shows its clock moving, where tqdm redraws only when the count moves.
rich is imported only when progress is shown.
"""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from contextlib import contextmanager


class Task:
    """One piece of work on the display: `advance` counts it on, `describe` renames it.
    Without a display it does nothing."""

    def __init__(self, display=None, task_id=None, total: int | None = None):
        self._display = display
        self._id = task_id
        self._total = total
        self._done = 0

    @property
    def done(self) -> int:
        """How many things are counted done so far."""
        return self._done

    def advance(self, steps: int = 1, description: str | None = None) -> None:
        """Count `steps` more done (and show `description`, when given, from now on)."""
        self._done += steps
        if self._display is not None:
            fields = {"description": description} if description is not None else {}
            self._display.update(self._id, advance=steps, count=self._count(), **fields,
                                 refresh=not self._display.live.auto_refresh)

    def describe(self, description: str) -> None:
        """Show `description` for this work from now on."""
        if self._display is not None:
            self._display.update(self._id, description=description)

    def _count(self) -> str:
        return f"{self._done}/{self._total}" if self._total is not None else ""


class Progress:
    """The progress display of one command run; use it as a context manager."""

    def __init__(self, enabled: bool, *, refresh_thread: bool = True):
        self.enabled = enabled
        # Without its thread the display is redrawn only as work is counted: for a command
        # that forks worker processes, which must not inherit a thread's held locks.
        self.refresh_thread = refresh_thread
        self._display = None

    @classmethod
    def for_command(cls, quiet: bool = False, *, refresh_thread: bool = True) -> "Progress":
        """Shown when stderr is a terminal, unless `quiet`."""
        return cls(not quiet and _is_terminal(sys.stderr), refresh_thread=refresh_thread)

    def __enter__(self) -> "Progress":
        if self.enabled:
            from rich.console import Console
            from rich.progress import (BarColumn, Progress as Display, SpinnerColumn,
                                       TextColumn, TimeElapsedColumn)

            # What is written to stderr while the display is up is printed above it; so is
            # stdout when it is a terminal too (the same screen: lines printed under the
            # display would break it). stdout going elsewhere (a pipe, a file) is left alone.
            self._display = Display(
                SpinnerColumn(), TextColumn("{task.description}", markup=False),
                BarColumn(bar_width=24), TextColumn("{task.fields[count]}"), TimeElapsedColumn(),
                console=Console(file=sys.stderr), transient=True,
                auto_refresh=self.refresh_thread, redirect_stdout=_is_terminal(sys.stdout))
            self._display.start()
        return self

    def __exit__(self, *exc) -> None:
        if self._display is not None:
            self._display.stop()
            self._display = None

    @contextmanager
    def task(self, description: str, total: int | None = None) -> Iterator[Task]:
        """A piece of work shown while the block runs: a count of `total` things, or (without
        a total) one stage whose clock runs."""
        if self._display is None:
            yield Task()
            return
        task_id = self._display.add_task(description, total=total,
                                         count=f"0/{total}" if total is not None else "")
        try:
            yield Task(self._display, task_id, total)
        finally:
            self._display.remove_task(task_id)

    def track(self, items: Iterable, description: str, total: int | None = None) -> Iterator:
        """Each of `items`, counted on the display as it is taken."""
        if total is None and hasattr(items, "__len__"):
            total = len(items)
        with self.task(description, total) as task:
            for item in items:
                yield item
                task.advance()

    def note(self, text: str) -> None:
        """A line that stays above the display (nothing without one)."""
        if self._display is not None:
            self._display.console.print(text, markup=False, highlight=False)


def _is_terminal(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):     # no isatty, or a closed stream
        return False
