"""Stage 1, parse: the bytes of a .world file to a syntax tree (`syntax.File`), or located syntax errors.

The only stage that reads a file. The grammar is dsl/world.lark. A file that parses is read by
quick_parse, the same grammar without Lark's cost; lark_parse (Lark, the reference) reads the rest and
words its failures as E1xx diagnostics for people: what was expected, what was found, where.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from . import syntax
from .quick_parse import quick_parse
from ..diagnostics import Sink, Source, Span

# Larger files are refused before parsing: a scenario is text written by people, and this bounds time and memory.
MAX_BYTES = 64 * 1024 * 1024
# The property of each declaration kind that names a file to read.
FILE_PROPERTIES = {"wind": "file", "surface": "geometry", "wind_model": "header", "terrain": "file"}

_NOT_REGULAR = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
                (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def read_file(path: Path | str, limit: int | None = None) -> bytes | str:
    """The bytes of a regular file of at most `limit` bytes (MAX_BYTES by default), or why not, as the end
    of a sentence ("it is a directory, ..."). Never reads more than limit + 1 bytes, and opens without
    blocking, so that /dev/zero, a FIFO or a file that grows is refused rather than read without end."""
    limit = MAX_BYTES if limit is None else limit
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as error:
        return error.strerror or str(error)
    handle = None
    try:
        status = os.fstat(fd)
        if not stat.S_ISREG(status.st_mode):
            kind = next((name for test, name in _NOT_REGULAR if test(status.st_mode)), "something else")
            return f"it is {kind}, not a regular file"
        if status.st_size > limit:
            return f"it is {status.st_size} bytes; at most {limit} are allowed"
        handle = os.fdopen(fd, "rb")
        data = handle.read(limit + 1)  # the file may have grown since fstat
    except OSError as error:
        return error.strerror or str(error)
    finally:
        if handle is not None:
            handle.close()
        else:
            os.close(fd)
    return data if len(data) <= limit else f"it has more than {limit} bytes; at most {limit} are allowed"


def read_source(path: str, sink_for) -> tuple[Source | None, list[str]]:
    """Read a file as UTF-8 text. Returns the source, or None and plain messages when it cannot be read."""
    data = read_file(path)
    if isinstance(data, str):
        return None, [f"{path}: error: cannot read the .world file: {data}"]
    return decode_source(path, data), []


def decode_source(path: str, data: bytes) -> Source:
    """The text of a file; undecodable bytes are kept as U+FFFD so that parse_source can point at them.
    A leading byte-order mark (which editors on Windows write) is not text: columns count from after it."""
    text = data.decode("utf-8", errors="replace").replace("\r\n", "\n")
    return Source(path, text[1:] if text.startswith("\ufeff") else text)


def parse_source(source: Source, sink: Sink) -> syntax.File | None:
    """Parse one source; on failure add E1xx diagnostics to `sink` and return None."""
    if not _prechecks(source, sink):
        return None
    text = source.text + "\n"
    declarations = quick_parse(text)
    if declarations is None:
        from . import lark_parse  # imported only here: Lark takes 40 ms to import

        declarations = lark_parse.parse(text, source, sink)
        if declarations is None:
            return None
    if not declarations:
        sink.error("E106", "the file declares nothing: a .world file starts with 'world NAME'", Span(1, 1))
        return None
    return syntax.File(declarations, _attachments(source, declarations))


def _attachments(source: Source, declarations) -> dict[str, bytes | str]:
    """Read the files that declarations name, relative to the .world file: wind grids (`file "grid.txt"`),
    surface sections (`geometry "wing.sections"`) and the headers of wind models (`header "burst.hpp"`)."""
    folder = Path(source.path).parent
    found: dict[str, bytes | str] = {}
    for decl in declarations:
        key = FILE_PROPERTIES.get(decl.kind.text)
        if key is None:
            continue
        for prop in decl.properties:
            for arg in prop.args:
                if prop.name.text == key and isinstance(arg, syntax.String) and arg.text not in found:
                    found[arg.text] = read_file(folder / arg.text)
    return found


def _prechecks(source: Source, sink: Sink) -> bool:
    ok = True
    if not source.text.strip():
        sink.error("E106", "the file is empty: a .world file starts with 'world NAME'", Span(1, 1))
        return False
    for number, line in enumerate(source.text.split("\n"), start=1):
        bad = line.find("\ufffd")
        if bad >= 0:
            sink.error("E100", "this is not UTF-8 text (is it a binary file?)", Span(number, bad + 1))
            return False
        if "\x00" in line:
            sink.error("E100", "this is not text: it contains a NUL byte", Span(number, line.index("\x00") + 1))
            return False
        indent = len(line) - len(line.lstrip(" \t"))
        words = line.split()
        if indent and words and words[0] in syntax.DECLARATION_KEYWORDS:
            sink.error("E104", f"'{words[0]}' starts a declaration, at the start of a line; only property lines are indented", Span(number, indent + 1, len(words[0])))
            ok = False
        if "\t" in line[:indent] and line.strip() and not line.lstrip().startswith("#"):
            sink.error("E105", "a tab in the indentation: indent property lines with spaces", Span(number, line.index("\t") + 1))
            ok = False
    return ok
