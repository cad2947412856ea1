"""Part of stage 2, resolve: what the resolvers of every declaration kind share. A `Context` holds the
sink and the names that the file declares, and reads the values common to several kinds: frame names,
single words, coordinates and orientations (compiler/kinds), tuples with units, scalars, and the
property lines of a declaration (unknown ones, E207; repeated ones, E208).

Built by `resolve`; used by the resolver of each declaration kind (kinds/declarations.py):
`resolve_frames`, `resolve_wind`, `resolve_query` and `resolve_aero`.
"""

from __future__ import annotations

import math

from . import model
from ..read import syntax
from ..diagnostics import Note, Sink, suggest
from ..kinds import coordinates, orientations
from ..kinds.units import KIND_OF_UNIT, UNITS, describe_kind, listed_kind, spelled_out


class Context:
    """The sink and the declarations of one file by name, and the readers of shared value forms."""

    def __init__(self, sink: Sink, frames: dict[str, syntax.Declaration], winds: dict[str, syntax.Declaration],
                 aeros: dict[str, syntax.Declaration], surfaces: dict[str, syntax.Declaration], attachments) -> None:
        self.sink = sink
        self.frames = frames  # frames and aero elements
        self.winds = winds
        self.aeros = aeros
        self.surfaces = surfaces
        self.attachments = attachments  # the files the world names, by path (text, or why it cannot be read)
        self.user_models: dict = {}  # the file's wind_model declarations, resolved (model.UserWindModel), by name
        self.failed_models: set[str] = set()  # those with errors, so that their fields say so
        self.sensors: dict[str, syntax.Declaration] = {}  # the sensor declarations by name, for the queries' 'by'

    def properties(self, decl: syntax.Declaration, allowed, of: str, listing: str, twice_for: str | None = None,
                   repeated: tuple[str, ...] = ()) -> tuple[dict, bool]:
        """The property lines of `decl` by name (a `repeated` one, e.g. 'section', as a list), and whether none
        was unknown (E207: not in `allowed`, unless it is None) or given twice (E208). `of` names the
        declaration in messages ("frame 'A'"), `listing` is the note when no known name is close, and
        `twice_for` what E208 says the property is given twice for (by default `of`; '' for nothing)."""
        props: dict = {}
        ok = True
        for prop in decl.properties:
            key = prop.name.text
            if allowed is not None and key not in allowed:
                hint = suggest(key, list(allowed))
                notes = [Note(f"did you mean '{hint}'?")] if hint else [Note(listing)]
                self.sink.error("E207", f"unknown property '{key}' of {of}", prop.name.span, *notes)
                ok = False
            elif key in repeated:
                props.setdefault(key, []).append(prop)
            elif key in props:
                suffix = of if twice_for is None else twice_for
                self.sink.error("E208", f"'{key}' is given twice" + (f" for {suffix}" if suffix else ""), prop.name.span,
                                Note("first given here", props[key].name.span, where="at"))
                ok = False
            else:
                props[key] = prop
        return props, ok

    def frame_ref(self, word: syntax.Word, role: str, allow_root: bool = True) -> bool:
        """Whether `word` names a frame (or RootFrame); E204 with the closest name if not."""
        frames = self.frames
        if word.text == model.ROOT and allow_root:
            return True
        if word.text in frames:
            return True
        candidates = sorted(frames) + ([model.ROOT] if allow_root else [])
        hint = suggest(word.text, candidates)
        notes = [Note(f"did you mean '{hint}'?", frames[hint].name.span if hint in frames else None)] if hint else []
        self.sink.error("E204", f"unknown frame '{word.text}' ({role})", word.span, *notes)
        return False

    # --- frames -------------------------------------------------------------------------------------

    def single_word(self, prop: syntax.Property, usage: str) -> syntax.Word | None:
        if len(prop.args) != 1 or not isinstance(prop.args[0], syntax.Word):
            span = prop.args[1].span if len(prop.args) > 1 else prop.name.span
            self.sink.error("E311", usage, span)
            return None
        return prop.args[0]

    def orientation(self, prop: syntax.Property, frame: str) -> model.Orientation | None:
        args = prop.args
        if not args or not isinstance(args[0], syntax.Word):
            self.sink.error("E311", "'orientation' is followed by one of " + ", ".join(orientations.WORDS), prop.name.span)
            return None
        kind = args[0]
        if kind.text not in orientations.WORDS:
            hint = suggest(kind.text, list(orientations.WORDS))
            notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("orientations are " + ", ".join(orientations.WORDS))]
            self.sink.error("E309", f"unknown orientation '{kind.text}'", kind.span, *notes)
            return None
        if not orientations.KINDS[kind.text].takes_values:
            if len(args) > 1:
                self.sink.error("E311", f"'{kind.text}' takes no values", args[1].span)
                return None
            return model.Orientation(kind.text, (), kind.span)
        values = self.values(args[1:], kind, orientations.KINDS[kind.text].pairs, f"orientation of '{frame}'", allow_input=True)
        if values is False:
            return None
        return model.Orientation(kind.text, values, kind.span)

    def coordinates(self, args, anchor: syntax.Word, what: str, allow_input: bool) -> model.Coordinates | None:
        if not args or not isinstance(args[0], syntax.Word):
            self.sink.error("E311", f"the {what} starts with its coordinate kind: " + ", ".join(coordinates.KINDS), args[0].span if args else anchor.span)
            return None
        kind = args[0]
        if kind.text not in coordinates.KINDS:
            hint = suggest(kind.text, list(coordinates.KINDS))
            notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("coordinate kinds are " + ", ".join(coordinates.KINDS))]
            self.sink.error("E309", f"unknown coordinate kind '{kind.text}'", kind.span, *notes)
            return None
        values = self.values(args[1:], kind, coordinates.KINDS[kind.text].pairs, what, allow_input)
        if values is False:
            return None
        return model.Coordinates(kind.text, values, kind.span)

    def values(self, args, kind: syntax.Word, components, what: str, allow_input: bool):
        """`input`, or a tuple with units: SI values, None for an input, False after an error."""
        names = ", ".join(c for c, _ in components)
        usage = f"'{kind.text}' is followed by 'input' or ({names})"
        if not args:
            self.sink.error("E311", usage, kind.span)
            return False
        first = args[0]
        if isinstance(first, syntax.Word) and first.text == "input":
            if not allow_input:
                self.sink.error("E311", f"the {what} must be a constant here", first.span)
                return False
            if len(args) > 1:
                self.sink.error("E311", f"unexpected '{text(args[1])}' after 'input'", args[1].span)
                return False
            return None
        if not isinstance(first, syntax.Tuple):
            self.sink.error("E311", usage + f", found '{text(first)}'", first.span)
            return False
        trailing = None
        if len(args) > 1:
            if not isinstance(args[1], syntax.Word) or len(args) > 2:
                bad = args[1] if not isinstance(args[1], syntax.Word) else args[2]
                self.sink.error("E311", f"unexpected '{text(bad)}' after the values", bad.span)
                return False
            trailing = args[1]
        elements = first.elements
        if len(elements) != len(components):
            self.sink.error("E305", f"'{kind.text}' takes {len(components)} values ({names}), found {len(elements)}", first.span)
            return False
        if trailing is not None and any(e.unit is not None for e in elements):
            self.sink.error("E313", "give units either after each value or once after the parentheses, not both", trailing.span)
            return False
        if trailing is not None:
            kinds = {unit_kind for _, unit_kind in components}
            if len(kinds) > 1:
                self.sink.error("E313", f"one unit after the parentheses fits values of one kind; give each of ({names}) its own unit", trailing.span)
                return False
            if self.factor(trailing, components[0][1], names, elements[0], several=True) is None:
                return False
        values: list[float] = []
        ok = True
        for element, (component, unit_kind) in zip(elements, components):
            unit = element.unit or trailing
            factor = self.factor(unit, unit_kind, component, element)
            if factor is None:
                ok = False
                continue
            value = element.number.value * factor
            if not math.isfinite(value):
                self.sink.error("E310", f"'{element.number.text}' is too large for a double", element.number.span)
                ok = False
                continue
            values.append(value)
        return tuple(values) if ok else False

    def factor(self, unit: syntax.Word | None, kind: str, component: str, element: syntax.Element,
               several: bool = False) -> float | None:
        """The factor to SI of `unit` for `component` of `kind`, or None after an error. `several`: the
        unit after the parentheses, and `component` lists the components it applies to ('x, y, z')."""
        who = component if several else f"'{component}'"
        if kind == "dimensionless":
            if unit is not None:
                self.sink.error("E306", f"'{component}' is a plain number; remove the unit '{unit.text}'", unit.span)
                return None
            return 1.0
        if unit is None:
            self.sink.error("E307", f"'{component}' needs a unit: {describe_kind(kind)}", element.number.span)
            return None
        unit_kind = KIND_OF_UNIT.get(unit.text)
        if unit_kind is None:
            hint = spelled_out(unit.text, kind) or suggest(unit.text, list(UNITS[kind]))
            notes = [Note(f"did you mean '{hint}'?")] if hint else []
            self.sink.error("E308", f"unknown unit '{unit.text}' for {who} ({listed_kind(kind)})", unit.span, *notes)
            return None
        if unit_kind != kind:
            self.sink.error("E306", f"'{unit.text}' is a unit of {unit_kind.replace('_', ' ')}, but {who} "
                                    f"{'are each' if several else 'is'} {describe_kind(kind)}", unit.span)
            return None
        return UNITS[kind][unit.text]

    # --- queries ------------------------------------------------------------------------------------

    def scalar(self, prop: syntax.Property, kind: str, meaning: str) -> float | None:
        """NUMBER UNIT of one unit kind, in SI."""
        args = prop.args
        key = prop.name.text
        if not args or not isinstance(args[0], syntax.Number) or len(args) > 2 or (len(args) == 2 and not isinstance(args[1], syntax.Word)):
            self.sink.error("E311", f"'{key}' is a number with its unit: {meaning}", args[0].span if args else prop.name.span)
            return None
        unit = args[1] if len(args) == 2 else None
        factor = self.factor(unit, kind, key, syntax.Element(args[0], unit, args[0].span))
        if factor is None:
            return None
        value = args[0].value * factor
        if not math.isfinite(value):
            self.sink.error("E310", f"'{args[0].text}' is too large for a double", args[0].span)
            return None
        return value


def text(arg) -> str:
    """A syntax element as messages quote it."""
    if isinstance(arg, syntax.Word):
        return arg.text
    if isinstance(arg, syntax.Number):
        return arg.text
    return "(...)"


def article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"
