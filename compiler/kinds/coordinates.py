"""Coordinate kinds: how a position (`position KIND ...`), a query's point (`at KIND ...`) and a
position query's result (`as KIND`) are given. One record per kind, read by resolve (the components
and their units), check (range rules), the plan (run-time struct, maker, conversion, readers) and the
reference's tables (dsl/REFERENCE.md §2.1, §6.2)."""

from __future__ import annotations

from dataclasses import dataclass

from .base import Component, Read, Reader


@dataclass(frozen=True)
class CoordinateKind:
    name: str
    components: tuple[Component, ...]
    runtime_type: str  # the POD that holds an input of this kind (worldc/types.hpp)
    maker: str  # the function that builds that POD from its components (worldc/make.hpp)
    to_cartesian: str  # the function from that POD to the Cartesian vector in the parent's axes
    reader: Reader  # a position query's result `as` this kind
    meaning: str  # what the values are, for the reference
    nonnegative: str = ""  # the component that a constant must not give negative (E310), if any
    geodetic: bool = False  # relative to an Earth-centred frame: its parent, subject or reference needs 'ellipsoid wgs84'

    @property
    def pairs(self) -> tuple[tuple[str, str], ...]:
        """(component, unit kind) of each component, in order."""
        return tuple((c.name, c.unit) for c in self.components)


_ELEVATION_WHY = ("an elevation is measured from the x-y plane; a polar angle from +z is given with "
                  "'spherical_polar (range, polar_angle, azimuth)'")
_POLAR_WHY = "a polar angle is measured from +z; an elevation from the x-y plane is given with 'spherical (range, azimuth, elevation)'"

KINDS: dict[str, CoordinateKind] = {
    k.name: k
    for k in (
        CoordinateKind(
            "cartesian",
            (Component("x", "length", "length"), Component("y", "length", "length"), Component("z", "length", "length")),
            "worldc::Cartesian", "worldc::cartesian", "worldc::to_vec3",
            Reader(tuple(Read(c, "length", c, call=True) for c in "xyz")),
            "x, y, z along the parent's axes"),
        CoordinateKind(
            "spherical",
            (Component("range", "length", "length"), Component("azimuth", "angle", "angle"), Component("elevation", "angle", "elevation", _ELEVATION_WHY)),
            "worldc::Spherical", "worldc::spherical", "worldc::cartesian_from_spherical",
            Reader(tuple(Read(c, u, c) for c, u in (("range", "length"), ("azimuth", "angle"), ("elevation", "angle"))), method="spherical"),
            "range, azimuth from x toward y, elevation toward +z", nonnegative="range"),
        CoordinateKind(
            # The physics (ISO 80000-2) form (r, theta, phi). Its own name, not an option of 'spherical', so that
            # a value's meaning never depends on a setting; 'range' as in 'spherical' (|v|: cylindrical's
            # 'radius' is the distance from the z axis), and a polar angle of its own domain, [0, pi].
            "spherical_polar",
            (Component("range", "length", "length"), Component("polar_angle", "angle", "polar_angle", _POLAR_WHY),
             Component("azimuth", "angle", "angle")),
            "worldc::SphericalPolar", "worldc::spherical_polar", "worldc::cartesian_from_spherical_polar",
            Reader(tuple(Read(c, u, c) for c, u in (("range", "length"), ("polar_angle", "angle"), ("azimuth", "angle"))),
                   method="spherical_polar"),
            "range, polar angle from +z, azimuth from x toward y", nonnegative="range"),
        CoordinateKind(
            "cylindrical",
            (Component("radius", "length", "length"), Component("azimuth", "angle", "angle"), Component("z", "length", "length")),
            "worldc::Cylindrical", "worldc::cylindrical", "worldc::cartesian_from_cylindrical",
            Reader(tuple(Read(c, u, c) for c, u in (("radius", "length"), ("azimuth", "angle"), ("z", "length"))), method="cylindrical"),
            "radius, azimuth from x toward y, z", nonnegative="radius"),
        CoordinateKind(
            "wgs84",
            (Component("latitude", "angle", "latitude", ""), Component("longitude", "angle", "angle"), Component("height", "length", "height")),
            "worldc::Geodetic", "worldc::geodetic", "worldc::ecef_from_geodetic",
            Reader(tuple(Read(c, u, c) for c, u in (("latitude", "angle"), ("longitude", "angle"), ("height", "length"))),
                   function="worldc::geodetic"),
            "geodetic latitude, longitude and height on the WGS-84 ellipsoid of an ECEF parent", geodetic=True),
    )
}


def domain(component: str, unit: str) -> str:
    """The run-time domain of a coordinate named `component` of unit kind `unit` (of any kind: a name
    means the same in every kind that has it)."""
    for kind in KINDS.values():
        for c in kind.components:
            if c.name == component and c.unit == unit:
                return c.domain
    raise KeyError((component, unit))
