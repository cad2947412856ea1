"""Part of the plan stage: the per-step inputs of the moving frames (their fields, run's columns, checks
and the statements that turn them into edges) and the points of queries.
"""

from __future__ import annotations


from .. import naming
from ..kinds import coordinates, orientations
from ..kinds.units import SI_UNIT
from ..resolve import model
from .ir import (MAT3, VEC3, Assign, Call, Do, Field, FrameTag, Input, Local, Make, Member, Method, Number, Param, T, Text, Type, Variable)

from .records import Check, Column, EdgeUpdate, InputGroup, _literal_position, _stored, check_call
from .poses import _Part, _Pose


class InputPlanning:
    """Inputs and query points (see the module's docstring)."""

    def _inputs(self, order: list[model.Frame]):
        groups: list[InputGroup] = []
        defaults: list = []
        columns: list[Column] = []
        checks: list[Check] = []
        edges: list[Variable] = []
        updates: list[EdgeUpdate] = []
        for frame in order:
            name = frame.name
            fields: list[Variable] = []

            def scalar(field: str, unit: str, description: str, domain: str) -> None:
                """A column of the input, checked against `domain` ('' when a check of the whole field does it)."""
                read = Input((name, *field.split(".")))
                columns.append(Column(f"{name}.{field}", unit, description, read))
                if domain:
                    checks.append(Check(check_call(domain, read, name, field)))

            if frame.moving:
                parent = frame.pose_parent
                literal = self._literal(name)  # the constant part of the edge, if any

                def moving_part(type_: Type, what: str) -> _Part:
                    member = self._member(edges, type_, naming.pose_part(type_ == MAT3, parent, name),
                                          f"{what}, updated each step")
                    return _Part((parent, name), constant=False, expr=member)

                R, p = literal.R, literal.p
                statements: list = []
                ned = frame.orientation_is_input and frame.orientation.kind == "ned"
                if frame.position_is_input:
                    kind = frame.position.kind
                    fields.append(Variable(T(kind), "position", _position_comment(frame)))
                    for c in coordinates.KINDS[kind].components:
                        scalar(f"position.{c.name}", SI_UNIT[c.unit], f"{c.name} of O_{name} relative to {frame.pose_parent} ({kind})", c.domain)
                    p = moving_part(VEC3, f"position of O_{name} relative to O_{parent}, in {parent} axes")
                    if ned:
                        # Position and NED axes from one sine and cosine of each angle.
                        R = moving_part(MAT3, f"orientation of '{name}' relative to '{parent}'")
                        statements.append(Do(Call("ned_frame_at", (Input((name, "position")), p.expr, R.expr)), "position, then north, east, down there"))
                    else:
                        statements.append(_stored(p.expr, f"{kind}.to_cartesian", Input((name, "position"))))
                if frame.orientation_is_input and not ned:
                    kind = frame.orientation.kind
                    fields.append(Variable(T(kind), "orientation", f"of {name} relative to {frame.pose_parent} ({kind})"))
                    quaternion = kind == "quaternion_wxyz"
                    R = moving_part(MAT3, f"orientation of '{name}' relative to '{parent}'")
                    for c in orientations.KINDS[kind].components:
                        scalar(f"orientation.{c.name}", SI_UNIT[c.unit], f"{c.name} of {name} relative to {frame.pose_parent} ({kind})", c.domain)
                    orientation = Input((name, "orientation"))
                    if quaternion:
                        checks.append(Check(Call("check_unit_quaternion", (orientation, Text(name), Text("orientation"), Local("status")))))
                        defaults.append(Assign(Field(Field(Member(name), "orientation"), "w"), Number(1.0)))
                        statements.append(_stored(R.expr, f"{kind}.to_rotation", Call("normalized", (orientation,))))
                    else:
                        statements.append(_stored(R.expr, f"{kind}.to_rotation", orientation))
                if frame.velocity is not None and frame.velocity.kind == "wgs84_rates":
                    # Its velocity in its NED axes, once per step: the twists and the transport rate read it.
                    v = self._member(edges, VEC3, naming.ned_velocity(name), f"velocity of O_{name} relative to {parent}, "
                                     "in its north, east, down axes, from the rates of its latitude, longitude and height")
                    position = Input((name, "position"))
                    statements.append(_stored(v, "ned_velocity_from_geodetic_rates", Field(position, "latitude"),
                                              Field(position, "height"), Input((name, "velocity"))))
                    self.ned_velocities[name] = v
                self.edge_poses[name] = _Pose(R, p)
                updates.append(EdgeUpdate(name, tuple(statements)))
            for which, unit, what in (("velocity", "m/s", f"of O_{name}"), ("angular_velocity", "rad/s", f"of {name}")):
                motion = frame.motion(which)
                if motion is not None and motion.kind == "wgs84_rates":
                    fields.append(Variable(T("GeodeticRates"), which, f"{what} relative to {frame.twist_parent}, as the rates "
                                           "of its latitude, longitude [rad/s] and height [m/s]"))
                    for component, rate_unit, domain in (("latitude", "rad/s", "angular_velocity"),
                                                         ("longitude", "rad/s", "angular_velocity"), ("height", "m/s", "velocity")):
                        scalar(f"{which}.{component}_rate", rate_unit, f"rate of the {component} {what} relative to "
                               f"{frame.twist_parent} (wgs84)", domain)
                    continue
                if motion is None or motion.kind != "input":
                    continue
                fields.append(Variable(T("cartesian"), which, f"{what} relative to {frame.twist_parent}, in {motion.in_frame} axes [{unit}]"))
                for component in "xyz":
                    scalar(f"{which}.{component}", unit, f"{component} of the {which.replace('_', ' ')} {what} relative to {frame.twist_parent}, in {motion.in_frame} axes",
                           which)
            if fields:
                groups.append(InputGroup(name, tuple(fields)))
        return groups, defaults, columns, checks, edges, updates

    def _point(self, query: model.Query, subject: str):
        """The `at` point of a query: (its coordinates in the subject frame, parameters, driver variables,
        CSV columns, call arguments)."""
        name = query.name
        if query.at.values is None:
            kind = query.at.kind
            variable = naming.argument(name, "at")
            # The query checks the Cartesian point it receives; run checks the coordinates of another kind
            # before converting them (a latitude beyond a pole would give a valid point).
            columns = tuple(Column(f"{name}.at.{c.name}", SI_UNIT[c.unit], f"{c.name} of the point in {subject} ({kind})",
                                   Field(Local(variable), c.name),
                                   None if kind == "cartesian" else
                                   check_call(c.domain, Field(Local(variable), c.name), name, f"at.{c.name}"))
                            for c in coordinates.KINDS[kind].components)
            argument = Make(T("Point", FrameTag(subject, qualified=True)), (Call(f"{kind}.to_cartesian", (Local(variable),)),))
            return (Method(Local("at"), "xyz"), (Param(T("Point", FrameTag(subject)), "at"),), (Variable(T(kind), variable),),
                    columns, (argument,))
        member = self._member(self.constants, VEC3, naming.query_point(name), f"the point of query '{name}', in {subject} coordinates",
                              (1, self.query_positions[name], 0, "point", "", ()))
        self.constant_init.append(_stored(member, *_literal_position(query.at.kind, query.at.values)))
        return member, (), (), (), ()


def _position_comment(frame: model.Frame) -> str:
    kind = frame.position.kind
    units = ", ".join(f"{c.name} [{SI_UNIT[c.unit]}]" for c in coordinates.KINDS[kind].components)
    return f"of O_{frame.name} relative to {frame.pose_parent}: {units}"
