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
import heapq
from dataclasses import dataclass
from typing import Callable

from .. import naming
from ..kinds import coordinates, domains, orientations, queries
from ..kinds.units import SI_UNIT
from ..resolve import model
from ..resolve.model import ROOT
from . import aero as plan_aero
from . import sources as plan_sources
from . import wind as plan_wind
from .ir import (MAT3, TWIST, VEC3, Assign, Binary, Braced, Call, Comment, Declare, Do, Element, Field, FrameTag, Input,
                 Integer, Invoke, Local, Loop, Make, Member, Method, Number, Param, Return, Store, T, Text, Transposed,
                 Type, UnlessOk, Variable, Word, Zero, lines as statement_lines, reads_inputs, walk)

_ZERO = Zero(VEC3)
_ONE = Zero(MAT3)  # the identity
# A function body longer than this many lines is split into private member functions of at most about
# as many, called in order: g++ -O2 takes time super-linear in the size of one function (points-to
# analysis, IPA), linear in the number of bounded ones. Small worlds' bodies stay whole.
BODY_LIMIT = 250
# g++ parses a class in time quadratic in its number of members (each declaration scans the earlier
# ones), and its devirtualization analysis walks every member of the class of `this` at every call
# with a pointer argument (g++ 12, contains_polymorphic_type_p), but skips base classes: a section of
# the View with more members than this keeps them in base classes of this many members each.
BLOCK_MEMBERS = 1000


@dataclass(frozen=True)
class FramePlan:
    name: str
    tag: FrameTag
    summary: str  # what the frame is, for the tag comment and the graph
    pose_parent: str
    twist_parent: str
    moving: bool
    level: int  # depth in the pose tree; RootFrame is 0
    wgs84: bool  # an Earth-centred, Earth-fixed frame of WGS-84 (worldc::IsWgs84Frame is defined for it)


@dataclass(frozen=True)
class InputGroup:
    frame: str
    fields: tuple[Variable, ...]


@dataclass(frozen=True)
class Column:
    """One scalar of run's CSV and describe's listing; `read` is where the driver reads or writes it."""

    name: str
    unit: str
    description: str
    read: object  # an expression: an Input, a driver variable's field, or an accessor of the result 'r'
    check: Call | None = None  # query arguments: the call that validates the value (inputs: Plan.checks)


@dataclass(frozen=True)
class MemberBlock:
    """A base class of the View that holds BLOCK_MEMBERS members of a large section (the View's functions
    name them as its own)."""

    type: str
    members: tuple[Variable, ...]


@dataclass(frozen=True)
class Section:
    """A titled group of the View's members, declared in the View itself unless held by blocks."""

    title: str
    members: tuple[Variable, ...]
    blocked: bool = False


def _blocks(members: list[Variable], section: str) -> tuple[MemberBlock, ...]:
    """() when the section fits in the View itself, else all its members in blocks."""
    if len(members) <= BLOCK_MEMBERS:
        return ()
    return tuple(MemberBlock(f"View{section}_{k // BLOCK_MEMBERS + 1}_", tuple(members[k:k + BLOCK_MEMBERS]))
                 for k in range(0, len(members), BLOCK_MEMBERS))


def _stored(member, function: str, *args) -> Store:
    """`function(args)` written into `member` through its last argument. The runtime has an out-of-line,
    in-place form of each function whose result generated code stores in a member: `R = f(x)` makes g++
    -O2 inline Eigen's assignment at each such line, about half of the time it takes to compile the
    constants of a large world."""
    return Store(member if not isinstance(member, str) else Member(member), Call(function, tuple(args)))


def _literal_position(kind: str, values) -> tuple[str, Call]:
    """The function and argument (for `_stored`) that give a constant position in `kind` coordinates."""
    return f"{kind}.to_cartesian", Call(f"{kind}.maker", tuple(Number(v) for v in values))


@dataclass(frozen=True)
class Check:
    call: Call
    setup: tuple = ()  # statements before the call (its local arrays)


@dataclass(frozen=True)
class EdgeUpdate:
    frame: str
    statements: tuple


@dataclass(frozen=True)
class BodyPart:
    """A private member function that holds one consecutive part of a long function body."""

    name: str
    statements: tuple
    reads_inputs: bool


@dataclass(frozen=True)
class Body:
    """The statements of one generated function (View::View, View::step, World::synchronize's checks),
    comments included: all of them, or, when split, the calls of its `parts`."""

    statements: tuple
    parts: tuple[BodyPart, ...] = ()


def _body(groups: list[list], name: str, args: tuple, limit: int = BODY_LIMIT, reads: list | None = None) -> Body:
    """`groups` (statements that stay together: a frame's update, a wind field's lines, a loop) as one
    body, or split into parts `NAME_1_`, `NAME_2_`, ... of at most `limit` lines (or one group).
    `reads[k]` says whether group k reads the step's inputs (None: look), so that a part that reads none
    marks its argument unused without a walk over every statement of a large world."""
    statements = [s for group in groups for s in group]
    if sum(statement_lines(s) for s in statements) <= limit:
        return Body(tuple(statements))
    chunks: list[list] = [[]]
    chunk_reads = [False]
    size = 0
    for k, group in enumerate(groups):
        group_size = sum(statement_lines(s) for s in group)
        if chunks[-1] and size + group_size > limit:
            chunks.append([])
            chunk_reads.append(False)
            size = 0
        chunks[-1].extend(group)
        known = None if reads is None else reads[k]
        chunk_reads[-1] = chunk_reads[-1] or (known if known is not None else reads_inputs(group))
        size += group_size
    parts = tuple(BodyPart(f"{name}_{k}_", tuple(chunk), read) for k, (chunk, read) in enumerate(zip(chunks, chunk_reads), start=1))
    return Body(tuple(Do(Invoke(part.name, args)) for part in parts), parts)


@dataclass(frozen=True)
class QueryPlan:
    name: str
    description: str  # the query in words, for the comment
    return_type: Type | None  # None: void (an array query writes its results)
    typedef: str  # NAME_type
    parameters: tuple[Param, ...]
    body: tuple
    argument_variables: tuple[Variable, ...]  # run: the structs the argument columns fill
    argument_columns: tuple[Column, ...]  # run: CSV columns that build the arguments
    arguments: tuple  # run: the arguments of the call
    output_columns: tuple[Column, ...]  # run: accessors of the result variable 'r'
    checked: bool = False  # the query validates its arguments into its last parameter, a worldc::Status&
    element_type: Type | None = None  # an array query ('at points'): the type of each of its results
    note: str = ""  # why the query reads a member named after other frames than its own

    @property
    def argument_checks(self) -> tuple[Call, ...]:
        """run: the checks of the argument columns that only run has (the coordinates of a point not given
        as Cartesian), before the query is called; the query checks the arguments it receives itself."""
        return tuple(c.check for c in self.argument_columns if c.check)


@dataclass(frozen=True)
class Plan:
    world: str
    namespace: str
    source_path: str  # relative to the project root, for the banner
    regenerate: str  # the command that regenerates these files
    header: str
    source: str
    frames: tuple[FramePlan, ...]
    wgs84_frames: tuple[FramePlan, ...]
    input_groups: tuple[InputGroup, ...]
    input_columns: tuple[Column, ...]
    checks: tuple[Check, ...]
    constants: tuple[Variable, ...]  # all of them, also when member_blocks declares them (and so on)
    constant_init: tuple
    edges: tuple[Variable, ...]
    edge_updates: tuple[EdgeUpdate, ...]
    composites: tuple[Variable, ...]
    composite_updates: tuple
    query_members: tuple[Variable, ...]
    query_updates: tuple
    twists: tuple[Variable, ...]
    twist_updates: tuple
    winds: tuple[plan_wind.WindBinding, ...]
    aeros: tuple[plan_aero.AeroBinding, ...]
    surfaces: tuple[plan_aero.SurfacePlan, ...]
    wind_data: tuple[plan_wind.WindBinding, ...]  # the gridded ones, whose data the source defines
    includes: tuple[str, ...]
    queries: tuple[QueryPlan, ...]
    member_blocks: tuple[MemberBlock, ...]  # base classes of the View (large worlds only)
    sections: tuple[Section, ...]  # the View's members by section, in the order declared
    initializers: tuple[tuple[str, object], ...]  # (member, argument) of the View's initializer list
    inputs_body: Body  # Inputs::Inputs: the fields' defaults
    constructor_body: Body  # View::View
    step_body: Body  # View::step
    check_body: Body  # the checks of World::synchronize
    dependencies: tuple[str, ...] = ()  # the files the world reads (grids, sections), as named, for the depfile
    sources: tuple[plan_sources.SourceFile, ...] = ()  # the source files and the definitions in each

    @property
    def step_reads_inputs(self) -> bool:
        """Whether View::step reads its argument (if not, it is marked unused)."""
        return bool(self.step_body.parts) or reads_inputs(self.step_body.statements)


class _Part:
    """The rotation R (a Mat3) or the position p (a Vec3) of a planned pose: a member, or an expression
    on one (its transpose). A planned part is computed only if something reads `expr`: the first read
    adds its member and statement (after those of the parts it reads, which it reads first)."""

    def __init__(self, frames: tuple[str, str], constant: bool, expr=None, make: Callable[[], object] | None = None,
                 inputs: tuple[_Part, ...] = ()) -> None:
        self.frames = frames  # (reference, frame): R_reference_frame or p_reference_frame, the name of a member of it
        self.constant = constant
        self._expr = expr
        self._make = make  # reads only parts of `inputs`, which are made first
        self._inputs = inputs

    @property
    def expr(self):
        if self._expr is None:
            # Make the unread inputs first, depth first and in order, with a stack of our own: a chain of
            # parts is as long as the pose tree is deep (10,000 frames), far beyond Python's recursion limit.
            stack = [self]
            while stack:
                part = stack[-1]
                unread = next((p for p in part._inputs if p._expr is None), None)
                if unread is not None:
                    stack.append(unread)
                    continue
                stack.pop()
                assert part._make is not None
                part._expr = part._make()
                part._make, part._inputs = None, ()
        return self._expr


@dataclass(frozen=True)
class _Pose:
    """A pose by its parts: R None is the identity (the reference's axes), p None zero (its origin)."""

    R: _Part | None
    p: _Part | None
    # (Y, T(top, Y), t) when this pose is T(top, Y) followed by pure translations, t in Y's axes: further
    # translations add to t, and only the position asked for is rotated (not each one on the way).
    shift: tuple[str, _Pose, _Part] | None = None

    @property
    def identity(self) -> bool:
        return self.R is None and self.p is None


_IDENTITY = _Pose(None, None)


def _member_name(expr) -> str:
    """The member an expression of a part reads (the part's own member, or the one it is the transpose of)."""
    return expr.of.name if isinstance(expr, Transposed) else expr.name


def _transposed(expr):
    return expr.of if isinstance(expr, Transposed) else Transposed(expr)


def _rotated(R, vector):
    """R * vector, or the vector itself when R is None (the same axes)."""
    return vector if R is None else Binary("*", R, vector)


def _apply(pose: _Pose, x):
    """R x + p: the coordinates in the reference of a point given as `x` in the frame."""
    if pose.R is None:
        return x if pose.p is None else Binary("+", pose.p.expr, x)
    rotated = Binary("*", pose.R.expr, x)
    return rotated if pose.p is None else Binary("+", rotated, pose.p.expr)


def _called(R, expr):
    """R applied to `expr` as a runtime call: what query functions use (an inline Eigen product in each of
    thousands of them is slow to compile)."""
    if R is None:
        return expr
    if isinstance(R, Transposed):
        return Call("rotate_back", (R.of, expr))
    return Call("rotate", (R, expr))


def _applied(pose: _Pose, x):
    """`_apply` as a runtime call, for query functions (see `_called`)."""
    if pose.R is None:
        return x if pose.p is None else Call("translate_point", (pose.p.expr, x))
    if pose.p is None:
        return Call("rotate", (pose.R.expr, x))
    return Call("transform_point", (pose.R.expr, pose.p.expr, x))


def check_call(domain: str, expr, element: str, field: str) -> Call:
    """The check of `expr` against `domain` (compiler/kinds/domains.py) that records (element, field) in `status`
    when it fails: NaN and infinities as not finite, a finite value outside as out of its domain."""
    d = domains.DOMAINS[domain]
    if domain == "latitude":  # its own code, latitude_out_of_range
        return Call("check_latitude", (expr, Text(element), Text(field), Local("status")))
    return Call("check_within", (expr, Number(d.low), Number(d.high), Text(element), Text(field), Text(d.text), Local("status")))


def plan(world: model.Model, source_path: str, regenerate: str, sources: int = 1) -> Plan:
    """The plan of one checked world, its definitions spread over `sources` source files. `source_path`
    and `regenerate` go into the banner verbatim."""
    planned = _Planner(world, source_path, regenerate).run()
    return dataclasses.replace(planned, sources=plan_sources.sources(planned, planned.source[:-len(".cpp")], sources))


class _Planner:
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

    # --- names and trees ----------------------------------------------------------------------------
    def _member(self, members: list[Variable], type_: Type, base: str, comment: str, key: tuple = ()) -> Member:
        """A new member of a section of the View, named after `base`. `key` orders it in its section (see
        `_in_source_order`); it depends only on what the member is, never on when it was first needed."""
        name = self._name(base)
        members.append(Variable(type_, name, comment))
        self.keys[name] = key
        return Member(name)

    def _position(self, frame: str) -> int:
        """A frame's place in the update order (parents first, then the file's order); RootFrame is -1."""
        return self.positions.get(frame, -1)

    def _in_source_order(self, members: list[Variable], statements: list) -> tuple[list[Variable], list]:
        """A section's members (each written by the statement at the same index) ordered by their keys,
        every statement after those of the members it reads. A member's key names the frames or the query
        it belongs to, so that adding a frame or a query to a world only adds lines to its code: the
        order of the others does not depend on which query first needed them (a priority topological
        sort keeps the relative order of the old members when new ones that they do not read are added)."""
        index = {m.name: k for k, m in enumerate(members)}
        readers: list[list[int]] = [[] for _ in members]
        waiting = [0] * len(members)
        for k, statement in enumerate(statements):
            own = members[k].name
            known = self.reads.get(own)  # a part's inputs, else what its statement names
            names = known if known is not None else (n.name for n in walk(statement) if isinstance(n, Member))
            reads = {name for name in names if name in index and name != own}
            waiting[k] = len(reads)
            for name in reads:
                readers[index[name]].append(k)
        ready = [(self.keys[m.name], k) for k, m in enumerate(members) if not waiting[k]]
        heapq.heapify(ready)
        order = []
        while ready:
            _, k = heapq.heappop(ready)
            order.append(k)
            for reader in readers[k]:
                waiting[reader] -= 1
                if not waiting[reader]:
                    heapq.heappush(ready, (self.keys[members[reader].name], reader))
        assert len(order) == len(members), "a cycle among the members of a section"
        return [members[k] for k in order], [statements[k] for k in order]

    def _name(self, base: str) -> str:
        """A member name unique in the View: the readable base, numbered only on a collision."""
        name, number = naming.member(base), 2
        while name in self.used_names:
            name = naming.member(base, number)
            number += 1
        self.used_names.add(name)
        return name

    def _tree_order(self) -> list[model.Frame]:
        """Parents before children; ties keep the order of the file (a stable topological sort)."""
        order: list[model.Frame] = []
        pending = list(self.world.frames)
        children: dict[str, list[model.Frame]] = {}
        for frame in pending:
            children.setdefault(frame.pose_parent, []).append(frame)
        # Take, in file order, every frame whose parent is placed: a heap of ready frames keeps it n log n.
        ready = [(f.index, f.name) for f in children.get(ROOT, [])]
        heapq.heapify(ready)
        while ready:
            _, name = heapq.heappop(ready)
            frame = self.frames[name]
            order.append(frame)
            for child in children.get(name, []):
                heapq.heappush(ready, (child.index, child.name))
        return order

    def _parent(self, name: str) -> str:
        return self.parents[name]

    def _lca(self, a: str, b: str) -> str:
        depth, jumps = self.depth, self.jumps
        if depth[a] < depth[b]:
            a, b = b, a
        rise = depth[a] - depth[b]
        for k, jump in enumerate(jumps):
            if rise >> k & 1:
                a = jump[a]
        if a == b:
            return a
        for jump in reversed(jumps):
            if jump[a] != jump[b]:
                a, b = jump[a], jump[b]
        return self.parents[a]

    # --- constant and per-step poses --------------------------------------------------------------------
    def _edge_literal(self, frame: model.Frame) -> tuple[tuple | None, tuple | None]:
        """The (function, arguments) that write the constant parts of a frame's edge into their member:
        (rotation or None, position or None)."""
        rotation = position = None
        if frame.position is not None and frame.position.values is not None:
            if frame.position.kind != "cartesian" or any(frame.position.values):
                position = _literal_position(frame.position.kind, frame.position.values)
        orientation = frame.orientation
        if orientation is not None and not frame.orientation_is_input:
            if orientation.kind == "ned":
                rotation = ("ned.to_rotation", Number(frame.position.values[0]), Number(frame.position.values[1]))
            elif orientation.kind == "euler321" and any(orientation.values):
                rotation = ("euler321.to_rotation", Call("euler321.maker", tuple(Number(v) for v in orientation.values)))
            elif orientation.kind == "quaternion_wxyz":
                w, x, y, z = orientation.values
                norm = (w * w + x * x + y * y + z * z) ** 0.5
                unit = (w / norm, x / norm, y / norm, z / norm)
                if unit != (1.0, 0.0, 0.0, 0.0):
                    rotation = ("quaternion_wxyz.to_rotation", Call("quaternion_wxyz.maker", tuple(Number(v) for v in unit)))
        return rotation, position

    def _part(self, type_: Type, frames: tuple[str, str], comment: str, inputs: list[_Part], per_step: str,
              statement: Callable[[Member], object], operation: str = "") -> _Part:
        """A part computed from `inputs` by `statement(member)`: at construction when they are all constant,
        else each step among the `per_step` updates ('composite' or 'query'). The same `operation` on the
        same inputs, reached by another path, gives the same part."""
        key = (operation, *inputs)
        if operation and key in self.operations:
            return self.operations[key]
        constant = True
        for part in inputs:
            constant = constant and part.constant

        def make() -> str:  # after the inputs' members and statements (see _Part.expr)
            if constant:
                members, updates, comment_end = self.constants, self.constant_init, " (constant)"
            elif per_step == "composite":
                members, updates, comment_end = self.composites, self.composite_updates, ""
            else:
                members, updates, comment_end = self.query_members, self.query_updates, ""
            key = (0, self._position(frames[1]), self._position(frames[0]), "R" if type_ == MAT3 else "p", operation,
                   tuple((self._position(i.frames[1]), self._position(i.frames[0])) for i in inputs))
            name = self._member(members, type_, naming.pose_part(type_ == MAT3, *frames),
                                comment + comment_end, key)
            updates.append(statement(name))
            self.reads[name.name] = [_member_name(part.expr) for part in inputs]
            return name

        part = _Part(frames, constant, make=make, inputs=tuple(inputs))
        if operation:
            self.operations[key] = part
        return part

    def _literal(self, name: str) -> _Pose:
        """The constant parts of a frame's own edge, its literal rotation and position (members when used)."""
        if name in self.literals:
            return self.literals[name]
        parent = self._parent(name)
        rotation, position = self._edge_literal(self.frames[name])
        R = p = None
        if rotation:
            R = self._part(MAT3, (parent, name), f"orientation of '{name}' relative to '{parent}'", [], "",
                           lambda member: _stored(member, *rotation))
        if position:
            p = self._part(VEC3, (parent, name), f"position of O_{name} relative to O_{parent}, in {parent} axes", [], "",
                           lambda member: _stored(member, *position))
        self.literals[name] = _Pose(R, p)
        return self.literals[name]

    def _fixed(self, top: str, frame: str) -> _Pose:
        """C(top, frame): the constant pose of `frame` relative to its ancestor `top` over fixed edges."""
        pending = []  # frames below the deepest memoized one, deepest first (iterative: trees can be deep)
        node = frame
        while node != top and (top, node) not in self.fixed:
            pending.append(node)
            node = self._parent(node)
        above = _IDENTITY if node == top else self.fixed[(top, node)]
        for node in reversed(pending):
            above = self._compose(above, self._literal(node), top, self._parent(node), node)
            self.fixed[(top, node)] = above
        return above

    def _compose(self, a: _Pose, b: _Pose, top: str, via: str, frame: str) -> _Pose:
        """T(top, frame) = a * b, a = T(top, via) and b = T(via, frame): only the parts that are not shared."""
        if a.identity:
            return b
        if b.identity:
            return a
        aR, ap, bR, bp = a.R, a.p, b.R, b.p
        if aR is not None and bR is None:  # a translation b in the axes of a: p = p_Y + R_Y t
            if a.shift is None:
                Y, base, t = via, a, bp
            else:
                Y, base, shift = a.shift  # the same sum, in Y's axes, whatever the top
                end = bp.frames[1]
                t = self._part(VEC3, (Y, end), f"position of O_{end} relative to O_{Y}, in {Y} axes", [shift, bp], "composite",
                               lambda m: _stored(m, "add_vectors", shift.expr, bp.expr), "+")
            return _Pose(aR, self._moved(base.p, aR, t, top, frame), (Y, base, t))
        if aR is None or bR is None:
            R = aR or bR
        else:
            axes = bR.frames[1]
            R = self._part(MAT3, (top, axes), f"orientation of '{axes}' relative to '{top}'", [aR, bR], "composite",
                           lambda m: _stored(m, "compose_rotations", aR.expr, bR.expr),
                           "compose_rotations")
        return _Pose(R, self._moved(ap, aR, bp, top, frame))

    def _moved(self, ap: _Part | None, aR: _Part | None, bp: _Part | None, top: str, frame: str) -> _Part | None:
        """p_top_frame = p_top_x + R_top_x p_x_frame, parts that are None being zero or the identity."""
        if bp is None or (ap is None and aR is None):
            return ap or bp
        # Named after the frames of its inputs, not of the pose asked for: frames that share an origin
        # share this part, and its name must not depend on which of them asked first.
        frames = (top, bp.frames[1])
        comment = f"position of O_{frames[1]} relative to O_{top}, in {top} axes"
        if aR is None:
            return self._part(VEC3, frames, comment, [ap, bp], "composite", lambda m: _stored(m, "add_vectors", ap.expr, bp.expr), "+")
        if ap is None:
            return self._part(VEC3, frames, comment, [aR, bp], "composite",
                              lambda m: _stored(m, "rotate", aR.expr, bp.expr), "rotate")
        return self._part(VEC3, frames, comment, [ap, aR, bp], "composite",
                          lambda m: _stored(m, "compose_positions", ap.expr, aR.expr, bp.expr),
                          "compose_positions")

    def _chain(self, top: str, frame: str) -> _Pose:
        """T(top, frame) for an ancestor `top` of `frame`."""
        if frame == top:
            return _IDENTITY
        if (top, frame) in self.chains:
            return self.chains[(top, frame)]
        # The moving frames on the path that have no memoized chain yet, deepest first.
        movers = []
        node = frame
        chains, parents, moving = self.chains, self.parents, self.moving
        while node != top and (top, node) not in chains:
            if moving[node]:
                movers.append(node)
            node = parents[node]
        head = _IDENTITY if node == top else self.chains[(top, node)]
        base = node  # head is T(top, base)
        for mover in reversed(movers):
            parent = self._parent(mover)
            above = self._compose(head, self._fixed(base, parent), top, base, parent) if parent != base else head
            if parent != base:
                self.chains[(top, parent)] = above
            head = self._compose(above, self.edge_poses[mover], top, parent, mover)
            self.chains[(top, mover)] = head
            base = mover
        result = head if base == frame else self._compose(head, self._fixed(base, frame), top, base, frame)
        self.chains[(top, frame)] = result
        return result

    def _relative(self, subject: str, reference: str) -> _Pose:
        """T(reference, subject): the pose of `subject` relative to `reference`, through their LCA."""
        key = (reference, subject)
        if key in self.relatives:
            return self.relatives[key]
        top = self._lca(subject, reference)
        to_subject = self._chain(top, subject)
        to_reference = self._chain(top, reference)
        if to_reference.identity:
            result = to_subject
        else:
            result = _Pose(self._relative_rotation(to_reference.R, to_subject.R),
                           self._relative_position(to_reference, to_subject, reference, subject, top))
        self.relatives[key] = result
        return result

    def _relative_rotation(self, Rb: _Part | None, Ra: _Part | None) -> _Part | None:
        """R_b_a = R_l_b^T R_l_a, once for each pair of axes."""
        if Rb is None or Ra is Rb:
            return Ra
        if Ra is None:
            return _Part((Rb.frames[1], Rb.frames[0]), Rb.constant, make=lambda: _transposed(Rb.expr), inputs=(Rb,))
        if (Rb, Ra) in self.relative_rotations:
            return self.relative_rotations[(Rb, Ra)]
        frames = (Rb.frames[1], Ra.frames[1])
        if (self._position(frames[1]), frames[1]) < (self._position(frames[0]), frames[0]):
            # The member is the rotation relative to the earlier frame, whichever query asks first.
            other = self._relative_rotation(Ra, Rb)
            part = _Part(frames, other.constant, make=lambda: _transposed(other.expr), inputs=(other,))
            self.relative_rotations[(Rb, Ra)] = part
            return part
        part = self._part(MAT3, frames, f"orientation of '{frames[1]}' relative to '{frames[0]}'", [Rb, Ra], "query",
                          lambda m: _stored(m, "relative_rotation", Rb.expr, Ra.expr))
        self.relative_rotations[(Rb, Ra)] = part
        return part

    def _relative_position(self, b: _Pose, a: _Pose, reference: str, subject: str, top: str) -> _Part | None:
        """p_b_a = R_l_b^T (p_l_a - p_l_b): O_subject relative to O_reference in reference axes."""
        R, pb, pa = b.R, b.p, a.p
        if pa is pb:
            return None
        if R is None and pb is None:
            return pa
        # Named after its inputs, not after the pair asked for (see _moved): the subject's origin is that
        # of the frame that owns pa, and the deeper of the owners of R and pb has the reference's origin
        # and axes both (the other is its ancestor, joined to it by pure rotations or translations).
        owners = [part.frames[1] for part in (R, pb) if part is not None]
        frames = (max(owners, key=lambda name: self.depth[name]), pa.frames[1] if pa is not None else top)
        comment = f"position of O_{frames[1]} relative to O_{frames[0]}, in {frames[0]} axes, through '{top}'"
        if R is None:
            if pa is None:
                return self._part(VEC3, frames, comment, [pb], "query", lambda m: _stored(m, "negate_vector", pb.expr), "-")
            return self._part(VEC3, frames, comment, [pa, pb], "query", lambda m: _stored(m, "subtract_vectors", pa.expr, pb.expr), "a - b")
        if pb is None:
            return self._part(VEC3, frames, comment, [R, pa], "query",
                              lambda m: _stored(m, "rotate_back", R.expr, pa.expr), "rotate_back")
        inputs = [R, pb] + ([pa] if pa is not None else [])
        return self._part(VEC3, frames, comment, inputs, "query",
                          lambda m: _stored(m, "relative_position", R.expr, pb.expr, pa.expr if pa else _ZERO),
                          "relative_position")

    def _rotation(self, target: str, source: str):
        """R_target_source, which expresses a vector given in `source` axes in `target` axes (None when
        they are the same): the rotation of the relative pose, planned once for each pair of frames."""
        if target == source:
            return None
        R = self._relative(source, target).R
        return None if R is None else R.expr

    def _origin(self, top: str, frame: str):
        """The position of O_frame relative to O_top, in top axes."""
        if frame == top:
            return _ZERO
        p = self._relative(frame, top).p
        return _ZERO if p is None else p.expr

    # --- twists along the twist tree ----------------------------------------------------------------
    def _twist_parent(self, name: str) -> str:
        return self.frames[name].twist_parent

    def _twist_lca(self, a: str, b: str) -> str:
        chain_b = {b}
        node = b
        while node != ROOT:
            node = self._twist_parent(node)
            chain_b.add(node)
        node = a
        while node not in chain_b:
            node = self._twist_parent(node)
        return node

    def _motion_vector(self, frame: model.Frame, which: str, top: str):
        """The declared velocity or angular velocity of `frame` relative to its twist parent, in `top`
        axes; None when it is zero (declared or derived)."""
        motion = frame.motion(which)
        if motion is None or motion.kind == "zero":
            return None
        if motion.kind == "transport_rate":
            velocity = self._motion_vector_in(frame, "velocity", frame.name)
            if frame.position_is_input:
                lat, height = Input((frame.name, "position", "latitude")), Input((frame.name, "position", "height"))
            else:
                lat, height = Number(frame.position.values[0]), Number(frame.position.values[2])
            return _rotated(self._rotation(top, frame.name), Call("transport_rate_ned", (lat, height, velocity)))
        return _rotated(self._rotation(top, motion.in_frame), self._motion_vector_in(frame, which, motion.in_frame))

    def _motion_vector_in(self, frame: model.Frame, which: str, axes: str):
        """A declared (input or constant) motion vector in `axes`."""
        motion = frame.motion(which)
        if motion.kind == "input":
            value = Call("to_vec3", (Input((frame.name, which)),))
        else:
            key = (frame.name, which)
            if key not in self.motion_constants:
                member = self._member(self.constants, VEC3, f"{which}_{frame.name}",
                                      f"{which} of '{frame.name}' in {motion.in_frame} axes (constant)",
                                      (0, self._position(frame.name), -2, which, "", ()))
                self.constant_init.append(_stored(member, *_literal_position("cartesian", motion.values)))
                self.motion_constants[key] = member
            value = self.motion_constants[key]
        return _rotated(self._rotation(axes, motion.in_frame), value) if axes != motion.in_frame else value

    def _twist(self, top: str, frame: str) -> Member | None:
        """The member holding the twist of `frame` relative to its twist ancestor `top`, reduced at
        O_frame, in top axes; None when that twist is zero."""
        if frame == top:
            return None
        chain = []
        node = frame
        while node != top and (top, node) not in self.twist_memo:
            chain.append(node)
            node = self._twist_parent(node)
        above = None if node == top else self.twist_memo[(top, node)]
        for node in reversed(chain):
            parent = self._twist_parent(node)
            angular = self._motion_vector(self.frames[node], "angular_velocity", top)
            linear = self._motion_vector(self.frames[node], "velocity", top)
            local = None if angular is None and linear is None else Make(TWIST, (angular or _ZERO, linear or _ZERO))
            if above is None and local is None:
                result = None
            else:
                if above is None:
                    value = local
                else:
                    value = Call("chain_twist", (above, self._origin(top, parent), self._origin(top, node), local or Make(TWIST)))
                result = self._member(self.twist_members, TWIST, f"twist_{top}_{node}",
                                      f"twist of '{node}' relative to '{top}', at O_{node}, in {top} axes",
                                      (0, self._position(node), self._position(top), "twist", "", ()))
                self.twist_updates.append(Assign(result, value))
            self.twist_memo[(top, node)] = result
            above = result
        return above

    # --- the whole plan -----------------------------------------------------------------------------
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
        for wind in self.world.winds:
            binding = plan_wind.bind(wind, self._name(f"wind_{wind.name}"))
            winds.append(binding)
            if binding.input_fields:
                groups.append(InputGroup(wind.name, binding.input_fields))
            for column, unit, meaning, domain in binding.columns:
                path = tuple(column.split("."))
                columns.append(Column(column, unit, f"{meaning} (wind '{wind.name}')", Input(path)))
                checks.append(Check(check_call(domain, Input(path), wind.name, ".".join(path[1:]))))
        self.aero_bindings = {a.name: self._aero_binding(a) for a in self.world.aeros}
        queries = [self._query(q) for q in self.world.queries]
        aeros = [self._aero_step(a, groups, defaults, columns, checks) for a in self.world.aeros]
        for members, statements in ((self.constants, self.constant_init), (self.composites, self.composite_updates),
                                    (self.query_members, self.query_updates), (self.twist_members, self.twist_updates)):
            members[:], statements[:] = self._in_source_order(members, statements)
        includes = ["worldc/geodesy.hpp", "worldc/make.hpp", "worldc/motion.hpp", "worldc/status.hpp", "worldc/transform.hpp",
                    "worldc/transport_rate.hpp", "worldc/typed.hpp", "worldc/version.hpp"]
        includes += sorted({h for w in winds for h in w.headers})
        if aeros:
            includes += ["worldc/aero/lifting_line.hpp", "worldc/aero/spanwise.hpp"]
        stem = self.world.name
        pose_sections = ((self.constants, "Constants", "Constant poses, folded once at construction."),
                         (edges, "Edges", "Moving edges, one per moving frame."),
                         (self.composites, "Compositions", "Compositions shared by the queries, each computed once per step."),
                         (self.query_members, "Relative", "Relative poses of the queries."))
        twist_section = (self.twist_members, "Twists", "Twists along the twist tree, each computed once per step.")
        wind_members = tuple(Variable(T("wind", w.model), w.member, f"wind '{w.name}' ({w.model}), in '{w.frame}'") for w in winds)
        aero_members = tuple(m for a in aeros for m in (
            Variable(T("LiftingLine"), a.member, f"aero '{a.name}'"),
            Variable(T("array", VEC3, a.strips), a.winds_member, f"aero '{a.name}': wind at each control point, in its axes")))
        sections = [Section(title, tuple(members), bool(_blocks(members, block))) for members, block, title in pose_sections]
        sections.append(Section("Wind fields, each written in its frame's local coordinates.", wind_members))
        sections.append(Section("Lifting lines, built and factorized at construction, and the wind at their control points.", aero_members))
        sections.append(Section(twist_section[2], tuple(twist_section[0]), bool(_blocks(*twist_section[:2]))))
        constructor = [[s] for s in self.constant_init] + [list(w.construction) for w in winds if w.construction]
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
            dependencies=tuple(dict.fromkeys([w.parameters["file"].text for w in self.world.winds if "file" in w.parameters]
                                             + [s.geometry for s in self.world.surfaces if s.geometry is not None])),
        )
        # The parts not read still hold closures that refer to this planner: drop the tables that hold
        # them, so that reference counting frees it all now (worldc runs without the cyclic collector).
        for table in (self.chains, self.fixed, self.relatives, self.literals, self.edge_poses, self.relative_rotations,
                      self.operations):
            table.clear()
        return plan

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
                self.edge_poses[name] = _Pose(R, p)
                updates.append(EdgeUpdate(name, tuple(statements)))
            for which, unit, what in (("velocity", "m/s", f"of O_{name}"), ("angular_velocity", "rad/s", f"of {name}")):
                motion = frame.motion(which)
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
        member = self._member(self.constants, VEC3, f"point_{name}", f"the point of query '{name}', in {subject} coordinates",
                              (1, self.query_positions[name], 0, "point", "", ()))
        self.constant_init.append(_stored(member, *_literal_position(query.at.kind, query.at.values)))
        return member, (), (), (), ()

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
            lines.append(Assign(w, _rotated(self._rotation(axes, wind.frame), Method(Member(_wind_member(wind.name)), "at", (local,))),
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

    def _aero_binding(self, element: model.Aero) -> plan_aero.AeroBinding:
        name = element.name
        return plan_aero.bind(element, self.world.surfaces_of(name), self._name(f"aero_{name}"), self._name(f"aero_wind_{name}"))

    def _aero_step(self, element: model.Aero, groups, defaults, columns, checks) -> plan_aero.AeroBinding:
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
            loop.append(Assign(w, _rotated(self._rotation(name, wind.frame), Method(Member(_wind_member(wind.name)), "at", (local,))),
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
        else:
            value = Number(density.values[0])
        lines.append(Do(Method(line, "step", (Member(binding.winds_member), motion, value))))
        return dataclasses.replace(binding, per_step=tuple(lines))

    def _surface_shape(self, surface: model.Surface, index: int, binding, groups, defaults, columns, checks) -> list:
        """`shape input`: one input per section (the declared section by default), checked, and the
        lifting line reshaped to them before the step's winds are evaluated at its control points."""
        name = surface.name
        fields, sections = [], []
        for k, section in enumerate(surface.sections, start=1):
            field = f"section_{k}"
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
        zero = (Loop(Local("count"), (Assign(Element(Local("winds"), (Local("i"),), subscript=True), Make(plan.element_type)),)), Return())
        lines = [Loop(Local("count"), tuple(Do(call) for call in calls))]
    else:
        zero = (Return(Make(plan.return_type, (_ZERO_OF.get(query.kind, _ZERO),))),)
        lines = [Do(call) for call in calls]
    prologue = (Do(Method(status, "clear")), *lines, UnlessOk(status, zero))
    arguments = (*plan.arguments, status) if plan.arguments else ()
    return dataclasses.replace(plan, parameters=(*plan.parameters, Param(T("Status"), "status", "ref")), body=prologue + plan.body,
                               arguments=arguments, checked=True)


# The zero of a query's result, by kind, when an argument is invalid (the others are vectors).
_ZERO_OF = {"twist": Make(TWIST), "wrench": Make(T("Wrench"))}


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


def _position_comment(frame: model.Frame) -> str:
    kind = frame.position.kind
    units = ", ".join(f"{c.name} [{SI_UNIT[c.unit]}]" for c in coordinates.KINDS[kind].components)
    return f"of O_{frame.name} relative to {frame.pose_parent}: {units}"


def _read_columns(query: str, result, kind, prefix: str, meaning: str = "") -> tuple[Column, ...]:
    """The columns of a result in the representation `kind` (a coordinate or orientation kind): each read
    of its reader, applied to the result, to a method of it, or to a runtime function of it."""
    reader = kind.reader
    base = Method(result, reader.method) if reader.method else Call(f"{kind.name}.reader", (result,)) if reader.function else result
    columns = []
    for r in reader.reads:
        if r.index is not None:
            read = Element(base, tuple(Integer(k) for k in r.index))
        else:
            read = Method(base, r.accessor) if r.call else Field(base, r.accessor)
        # A quantity of one value is its query's column (r.column ''), the others NAME.COMPONENT.
        column = f"{query}{prefix}.{r.column}" if r.column else f"{query}{prefix}"
        columns.append(Column(column, SI_UNIT[r.unit], f"{r.column} ({kind.name})" if r.column else meaning, read))
    return tuple(columns)


def _position_columns(query: str, result, representation: str, prefix: str) -> tuple[Column, ...]:
    return _read_columns(query, result, coordinates.KINDS[representation], prefix)


def _orientation_columns(query: str, result, representation: str, prefix: str) -> tuple[Column, ...]:
    return _read_columns(query, result, orientations.KINDS[representation], prefix)


def _wind_member(name: str) -> str:
    return naming.wind_member(name)


def _vector_columns(query: str, result, prefix: str, unit: str, what: str) -> tuple[Column, ...]:
    return tuple(Column(f"{query}{prefix}.{c}", unit, f"{c} of the {what}", Method(result, c)) for c in "xyz")


# The planner of each family of query kinds (compiler/kinds/queries.py: QueryKind.plan); pose, position
# and orientation queries are planned by _unchecked_query itself.
_Planner._FAMILIES = {"aero": _Planner._aero_query, "wind": _Planner._wind_query, "motion": _Planner._motion_query,
                      "wrench": _Planner._wrench_query}
