"""Stage 4, plan: every decision about the generated code, from a checked model.

Input: a `model.Model` without errors; output: a `Plan` that the templates only print. Decided here:
the update order (parents before children), which frames are folded into constants at construction,
the path of every query through the lowest common ancestor, the per-step compositions that queries
share (each computed once per step), the C++ names of every member, and the run/describe columns.

The pose of X relative to an ancestor L, T(L, X), is built as
    T(L, X) = T(L, parent(Y)) * edge(Y) * C(Y, X)
where Y is the deepest frame on the path whose own edge moves and C(Y, X) is the constant product of the
fixed edges below it. Every T(L, X) and C(Y, X) is memoized, so a sub-path shared by several queries
becomes one member computed once.

A pose is planned as its two parts, the rotation R and the position p, each a member of its own or
absent (the identity, zero): a pure translation shares the axes of its parent, so its R is its parent's
member and costs nothing; a pure rotation shares its parent's origin likewise. A part is computed only
if a query, twist, wind or aero element reads it (reading `_Part.expr` adds its member and statement,
after those of the parts it reads), and relative rotations between the same two axes are computed once.
"""

from __future__ import annotations

import dataclasses

from .. import naming
from ..resolve import model
from ..resolve.model import ROOT
from . import history as plan_history
from . import sources as plan_sources
from . import wind as plan_wind
from ..kinds import sensors
from .aero_step import AeroPlanning
from .inputs import InputPlanning
from .ir import MAT3, VEC3, Zero, Assign, Comment, Do, Field, FrameTag, Input, Integer, Invoke, Local, Make, Member, Method, Number, T, Variable
from .poses import PosePlanning, _Part, _Pose
from .queries import QueryPlanning
from .records import Check, Column, FramePlan, InputGroup, Parameter, Plan, Section, _blocks, _body, check_call
from .twists import TwistPlanning


def plan(world: model.Model, source_path: str, regenerate: str, sources: int = 1) -> Plan:
    """The plan of one checked world, its definitions spread over `sources` source files. `source_path`
    and `regenerate` go into the banner verbatim."""
    planned = _Planner(world, source_path, regenerate).run()
    return dataclasses.replace(planned, sources=plan_sources.sources(planned, planned.source[:-len(".cpp")], sources))


class _Planner(PosePlanning, TwistPlanning, InputPlanning, QueryPlanning, AeroPlanning):
    """The planner of one world: its tables, then `run`, which plans it all in order."""

    def __init__(self, world: model.Model, source_path: str, regenerate: str) -> None:
        self.world = world
        self.source_path = source_path
        self.regenerate = regenerate
        self.frames = {f.name: f for f in world.frames}
        self.parents = {f.name: f.pose_parent for f in world.frames}
        self.moving = {f.name: f.moving for f in world.frames}
        self.depth: dict[str, int] = {ROOT: 0}
        # jumps[k][f]: the 2^k-th pose ancestor of f (RootFrame above the root), so that a lowest common
        # ancestor takes O(log depth) steps: a walk would make the lever arms of deep twist chains quadratic.
        self.jumps: list[dict[str, str]] = [dict(self.parents, **{ROOT: ROOT})]
        for frame in self._tree_order():
            self.depth[frame.name] = self.depth[frame.pose_parent] + 1
        while 1 << len(self.jumps) <= max(self.depth.values()):
            last = self.jumps[-1]
            self.jumps.append({name: last[above] for name, above in last.items()})
        self.used_names: set[str] = set()
        self.constants: list[Variable] = []
        self.constant_init: list = []
        self.composites: list[Variable] = []
        self.composite_updates: list = []
        self.query_members: list[Variable] = []
        self.query_updates: list = []
        self.chains: dict[tuple[str, str], _Pose] = {}
        self.fixed: dict[tuple[str, str], _Pose] = {}
        self.relatives: dict[tuple[str, str], _Pose] = {}
        self.literals: dict[str, _Pose] = {}
        self.edge_poses: dict[str, _Pose] = {}
        self.relative_rotations: dict[tuple[_Part, _Part], _Part] = {}
        self.operations: dict[tuple, _Part] = {}
        self.twist_members: list[Variable] = []
        self.twist_updates: list = []
        self.twist_memo: dict[tuple[str, str], Member | None] = {}
        self.earth = world.earth_frame()
        self.motion_constants: dict[tuple[str, str], Member] = {}
        self.keys: dict[str, tuple] = {}  # member name: its place in its section (see _in_source_order)
        self.reads: dict[str, list[str]] = {}  # a part's member name: the members of its inputs
        self.positions = {f.name: k for k, f in enumerate(self._tree_order())}
        self.query_positions = {q.name: k for k, q in enumerate(world.queries)}
        self.ned_velocities: dict[str, Member] = {}  # a 'velocity wgs84_rates' frame's velocity in its NED axes
        self.wind_members: dict[str, Member] = {}  # each wind field's member (its binding's), for its readers
        self.sensor_members: dict[str, Member] = {}  # each sensor's, for its queries

    def run(self) -> Plan:
        order = self._tree_order()
        frames = [FramePlan(ROOT, FrameTag(ROOT), "the implicit root", "", "", False, 0, False)]
        for frame in order:
            summary = _summary(frame)
            if self.world.aero(frame.name) is not None:
                summary = "aero element, " + summary
            frames.append(FramePlan(frame.name, FrameTag(frame.name), summary, frame.pose_parent,
                                    frame.twist_parent, frame.moving, self.depth[frame.name], frame.ellipsoid == "wgs84"))
        groups, defaults, columns, checks, edges, updates = self._inputs(order)
        winds = []
        # Run-time parameters, of the winds here and of the aero elements and their surfaces (_aero_step):
        # _parameter.
        self.parameter_groups, self.parameters, self.parameter_defaults, self.parameter_checks = [], [], [], []
        for wind in self.world.winds:
            binding = plan_wind.bind(wind, self._name(naming.wind_field(wind.name)), self._pose_in(wind.frame))
            winds.append(binding)
            self.wind_members[wind.name] = Member(binding.member)
            self._bound(binding, f"wind '{wind.name}'", groups, columns, checks)
        sensor_bindings = []
        for sensor in self.world.sensors:
            binding = plan_wind.bind(sensor, self._name(naming.sensor_member(sensor.name)), spec=sensors.spec(sensor))
            sensor_bindings.append(binding)
            self.sensor_members[sensor.name] = Member(binding.member)
            self._bound(binding, f"{sensors.SENSORS[sensor.keyword].called} '{sensor.name}'", groups, columns, checks)
        self.aero_bindings = {a.name: self._aero_binding(a) for a in self.world.aeros}
        queries, histories = [], []
        for query in self.world.queries:
            planned = self._query(query)
            if query.delay is None:
                queries.append(planned)
                continue
            public, now, history = plan_history.delayed(planned, query, self.world.max_step_rate)
            queries += [public, now]
            histories.append(history)
        timed = bool(histories) or any(w.timed for w in winds)
        if timed:  # the step's time, for the histories: zero in the default Inputs
            defaults.insert(0, Assign(Local("time"), Number(0.0)))
        aeros = [self._aero_step(a, groups, defaults, columns, checks) for a in self.world.aeros]
        for members, statements in ((self.constants, self.constant_init), (self.composites, self.composite_updates),
                                    (self.query_members, self.query_updates), (self.twist_members, self.twist_updates)):
            members[:], statements[:] = self._in_source_order(members, statements)
        includes = ["worldc/geodesy.hpp", "worldc/make.hpp", "worldc/motion.hpp", "worldc/status.hpp", "worldc/transform.hpp",
                    "worldc/transport_rate.hpp", "worldc/typed.hpp", "worldc/version.hpp"]
        if timed:
            includes.insert(1, "worldc/history.hpp")
        includes += sorted({h for w in winds + sensor_bindings for h in w.headers})
        if aeros:
            includes += ["worldc/aero/lifting_line.hpp", "worldc/aero/spanwise.hpp"]
        # The headers of the user's wind models, after the runtime's, found relative to the .world file.
        includes += list(dict.fromkeys(w.user_header for w in winds if w.user_header))
        stem = self.world.name
        pose_sections = ((self.constants, "Constants", "Constant poses, folded once at construction."),
                         (edges, "Edges", "Moving edges, one per moving frame."),
                         (self.composites, "Compositions", "Compositions shared by the queries, each computed once per step."),
                         (self.query_members, "Relative", "Relative poses of the queries."))
        twist_section = (self.twist_members, "Twists", "Twists along the twist tree, each computed once per step.")
        wind_members = tuple(Variable(w.type, w.member, f"wind '{w.name}' ({w.model}), in '{w.frame}'") for w in winds)
        aero_members = tuple(m for a in aeros for m in (
            Variable(T("LiftingLine"), a.member, f"aero '{a.name}'"),
            Variable(T("array", VEC3, a.strips), a.winds_member, f"aero '{a.name}': wind at each control point, in its axes")))
        sections = [Section(title, tuple(members), bool(_blocks(members, block))) for members, block, title in pose_sections]
        sections.append(Section("Wind fields, each written in its frame's local coordinates.", wind_members))
        sections.append(Section("Sensors, each at its frame's origin, in its frame's axes.", tuple(
            Variable(b.type, b.member, f"{sensors.SENSORS[s.keyword].called} '{s.name}' ({s.model}), in '{s.frame}'")
            for s, b in zip(self.world.sensors, sensor_bindings))))
        sections.append(Section("Lifting lines, built and factorized at construction, and the wind at their control points.", aero_members))
        sections.append(Section(twist_section[2], tuple(twist_section[0]), bool(_blocks(*twist_section[:2]))))
        if histories:
            sections.append(Section(plan_history.title(histories, self.world.max_step_rate), plan_history.members(histories)))
        constructor = [[s] for s in self.constant_init] + [list(w.construction) for w in winds + sensor_bindings if w.construction]
        # Each group of the step, and whether it reads the inputs: a moving edge does, a composition of
        # members does not, the others are looked at (see _body).
        step = [[Comment(f"frame '{e.frame}'"), *e.statements] for e in updates]
        step_reads: list = [True] * len(step)
        for title, section, read in (("shared compositions", self.composite_updates, False),
                                     ("relative poses of the queries", self.query_updates, False),
                                     ("twists along the twist tree", self.twist_updates, None)):
            step += [([Comment(title)] if k == 0 else []) + [s] for k, s in enumerate(section)]
            step_reads += [read] * len(section)
        step += [[Comment(f"wind '{w.name}'"), *w.per_step] for w in winds if w.per_step]
        step += [[Comment(f"{sensors.SENSORS[s.keyword].called} '{s.name}'"), *b.per_step]
                 for s, b in zip(self.world.sensors, sensor_bindings) if b.per_step]
        step += [[Comment(f"aero '{a.name}': the wind at each control point, then the lifting line in the full and the mean flow"),
                  *a.per_step] for a in aeros]
        step_reads += [None] * (len(step) - len(step_reads))
        initializers = tuple((w.member, w.initializer) for w in winds if w.initializer is not None)
        initializers += tuple((a.member, Invoke(a.factory)) for a in aeros)
        plan = Plan(
            world=self.world.name,
            namespace=self.world.name,
            source_path=self.source_path,
            regenerate=self.regenerate,
            header=f"{stem}.hpp",
            source=f"{stem}.cpp",
            frames=tuple(frames),
            wgs84_frames=tuple(f for f in frames if f.wgs84),
            input_groups=tuple(groups),
            input_columns=tuple(columns),
            checks=tuple(checks),
            constants=tuple(self.constants),
            constant_init=tuple(self.constant_init),
            edges=tuple(edges),
            edge_updates=tuple(updates),
            composites=tuple(self.composites),
            composite_updates=tuple(self.composite_updates),
            query_members=tuple(self.query_members),
            query_updates=tuple(self.query_updates),
            twists=tuple(self.twist_members),
            twist_updates=tuple(self.twist_updates),
            winds=tuple(winds),
            aeros=tuple(aeros),
            surfaces=tuple(s for a in aeros for s in a.surfaces),
            wind_data=tuple(w for w in winds if w.data_name),
            sensors=tuple(sensor_bindings),
            terrain_data=tuple(b for b in sensor_bindings if b.data_name),
            includes=tuple(includes),
            queries=tuple(queries),
            member_blocks=tuple(b for members, block, _ in pose_sections + (twist_section,) for b in _blocks(members, block)),
            sections=tuple(sections),
            initializers=initializers,
            # Only the step's parts mark an unread argument: the others' reads are not looked at.
            inputs_body=_body([[Assign(Field(Member(g.frame), f.name), Make(f.type)) for f in g.fields] for g in groups] +
                              [[a] for a in defaults], "initialize", (), reads=[False] * (len(groups) + len(defaults))),
            constructor_body=_body(constructor, "construct", (), reads=[False] * len(constructor)),
            step_body=_body(step, "step", (Local("inputs"),), reads=step_reads),
            check_body=_body([[*c.setup, Do(c.call)] for c in checks], "check", (Local("inputs"), Local("status")),
                             reads=[True] * len(checks)),
            parameter_groups=tuple(self.parameter_groups),
            parameters=tuple(self.parameters),
            parameter_defaults=tuple(self.parameter_defaults),
            parameter_checks=tuple(self.parameter_checks),
            reset_statements=tuple(s for w in winds for s in ([Comment(f"wind '{w.name}'"), *w.on_reset] if w.on_reset else []))
            + tuple(st for s, b in zip(self.world.sensors, sensor_bindings)
                    for st in ([Comment(f"{sensors.SENSORS[s.keyword].called} '{s.name}'"), *b.on_reset] if b.on_reset else []))
            + tuple(s for a in aeros for s in a.on_reset),
            timed=timed,
            histories=tuple(histories),
            record_statements=plan_history.record(histories),
            clear_statements=tuple(Do(Method(Member(h.member), "clear")) for h in histories)
            + tuple(s for w in winds for s in w.on_clear),
            user_headers=tuple(dict.fromkeys(m.header for m in self.world.wind_models if any(w.user is m for w in self.world.winds))),
            dependencies=tuple(dict.fromkeys([w.parameters["file"].text for w in self.world.winds if w.model == "grid"]
                                             + [s.parameters["file"].text for s in self.world.sensors if s.grid is not None]
                                             + [m.header for m in self.world.wind_models]
                                             + [s.geometry for s in self.world.surfaces if s.geometry is not None])),
        )
        # The parts not read still hold closures that refer to this planner: drop the tables that hold
        # them, so that reference counting frees it all now (worldc runs without the cyclic collector).
        for table in (self.chains, self.fixed, self.relatives, self.literals, self.edge_poses, self.relative_rotations,
                      self.operations):
            table.clear()
        return plan


    def _bound(self, binding, whose: str, groups, columns, checks) -> None:
        """The inputs and run-time parameters of a bound model (a wind field's, a sensor's): its input
        group, columns and checks, its parameters and their checks."""
        name = binding.name
        if binding.input_fields:
            groups.append(InputGroup(name, binding.input_fields))
        for column, unit, meaning, domain in binding.columns:
            path = tuple(column.split("."))
            columns.append(Column(column, unit, f"{meaning} ({whose})", Input(path)))
            checks.append(Check(check_call(domain, Input(path), name, ".".join(path[1:]))))
        if binding.parameter_fields:
            self.parameter_groups.append(InputGroup(name, binding.parameter_fields))
        for parameter, unit, meaning, domain, default in binding.parameters:
            self._parameter(parameter, unit, f"{meaning} ({whose})", domain, default)

    def _pose_in(self, field_frame: str):
        """The pose of a frame relative to a wind field's frame, (R, p) as expressions of the step: what a
        wake's shedding frame gives its field each step (reading the parts plans them)."""
        def pose_of(frame: str):
            pose = self._relative(frame, field_frame)
            return (_IDENTITY if pose.R is None else pose.R.expr), (_ORIGIN if pose.p is None else pose.p.expr)
        return pose_of

    def _parameter(self, name: str, unit: str, description: str, domain: str, default) -> None:
        """Run-time parameter NAME (ELEMENT.FIELD[.COMPONENT]): its record, its default in
        Parameters::Parameters and, with a domain, its check in World::reset."""
        path = name.split(".")
        read, target = Local("parameters"), Member(path[0])
        for part in path:
            read = Field(read, part)
        for part in path[1:]:
            target = Field(target, part)
        whole = isinstance(default, Integer)
        self.parameters.append(Parameter(Column(name, unit, description, read), str(default.value) if whole else repr(default.value), whole))
        self.parameter_defaults.append(Assign(target, default))
        if domain:
            self.parameter_checks.append(Do(check_call(domain, read, path[0], ".".join(path[1:]))))


_IDENTITY, _ORIGIN = Zero(MAT3), Zero(VEC3)


def _summary(frame: model.Frame) -> str:
    parts = []
    if frame.ellipsoid:
        parts.append(f"ellipsoid {frame.ellipsoid}")
    if frame.position is not None:
        parts.append(f"position {frame.position.kind}" + (" input" if frame.position.is_input else ""))
    if frame.orientation is not None:
        parts.append(f"orientation {frame.orientation.kind}" + (" input" if frame.orientation.is_input else ""))
    kind = "moving" if frame.moving else "fixed"
    return f"{kind} relative to '{frame.pose_parent}'" + (": " + ", ".join(parts) if parts else "")
