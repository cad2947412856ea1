"""Part of stage 2, resolve: the sensor declarations (`camera`, `magnetic_model`, `sun`, `station`,
`terrain`, each `KEYWORD NAME : FRAME`), from the syntax tree to `model.Sensor`, each parameter checked
against its model's entry in `kinds/sensors.py` as a wind field's is (resolve/wind.py), and a terrain's
grid file read.

Called through the declaration registry (kinds/declarations.py) with a `resolve_context.Context`.
Reports E350-E352 (models, frames, grid files) and, through the wind fields' parameter checks, E3xx
values and E321-E322 parameter sets.
"""

from __future__ import annotations

from . import model
from ..diagnostics import Note, suggest
from ..kinds import sensors
from ..read import syntax
from .context import Context
from .wind import model_parameters


def sensor(ctx: Context, entry, decl: syntax.Declaration, index: int) -> model.Sensor | None:
    """A sensor: its frame, its model (kinds/sensors.py) and the model's parameters."""
    kind = sensors.SENSORS[entry.keyword]
    name = decl.name.text
    owner = f"{kind.called} '{name}'"
    ok = decl.parent is not None and ctx.frame_ref(decl.parent, f"frame of {owner}")
    props, known = ctx.properties(decl, None, owner, "")
    ok = ok and known
    model_prop = props.pop("model", None)
    listed = ", ".join(kind.models)
    if model_prop is None:
        ctx.sink.error("E350", f"{owner} needs 'model KIND', one of {listed}", decl.name.span)
        return None
    word = ctx.single_word(model_prop, f"'model' names one {kind.called} model: {listed}")
    if word is None:
        return None
    spec = kind.models.get(word.text)
    if spec is None:
        hint = suggest(word.text, list(kind.models))
        ctx.sink.error("E350", f"unknown {kind.called} model '{word.text}'", word.span,
                       Note(f"did you mean '{hint}'?") if hint else Note(f"{kind.called} models are {listed}"))
        return None
    parameters = model_parameters(ctx, decl, props, spec, owner)
    if parameters is None:
        return None
    ok = ok and all(k in parameters for k in props)
    grid = None
    if spec.name == "grid" and "file" in parameters:
        from ..read import terraingrid  # only a world with a terrain grid reads one
        path = parameters["file"]
        data = ctx.attachments.get(path.text)
        if isinstance(data, str) or data is None:
            ctx.sink.error("E352", f"cannot read the terrain grid file '{path.text}': {data or 'not found'}", path.value_span)
            return None
        try:
            grid = terraingrid.parse_terrain_grid(data)
        except terraingrid.GridError as error:
            ctx.sink.error("E352", f"{path.text}:{error.line}:{error.column}: {error.message}", path.value_span)
            return None
    if not ok:
        return None
    return model.Sensor(name, decl.name.span, entry.keyword, decl.parent.text, decl.parent.span, spec.name, word.span,
                        parameters, index, grid)
