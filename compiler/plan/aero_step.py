"""Part of the plan stage: each aero element's lifting line stepped in the flow: the new sections of its
deforming surfaces, the wind of every field at its control points, its twist relative to the Earth frame;
and the run-time parameters of its surfaces, which World::reset sets in the lifting line.
"""

from __future__ import annotations

import dataclasses

from .. import naming
from ..kinds import units
from ..resolve import aero as resolve_aero
from ..resolve import model
from .aero import AeroBinding, bind
from .ir import (TWIST, VEC3, Assign, Braced, Call, Comment, Declare, Do, Element, Field, Input, Integer, Local, Loop, Make,
                 Member, Method, Number, T, Text, Variable, Word)
from .poses import _apply, _rotated
from .records import _ZERO, Check, Column, InputGroup, check_call


class AeroPlanning:
    """Each aero element's lifting line, bound at construction and stepped in the flow each step."""

    def _aero_binding(self, element: model.Aero) -> AeroBinding:
        name = element.name
        line, winds = naming.lifting_line(name)
        return bind(element, self.world.surfaces_of(name), self._name(line), self._name(winds))

    def _aero_step(self, element: model.Aero, groups, defaults, columns, checks) -> AeroBinding:
        """Each step of an aero element's lifting line: the new sections of its deforming surfaces, the
        wind of every field at each control point and the element's twist relative to the Earth frame,
        then the solves in the full and the mean flow."""
        name = element.name
        binding = self.aero_bindings[name]
        line = Member(binding.member)
        lines: list = []
        for index, surface in enumerate(self.world.surfaces_of(name)):
            if surface.shape_input:
                lines += self._surface_shape(surface, index, binding, groups, defaults, columns, checks)
        i, w = Local("i"), Local("w")
        loop: list = []
        if self.world.winds:
            loop += [Declare(VEC3, "p", Field(Method(line, "strip", (i,)), "control_point"), reference=True),
                     Declare(VEC3, "w", _ZERO, const=False)]
        for wind in self.world.winds:
            pose = self._relative(name, wind.frame)
            local = _apply(pose, Local("p"))
            loop.append(Assign(w, _rotated(self._rotation(name, wind.frame), Method(self.wind_members[wind.name], "at", (local,))),
                               "+", f"wind '{wind.name}'"))
        loop.append(Assign(Element(Member(binding.winds_member), (i,), subscript=True), w if self.world.winds else _ZERO))
        lines.append(Loop(Integer(binding.strips), tuple(loop)))
        top = self._twist_lca(name, self.earth)
        if top == self.earth:  # the element's own twist, already at its origin
            twist = self._twist(top, name) or Make(TWIST)
        else:
            _, twist = self._point_velocity(name, self.earth, self._origin(top, name))
        rotate = self._rotation(name, top)
        motion = twist if rotate is None else Method(twist, "rotated", (rotate,))
        density = element.density
        if density.kind == "input":
            groups.append(InputGroup(name, (Variable(T("double"), "density", "air density [kg/m^3]"),)))
            value = Input((name, "density"))
            columns.append(Column(f"{name}.density", "kg/m^3", f"air density (aero element '{name}')", value))
            checks.append(Check(check_call("density", value, name, "density")))
        elif density.kind == "parameter":  # a run-time parameter (World::reset), read each step
            self.parameter_groups.append(InputGroup(name, (Variable(T("double"), "density", "air density [kg/m^3]"),)))
            self._parameter(f"{name}.density", "kg/m^3", f"air density (aero element '{name}')", "density", Number(density.values[0]))
            value = Field(Field(Member("parameters_"), name), "density")
        else:
            value = Number(density.values[0])
        lines.append(Do(Method(line, "step", (Member(binding.winds_member), motion, value))))
        on_reset = []
        for index, surface in enumerate(binding.surfaces):
            on_reset += self._surface_parameters(surface, index, line)
        return dataclasses.replace(binding, per_step=tuple(lines), on_reset=tuple(on_reset))

    def _surface_parameters(self, surface, index: int, line: Member) -> list:
        """A surface's run-time parameters (SURFACE.lift_slope, .zero_lift_angle, .incidence): their
        fields, checks and defaults, and the statement of View::reset that sets all three in the lifting
        line (the constant ones as numbers)."""
        if not surface.parameters:
            return []
        name = surface.name
        fields, values = [], []
        for spec in resolve_aero.LIFT:
            default = getattr(surface, spec.name)
            if spec.name not in surface.parameters:
                values.append(Number(default))
                continue
            unit = units.SI_UNIT[spec.kind]
            fields.append(Variable(T("double"), spec.name, f"{spec.meaning} [{unit}]"))
            self._parameter(f"{name}.{spec.name}", unit, f"{spec.meaning} (surface '{name}')", spec.domain, Number(default))
            values.append(Field(Field(Member("parameters_"), name), spec.name))
        self.parameter_groups.append(InputGroup(name, tuple(fields)))
        return [Comment(f"surface '{name}': lift slope [1/rad], zero-lift angle [rad], incidence [rad]"),
                Do(Method(line, "set_lift", (Integer(index), *values)))]

    def _surface_shape(self, surface: model.Surface, index: int, binding, groups, defaults, columns, checks) -> list:
        """`shape input`: one input per section (the declared section by default), checked, and the
        lifting line reshaped to them before the step's winds are evaluated at its control points."""
        name = surface.name
        fields, sections = [], []
        for k, section in enumerate(surface.sections, start=1):
            field = naming.section_input(k)
            fields.append(Variable(T("Section"), field, f"section {k}: quarter-chord point [m], chord [m], twist [rad]"))
            values = tuple(Number(v) for v in (*section.point, section.chord, section.twist))
            defaults.append(Assign(Field(Member(name), field), Call("aero_section", values)))
            for component, unit, path in (("x", "m", ("quarter_chord", "x")), ("y", "m", ("quarter_chord", "y")),
                                          ("z", "m", ("quarter_chord", "z")), ("chord", "m", ("chord",)), ("twist", "rad", ("twist",))):
                what = "chord" if component == "chord" else "twist (leading edge up)" if component == "twist" else f"{component} of the quarter-chord point"
                read = Input((name, field, *path))
                columns.append(Column(f"{name}.{field}.{component}", unit, f"{what} of section {k} (surface '{name}')", read))
                domain = "chord" if component == "chord" else "angle" if component == "twist" else "length"
                checks.append(Check(check_call(domain, read, name, f"{field}.{component}")))
            sections.append(Input((name, field)))
        # Sections within their domains can still make no surface (a zero span, a strip along x).
        checks.append(Check(Call("aero_check_shape", (Local(naming.shape_array(name, check=True)), Integer(len(sections)), Integer(surface.stations),
                                                       Word("aero", surface.spacing), Text(name), Local("status"))),
                            (Declare(T("Section"), naming.shape_array(name, check=True), Braced(tuple(sections)), array=True),)))
        groups.append(InputGroup(name, tuple(fields)))
        return [Comment(f"surface '{name}': its sections this step"),
                Declare(T("Section"), naming.shape_array(name), Braced(tuple(sections)), array=True),
                Do(Method(Member(binding.member), "reshape", (Integer(index), Local(naming.shape_array(name)))))]
