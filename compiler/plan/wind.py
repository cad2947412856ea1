"""Part of the plan stage: how each wind field of the model becomes runtime calls.

For one `model.Wind`: its parameters as expressions (constants as numbers, inputs read from the step's
Inputs, run-time parameters read from the View's Parameters), bound by its model's entry in
`wind_models` into a constructor argument and statements, which run once at construction, at each
World::reset for a field with run-time parameters, or each step for a field with inputs; the statements
that return a field with state to its initial state (at each reset); its input and parameter fields,
CSV columns and the headers its code needs; and the constant data of a gridded field.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import naming
from ..resolve import model
from ..kinds import units
from ..kinds import wind_models
from .ir import VEC3, Call, Field, Input, Integer, Make, Member, Number, T, Variable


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
    on_reset: tuple  # statements in View::reset: the initial state of a field with state, the
    # statements of a field with run-time parameters and no inputs
    input_fields: tuple  # plan.Variable of inputs::NAME
    columns: tuple[tuple[str, str, str, str], ...]  # (CSV column / member path, unit, meaning, domain)
    parameter_fields: tuple  # plan.Variable of parameters::NAME
    # (parameter / member path, unit, meaning, domain, its default as an expression)
    parameters: tuple[tuple[str, str, str, str, object], ...]
    data_name: str  # the constant array of a gridded field ('' when none)
    data: tuple[float, ...]  # its values, u, v, w per node
    type: object = None  # the member's type: the model's runtime class, or the wrapper of the user's type
    user_header: str = ""  # the header of a wind model written in C++, as named (relative to the .world file)
    on_clear: tuple = ()  # statements that empty the field's history of the steps, after View::reset's step
    timed: bool = False  # its steps read the step's time (Inputs::time)


def _user_type(wind: model.Wind):
    """The member of a wind model written in C++: the runtime's wrapper of the user's type, which names
    the interface when the type misses part of it (worldc/wind/user_field.hpp)."""
    inputs = any(q.input for q in wind.user.quantities)
    return T("UserWindFieldWithInputs" if inputs else "UserWindField", T("user", *wind.user.type))


def bind(wind: model.Wind | model.Sensor, member: str, pose_of=None, spec=None) -> WindBinding:
    """`pose_of(frame)`: (R, p), the pose of a frame relative to the field's, as expressions of the step,
    for a parameter that names a frame (a wake's shedding frame). A sensor (model.Sensor) is bound the
    same way, by its entry `spec` (kinds/sensors.py); its type names its keyword and model."""
    sensor = spec is not None
    spec = spec or wind_models.spec(wind)
    params = wind.parameters
    headers = spec.headers[spec.group(params)]
    fields, columns = [], []
    field = Member(member)

    parameter_fields, parameter_rows = [], []

    def constant(shape, values):
        if shape.shape == "vector":
            return Make(VEC3, tuple(Number(v) for v in values))
        return Integer(int(values[0]), "unsigned_long") if shape.shape == "integer" else Number(values[0])

    def value(name: str):
        parameter = params[name]
        shape = spec.parameter(name)
        if parameter.kind == "frame":
            return pose_of(parameter.text)
        if parameter.kind == "input":
            read = Input((wind.name, name))
            return Call("to_vec3", (read,)) if shape.shape == "vector" else read
        if parameter.kind == "parameter":
            read = Field(Field(Member("parameters_"), wind.name), name)
            return Call("to_vec3", (read,)) if shape.shape == "vector" else read
        return constant(shape, parameter.values)

    for parameter in spec.parameters:
        given = params.get(parameter.name)
        if given is None or given.kind not in ("input", "parameter"):
            continue
        unit = units.SI_UNIT[parameter.unit]
        into = fields if given.kind == "input" else parameter_fields
        if parameter.shape == "vector":
            into.append(Variable(T("cartesian"), parameter.name, f"{parameter.meaning} [{unit}]"))
            rows = [(f"{wind.name}.{parameter.name}.{c}", unit, f"{c} of {parameter.meaning}", parameter.domain, k)
                    for k, c in enumerate("xyz")]
        else:
            kind = "unsigned_long" if parameter.shape == "integer" else "double"
            into.append(Variable(T(kind), parameter.name, f"{parameter.meaning}" + (f" [{unit}]" if parameter.shape != "integer" else "")))
            rows = [(f"{wind.name}.{parameter.name}", unit, parameter.meaning, parameter.domain, 0)]
        if given.kind == "input":
            columns += [row[:4] for row in rows]
        else:  # with its default: the component's value, or the number or seed
            parameter_rows += [(*row[:4], Number(given.values[row[4]]) if parameter.shape == "vector" else constant(parameter, given.values))
                               for row in rows]

    initializer, statements = spec.bind(wind, value, field)
    data_name = (naming.terrain_data if sensor else naming.grid_data)(wind.name) if wind.grid is not None else ""
    data = tuple(wind.grid.values) if wind.grid is not None else ()
    has_input = any(p.kind == "input" for p in params.values())
    has_parameter = any(p.kind == "parameter" for p in params.values())
    if spec.step is not None:  # its inputs are bound apart: the rest never runs each step
        per_step = tuple(spec.step(wind, value, field))
        construction, on_reset = ((), statements) if has_parameter else (statements, ())
    else:
        construction, per_step, on_reset = ((), statements, ()) if has_input else ((), (), statements) if has_parameter else (statements, (), ())
    initial = spec.reset(wind, value, field) if spec.reset is not None else []
    return WindBinding(wind.name, member, tuple(headers), wind.model, wind.frame, initializer, tuple(construction), tuple(per_step),
                       tuple(initial) + tuple(on_reset), tuple(fields), tuple(columns), tuple(parameter_fields),
                       tuple(parameter_rows), data_name, data,
                       T("sensor", wind.keyword, wind.model) if sensor else
                       _user_type(wind) if wind.user else T("wind", wind.model, *(spec.size(wind) if spec.size else ())),
                       wind.user.header if wind.user else "",
                       tuple(spec.clear(wind, value, field)) if spec.clear is not None else (), spec.timed)
