"""Diagnostics shared by every stage: source spans, located errors and their GCC-style rendering.

Stages never print or exit; they add `Diagnostic`s to a `Sink`. The command line renders them, sorted by
position, in the form editors jump to:

    examples/bad.world:12:17: error[E204]: unknown frame 'TankerBdy' (pose parent of 'HoseExit')
       12 |     parent TankerBdy
          |            ^~~~~~~~~
    note: did you mean 'TankerBody'? (declared at examples/bad.world:7:7)
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field

from .values import value


@dataclass(frozen=True)
class Source:
    """The text of one input file and the path the user gave for it."""

    path: str
    text: str

    def line(self, number: int) -> str:
        lines = self.text.split("\n")
        if 1 <= number <= len(lines):
            return lines[number - 1].rstrip("\r")
        return ""


@value
class Span:
    """A 1-based line and column and a length in characters (at least 1 for the caret)."""

    line: int
    column: int
    length: int = 1

    def key(self) -> tuple[int, int]:
        return (self.line, self.column)


@dataclass(frozen=True)
class Note:
    message: str
    span: Span | None = None
    where: str = "declared at"  # how the span is introduced: '(declared at FILE:L:C)'



@dataclass(frozen=True)
class Diagnostic:
    code: str  # E1xx syntax, E2xx names, E3xx frames and units, E4xx queries, W5xx warnings
    message: str
    span: Span
    notes: tuple[Note, ...] = ()

    @property
    def is_error(self) -> bool:
        return self.code.startswith("E")


@dataclass
class Sink:
    """Collects diagnostics of one source file; `errors` tells whether the pipeline must stop."""

    source: Source
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def error(self, code: str, message: str, span: Span, *notes: Note) -> None:
        self.diagnostics.append(Diagnostic(code, message, span, tuple(notes)))

    def warning(self, code: str, message: str, span: Span, *notes: Note) -> None:
        self.diagnostics.append(Diagnostic(code, message, span, tuple(notes)))

    @property
    def errors(self) -> bool:
        return any(d.is_error for d in self.diagnostics)

    def sorted(self) -> list[Diagnostic]:
        return sorted(self.diagnostics, key=lambda d: (d.span.key(), d.code))


def suggest(name: str, candidates: list[str]) -> str | None:
    """The closest candidate to a misspelt name, if one is close enough to be a likely typo."""
    matches = difflib.get_close_matches(name, candidates, n=1, cutoff=0.6)
    if not matches:
        lowered = {c.lower(): c for c in candidates}
        return lowered.get(name.lower())
    return matches[0]


# Messages quote the user's text ('TankerBdy', '1e999', "grid.txt"): a megabyte name or number is shown by
# its first SHOWN characters. A quote opens after a non-word character and closes before one, so the
# apostrophes of "the world's" delimit nothing. The user's names, numbers and units hold no space; the
# quoted syntax of our own hints does ('position cartesian (x, y, z) m', at most about 100 characters), so
# a quote with a space in it is cut only beyond LONG_PHRASE (a file name of many words).
SHOWN = 80  # above the longest name the headers reserve (58 characters), so that one reads whole
LONG_PHRASE = 200
_QUOTED = re.compile(r"(?<!\w)'([^'\n]+)'(?!\w)")


def shorten(message: str) -> str:
    """`message` with each long quoted text cut to its first SHOWN characters and '...'."""
    def cut(match: re.Match) -> str:
        text = match.group(1)
        limit = LONG_PHRASE if any(c.isspace() for c in text) else SHOWN
        return match.group() if len(text) <= limit else f"'{text[:SHOWN]}...'"
    return _QUOTED.sub(cut, message)


def render(diagnostic: Diagnostic, source: Source) -> str:
    """One diagnostic in the GCC form with the source line, a caret span and its notes; long quoted
    texts are shortened (`shorten`)."""
    kind = "error" if diagnostic.is_error else "warning"
    span = diagnostic.span
    out = [f"{source.path}:{span.line}:{span.column}: {kind}[{diagnostic.code}]: {shorten(diagnostic.message)}"]
    text = source.line(span.line)
    # A binary or minified line would only bury the message; show readable lines of sane length.
    if text and len(text) <= 240 and all(c.isprintable() or c == "\t" for c in text) and "\ufffd" not in text:
        printable = text.encode("ascii", "replace").decode("ascii")
        gutter = f"{span.line:5d} | "
        out.append(gutter + printable)
        width = max(1, min(span.length, len(printable) - span.column + 1))
        out.append(" " * (len(gutter) - 2) + "| " + " " * (span.column - 1) + "^" + "~" * (width - 1))
    for note in diagnostic.notes:
        where = f" ({note.where} {source.path}:{note.span.line}:{note.span.column})" if note.span else ""
        out.append(f"note: {shorten(note.message)}{where}")
    return "\n".join(out)


# Exit codes of the command line: 0 success; 1 an error in the user's files (a .world file or a CSV of
# inputs); 2 bad command-line usage; 3 the environment failed (no C++ compiler, no graphviz); 70 an
# internal error of worldc itself (a bug: please report it with the input that caused it).
EXIT_OK, EXIT_USER, EXIT_USAGE, EXIT_ENVIRONMENT, EXIT_INTERNAL = 0, 1, 2, 3, 70


class UserError(Exception):
    """A mistake in the user's input that has no place in a .world file (e.g. a CSV column)."""


class EnvironmentFailure(Exception):
    """A tool worldc needs is missing or failed."""
