"""The text format of terrain grids (a `terrain` of model `grid`), parsed from the bytes the parse stage
read. Pure: no I/O. The same reader and number syntax as wind grids (windgrid.py, textfile.py).

    # comment lines start with '#'
    worldc-terrain-grid 1
    axes    local | geodetic
    origin  X0 Y0        # local: x, y of node (0, 0) [m]; geodetic: latitude, longitude [deg]
    spacing DX DY        # between nodes [m] or [deg], > 0
    size    NX NY        # nodes along each, >= 2
    H                    # one elevation [m] per node, first index (x, or latitude) fastest

Local elevations are heights above the terrain frame's x-y plane (up: its -z); geodetic ones heights
above the WGS-84 ellipsoid. Geodetic origins and spacings are read in degrees and returned in radians;
the grid must lie within the latitudes [-90, 90] deg. Errors name the line and column of the file.
"""

from __future__ import annotations

import math

from . import textfile
from ..resolve.model import TerrainGrid

MAX_NODES = 4_000_000
MAX_LENGTH = 1e12  # [m]: origins and spacings, as a wind grid's
MAX_ELEVATION = 1e6  # [m]: beyond any terrain, and far from overflow in the bilinear sums
AXES = ("local", "geodetic")

GridError = textfile.FileError


def parse_grid(data: bytes) -> TerrainGrid:
    """The grid of a file's bytes; raises GridError with the line and column of the first problem."""
    rows = textfile.rows(data)
    if not rows or [w for _, w in rows[0][1]] != ["worldc-terrain-grid", "1"]:
        where = rows[0][0] if rows else 1
        raise GridError(where, 1, "the first line must be 'worldc-terrain-grid 1'")
    if len(rows) < 2 or rows[1][1][0][1] != "axes":
        raise GridError(rows[1][0] if len(rows) > 1 else rows[0][0], 1, "expected the line 'axes local' or 'axes geodetic' here")
    number, words = rows[1]
    if len(words) != 2 or words[1][1] not in AXES:
        raise GridError(number, words[1][0] if len(words) > 1 else words[0][0], "'axes' is 'local' or 'geodetic'")
    axes = words[1][1]
    unit = "deg" if axes == "geodetic" else "m"
    header = {}
    for index, (keyword, convert, limit) in enumerate((("origin", float, MAX_LENGTH), ("spacing", float, MAX_LENGTH),
                                                       ("size", int, None)), start=2):
        if index >= len(rows) or rows[index][1][0][1] != keyword:
            line = rows[index][0] if index < len(rows) else rows[-1][0]
            raise GridError(line, 1, f"expected the line '{keyword} ...' here")
        number, words = rows[index]
        if len(words) != 3:
            raise GridError(number, words[0][0], f"'{keyword}' takes 2 numbers, found {len(words) - 1}")
        header[keyword] = tuple(textfile.number(number, column, word, convert, limit, "" if keyword == "size" else unit)
                                for column, word in words[1:])
    if any(d <= 0 for d in header["spacing"]):
        raise GridError(rows[3][0], 1, "the spacing must be positive along both axes")
    if any(n < 2 for n in header["size"]):
        raise GridError(rows[4][0], 1, "a grid needs at least 2 nodes along each axis")
    origin, spacing, size = header["origin"], header["spacing"], header["size"]
    if axes == "geodetic":
        last = origin[0] + (size[0] - 1) * spacing[0]
        if not (-90 <= origin[0] and last <= 90):
            raise GridError(rows[2][0], 1, f"the grid's latitudes run from {origin[0]:g} to {last:g} deg, beyond [-90, 90]")
        origin, spacing = tuple(math.radians(v) for v in origin), tuple(math.radians(v) for v in spacing)
    nodes = size[0] * size[1]
    if nodes > MAX_NODES:
        raise GridError(rows[4][0], 1, f"{nodes:.15g} nodes; at most {MAX_NODES}")
    body = rows[5:]
    if len(body) != nodes:
        where = body[-1][0] if len(body) > nodes or body else rows[4][0]
        raise GridError(where, 1, f"{len(body)} node lines for {nodes} nodes ({size[0]} x {size[1]})")
    values: list[float] = []
    for number, words in body:
        if len(words) != 1:
            raise GridError(number, words[0][0], f"a node line holds 1 number (the elevation), found {len(words)}")
        values.append(textfile.number(number, words[0][0], words[0][1], float, MAX_ELEVATION, "m"))
    return TerrainGrid(axes, origin, spacing, size, tuple(values))
