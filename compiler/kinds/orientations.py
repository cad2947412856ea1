"""Orientation kinds: how a frame's axes are given relative to its parent (`orientation KIND ...`), and
the representations an orientation query's result is read in (`as KIND`). One record per kind, read by
resolve (words, components and units), check, the plan (run-time struct, maker, conversion to a
rotation, readers) and the reference's tables (dsl/REFERENCE.md §2.2, §6.2)."""

from __future__ import annotations

from dataclasses import dataclass

from .base import Component, Read, Reader


@dataclass(frozen=True)
class OrientationKind:
    name: str
    meaning: str  # for the reference
    components: tuple[Component, ...] = ()  # the values it takes (constants or 'input'); () takes none
    declared: bool = True  # a frame's 'orientation' may be of this kind ('matrix' is only a representation)
    runtime_type: str = ""  # the POD of an input of this kind (worldc/types.hpp)
    maker: str = ""  # the function that builds that POD (worldc/make.hpp)
    to_rotation: str = ""  # the function from that POD (ned: from latitude and longitude) to R_parent_frame
    reader: Reader | None = None  # an orientation result `as` this kind; None: not a representation

    @property
    def takes_values(self) -> bool:
        return bool(self.components)

    @property
    def pairs(self) -> tuple[tuple[str, str], ...]:
        """(component, unit kind) of each component, in order."""
        return tuple((c.name, c.unit) for c in self.components)


KINDS: dict[str, OrientationKind] = {
    k.name: k
    for k in (
        OrientationKind("identity", "the axes are those of the parent"),
        OrientationKind("ned", "north, east, down at the frame's own WGS-84 position",
                        to_rotation="worldc::rotation_ecef_from_ned"),
        OrientationKind(
            "euler321", "aerospace 3-2-1 Euler angles of the frame relative to its parent",
            tuple(Component(c, "angle", "angle") for c in ("yaw", "pitch", "roll")),
            runtime_type="worldc::Euler321", maker="worldc::euler321", to_rotation="worldc::rotation_from_euler321",
            reader=Reader(tuple(Read(c, "angle", c) for c in ("yaw", "pitch", "roll")), method="euler321")),
        OrientationKind(
            "quaternion_wxyz", "Hamilton unit quaternion, scalar first",
            tuple(Component(c, "dimensionless", "") for c in "wxyz"),
            runtime_type="worldc::Quaternion", maker="worldc::quaternion", to_rotation="worldc::rotation_from_quaternion",
            reader=Reader(tuple(Read(c, "dimensionless", c) for c in "wxyz"), method="quaternion")),
        OrientationKind(
            "matrix", "the nine entries r11 ... r33 of the rotation matrix (row, column, from 1)", declared=False,
            reader=Reader(tuple(Read(f"r{i + 1}{j + 1}", "dimensionless", "", index=(i, j)) for i in range(3) for j in range(3)),
                          method="matrix")),
    )
}

# The words of a frame's 'orientation', in the order messages list them.
WORDS: tuple[str, ...] = tuple(k.name for k in KINDS.values() if k.declared)
# The kinds that take values (constants or inputs), with their components.
VALUED: dict[str, OrientationKind] = {k.name: k for k in KINDS.values() if k.declared and k.takes_values}
