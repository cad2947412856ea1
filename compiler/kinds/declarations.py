"""Declaration kinds: the words that start a declaration (`world`, `frame`, `wind`, `wind_model`, `aero`,
`surface`, `query`). One record per kind holds its form, what its name is called in messages, the properties its
body takes and the function that resolves it. Read by resolve (E201, E209, E207, the names) and the
reference's tables (dsl/REFERENCE.md §1.2, §8.2)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..resolve import aero as resolve_aero
from ..resolve import frames as resolve_frames
from ..resolve import query as resolve_query
from ..resolve import sensor as resolve_sensor
from ..resolve import user_wind as resolve_user_wind
from ..resolve import wind as resolve_wind
from . import sensors


@dataclass(frozen=True)
class DeclarationKind:
    keyword: str
    form: str  # its first line, for E201's note: 'frame NAME : PARENT'
    called: str  # what its name is called in messages ("wind field"); also the key of its derived C++ names
    parent: bool  # 'NAME : PARENT' (E209 without one, or with one when False)
    body: bool  # takes indented property lines
    definition: bool  # 'NAME = ...'
    properties: tuple[str, ...] | None  # the property names of its body; None: checked by the resolver (a wind's model)
    listing: str  # E207's note when no known property is close to an unknown one
    resolver: Callable  # resolver(context, kind, declaration, index) -> the model's record, or None after an error
    shares_names: bool = True  # its name is one of the file's names (E202); the world's is not
    repeated: tuple[str, ...] = ()  # properties that may be given more than once
    is_frame: bool = False  # declares a frame of the pose tree (an aero element is one), in source order among them


def _listing(what: str, properties: tuple[str, ...]) -> str:
    return f"{what} " + ", ".join(properties)


_FRAME = ("position", "orientation", "twist_parent", "ellipsoid", "velocity", "angular_velocity")
_WIND_MODEL = ("header", "type", "parameter", "input")
_AERO = ("position", "orientation", "density", "wake", "reference_area", "reference_span", "reference_chord")
_SURFACE = ("section", "geometry", "planform", "reference", "lift_slope", "zero_lift_angle", "incidence", "stations", "spacing",
            "shape")

KINDS: dict[str, DeclarationKind] = {
    k.keyword: k
    for k in (
        DeclarationKind("world", "world NAME", "world", parent=False, body=True, definition=False, properties=("earth", "max_step_rate"),
                        listing="a world's properties are 'earth FRAME' and 'max_step_rate FREQUENCY'", resolver=resolve_frames.world, shares_names=False),
        DeclarationKind("frame", "frame NAME : PARENT", "frame", parent=True, body=True, definition=False, properties=_FRAME,
                        listing=_listing("a frame's properties are", _FRAME), resolver=resolve_frames.frame, is_frame=True),
        DeclarationKind("wind", "wind NAME : FRAME", "wind field", parent=True, body=True, definition=False, properties=None,
                        listing="", resolver=resolve_wind.wind),
        DeclarationKind("wind_model", "wind_model NAME", "wind model", parent=False, body=True, definition=False,
                        properties=_WIND_MODEL, listing=_listing("the properties of wind_model are", _WIND_MODEL),
                        resolver=resolve_user_wind.wind_model, repeated=("parameter", "input")),
        DeclarationKind("aero", "aero NAME : FRAME", "aero element", parent=True, body=True, definition=False, properties=_AERO,
                        listing=_listing("the properties of aero are", _AERO), resolver=resolve_aero.aero, is_frame=True),
        DeclarationKind("surface", "surface NAME : AERO", "surface", parent=True, body=True, definition=False, properties=_SURFACE,
                        listing=_listing("the properties of surface are", _SURFACE), resolver=resolve_aero.surface,
                        repeated=("section",)),
        *(DeclarationKind(keyword, f"{keyword} NAME : FRAME", sensor.called, parent=True, body=True, definition=False, properties=None,
                          listing="", resolver=resolve_sensor.sensor) for keyword, sensor in sensors.SENSORS.items()),
        DeclarationKind("query", "query NAME = ...", "query", parent=False, body=False, definition=True, properties=(),
                        listing="", resolver=resolve_query.query),
    )
}


def forms() -> str:
    """"'world NAME', ... or 'query NAME = ...'": every declaration's form, for messages."""
    quoted = [f"'{k.form}'" for k in KINDS.values()]
    return ", ".join(quoted[:-1]) + " or " + quoted[-1]
