"""C++ literals printed by the compiler read back as the same double."""

from __future__ import annotations

import math

from hypothesis import given
from hypothesis import strategies as st

from compiler import naming as cpp


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_double_round_trips_and_looks_like_a_double(value):
    text = cpp.double(value)
    assert float(text) == value and math.copysign(1, float(text)) == math.copysign(1, value)
    assert "." in text or "e" in text
    assert text.isascii() and " " not in text


def test_double_examples():
    assert cpp.double(1.0) == "1.0"
    assert cpp.double(0.1) == "0.1"
    assert cpp.double(1e-5) == "1.0e-5"
    assert cpp.double(6378137.0) == "6378137.0"
    assert cpp.double(math.pi / 180) == "0.017453292519943295"


def test_string_literal_escapes():
    assert cpp.string('a"b\\c') == '"a\\"b\\\\c"'
