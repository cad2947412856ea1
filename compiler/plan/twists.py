"""Part of the plan stage: twists along the twist tree, each of a frame relative to a twist ancestor,
reduced at the frame's origin, in the ancestor's axes: one member per pair, computed once per step.
"""

from __future__ import annotations


from .. import naming
from ..resolve import model
from .ir import TWIST, VEC3, Assign, Call, Input, Make, Member, Number

from .records import _ZERO, _literal_position, _stored
from .poses import _rotated


class TwistPlanning:
    """The twist tree (see the module's docstring)."""

    def _twist_parent(self, name: str) -> str:
        return self.frames[name].twist_parent

    def _twist_lca(self, a: str, b: str) -> str:
        return self.world.twist_lca(a, b)

    def _motion_vector(self, frame: model.Frame, which: str, top: str):
        """The declared velocity or angular velocity of `frame` relative to its twist parent, in `top`
        axes; None when it is zero (declared or derived)."""
        motion = frame.motion(which)
        if motion is None or motion.kind == "zero":
            return None
        if motion.kind == "from":  # the same point, relative to the same twist parent (check, E316)
            return self._motion_vector(self.frames[motion.source], which, top)
        if motion.kind == "wgs84_rates":  # in the frame's own axes, north, east, down (check, E317)
            return _rotated(self._rotation(top, frame.name), self._motion_vector_in(frame, which, frame.name))
        if motion.kind == "transport_rate":
            velocity = self._motion_vector_in(frame, "velocity", frame.name)
            if frame.position_is_input:
                lat, height = Input((frame.name, "position", "latitude")), Input((frame.name, "position", "height"))
            else:
                lat, height = Number(frame.position.values[0]), Number(frame.position.values[2])
            return _rotated(self._rotation(top, frame.name), Call("transport_rate_ned", (lat, height, velocity)))
        return _rotated(self._rotation(top, motion.in_frame), self._motion_vector_in(frame, which, motion.in_frame))

    def _motion_vector_in(self, frame: model.Frame, which: str, axes: str):
        """A declared (input or constant, or taken `from` a frame that declares one) motion vector in `axes`."""
        motion = frame.motion(which)
        if motion.kind == "from":
            return self._motion_vector_in(self.frames[motion.source], which, axes)
        if motion.kind == "wgs84_rates":  # the member its edge update writes (plan/inputs.py)
            ned = self.ned_velocities[frame.name]
            return _rotated(self._rotation(axes, frame.name), ned) if axes != frame.name else ned
        if motion.kind == "input":
            value = Call("to_vec3", (Input((frame.name, which)),))
        else:
            key = (frame.name, which)
            if key not in self.motion_constants:
                member = self._member(self.constants, VEC3, naming.motion_constant(which, frame.name),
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
                result = self._member(self.twist_members, TWIST, naming.twist(top, node),
                                      f"twist of '{node}' relative to '{top}', at O_{node}, in {top} axes",
                                      (0, self._position(node), self._position(top), "twist", "", ()))
                self.twist_updates.append(Assign(result, value))
            self.twist_memo[(top, node)] = result
            above = result
        return above
