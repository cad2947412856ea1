"""The sensors and the sources they measure, one entry per declaration keyword (`camera`,
`magnetic_model`, `sun`, `station`, `terrain`), each with its models: their parameters (the records of
wind models, `wind_models.Parameter` and `wind_models.WindModel`, bound into runtime calls the same
way), the runtime class and headers, and how the parameters become calls (`bind`). Which queries read
a sensor is the query kinds' entries (`QueryKind.sensor`). Read by `resolve` (a declaration's model and
parameters), `plan` (the bindings), the emitter's spelling (the classes) and the reference's tables
(dsl/SENSORS.md).

Every sensor is at its frame's origin, with its frame's axes; one that looks (a camera, a lidar) looks
along +z of its frame, x right and y down (OpenCV's convention).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import naming
from ..plan.ir import Do, Integer, Local, Method, Number
from .wind_models import Parameter, WindModel


@dataclass(frozen=True)
class SensorKind:
    keyword: str  # the declaration's keyword
    called: str  # what its name is called in messages
    meaning: str
    earth: bool  # its frame must be an Earth frame ('ellipsoid wgs84': the model is written in ECEF)
    models: dict[str, WindModel]


def _camera(sensor, value, field):
    return None, [Do(Method(field, "set", tuple(value(p) for p in ("fx", "fy", "cx", "cy", "width", "height")))),
                  Do(Method(field, "set_distortion", tuple(value(p) for p in ("k1", "k2", "p1", "p2", "k3"))))]


def _magnetic(sensor, value, field):
    return None, [Do(Method(field, "set_date", (value("decimal_year"),)))]


def _sun(sensor, value, field):
    return None, [Do(Method(field, "set_time", (value("utc"),)))]


def _station(sensor, value, field):
    given = sensor.parameters
    statements = []
    if "magnetic_variation" in given:
        statements.append(Do(Method(field, "set_variation", (value("magnetic_variation"),))))
    if "glide_angle" in given:
        statements.append(Do(Method(field, "set_glide_angle", (value("glide_angle"),))))
    return None, statements


def _ray(value, field):
    return Do(Method(field, "set_ray", (value("tolerance"), value("max_range"))))


def _plane(sensor, value, field):
    return None, [Do(Method(field, "set_plane", (value("height"),))), _ray(value, field)]


def _sphere(sensor, value, field):
    return None, [Do(Method(field, "set_sphere", (value("radius"),))), _ray(value, field)]


def _hill(sensor, value, field):
    return None, [Do(Method(field, "set_hill", (value("height"), value("peak"), value("width")))), _ray(value, field)]


def _grid(sensor, value, field):
    grid = sensor.grid
    nx, ny = grid.size
    method = "set_grid" if grid.axes == "local" else "set_geodetic_grid"
    return None, [Do(Method(field, method, (Local(naming.terrain_data(sensor.name)), Integer(nx, "unsigned_long"),
                                            Integer(ny, "unsigned_long"), *(Number(v) for v in grid.origin + grid.spacing)))),
                  _ray(value, field)]


_PX = "pixel"
_DISTORTION = tuple(Parameter(name, "scalar", "dimensionless", False, what, domain="distortion", default=(0.0,))
                    for name, what in (("k1", "radial distortion coefficient of r^2"), ("k2", "radial distortion coefficient of r^4"),
                                       ("p1", "first tangential distortion coefficient"),
                                       ("p2", "second tangential distortion coefficient"),
                                       ("k3", "radial distortion coefficient of r^6")))
_RAY = (Parameter("tolerance", "scalar", "length", False, "a lidar range's tolerance", domain="ray_tolerance", default=(0.01,)),
        Parameter("max_range", "scalar", "length", False, "the farthest a lidar looks", domain="distance", default=(10000.0,)))
_VARIATION = Parameter("magnetic_variation", "scalar", "angle", False, "magnetic variation at the station, east positive",
                       domain="variation", default=(0.0,))


def _models(*models: WindModel) -> dict[str, WindModel]:
    return {m.name: m for m in models}


def _station_model(name: str, meaning: str, *parameters: Parameter) -> WindModel:
    return WindModel(name, meaning, parameters, ((),), "worldc::sensors::Station", (("worldc/sensors/navaid.hpp",),), _station)


SENSORS: dict[str, SensorKind] = {
    s.keyword: s
    for s in (
        SensorKind("camera", "camera", "a camera's image of points: pinhole with Brown-Conrady distortion", False, _models(
            WindModel("brown_conrady", "a pinhole camera with Brown-Conrady radial and tangential distortion (OpenCV's model)", (
                Parameter("fx", "scalar", _PX, False, "focal length along u", domain="focal_length"),
                Parameter("fy", "scalar", _PX, False, "focal length along v", domain="focal_length"),
                Parameter("cx", "scalar", _PX, False, "u of the principal point", domain="pixel"),
                Parameter("cy", "scalar", _PX, False, "v of the principal point", domain="pixel"),
                Parameter("width", "scalar", _PX, False, "image width", domain="image_size"),
                Parameter("height", "scalar", _PX, False, "image height", domain="image_size"),
                *_DISTORTION,
            ), (("fx", "fy", "cx", "cy", "width", "height"),), "worldc::sensors::Camera", (("worldc/sensors/camera.hpp",),), _camera),
        )),
        SensorKind("magnetic_model", "magnetic model", "the Earth's main magnetic field", True, _models(
            WindModel("wmm2025", "the World Magnetic Model 2025 (NOAA NCEI and BGS), valid from 2025.0 to 2030.0", (
                Parameter("decimal_year", "scalar", "dimensionless", True, "the date, as a decimal year (2027.5: 1 July 2027)",
                          domain="wmm2025_date"),
            ), (("decimal_year",),), "worldc::sensors::MagneticModel", (("worldc/sensors/magnetic.hpp", "worldc/sensors/magnetic_field_at.hpp"),), _magnetic),
        )),
        SensorKind("sun", "sun", "the sun's direction", True, _models(
            WindModel("almanac", "the Astronomical Almanac's low-precision solar coordinates, 1950 to 2050", (
                Parameter("utc", "scalar", "time", True, "UTC, as POSIX seconds since 1970-01-01T00:00:00 UTC", domain="utc"),
            ), (("utc",),), "worldc::sensors::Sun", (("worldc/sensors/sun.hpp", "worldc/sensors/sun_direction_at.hpp"),), _sun),
        )),
        SensorKind("station", "station", "a radio navigation aid", False, _models(
            _station_model("vor", "a VOR: the radial (magnetic bearing from the station)", _VARIATION),
            _station_model("dme", "a DME: the slant range"),
            _station_model("tacan", "a TACAN, on the ground or on an aircraft (air to air): range and bearing", _VARIATION),
            _station_model("vortac", "a VOR and a TACAN at one site: radial and range", _VARIATION),
            _station_model("localizer", "an ILS localizer: the angle off the course, in the station's x-y plane"),
            _station_model("glide_slope", "an ILS glide slope: the angle above the glide path", Parameter(
                "glide_angle", "scalar", "angle", False, "the glide path's angle above the station's x-y plane",
                domain="glide_angle", default=(3.0 * math.pi / 180.0,))),
        )),
        SensorKind("terrain", "terrain", "the ground below and ahead: radar altimeter and lidar", False, _models(
            WindModel("plane", "a level plane of the terrain's frame", (
                Parameter("height", "scalar", "length", False, "its height above the frame's x-y plane (-z)", domain="length"),
                *_RAY), (("height",),), "worldc::sensors::Terrain", (("worldc/sensors/terrain.hpp",),), _plane),
            WindModel("sphere", "a sphere centred at the terrain frame's origin", (
                Parameter("radius", "scalar", "length", False, "its radius", domain="distance"),
                *_RAY), (("radius",),), "worldc::sensors::Terrain", (("worldc/sensors/terrain.hpp",),), _sphere),
            WindModel("hill", "a Gaussian hill on a plane: h = height + peak exp(-(x^2 + y^2) / (2 width^2))", (
                Parameter("height", "scalar", "length", False, "the plane's height above the frame's x-y plane (-z)", domain="length"),
                Parameter("peak", "scalar", "length", False, "the hill's height above the plane", domain="length"),
                Parameter("width", "scalar", "length", False, "the hill's standard deviation", domain="distance"),
                *_RAY), (("height", "peak", "width"),), "worldc::sensors::Terrain", (("worldc/sensors/terrain.hpp",),), _hill),
            WindModel("grid", "elevations on a grid from a file, interpolated bilinearly (local or geodetic axes)", (
                Parameter("file", "file", "", False, "the terrain grid file, relative to the .world file"),
                *_RAY), (("file",),), "worldc::sensors::Terrain", (("worldc/sensors/terrain.hpp",),), _grid),
        )),
    )
}


def spec(sensor) -> WindModel:
    """The entry of a sensor's model."""
    return SENSORS[sensor.keyword].models[sensor.model]
