"""Part of stage 4, plan: the runtime binding of one aero element (worldc/aero/lifting_line.hpp).

For one `model.Aero` and its surfaces, decides the member names, the constant section data from which
the lifting line is built at construction (influence matrix computed and factorized once), and where
each surface's strips start. The per-step statements, which need the frame trees, and those of
World::reset for a surface's run-time parameters are planned in `aero_step`.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import naming
from ..resolve import model
from .ir import SurfaceTag


@dataclass(frozen=True)
class SurfacePlan:
    name: str
    aero: str  # the element it belongs to
    tag: SurfaceTag  # the type that stands for the surface
    offset: int  # index of its first strip in the element
    stations: int
    summary: str
    sections: tuple[model.Section, ...]  # from tip to tip: the constant data the lifting line is built from
    spacing: str  # cosine | uniform
    lift_slope: float  # [1/rad]
    zero_lift_angle: float  # [rad]
    incidence: float  # [rad]
    # lift_slope, zero_lift_angle, incidence: those that are run-time parameters (the values above are
    # their defaults, with which the lifting line is built)
    parameters: tuple[str, ...] = ()

    @property
    def data_name(self) -> str:
        return naming.sections_data(self.name)


@dataclass(frozen=True)
class AeroBinding:
    name: str
    member: str  # the lifting line
    winds_member: str  # Vec3[strips]: the wind at each control point, this step
    factory: str  # builds the lifting line from the sections (influence matrix factorized there)
    wake: str  # fixed | aligned
    strips: int
    surfaces: tuple[SurfacePlan, ...]
    per_step: tuple = ()
    on_reset: tuple = ()  # View::reset: the run-time parameters of its surfaces, set in the lifting line


def bind(element: model.Aero, surfaces: tuple[model.Surface, ...], member: str, winds_member: str) -> AeroBinding:
    plans: list[SurfacePlan] = []
    offset = 0
    for surface in surfaces:
        summary = f"{surface.stations} strips, {surface.spacing} spacing, {len(surface.sections)} sections"
        plans.append(SurfacePlan(surface.name, element.name, SurfaceTag(surface.name), offset, surface.stations, summary,
                                 surface.sections, surface.spacing, surface.lift_slope, surface.zero_lift_angle,
                                 surface.incidence, surface.parameters))
        offset += surface.stations
    # The surfaces' array points at the sections, so it is built in the factory: as namespace-scope data
    # it would be a writable (relocated) object, and the generated code keeps no writable static data.
    return AeroBinding(element.name, member, winds_member, naming.aero_factory(element.name), element.wake, offset, tuple(plans))

