"""Part of stage 2, resolve: `wind NAME : FRAME` declarations, from the syntax tree to `model.Wind`, with
each parameter checked against its model's entry in `wind_models` (constants in SI and in their
run-time domain) and a gridded field's file read.

Called through the declaration registry (kinds/declarations.py) with a `resolve_context.Context`.
Reports E208, E3xx values and units, E320-E322 models and parameters, E330-E331 grid files.
"""

from __future__ import annotations

import math

from ..kinds import domains, units
from . import model
from ..read import syntax
from ..kinds import wind_models
from ..read import windgrid
from ..diagnostics import Note, Span, suggest
from .context import Context, text


def wind(ctx: Context, entry, decl: syntax.Declaration, index: int) -> model.Wind | None:
    """A wind field: its frame, its model (wind_models) and the model's parameters."""
    name = decl.name.text
    ok = decl.parent is not None and ctx.frame_ref(decl.parent, f"frame of wind '{name}'")
    # The parameters depend on the model, so unknown ones are E322 below, not E207 here.
    props, known = ctx.properties(decl, entry.properties, f"wind '{name}'", entry.listing)
    ok = ok and known
    model_prop = props.pop("model", None)
    if model_prop is None:
        ctx.sink.error("E321", f"wind '{name}' needs 'model KIND', one of " + ", ".join(wind_models.MODELS), decl.name.span)
        return None
    known = [*wind_models.MODELS, *ctx.user_models]
    kind = ctx.single_word(model_prop, "'model' names one wind model: " + ", ".join(known))
    if kind is None:
        return None
    user = ctx.user_models.get(kind.text)
    spec = wind_models.user_model(user) if user is not None else wind_models.MODELS.get(kind.text)
    if spec is None:
        hint = suggest(kind.text, known)
        notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("wind models are " + ", ".join(known))]
        if kind.text in ctx.failed_models:
            notes = [Note("its 'wind_model' declaration has errors (above)")]
        ctx.sink.error("E320", f"unknown wind model '{kind.text}'", kind.span, *notes)
        return None
    parameters = model_parameters(ctx, decl, props, spec, f"wind '{name}'")
    if parameters is None:
        return None
    ok = ok and all(k in parameters for k in props)
    if "points" in parameters and spec.parameter("points").shape == "integers" and parameters["points"].values is not None:
        nodes = math.prod(int(v) for v in parameters["points"].values)
        if nodes > 2**24:
            ctx.sink.error("E310", f"the grid of wind '{name}' has {nodes} nodes; at most 2^24 = 16777216 (400 MB)",
                           parameters["points"].value_span)
            return None
    if spec.size is not None and "node_interval" in parameters and "duration" in parameters:
        nodes = wind_models.wake_nodes(parameters["duration"].values[0], parameters["node_interval"].values[0])
        if nodes > MAX_WAKE_NODES:
            ctx.sink.error("E310", f"wind '{name}' would keep {nodes:,} nodes, more than {MAX_WAKE_NODES:,}: a longer "
                           "'node_interval' or a shorter 'duration'", parameters["duration"].value_span)
            return None
    grid = None
    if user is None and spec.name == "grid" and "file" in parameters:
        path = parameters["file"]
        data = ctx.attachments.get(path.text)
        if isinstance(data, str) or data is None:
            ctx.sink.error("E330", f"cannot read the grid file '{path.text}': {data or 'not found'}", path.value_span)
            return None
        try:
            grid = windgrid.parse_grid(data)
        except windgrid.GridError as error:
            ctx.sink.error("E331", f"{path.text}:{error.line}:{error.column}: {error.message}", path.value_span)
            return None
    if not ok:
        return None
    return model.Wind(name, decl.name.span, decl.parent.text, decl.parent.span, spec.name, kind.span, parameters, index, grid, user)


def model_parameters(ctx: Context, decl: syntax.Declaration, props: dict, spec, owner: str):
    """The parameters of a declaration bound to a model entry (a wind field's, a sensor's), each checked
    against the entry, with the defaults of the optional ones not given: None after an error that
    drops the declaration (an incomplete or mixed set); the parameters that are themselves wrong are
    reported and left out (the caller drops the declaration). `owner`: "wind 'W'", for messages."""
    parameters: dict[str, model.WindParameter] = {}
    for key, prop in props.items():
        parameter = spec.parameter(key)
        if parameter is None:
            hint = suggest(key, [p.name for p in spec.parameters])
            listed = ", ".join(p.name for p in spec.parameters)
            notes = ([Note(f"did you mean '{hint}'?")] if hint else [Note(f"the parameters of {spec.name} are {listed}")] if listed
                     else [Note(f"the {spec.name} model has no parameters")])
            ctx.sink.error("E322", f"'{key}' is not a parameter of the {spec.name} model", prop.name.span, *notes)
            continue
        value = _wind_parameter(ctx, prop, parameter, owner)
        if value is None:
            continue
        parameters[key] = value
    given = set(parameters) | {k for k in props if spec.parameter(k)}
    optional = set(spec.optional())
    complete = [g for g in spec.groups if set(g) <= given]
    if not complete:
        closest = min(spec.groups, key=lambda g: len(set(g) - given))
        missing = [p for p in closest if p not in given]
        alternatives = " or ".join("(" + ", ".join(g) + ")" for g in spec.groups)
        ctx.sink.error("E321", f"{owner} ({spec.name}) needs " + ", ".join(f"'{m}'" for m in missing), decl.name.span,
                        Note(f"the {spec.name} model is defined by {alternatives}"))
        return None
    extra = sorted(given - set(complete[0]) - optional, key=lambda k: props[k].name.span.key())
    if extra:
        ctx.sink.error("E322", f"'{extra[0]}' does not go with ({', '.join(complete[0])}) in {owner}", props[extra[0]].name.span,
                        Note("give exactly one of " + " or ".join("(" + ", ".join(g) + ")" for g in spec.groups)))
        return None
    for parameter in spec.parameters:  # the defaults of the optional parameters not given
        if parameter.default is not None and parameter.name not in given:
            parameters[parameter.name] = model.WindParameter(parameter.name, "constant", parameter.default, None, decl.name.span,
                                                             decl.name.span)
    return parameters


MAX_WAKE_NODES = 100_000  # 20 MB of nodes, and a sum over 200,000 segments for each point


def _wind_parameter(ctx: Context, prop: syntax.Property, parameter, owner: str) -> model.WindParameter | None:
    """One parameter's value from its property line; `owner` names the declaration ("wind 'W'")."""
    args = prop.args
    key = prop.name.text
    first = args[0] if args else None
    if first is None:
        ctx.sink.error("E311", f"'{key}' needs a value: {parameter.meaning}", prop.name.span)
        return None
    if isinstance(first, syntax.Word) and first.text == "input":
        if not parameter.input:
            ctx.sink.error("E311", f"'{key}' of {owner} is a constant; it cannot be an input", first.span)
            return None
        if len(args) > 1:
            ctx.sink.error("E311", f"unexpected '{text(args[1])}' after 'input'", args[1].span)
            return None
        return model.WindParameter(key, "input", None, None, prop.name.span, first.span)
    if isinstance(first, syntax.Word) and first.text == "parameter":
        # A run-time parameter: fixed during a run, chosen per run (World::reset), its default after the word.
        if parameter.shape in ("word", "file") or parameter.fixed:
            ctx.sink.error("E311", f"'{key}' of {owner} is chosen at compile time; it cannot be a parameter", first.span)
            return None
        if len(args) == 1:
            ctx.sink.error("E311", f"'parameter' needs the default after it, e.g. '{key} parameter {_example(parameter)}'", first.span)
            return None
        if isinstance(args[1], syntax.Word) and args[1].text in ("input", "parameter"):
            ctx.sink.error("E311", f"the default of a parameter is a value, not '{args[1].text}'", args[1].span)
            return None
        default = _wind_parameter(ctx, syntax.Property(prop.name, args[1:], prop.span), parameter, owner)
        if default is None:
            return None
        return model.WindParameter(key, "parameter", default.values, default.text, prop.name.span, first.span)
    if parameter.shape == "frame":  # a frame's name: the plan gives the field its pose each step
        if len(args) != 1 or not isinstance(first, syntax.Word):
            ctx.sink.error("E311", f"'{key}' names one frame: {parameter.meaning}", first.span)
            return None
        if not ctx.frame_ref(first, f"'{key}' of {owner}"):
            return None
        return model.WindParameter(key, "frame", None, first.text, prop.name.span, first.span)
    if parameter.shape == "word":
        if len(args) != 1 or not isinstance(first, syntax.Word) or first.text not in parameter.words:
            ctx.sink.error("E311", f"'{key}' is one of " + ", ".join(parameter.words), first.span)
            return None
        return model.WindParameter(key, "word", None, first.text, prop.name.span, first.span)
    if parameter.shape == "file":
        if len(args) != 1 or not isinstance(first, syntax.String):
            ctx.sink.error("E311", f"'{key}' is a quoted file name, e.g. \"grid.txt\"", first.span)
            return None
        return model.WindParameter(key, "file", None, first.text, prop.name.span, first.span)
    if parameter.shape == "integer":
        if len(args) != 1 or not isinstance(first, syntax.Number) or not first.value.is_integer() or not 0 <= first.value < 2**63:
            ctx.sink.error("E311", f"'{key}' is a whole number from 0 to 2^63 - 1", first.span)
            return None
        return model.WindParameter(key, "constant", (first.value,), first.text, prop.name.span, first.span)
    if parameter.shape == "integers":  # three whole numbers, e.g. grid nodes (128, 64, 32)
        domain = domains.DOMAINS[parameter.domain]
        numbers = first.elements if isinstance(first, syntax.Tuple) else ()
        if (len(args) != 1 or len(numbers) != 3 or any(e.unit is not None or not e.number.value.is_integer()
                                                       or not domain.contains(e.number.value) for e in numbers)):
            ctx.sink.error("E311", f"'{key}' is three whole numbers in {domain.text}, e.g. (128, 64, 32)", first.span)
            return None
        return model.WindParameter(key, "constant", tuple(e.number.value for e in numbers), None, prop.name.span, first.span)
    if parameter.shape == "vector":
        components = (("x", parameter.unit), ("y", parameter.unit), ("z", parameter.unit))
        values = ctx.values(list(args), prop.name, components, f"{key} of {owner}", allow_input=False)
        if values is False or not _in_domain(ctx, values, parameter, key, first.span):
            return None
        return model.WindParameter(key, "constant", values, None, prop.name.span, first.span)
    # a scalar: NUMBER [UNIT]
    if not isinstance(first, syntax.Number) or len(args) > 2 or (len(args) == 2 and not isinstance(args[1], syntax.Word)):
        ctx.sink.error("E311", f"'{key}' is a number with its unit, or 'input'" if parameter.input else f"'{key}' is a number with its unit", first.span)
        return None
    unit = args[1] if len(args) == 2 else None
    element = syntax.Element(first, unit, first.span)
    factor = ctx.factor(unit, parameter.unit, key, element)
    if factor is None:
        return None
    value = first.value * factor
    if not math.isfinite(value):
        ctx.sink.error("E310", f"'{first.text}' is too large for a double", first.span)
        return None
    if not _in_domain(ctx, (value,), parameter, key, first.span):
        return None
    return model.WindParameter(key, "constant", (value,), None, prop.name.span, first.span)

def _example(parameter) -> str:
    return {"integer": "7", "vector": "(1, 2, 3) " + units.SI_UNIT[parameter.unit]}.get(
        parameter.shape, "1 " + units.SI_UNIT[parameter.unit])


def _in_domain(ctx: Context, values, parameter, key: str, span: Span) -> bool:
    """A constant wind parameter must lie in the domain that its inputs are checked against."""
    domain = domains.DOMAINS.get(parameter.domain)
    if domain is not None and not all(domain.contains(v) for v in values):
        ctx.sink.error("E310", f"'{key}' must lie in {domain.text}", span)
        return False
    return True

