"""Part of the plan stage: how each wind field of the model becomes runtime calls.

For one `model.Wind`: its parameters as expressions (constants as numbers, inputs read from the step's
Inputs), bound by its model's entry in `wind_models` into a constructor argument and statements, which
run once at construction or, for a field with inputs, each step; its input fields, CSV columns and the
headers its code needs; and the constant data of a gridded field.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import naming
from ..resolve import model
from ..kinds import units
from ..kinds import wind_models
from .ir import VEC3, Call, Input, Make, Member, Number, T, Variable


@dataclass(frozen=True)
class WindBinding:
    name: str
    member: str
    headers: tuple[str, ...]  # the runtime headers that declare what the statements use
    model: str
    frame: str
    initializer: object  # constructor argument in the View's initializer list (None for the default)
    construction: tuple  # statements in the View's constructor (fields with constant parameters)
    per_step: tuple  # statements in View::step (fields with inputs, or with state)
    input_fields: tuple  # plan.Variable of inputs::NAME
    columns: tuple[tuple[str, str, str, str], ...]  # (CSV column / member path, unit, meaning, domain)
    data_name: str  # the constant array of a gridded field ('' when none)
    data: tuple[float, ...]  # its values, u, v, w per node


def bind(wind: model.Wind, member: str) -> WindBinding:
    spec = wind_models.MODELS[wind.model]
    params = wind.parameters
    headers = spec.headers[spec.group(params)]
    fields, columns = [], []
    field = Member(member)

    def value(name: str):
        parameter = params[name]
        shape = spec.parameter(name)
        if parameter.kind == "input":
            read = Input((wind.name, name))
            return Call("to_vec3", (read,)) if shape.shape == "vector" else read
        if shape.shape == "vector":
            return Make(VEC3, tuple(Number(v) for v in parameter.values))
        return Number(parameter.values[0])

    for parameter in spec.parameters:
        given = params.get(parameter.name)
        if given is None or given.kind != "input":
            continue
        unit = units.SI_UNIT[parameter.unit]
        if parameter.shape == "vector":
            fields.append(Variable(T("cartesian"), parameter.name, f"{parameter.meaning} [{unit}]"))
            columns += [(f"{wind.name}.{parameter.name}.{c}", unit, f"{c} of {parameter.meaning}", parameter.domain) for c in "xyz"]
        else:
            fields.append(Variable(T("double"), parameter.name, f"{parameter.meaning} [{unit}]"))
            columns.append((f"{wind.name}.{parameter.name}", unit, parameter.meaning, parameter.domain))

    initializer, statements = spec.bind(wind, value, field)
    data_name, data = (naming.grid_data(wind.name), tuple(wind.grid.values)) if wind.grid is not None else ("", ())
    has_input = any(p.kind == "input" for p in params.values())
    construction, per_step = ((), statements) if has_input else (statements, ())
    return WindBinding(wind.name, member, tuple(headers), wind.model, wind.frame, initializer, tuple(construction), tuple(per_step),
                       tuple(fields), tuple(columns), data_name, data)
