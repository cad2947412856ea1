"""The model: a resolved world, in SI units, with every name checked to exist. What `check` and `plan` read.

Produced by `resolve.resolve` from the syntax tree. Frames keep their source order and the span of every
word a later message may point at.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..diagnostics import Span
from ..kinds import orientations

ROOT = "RootFrame"

ELLIPSOIDS = ("wgs84",)


@dataclass(frozen=True)
class Coordinates:
    """A position: constant components in SI (`values`), or a per-step input (`values` is None)."""

    kind: str
    values: tuple[float, ...] | None
    span: Span

    @property
    def is_input(self) -> bool:
        return self.values is None


@dataclass(frozen=True)
class Orientation:
    """The orientation of a frame relative to its pose parent."""

    kind: str  # identity | ned | euler321 | quaternion_wxyz
    values: tuple[float, ...] | None
    span: Span

    @property
    def is_input(self) -> bool:
        return self.kind in orientations.VALUED and self.values is None


@dataclass(frozen=True)
class Motion:
    """A declared velocity or angular velocity of a frame relative to its twist parent."""

    kind: str  # input | zero | constant | transport_rate | from | wgs84_rates
    values: tuple[float, ...] | None  # SI, for a constant
    in_frame: str | None  # the axes its components are given in (input, constant)
    in_span: Span | None
    span: Span
    source: str | None = None  # `velocity from FRAME`: the frame whose declared velocity this is (same origin)
    source_span: Span | None = None


@dataclass(frozen=True)
class Frame:
    name: str
    span: Span
    pose_parent: str
    pose_parent_span: Span
    twist_parent: str
    twist_parent_span: Span
    position: Coordinates | None  # None: the origin coincides with the parent's
    orientation: Orientation | None  # None: identity
    ellipsoid: str | None  # 'wgs84' marks an Earth-centred, Earth-fixed frame of that ellipsoid
    ellipsoid_span: Span | None
    index: int  # source order
    velocity: Motion | None = None  # of O_frame relative to the twist parent
    angular_velocity: Motion | None = None  # of the frame relative to the twist parent

    @property
    def twist_parent_given(self) -> bool:
        return self.twist_parent_span != self.pose_parent_span

    def motion(self, which: str) -> Motion | None:
        return self.velocity if which == "velocity" else self.angular_velocity

    def motion_known(self, which: str) -> bool:
        """Declared, or zero because the frame rides on its pose parent and that part of its pose is constant."""
        if self.motion(which) is not None:
            return True
        if self.twist_parent != self.pose_parent:
            return False
        return not (self.position_is_input if which == "velocity" else self.orientation_is_input)

    @property
    def position_is_input(self) -> bool:
        return self.position is not None and self.position.is_input

    @property
    def orientation_is_input(self) -> bool:
        # 'ned' follows the position: it moves when the position does.
        if self.orientation is None:
            return False
        if self.orientation.kind == "ned":
            return self.position_is_input
        return self.orientation.is_input

    @property
    def moving(self) -> bool:
        return self.position_is_input or self.orientation_is_input


@dataclass(frozen=True)
class Query:
    """A client's question: `KIND of OF [at POINT] relative_to B [in C] [as REPRESENTATION]`, or for a
    wrench `wrench of OF [at POINT] moved_to B in C`."""

    name: str
    span: Span
    kind: str  # pose | position | orientation | velocity | angular_velocity | twist | wrench | wind | relative_wind
    #            | delta_wrench | mean_wind (of an aero element) | circulation | angle_of_attack (of a surface)
    of: str
    of_span: Span
    at: Coordinates | None  # a point given in OF's coordinates, for position queries
    relative_to: str  # for a wrench: the frame whose origin it is moved to ('moved_to')
    relative_to_span: Span
    in_frame: str | None  # expression frame of vectors (None for orientation)
    in_span: Span | None
    representation: str  # cartesian | spherical | cylindrical | wgs84 | euler321 | quaternion_wxyz | matrix | ''
    representation_span: Span | None
    fields: tuple[str, ...] | None = None  # wind queries: the named subset ('from'), None for all
    fields_span: Span | None = None
    points: bool = False  # wind queries: 'at points', a run-time array of points of OF
    span_length: tuple[float, float] | None = None  # gust_rates: the span b and length l [m] of the differences
    # 'delayed D' (delay_input False) or 'delayed input up_to D' (a run-time delay of at most D) [s]; None: now
    delay: float | None = None
    delay_input: bool = False
    delay_span: Span | None = None
    sensor: str | None = None  # a sensor query's sensor ('by NAME')
    sensor_span: Span | None = None


@dataclass(frozen=True)
class WorldBlock:
    """The world block's properties, each None when not given."""

    earth: object  # syntax.Word of 'earth FRAME'
    max_step_rate: float | None  # Hz
    max_step_rate_span: Span | None


@dataclass(frozen=True)
class WindParameter:
    """One parameter of a wind field: constant values in SI, a per-step input, a word, or a file."""

    name: str
    kind: str  # constant | input | parameter | word | file | frame (text: its name)
    values: tuple[float, ...] | None  # SI, for a constant (one value, or three for a vector)
    text: str | None  # the word, or the file path as written
    span: Span  # of the parameter's name
    value_span: Span  # of its value


@dataclass(frozen=True)
class WindGrid:
    """A gridded field read from its file at compile time (compiler/read/windgrid.py)."""

    origin: tuple[float, float, float]
    spacing: tuple[float, float, float]
    size: tuple[int, int, int]
    values: tuple[float, ...]  # u, v, w per node, x index fastest


@dataclass(frozen=True)
class TerrainGrid:
    """A terrain's elevations read from its file at compile time (compiler/read/terraingrid.py)."""

    axes: str  # 'local' (x, y of the terrain's frame [m]) or 'geodetic' (latitude, longitude [rad])
    origin: tuple[float, float]  # the first node: (x0, y0) [m] or (latitude, longitude) [rad]
    spacing: tuple[float, float]  # between nodes: (dx, dy) [m] or (dlatitude, dlongitude) [rad]
    size: tuple[int, int]  # nodes along each axis, each >= 2
    values: tuple[float, ...]  # elevations [m] (above the frame's x-y plane, or the ellipsoid), first index fastest


@dataclass(frozen=True)
class UserQuantity:
    """A parameter or input of a user-written wind model: the member of its C++ struct of that name."""

    name: str
    shape: str  # scalar | vector | integer
    kind: str  # its unit kind (units.SI_UNIT), 'dimensionless' for a plain number or an integer
    input: bool  # a member of the type's Inputs (each step), else of its Parameters (at construction, reset)
    span: Span


@dataclass(frozen=True)
class UserWindModel:
    """`wind_model NAME`: a wind field written in C++98 by the user (worldc/wind/user_field.hpp), that
    `wind` declarations name as their model."""

    name: str
    span: Span
    header: str  # as written: relative to the .world file, and so #included
    header_span: Span
    type: tuple[str, ...]  # the C++ type's qualified name, part by part
    quantities: tuple[UserQuantity, ...]


@dataclass(frozen=True)
class Wind:
    """`wind NAME : FRAME`: a field written in FRAME's local coordinates, moving with FRAME."""

    name: str
    span: Span
    frame: str
    frame_span: Span
    model: str
    model_span: Span
    parameters: dict[str, WindParameter]
    index: int
    grid: WindGrid | None = None
    user: UserWindModel | None = None  # the model, when it is one of the file's `wind_model`s


@dataclass(frozen=True)
class Sensor:
    """`camera | magnetic_model | sun | station | terrain NAME : FRAME`: a sensor, or a source that
    sensors measure, at FRAME's origin with FRAME's axes (kinds/sensors.py)."""

    name: str
    span: Span
    keyword: str  # its declaration's keyword: the entry of kinds/sensors.SENSORS
    frame: str
    frame_span: Span
    model: str
    model_span: Span
    parameters: dict[str, WindParameter]
    index: int
    grid: TerrainGrid | None = None
    user: None = None  # bound as a wind field is (plan/wind.bind), never written by the user


@dataclass(frozen=True)
class Section:
    """One section of a lifting surface: its quarter-chord point in the aero element's coordinates [m],
    chord [m] and twist [rad, leading edge up]."""

    point: tuple[float, float, float]
    chord: float
    twist: float
    span: Span  # of the section line, or of the geometry file's name for a section read from it
    where: str  # 'line 12 of "wing.sections"' for a section from a file, '' for an inline one


@dataclass(frozen=True)
class Surface:
    """`surface NAME : AERO`: spanwise strips of one lifting surface, from one tip to the other."""

    name: str
    span: Span
    aero: str
    aero_span: Span
    sections: tuple[Section, ...]
    lift_slope: float  # section lift slope a0 [1/rad]
    zero_lift_angle: float  # [rad]
    stations: int  # strips (horseshoe vortices) of the surface
    stations_span: Span | None
    spacing: str  # cosine | uniform
    index: int
    geometry: str | None = None  # the sections file as written, if the sections come from one
    shape_input: bool = False  # 'shape input': the sections are per-step inputs (the declared ones by default)
    incidence: float = 0.0  # [rad], the setting angle of the whole surface, added to every section's twist
    # Which of lift_slope, zero_lift_angle, incidence are run-time parameters (World::reset), in that
    # order; the values above are then their defaults.
    parameters: tuple[str, ...] = ()


@dataclass(frozen=True)
class Aero:
    """`aero NAME : FRAME`: a lifting-line element. It is also a frame, fixed in FRAME, whose origin is
    the moment reference point and whose axes carry the surfaces' geometry and the results."""

    name: str
    span: Span
    density: WindParameter  # air density [kg/m^3], constant or input
    wake: str  # fixed (trailing legs along -x of the element) | aligned (along the mean flow, each step)
    index: int
    # (S [m^2], b [m], c [m]) of its coefficients, or None when not declared (then no 'coefficients' query, E408)
    reference: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class Model:
    name: str
    name_span: Span
    source_path: str
    frames: tuple[Frame, ...]
    queries: tuple[Query, ...]
    by_name: dict[str, Frame] = field(default_factory=dict, compare=False, hash=False, repr=False)
    winds: tuple[Wind, ...] = ()
    aeros: tuple[Aero, ...] = ()
    surfaces: tuple[Surface, ...] = ()
    wind_models: tuple[UserWindModel, ...] = ()
    sensors: tuple[Sensor, ...] = ()
    earth: str | None = None  # the frame winds are relative to ('earth FRAME' in the world block)
    earth_span: Span | None = None
    max_step_rate: float | None = None  # Hz: the histories of delayed queries hold their delay at this rate
    max_step_rate_span: Span | None = None

    def frame(self, name: str) -> Frame | None:
        return self.by_name.get(name)

    def earth_of(self, frame: str) -> str | None:
        """The frame with 'ellipsoid wgs84' that `frame` is in: itself or its nearest pose ancestor with
        one (None in a pose cycle, which check reports)."""
        for _ in range(len(self.frames) + 1):
            record = self.by_name.get(frame)
            if record is None:
                return None
            if record.ellipsoid is not None:
                return frame
            frame = record.pose_parent
        return None

    def sensor(self, name: str) -> Sensor | None:
        return next((s for s in self.sensors if s.name == name), None)

    def aero(self, name: str) -> Aero | None:
        return next((a for a in self.aeros if a.name == name), None)

    def surfaces_of(self, aero: str) -> tuple[Surface, ...]:
        return tuple(s for s in self.surfaces if s.aero == aero)

    def twist_chain(self, frame: str) -> list[str]:
        """`frame` and its twist ancestors, up to and including RootFrame. Only for an acyclic twist tree
        (check walks chains only after it found no cycle); a loop here is a bug, reported, not a hang."""
        chain = [frame]
        while chain[-1] != ROOT:
            chain.append(self.by_name[chain[-1]].twist_parent)
            if len(chain) > len(self.frames) + 1:
                raise AssertionError(f"the twist chain of '{frame}' does not end at {ROOT}")
        return chain

    def twist_lca(self, a: str, b: str) -> str:
        """The lowest common ancestor of two frames in the twist tree (check's and the plan's)."""
        above_b = set(self.twist_chain(b))
        return next(name for name in self.twist_chain(a) if name in above_b)

    def earth_frame(self) -> str | None:
        """The frame winds are relative to: 'earth FRAME', else the single WGS-84 frame, else None."""
        if self.earth is not None:
            return self.earth
        ellipsoids = [f.name for f in self.frames if f.ellipsoid is not None]
        return ellipsoids[0] if len(ellipsoids) == 1 else None
