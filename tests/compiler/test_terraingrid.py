"""compiler/read/terraingrid.py: terrain grid files, good (local, geodetic, the example) and bad (each
kind of mistake, with its line and column)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from compiler.read import terraingrid
from compiler.resolve.model import TerrainGrid

ROOT = Path(__file__).resolve().parents[2]

LOCAL = b"""# a comment
worldc-terrain-grid 1
axes    local
origin  -100 -50.5      # [m]
spacing 50 25.25
size    3 2
1 2 3   # row j = 0
4 5
6
"""


def test_local_grid() -> None:
    grid = terraingrid.parse_terrain_grid(LOCAL)
    assert grid == TerrainGrid("local", (-100.0, -50.5), (50.0, 25.25), (3, 2), (1.0, 2.0, 3.0, 4.0, 5.0, 6.0))


def test_geodetic_grid_in_radians() -> None:
    grid = terraingrid.parse_terrain_grid(
        b"worldc-terrain-grid 1\naxes geodetic\norigin 45 -179.5\nspacing 0.5 0.25\nsize 2 3\n0 1 2 3 4 -5.5\n")
    assert grid.axes == "geodetic"
    assert grid.origin == (math.radians(45.0), math.radians(-179.5))
    assert grid.spacing == (math.radians(0.5), math.radians(0.25))
    assert grid.size == (2, 3) and grid.values[-1] == -5.5


def test_geodetic_grid_up_to_the_pole() -> None:
    grid = terraingrid.parse_terrain_grid(b"worldc-terrain-grid 1\naxes geodetic\norigin 80 0\nspacing 5 180\n"
                                          b"size 3 3\n" + b"0 " * 9 + b"\n")
    assert grid.origin[0] + 2 * grid.spacing[0] == pytest.approx(math.pi / 2)


def test_example_is_a_hill() -> None:
    grid = terraingrid.parse_terrain_grid((ROOT / "examples" / "terrain_hill.grid").read_bytes())
    assert grid.axes == "local" and grid.size == (21, 21) and grid.origin == (-1000.0, -1000.0)
    centre = grid.values[10 + 21 * 10]
    assert centre == 300.0
    # Node (i, j) at x = -1000 + 100 i, y = -1000 + 100 j: the closed form to the file's 3 decimals.
    for i, j in ((0, 0), (3, 17), (12, 9)):
        x, y = -1000 + 100 * i, -1000 + 100 * j
        assert grid.values[i + 21 * j] == pytest.approx(300 * math.exp(-(x * x + y * y) / (2 * 400**2)), abs=5e-4)


HEAD = "worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 1 1\nsize 2 2\n"

BAD = [
    ("", 1, 1, "the first line must be 'worldc-terrain-grid 1'"),
    ("worldc-terrain-grid 2\n", 1, 1, "the first line must be"),
    ("worldc-terrain-grid 1\norigin 0 0\n", 2, 1, "expected the line 'axes ...' here"),
    ("worldc-terrain-grid 1\naxes polar\n", 2, 6, "'axes' takes one word: 'local' or 'geodetic'"),
    ("worldc-terrain-grid 1\naxes\n", 2, 1, "'axes' takes one word"),
    ("worldc-terrain-grid 1\naxes local\nspacing 1 1\n", 3, 1, "expected the line 'origin ...' here"),
    ("worldc-terrain-grid 1\naxes local\norigin 0\n", 3, 1, "'origin' takes 2 numbers, found 1"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 1e13\n", 3, 10, "'1e13' is too large: at most 1e+12 m"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 x\n", 3, 10, "'x' is not a number"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 1 0\nsize 2 2\n", 4, 1, "the spacing must be positive"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 1 1\nsize 2 1.5\n", 5, 8, "'1.5' is not a whole number"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 1 1\nsize 1 5\n", 5, 1, "at least 2 nodes"),
    ("worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 1 1\nsize 3000 3000\n", 5, 1, "9000000 nodes; at most"),
    ("worldc-terrain-grid 1\naxes geodetic\norigin 91 0\nspacing 1 1\nsize 2 2\n", 3, 8, "outside [-90, 90] deg"),
    ("worldc-terrain-grid 1\naxes geodetic\norigin 0 400\n", 3, 10, "at most 360 deg"),
    ("worldc-terrain-grid 1\naxes geodetic\norigin 80 0\nspacing 6 1\nsize 3 2\n", 5, 1, "last latitude, 92 deg"),
    ("worldc-terrain-grid 1\naxes geodetic\norigin 0 0\nspacing 1 200\nsize 2 3\n", 5, 1,
     "span 400 deg, more than 360"),
    (HEAD + "1 2 3\n", 6, 1, "3 elevations for 4 nodes (2 x 2)"),
    (HEAD, 5, 1, "0 elevations for 4 nodes"),
    (HEAD + "1 2\n3 4 5\n", 7, 5, "more than 4 elevations (2 x 2 nodes)"),
    (HEAD + "1 2\n3 2e5\n", 7, 3, "'2e5' is too large: at most 100000 m"),
    (HEAD + "1 2\n3 nan\n", 7, 3, "'nan' is not a number"),
    (HEAD + "1 2\n3 1e999\n", 7, 3, "too large for a double"),
]


@pytest.mark.parametrize("text, line, column, message", BAD, ids=[m for _, _, _, m in BAD])
def test_bad_file(text: str, line: int, column: int, message: str) -> None:
    with pytest.raises(terraingrid.GridError) as error:
        terraingrid.parse_terrain_grid(text.encode())
    assert (error.value.line, error.value.column) == (line, column)
    assert message in error.value.message


def test_not_utf8() -> None:
    with pytest.raises(terraingrid.GridError) as error:
        terraingrid.parse_terrain_grid(HEAD.encode() + b"1 2\n\xff 4\n")
    assert (error.value.line, error.value.column) == (7, 1)
