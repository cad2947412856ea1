"""Stage 3, check: the rules that need the whole model. Cycles in the pose and twist trees, where WGS-84
positions and NED orientations have a meaning, constant values in range, and what each query may ask.

Input: `model.Model`; output: diagnostics only (E3xx, E4xx). The plan runs only on a model with no errors,
so it may assume two acyclic trees rooted at RootFrame.
"""

from __future__ import annotations

import math

from . import aero as check_aero
from . import sensors as check_sensors
from ..resolve import model
from ..kinds import coordinates, domains, queries
from ..diagnostics import Note, Sink

# A constant quaternion is normalized at compile time if its norm is this close to 1 (four printed
# digits give ~1e-4); further away it is more likely a typo than rounding.
CONSTANT_QUATERNION_TOLERANCE = 1e-3


def check(world: model.Model, sink: Sink) -> None:
    # The checks below that walk twist chains (E406) run only on acyclic trees: a chain that loops never
    # ends. A pose cycle is also a twist cycle (defaulted twist parents) even when reported only once.
    broken = _cycles(world, sink, "pose_parent", "E301", "pose parents")
    broken |= _cycles(world, sink, "twist_parent", "E302", "twist parents", explicit_only=True)
    chains = not broken
    for frame in world.frames:
        _frame(world, frame, sink)
    for query in world.queries:
        _query(world, query, sink)
        if query.delay is not None:
            _history(world, query, sink)
        kind = queries.KINDS[query.kind]
        if kind.twists == "relative_to" and chains:
            _twists_known(world, f"query '{query.name}'", query.span, sink, query.of, query.relative_to)
        if kind.twists == "earth":
            earth = world.earth_frame()
            if earth is None:
                sink.error("E323", f"query '{query.name}' needs the Earth-fixed frame that winds are relative to: write 'earth FRAME' in the world block",
                           query.span, Note("without it, the single frame with 'ellipsoid wgs84' is the Earth frame; this world has none or several"))
            elif chains:
                _twists_known(world, f"query '{query.name}'", query.span, sink, query.of, earth)
        if kind.winds and not world.winds:
            sink.warning("W501", f"query '{query.name}' asks for the wind of a world without wind fields: it is always zero", query.span)
    for aero in world.aeros:
        check_aero.aero(world, aero, sink)
        earth = world.earth_frame()
        if earth is None:
            sink.error("E323", f"aero element '{aero.name}' needs the Earth-fixed frame that winds are relative to: write 'earth FRAME' in the world block",
                       aero.span, Note("the air velocity at each strip is the wind minus the strip's velocity relative to that frame"))
        elif chains:
            _twists_known(world, f"aero element '{aero.name}'", aero.span, sink, aero.name, earth)
    for surface in world.surfaces:
        check_aero.surface(surface, sink)
    for record in world.sensors:
        check_sensors.sensor(world, record, sink)
    if chains:
        for query in world.queries:
            check_sensors.query(world, query, sink)


def _twists_known(world: model.Model, who: str, span, sink: Sink, subject: str, reference: str) -> None:
    """Every frame between `subject` and `reference` and their common twist ancestor needs its twist
    (`who` needs it: "query 'q'", "aero element 'A'")."""
    top = world.twist_lca(subject, reference)
    for end in (subject, reference):
        for name in world.twist_chain(end):
            if name == top:
                break
            frame = world.frame(name)
            for which in ("velocity", "angular_velocity"):
                if frame.motion_known(which):
                    continue
                word = which.replace("_", " ")
                why = ("its twist parent is not its pose parent" if frame.twist_parent != frame.pose_parent
                       else f"its {'position' if which == 'velocity' else 'orientation'} is an input")
                sink.error("E406", f"{who} needs the {word} of '{name}' relative to its twist parent '{frame.twist_parent}', which is not declared ({why})",
                           span, Note(f"declare '{which} input in FRAME' or '{which} zero' in frame '{name}'", frame.span))


def _cycles(world: model.Model, sink: Sink, attribute: str, code: str, what: str, explicit_only: bool = False) -> bool:
    """Report each cycle once, at the frame of the cycle that comes first in the file; True if there is
    a cycle. With `explicit_only`, a cycle made only of defaulted twist parents is the pose cycle, already
    reported (it is still a cycle). Linear: a frame whose chain was already walked is not walked again."""
    found = False
    settled: set[str] = {model.ROOT}  # chains known to end (at the root, or in a reported cycle)
    for frame in world.frames:
        chain: list[str] = []
        on_chain: set[str] = set()
        name = frame.name
        while name not in settled and name not in on_chain:
            current = world.frame(name)
            if current is None:
                break
            on_chain.add(name)
            chain.append(name)
            name = getattr(current, attribute)
        settled.update(chain)
        if name not in on_chain:
            continue
        cycle = chain[chain.index(name):]
        found = True
        if explicit_only and not any(world.frame(n).twist_parent_given for n in cycle):
            continue
        first = min((world.frame(n) for n in cycle), key=lambda f: f.index)
        start = cycle.index(first.name)
        ordered = cycle[start:] + cycle[:start]
        span = first.pose_parent_span if attribute == "pose_parent" else first.twist_parent_span
        sink.error(code, f"the {what} form a cycle: " + _cycle_text(ordered), span,
                   Note(f"every chain of {what} must end at {model.ROOT}"))
    return found


# A cycle of more frames is shown by its first and last few, so that its message stays one readable line.
CYCLE_SHOWN = 12


def _cycle_text(ordered: list[str]) -> str:
    """'A -> B -> C -> A'; a long cycle as 'A -> ... (N more frames) ... -> Z -> A'."""
    names = ordered + [ordered[0]]
    if len(ordered) > CYCLE_SHOWN:
        half = CYCLE_SHOWN // 2
        names = names[:half] + [f"... ({len(ordered) - CYCLE_SHOWN} more frames) ..."] + names[-half:]
    return " -> ".join(names)


def _frame(world: model.Model, frame: model.Frame, sink: Sink) -> None:
    parent = world.frame(frame.pose_parent)
    position = frame.position
    if position is not None and coordinates.KINDS[position.kind].geodetic and (parent is None or parent.ellipsoid is None):
        sink.error("E304", f"'position {position.kind}' of '{frame.name}' needs a pose parent with 'ellipsoid wgs84' (an Earth-centred, Earth-fixed frame); '{frame.pose_parent}' is not one",
                   position.span, Note(f"declare 'ellipsoid wgs84' in '{frame.pose_parent}', or give the position in another coordinate kind",
                                       parent.span if parent else None))
    orientation = frame.orientation
    if orientation is not None and orientation.kind == "ned" and (position is None or position.kind != "wgs84"):
        sink.error("E303", f"'orientation ned' of '{frame.name}' needs 'position wgs84': north, east and down are defined at a WGS-84 position relative to an Earth-centred, Earth-fixed parent",
                   orientation.span)
    if position is not None and position.values is not None:
        outside = _angle_out_of_range(position, f"'{frame.name}'")
        if outside:
            sink.error("E310", outside, position.span)
        negative = _negative(position)
        if negative:
            sink.error("E310", f"the {negative} of '{frame.name}' is negative", position.span)
    angular = frame.angular_velocity
    if angular is not None and angular.kind == "transport_rate":
        ned = (position is not None and position.kind == "wgs84" and orientation is not None and orientation.kind == "ned")
        if not ned or frame.twist_parent != frame.pose_parent:
            sink.error("E315", f"'angular_velocity transport_rate' of '{frame.name}' needs 'position wgs84', 'orientation ned' and the twist parent equal to the pose parent (the ellipsoid frame)",
                       angular.span)
        elif frame.velocity is None:
            sink.error("E315", f"'angular_velocity transport_rate' of '{frame.name}' follows from its velocity over the ellipsoid: declare 'velocity input in FRAME'",
                       angular.span)
    velocity = frame.velocity
    if velocity is not None and velocity.kind == "from":
        _velocity_from(world, frame, velocity, sink)
    if velocity is not None and velocity.kind == "wgs84_rates":
        ned = position is not None and position.kind == "wgs84" and orientation is not None and orientation.kind == "ned"
        if not ned or position.values is not None or frame.twist_parent != frame.pose_parent:
            sink.error("E317", f"'velocity wgs84_rates' of '{frame.name}' needs 'position wgs84 input', 'orientation ned' and "
                       "the twist parent equal to the pose parent (the ellipsoid frame): the rates are those of the "
                       "frame's own latitude, longitude and height", velocity.span)
    if orientation is not None and orientation.kind == "quaternion_wxyz" and orientation.values is not None:
        norm = math.sqrt(sum(v * v for v in orientation.values))
        if abs(norm - 1.0) > CONSTANT_QUATERNION_TOLERANCE:
            sink.error("E310", f"the quaternion of '{frame.name}' has norm {norm:.6g}; a rotation needs norm 1 (within {CONSTANT_QUATERNION_TOLERANCE:g}, then it is normalized)",
                       orientation.span)


def _velocity_from(world: model.Model, frame: model.Frame, motion: model.Motion, sink: Sink) -> None:
    """`velocity from S`: V(O_frame / P) is V(O_S / P) when the two origins are one point and the twist
    parent P is the same; S must declare that velocity itself (input or constant), not take it."""
    source = world.frame(motion.source)
    whose = f"'velocity from {motion.source}' of '{frame.name}'"
    if source is None or source.name == frame.name:
        what = "names the frame itself" if source is not None else "names RootFrame, which has no velocity"
        sink.error("E316", f"{whose} {what}: name the frame whose origin is this frame's and whose velocity is declared",
                   motion.source_span)
        return
    if _origin_owner(world, frame.name) != _origin_owner(world, source.name):
        sink.error("E316", f"{whose} needs the two frames to have one origin: one hung from the other, or both from one frame, "
                   "through edges without a position or with 'position cartesian (0, 0, 0)'", motion.source_span,
                   Note(f"'{source.name}' is declared here", source.span))
    elif source.twist_parent != frame.twist_parent:
        sink.error("E316", f"{whose} needs the two frames to have one twist parent: the velocity of '{source.name}' is relative "
                   f"to '{source.twist_parent}', that of '{frame.name}' to '{frame.twist_parent}'", motion.source_span,
                   Note(f"'{source.name}' is declared here", source.span))
    elif source.velocity is not None and source.velocity.kind == "from":
        sink.error("E316", f"{whose} names a frame that takes its own velocity from '{source.velocity.source}': take it from "
                   f"'{source.velocity.source}' directly", motion.source_span, Note(f"'{source.name}' is declared here", source.span))
    elif source.velocity is None or source.velocity.kind not in ("input", "constant", "wgs84_rates"):
        given = "no velocity" if source.velocity is None else f"'velocity {source.velocity.kind}'"
        sink.error("E316", f"{whose} takes a declared velocity, and '{source.name}' has {given}: declare "
                   f"'velocity input in FRAME' or a constant in '{source.name}'" + (", or write 'velocity zero' here"
                                                                                    if given == "'velocity zero'" else ""),
                   motion.source_span, Note(f"'{source.name}' is declared here", source.span))


def _origin_owner(world: model.Model, name: str) -> str:
    """The highest frame whose origin is the origin of `name`, up edges that do not move the origin (no
    position, or a constant Cartesian zero). Stops on a pose cycle (E301 reports it)."""
    seen = set()
    frame = world.frame(name)
    while frame is not None and name not in seen:
        position = frame.position
        if position is not None and not (position.kind == "cartesian" and position.values is not None and not any(position.values)):
            break
        seen.add(name)
        name = frame.pose_parent
        frame = world.frame(name)
    return name


def _history(world: model.Model, query: model.Query, sink: Sink) -> None:
    """A delayed query's history is sized by the world's max_step_rate, and bounded (E410, E310)."""
    rate = world.max_step_rate
    if rate is None:
        sink.error("E410", f"query '{query.name}' is delayed, and the world does not say how often it steps: write "
                   "'max_step_rate FREQUENCY' in the world block", query.delay_span,
                   Note("the history of a delayed query holds its delay at that many steps per second (steps less often "
                        "hold more; more often, less)"))
        return
    samples = queries.history_samples(query.delay, rate)
    if samples > queries.MAX_SAMPLES:
        sink.error("E310", f"the history of query '{query.name}' would hold {samples:,} samples, more than "
                   f"{queries.MAX_SAMPLES:,}: {query.delay:g} s at {rate:g} Hz", query.delay_span,
                   Note("shorten the delay, or lower the world's max_step_rate", world.max_step_rate_span))


def _query(world: model.Model, query: model.Query, sink: Sink) -> None:
    if query.kind == "coefficients":
        aero = next((a for a in world.aeros if a.name == query.of), None)
        if aero is not None and aero.reference is None:
            sink.error("E408", f"query '{query.name}' asks for the coefficients of aero element '{aero.name}', which declares no "
                       "reference geometry", query.span,
                       Note(f"give '{aero.name}' 'reference_area S m^2', 'reference_span b m' and 'reference_chord c m'", aero.span))
    geodetic = coordinates.KINDS.get(query.representation)
    if geodetic is not None and geodetic.geodetic:
        reference = world.frame(query.relative_to)
        if reference is None or reference.ellipsoid is None:
            sink.error("E404", f"'as {geodetic.name}' needs a reference frame with 'ellipsoid wgs84'; '{query.relative_to}' is not one",
                       query.representation_span or query.span)
        elif query.in_frame != query.relative_to:
            sink.error("E404", f"'as {geodetic.name}' gives latitude, longitude and height relative to '{query.relative_to}': write 'in {query.relative_to}'",
                       query.in_span or query.span)
    if query.at is not None and coordinates.KINDS[query.at.kind].geodetic:
        subject = world.frame(query.of)
        if subject is None or subject.ellipsoid is None:
            sink.error("E404", f"a point 'at {query.at.kind}' needs a frame with 'ellipsoid wgs84' after 'of'; '{query.of}' is not one", query.at.span)
    if query.at is not None and query.at.values is not None:
        outside = _angle_out_of_range(query.at, f"the point of query '{query.name}'")
        if outside:
            sink.error("E310", outside, query.at.span)
        negative = _negative(query.at)
        if negative:
            sink.error("E310", f"the {negative} of the point of query '{query.name}' is negative", query.at.span)


def _angle_out_of_range(position: model.Coordinates, whose: str) -> str:
    """The message for constant coordinates whose bounded angle lies outside its domain, else ''."""
    for component, value in zip(coordinates.KINDS[position.kind].components, position.values):
        why = component.constant_check  # the registry says which constants are checked here, and why
        domain = domains.DOMAINS.get(component.domain)
        if why is not None and not domain.contains(value):
            name = component.name.replace("_", " ")
            bounds = f"[{math.degrees(domain.low):.10g}, {math.degrees(domain.high):.10g}] deg"
            return f"{name} {math.degrees(value):.10g} deg of {whose} is outside {bounds}" + (f": {why}" if why else "")
    return ""


def _negative(position: model.Coordinates) -> str:
    """The component of constant coordinates that must not be negative and is, else ''."""
    kind = coordinates.KINDS[position.kind]
    if kind.nonnegative:
        value = dict(zip((c.name for c in kind.components), position.values))[kind.nonnegative]
        if value < 0:
            return kind.nonnegative
    return ""
