"""Reading the small text files a .world file names (wind grids, surface sections): words by line and
column, comments after '#', numbers checked to be finite. Pure: parsed from bytes the parse stage read.

Words are separated by ASCII spaces and tabs. A number is ASCII, the syntax of numbers in .world files
(dsl/world.lark's SIGNED_NUMBER): an optional sign, digits with an optional fraction (or a fraction
alone), an optional exponent. Python's own int() and float() also take '1_0', 'inf', 'nan' and the digits
of other scripts ('٢', '１'); these are refused here.
"""

from __future__ import annotations

import math
import re

NUMBER = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?")
WHOLE = re.compile(r"[+-]?[0-9]+")
MAX_WHOLE_DIGITS = 18
_WORD = re.compile(r"[^ \t\r\f\v]+")  # words are separated by ASCII white space only


class FileError(Exception):
    """A problem at a line and column of a named file (reported by resolve as file:line:col)."""

    def __init__(self, line: int, column: int, message: str) -> None:
        super().__init__(f"{line}:{column}: {message}")
        self.line, self.column, self.message = line, column, message


def rows(data: bytes) -> list[tuple[int, list[tuple[int, str]]]]:
    """The non-empty lines of a file: (line number, [(column, word), ...]), comments removed."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data[: error.start].count(b"\n") + 1
        raise FileError(line, 1, "not UTF-8 text") from None
    text = text[1:] if text.startswith("\ufeff") else text  # a byte-order mark, as in .world files
    found: list[tuple[int, list[tuple[int, str]]]] = []
    for number, line in enumerate(text.split("\n"), start=1):
        body = line.split("#", 1)[0]
        words = [(match.start() + 1, match.group()) for match in _WORD.finditer(body)]
        if words:
            found.append((number, words))
    return found


def number(line: int, column: int, word: str, convert=float, limit: float | None = None, unit: str = ""):
    """`word` as a finite float (or an int with `convert=int`) of magnitude at most `limit` (in `unit`),
    or a FileError at its position."""
    whole = convert is int
    shown = word if len(word) <= 40 else word[:40] + "..."  # a megabyte word is not echoed whole
    if not (WHOLE if whole else NUMBER).fullmatch(word):
        raise FileError(line, column, f"'{shown}' is not {'a whole number' if whole else 'a number'} (ASCII digits, e.g. {'12' if whole else '-1.5e3'})")
    # int() refuses more than 4,300 digits (a ValueError); no whole number of these files needs 19.
    if whole and len(word.lstrip("+-")) > MAX_WHOLE_DIGITS:
        raise FileError(line, column, f"'{shown}' is too large: at most {MAX_WHOLE_DIGITS} digits")
    value = convert(word)
    if not whole and not math.isfinite(value):
        raise FileError(line, column, f"'{shown}' is too large for a double")
    if limit is not None and abs(value) > limit:
        raise FileError(line, column, f"'{shown}' is too large: at most {limit:g}{' ' + unit if unit else ''} in magnitude")
    return value
