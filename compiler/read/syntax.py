"""The syntax tree: what the parser read, with the span of every word, before any name is resolved.

Produced by `parse.parse_source`, consumed by `resolve.resolve`. The tree mirrors the grammar in
dsl/world.lark: declarations with a kind, a name, a parent or a definition, and property lines.
"""

from __future__ import annotations

from dataclasses import field

from ..diagnostics import Span
from ..values import value

# The words that start a declaration (checked by `resolve`; `parse` uses them to spot an indented one).
DECLARATION_KEYWORDS = ("world", "frame", "wind", "wind_model", "aero", "surface", "camera", "magnetic_model", "sun", "station",
                        "terrain", "query")


@value
class Word:
    text: str
    span: Span


@value
class Number:
    value: float
    text: str
    span: Span


@value
class String:
    """A quoted string; `text` is without the quotes."""

    text: str
    span: Span


@value
class Element:
    """One component of a tuple: a number and its optional unit."""

    number: Number
    unit: Word | None
    span: Span


@value
class Tuple:
    elements: tuple[Element, ...]
    span: Span


Arg = Word | Number | String | Tuple


@value
class Property:
    name: Word
    args: tuple[Arg, ...]
    span: Span


@value
class Declaration:
    kind: Word
    name: Word
    parent: Word | None
    definition: tuple[Arg, ...] | None
    properties: tuple[Property, ...]
    span: Span


@value
class File:
    declarations: tuple[Declaration, ...]
    # Files the declarations name (wind grids), read by the parse stage: path as written -> bytes, or
    # the reason it could not be read.
    attachments: dict[str, bytes | str] = field(default_factory=dict)
