"""Reading and writing users' files with clear errors instead of tracebacks.

Reading is bounded: only regular files and pipes are read (a device such as /dev/zero is
refused), and never more than `limits.INPUT_BYTES`. Text is UTF-8; a UTF-16 file, a binary
file and a bad byte each get their own message, the bad byte at its line and column.
Writing is atomic: the text goes to a temporary file beside the target, which then replaces
the target in one rename, so a full disk or a Ctrl-C leaves the old file whole, never a
partial one. `check_output_path` finds what would make a write fail (or clobber an input)
before the work that produces the text starts.
"""

from __future__ import annotations

import os
import stat
import sys
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from manualplan import limits
from manualplan.errors import ManualplanError, SourceError

# UTF-32's marks first: UTF-32-LE's begins with UTF-16-LE's.
_BOMS = ((b"\xff\xfe\x00\x00", "utf-32", "UTF-32"), (b"\x00\x00\xfe\xff", "utf-32", "UTF-32"),
         (b"\xff\xfe", "utf-16", "UTF-16"), (b"\xfe\xff", "utf-16", "UTF-16"))

# Text whose first 8 KiB hold a NUL byte is taken for a binary file.
_BINARY_SNIFF = 8192


def read_text(path: str | Path) -> str:
    """The UTF-8 text of `path` (a BOM is dropped); a clear error if it cannot be read."""
    return decode_text(read_bytes(path), str(path))


def read_bytes(path: str | Path) -> bytes:
    """The bytes of the regular file (or pipe) `path`, at most `limits.INPUT_BYTES` of them."""
    p = Path(path)
    try:
        with open(p, "rb") as f:
            _check_readable_kind(f, str(p))
            return _read_bounded(f, str(p))
    except OSError as e:
        raise _unreadable(p, e) from None


def _check_readable_kind(f, name: str) -> None:
    """Only regular files and pipes are read: a device such as /dev/zero never ends."""
    mode = os.fstat(f.fileno()).st_mode
    if stat.S_ISDIR(mode):
        raise IsADirectoryError
    if not (stat.S_ISREG(mode) or stat.S_ISFIFO(mode)):
        raise ManualplanError(f"{name}: is a device or socket, not a file")


def _unreadable(p: Path, e: OSError) -> ManualplanError:
    if isinstance(e, FileNotFoundError):
        return ManualplanError(f"{p}: no such file")
    if isinstance(e, IsADirectoryError):
        return ManualplanError(f"{p}: is a directory, not a file")
    return ManualplanError(f"{p}: cannot read: {e.strerror}")


def read_input(path: str | Path) -> tuple[str, str]:
    """The text of the input a user named on the command line, and the name messages give
    it: `-` is standard input, named `<stdin>`, and gets the same checks as a file."""
    if str(path) == "-":
        if sys.stdin.isatty():      # nothing piped in: say what the wait is for
            print("reading standard input (end it with Ctrl-D)", file=sys.stderr, flush=True)
        return read_stdin(), "<stdin>"
    return read_text(path), str(path)


def read_stdin() -> str:
    """Standard input as text, checked and bounded as `read_text` checks a file."""
    return decode_text(_read_bounded(sys.stdin.buffer, "<stdin>"), "<stdin>")


def _read_bounded(stream, name: str) -> bytes:
    cap = limits.INPUT_BYTES.value()
    data = stream.read(cap + 1)
    if len(data) > cap:
        raise limits.INPUT_BYTES.exceeded(f"{name}: the input is too large")
    return data


def decode_text(data: bytes, name: str) -> str:
    """`data` as UTF-8 text (a BOM is dropped); a clear error for UTF-16, binary or
    non-UTF-8 bytes, the bad byte named by line and column."""
    encoding = _other_unicode(data)
    if encoding:
        raise ManualplanError(f"{name}: is {encoding} text; save the file as UTF-8")
    if b"\x00" in data[:_BINARY_SNIFF]:
        if _looks_utf16(data[:_BINARY_SNIFF]):
            raise ManualplanError(f"{name}: looks like UTF-16 text (every other byte is NUL); "
                                  "save the file as UTF-8")
        raise _binary(name)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        before = data[:e.start].decode("utf-8-sig", errors="replace")
        line_end = data.find(b"\n", e.start)
        rest = data[e.start:line_end if line_end >= 0 else len(data)]
        text = before + rest.decode("utf-8", errors="replace")
        raise SourceError.at_offset(
            f"not valid UTF-8 (byte 0x{data[e.start]:02x}); save the file as UTF-8",
            text=text, offset=len(before), source=name) from None


def _binary(name: str) -> ManualplanError:
    return ManualplanError(f"{name}: looks like a binary file (it contains NUL bytes), not text")


def _other_unicode(data: bytes) -> str | None:
    """'UTF-16' or 'UTF-32' when `data` starts with that encoding's byte-order mark and
    reads as text in it (binary data may start with the same bytes)."""
    for bom, codec, name in _BOMS:
        if data.startswith(bom):
            try:
                text = data.decode(codec)
            except UnicodeDecodeError:
                continue
            if "\x00" not in text:
                return name
    return None


def _looks_utf16(head: bytes) -> bool:
    # ASCII text in UTF-16 without a BOM: NUL in every even or every odd position.
    pairs = len(head) // 2
    return pairs >= 4 and (head[0::2].count(0) == pairs or head[1::2].count(0) == pairs)


# -- writing ----------------------------------------------------------------------------

def check_output_path(path: str | Path, option: str = "-o",
                      inputs: Iterable[str | Path | None] = ()) -> Path:
    """`path` if a file can be written there, checked before any work is done: its
    directory exists and is writable, it is not a directory, and it is none of `inputs`
    (`compile m.txt -o m.txt` would replace the manual with its plan)."""
    p = Path(path)
    where = f"{option} {path}: cannot write"
    if p.is_dir():
        raise ManualplanError(f"{where}: is a directory; give a file name")
    parent = p.parent
    if not parent.is_dir():
        raise ManualplanError(f"{where}: no such directory {str(parent)!r}")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ManualplanError(f"{where}: the directory {str(parent)!r} is not writable")
    if p.exists() and not os.access(p, os.W_OK):
        raise ManualplanError(f"{where}: the file is not writable")
    for source in inputs:
        if source is not None and str(source) != "-" and _same_file(p, Path(source)):
            raise ManualplanError(f"{where}: is also an input ({source}); writing there would "
                                  "destroy it. Give another output file")
    return p


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def write_text(path: str | Path, text: str) -> None:
    """Write `text` to `path` as UTF-8, atomically (see `write_bytes`)."""
    write_bytes(path, text.encode("utf-8"))


def write_bytes(path: str | Path, data: bytes) -> None:
    """Write `data` to `path` atomically: the old file stays whole until the new one is
    complete, and then replaces it in one rename; a clear error if it cannot be written."""
    p = Path(path)
    target = Path(os.path.realpath(p))      # through a symlink, not over it
    tmp_name = None
    try:
        fd, tmp_name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                                        suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp_name, _mode_for(target))
        os.replace(tmp_name, target)
        tmp_name = None
    except FileNotFoundError:
        raise ManualplanError(f"{p}: cannot write: no such directory {str(p.parent)!r}") from None
    except IsADirectoryError:
        raise ManualplanError(f"{p}: cannot write: is a directory") from None
    except OSError as e:
        raise ManualplanError(f"{p}: cannot write: {e.strerror or e}; the old file, if any, "
                              "is unchanged") from None
    finally:
        if tmp_name is not None:
            try:
                os.unlink(tmp_name)
            except OSError:
                pass


def _mode_for(target: Path) -> int:
    """The permissions the written file gets: the old file's, else the umask's default."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


# -- streaming and listing ---------------------------------------------------------------

def iter_lines(path: str | Path) -> Iterator[str]:
    """The lines of the UTF-8 file at `path` (`-`: standard input) one at a time, split at
    "\\n" only (each keeps its "\\n"), checked as `read_text` checks a whole file; an error
    in the bytes names its line and column. For files too big to hold whole: the file may be
    of any size, but a line is bounded by `limits.INPUT_BYTES` (`/dev/zero` is one endless
    line) and devices are refused unread."""
    cap = limits.INPUT_BYTES.value()
    name = "<stdin>" if str(path) == "-" else str(path)
    try:
        stream = sys.stdin.buffer if name == "<stdin>" else open(path, "rb")
    except OSError as e:
        raise _unreadable(Path(path), e) from None
    read = 0
    try:
        if stream is not sys.stdin.buffer:
            _check_readable_kind(stream, name)
        for number, raw in enumerate(iter(lambda: stream.readline(cap + 1), b""), 1):
            if len(raw) > cap:
                raise limits.INPUT_BYTES.exceeded(f"{name}:{number}: the line is too long")
            if read < _BINARY_SNIFF and b"\x00" in raw[:_BINARY_SNIFF - read]:
                raise _binary(name)
            if number == 1 and raw.startswith(b"\xef\xbb\xbf"):
                raw = raw[3:]
            read += len(raw)
            try:
                yield raw.decode("utf-8")
            except UnicodeDecodeError as e:
                raise _not_utf8(name, number, raw, e) from None
    except OSError as e:     # a read error: not what `open` raises, but the path says where
        raise _unreadable(Path(path), e) from None
    finally:
        if stream is not sys.stdin.buffer:
            stream.close()


def _not_utf8(name: str, number: int, raw: bytes, e: UnicodeDecodeError) -> ManualplanError:
    before = raw[:e.start].decode("utf-8")
    return SourceError(f"not valid UTF-8 (byte 0x{raw[e.start]:02x}); save the file as UTF-8",
                       source=name, text="\n" * (number - 1) + raw.decode("utf-8", "replace"),
                       line=number, column=len(before) + 1)


def files_under(directory: str | Path, suffixes: tuple[str, ...], what: str) -> list[str]:
    """The files under `directory` (and its subdirectories, hidden ones left out) whose names
    end in one of `suffixes`, sorted by path; an error naming `what` was looked for if there
    are none."""
    root = Path(directory)
    found = sorted((p for p in root.rglob("*")
                    if p.name.endswith(suffixes) and p.is_file()
                    and not any(part.startswith(".") for part in p.relative_to(root).parts)),
                   key=lambda p: p.parts)
    if not found:
        raise ManualplanError(f"{root}: is a directory with no {what} in it "
                              f"(looked for names ending in {', '.join(suffixes)})")
    return [str(p) for p in found]
