"""Part of stage 4, plan: the runtime binding of one aero element (worldc/aero/lifting_line.hpp).

For one `model.Aero` and its surfaces, decides the member names, the constant section data from which
the lifting line is built at construction (influence matrix computed and factorized once), and where
each surface's strips start. The per-step lines, which need the frame trees, are planned in `plan`.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import cpp, model

WAKE = {"fixed": "worldc::aero::fixed_wake", "aligned": "worldc::aero::aligned_wake"}
SPACING = {"cosine": "worldc::aero::cosine", "uniform": "worldc::aero::uniform"}


@dataclass(frozen=True)
class SurfacePlan:
    name: str
    aero: str  # the element it belongs to
    tag: str  # the C++ type that stands for the surface: surface::NAME
    offset: int  # index of its first strip in the element
    stations: int
    summary: str


@dataclass(frozen=True)
class AeroBinding:
    name: str
    member: str  # the worldc::aero::LiftingLine
    winds_member: str  # worldc::Vec3[strips]: the wind at each control point, this step
    data: tuple[str, ...]  # the source's anonymous namespace: each surface's sections, then the factory
    factory: str  # builds the lifting line from the sections (influence matrix factorized there)
    strips: int
    surfaces: tuple[SurfacePlan, ...]
    per_step: tuple[str, ...] = ()

    @property
    def initializer(self) -> str:
        return f"{self.factory}()"


def bind(element: model.Aero, surfaces: tuple[model.Surface, ...], member: str, winds_member: str) -> AeroBinding:
    data: list[str] = []
    plans: list[SurfacePlan] = []
    offset = 0
    for surface in surfaces:
        data.append(f"// surface '{surface.name}': quarter-chord point [m], chord [m], twist [rad], from tip to tip")
        data.append(f"const worldc::aero::Section sections_{surface.name}[] = {{")
        for section in surface.sections:
            point = ", ".join(cpp.double(v) for v in section.point)
            data.append(f"    {{{{{point}}}, {cpp.double(section.chord)}, {cpp.double(section.twist)}}},")
        data.append("};")
        summary = f"{surface.stations} strips, {surface.spacing} spacing, {len(surface.sections)} sections"
        plans.append(SurfacePlan(surface.name, element.name, f"surface::{surface.name}", offset, surface.stations, summary))
        offset += surface.stations
    # The surfaces' array points at the sections, so it is built in the factory: as namespace-scope data
    # it would be a writable (relocated) object, and the generated code keeps no writable static data.
    factory = f"make_aero_{element.name}"
    data.append(f"// aero '{element.name}': built once, when the View is; strips, spacing, lift slope [1/rad], zero-lift angle [rad]")
    data.append(f"worldc::aero::LiftingLine {factory}()")
    data.append("{")
    data.append("    const worldc::aero::SurfaceSpec surfaces[] = {")
    for surface in surfaces:
        data.append(f"        {{sections_{surface.name}, {len(surface.sections)}, {surface.stations}, {SPACING[surface.spacing]}, "
                    f"{cpp.double(surface.lift_slope)}, {cpp.double(surface.zero_lift_angle)}}},  // surface '{surface.name}'")
    data.append("    };")
    data.append(f"    return worldc::aero::LiftingLine(surfaces, {len(surfaces)}, {WAKE[element.wake]});")
    data.append("}")
    return AeroBinding(element.name, member, winds_member, tuple(data), factory, offset, tuple(plans))
