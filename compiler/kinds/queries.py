"""Query kinds: `query NAME = KIND of ... [CLAUSE ...]`. One record per kind holds its subject, the
clauses it takes and needs, why it refuses the others (E403), its usage (E402), its representations,
what check requires of it, and the key the planner dispatches on. Read by resolve, check, the plan and
the reference's tables (dsl/REFERENCE.md §5, §8.2; MOTION-AND-WIND.md; AERODYNAMICS.md)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from . import coordinates
from .base import Read, Reader

# Every clause, in the order messages list them; `at` and `from` take several words, the others one.
CLAUSES = ("of", "at", "relative_to", "moved_to", "in", "as", "from", "span", "length", "delayed", "by")
# span and length: NUMBER UNIT; delayed: NUMBER UNIT, or 'input up_to NUMBER UNIT'
LIST_CLAUSES = ("at", "from", "span", "length", "delayed")
# The frame clauses, in the order they are resolved, and what their frame is called in messages.
FRAME_ROLES = {"of": "subject", "relative_to": "reference", "moved_to": "target", "in": "expression frame"}
SUBJECTS = ("frame", "aero element", "surface")
PLANS = ("pose", "position", "orientation", "motion", "wrench", "wind", "aero", "sensor")
TWISTS = ("", "relative_to", "earth")


@dataclass(frozen=True)
class QueryKind:
    name: str
    subject: str  # what 'of' names: a frame, an aero element or a surface (E204, E407)
    allowed: tuple[str, ...]  # the clauses it takes
    required: tuple[str, ...]  # those it needs (E402)
    refused: tuple[tuple[str, str], ...]  # each clause it does not take, with why ('' for no reason given), E403
    usage: str  # its form, in E402's message
    plan: str  # the planner's family of this kind (PLANS)
    representations: tuple[str, ...] = ()  # its 'as' words, the first the default; () for one representation
    twists: str = ""  # whose twists must be known (E406): '' none, 'relative_to' of..reference, 'earth' of..Earth frame (E323)
    points: bool = False  # takes 'at points', a run-time array of points of its subject
    winds: bool = False  # reads the wind fields: W501 in a world without any
    # A quantity of the position family that is not the position itself: the runtime type it returns
    # (built from the position vector, of O_A or of the `at` point relative to O_B), the clauses whose
    # frames are that type's arguments, how describe and run read it, and its meaning for the header
    # ({where}: O_A or the point, {reference}: B).
    result: str = ""
    result_frames: tuple[str, ...] = ()
    reader: Reader | None = None
    meaning: str = ""
    types: tuple[tuple[str, str], ...] = ()  # the runtime types it introduces: (vocabulary name, C++ name)
    # A sensor query: the declaration keyword of the sensor that 'by' names (kinds/sensors.py), the models
    # of it that give this reading (() for all), and its columns: (suffix, unit, meaning, read), the read
    # a field or method of the result 'r' ('' for r itself, a number).
    sensor: str = ""
    models: tuple[str, ...] = ()
    readings: tuple[tuple[str, str, str, str], ...] = ()

    def refusal(self, clause: str) -> str:
        return dict(self.refused)[clause]


# A delayed query's history (worldc/history.hpp): the samples that hold its longest delay D at steps of
# 1 / f (f the world's max_step_rate), with one interval to spare: ceil(D f) + 2, D f rounded up past
# its rounding error (0.07 s at 100 Hz is 7.000000000000001). At most MAX_SAMPLES (E310).
MAX_SAMPLES = 1 << 20


def history_samples(delay: float, rate: float) -> int:
    return math.ceil(delay * rate * (1 - 1e-12)) + 2


def _refusals(kind: str, allowed: tuple[str, ...], in_why: str = "") -> tuple[tuple[str, str], ...]:
    """Why each clause that `kind` does not take is refused: the texts that E403 prints."""
    article = "an" if kind[0] in "aeiou" else "a"
    why = {"in": in_why,
           "at": "only position, velocity, twist and wrench queries take a point ('at')",
           "relative_to": "a wrench is not relative to a frame: 'moved_to FRAME' names the point it is reduced at",
           "moved_to": "only a wrench is moved to a frame's origin",
           "as": f"{article} {kind} has one representation: x, y, z in the axes of 'in'",
           "span": "only gust_rates differ the wind over a span", "length": "only gust_rates differ the wind over a length",
           "delayed": "its value depends on the wrench given at each call, which no history can hold",
           "by": "only a sensor's query names the sensor that reads it ('by')"}
    return tuple((clause, why.get(clause, "")) for clause in CLAUSES if clause not in allowed)


_AXES_OF_NONE = "an orientation relates two frames' axes and is expressed in none"
_PER_STRIP = "a spanwise distribution has one value per strip, in no axes"
_ORIENTATIONS = ("quaternion_wxyz", "euler321", "matrix")


def _kind(name, subject, allowed, required, usage, plan, in_why="", delayed=True, delayed_why="", **rest) -> QueryKind:
    """A kind's entry; every kind may be `delayed` (its value recorded each step) unless told otherwise."""
    allowed = allowed + ("delayed",) if delayed else allowed
    refused = _refusals(name, allowed, in_why)
    if delayed_why:
        refused = tuple((c, delayed_why if c == "delayed" else why) for c, why in refused)
    return QueryKind(name, subject, allowed, required, refused, usage, plan, **rest)


# A sensor's reading is not recorded: its flags and wrapped angles do not interpolate. The geometry may
# be delayed instead (a delayed position query), or the client keeps the readings it needs.
_NOT_RECORDED = "a sensor's reading keeps no history: delay the geometry it reads (a delayed position query)"
_FLAG, _PX, _M, _RAD, _T = "1", "px", "m", "rad", "T"


def _sensor(name, allowed, usage, sensor, readings, in_why="", **rest) -> QueryKind:
    """A sensor query's entry: of a frame, by a sensor ('by'), never delayed."""
    required = tuple(c for c in ("of", "in", "by") if c in allowed)
    kind = _kind(name, "frame", allowed, required, usage, "sensor", in_why, delayed=False, delayed_why=_NOT_RECORDED,
                 sensor=sensor, readings=readings, **rest)
    why = {"relative_to": "a sensor measures from its own frame, the frame of the sensor that 'by' names",
           "as": f"{'an' if name[0] in 'aeiou' else 'a'} {name} query has one set of readings"}
    return dataclasses.replace(kind, refused=tuple((c, why.get(c, text)) for c, text in kind.refused))


_NO_AXES = "it is a number, in no axes"


def _vector(unit: str, what: str) -> tuple[tuple[str, str, str, str], ...]:
    return tuple((c, unit, f"{c} of the {what}, in the axes of 'in'", f"{c}()") for c in "xyz")


KINDS: dict[str, QueryKind] = {
    k.name: k
    for k in (
        _kind("pose", "frame", ("of", "relative_to", "in", "as"), ("of", "relative_to", "in"),
              "'pose of A relative_to B in C [as quaternion_wxyz|euler321|matrix]'", "pose", representations=_ORIENTATIONS),
        # Every coordinate kind is a representation of a position (the registry's order, cartesian first).
        _kind("position", "frame", ("of", "at", "relative_to", "in", "as"), ("of", "relative_to", "in"),
              f"'position of A [at COORDINATES] relative_to B in C [as {'|'.join(coordinates.KINDS)}]'",
              "position", representations=tuple(coordinates.KINDS)),
        _kind("distance", "frame", ("of", "at", "relative_to"), ("of", "relative_to"),
              "'distance of A [at COORDINATES] relative_to B'", "position",
              result="Distance", result_frames=("of", "relative_to"), reader=Reader((Read("", "length", "value", call=True),)),
              meaning="distance of {where} from O_{reference}", types=(("Distance", "worldc::Distance"),)),
        _kind("orientation", "frame", ("of", "relative_to", "as"), ("of", "relative_to"),
              "'orientation of A relative_to B [as quaternion_wxyz|euler321|matrix]'", "orientation", _AXES_OF_NONE,
              representations=_ORIENTATIONS),
        _kind("velocity", "frame", ("of", "at", "relative_to", "in"), ("of", "relative_to", "in"),
              "'velocity of A [at COORDINATES] relative_to B in C'", "motion", twists="relative_to"),
        _kind("angular_velocity", "frame", ("of", "relative_to", "in"), ("of", "relative_to", "in"),
              "'angular_velocity of A relative_to B in C'", "motion", twists="relative_to"),
        _kind("twist", "frame", ("of", "at", "relative_to", "in"), ("of", "relative_to", "in"),
              "'twist of A [at COORDINATES] relative_to B in C'", "motion", twists="relative_to"),
        _kind("wrench", "frame", ("of", "at", "moved_to", "in"), ("of", "moved_to", "in"),
              "'wrench of A [at COORDINATES] moved_to B in C'", "wrench", delayed=False),
        _kind("wind", "frame", ("of", "at", "in", "from"), ("of", "in"),
              "'wind of A [at COORDINATES | at points] in C [from FIELD ...]'", "wind", points=True, winds=True),
        _kind("relative_wind", "frame", ("of", "at", "in", "from"), ("of", "in"),
              "'relative_wind of A [at COORDINATES | at points] in C [from FIELD ...]'", "wind", twists="earth", points=True,
              winds=True),
        _kind("gust_rates", "frame", ("of", "span", "length", "from"), ("of", "span", "length"),
              "'gust_rates of A span B length L [from FIELD ...]'", "wind", "the standard's rates are in the subject's axes (x along "
              "the flight path, y right, z down)", winds=True, types=(("GustRates", "worldc::GustRates"),)),
        _kind("aero_wrench", "aero element", ("of", "in"), ("of", "in"), "'aero_wrench of AERO in C'", "aero"),
        _kind("delta_wrench", "aero element", ("of", "in"), ("of", "in"), "'delta_wrench of AERO in C'", "aero"),
        _kind("mean_wind", "aero element", ("of", "in"), ("of", "in"), "'mean_wind of AERO in C'", "aero"),
        _kind("coefficients", "aero element", ("of",), ("of",), "'coefficients of AERO'", "aero",
              "coefficients are in the element's wind and body axes, by definition",
              types=(("Coefficients", "worldc::aero::Coefficients"),)),
        _kind("circulation", "surface", ("of",), ("of",), "'circulation of SURFACE'", "aero", _PER_STRIP),
        _kind("angle_of_attack", "surface", ("of",), ("of",), "'angle_of_attack of SURFACE'", "aero", _PER_STRIP),
        # --- sensors (kinds/sensors.py, dsl/SENSORS.md) ---
        _sensor("image", ("of", "at", "by"), "'image of A [at COORDINATES | at points] by CAMERA'", "camera", (
            ("u", _PX, "u of the image point (right)", "u"), ("v", _PX, "v of the image point (down)", "v"),
            ("range", _M, "distance from the camera's origin", "range"),
            ("in_front", _FLAG, "1 when in front of the camera (z > 0)", "in_front"),
            ("in_view", _FLAG, "1 when in front, inside the image and the distortion's valid radius", "in_view")),
            "a camera's image is in pixels", points=True, types=(("ImagePoint", "worldc::sensors::ImagePoint"),)),
        _sensor("magnetic_field", ("of", "in", "by"), "'magnetic_field of A in C by MAGNETIC_MODEL'", "magnetic_model", (
            *_vector(_T, "field"), ("north", _T, "X, north component", "north()"), ("east", _T, "Y, east component", "east()"),
            ("down", _T, "Z, down component", "down()"), ("declination", _RAD, "declination D, east positive", "declination()"),
            ("inclination", _RAD, "inclination I, down positive", "inclination()"),
            ("horizontal", _T, "horizontal intensity H", "horizontal()"), ("total", _T, "total intensity F", "total()")),
            types=(("MagneticFieldAt", "worldc::sensors::MagneticFieldAt"), ("MagneticElements", "worldc::sensors::MagneticElements"))),
        _sensor("sun_direction", ("of", "in", "by"), "'sun_direction of A in C by SUN'", "sun", (
            *_vector("1", "unit vector toward the sun"), ("elevation", _RAD, "elevation above the local horizontal", "elevation()"),
            ("azimuth", _RAD, "azimuth, clockwise from north", "azimuth()")),
            types=(("SunDirectionAt", "worldc::sensors::SunDirectionAt"), ("SunSeen", "worldc::sensors::SunSeen"))),
        _sensor("sun_angle", ("of", "by"), "'sun_angle of A by SUN'", "sun", (
            ("", _RAD, "angle between the sun and +z of the subject (a camera's boresight)", ""),), _NO_AXES),
        _sensor("radial", ("of", "by"), "'radial of A by STATION'", "station", (
            ("", _RAD, "magnetic bearing from the station, [0, 2 pi)", ""),), _NO_AXES, models=("vor", "tacan", "vortac")),
        _sensor("slant_range", ("of", "by"), "'slant_range of A by STATION'", "station", (
            ("", _M, "distance from the station", ""),), _NO_AXES, models=("dme", "tacan", "vortac")),
        _sensor("localizer_deviation", ("of", "by"), "'localizer_deviation of A by STATION'", "station", (
            ("", _RAD, "angle right of the course, in the station's x-y plane", ""),), _NO_AXES, models=("localizer",)),
        _sensor("glide_slope_deviation", ("of", "by"), "'glide_slope_deviation of A by STATION'", "station", (
            ("", _RAD, "angle above the glide path", ""),), _NO_AXES, models=("glide_slope",)),
        _sensor("height_above_terrain", ("of", "by"), "'height_above_terrain of A by TERRAIN'", "terrain", (
            ("", _M, "height above the terrain below, along the vertical", ""),), _NO_AXES),
        _sensor("terrain_range", ("of", "by"), "'terrain_range of A by TERRAIN'", "terrain", (
            ("", _M, "range along +z of the subject to the terrain (NaN: none within max_range)", ""),), _NO_AXES),
    )
}
