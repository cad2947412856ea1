"""Part of the plan stage: the sensor queries (kinds/queries.py, family "sensor"). Each reads its sensor
(the member of its binding, plan/wind.bind) with the geometry that the sensor's runtime class takes:

    image                  the point relative to the camera's frame, in its axes
    magnetic_field         the subject's origin in ECEF (the model's frame), its vector rotated into C
    sun_direction          the same, with the sun (topocentric), elevation and azimuth
    sun_angle              the sun's direction in the subject's axes, its angle from +z
    radial                 the station's origin and the subject's in ECEF (the station's Earth frame)
    slant_range, localizer_deviation, glide_slope_deviation
                           the subject relative to the station's frame, in its axes
    height_above_terrain   the subject relative to the terrain's frame, in its axes
    terrain_range          the same, and +z of the subject in the terrain's axes

A sensor is at its frame's origin, in its frame's axes (kinds/sensors.py).
"""

from __future__ import annotations

from .. import naming
from ..kinds import queries, sensors
from ..resolve import model
from .ir import VEC3, Assign, Call, Declare, Element, Field, FrameTag, Local, Loop, Make, Method, Number, Param, Return, T
from .poses import _apply, _rotated
from .records import _ZERO, Column, QueryPlan

_PLUS_Z = Make(VEC3, (Number(0.0), Number(0.0), Number(1.0)))


def sensor_query(self, query: model.Query) -> QueryPlan:
    """The query function of a sensor query (see the module's docstring)."""
    kind = queries.KINDS[query.kind]
    sensor = self.world.sensor(query.sensor)
    member = self.sensor_members[sensor.name]
    called = sensors.SENSORS[sensor.keyword].called
    subject, name = query.of, query.name
    parameters, variables, argument_columns, arguments = (), (), (), ()
    where, coordinates = f"O_{subject}", None
    if query.points:
        where, coordinates = f"points given in {subject} coordinates", Method(Element(Local("points"), (Local("i"),), subscript=True), "xyz")
    elif query.at is not None:
        coordinates, parameters, variables, argument_columns, arguments = self._point(query, subject)
        where = f"a point given in {subject} coordinates"

    def position(reference: str):
        """The subject's point relative to O_reference, in reference axes."""
        pose = self._relative(subject, reference)
        if coordinates is not None:
            return _apply(pose, coordinates)
        return _ZERO if pose.p is None else pose.p.expr

    def origin(frame: str, reference: str):
        pose = self._relative(frame, reference)
        return _ZERO if pose.p is None else pose.p.expr

    frame = sensor.frame
    by = f"{called} '{sensor.name}'"
    lines, at_tag = [], FrameTag(subject) if coordinates is None else T("PointOf", FrameTag(subject))
    if query.kind == "image":
        value, return_type = Method(member, "image", (position(frame),)), T("ImagePoint")
        description = f"image of {where} in {by}, on '{frame}': pixels, range, in front, in view"
    elif query.kind in ("magnetic_field", "sun_direction"):
        axes = query.in_frame
        local, record, reading, method = (("e", "MagneticElements", "MagneticFieldAt", "at") if query.kind == "magnetic_field"
                                          else ("s", "SunSeen", "SunDirectionAt", "seen_from"))
        lines.append(Declare(T(record), local, Method(member, method, (position(frame),))))
        return_type = T(reading, at_tag, FrameTag(axes))
        value = Make(return_type, (Local(local), _rotated(self._rotation(axes, frame), Field(Local(local), "ecef"))))
        what = "magnetic field (WMM2025)" if query.kind == "magnetic_field" else "direction of the sun"
        description = f"{what} at {where}, in {axes} axes, by {by}"
    elif query.kind == "sun_angle":
        seen = Field(Method(member, "seen_from", (position(frame),)), "ecef")
        value, return_type = Call("boresight_angle", (_rotated(self._rotation(subject, frame), seen),)), T("double")
        description = f"angle between the sun and +z of {subject} (a camera's boresight), by {by}"
    elif query.kind == "radial":
        earth = self.world.earth_of(frame)
        value = Method(member, "radial", (origin(frame, earth), position(earth)))
        return_type = T("double")
        description = f"magnetic bearing of {where} from {by} on '{frame}' (a radial)"
    else:
        method, what = {"slant_range": ("slant_range", "distance of {where} from {by}"),
                        "localizer_deviation": ("localizer_deviation", "angle of {where} right of the course of {by}"),
                        "glide_slope_deviation": ("glide_slope_deviation", "angle of {where} above the glide path of {by}"),
                        "height_above_terrain": ("height_above", "height of {where} above {by}, along the vertical"),
                        "terrain_range": ("range", "range along +z of {subject} from {where} to {by}")}[query.kind]
        args = (position(frame),)
        if query.kind == "slant_range":
            args = (_ZERO, position(frame))
        elif query.kind == "terrain_range":
            args = (position(frame), _rotated(self._rotation(frame, subject), _PLUS_Z))
        value, return_type = Method(member, method, args), T("double")
        description = what.format(where=where, by=by, subject=subject) + f", on '{frame}'"
    r = Local("r")
    if query.points:
        body = (Loop(Local("count"), tuple(lines) + (Assign(Element(Local("images"), (Local("i"),), subscript=True), value),)),)
        parameters = (Param(T("Point", FrameTag(subject)), "points", "const_pointer"), Param(T("size"), "count", "value"),
                      Param(return_type, "images", "pointer"))
        return QueryPlan(name, description, None, "", parameters, body, (), (), (), (), element_type=return_type)
    body = tuple(lines) + (Return(value),)
    return QueryPlan(name, description, return_type, naming.typedef(name), parameters, body, variables, argument_columns, arguments,
                     columns(name, kind, r))


def columns(name: str, kind, r) -> tuple[Column, ...]:
    """run's and describe's columns of a sensor query: its entry's readings of the result `r`."""
    out = []
    for suffix, unit, meaning, read in kind.readings:
        if not read:
            expr = r
        elif read.endswith("()"):
            expr = Method(r, read[:-2])
        else:
            expr = Field(r, read)
        out.append(Column(f"{name}.{suffix}" if suffix else name, unit, meaning, expr))
    return tuple(out)
