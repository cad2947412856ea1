"""Stage 2, resolve, for aerodynamics: `aero NAME : FRAME` elements and their `surface NAME : AERO`
lifting surfaces, from the syntax tree to `model.Aero`, `model.Frame` and `model.Surface` in SI units.

Called through the declaration registry (kinds/declarations.py) with a `resolve_context.Context`, whose
readers (values with units, scalars, single words, frame names, property lines) it uses.
Reports E2xx vocabulary errors, E310 values outside their domains, E311 value shapes (and 'parameter' in
a surface's geometry), E340 structure and E342 section files; the geometric rules that need whole
surfaces (E341) are in `check`.
"""

from __future__ import annotations

import dataclasses
import math

from . import model
from . import frames as resolve_frames
from ..read import sections
from ..read import syntax
from ..diagnostics import Note, suggest
from ..kinds import coordinates, domains
from .context import Context

WAKES = ("fixed", "aligned")
SPACINGS = ("cosine", "uniform")
REFERENCES = ("quarter_chord", "leading_edge")
# Defaults where a surface is silent: thin-airfoil lift slope, a symmetric section, and the station count
# chosen from the convergence study in tests/aero (lift within 0.5% of 2N's).
DEFAULT_LIFT_SLOPE = 2.0 * math.pi
DEFAULT_STATIONS = 40
MAX_STATIONS = 1000


@dataclasses.dataclass(frozen=True)
class Lift:
    """A property of a surface that is not its geometry: a constant, or a run-time parameter
    (`NAME parameter DEFAULT`, World::reset) named SURFACE.NAME."""

    name: str
    kind: str  # its unit kind (kinds/units.py)
    domain: str  # kinds/domains.py: a constant, a default and a run-time value lie in it
    default: float  # [SI] where the surface is silent
    meaning: str  # for messages, describe and the parameter's field
    example: str  # a value as written, for the message of a 'parameter' without its default


LIFT = (Lift("lift_slope", "lift_slope", "lift_slope", DEFAULT_LIFT_SLOPE, "section lift slope", "5.7 per_rad"),
        Lift("zero_lift_angle", "angle", "surface_angle", 0.0, "zero-lift angle of the sections", "-2 deg"),
        Lift("incidence", "angle", "surface_angle", 0.0, "incidence, added to every section's twist", "1 deg"))
# The surface's geometry and discretization, from which the strips and their influence matrix are built
# at compile time: never a run-time parameter.
GEOMETRY = ("section", "geometry", "planform", "reference", "stations", "spacing", "shape")
# The reference geometry of an element's coefficients (all three or none): property, unit kind, meaning.
REFERENCE_GEOMETRY = (("reference_area", "area", "the reference area S of the coefficients"),
                      ("reference_span", "length", "the reference span b of the rolling and yawing moments"),
                      ("reference_chord", "length", "the reference chord c of the pitching moment"))


def aero(ctx: Context, entry, decl: syntax.Declaration, index: int) -> tuple[model.Frame, model.Aero] | None:
    """An aero element: the frame it is (constant position and orientation in its parent) and its air."""
    sink = ctx.sink
    name = decl.name.text
    props, ok = ctx.properties(decl, entry.properties, f"aero element '{name}'", entry.listing, repeated=entry.repeated)
    as_frame = dataclasses.replace(decl, properties=tuple(p for p in decl.properties if p.name.text in ("position", "orientation")))
    frame = resolve_frames.frame(ctx, entry, as_frame, index)
    ok = ok and frame is not None
    for key in ("position", "orientation"):
        prop = props.get(key)
        word = next((a for a in prop.args if isinstance(a, syntax.Word) and a.text == "input"), None) if prop else None
        if word is not None:
            sink.error("E340", f"the {key} of aero element '{name}' is a constant: the element is fixed in '{decl.parent.text if decl.parent else '?'}'",
                       word.span, Note("an aero element's origin is the moment reference point, its axes those of the geometry and the results"))
            ok = False
    density_prop = props.get("density")
    density = None
    if density_prop is None:
        sink.error("E340", f"aero element '{name}' needs 'density VALUE kg/m^3' or 'density input'", decl.name.span)
        ok = False
    else:
        density = _density(ctx, density_prop)
        ok = ok and density is not None
    wake = "fixed"
    if "wake" in props:
        word = _choice(ctx, props["wake"], WAKES, "'wake' is fixed (trailing vortices along -x of the element) or aligned (along the mean flow)")
        ok = ok and word is not None
        wake = word.text if word else wake
    reference = []
    for key, kind, what in REFERENCE_GEOMETRY:
        if key in props:
            value = ctx.scalar(props[key], kind, what)
            if value is not None and not value > 0:
                sink.error("E310", f"'{key}' of aero element '{name}' must be positive", props[key].args[0].span)
                value = None
            ok = ok and value is not None
            reference.append(value)
    given = [key for key, _, _ in REFERENCE_GEOMETRY if key in props]
    if given and len(given) < 3:
        missing = [key for key, _, _ in REFERENCE_GEOMETRY if key not in props]
        sink.error("E340", f"aero element '{name}' gives {', '.join(given)} but not {', '.join(missing)}: coefficients need all three",
                   props[given[0]].name.span)
        ok = False
    if not ok:
        return None
    return frame, model.Aero(name, decl.name.span, density, wake, index, tuple(reference) if given else None)


def surface(ctx: Context, entry, decl: syntax.Declaration, index: int) -> model.Surface | None:
    """A lifting surface: its sections, section properties and strips."""
    sink = ctx.sink
    name = decl.name.text
    aeros = ctx.aeros
    props, ok = ctx.properties(decl, entry.properties, f"surface '{name}'", entry.listing, repeated=entry.repeated)
    parent = decl.parent
    if parent is not None and parent.text not in aeros:
        hint = suggest(parent.text, list(aeros))
        notes = [Note(f"did you mean '{hint}'?", aeros[hint].name.span)] if hint else [Note("a surface belongs to an 'aero NAME : FRAME' element")]
        sink.error("E340", f"'{parent.text}' is not an aero element (parent of surface '{name}')", parent.span, *notes)
        ok = False
    if not ok or parent is None:
        return None
    if not _no_parameter(ctx, props, name):
        return None
    reference = "quarter_chord"
    if "reference" in props:
        word = _choice(ctx, props["reference"], REFERENCES, "'reference' is quarter_chord or leading_edge: the line the section points lie on")
        if word is None:
            return None
        reference = word.text
    stations, stations_span = DEFAULT_STATIONS, None
    if "stations" in props:
        stations, stations_span = _stations(ctx, props["stations"])
    found = _sections(ctx, decl, props, ctx.attachments, stations)
    lift = {}
    parameters = []
    for spec in LIFT:
        lift[spec.name] = spec.default
        if spec.name in props:
            given = _lift(ctx, props[spec.name], spec, name)
            ok = ok and given is not None
            if given is not None:
                lift[spec.name] = given[0]
                parameters += [spec.name] if given[1] else []
    spacing = "cosine"
    if "spacing" in props:
        word = _choice(ctx, props["spacing"], SPACINGS, "'spacing' is cosine (clustered toward the tips) or uniform")
        spacing = word.text if word else None
    shape_input = False
    if "shape" in props:
        word = _choice(ctx, props["shape"], ("input",), "'shape input' makes the sections per-step inputs (deforming geometry); the declared sections are their default")
        shape_input = word is not None
        ok = ok and word is not None
    if not ok or found is None or stations is None or spacing is None:
        return None
    if reference == "leading_edge":
        # The quarter-chord point lies a quarter chord aft (-x of the element) of the leading edge.
        found = [dataclasses.replace(s, point=(s.point[0] - 0.25 * s.chord, s.point[1], s.point[2])) for s in found]
    geometry = props["geometry"].args[0].text if "geometry" in props else None
    return model.Surface(name, decl.name.span, parent.text, parent.span, tuple(found), lift["lift_slope"], lift["zero_lift_angle"],
                         stations, stations_span, spacing, index, geometry, shape_input, lift["incidence"], tuple(parameters))


def _no_parameter(ctx: Context, props, surface: str) -> bool:
    """False, after an E311 for each, if a property of the surface's geometry says 'parameter'."""
    ok = True
    for key in GEOMETRY:
        given = props.get(key)
        for prop in (given if isinstance(given, list) else [given] if given is not None else []):
            word = next((a for a in prop.args if isinstance(a, syntax.Word) and a.text == "parameter"), None)
            if word is not None:
                ctx.sink.error("E311", f"'{key}' of surface '{surface}' is geometry, compiled into its strips: it cannot be a "
                               "run-time parameter", word.span,
                               Note("its lift_slope, zero_lift_angle and incidence may be; 'incidence parameter 1 deg' adds to "
                                    "every section's twist"))
                ok = False
    return ok


def _lift(ctx: Context, prop: syntax.Property, spec: Lift, surface: str) -> tuple[float, bool] | None:
    """`NUMBER UNIT` or `parameter NUMBER UNIT`: the value in SI (the default of a parameter), in its
    domain, and whether it is a run-time parameter."""
    args = prop.args
    parameter = bool(args) and isinstance(args[0], syntax.Word) and args[0].text == "parameter"
    if parameter:
        if len(args) == 1:
            ctx.sink.error("E311", f"'parameter' needs the default after it, e.g. '{spec.name} parameter {spec.example}'", args[0].span)
            return None
        if isinstance(args[1], syntax.Word) and args[1].text in ("input", "parameter"):
            ctx.sink.error("E311", f"the default of a parameter is a value, not '{args[1].text}'", args[1].span)
            return None
        prop = syntax.Property(prop.name, args[1:], prop.span)
    value = ctx.scalar(prop, spec.kind, f"{spec.meaning}, or 'parameter' and its default")
    if value is None:
        return None
    domain = domains.DOMAINS[spec.domain]
    if not domain.contains(value):
        ctx.sink.error("E310", f"'{spec.name}' of surface '{surface}' must lie in {domain.text}", prop.args[0].span)
        return None
    return value, parameter


def _choice(ctx: Context, prop: syntax.Property, words, usage: str) -> syntax.Word | None:
    word = ctx.single_word(prop, usage)
    if word is not None and word.text not in words:
        hint = suggest(word.text, list(words))
        ctx.sink.error("E311", usage, word.span, *([Note(f"did you mean '{hint}'?")] if hint else []))
        return None
    return word


def _density(ctx: Context, prop: syntax.Property) -> model.WindParameter | None:
    args = prop.args
    if len(args) == 1 and isinstance(args[0], syntax.Word) and args[0].text == "input":
        return model.WindParameter("density", "input", None, None, prop.name.span, args[0].span)
    if args and isinstance(args[0], syntax.Word) and args[0].text == "parameter":  # a run-time parameter: its default
        if len(args) == 1:
            ctx.sink.error("E311", "'parameter' needs the default after it, e.g. 'density parameter 0.55 kg/m^3'", args[0].span)
            return None
        default = _density(ctx, syntax.Property(prop.name, args[1:], prop.span))
        if default is None or default.kind != "constant":
            if default is not None:
                ctx.sink.error("E311", "the default of a parameter is a value, not 'input'", args[1].span)
            return None
        return model.WindParameter("density", "parameter", default.values, None, prop.name.span, args[0].span)
    value = ctx.scalar(prop, "density", "air density, 'input' or 'parameter VALUE'")
    if value is None:
        return None
    if value <= 0:
        ctx.sink.error("E310", "'density' must be positive", args[0].span)
        return None
    return model.WindParameter("density", "constant", (value,), None, prop.name.span, args[0].span)


def _stations(ctx: Context, prop: syntax.Property) -> tuple[int | None, syntax.Span | None]:
    args = prop.args
    if len(args) != 1 or not isinstance(args[0], syntax.Number) or not args[0].value.is_integer():
        ctx.sink.error("E311", "'stations' is a whole number: the strips of the surface", args[0].span if args else prop.name.span)
        return None, None
    count = args[0].value  # compared before int(): 1e308 would print as a 309-digit whole number
    if not 2 <= count <= MAX_STATIONS:
        ctx.sink.error("E341", f"{count:.15g} station{'' if count == 1 else 's'}: a surface has from 2 to {MAX_STATIONS} strips", args[0].span)
        return None, None
    return int(count), args[0].span


def _sections(ctx: Context, decl: syntax.Declaration, props, attachments, stations: int | None) -> list[model.Section] | None:
    sink = ctx.sink
    inline = props.get("section", [])
    geometry = props.get("geometry")
    planform = props.get("planform")
    if inline and geometry is not None:
        sink.error("E341", "give the sections either as 'section' lines or in a 'geometry' file, not both", geometry.name.span,
                   Note("the first section line", inline[0].name.span, where="at"))
        return None
    if planform is not None and (inline or geometry is not None):
        other = geometry.name.span if geometry is not None else inline[0].name.span
        sink.error("E341", "a 'planform' gives the sections: no 'section' lines or 'geometry' file with it", planform.name.span,
                   Note("the other sections", other, where="at"))
        return None
    if planform is not None:
        return _elliptic(ctx, planform, stations)
    if geometry is not None:
        args = geometry.args
        if len(args) != 1 or not isinstance(args[0], syntax.String):
            sink.error("E311", "'geometry' is a quoted file name, e.g. \"wing.sections\"", args[0].span if args else geometry.name.span)
            return None
        path = args[0].text
        data = attachments.get(path)
        if isinstance(data, str) or data is None:
            sink.error("E342", f"cannot read the sections file '{path}': {data or 'not found'}", args[0].span)
            return None
        try:
            rows = sections.parse_sections(data)
        except sections.SectionError as error:
            sink.error("E342", f"{path}:{error.line}:{error.column}: {error.message}", args[0].span)
            return None
        found = [model.Section(values[:3], values[3], values[4], args[0].span, f"line {line} of \"{path}\"") for line, values in rows]
    else:
        found = []
        for prop in inline:
            section = _section(ctx, prop)
            if section is None:
                return None
            found.append(section)
    if len(found) < 2:
        where = geometry.args[0].span if geometry is not None else (inline[-1].name.span if inline else decl.name.span)
        sink.error("E341", f"surface '{decl.name.text}' has {len(found)} section{'s' if len(found) != 1 else ''}; it needs at least 2, one at each tip", where,
                   Note("write 'section (x, y, z) m chord C m twist T deg' lines, from one tip to the other"))
        return None
    return found


def _elliptic(ctx: Context, prop: syntax.Property, stations: int | None) -> list[model.Section] | None:
    """`planform elliptic span B UNIT root_chord C UNIT`: an elliptic wing centred on the element's origin,
    its quarter-chord line along y, untwisted, c(y) = C sqrt(1 - (2 y / B)^2), zero at both tips. Its
    sections are at theta = pi j / (2 N), y = -(B/2) cos(theta), j = 0 ... 2 N: the nodes and the control
    points of the N cosine-spaced strips, so that each strip's chord is the ellipse's."""
    usage = "'planform' is 'elliptic span B m root_chord C m'"
    args = list(prop.args)
    words = [k for k, a in enumerate(args) if isinstance(a, syntax.Word) and a.text in ("span", "root_chord")]
    if not args or not isinstance(args[0], syntax.Word) or args[0].text != "elliptic" or len(words) != 2 or words[0] != 1:
        ctx.sink.error("E311", usage, (args[0] if args else prop.name).span)
        return None
    values = {}
    for start, end in ((words[0], words[1]), (words[1], len(args))):
        key = args[start].text
        if key in values:
            ctx.sink.error("E311", usage, args[start].span)
            return None
        values[key] = ctx.scalar(syntax.Property(args[start], tuple(args[start + 1:end]), prop.span), "length",
                                 "the span" if key == "span" else "the chord at the root")
    if None in values.values() or stations is None:
        return None
    span, root = values["span"], values["root_chord"]
    if not (span > 0 and root > 0):
        ctx.sink.error("E341", "an elliptic planform needs a positive span and root chord", prop.name.span)
        return None
    count = 2 * stations
    found = []
    for j in range(count + 1):
        theta = math.pi * j / count
        chord = 0.0 if j in (0, count) else root * math.sin(theta)
        found.append(model.Section((0.0, -0.5 * span * math.cos(theta), 0.0), chord, 0.0, prop.span,
                                   f"section {j + 1} of {count + 1} of the elliptic planform"))
    return found


def _section(ctx: Context, prop: syntax.Property) -> model.Section | None:
    """`section (x, y, z) UNIT chord NUMBER UNIT [twist NUMBER UNIT]`."""
    usage = "'section' is '(x, y, z) m chord C m', optionally followed by 'twist T deg'"
    args = list(prop.args)
    split = next((i for i, a in enumerate(args) if isinstance(a, syntax.Word) and a.text == "chord"), None)
    if split is None:
        ctx.sink.error("E311", usage, prop.name.span)
        return None
    point = ctx.values(args[:split], prop.name, coordinates.KINDS["cartesian"].pairs, "section point", allow_input=False)
    rest = args[split:]
    twist_at = next((i for i, a in enumerate(rest) if isinstance(a, syntax.Word) and a.text == "twist"), len(rest))
    chord = ctx.scalar(syntax.Property(rest[0], tuple(rest[1:twist_at]), prop.span), "length", "the chord of the section")
    twist = 0.0
    if twist_at < len(rest):
        twist = ctx.scalar(syntax.Property(rest[twist_at], tuple(rest[twist_at + 1:]), prop.span), "angle", "leading edge up, e.g. 'twist -2 deg'")
    if point is False or point is None or chord is None or twist is None:
        if point is None:
            ctx.sink.error("E311", usage, prop.name.span)
        return None
    return model.Section(point, chord, twist, prop.span, "")
