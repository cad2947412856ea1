"""Part of the plan stage: how each wind field of the model becomes runtime calls.

For one `model.Wind`, decides the headers its code needs (from the model's entry in `wind_models`, per
alternative set of parameters), its constructor argument, the `set` (and, for turbulence, `step`)
statements with constants as numbers and inputs read from the per-step Inputs, the input fields and
CSV columns, and the constant data of a gridded field.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import model, units, wind_models
from .plan_ir import VEC3, Braced, Call, Declare, Do, Input, Integer, Local, Make, Member, Method, Number, T, Variable, Word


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
            fields.append(Variable(T("Cartesian"), parameter.name, f"{parameter.meaning} [{unit}]"))
            columns += [(f"{wind.name}.{parameter.name}.{c}", unit, f"{c} of {parameter.meaning}", parameter.domain) for c in "xyz"]
        else:
            fields.append(Variable(T("double"), parameter.name, f"{parameter.meaning} [{unit}]"))
            columns.append((f"{wind.name}.{parameter.name}", unit, parameter.meaning, parameter.domain))

    initializer = None
    data_name, data = "", ()
    if wind.model == "steady":
        velocity = value("velocity") if "velocity" in params else Call("wind_from", (value("speed"), value("from_azimuth")))
        statements = [Do(Method(field, "set", (velocity,)))]
    elif wind.model == "log_shear":
        statements = [Do(Method(field, "set", (value("w20"), value("roughness"), value("to_azimuth"))))]
    elif wind.model == "gust":
        if "design_velocity" in params:
            design = value("design_velocity")
        else:
            design = Call("eas_to_tas", (Call("cs25_design_gust_velocity", (value("reference_velocity"), value("alleviation"), value("gradient"))),
                                         value("density")))
        statements = [Do(Method(field, "set", (design, value("gradient"), value("start"), value("direction"))))]
    elif wind.model == "dryden":
        initializer = Integer(int(params["seed"].values[0]), "unsigned_long")
        sigma, scale = Local(f"sigma_{wind.name}"), Local(f"scale_{wind.name}")
        intensity = Braced(tuple(Method(v, c) for v in (sigma, scale) for c in "xyz"))
        statements = [Declare(VEC3, sigma.name, value("sigma")), Declare(VEC3, scale.name, value("scale")),
                      Declare(T("DrydenIntensity"), f"intensity_{wind.name}", intensity),
                      Do(Method(field, "step", (value("time_step"), value("airspeed"), Local(f"intensity_{wind.name}"))))]
        return WindBinding(wind.name, member, tuple(headers), wind.model, wind.frame, initializer, (), tuple(statements),
                           tuple(fields), tuple(columns), "", ())
    elif wind.model == "vortex_pair":
        initializer = Word("wind", params["profile"].text)
        span = value("span")
        if "circulation" in params:
            circulation = value("circulation")
        else:
            circulation = Call("initial_circulation", (value("mass"), Word("wind", "standard_gravity"), value("density"),
                                                       value("airspeed"), span))
        statements = [Do(Method(field, "set", (circulation, Call("vortex_spacing", (span,)), value("core_radius"))))]
    elif wind.model == "bow_wave":
        statements = [Do(Method(field, "set", (value("radius"), value("airspeed"))))]
    else:
        grid = wind.grid
        data_name = f"grid_{wind.name}"
        data = tuple(grid.values)
        nx, ny, nz = grid.size
        statements = [Do(Method(field, "set", (Local(data_name), Integer(nx), Integer(ny), Integer(nz),
                                               Make(VEC3, tuple(Number(v) for v in grid.origin)),
                                               Make(VEC3, tuple(Number(v) for v in grid.spacing)))))]
    has_input = any(p.kind == "input" for p in params.values())
    construction, per_step = ((), statements) if has_input else (statements, ())
    return WindBinding(wind.name, member, tuple(headers), wind.model, wind.frame, initializer, tuple(construction), tuple(per_step),
                       tuple(fields), tuple(columns), data_name, data)
