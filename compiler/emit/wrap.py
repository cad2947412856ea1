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
  the fewest lines wins; ties go to the first. Of the lists followed by an operator, only the last can
  be broken (`f(a) + g(b)` breaks before its `+`, `f(a, b) * s` inside its parentheses).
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
import itertools
import re

Token = tuple[str, str]  # (the whitespace before it, its text)
Layout = tuple[tuple[int, int, int], ...]  # lines, each (its column, its first token, the token after its last)
Piece = tuple[str, str, tuple[tuple[int, int], ...]]  # an output line: a prefix, then spans of the input joined by a separator

_TOKEN = re.compile(r"""(\s*)("(?:\\.|[^"\\])*"|'(?:\\.|[^'\\])*'|/\*.*?\*/|//.*|[A-Za-z_]\w*"""
                    r"""|\.?\d(?:[eE][+-]|[\w.])*|<<=|>>=|::|->|<<|>>|<=|>=|==|!=|&&|\|\||\+\+|--"""
                    r"""|[-+*/%&|^]=|\S)""")
_WORD = re.compile(r"\S+")
_LETTERS = "ABCDFGHIJKLMNOPQRSTUVWXYZabcdfghijklmnopqrstuvwxyz_"
_SHAPE = bytes.maketrans((_LETTERS + "0123456789").encode(), b"a" * len(_LETTERS) + b"0" * 10)
_CLOSE = {")": "(", "]": "[", "}": "{", ">": "<"}
_NAME_START = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_")
# Binary operators from the lowest precedence to the highest; the first group is assignment.
_LEVELS = (("=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="), ("||",), ("&&",),
           ("|",), ("^",), ("&",), ("==", "!="), ("<", ">", "<=", ">="), ("<<", ">>"), ("+", "-"),
           ("*", "/", "%"))
_LEVEL_OF = {op: n for n, level in enumerate(_LEVELS) for op in level}
_MORE = 8  # indentation of a continuation line after a bracket: twice the 4-space indent
_BEST = (0, 2)  # the best score of a text too long for one line (one line is its flat text): stop there


def wrap_cpp(text: str, width: int = 100) -> str:
    """`text` with every line longer than `width` wrapped; deterministic and idempotent."""
    lines = text.split("\n")
    kept = _kept(lines) if "/*" in text or "\\\n" in text else set()  # (else no line depends on another)
    for n in [n for n, line in enumerate(lines) if len(line) > width]:
        if n not in kept and not lines[n].lstrip().startswith("#"):
            lines[n] = _wrap_stable(lines[n], width)
    return "\n".join(lines)


def _kept(lines: list[str]) -> set[int]:
    """The indices of the lines to keep as they are: preprocessor lines, with their `\\` continuations,
    and lines with a `/* */` comment open at their start or end."""
    kept, macro, block = set(), False, False
    for n, line in enumerate(lines):
        preprocessor = macro or line.lstrip().startswith("#")
        macro = preprocessor and line.endswith("\\")
        inside = block
        if block or "/*" in line:
            block = _ends_in_block_comment(line, block)
        if preprocessor or inside or block:
            kept.add(n)
    return kept


def _wrap_stable(line: str, width: int) -> str:
    """The line wrapped (its lines joined by newlines), then any piece still too long wrapped again on its
    own until nothing changes, so that wrapping the output again changes nothing. It ends: each piece
    holds fewer tokens."""
    template, spans, final = _plan(_shape(line), width)
    text = template.format(*map(line.__getitem__, spans))
    if final:
        return text
    return "\n".join(_wrap_stable(piece, width) if len(piece) > width else piece for piece in text.split("\n"))


def _shape(line: str) -> str:
    """The line with its letters (but e, E: `1e-9`) made `a` and its digits `0`: the same tokens, widths
    and spaces, so the same layout. Generated code repeats a few shapes for many names of one length."""
    return line.encode("ascii").translate(_SHAPE).decode("ascii") if line.isascii() else line


@functools.lru_cache(maxsize=1 << 13)
def _plan(shape: str, width: int) -> tuple[str, tuple[slice, ...], bool]:
    """How every line of this shape is wrapped: a format of the output lines, the spans of the line that
    fill it, and whether that is final (no output line too long, or the line left as it is)."""
    pieces = _wrap_line(shape, width)
    # The prefixes are spaces and `//`: no brace to escape.
    template = "\n".join(prefix + sep.join(["{}"] * len(spans)) for prefix, sep, spans in pieces)
    spans = tuple(slice(a, b) for _, _, spans in pieces for a, b in spans)
    lines = template.format(*map(shape.__getitem__, spans)).split("\n")
    return template, spans, lines == [shape] or all(len(line) <= width for line in lines)


def _ends_in_block_comment(line: str, block: bool) -> bool:
    """Whether a `/*` is still open at the end of the line (one inside a literal or after `//` is not)."""
    if block:
        if "*/" not in line:
            return True
        line = line[line.index("*/") + 2:]
    rest = re.sub(r"""("(?:\\.|[^"\\])*"|'(?:\\.|[^'\\])*'|/\*.*?\*/)""", " ", line)
    return "/*" in rest.split("//")[0]


def _tokens(code: str) -> list[Token]:
    tokens = _TOKEN.findall(code)
    if '"' in code or "'" in code or "/*" in code:
        for (_, text), (space, after) in zip(tokens, tokens[1:] + [(" ", "")]):
            if text in ('"', "'") or (text, space, after) == ("/", "", "*"):
                return []  # an unterminated literal or comment: nothing is safe to move
    return tokens


def _wrap_line(line: str, width: int) -> tuple[Piece, ...]:
    indent = line[:len(line) - len(line.lstrip())]
    unchanged = ((indent, "", ((len(indent), len(line)),)),)
    tokens = _tokens(line)
    if not tokens or (len(tokens) == 1 and not tokens[0][1].startswith("//")):
        return unchanged
    lines = []
    if tokens[-1][1].startswith("//"):  # a comment, alone or after code: wrapped at words above the code
        comment = tokens.pop()[1]
        marker = re.match(r"//[/!]?", comment).group(0)
        if re.search(r"(\\|\?\?/)(\s|$)", comment):
            return unchanged  # a backslash at the end of a comment line would join the next line to it
        lines = _words(line, len(line) - len(comment) + len(marker), indent + marker, width)
        if not tokens:
            return tuple(lines)
    code = _Code(tokens, width)
    layout = code.lay(0, len(tokens), len(indent), len(indent), True)
    return (*lines, *((" " * col if n else indent, "", ((code.starts[a], code.ends[b - 1]),))
                      for n, (col, a, b) in enumerate(layout)))


def _words(line: str, start: int, prefix: str, width: int) -> list[Piece]:
    """Comment lines `prefix word word...` of the words from line[start:], as many as fit; a word too long
    stays whole."""
    lines, words, at = [], [], len(prefix)
    for word in _WORD.finditer(line, start):
        a, b = word.span()
        if words and at + 1 + b - a > width:
            lines.append((prefix + " ", " ", tuple(words)))
            words, at = [], len(prefix)
        words.append((a, b))
        at += 1 + b - a
    if lines and len(words) == 1 and len(lines[-1][2]) >= 3:
        # Not one word left alone on the last line, as a person would not: the word before it joins it
        # (both fitted on longer lines, so the two fit on one).
        previous = lines[-1]
        lines[-1] = (previous[0], previous[1], previous[2][:-1])
        words = [previous[2][-1], *words]
    return lines + [(prefix + " " if words else prefix, " ", tuple(words))]


def _pairs(tokens: list[Token]) -> dict[int, int]:
    """Matching brackets: opening index -> closing index. `<` opens a template list only when glued to a
    name (`Position<`), and is forgotten (a comparison) if a bracket closes before its `>`."""
    pairs, stack = {}, []
    for i, (space, text) in enumerate(tokens):
        if text in "([{" or (text == "<" and not space and i and tokens[i - 1][1][0] in _NAME_START):
            stack.append(i)
        elif text in _CLOSE:
            while stack and tokens[stack[-1]][1] == "<" and text != ">":
                stack.pop()
            if stack and tokens[stack[-1]][1] == _CLOSE[text]:
                pairs[stack.pop()] = i
    return pairs


class _Code:
    """The code of one line, tokenized once. Its parts are ranges of tokens [a, b), laid out as lines
    (column, a, b): a range's text is a slice of the line and its width a difference of two offsets.
    Bracket pairs are matched once for the whole line (a part never cuts through a pair); layouts and
    top-level tokens of the parts are memoized."""

    def __init__(self, tokens: list[Token], width: int):
        self.tokens, self.width = tokens, width
        self.ends = list(itertools.accumulate(len(space) + len(text) for space, text in tokens))
        self.starts = [end - len(text) for end, (_, text) in zip(self.ends, tokens)]
        self.pairs = _pairs(tokens)
        self.layouts: dict[tuple, Layout] = {}
        self.tops: dict[tuple[int, int], list[int]] = {}

    def span(self, a: int, b: int) -> int:
        return self.ends[b - 1] - self.starts[a]

    def score(self, layout: Layout) -> tuple[int, int]:
        """Columns beyond the width in total, then the number of lines: lower is better."""
        ends, starts, width = self.ends, self.starts, self.width
        return sum(max(0, col + ends[b - 1] - starts[a] - width) for col, a, b in layout), len(layout)

    def top(self, a: int, b: int) -> list[int]:
        """Indices of the tokens of [a, b) outside every bracket pair (the pairs' own brackets included)."""
        if (a, b) not in self.tops:
            top, i = [], a
            while i < b:
                top.append(i)
                i = self.pairs.get(i, i) + 1
            self.tops[a, b] = top
        return self.tops[a, b]

    def split_commas(self, a: int, b: int) -> list[tuple[int, int]]:
        """[a, b) cut after each top-level comma (an empty last piece is dropped)."""
        pieces, start = [], a
        for i in self.top(a, b):
            if self.tokens[i][1] == ",":
                pieces.append((start, i + 1))
                start = i + 1
        return pieces + ([(start, b)] if start < b else [])

    def lay(self, a: int, b: int, col: int, indent: int, statement: bool = False) -> Layout:
        """[a, b) laid out from column `col` on a line indented by `indent`. `statement`: they start one."""
        key = (a, b, col, indent, statement)
        if key not in self.layouts:
            self.layouts[key] = self._lay(a, b, col, indent, statement)
        return self.layouts[key]

    def _lay(self, a: int, b: int, col: int, indent: int, statement: bool) -> Layout:
        tokens, pairs = self.tokens, self.pairs
        flat = ((col, a, b),)
        if col + self.span(a, b) <= self.width:
            return flat
        pieces = self.split_commas(a, b)
        if len(pieces) > 1:  # a list at the top (`: a(x), b(y)`): break at its commas, after a leading ':'
            if tokens[a][1] == ":" and pieces[0][1] - a > 1:
                pieces[0] = (a + 1, pieces[0][1])
                filled = self.fill(pieces, col + 1 + len(tokens[a + 1][0]))
                return ((col, a, filled[0][2]),) + filled[1:]
            return self.fill(pieces, col)
        top = self.top(a, b)
        lists = [i for i in top if pairs.get(i, i) > i + 1]
        cuts: dict[int, list[int]] = {}  # the operators at the top, by level
        for i in top:
            level = _LEVEL_OF.get(tokens[i][1])
            if level is not None and a < i < b - 1 and tokens[i][0] and tokens[i + 1][0]:
                cuts.setdefault(level, []).append(i)
        # Of the lists followed by an operator only the last is broken (`f(a, b) * s`): the last item of
        # another would carry calls broken in turn, each at its own column, and a long sum of calls takes
        # minutes; a sum of calls breaks before its operators.
        calls = [i for i in lists if tokens[i][1] in "({"]
        last_cut = max((cut for level in cuts.values() for cut in level), default=a)

        def options():  # made one at a time: the first of the best score wins, none beats _BEST
            for i in calls:
                if pairs[i] > last_cut or i == calls[-1]:
                    yield self.break_list(a, i, b, col, indent)
            for level in sorted(cuts):
                yield self.break_operators(a, b, cuts[level], level == 0, col, indent, statement)
        best = self.first_best(options(), flat)
        if self.score(best)[0]:  # only when nothing else fits: templates, indices, any space (after a return type)
            last_resort = [self.break_list(a, i, b, col, indent) for i in lists if tokens[i][1] not in "({"]
            gaps = [i for i in top if i > a and tokens[i][0]]
            if gaps:
                words = list(zip([a] + gaps, gaps + [b]))
                last_resort.append(self.fill(words, indent + _MORE if statement else col, first_col=col))
            best = min([best, *last_resort, flat], key=self.score)  # unchanged if nothing helps
        return best

    def first_best(self, layouts, default: Layout) -> Layout:
        """The first layout of the lowest score (`default` if there is none), looking no further than _BEST."""
        best, best_score = default, None
        for layout in layouts:
            score = self.score(layout)
            if best_score is None or score < best_score:
                best, best_score = layout, score
                if score == _BEST:
                    break
        return best

    def break_list(self, a: int, i: int, b: int, col: int, indent: int) -> Layout:
        """The bracket list from tokens[i] to its pair broken after its commas; the last item carries the rest."""
        items = self.split_commas(i + 1, self.pairs[i])
        items[-1] = (items[-1][0], b)
        after, more = col + self.span(a, i + 1), indent + _MORE

        def aligned() -> Layout:
            filled = self.fill(items, after)
            return ((col, a, filled[0][2]),) + filled[1:]

        def broken() -> Layout:
            return ((col, a, i + 1),) + self.fill(items, more)
        # Aligned wins a tie only when no argument had to be split (a break at the bracket reads better),
        # and always for a template list (a type is read as one piece: break it after `<` only if needed).
        fits = self.tokens[i][1] == "<" or all(after + self.span(*item) <= self.width for item in items)
        return self.first_best((layout() for layout in ((aligned, broken) if fits else (broken, aligned))), ())

    def break_operators(self, a: int, b: int, cuts: list[int], assignment: bool, col: int, indent: int,
                        statement: bool) -> Layout:
        """Broken after an assignment (the right side indented 8 more), or before each operator of one level,
        the operands aligned with the first (indented 8 more in a statement, not to look like the next one)."""
        if assignment:
            more = indent + _MORE
            return ((col, a, cuts[0] + 1),) + self.lay(cuts[0] + 1, b, more, more)
        items = list(zip([a] + cuts, cuts + [b]))
        return self.fill(items, indent + _MORE if statement else col, first_col=col)

    def fill(self, items: list[tuple[int, int]], col: int, first_col: int | None = None) -> Layout:
        """Items left to right, as many on a line as fit, continuation lines starting at `col`; an item too
        long for a line of its own is laid out in turn. The first line starts at `first_col` (default `col`)."""
        ends, starts, width = self.ends, self.starts, self.width
        lines, current, at = [], None, col if first_col is None else first_col
        for a, b in items:
            if current is not None and at + ends[b - 1] - starts[current] <= width:
                last = b
                continue
            if current is not None:
                lines.append((at, current, last))
                at = col
            if at + ends[b - 1] - starts[a] <= width or b - a == 1:
                current, last = a, b
            else:
                lines.extend(self.lay(a, b, at, at))
                current, at = None, col
        if current is not None:
            lines.append((at, current, last))
        return tuple(lines)
