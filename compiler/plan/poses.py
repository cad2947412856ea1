"""Part of the plan stage: poses by their parts (the rotation R and the position p), composed along the
pose tree through the lowest common ancestor and memoized, each part a member computed once.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Callable

from .. import naming
from ..resolve import model
from ..resolve.model import ROOT
from .ir import MAT3, VEC3, Binary, Call, Member, Number, Transposed, Type, Variable, walk

from .records import _ZERO, _literal_position, _stored


class _Part:
    """The rotation R (a Mat3) or the position p (a Vec3) of a planned pose: a member, or an expression
    on one (its transpose). A planned part is computed only if something reads `expr`: the first read
    adds its member and statement (after those of the parts it reads, which it reads first)."""

    __slots__ = ("frames", "constant", "_expr", "_make", "_inputs")

    def __init__(self, frames: tuple[str, str], constant: bool, expr=None, make: Callable[[], object] | None = None,
                 inputs: tuple[_Part, ...] = ()) -> None:
        self.frames = frames  # (reference, frame): R_reference_frame or p_reference_frame, the name of a member of it
        self.constant = constant
        self._expr = expr
        self._make = make  # reads only parts of `inputs`, which are made first
        self._inputs = inputs

    @property
    def expr(self):
        if self._expr is not None:
            return self._expr
        # Make the unread inputs first, depth first and in order, with a stack of our own: a chain of
        # parts is as long as the pose tree is deep (10,000 frames), far beyond Python's recursion limit.
        stack = [self]
        while stack:
            part = stack[-1]
            for unread in part._inputs:
                if unread._expr is None:
                    stack.append(unread)
                    break
            else:
                stack.pop()
                assert part._make is not None
                part._expr = part._make()
                part._make, part._inputs = None, ()
        return self._expr


@dataclass(frozen=True, slots=True)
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


class PosePlanning:
    """The pose tree: member names and their order, the update order, lowest common ancestors, literal
    edges, fixed chains, moving chains and relative poses."""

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
        # In the keys' order first (a stable sort), so that a member's place is also its priority.
        keys = [self.keys[m.name] for m in members]
        by_key = sorted(range(len(members)), key=keys.__getitem__)
        members, statements = [members[k] for k in by_key], [statements[k] for k in by_key]
        place = {m.name: k for k, m in enumerate(members)}.get
        readers: list[list[int]] = [[] for _ in members]
        waiting = [0] * len(members)
        for k, statement in enumerate(statements):
            names = self.reads.get(members[k].name)  # a part's inputs, else what its statement names
            if names is None:
                names = [n.name for n in walk(statement) if isinstance(n, Member)]
            reads = {place(name) for name in names}
            reads.discard(None)
            reads.discard(k)
            waiting[k] = len(reads)
            for read in reads:
                readers[read].append(k)
        ready = [k for k in range(len(members)) if not waiting[k]]  # increasing: a heap already
        order = []
        while ready:
            k = heapq.heappop(ready)
            order.append(k)
            for reader in readers[k]:
                waiting[reader] -= 1
                if not waiting[reader]:
                    heapq.heappush(ready, reader)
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
        if operation:
            key = (operation, *inputs)
            if key in self.operations:
                return self.operations[key]
        constant = True
        for part in inputs:  # (a loop: a comprehension is a call, and this runs 100,000 times)
            constant = constant and part.constant
        rotation = type_.name == MAT3.name

        def make() -> str:  # after the inputs' members and statements (see _Part.expr)
            if constant:
                members, updates, comment_end = self.constants, self.constant_init, " (constant)"
            elif per_step == "composite":
                members, updates, comment_end = self.composites, self.composite_updates, ""
            else:
                members, updates, comment_end = self.query_members, self.query_updates, ""
            place = self.positions.get
            places, reads = [], []
            for part in inputs:  # made before this part
                places.append((place(part.frames[1], -1), place(part.frames[0], -1)))
                reads.append(_member_name(part._expr))
            order = (0, place(frames[1], -1), place(frames[0], -1), "R" if rotation else "p", operation, tuple(places))
            name = self._member(members, type_, naming.pose_part(rotation, *frames), comment + comment_end, order)
            updates.append(statement(name))
            self.reads[name.name] = reads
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
