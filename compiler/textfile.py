"""Reading the small text files a .world file names (wind grids, surface sections): words by line and
column, comments after '#', numbers checked to be finite. Pure: parsed from bytes the parse stage read.
"""

from __future__ import annotations

import math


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
    found: list[tuple[int, list[tuple[int, str]]]] = []
    for number, line in enumerate(text.split("\n"), start=1):
        body = line.split("#", 1)[0]
        words, column = [], 0
        for word in body.split():
            column = body.index(word, column)
            words.append((column + 1, word))
            column += len(word)
        if words:
            found.append((number, words))
    return found


def number(line: int, column: int, word: str, convert=float):
    """`word` as a finite float (or an int with `convert=int`), or a FileError at its position."""
    try:
        value = convert(word)
    except ValueError:
        kind = "a whole number" if convert is int else "a number"
        raise FileError(line, column, f"'{word}' is not {kind}") from None
    if convert is float and not math.isfinite(value):
        raise FileError(line, column, f"'{word}' is not a finite number")
    return value
