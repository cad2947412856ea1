"""The parse of a well-formed file without Lark: the grammar of dsl/world.lark read directly.

Lark is the reference: it words every syntax error, and the grammar file is the language's definition.
But its LALR parser and indenter, written in Python, took 2.1 s of a 4 s build of the 10,000-frame
world. This reader takes the same tokens (its terminals are read from the grammar file) and the same
indentation rule, builds the syntax tree directly, and gives up (returns None) at the first thing the
grammar does not expect; parse.py then runs Lark (lark_parse.py), so an error is always reported by Lark.
tests/compiler/test_quick_parse.py checks that the two give the same tree, or both refuse.
"""

from __future__ import annotations

import re
from pathlib import Path

from . import syntax
from ..diagnostics import Span

TAB_LENGTH = 8  # the columns of a tab in an indentation (lark_parse's indenter takes it from here)


def _terminal(grammar: str, name: str) -> str:
    """A terminal's pattern in dsl/world.lark, its groups made non-capturing (findall returns only ours)."""
    found = re.search(rf"^{name}: /(.*)/$", grammar, re.MULTILINE)
    assert found, f"dsl/world.lark defines no terminal {name}"
    return re.sub(r"(?<!\\)\((?!\?)", "(?:", found.group(1).replace("\\/", "/"))


def _token_pattern(grammar: str) -> re.Pattern:
    """The spaces before a token (%ignore), then one group per terminal; none of them can start where
    another does, so the first to match is the one Lark's lexer would take."""
    return re.compile(
        r"([\t ]*)(?:"
        r"((?:\r?\n[\t ]*|#[^\n]*)+)"  # _NL: newlines and comments, ending with the next line's indent
        rf"|({_terminal(grammar, 'WORD')})"
        rf"|({_terminal(grammar, 'SIGNED_NUMBER')})"
        rf"|({_terminal(grammar, 'STRING')})"
        r"|([(),:=]))"
    )


_PATTERN = _token_pattern((Path(__file__).resolve().parents[2] / "dsl" / "world.lark").read_text(encoding="utf-8"))


def _tokens(text: str) -> list[tuple] | None:
    """(kind, text, line, column) for each token, with "indent" and "dedent" as the indenter makes them
    (a newline inside parentheses is not a token), or None where Lark would refuse the text."""
    tokens: list[tuple] = []
    append = tokens.append
    line, line_start, position, depth, levels = 1, 0, 0, 0, [0]
    # findall skips what matches nothing: then the lengths do not add up to the text's (checked last).
    for spaces, newline, word, number, string, punct in _PATTERN.findall(text):
        start = position + len(spaces)
        if word:
            append(("word", word, line, start - line_start + 1))
            position = start + len(word)
        elif newline:
            position = start + len(newline)
            last = newline.rfind("\n")
            if last < 0:
                return None
            if depth == 0:
                append(("nl", newline, line, start - line_start + 1))
                indent_text = newline[last + 1:]
                indent = indent_text.count(" ") + indent_text.count("\t") * TAB_LENGTH
                if indent > levels[-1]:
                    levels.append(indent)
                    append(("indent", indent_text, line, 0))
                else:
                    while indent < levels[-1]:
                        levels.pop()
                        append(("dedent", indent_text, line, 0))
                    if indent != levels[-1]:
                        return None
            line += newline.count("\n")
            line_start = start + last + 1
        elif number or string:
            kind, value = ("number", number) if number else ("string", string)
            append((kind, value, line, start - line_start + 1))
            position = start + len(value)
        else:
            if punct == "(":
                depth += 1
            elif punct == ")":
                if depth == 0:
                    return None
                depth -= 1
            append((punct, punct, line, start - line_start + 1))
            position = start + 1
    if position != len(text):
        return None
    tokens.extend(("dedent", "", line, 0) for _ in levels[1:])
    tokens.append(("end", "", line, 0))
    return tokens


def _word(token: tuple) -> syntax.Word:
    return syntax.Word(token[1], Span(token[2], token[3], len(token[1])))


def _number(token: tuple) -> syntax.Number:
    return syntax.Number(float(token[1]), token[1], Span(token[2], token[3], len(token[1])))


def _args(tokens: list[tuple], i: int, args: list) -> int | None:
    """Read `arg*` from tokens[i] into args; the index after them, or None on a malformed tuple."""
    while True:
        token = tokens[i]
        kind = token[0]
        if kind == "word":
            args.append(_word(token))
        elif kind == "number":
            args.append(_number(token))
        elif kind == "string":
            args.append(syntax.String(token[1][1:-1], Span(token[2], token[3], len(token[1]))))
        elif kind == "(":
            elements = []
            while True:
                i += 1
                if tokens[i][0] != "number":
                    return None
                number = _number(tokens[i])
                unit = None
                if tokens[i + 1][0] == "word":
                    i += 1
                    unit = _word(tokens[i])
                end = unit.span if unit is not None else number.span
                here = number.span
                length = end.column + end.length - here.column if end.line == here.line else here.length
                elements.append(syntax.Element(number, unit, Span(here.line, here.column, length)))
                i += 1
                if tokens[i][0] == ")":
                    break
                if tokens[i][0] != ",":
                    return None
            args.append(syntax.Tuple(tuple(elements), Span(token[2], token[3], 1)))
        else:
            return i
        i += 1


def quick_parse(text: str) -> tuple[syntax.Declaration, ...] | None:
    """The declarations of `text` (which ends with a newline), or None if Lark should have the last word."""
    tokens = _tokens(text)
    if tokens is None:
        return None
    declarations = []
    i = 1 if tokens[0][0] == "nl" else 0
    while tokens[i][0] != "end":
        kind_token, name_token = tokens[i], tokens[i + 1]
        if kind_token[0] != "word" or name_token[0] != "word":
            return None
        kind, name = _word(kind_token), _word(name_token)
        parent = definition = None
        i += 2
        if tokens[i][0] == ":":
            if tokens[i + 1][0] != "word":
                return None
            parent = _word(tokens[i + 1])
            i += 2
        elif tokens[i][0] == "=":
            args: list = []
            after = _args(tokens, i + 1, args)
            if after is None or not args:
                return None
            definition, i = tuple(args), after
        if tokens[i][0] != "nl":
            return None
        i += 1
        properties = []
        if tokens[i][0] == "indent":
            i += 1
            while tokens[i][0] == "word":
                args = []
                after = _args(tokens, i + 1, args)
                if after is None or tokens[after][0] != "nl":
                    return None
                name_span = Span(tokens[i][2], tokens[i][3], len(tokens[i][1]))
                properties.append(syntax.Property(syntax.Word(tokens[i][1], name_span), tuple(args), name_span))
                i = after + 1
            if not properties or tokens[i][0] != "dedent":
                return None
            i += 1
        declarations.append(syntax.Declaration(kind, name, parent, definition, tuple(properties), kind.span))
    return tuple(declarations)
