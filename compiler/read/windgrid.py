"""The text format of gridded wind fields, parsed from the bytes the parse stage read. Pure: no I/O.

    # comment lines start with '#'
    worldc-wind-grid 1
    origin  X0 Y0 Z0        # local coordinates of node (0, 0, 0) [m]
    spacing DX DY DZ        # node spacing along x, y, z [m], > 0
    size    NX NY NZ        # nodes along x, y, z, each >= 2
    U V W                   # one line per node [m/s], x index fastest, then y, then z

Blank lines and text after '#' are ignored. Numbers have the ASCII syntax of `textfile.NUMBER`; node
values are at most MAX_SPEED in magnitude, origin and spacing at most MAX_LENGTH. Errors name the line
and column of the grid file.
"""

from __future__ import annotations

from . import textfile
from ..resolve.model import WindGrid

MAX_NODES = 4_000_000
# Interpolation sums eight weighted node values (and aero squares the air speed): values near the
# largest double overflow to inf and then NaN. 1e6 m/s is thousands of times any wind; 1e12 m is
# beyond any coordinate a grid needs. Both leave these sums and products far from overflow.
MAX_SPEED = 1e6  # [m/s]
MAX_LENGTH = 1e12  # [m]


GridError = textfile.FileError


def parse_grid(data: bytes) -> WindGrid:
    """The grid of a file's bytes; raises GridError with the line and column of the first problem."""
    rows = textfile.rows(data)
    if not rows or [w for _, w in rows[0][1]] != ["worldc-wind-grid", "1"]:
        where = rows[0][0] if rows else 1
        raise GridError(where, 1, "the first line must be 'worldc-wind-grid 1'")
    header = {}
    for keyword, count, convert, limit in (("origin", 3, float, MAX_LENGTH), ("spacing", 3, float, MAX_LENGTH), ("size", 3, int, None)):
        index = len(header) + 1
        if index >= len(rows) or rows[index][1][0][1] != keyword:
            line = rows[index][0] if index < len(rows) else rows[-1][0]
            raise GridError(line, 1, f"expected the line '{keyword} ...' here")
        number, words = rows[index]
        if len(words) != count + 1:
            raise GridError(number, words[0][0], f"'{keyword}' takes {count} numbers, found {len(words) - 1}")
        header[keyword] = tuple(textfile.number(number, column, word, convert, limit, "m") for column, word in words[1:])
    if any(d <= 0 for d in header["spacing"]):
        raise GridError(rows[2][0], 1, "the spacing must be positive along x, y and z")
    if any(n < 2 for n in header["size"]):
        raise GridError(rows[3][0], 1, "a grid needs at least 2 nodes along x, y and z")
    nodes = header["size"][0] * header["size"][1] * header["size"][2]
    if nodes > MAX_NODES:
        raise GridError(rows[3][0], 1, f"{nodes:.15g} nodes; at most {MAX_NODES}")  # sizes of 18 digits make a 54-digit product
    body = rows[4:]
    if len(body) != nodes:
        where = body[-1][0] if len(body) > nodes or body else rows[3][0]
        raise GridError(where, 1, f"{len(body)} node lines for {nodes} nodes ({' x '.join(map(str, header['size']))})")
    values: list[float] = []
    for number, words in body:
        if len(words) != 3:
            raise GridError(number, words[0][0], f"a node line holds 3 numbers (u v w), found {len(words)}")
        values.extend(textfile.number(number, column, word, float, MAX_SPEED, "m/s") for column, word in words)
    return WindGrid(header["origin"], header["spacing"], header["size"], tuple(values))
