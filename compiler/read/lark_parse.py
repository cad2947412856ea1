"""The reference parser: Lark (LALR, with an indenter for the property blocks) on dsl/world.lark, and the
wording of its failures as E1xx diagnostics for people: what was expected, what was found, where.

parse.py calls it for a file that quick_parse gave up on, which is every file with a syntax error.
"""

from __future__ import annotations

import functools
from pathlib import Path

import lark
from lark.indenter import DedentError, Indenter

from . import syntax
from .quick_parse import TAB_LENGTH
from ..diagnostics import Sink, Source, Span

GRAMMAR = Path(__file__).resolve().parents[2] / "dsl" / "world.lark"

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
    tab_len = TAB_LENGTH


@functools.lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    return lark.Lark(
        GRAMMAR.read_text(encoding="utf-8"),
        parser="lalr",
        postlex=_WorldIndenter(),
        maybe_placeholders=False,
    )


def parse(text: str, source: Source, sink: Sink) -> tuple[syntax.Declaration, ...] | None:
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
