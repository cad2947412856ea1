"""The text format of a lifting surface's sections, parsed from the bytes the parse stage read. Pure.

    # comment lines start with '#'
    worldc-sections 1
    units m deg             # the length unit of x, y, z and chord, and the angle unit of twist
    X Y Z CHORD TWIST       # one line per section, from one tip to the other

The points lie on the line the surface's `reference` names (quarter_chord or leading_edge), in the
coordinates of the aero element. Numbers have the ASCII syntax of `textfile.NUMBER` and are at most
MAX_VALUE in magnitude. Errors name the line and column of the file.
"""

from __future__ import annotations

from . import textfile
from ..kinds.units import UNITS

SectionError = textfile.FileError
MAX_SECTIONS = 10_000
# In the file's units. The lifting line multiplies lengths (areas, cross products, squared distances):
# values near the largest double overflow; 1e6 (1000 km in metres) is beyond any wing.
MAX_VALUE = 1e6


def parse_sections(data: bytes) -> list[tuple[int, tuple[float, float, float, float, float]]]:
    """(line, (x, y, z, chord, twist)) in metres and radians for each section line of a file."""
    rows = textfile.rows(data)
    if not rows or [w for _, w in rows[0][1]] != ["worldc-sections", "1"]:
        raise SectionError(rows[0][0] if rows else 1, 1, "the first line must be 'worldc-sections 1'")
    if len(rows) < 2 or rows[1][1][0][1] != "units":
        raise SectionError(rows[1][0] if len(rows) > 1 else rows[0][0], 1, "expected the line 'units LENGTH ANGLE' here, e.g. 'units m deg'")
    number, words = rows[1]
    if len(words) != 3:
        raise SectionError(number, words[0][0], f"'units' takes a length unit and an angle unit, found {len(words) - 1} words")
    factors = []
    for (column, word), kind in zip(words[1:], ("length", "angle")):
        if word not in UNITS[kind]:
            raise SectionError(number, column, f"'{word}' is not a unit of {kind}: " + ", ".join(UNITS[kind]))
        factors.append(UNITS[kind][word])
    length, angle = factors
    body = rows[2:]
    if len(body) > MAX_SECTIONS:
        raise SectionError(body[MAX_SECTIONS][0], 1, f"more than {MAX_SECTIONS} sections")
    sections = []
    for number, words in body:
        if len(words) != 5:
            raise SectionError(number, words[0][0], f"a section line holds 5 numbers (x y z chord twist), found {len(words)}")
        x, y, z, chord, twist = (textfile.number(number, column, word, float, MAX_VALUE) for column, word in words)
        sections.append((number, (x * length, y * length, z * length, chord * length, twist * angle)))
    return sections
