"""Part of the plan stage: the query functions by family (compiler/kinds/queries.py: QueryKind.plan), with
their run-time argument checks and run's columns.
"""

from __future__ import annotations

import dataclasses
import functools

from .. import naming
from ..kinds import coordinates, orientations, queries
from ..kinds.units import SI_UNIT
from ..resolve import model
from .ir import (TWIST, VEC3, Assign, Binary, Call, Comment, Declare, Do, Element, Field, FrameTag, Integer, Local, Loop, Make, Member, Method, Number, Param, Return, T, Transposed, UnlessOk, Variable)

from .records import _ONE, _ZERO, Column, QueryPlan, check_call
from .poses import _applied, _apply, _called, _Part, _Pose, _rotated
from .sensor_queries import sensor_query


class QueryPlanning:
    """One query function per query (see the module's docstring)."""

    def _query(self, query: model.Query) -> QueryPlan:
        return _checked(self._unchecked_query(query), query)

    def _unchecked_query(self, query: model.Query) -> QueryPlan:
        family = queries.KINDS[query.kind].plan
        if family in self._FAMILIES:
            return self._FAMILIES[family](self, query)
        subject, reference, target = query.of, query.relative_to, query.in_frame
        pose = self._relative(subject, reference)
        of_tag, ref_tag = FrameTag(subject), FrameTag(reference)
        name = query.name
        # A note for each part the query reads (reading a part plans it: only those it returns).
        reads = {"orientation": "R", "pose": "Rp", "position": "Rp" if query.at is not None else "p"}[family]
        notes = tuple(Comment(note) for note in (_reuse_note(pose.R, "R", reference, subject) if "R" in reads else "",
                                                 _reuse_note(pose.p, "p", reference, subject) if "p" in reads else "") if note)
        if family == "orientation":
            return_type = T("Orientation", of_tag, ref_tag)
            body = notes + (Return(Make(return_type, (_ONE if pose.R is None else pose.R.expr,))),)
            description = f"orientation of {subject} relative to {reference}"
            return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (),
                             _orientation_columns(name, Local("r"), query.representation, ""))
        target = target or reference  # a quantity of the position that has no axes (a distance)
        rotate = self._rotation(target, reference)
        in_tag = FrameTag(target)
        position_type = T("Position", of_tag, ref_tag, in_tag)
        position = _ZERO if pose.p is None else _called(rotate, pose.p.expr)
        if family == "pose":
            return_type = T("Pose", of_tag, ref_tag, in_tag)
            rotation = _ONE if pose.R is None else pose.R.expr
            body = notes + (Return(Make(return_type, (Make(position_type, (position,)), Make(T("Orientation", of_tag, ref_tag), (rotation,))))),)
            description = f"pose of {subject} relative to {reference}, position in {target} axes"
            columns = (_position_columns(name, Method(Local("r"), "position"), "cartesian", ".position")
                       + _orientation_columns(name, Method(Local("r"), "orientation"), query.representation, ".orientation"))
            return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (), columns)
        kind = queries.KINDS[query.kind]
        if kind.result:
            return self._quantity_query(query, kind, pose, rotate, notes)
        columns = _position_columns(name, Local("r"), query.representation, "")
        if query.at is None:
            body = notes + (Return(Make(position_type, (position,))),)
            description = f"position of O_{subject} relative to O_{reference}, in {target} axes"
            return QueryPlan(name, description, position_type, naming.typedef(name), (), body, (), (), (), columns)
        return_type = T("Position", T("PointOf", of_tag), ref_tag, in_tag)
        description = f"position of a point given in {subject} coordinates ({query.at.kind}), relative to O_{reference}, in {target} axes"
        coordinates, parameters, variables, argument_columns, arguments = self._point(query, subject)
        body = (Return(Make(return_type, (_called(rotate, _applied(pose, coordinates)),))),)
        return QueryPlan(name, description, return_type, naming.typedef(name), parameters, body, variables, argument_columns, arguments, columns)

    def _quantity_query(self, query: model.Query, kind, pose: _Pose, rotate, notes: tuple) -> QueryPlan:
        """A quantity of the position of O_A (or of the `at` point) relative to O_B that its registry entry
        describes: its runtime type is built from the position vector in C's axes (B's without `in`)."""
        subject, reference, name = query.of, query.relative_to, query.name
        target = query.in_frame or reference
        parameters, variables, argument_columns, arguments = (), (), (), ()
        of_tag, where = FrameTag(subject), f"O_{subject}"
        if query.at is None:
            value = _ZERO if pose.p is None else _called(rotate, pose.p.expr)
        else:
            coordinates, parameters, variables, argument_columns, arguments = self._point(query, subject)
            of_tag, where = T("PointOf", of_tag), f"a point given in {subject} coordinates ({query.at.kind})"
            value = _called(rotate, _applied(pose, coordinates))
        tags = {"of": of_tag, "relative_to": FrameTag(reference), "in": FrameTag(target)}
        return_type = T(kind.result, *(tags[clause] for clause in kind.result_frames))
        body = notes + (Return(Make(return_type, (value,))),)
        description = kind.meaning.format(where=where, reference=reference)
        return QueryPlan(name, description, return_type, naming.typedef(name), parameters, body, variables, argument_columns,
                         arguments, _read_columns(name, Local("r"), kind, "", description))

    def _motion_query(self, query: model.Query) -> QueryPlan:
        """velocity, angular_velocity and twist of A relative to B, through their common twist ancestor G."""
        subject, reference, target, name = query.of, query.relative_to, query.in_frame, query.name
        top = self._twist_lca(subject, reference)
        of_tag, ref_tag, in_tag = FrameTag(subject), FrameTag(reference), FrameTag(target)
        parameters, variables, argument_columns, arguments = (), (), (), ()
        at_tag, where, coordinates = of_tag, f"O_{subject}", None
        if query.at is not None:
            coordinates, parameters, variables, argument_columns, arguments = self._point(query, subject)
            at_tag, where = T("PointOf", of_tag), f"a point given in {subject} coordinates"
        _, twist = self._point_velocity(subject, reference, self._point_in(top, subject, coordinates))
        rotate = self._rotation(target, top)
        t = Local("t")
        body = [Declare(TWIST, "t", twist)]
        if query.kind == "angular_velocity":
            return_type = T("AngularVelocity", of_tag, ref_tag, in_tag)
            body.append(Return(Make(return_type, (_rotated(rotate, Field(t, "angular")),))))
            description = f"angular velocity of {subject} relative to {reference}, in {target} axes"
            columns = _vector_columns(name, Local("r"), "", "rad/s", "angular velocity")
        elif query.kind == "velocity":
            return_type = T("Velocity", at_tag, ref_tag, in_tag)
            body.append(Return(Make(return_type, (_rotated(rotate, Field(t, "linear")),))))
            description = f"velocity of {where}, as a point of {subject}, relative to {reference}, in {target} axes"
            columns = _vector_columns(name, Local("r"), "", "m/s", "velocity")
        else:
            return_type = T("TwistOf", of_tag, ref_tag, at_tag, in_tag)
            value = t if rotate is None else Method(t, "rotated", (rotate,))
            body.append(Return(Make(return_type, (value,))))
            description = f"twist of {subject} relative to {reference} at {where}, in {target} axes"
            columns = (_vector_columns(name, Method(Local("r"), "angular"), ".angular", "rad/s", "angular velocity")
                       + _vector_columns(name, Method(Local("r"), "linear"), ".linear", "m/s", "velocity"))
        return QueryPlan(name, description, return_type, naming.typedef(name), parameters, tuple(body), variables, argument_columns, arguments, columns)

    def _point_in(self, top: str, subject: str, coordinates):
        """A point of `subject` (its origin when `coordinates` is None) relative to O_top, in top axes."""
        if coordinates is None:
            return self._origin(top, subject)
        return _apply(self._relative(subject, top), coordinates)

    def _point_velocity(self, subject: str, reference: str, point) -> tuple[str, Call]:
        """(G, the twist of `subject` relative to `reference` reduced at `point`), G being their common
        twist ancestor; `point` and the result are relative to G, in G axes."""
        top = self._twist_lca(subject, reference)
        twist_a = self._twist(top, subject) or Make(TWIST)
        twist_b = self._twist(top, reference) or Make(TWIST)
        return top, Call("relative_twist", (twist_a, self._origin(top, subject), twist_b, self._origin(top, reference), point))

    def _wind_query(self, query: model.Query) -> QueryPlan:
        """The sum of the fields' winds at a point of A, each field evaluated in its own coordinates."""
        if query.kind == "gust_rates":
            return self._gust_rates_query(query)
        subject, axes, name = query.of, query.in_frame, query.name
        of_tag, in_tag = FrameTag(subject), FrameTag(axes)
        fields = [w for w in self.world.winds if query.fields is None or w.name in query.fields]
        parameters, variables, argument_columns, arguments = (), (), (), ()
        at_tag, where, coordinates = of_tag, f"O_{subject}", None
        if query.points:
            at_tag, where = T("PointOf", of_tag), f"points given in {subject} coordinates"
            coordinates = Method(Element(Local("points"), (Local("i"),), subscript=True), "xyz")
        elif query.at is not None:
            coordinates, parameters, variables, argument_columns, arguments = self._point(query, subject)
            at_tag, where = T("PointOf", of_tag), f"a point given in {subject} coordinates"
        relative = queries.KINDS[query.kind].twists == "earth"
        return_type = T("RelativeWindAt" if relative else "WindAt", at_tag, in_tag)
        w = Local("w")
        lines = [Declare(VEC3, "w", _ZERO, const=False)]
        for wind in fields:
            pose = self._relative(subject, wind.frame)
            if coordinates is None:
                local = _ZERO if pose.p is None else pose.p.expr
            else:
                local = _apply(pose, coordinates)
            lines.append(Assign(w, _rotated(self._rotation(axes, wind.frame), Method(self.wind_members[wind.name], "at", (local,))),
                                "+", f"wind '{wind.name}'"))
        if relative:
            earth = self.earth
            point = self._point_in(self._twist_lca(subject, earth), subject, coordinates)
            top, twist = self._point_velocity(subject, earth, point)
            lines.append(Assign(w, _rotated(self._rotation(axes, top), Field(twist, "linear")), "-",
                                f"minus the point's velocity relative to '{earth}'"))
        what = "relative wind" if relative else "wind"
        subset = "" if query.fields is None else " from " + ", ".join(query.fields)
        description = f"{what} at {where}, in {axes} axes{subset}"
        if query.points:
            body = (Loop(Local("count"), tuple(lines) + (Assign(Element(Local("winds"), (Local("i"),), subscript=True), Make(return_type, (w,))),)),)
            parameters = (Param(T("Point", of_tag), "points", "const_pointer"), Param(T("size"), "count", "value"),
                          Param(return_type, "winds", "pointer"))
            return QueryPlan(name, description, None, "", parameters, body, (), (), (), (), element_type=return_type)
        body = tuple(lines) + (Return(Make(return_type, (w,))),)
        columns = _vector_columns(name, Local("r"), "", "m/s", what)
        return QueryPlan(name, description, return_type, naming.typedef(name), parameters, body, variables, argument_columns, arguments, columns)

    def _gust_rates_query(self, query: model.Query) -> QueryPlan:
        """MIL-F-8785C's turbulence angular rates at O_A in A's axes, from the wind at four points of A:
        p_g = dw/dy over the span b, q_g = dw/dx and r_g = -dv/dx over the length l, central differences."""
        subject, name = query.of, query.name
        span, length = query.span_length
        fields = [w for w in self.world.winds if query.fields is None or w.name in query.fields]
        points = (("right", (0.0, span / 2, 0.0)), ("left", (0.0, -span / 2, 0.0)),
                  ("ahead", (length / 2, 0.0, 0.0)), ("behind", (-length / 2, 0.0, 0.0)))
        lines = []
        for where, offset in points:
            w = Local(f"w_{where}")
            lines.append(Declare(VEC3, w.name, _ZERO, const=False))
            for wind in fields:
                local = _apply(self._relative(subject, wind.frame), Make(VEC3, tuple(Number(v) for v in offset)))
                lines.append(Assign(w, _rotated(self._rotation(subject, wind.frame), Method(self.wind_members[wind.name], "at", (local,))),
                                    "+", f"wind '{wind.name}' {where}"))
        right, left, ahead, behind = (Local(f"w_{where}") for where, _ in points)
        rates = (Binary("*", Number(1.0 / span), Binary("-", Method(right, "z"), Method(left, "z"))),
                 Binary("*", Number(1.0 / length), Binary("-", Method(ahead, "z"), Method(behind, "z"))),
                 Binary("*", Number(-1.0 / length), Binary("-", Method(ahead, "y"), Method(behind, "y"))))
        return_type = T("GustRates", FrameTag(subject))
        body = tuple(lines) + (Return(Make(return_type, (Make(VEC3, rates),))),)
        subset = "" if query.fields is None else " from " + ", ".join(query.fields)
        description = (f"turbulence angular rates (p_g, q_g, r_g) at O_{subject} in {subject} axes{subset}: the wind's "
                       f"differences over the span {span:g} m and the length {length:g} m")
        r = Local("r")
        columns = tuple(Column(f"{name}.{c}", "rad/s", f"{what} (MIL-F-8785C)", Method(r, c))
                        for c, what in (("p", "p_g = dw/dy"), ("q", "q_g = dw/dx"), ("r", "r_g = -dv/dx")))
        return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (), columns)

    def _aero_query(self, query: model.Query) -> QueryPlan:
        """Results of the last step's lifting-line solve: the delta wrench and the mean wind of an
        element, or the spanwise circulation and effective angle of attack of one surface."""
        name = query.name
        if queries.KINDS[query.kind].subject == "surface":
            surface = next(s for s in self.world.surfaces if s.name == query.of)
            binding = self.aero_bindings[surface.aero]
            plan = next(s for s in binding.surfaces if s.name == surface.name)
            line = Member(binding.member)
            return_type = T("Spanwise", plan.tag, plan.stations)
            source, unit, what = {"circulation": ("circulation", "m^2/s", "circulation"),
                                  "angle_of_attack": ("alpha_effective", "rad", "effective angle of attack")}[query.kind]
            i = Local("i")
            index = i if plan.offset == 0 else Binary("+", Integer(plan.offset), i)
            r = Local("r")
            body = (Declare(return_type, "r", None, const=False),
                    Loop(Integer(plan.stations), (Do(Method(r, "set", (i, Field(Method(line, "strip", (index,)), "control_point"),
                                                                       Element(Field(Method(line, "full"), source), (index,), subscript=True)))),)),
                    Return(r))
            description = f"{what} of each strip of surface '{surface.name}' in the full flow, from its first section to its last"
            columns = tuple(Column(f"{name}.{k + 1}", unit, f"{what} of strip {k + 1} of {plan.stations}", Method(r, "value", (Integer(k),)))
                            for k in range(plan.stations))
            return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (), columns)
        element, axes = query.of, query.in_frame
        binding = self.aero_bindings[element]
        line = Member(binding.member)
        if query.kind == "coefficients":
            return _coefficients_query(self.world, query, line)
        rotate = self._rotation(axes, element)
        if query.kind == "mean_wind":
            return_type = T("WindAt", FrameTag(element), FrameTag(axes))
            body = (Return(Make(return_type, (_rotated(rotate, Method(line, "mean_wind")),))),)
            description = f"mean wind over the strips of aero element '{element}' (strip-area weighted), in {axes} axes"
            return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (),
                             _vector_columns(name, Local("r"), "", "m/s", "mean wind"))
        return_type = T("WrenchAt", FrameTag(element), FrameTag(axes))
        wrench, what, description = {
            "delta_wrench": (Method(line, "delta"), "delta ", "wrench of the full flow minus that of the mean flow"),
            "aero_wrench": (Field(Method(line, "full"), "wrench"), "", "wrench of the full flow"),
        }[query.kind]
        value = wrench if rotate is None else Method(wrench, "rotated", (rotate,))
        body = (Return(Make(return_type, (value,))),)
        description += f" on aero element '{element}', at O_{element}, in {axes} axes"
        r = Local("r")
        outputs = (_vector_columns(name, Method(r, "force"), ".force", "N", f"{what}force")
                   + _vector_columns(name, Method(r, "moment"), ".moment", "N.m", f"{what}moment about O_{element}"))
        return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (), outputs)

    def _wrench_query(self, query: model.Query) -> QueryPlan:
        """A wrench given in A's axes at A's origin or at a point of A, moved to O_B, in C axes."""
        subject, target_frame, axes, name = query.of, query.relative_to, query.in_frame, query.name
        of_tag = FrameTag(subject)
        at_tag = of_tag
        wrench = Method(Local("wrench"), "value")
        force, moment = naming.argument(name, "force"), naming.argument(name, "moment")
        variables = [Variable(T("cartesian"), force), Variable(T("cartesian"), moment)]
        columns = [Column(f"{name}.given.{part}.{c}", unit, f"{c} of the {part} given in {subject} axes", Field(Local(naming.argument(name, part)), c))
                   for part, unit in (("force", "N"), ("moment", "N.m")) for c in "xyz"]
        parameters = [Param(T("WrenchAt", of_tag, of_tag), "wrench")]
        arguments = []
        where = f"O_{subject}"
        if query.at is not None:
            coordinates, point_parameters, point_variables, point_columns, point_arguments = self._point(query, subject)
            at_tag = T("PointOf", of_tag)
            parameters = [Param(T("WrenchAt", at_tag, of_tag), "wrench"), *point_parameters]
            variables += list(point_variables)
            columns += list(point_columns)
            wrench = Method(wrench, "moved_by", (coordinates,))
            where = f"a point given in {subject} coordinates"
            arguments += list(point_arguments)
        qualified_of = FrameTag(subject, qualified=True)
        qualified = T("WrenchAt", T("PointOf", qualified_of) if query.at is not None else qualified_of, qualified_of)
        arguments.insert(0, Make(qualified, (Call("to_vec3", (Local(force),)), Call("to_vec3", (Local(moment),)))))
        pose = self._relative(subject, target_frame)
        moved = wrench  # transformed by T = (R, p): rotated(R).moved_by(p) (worldc/screw.hpp)
        if pose.R is not None:
            moved = Method(moved, "rotated", (pose.R.expr,))
        if pose.p is not None:
            moved = Method(moved, "moved_by", (pose.p.expr,))
        rotate = self._rotation(axes, target_frame)
        value = moved if rotate is None else Method(moved, "rotated", (rotate,))
        return_type = T("WrenchAt", FrameTag(target_frame), FrameTag(axes))
        body = (Return(Make(return_type, (value,))),)
        description = f"a wrench given at {where} in {subject} axes, moved to O_{target_frame}, in {axes} axes"
        r = Local("r")
        outputs = (_vector_columns(name, Method(r, "force"), ".force", "N", "force")
                   + _vector_columns(name, Method(r, "moment"), ".moment", "N.m", f"moment about O_{target_frame}"))
        return QueryPlan(name, description, return_type, naming.typedef(name), tuple(parameters), body, tuple(variables), tuple(columns),
                         tuple(arguments), outputs)


def _coefficients_query(world: model.Model, query: model.Query, line: Member) -> QueryPlan:
    """CL, CD, CY, Cl, Cm, Cn of the full flow's wrench for the element's reference geometry, with the
    angles and dynamic pressure of the mean flow at its origin (worldc/aero/coefficients.hpp)."""
    name, element = query.name, query.of
    area, span, chord = next(a for a in world.aeros if a.name == element).reference
    return_type = T("Coefficients")
    body = (Return(Method(line, "full_coefficients", (Call("aero_reference", (Number(area), Number(span), Number(chord))),))),)
    description = (f"force and moment coefficients of the full flow on aero element '{element}' (S = {area:g} m^2, "
                   f"b = {span:g} m, c = {chord:g} m), for the mean flow at O_{element}")
    r = Local("r")
    columns = tuple(Column(f"{name}.{column}", unit, meaning, Field(r, field)) for column, field, unit, meaning in _COEFFICIENTS)
    return QueryPlan(name, description, return_type, naming.typedef(name), (), body, (), (), (), columns)


# The columns of a coefficients query: (column, field of worldc::aero::Coefficients, unit, meaning).
_UNITLESS, _RAD = SI_UNIT["dimensionless"], SI_UNIT["angle"]
_COEFFICIENTS = (("CL", "lift", _UNITLESS, "lift coefficient, normal to the airspeed in the x-z plane"),
                 ("CD", "drag", _UNITLESS, "drag coefficient (induced), against the airspeed"),
                 ("CY", "side", _UNITLESS, "side-force coefficient"),
                 ("Cl", "roll", _UNITLESS, "rolling-moment coefficient, about x, over q S b"),
                 ("Cm", "pitch", _UNITLESS, "pitching-moment coefficient, about y, over q S c"),
                 ("Cn", "yaw", _UNITLESS, "yawing-moment coefficient, about z, over q S b"),
                 ("alpha", "alpha", _RAD, "angle of attack of the mean flow"),
                 ("beta", "beta", _RAD, "sideslip angle of the mean flow"),
                 ("q", "dynamic_pressure", "Pa", "dynamic pressure of the mean flow"))  # no pressure constants: no unit kind


def _reuse_note(part: _Part | None, kind: str, reference: str, subject: str) -> str:
    """Why a query of `subject` relative to `reference` reads a member named after other frames: the
    frames it is named after have the same axes (R) or the same origin (p) as the query's, through
    edges that only translate (or only rotate). '' when the member is named after the query's frames."""
    if part is None:
        return ""
    expr = part.expr
    member = expr.of.name if isinstance(expr, Transposed) else expr.name
    if part.frames == (reference, subject):
        return ""
    owner_of_reference, owner_of_subject = part.frames
    what = "axes" if kind == "R" else "origin"
    pieces = [f"'{frame}' has the {what} of '{owner}'" for frame, owner in ((subject, owner_of_subject), (reference, owner_of_reference))
              if frame != owner]
    return f"{member}: " + " and ".join(pieces)


def _argument_checks(query: model.Query) -> list[Call]:
    """The checks of a query's run-time arguments, as its parameters name them, against their domains
    (compiler/kinds/domains.py), naming the query and the field: the `given` wrench, then the `at` point."""
    name = query.name
    calls = []
    if query.kind == "wrench":
        calls += [check_call(part, Method(Method(Local("wrench"), part), c), name, f"given.{part}.{c}") for part in ("force", "moment") for c in "xyz"]
    if query.points:
        point = Element(Local("points"), (Local("i"),), subscript=True)
        calls += [check_call("length", Method(point, c), name, f"points.{c}") for c in "xyz"]
    elif query.at is not None and query.at.values is None:
        calls += [check_call("length", Method(Local("at"), c), name, f"at.{c}") for c in "xyz"]
    return calls


def _checked(plan: QueryPlan, query: model.Query) -> QueryPlan:
    """`plan` with its arguments validated first, when it has any: the query takes a `worldc::Status&`
    last, clears it, and on an invalid argument records it there (the first one) and returns zero (an
    array query writes zero winds) without computing; inputs already passed synchronize's checks."""
    calls = _argument_checks(query)
    if not calls:
        return plan
    status = Local("status")
    if query.points:
        out = next(p.name for p in plan.parameters if p.form == "pointer")  # the results' array: winds, images
        zero = (Loop(Local("count"), (Assign(Element(Local(out), (Local("i"),), subscript=True), Make(plan.element_type)),)), Return())
        lines = [Loop(Local("count"), tuple(Do(call) for call in calls))]
    else:
        zero = (Return(Make(plan.return_type) if query.kind in _ZERO_MADE else Make(plan.return_type, (_ZERO_OF.get(query.kind, _ZERO),))),)
        lines = [Do(call) for call in calls]
    prologue = (Do(Method(status, "clear")), *lines, UnlessOk(status, zero))
    arguments = (*plan.arguments, status) if plan.arguments else ()
    return dataclasses.replace(plan, parameters=(*plan.parameters, Param(T("Status"), "status", "ref")), body=prologue + plan.body,
                               arguments=arguments, checked=True)


# The zero of a query's result, by kind, when an argument is invalid (the others are vectors).
_ZERO_OF = {"twist": Make(TWIST), "wrench": Make(T("Wrench"))}
_ZERO_MADE = ("image",)  # kinds whose zero is their result type's default


def _read_columns(query: str, result, kind, prefix: str, meaning: str = "") -> tuple[Column, ...]:
    """The columns of a result in the representation `kind` (a coordinate or orientation kind): each read
    of its reader, applied to the result, to a method of it, or to a runtime function of it."""
    return tuple(Column(query + suffix, unit, description, read)
                 for suffix, unit, description, read in _reads(result, kind, prefix, meaning))


@functools.lru_cache(maxsize=256)
def _reads(result, kind, prefix: str, meaning: str) -> tuple[tuple, ...]:
    """(column suffix, unit, description, read) of `_read_columns`, the same for every query of a kind
    (10,000 queries read their result `r` in a few representations)."""
    reader = kind.reader
    base = Method(result, reader.method) if reader.method else Call(f"{kind.name}.reader", (result,)) if reader.function else result
    reads = []
    for r in reader.reads:
        if r.index is not None:
            read = Element(base, tuple(Integer(k) for k in r.index))
        else:
            read = Method(base, r.accessor) if r.call else Field(base, r.accessor)
        # A quantity of one value is its query's column (r.column ''), the others NAME.COMPONENT.
        suffix = f"{prefix}.{r.column}" if r.column else prefix
        reads.append((suffix, SI_UNIT[r.unit], f"{r.column} ({kind.name})" if r.column else meaning, read))
    return tuple(reads)


def _position_columns(query: str, result, representation: str, prefix: str) -> tuple[Column, ...]:
    return _read_columns(query, result, coordinates.KINDS[representation], prefix)


def _orientation_columns(query: str, result, representation: str, prefix: str) -> tuple[Column, ...]:
    return _read_columns(query, result, orientations.KINDS[representation], prefix)




def _vector_columns(query: str, result, prefix: str, unit: str, what: str) -> tuple[Column, ...]:
    return tuple(Column(f"{query}{prefix}.{c}", unit, f"{c} of the {what}", Method(result, c)) for c in "xyz")


# The planner of each family of query kinds; pose, position and orientation queries are planned by
# _unchecked_query itself.
QueryPlanning._FAMILIES = {"aero": QueryPlanning._aero_query, "wind": QueryPlanning._wind_query,
                           "motion": QueryPlanning._motion_query, "wrench": QueryPlanning._wrench_query,
                           "sensor": sensor_query}
