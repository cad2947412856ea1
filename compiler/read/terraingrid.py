"""The text format of terrain elevation grids, parsed from the bytes the parse stage read. Pure: no I/O.

    # comment lines start with '#'
    worldc-terrain-grid 1
    axes    local | geodetic
    origin  X0 Y0           # local: x, y of node (0, 0) [m]; geodetic: latitude, longitude [deg]
    spacing DX DY           # [m] or [deg], > 0
    size    NX NY           # nodes along each, >= 2
    H ...                   # one elevation [m] per node, first index fastest

Local elevations are heights above the terrain frame's x-y plane (up, the frame's -z), at the nodes
(X0 + i DX, Y0 + j DY); geodetic ones heights above the WGS-84 ellipsoid at (latitude X0 + i DX,
longitude Y0 + j DY), latitude the first index. The elevations follow the header in any number of lines
and of numbers per line (a row of NX per line reads best); node (i, j) is the (i + NX j)-th.

Blank lines and text after '#' are ignored. Numbers have the ASCII syntax of `textfile.NUMBER`.
Bounds: elevations at most MAX_ELEVATION in magnitude; a local origin and spacing at most MAX_LENGTH;
a geodetic origin's latitude within [-90, 90] deg and its longitude within [-360, 360] deg, the grid's
last latitude at most 90 deg and its longitudes spanning at most 360 deg; at most MAX_NODES nodes.
Errors name the line and column of the grid file. The result holds SI values: radians for a geodetic
origin and spacing (worldc::sensors::Terrain::set_geodetic_grid's units).
"""

from __future__ import annotations

import math

from . import textfile
from ..resolve.model import TerrainGrid

MAX_NODES = 4_000_000
# Earth's elevations lie within -11 km and +9 km; 100 km leaves room for any local datum and keeps the
# runtime's slope bounds and its geodetic radii (a (1 - e2) + the lowest elevation) far from trouble.
MAX_ELEVATION = 1e5  # [m]
MAX_LENGTH = 1e12  # [m], as for wind grids
AXES = ("local", "geodetic")

GridError = textfile.FileError


def parse_terrain_grid(data: bytes) -> TerrainGrid:
    """The terrain grid of a file's bytes; raises GridError with the line and column of the first problem."""
    rows = textfile.rows(data)
    if not rows or [w for _, w in rows[0][1]] != ["worldc-terrain-grid", "1"]:
        where = rows[0][0] if rows else 1
        raise GridError(where, 1, "the first line must be 'worldc-terrain-grid 1'")
    _keyword(rows, 1, "axes")
    number, words = rows[1]
    if len(words) != 2 or words[1][1] not in AXES:
        column = words[1][0] if len(words) > 1 else words[0][0]
        raise GridError(number, column, "'axes' takes one word: 'local' or 'geodetic'")
    axes = words[1][1]
    geodetic = axes == "geodetic"
    unit = "deg" if geodetic else "m"
    header = {}
    for index, keyword, convert in ((2, "origin", float), (3, "spacing", float), (4, "size", int)):
        line = _keyword(rows, index, keyword)
        words = rows[index][1]
        if len(words) != 3:
            raise GridError(line, words[0][0], f"'{keyword}' takes 2 numbers, found {len(words) - 1}")
        limit = None if convert is int else (360.0 if geodetic else MAX_LENGTH)
        header[keyword] = tuple(textfile.number(line, column, word, convert, limit, "" if convert is int else unit)
                                for column, word in words[1:])
        header[keyword + " line"] = line, words
    origin, spacing, size = header["origin"], header["spacing"], header["size"]
    if geodetic and abs(origin[0]) > 90.0:
        line, words = header["origin line"]
        raise GridError(line, words[1][0], f"the latitude {words[1][1]} is outside [-90, 90] deg")
    if any(d <= 0 for d in spacing):
        line, words = header["spacing line"]
        raise GridError(line, 1, "the spacing must be positive along both axes")
    if any(n < 2 for n in size):
        line, words = header["size line"]
        raise GridError(line, 1, "a grid needs at least 2 nodes along each axis")
    nodes = size[0] * size[1]
    if nodes > MAX_NODES:
        raise GridError(header["size line"][0], 1, f"{nodes:.15g} nodes; at most {MAX_NODES}")
    if geodetic:
        line = header["size line"][0]
        last = origin[0] + (size[0] - 1) * spacing[0]
        if last > 90.0 + 1e-9:
            raise GridError(line, 1, f"the grid's last latitude, {last:.15g} deg, is beyond 90 deg")
        if (size[1] - 1) * spacing[1] > 360.0 + 1e-9:
            raise GridError(line, 1, f"the grid's longitudes span {(size[1] - 1) * spacing[1]:.15g} deg, more than 360")
    values: list[float] = []
    last_line = header["size line"][0]
    for number, words in rows[5:]:
        for column, word in words:
            if len(values) == nodes:
                raise GridError(number, column, f"more than {nodes} elevations ({size[0]} x {size[1]} nodes)")
            values.append(textfile.number(number, column, word, float, MAX_ELEVATION, "m"))
        last_line = number
    if len(values) < nodes:
        raise GridError(last_line, 1, f"{len(values)} elevations for {nodes} nodes ({size[0]} x {size[1]})")
    if geodetic:
        origin = (math.radians(origin[0]), math.radians(origin[1]))
        spacing = (math.radians(spacing[0]), math.radians(spacing[1]))
    return TerrainGrid(axes, origin, spacing, size, tuple(values))


def _keyword(rows, index: int, keyword: str) -> int:
    """The line number of rows[index], which must start with `keyword`."""
    if index >= len(rows) or rows[index][1][0][1] != keyword:
        line = rows[index][0] if index < len(rows) else rows[-1][0]
        raise GridError(line, 1, f"expected the line '{keyword} ...' here")
    return rows[index][0]
