"""The bounds manualplan puts on what a user's input can make it do, and how to raise them.

Input comes from people and tools we don't control (a shared rule pack, a plan from CI), so
every resource an input can make grow without end has a limit: the bytes read from a file,
the nesting depth of JSON and YAML, a regex's time on one label, the matches of one pattern
in one tree, a step's `times`. Each limit has a default that no real manual, rule file,
plan or world comes near, and an environment variable that raises it (some also a flag).
Reaching one is a `LimitError` (exit code 3), whose message names the limit and how to
raise it, so a script can tell "the input is wrong" (2) from "the input is bigger than
allowed" (3).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from manualplan.errors import ManualplanError


class LimitError(ManualplanError):
    """The input needs more than a limit allows; the message says which limit and how to
    raise it."""

    exit_code = 3


@dataclass(frozen=True)
class Limit:
    """One bound: its environment variable, its default, what it counts, and a flag (if a
    command has one) that overrides the variable."""

    variable: str
    default: float
    unit: str
    flag: str | None = None

    def value(self) -> float:
        """The limit in force: the environment variable when set (checked), else the default."""
        text = os.environ.get(self.variable, "").strip()
        if not text:
            return self.default
        try:
            value = float(text.replace("_", ""))
        except ValueError:
            value = -1.0
        if not value > 0:
            raise ManualplanError(f"{self.variable}={text!r}: give a positive number "
                                  f"({self.unit}; default {self.describe(self.default)})")
        return value if self.unit == "seconds" else int(value)

    def describe(self, value: float) -> str:
        """`value` with its unit, as the messages write it ("1,000,000 matches")."""
        if self.unit == "seconds":
            return f"{value:g} s"
        return f"{int(value):,} {self.unit}"

    def how_to_raise(self) -> str:
        """The sentence a LimitError ends with."""
        flag = f"{self.flag} or " if self.flag else ""
        return f"raise it with {flag}{self.variable}=N"

    def exceeded(self, what: str, value: float | None = None) -> LimitError:
        """The error for `what` going past this limit (`value` when not the one in force)."""
        limit = self.value() if value is None else value
        return LimitError(f"{what}: over the limit of {self.describe(limit)}; "
                          f"{self.how_to_raise()}")


INPUT_BYTES = Limit("MANUALPLAN_MAX_INPUT_BYTES", 64 * 2**20, "bytes")
NESTING_DEPTH = Limit("MANUALPLAN_MAX_DEPTH", 200, "levels of nesting")
REGEX_SECONDS = Limit("MANUALPLAN_REGEX_TIMEOUT", 1.0, "seconds")
MATCHES_PER_TREE = Limit("MANUALPLAN_MAX_MATCHES", 100_000, "matches in one tree",
                         flag="--max-matches")
STEP_TIMES = Limit("MANUALPLAN_MAX_TIMES", 100, "repetitions")

ALL = (INPUT_BYTES, NESTING_DEPTH, REGEX_SECONDS, MATCHES_PER_TREE, STEP_TIMES)
