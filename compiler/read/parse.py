"""Stage 1, parse: the bytes of a .world file to a syntax tree (`syntax.File`), or located syntax errors.

The only stage that reads a file. The grammar is dsl/world.lark (Lark, LALR, with an indenter for the
property blocks). A file that parses is read by quick_parse, the same grammar without Lark's cost; Lark
reads the rest, and its failures become E1xx diagnostics worded for people: what was expected, what
was found, where.
"""

from __future__ import annotations

import functools
import os
import stat
from pathlib import Path

import lark
from lark.indenter import DedentError, Indenter

from . import syntax
from .quick_parse import quick_parse
from ..diagnostics import Sink, Source, Span

GRAMMAR = Path(__file__).resolve().parents[2] / "dsl" / "world.lark"

# Larger files are refused before parsing: a scenario is text written by people, and this bounds time and memory.
MAX_BYTES = 64 * 1024 * 1024
# The property of each declaration kind that names a file to read.
FILE_PROPERTIES = {"wind": "file", "surface": "geometry"}

TOKEN_NAMES = {
    "WORD": "a name",
    "SIGNED_NUMBER": "a number",
    "STRING": "a quoted file name",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "COLON": "':'",
    "EQUAL": "'='",
    "_NL": "the end of the line",
    "_INDENT": "an indented property line",
    "_DEDENT": "the end of the block",
    "$END": "the end of the file",
}


class _WorldIndenter(Indenter):
    NL_type = "_NL"
    OPEN_PAREN_types = ["LPAR"]
    CLOSE_PAREN_types = ["RPAR"]
    INDENT_type = "_INDENT"
    DEDENT_type = "_DEDENT"
    tab_len = 8


@functools.lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    return lark.Lark(
        GRAMMAR.read_text(encoding="utf-8"),
        parser="lalr",
        postlex=_WorldIndenter(),
        maybe_placeholders=False,
    )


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
        declarations = _parse_with_lark(text, source, sink)
        if declarations is None:
            return None
    if not declarations:
        sink.error("E106", "the file declares nothing: a .world file starts with 'world NAME'", Span(1, 1))
        return None
    return syntax.File(declarations, _attachments(source, declarations))


def _parse_with_lark(text: str, source: Source, sink: Sink) -> tuple[syntax.Declaration, ...] | None:
    """The reference parse, which words every syntax error (added to `sink`, and None returned)."""
    try:
        tree = _parser().parse(text)
    except DedentError as error:
        line = _line_of_dedent(source, error)
        sink.error("E104", "this line's indentation matches no enclosing block", Span(line, 1, _indent_width(source, line) or 1))
        return None
    except lark.exceptions.UnexpectedCharacters as error:
        sink.error("E101", f"unexpected character {_show_char(error.char)}", Span(error.line, error.column))
        return None
    except lark.exceptions.UnexpectedToken as error:
        _report_unexpected_token(error, source, sink)
        return None
    except lark.exceptions.UnexpectedEOF as error:
        last = source.text.rstrip("\n").count("\n") + 1
        sink.error("E103", f"the file ends early: expected {_expected(error.expected)}", Span(last, 1))
        return None
    return tuple(_declaration(child) for child in tree.children)


def _attachments(source: Source, declarations) -> dict[str, bytes | str]:
    """Read the files that declarations name, relative to the .world file: wind grids (`file "grid.txt"`)
    and surface sections (`geometry "wing.sections"`)."""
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


def _report_unexpected_token(error: lark.exceptions.UnexpectedToken, source: Source, sink: Sink) -> None:
    token = error.token
    expected = set(error.expected) - {"COMMENT"}
    if token.type == "_INDENT":
        line = token.end_line or token.line or 1
        sink.error("E104", "unexpected indentation: only the property lines of a declaration are indented", Span(line, 1, _indent_width(source, line) or 1))
        return
    if token.type in ("$END", "_DEDENT") or (token.type == "_NL" and not str(token.value).strip("\n\r \t") and token.line is None):
        opened = _unclosed_parenthesis(source)
        if opened is not None:
            sink.error("E103", "this '(' is never closed", opened)
            return
        last = source.text.rstrip("\n").count("\n") + 1
        sink.error("E103", f"the file ends early: expected {_expected(expected)}", Span(last, 1))
        return
    line, column = token.line or 1, token.column or 1
    if token.type == "_NL":
        # A newline token starts at the end of the line it closes.
        found = "the end of the line"
        length = 1
    else:
        found = f"'{token.value}'"
        length = max(1, len(str(token.value)))
    sink.error("E102", f"expected {_expected(expected)}, found {found}", Span(line, column, length))


def _unclosed_parenthesis(source: Source) -> Span | None:
    """The last '(' that no ')' closes, ignoring comments."""
    stack: list[Span] = []
    for number, line in enumerate(source.text.split("\n"), start=1):
        for column, char in enumerate(line.split("#", 1)[0], start=1):
            if char == "(":
                stack.append(Span(number, column))
            elif char == ")" and stack:
                stack.pop()
    return stack[-1] if stack else None


def _expected(names) -> str:
    words = sorted({TOKEN_NAMES.get(name, f"'{name}'") for name in names})
    if not words:
        return "nothing more"
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + " or " + words[-1]


def _show_char(char: str) -> str:
    if char.isprintable() and char.isascii():
        return f"'{char}'"
    return f"U+{ord(char):04X}"


def _indent_width(source: Source, line: int) -> int:
    text = source.line(line)
    return len(text) - len(text.lstrip(" "))


def _line_of_dedent(source: Source, error: DedentError) -> int:
    """DedentError carries no position: find the first line whose indentation is not on the block stack."""
    stack = [0]
    for number, text in enumerate(source.text.split("\n"), start=1):
        if not text.strip() or text.lstrip().startswith("#"):
            continue
        indent = len(text) - len(text.lstrip(" "))
        if indent > stack[-1]:
            stack.append(indent)
            continue
        while indent < stack[-1]:
            stack.pop()
        if indent != stack[-1]:
            return number
    return 1


def _span(token: lark.Token) -> Span:
    return Span(token.line, token.column, max(1, len(token.value)))


def _word(token: lark.Token) -> syntax.Word:
    return syntax.Word(str(token), _span(token))


def _number(token: lark.Token) -> syntax.Number:
    return syntax.Number(float(token), str(token), _span(token))


def _arg(node) -> syntax.Arg:
    if node.data == "word":
        return _word(node.children[0])
    if node.data == "number":
        return _number(node.children[0])
    if node.data == "string":
        return syntax.String(str(node.children[0])[1:-1], _span(node.children[0]))
    opening, *children = node.children
    elements = []
    for element in children:
        number = _number(element.children[0])
        unit = _word(element.children[1]) if len(element.children) > 1 else None
        end = unit.span if unit is not None else number.span
        length = end.column + end.length - number.span.column if end.line == number.span.line else number.span.length
        elements.append(syntax.Element(number, unit, Span(number.span.line, number.span.column, length)))
    return syntax.Tuple(tuple(elements), _span(opening))


def _declaration(node: lark.Tree) -> syntax.Declaration:
    kind, name, *rest = node.children
    parent = None
    definition = None
    properties: list[syntax.Property] = []
    for child in rest:
        if child.data == "parent":
            parent = _word(child.children[0])
        elif child.data == "definition":
            definition = tuple(_arg(arg) for arg in child.children)
        elif child.data == "body":
            for prop in child.children:
                pname, *args = prop.children
                properties.append(syntax.Property(_word(pname), tuple(_arg(a) for a in args), _span(pname)))
    return syntax.Declaration(_word(kind), _word(name), parent, definition, tuple(properties), _span(kind))
