"""Tables in pasted text: columns set out with spaces (a PDF's troubleshooting table) or `|`.

A table is a run of lines split into cells, by gaps of three or more spaces or by `|`. A
cell is read down its column: a line whose cells all start in lower case continues the row
above it, each cell the one of the same column ("Unscrew the tip and clear the holes" /
"with the cleaning pin."), and so does a line that leaves the first column empty. Where a
long cell leaves only two spaces before the next column, the row is split at that column.
The first row is the table's header when every cell of it is a
few words without punctuation and rows follow. A single line with a wide gap is a table
row only when its pieces could not be one sentence (each starts with a capital, and none
ends in a word that runs on): justified text leaves wide gaps inside sentences too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from manualplan.text.layout import Line, cell_tokens

_RUNS_ON = frozenset("a an the and or but nor of to with in on into onto for from at by as "
                     "your its their this that".split())
_PIPE = re.compile(r"\|")
HEADER_CELL_MAX_WORDS = 4
ALIGN_SLACK = 2             # columns of a PDF table drift by a character or two


@dataclass
class Table:
    """The cells of one table, row by row, and the lines it covers."""

    first: int                      # index of its first line
    end: int                        # index after its last line
    header: list[Line] = field(default_factory=list)        # one piece per header cell
    cells: list[list[Line]] = field(default_factory=list)   # each cell: a piece per line


def find_tables(text: str, lines: list[Line]) -> dict[int, Table]:
    """The tables of the text, by the index of their first line. A first line with a wide gap
    is no table: it is the title and a running header's words ("KT-17 Kettle     Manual")."""
    tables: dict[int, Table] = {}
    first_text = next((k for k, line in enumerate(lines) if line.kind == "text"), None)
    i = 0
    while i < len(lines):
        table = _table_at(text, lines, i)
        if table is None or (i == first_text and table.end == i + 1):
            i += 1
            continue
        tables[i] = table
        i = table.end
    return tables


def _row_cells(line: Line) -> list[tuple[int, int]]:
    """A line's cells: split at `|` when it has them, else at its wide gaps."""
    if line.kind != "text" or line.marker is not None or line.label is not None:
        return []
    lo, hi = line.body
    bars = [t.span[0] for t in line.tokens if t.original == "|"]   # pipes split, spaces don't
    if bars:
        edges = [lo - 1, *bars, hi]
        cells = [(a + 1, b) for a, b in zip(edges, edges[1:])]
        return [c for c in cells if cell_tokens(line, c)]
    return line.cells


def _table_at(text: str, lines: list[Line], i: int) -> Table | None:
    first = _row_cells(lines[i])
    if len(first) < 2:
        return None
    origin = lines[i].span[0]
    columns = [c[0] - origin for c in first]
    rows_cells: list[list[tuple[int, int]]] = [first]
    j = i + 1
    while j < len(lines):
        cells = _row_cells(lines[j]) or _split_at_columns(text, lines[j], columns)
        if len(cells) < 2 and not _aligned_continuation(lines[j], columns):
            break
        rows_cells.append(cells or [lines[j].body])
        j += 1
    if j == i + 1 and (_has_bars(lines[i]) or not _separate_pieces(lines[i], first)):
        return None             # one line with bars is pieces split by them (repair.py)
    table = Table(i, j)
    rows: list[dict[int, list[Line]]] = []
    for k, cells in zip(range(i, j), rows_cells):
        line = lines[k]
        pieces = [(_column(columns, c[0] - line.span[0]), _piece(line, c))
                  for c in cells if cell_tokens(line, c)]
        if not pieces:
            continue
        # A line that leaves the first column empty, or whose cells all start in lower case,
        # goes on with the row above it.
        if rows and (pieces[0][0] > 0
                     or all(p.tokens[0].original[:1].islower() for _, p in pieces)):
            for column, piece in pieces:
                rows[-1].setdefault(column, []).append(piece)
        else:
            rows.append({})
            for column, piece in pieces:
                rows[-1].setdefault(column, []).append(piece)
    if len(rows) > 1 and all(len(cell) == 1 and _header_like(cell[0])
                             for cell in rows[0].values()):
        table.header = [cell[0] for cell in rows.pop(0).values()]
    table.cells = [row[c] for row in rows for c in sorted(row)]
    return table


def _split_at_columns(text: str, line: Line, columns: list[int]) -> list[tuple[int, int]]:
    """A row's cells split where the table's columns start, when two spaces stand before the
    column (a long cell leaves less than the usual gap)."""
    if line.kind != "text" or line.marker is not None or not line.tokens:
        return []
    lo, hi = line.body
    edges = [lo]
    for column in columns[1:]:
        near = line.span[0] + column
        for at in range(near - ALIGN_SLACK, near + ALIGN_SLACK + 1):
            if edges[-1] + 1 < at < hi and text[at - 2:at] == "  " and not text[at].isspace():
                edges.append(at)
                break
    if len(edges) < 2:
        return []
    bounds = [*edges, hi]
    return [(a, b) for a, b in zip(bounds, bounds[1:]) if cell_tokens(line, (a, b))]


def _has_bars(line: Line) -> bool:
    return any(t.original == "|" for t in line.tokens)


def _piece(line: Line, cell: tuple[int, int]) -> Line:
    tokens = cell_tokens(line, cell)
    return replace(line, body=(tokens[0].span[0], tokens[-1].span[1]), tokens=tokens, cells=[])


def _column(columns: list[int], at: int) -> int:
    """The column a cell starting `at` characters into its line belongs to."""
    k = 0
    for n, start in enumerate(columns):
        if start <= at + ALIGN_SLACK:
            k = n
    return k


def _aligned_continuation(line: Line, columns: list[int]) -> bool:
    """An indented line of one cell under a column of the table above."""
    if line.kind != "text" or line.marker is not None or not line.tokens:
        return False
    at = line.body[0] - line.span[0]
    return at > 0 and any(abs(at - c) <= ALIGN_SLACK for c in columns[1:])


def _separate_pieces(line: Line, cells: list[tuple[int, int]]) -> bool:
    for k, cell in enumerate(cells):
        tokens = cell_tokens(line, cell)
        if not tokens or tokens[0].original[:1].islower():
            return False
        if k < len(cells) - 1 and (tokens[-1].text.lower() in _RUNS_ON
                                   or tokens[-1].original == ","):
            return False
    return True


def _header_like(piece: Line) -> bool:
    words = [t for t in piece.tokens if t.original != "|"]
    return 0 < len(words) <= HEADER_CELL_MAX_WORDS and not any(
        t.text in (".", "!", "?", ":", ";") for t in words)
