"""An on-disk cache of parses, so re-running after a rule edit costs no parsing.

Keyed by parser name, model version and the exact token sequence; stored in
one sqlite3 file (WAL mode: concurrent runs read while one writes). The cache
is an optimisation only: if it cannot be opened, read or written (corrupt
file, read-only directory, a lock held too long) it says so once through
`warn` and behaves as an empty cache that keeps nothing.
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import time
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path

from manualplan.errors import ManualplanWarning
from manualplan.parse.backend import ParseOutcome
from manualplan.trees import Tree

CACHE_FILE = "parses-v1.sqlite3"
_LOCK_TIMEOUT_S = 10.0


class ParseCacheWarning(ManualplanWarning):
    """The parse cache could not be used (corrupt, read-only, locked); the run goes on
    without it."""


def default_cache_directory() -> Path:
    """$MANUALPLAN_CACHE_DIR, else $XDG_CACHE_HOME/manualplan, else ~/.cache/manualplan."""
    explicit = os.environ.get("MANUALPLAN_CACHE_DIR")
    if explicit:
        return Path(explicit).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return base / "manualplan"


def cache_key(parser: str, model: str, tokens: Sequence[str]) -> str:
    """The key of one parse: a digest of the parser's name, its model and the exact tokens."""
    payload = json.dumps([parser, model, list(tokens)], ensure_ascii=False)
    return hashlib.sha256(payload.encode("utf-8", "surrogatepass")).hexdigest()


class ParseCache:
    """Parses on disk. `get` returns None on a miss."""

    def __init__(self, path: str | Path, warn: Callable[[str], None] | None = None):
        self.path = Path(path)
        self._warn = warn or _python_warning
        self._db: sqlite3.Connection | None = None
        self.disabled = False
        self.hits = 0
        self.misses = 0

    @classmethod
    def default(cls, warn: Callable[[str], None] | None = None) -> "ParseCache":
        """The cache in the user's cache directory (see `default_cache_directory`)."""
        return cls(default_cache_directory() / CACHE_FILE, warn)

    # -- the cache ------------------------------------------------------------
    def get(self, parser: str, model: str, tokens: Sequence[str]) -> ParseOutcome | None:
        """The stored parse of `tokens` by this parser and model, or None (a miss, or no cache)."""
        db = self._connection()
        if db is None:
            return None
        key = cache_key(parser, model, tokens)
        try:
            row = db.execute("SELECT tree, warnings, fallback FROM parses WHERE key = ?",
                             (key,)).fetchone()
        except sqlite3.Error as e:
            self._give_up(f"cannot read the parse cache {self.path}: {e}")
            return None
        outcome = _decode(row, tokens) if row else None
        if outcome is None:
            self.misses += 1
        else:
            self.hits += 1
        return outcome

    def put(self, parser: str, model: str, tokens: Sequence[str], outcome: ParseOutcome) -> None:
        """Store one parse."""
        self.put_many(parser, model, [(tokens, outcome)])

    def put_many(self, parser: str, model: str,
                 entries: Sequence[tuple[Sequence[str], ParseOutcome]]) -> None:
        """Store several parses in one transaction."""
        rows = [(cache_key(parser, model, tokens), parser, model,
                 json.dumps(outcome.tree.to_nested(), ensure_ascii=False),
                 json.dumps(list(outcome.warnings), ensure_ascii=False), int(outcome.fallback),
                 time.time())
                for tokens, outcome in entries
                if outcome.tree.words() == list(tokens)]    # `get` could never return others
        if not rows:
            return
        db = self._connection()
        if db is None:
            return
        try:
            with db:
                db.executemany("INSERT OR REPLACE INTO parses VALUES (?, ?, ?, ?, ?, ?, ?)", rows)
        except sqlite3.Error as e:
            self._give_up(f"cannot write to the parse cache {self.path}: {e}")

    def close(self) -> None:
        """Close the database file; the cache reopens it on next use."""
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self) -> "ParseCache":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- plumbing -------------------------------------------------------------
    def _connection(self) -> sqlite3.Connection | None:
        if self.disabled:
            return None
        if self._db is not None:
            return self._db
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            db = sqlite3.connect(self.path, timeout=_LOCK_TIMEOUT_S)
            try:
                db.execute("PRAGMA journal_mode=WAL")
            except sqlite3.OperationalError:
                pass    # e.g. a file system without shared memory: the default journal works too
            db.execute("CREATE TABLE IF NOT EXISTS parses (key TEXT PRIMARY KEY, parser TEXT, "
                       "model TEXT, tree TEXT, warnings TEXT, fallback INTEGER, created REAL)")
            db.execute("SELECT key, parser, model, tree, warnings, fallback, created FROM parses "
                       "LIMIT 0")
        except OSError as e:    # the directory: missing rights, or a file in its place
            if isinstance(e, (FileExistsError, NotADirectoryError)):
                reason = f"{_file_in_the_way(self.path.parent)} is a file, not a directory"
            else:
                reason = (f"{e.filename}: " if e.filename else "") + (e.strerror or str(e))
            self._give_up(f"cannot use the parse cache directory {self.path.parent} "
                          f"({reason}); parsing without it (set MANUALPLAN_CACHE_DIR to a "
                          "writable directory)")
            return None
        except sqlite3.Error as e:
            self._give_up(f"cannot use the parse cache {self.path} ({e}); "
                          "parsing without it (delete the file to rebuild it)")
            return None
        self._db = db
        return db

    def _give_up(self, message: str) -> None:
        if not self.disabled:
            self._warn(message)
        self.disabled = True
        self.close()


def _decode(row: tuple[str, str, int], tokens: Sequence[str]) -> ParseOutcome | None:
    """The cached outcome, or None if the row is damaged or is not a tree of `tokens` (a
    tampered or colliding row: then the sentence is parsed afresh)."""
    try:
        tree = Tree(_as_nested(json.loads(row[0])))
        notes = tuple(str(w) for w in json.loads(row[1]))
    except (ValueError, TypeError, KeyError, IndexError, RecursionError):
        return None
    if tree.words() != list(tokens):
        return None
    return ParseOutcome(tree, notes, bool(row[2]))


def _as_nested(value):
    """JSON lists back to the (label, children) form Tree takes, checking the shape."""
    if isinstance(value, str):
        return value
    if isinstance(value, list) and len(value) == 2 and isinstance(value[0], str) \
            and isinstance(value[1], list):
        return (value[0], [_as_nested(child) for child in value[1]])
    raise ValueError("not a nested tree")


def _file_in_the_way(directory: Path) -> Path:
    """The existing non-directory on the way to `directory` (it or one of its parents)."""
    for candidate in (directory, *directory.parents):
        if candidate.exists():
            return candidate
    return directory


def _python_warning(message: str) -> None:
    warnings.warn(message, ParseCacheWarning, stacklevel=3)
