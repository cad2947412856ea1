"""Emit helper: generated C++ text wrapped to at most 100 columns, as a person would wrap it.

Input: the text of one rendered .hpp/.cpp; output: the same text where every line longer than the width
is rewritten. Only whitespace changes (and a trailing `// comment` may move above its code), so the
tokens stay in the same order and the C++ means the same. Lines that fit are left byte for byte.

Rules (house style: 4-space indent, Google/Eigen-like):
- A too-long argument list `f(a, b, c)` (or braced list `{a, b}`) is broken after its commas, filling
  each line with as many arguments as fit (fill, not one per line). The continuation lines align one
  column after the opening bracket, unless a break right after the bracket, indented 8 more than the
  line holding it, takes fewer lines (or as many, when an argument would not fit whole at the aligned
  column). An argument still too long is wrapped in turn. Of several lists on a line, the one giving
  the fewest lines wins; ties go to the first.
- A line with top-level commas (a constructor's `: a(x), b(y)` list) breaks at those commas first.
- Binary operators (spaced ` + `, ` * `, ` == `...) are an alternative: break before the operator of the
  lowest precedence, or after an assignment (` = `, ` += `), whichever gives fewer lines.
- Template `<...>` and index `[...]` lists break after a comma, aligned after `<` (or, when there is no
  room, right after `<` like a call), only when nothing else fits; then any top-level space (a long
  return type, then the name indented 8 more).
- `::`, `->`, `<<`, literals and comments are single tokens: never split.
- A trailing comment moves above its code at the same indentation; comment-only lines wrap at words.
- Preprocessor lines (and their `\\` continuations) and lines inside `/* */` stay as they are.
The only lines left longer than the width: preprocessor lines, a comment line holding one word longer
than the width (a long path in the banner), and code where a token longer than the width, with what is
glued to it (`name(`, `name;`), cannot be broken.
"""

from __future__ import annotations

import functools
import re

Token = tuple[str, str]  # (the whitespace before it, its text)

_TOKEN = re.compile(r"""(\s*)("(?:\\.|[^"\\])*"|'(?:\\.|[^'\\])*'|/\*.*?\*/|//.*|[A-Za-z_]\w*"""
                    r"""|\.?\d(?:[eE][+-]|[\w.])*|<<=|>>=|::|->|<<|>>|<=|>=|==|!=|&&|\|\||\+\+|--"""
                    r"""|[-+*/%&|^]=|\S)""")
_CLOSE = {")": "(", "]": "[", "}": "{", ">": "<"}
# Binary operators from the lowest precedence to the highest; the first group is assignment.
_LEVELS = (("=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="), ("||",), ("&&",),
           ("|",), ("^",), ("&",), ("==", "!="), ("<", ">", "<=", ">="), ("<<", ">>"), ("+", "-"),
           ("*", "/", "%"))
_MORE = 8  # indentation of a continuation line after a bracket: twice the 4-space indent


def wrap_cpp(text: str, width: int = 100) -> str:
    """`text` with every line longer than `width` wrapped; deterministic and idempotent."""
    out, macro, block = [], False, False
    for line in text.split("\n"):
        preprocessor = macro or line.lstrip().startswith("#")
        macro = preprocessor and line.endswith("\\")
        inside = block
        block = _ends_in_block_comment(line, block)
        if len(line) <= width or preprocessor or inside or block:
            out.append(line)
        else:
            _lay.cache_clear()
            out.extend(_wrap_stable(line, width))
    return "\n".join(out)


def _wrap_stable(line: str, width: int) -> list[str]:
    """The line wrapped, then any piece still too long wrapped again on its own until nothing changes,
    so that wrapping the output again changes nothing. It ends: each piece holds fewer tokens."""
    pieces = _wrap_line(line, width)
    if pieces == [line]:
        return pieces
    return [out for piece in pieces for out in (_wrap_stable(piece, width) if len(piece) > width else [piece])]


def _ends_in_block_comment(line: str, block: bool) -> bool:
    """Whether a `/*` is still open at the end of the line (one inside a literal or after `//` is not)."""
    if block:
        if "*/" not in line:
            return True
        line = line[line.index("*/") + 2:]
    rest = re.sub(r"""("(?:\\.|[^"\\])*"|'(?:\\.|[^'\\])*'|/\*.*?\*/)""", " ", line)
    return "/*" in rest.split("//")[0]


def _tokens(code: str) -> list[Token]:
    tokens = [(m.group(1), m.group(2)) for m in _TOKEN.finditer(code)]
    for (_, text), (space, after) in zip(tokens, tokens[1:] + [(" ", "")]):
        if text in ('"', "'") or (text, space, after) == ("/", "", "*"):
            return []  # an unterminated literal or comment: nothing is safe to move
    return tokens


def _wrap_line(line: str, width: int) -> list[str]:
    indent = line[:len(line) - len(line.lstrip())]
    tokens = _tokens(line)
    if not tokens or (len(tokens) == 1 and not tokens[0][1].startswith("//")):
        return [line]
    lines = []
    if tokens[-1][1].startswith("//"):  # a comment, alone or after code: wrapped at words above the code
        comment = tokens.pop()[1]
        marker = re.match(r"//[/!]?", comment).group(0)
        if re.search(r"(\\|\?\?/)(\s|$)", comment):
            return [line]  # a backslash at the end of a comment line would join the next line to it
        lines = _words(comment[len(marker):].split(), indent + marker, width)
        if not tokens:
            return lines
    layout = _lay(tuple(tokens), len(indent), len(indent), width, True)
    return lines + [indent + layout[0], *layout[1:]]


def _words(words: list[str], prefix: str, width: int) -> list[str]:
    """Comment lines `prefix word word...`, as many words as fit; a word too long stays whole."""
    lines, current = [], prefix
    for word in words:
        if current != prefix and len(current) + 1 + len(word) > width:
            lines.append(current)
            current = prefix
        current += " " + word
    return lines + [current]


def _flat(tokens) -> str:
    return tokens[0][1] + "".join(space + text for space, text in tokens[1:])


def _pairs(tokens) -> dict[int, int]:
    """Matching brackets: opening index -> closing index. `<` opens a template list only when glued to a
    name (`Position<`), and is forgotten (a comparison) if a bracket closes before its `>`."""
    pairs, stack = {}, []
    for i, (space, text) in enumerate(tokens):
        if text in "([{" or (text == "<" and not space and i and re.match(r"[A-Za-z_]", tokens[i - 1][1])):
            stack.append(i)
        elif text in _CLOSE:
            while stack and tokens[stack[-1]][1] == "<" and text != ">":
                stack.pop()
            if stack and tokens[stack[-1]][1] == _CLOSE[text]:
                pairs[stack.pop()] = i
    return pairs


def _top(tokens) -> list[int]:
    """Indices of the tokens outside every bracket pair (the pairs' own brackets included)."""
    pairs, top, i = _pairs(tokens), [], 0
    while i < len(tokens):
        top.append(i)
        i = pairs[i] + 1 if i in pairs else i + 1
    return top


def _split_commas(tokens) -> list[tuple]:
    """The tokens cut after each top-level comma (an empty last piece is dropped)."""
    pieces, start = [], 0
    for i in _top(tokens):
        if tokens[i][1] == ",":
            pieces.append(tokens[start:i + 1])
            start = i + 1
    return pieces + ([tokens[start:]] if start < len(tokens) else [])


def _score(layout, col: int, width: int) -> tuple[int, int]:
    """Columns beyond the width in total, then the number of lines: lower is better."""
    widths = [col + len(layout[0])] + [len(line) for line in layout[1:]]
    return sum(max(0, w - width) for w in widths), len(layout)


@functools.lru_cache(maxsize=None)  # emptied before each line: the layouts of its parts are shared
def _lay(tokens: tuple, col: int, indent: int, width: int, statement: bool = False) -> tuple[str, ...]:
    """The tokens laid out from column `col` on a line indented by `indent`: the first line's text
    (without its indentation), then whole continuation lines. `statement`: they start a statement."""
    flat = _flat(tokens)
    if col + len(flat) <= width:
        return (flat,)
    pieces = _split_commas(tokens)
    if len(pieces) > 1:  # a list at the top (`: a(x), b(y)`): break at its commas, after a leading ':'
        head = ""
        if tokens[0][1] == ":" and len(pieces[0]) > 1:
            head, pieces[0] = ":" + tokens[1][0], pieces[0][1:]
        filled = _fill(pieces, col + len(head), width)
        return (head + filled[0],) + filled[1:]
    options, last_resort = [], []
    top = _top(tokens)
    pairs = _pairs(tokens)
    for i in top:
        if i in pairs and pairs[i] > i + 1:
            (options if tokens[i][1] in "({" else last_resort).append(_break_list(tokens, i, pairs[i], col, indent, width))
    for level in _LEVELS:
        cuts = [i for i in top if 0 < i < len(tokens) - 1 and tokens[i][1] in level and tokens[i][0] and tokens[i + 1][0]]
        if cuts:
            options.append(_break_operators(tokens, cuts, level is _LEVELS[0], col, indent, width, statement))

    def score(layout):
        return _score(layout, col, width)
    best = min(options, key=score, default=(flat,))
    if score(best)[0]:  # only when nothing else fits: templates, indices, any space (after a return type)
        gaps = [i for i in top if i and tokens[i][0]]
        if gaps:
            words = [tokens[a:b] for a, b in zip([0] + gaps, gaps + [len(tokens)])]
            last_resort.append(_fill(words, indent + _MORE if statement else col, width, first_col=col))
        best = min([best, *last_resort, (flat,)], key=score)  # unchanged if nothing helps
    return best


def _break_list(tokens, i: int, j: int, col: int, indent: int, width: int) -> tuple[str, ...]:
    """The bracket list tokens[i]..tokens[j] broken after its commas; the last item carries the rest."""
    head = _flat(tokens[:i + 1])
    items = _split_commas(tokens[i + 1:j])
    items[-1] = items[-1] + tokens[j:]
    after = col + len(head)
    filled = _fill(items, after, width)
    aligned = (head + filled[0],) + filled[1:]
    more = indent + _MORE
    filled = _fill(items, more, width)
    broken = (head, " " * more + filled[0]) + filled[1:]
    # Aligned wins a tie only when no argument had to be split (a break at the bracket reads better),
    # and always for a template list (a type is read as one piece: break it after `<` only if needed).
    fits = tokens[i][1] == "<" or all(after + len(_flat(item)) <= width for item in items)
    return min((aligned, broken) if fits else (broken, aligned), key=lambda layout: _score(layout, col, width))


def _break_operators(tokens, cuts: list[int], assignment: bool, col: int, indent: int, width: int,
                     statement: bool) -> tuple[str, ...]:
    """Broken after an assignment (the right side indented 8 more), or before each operator of one level,
    the operands aligned with the first (indented 8 more in a statement, not to look like the next one)."""
    if assignment:
        more = indent + _MORE
        rest = _lay(tokens[cuts[0] + 1:], more, more, width)
        return (_flat(tokens[:cuts[0] + 1]), " " * more + rest[0]) + rest[1:]
    items = [tokens[a:b] for a, b in zip([0] + cuts, cuts + [len(tokens)])]
    return _fill(items, indent + _MORE if statement else col, width, first_col=col)


def _fill(items, col: int, width: int, first_col: int | None = None) -> tuple[str, ...]:
    """Items left to right, as many on a line as fit, continuation lines starting at `col`; an item too
    long for a line of its own is laid out in turn. The first line starts at `first_col` (default `col`)."""
    lines, current, at = [], None, col if first_col is None else first_col

    def push(text: str) -> None:  # the first line is relative to first_col, the others are whole lines
        lines.append(text if not lines else " " * col + text)

    for item in items:
        text = _flat(item)
        if current is not None and at + len(current) + len(item[0][0]) + len(text) <= width:
            current += item[0][0] + text
            continue
        if current is not None:
            push(current)
            at = col
        if at + len(text) <= width or len(item) == 1:
            current = text
        else:
            sub = _lay(tuple(item), at, at, width)
            push(sub[0])
            lines.extend(sub[1:])
            current, at = None, col
    if current is not None:
        push(current)
    return tuple(lines)
