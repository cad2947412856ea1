"""Stage 3, check, for aerodynamics: every aero element has surfaces, and every surface's sections make
a lifting line the method can solve (E340, E341).

Input: `model.Model`; output: diagnostics only. Geometry is in the aero element's axes: x forward, and
a surface listed from one tip to the other with its lift toward -z (for a wing: from the left tip,
-y, to the right tip, +y).
"""

from __future__ import annotations

import math

from ..resolve import model
from ..diagnostics import Note, Sink

# Below this fraction of its length, a span segment has no extent across x (it lies along the chord).
_ALONG_X = 1e-6
# 'wake aligned' and 'shape input' refactorize each step, a 'lift_slope parameter' at each World::reset:
# Eigen's LU of an n x n matrix needs no heap up to about 380 strips (tests/aero/test_no_allocation.cpp);
# the limit keeps a margin.
MAX_REBUILT_STRIPS = 360
# A normal whose z component is below this is vertical (a fin): either listing order is allowed.
_VERTICAL = math.sin(math.radians(1.0))


def aero(world: model.Model, element: model.Aero, sink: Sink) -> None:
    surfaces = world.surfaces_of(element.name)
    if not surfaces:
        sink.error("E340", f"aero element '{element.name}' has no surface", element.span,
                   Note(f"declare 'surface NAME : {element.name}' with its sections"))
    strips = sum(s.stations for s in surfaces)
    rebuilt = "'wake aligned'" if element.wake == "aligned" else next((f"'shape input' (surface '{s.name}')" for s in surfaces if s.shape_input), None)
    reset = next((f"'lift_slope parameter' (surface '{s.name}')" for s in surfaces if "lift_slope" in s.parameters), None)
    if (rebuilt or reset) and strips > MAX_REBUILT_STRIPS:
        when = "in every step" if rebuilt else "at each reset with another lift slope"
        sink.error("E341", f"aero element '{element.name}' has {strips} strips; with {rebuilt or reset} it may have at most {MAX_REBUILT_STRIPS}",
                   element.span, Note(f"the influence matrix is then refactorized {when}, which stays off the heap up to {MAX_REBUILT_STRIPS} strips; "
                                      "use fewer stations"))


def surface(surface: model.Surface, sink: Sink) -> None:
    """The sections of one surface: positive chords (zero at a tip allowed), and a span that goes one
    way, tip to tip."""
    name = surface.name
    last = len(surface.sections) - 1
    for k, section in enumerate(surface.sections):
        tip = k in (0, last)
        if not (section.chord >= 0 if tip else section.chord > 0):
            rule = "chords are positive, or zero at a tip" if not tip else "a tip's chord is zero or positive"
            sink.error("E341", f"a chord of surface '{name}' is {section.chord:g} m{_where(section)}; {rule}", section.span)
    if len(surface.sections) == 2 and not any(s.chord > 0 for s in surface.sections):
        sink.error("E341", f"both chords of surface '{name}' are zero: it has no area", surface.sections[-1].span)
    zero_tip = next((s for s in (surface.sections[0], surface.sections[-1]) if s.chord == 0), None)
    if surface.shape_input and zero_tip is not None:
        sink.error("E341", f"surface '{name}' has 'shape input' and a tip chord of zero{_where(zero_tip)}: the chords of a "
                   "deforming surface are inputs from 1e-3 m (the 'chord' domain), so its declared tips cannot be zero", zero_tip.span)
    previous = None
    for first, second in zip(surface.sections, surface.sections[1:]):
        d = tuple(b - a for a, b in zip(first.point, second.point))
        length = math.sqrt(sum(c * c for c in d))
        if length == 0.0:
            sink.error("E341", f"two consecutive sections of surface '{name}' are at the same point{_where(second)}", second.span,
                       Note("the first of them", first.span, where="at"))
            return
        # Normal of the strip: aft (-x) cross the span direction; it points up (-z) for a wing listed left to right.
        normal_y, normal_z = d[2] / length, -d[1] / length
        if math.hypot(normal_y, normal_z) < _ALONG_X:
            sink.error("E341", f"surface '{name}' runs along x between two sections{_where(second)}: a span needs extent across the flow", second.span)
            return
        if normal_z > _VERTICAL:
            sink.error("E341", f"the span of surface '{name}' is inverted: its sections go toward -y, so its lift would point down{_where(second)}", second.span,
                       Note("list the sections from the left tip (-y) to the right tip (+y)"))
            return
        if previous is not None and sum(a * b for a, b in zip(previous, d)) <= 0.0:
            sink.error("E341", f"the span of surface '{name}' turns back at a section{_where(first)}", first.span,
                       Note("sections go one way, from one tip to the other"))
            return
        previous = d


def _where(section: model.Section) -> str:
    return f" ({section.where})" if section.where else ""
