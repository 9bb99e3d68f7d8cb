"""Reading users' files with clear errors instead of tracebacks."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

from manualplan.errors import ManualplanError

# Text whose first 8 KiB hold a NUL byte is taken for a binary file.
_BINARY_SNIFF = 8192


def read_text(path: str | Path) -> str:
    """The UTF-8 text of `path` (a BOM is dropped); a clear error if it cannot be read."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as e:
        raise _unreadable(p, e) from None
    return decode_text(data, str(p))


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
        import sys
        if sys.stdin.isatty():      # nothing piped in: say what the wait is for
            print("reading standard input (end it with Ctrl-D)", file=sys.stderr, flush=True)
        return read_stdin(), "<stdin>"
    return read_text(path), str(path)


def read_stdin() -> str:
    """Standard input as text, checked as `read_text` checks a file."""
    import sys
    return decode_text(sys.stdin.buffer.read(), "<stdin>")


def decode_text(data: bytes, name: str) -> str:
    """`data` as UTF-8 text (a BOM is dropped); a clear error for binary or non-UTF-8 bytes."""
    if b"\x00" in data[:_BINARY_SNIFF]:
        raise _binary(name)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise ManualplanError(
            f"{name}: not valid UTF-8 (byte 0x{data[e.start]:02x} at offset {e.start}); "
            "save the file as UTF-8") from None


def _binary(name: str) -> ManualplanError:
    return ManualplanError(f"{name}: looks like a binary file (it contains NUL bytes), not text")


def write_text(path: str | Path, text: str) -> None:
    """Write `text` to `path` as UTF-8; a clear error if it cannot be written."""
    p = Path(path)
    try:
        p.write_text(text, encoding="utf-8")
    except FileNotFoundError:
        raise ManualplanError(f"{p}: cannot write: no such directory {str(p.parent)!r}") from None
    except IsADirectoryError:
        raise ManualplanError(f"{p}: cannot write: is a directory") from None
    except OSError as e:
        raise ManualplanError(f"{p}: cannot write: {e.strerror}") from None


def iter_lines(path: str | Path) -> Iterator[str]:
    """The lines of the UTF-8 file at `path` (`-`: standard input) one at a time, split at
    "\\n" only (each keeps its "\\n"), checked as `read_text` checks a whole file; an error
    in the bytes names its line and column. For files too big to hold whole."""
    import sys
    name = "<stdin>" if str(path) == "-" else str(path)
    try:
        stream = sys.stdin.buffer if name == "<stdin>" else open(path, "rb")
    except OSError as e:
        raise _unreadable(Path(path), e) from None
    read = 0
    try:
        for number, raw in enumerate(stream, 1):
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
    from manualplan.errors import SourceError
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
