"""Lifting lines through the whole chain: a .world file with aero elements, `worldc run`, and the numbers
against lifting-line theory computed here independently (Prandtl's elliptic wing, Glauert's Fourier
series for a rectangular wing), the flow symmetries, and the delta wrench of uniform and vortex flows.

The world has several aero elements on one wing frame; elements do not interact, so each is its own
lifting line: an elliptic wing read from a sections file at the default station count, the same at
twice the stations and with its wake aligned to the flow, and a rectangular wing at the default and
at twice.
"""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from conftest import run_cli, run_worldc_here

A0 = 5.7  # section lift slope [1/rad]
RHO = 1.225
SPEED = 100.0
ALPHA = math.radians(5.0)
ELLIPTIC_SPAN, ELLIPTIC_ROOT = 12.0, 2.546479089470325  # AR = 4 b / (pi c0) = 6
RECT_SPAN, RECT_CHORD = 8.0, 1.0  # AR 8

WORLD = """\
world aerotest
    earth Ground

frame Ground : RootFrame                   # x forward, y right, z down

frame Wing : Ground
    position         cartesian input
    velocity         input in Wing
    angular_velocity input in Wing

frame WakeAxes : Ground                    # a vortex pair along x, cores at y = -5 m and +5 m
    position cartesian input

wind Uniform : Ground
    model    steady
    velocity input

wind Pair : WakeAxes
    model       vortex_pair
    profile     lamb_oseen
    span        12.732395447351628 m       # (pi/4) b = 10 m between the cores
    core_radius 0.5 m
    circulation input

aero Elliptic : Wing
    density 1.225 kg/m^3
surface EllipticWing : Elliptic
    geometry   "elliptic.sections"
    lift_slope 5.7 per_rad

aero Elliptic2N : Wing
    density 1.225 kg/m^3
surface EllipticWing2N : Elliptic2N
    geometry   "elliptic.sections"
    lift_slope 5.7 per_rad
    stations   80

aero EllipticAligned : Wing
    density 1.225 kg/m^3
    wake    aligned
surface EllipticWingAligned : EllipticAligned
    geometry   "elliptic.sections"
    lift_slope 5.7 per_rad

aero EllipticPlanform : Wing               # the same ellipse by name: zero-chord tips
    density 1.225 kg/m^3
    reference_area  24 m^2                 # pi b c0 / 4
    reference_span  12 m
    reference_chord 2 m
surface EllipticPlanformWing : EllipticPlanform
    planform   elliptic span 12 m root_chord 2.546479089470325 m
    lift_slope parameter 5.7 per_rad       # a run-time parameter: the runs with --param set others

aero Incidence : Wing                      # a tapered, twisted wing with run-time incidence and zero-lift angle
    density 1.225 kg/m^3
surface IncidenceWing : Incidence
    section (0, -4, 0) m  chord 0.8 m  twist -2 deg
    section (0,  0, 0) m  chord 1.2 m
    section (0,  4, 0) m  chord 0.8 m  twist -2 deg
    lift_slope      5.7 per_rad
    zero_lift_angle parameter -1 deg
    incidence       parameter 0 deg

aero Raised : Wing                         # the same wing, its twists 3 deg higher, as constants
    density 1.225 kg/m^3
surface RaisedWing : Raised
    section (0, -4, 0) m  chord 0.8 m  twist 1 deg
    section (0,  0, 0) m  chord 1.2 m  twist 3 deg
    section (0,  4, 0) m  chord 0.8 m  twist 1 deg
    lift_slope      5.7 per_rad
    zero_lift_angle -1 deg

aero Pitched : Wing                        # the same wing pitched up 3 deg: the air meets it 3 deg steeper
    density     1.225 kg/m^3
    orientation euler321 (0 deg, 3 deg, 0 deg)
surface PitchedWing : Pitched
    section (0, -4, 0) m  chord 0.8 m  twist -2 deg
    section (0,  0, 0) m  chord 1.2 m
    section (0,  4, 0) m  chord 0.8 m  twist -2 deg
    lift_slope      5.7 per_rad
    zero_lift_angle -1 deg

aero Rect : Wing
    density 1.225 kg/m^3
surface RectWing : Rect
    section    (0, -4, 0) m  chord 1 m
    section    (0,  4, 0) m  chord 1 m
    lift_slope 5.7 per_rad

aero Rect2N : Wing
    density input
surface RectWing2N : Rect2N
    section    (0, -4, 0) m  chord 1 m
    section    (0,  4, 0) m  chord 1 m
    lift_slope 5.7 per_rad
    stations   80

aero Flex : Wing                           # declared smaller; its inputs give it the rectangle's sections
    density 1.225 kg/m^3
surface FlexWing : Flex
    section    (0, -3, 0) m  chord 0.8 m
    section    (0,  3, 0) m  chord 0.8 m
    lift_slope 5.7 per_rad
    shape      input

query elliptic       = aero_wrench of Elliptic in Wing
query elliptic_2n    = aero_wrench of Elliptic2N in Wing
query elliptic_delta = delta_wrench of Elliptic in Wing
query elliptic_aligned = aero_wrench of EllipticAligned in Wing
query elliptic_planform = aero_wrench of EllipticPlanform in Wing
query elliptic_coefficients = coefficients of EllipticPlanform
query rect           = aero_wrench of Rect in Wing
query rect_2n        = aero_wrench of Rect2N in Wing
query rect_delta     = delta_wrench of Rect in Wing
query rect_mean_wind = mean_wind of Rect in Wing
query rect_alpha     = angle_of_attack of RectWing
query rect_gamma     = circulation of RectWing
query flex           = aero_wrench of Flex in Wing
query flex_delta     = delta_wrench of Flex in Wing
query incidence       = aero_wrench of Incidence in Wing
query incidence_delta = delta_wrench of Incidence in Wing
query incidence_gamma = circulation of IncidenceWing
query raised          = aero_wrench of Raised in Wing
query raised_delta    = delta_wrench of Raised in Wing
query raised_gamma    = circulation of RaisedWing
query pitched_gamma   = circulation of PitchedWing
"""


def _sections(count: int = 201) -> str:
    """An elliptic planform, c = c0 sqrt(1 - (2y/b)^2), sampled at cosine-spaced y so the tips are
    resolved; the tip chords are 1e-3 c0, as a chord must be positive."""
    lines = ["worldc-sections 1", "units m rad"]
    for k in range(count):
        theta = math.pi * k / (count - 1)
        y = -0.5 * ELLIPTIC_SPAN * math.cos(theta)
        lines.append(f"0 {y!r} 0 {max(ELLIPTIC_ROOT * math.sin(theta), 1e-3 * ELLIPTIC_ROOT)!r} 0")
    return "\n".join(lines) + "\n"


def _elliptic_area(count: int = 201) -> float:
    """The area of that planform as the compiler sees it: chords linear between sections."""
    ys, cs = [], []
    for k in range(count):
        theta = math.pi * k / (count - 1)
        ys.append(-0.5 * ELLIPTIC_SPAN * math.cos(theta))
        cs.append(max(ELLIPTIC_ROOT * math.sin(theta), 1e-3 * ELLIPTIC_ROOT))
    return float(np.trapz(cs, ys))


ROLL_RATE = 0.2  # [rad/s], right wing down

# Rows of the run: (name, wind (x, y, z), vortex circulation, WakeAxes position, roll rate).
CASES = [
    ("clean", (0, 0, 0), 0.0, (0, 0, 1.0), 0.0),
    ("uniform", (3.0, -2.0, 1.5), 0.0, (0, 0, 1.0), 0.0),
    ("symmetric", (0, 0, 0), 60.0, (0, 0, 1.0), 0.0),
    ("vortex_left", (0, 0, 0), 60.0, (0, 2.5, 1.0), 0.0),  # the pair's left core (y = -5 in its axes) at y = -2.5
    ("vortex_right", (0, 0, 0), 60.0, (0, -2.5, 1.0), 0.0),  # the mirror image of vortex_left
    ("rolling", (0, 0, 0), 0.0, (0, 0, 1.0), ROLL_RATE),
]


# The run-time parameters of a second run of the same program (World::reset, `run --param`): IncidenceWing
# 2 deg up and its zero-lift angle 1 deg lower, so 4 deg steeper than at its defaults, as RaisedWing's 3 deg
# of twist with its -1 deg of zero-lift angle are; the elliptic planform's section lift slope 4 per rad.
RESET = {"IncidenceWing.incidence": math.radians(2.0), "IncidenceWing.zero_lift_angle": math.radians(-2.0),
         "EllipticPlanformWing.lift_slope": 4.0}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("aero")


@pytest.fixture(scope="module")
def reset(folder, results, cache):
    """The rows of the program run again with the parameters RESET (results wrote its files)."""
    settings = [a for name, value in RESET.items() for a in ("--param", f"{name}={value!r}")]
    done = run_worldc_here("run", str(folder / "aerotest.world"), "--inputs", str(folder / "in.csv"), "-o", str(folder / "reset.csv"),
                      *settings, env=cache)
    assert done.returncode == 0, done.stderr
    with open(folder / "reset.csv") as handle:
        rows = list(csv.DictReader(handle))
    return {name: {key: float(value) for key, value in row.items()} for (name, *_), row in zip(CASES, rows)}


@pytest.fixture(scope="module")
def results(folder, cache):
    (folder / "aerotest.world").write_text(WORLD)
    (folder / "elliptic.sections").write_text(_sections())
    header = ["t", "Wing.position.x", "Wing.position.y", "Wing.position.z", "Wing.velocity.x", "Wing.velocity.y", "Wing.velocity.z",
              "Wing.angular_velocity.x", "Wing.angular_velocity.y", "Wing.angular_velocity.z", "WakeAxes.position.x", "WakeAxes.position.y",
              "WakeAxes.position.z", "Uniform.velocity.x", "Uniform.velocity.y", "Uniform.velocity.z", "Pair.circulation", "Rect2N.density",
              *(f"FlexWing.section_{k}.{c}" for k in (1, 2) for c in ("x", "y", "z", "chord", "twist"))]
    with open(folder / "in.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        for k, (_, wind, circulation, wake, roll_rate) in enumerate(CASES):
            # The wing moves forward and down (w = V sin alpha): the air meets it at +alpha.
            writer.writerow([k, 0, 0, 0, SPEED * math.cos(ALPHA), 0, SPEED * math.sin(ALPHA), roll_rate, 0, 0, *wake, *wind, circulation, RHO,
                             0, -4, 0, 1, 0, 0, 4, 0, 1, 0])
    done = run_worldc_here("run", str(folder / "aerotest.world"), "--inputs", str(folder / "in.csv"), "-o", str(folder / "out.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    with open(folder / "out.csv") as handle:
        rows = list(csv.DictReader(handle))
    return {name: {key: float(value) for key, value in row.items()} for (name, *_), row in zip(CASES, rows)}


def _wrench(row, name):
    return (np.array([row[f"{name}.force.{c}"] for c in "xyz"]), np.array([row[f"{name}.moment.{c}"] for c in "xyz"]))


def _coefficients(row, name, area):
    """(CL, CDi) from the force: lift normal to the air velocity in the x-z plane, drag along it."""
    force, _ = _wrench(row, name)
    q = 0.5 * RHO * SPEED**2
    lift = force[0] * math.sin(ALPHA) - force[2] * math.cos(ALPHA)
    drag = -force[0] * math.cos(ALPHA) - force[2] * math.sin(ALPHA)
    return lift / (q * area), drag / (q * area)


def glauert(aspect_ratio: float, a0: float, terms: int) -> tuple[float, float]:
    """Lift slope and span efficiency of a rectangular wing by Glauert's monoplane equation, odd terms
    only (symmetric loading), collocated on the half span: sum A_n sin(n t) (mu n + sin t) = mu a sin t."""
    mu = a0 / (4.0 * aspect_ratio)  # c a0 / (4 b) with c = b / AR
    theta = np.array([(j + 0.5) * math.pi / (2 * terms) for j in range(terms)])
    n = np.arange(1, 2 * terms, 2)
    matrix = np.sin(np.outer(theta, n)) * (mu * n[None, :] + np.sin(theta)[:, None])
    a = np.linalg.solve(matrix, mu * 1.0 * np.sin(theta))  # alpha = 1 rad: A_n per radian
    slope = math.pi * aspect_ratio * a[0]
    efficiency = a[0] ** 2 / float(np.sum(n * a**2))
    return slope, efficiency


def glauert_roll_damping(span: float, chord: float, a0: float, roll_rate: float, terms: int = 60) -> float:
    """Rolling moment [N m] of a rectangular wing rolling at p in level flow at SPEED, by Glauert's series
    over the whole span (y = -b/2 cos t): the local angle grows by p y / V toward the wing going down.
    With Gamma = 2 b V sum A_n sin(n t), the moment about +x, -integral of y rho V Gamma dy, is
    rho V^2 b^3 pi A_2 / 8."""
    mu = chord * a0 / (4.0 * span)
    theta = np.array([(j + 1) * math.pi / (terms + 1) for j in range(terms)])
    n = np.arange(1, terms + 1)
    y = -0.5 * span * np.cos(theta)
    matrix = np.sin(np.outer(theta, n)) * (mu * n[None, :] + np.sin(theta)[:, None])
    a = np.linalg.solve(matrix, mu * (roll_rate * y / SPEED) * np.sin(theta))
    return RHO * SPEED**2 * span**3 * math.pi * a[1] / 8.0


def test_roll_rate_is_damped_as_glauert_says_and_is_no_delta(results):
    """The element's twist reaches the solver: a roll rate gives the damping moment of lifting-line
    theory (the angle-of-attack part cancels by symmetry), and no delta wrench (it is in both flows)."""
    row = results["rolling"]
    # Rolling moment from the roll rate alone: the difference to the same wing not rolling.
    rolling = row["rect.moment.x"] - results["clean"]["rect.moment.x"]
    expected = glauert_roll_damping(RECT_SPAN, RECT_CHORD, A0, ROLL_RATE)
    assert expected < 0 and abs(rolling / expected - 1.0) < 0.01, (rolling, expected)
    force, moment = _wrench(row, "rect_delta")
    assert np.abs(moment).max() <= 1e-10 * abs(row["rect.force.z"]) * RECT_SPAN


def test_elliptic_wing_against_prandtl(results):
    area = _elliptic_area()
    aspect = ELLIPTIC_SPAN**2 / area
    assert abs(aspect - 6.0) < 0.01
    cl, cdi = _coefficients(results["clean"], "elliptic", area)
    prandtl = A0 / (1.0 + A0 / (math.pi * aspect))
    assert abs(cl / ALPHA / prandtl - 1.0) < 0.01, (cl / ALPHA, prandtl)
    efficiency = cl**2 / (math.pi * aspect * cdi)
    assert abs(efficiency - 1.0) < 0.01, efficiency
    # With the trailing vortices along the air velocity ('wake aligned'), the same within 1 %, and
    # different: the option reaches the solver (fixed legs along -x shift the lift by about -0.2 %).
    cl_aligned, cdi_aligned = _coefficients(results["clean"], "elliptic_aligned", area)
    assert abs(cl_aligned / ALPHA / prandtl - 1.0) < 0.01 and abs(cl_aligned**2 / (math.pi * aspect * cdi_aligned) - 1.0) < 0.01
    assert abs(cl_aligned / cl - 1.0) > 1e-4
    # Twice the stations: closer to Prandtl, and within 0.5 % of the default.
    cl_2n, _ = _coefficients(results["clean"], "elliptic_2n", area)
    assert abs(cl_2n / cl - 1.0) < 0.005
    assert abs(cl_2n / ALPHA / prandtl - 1.0) <= abs(cl / ALPHA / prandtl - 1.0)


def test_elliptic_planform_by_name_against_prandtl(results):
    """`planform elliptic` (issue 18): its tips have zero chord, its sections sit at the strips' nodes and
    control points; against Prandtl with the exact area pi b c0 / 4 (AR 6)."""
    area = math.pi * ELLIPTIC_SPAN * ELLIPTIC_ROOT / 4.0
    aspect = ELLIPTIC_SPAN**2 / area
    cl, cdi = _coefficients(results["clean"], "elliptic_planform", area)
    prandtl = A0 / (1.0 + A0 / (math.pi * aspect))
    print(f"planform elliptic: CL/alpha / Prandtl - 1 = {cl / ALPHA / prandtl - 1:+.5f}, e - 1 = {cl**2 / (math.pi * aspect * cdi) - 1:+.5f}")
    assert abs(cl / ALPHA / prandtl - 1.0) < 0.005, (cl / ALPHA, prandtl)
    assert abs(cl**2 / (math.pi * aspect * cdi) - 1.0) < 0.005
    force, moment = _wrench(results["clean"], "elliptic_planform")
    assert abs(force[1]) < 1e-9 * abs(force[2]) and abs(moment[0]) < 1e-9 * abs(force[2]) * ELLIPTIC_SPAN


def test_coefficients_of_the_elliptic_planform(results):
    """`coefficients of AERO` (issue 18): the wrench over q S (b, c), in wind and body axes, from the mean
    flow; against the wrench's own coefficients here, Prandtl's lift slope and e = 1, and the flight
    condition of the rows."""
    q = 0.5 * RHO * SPEED**2
    for case in ("clean", "uniform", "rolling"):  # uniform winds: the mean wind is the row's
        row = results[case]
        force, moment = _wrench(row, "elliptic_planform")
        wind = np.array(next(c[1] for c in CASES if c[0] == case), dtype=float)
        v = np.array([SPEED * math.cos(ALPHA), 0.0, SPEED * math.sin(ALPHA)]) - wind  # the wing relative to the air
        alpha, beta, speed = math.atan2(v[2], v[0]), math.asin(v[1] / np.linalg.norm(v)), np.linalg.norm(v)
        x_w, z_w = v / speed, np.array([-math.sin(alpha), 0.0, math.cos(alpha)])
        y_w = np.cross(z_w, x_w)
        qs = 0.5 * RHO * speed**2 * 24.0
        want = {"CL": -force @ z_w / qs, "CD": -force @ x_w / qs, "CY": force @ y_w / qs, "Cl": moment[0] / (qs * 12.0),
                "Cm": moment[1] / (qs * 2.0), "Cn": moment[2] / (qs * 12.0), "alpha": alpha, "beta": beta, "q": qs / 24.0}
        for key, value in want.items():
            got = row[f"elliptic_coefficients.{key}"]
            assert abs(got - value) <= 1e-9 * max(1.0, abs(value)), (case, key, got, value)
    clean = results["clean"]
    assert abs(clean["elliptic_coefficients.q"] - q) < 1e-9 * q and abs(clean["elliptic_coefficients.alpha"] - ALPHA) < 1e-12
    prandtl = A0 / (1.0 + A0 / (math.pi * 6.0))
    cl, cd = clean["elliptic_coefficients.CL"], clean["elliptic_coefficients.CD"]
    assert abs(cl / ALPHA / prandtl - 1.0) < 0.005 and abs(cl**2 / (math.pi * 6.0 * cd) - 1.0) < 0.005
    assert results["rolling"]["elliptic_coefficients.Cl"] < -1e-3  # roll damping: the right wing down is resisted


def test_rectangular_wing_against_glauert(results):
    slope_40, e_40 = glauert(8.0, A0, 40)
    slope, efficiency = glauert(8.0, A0, 80)
    assert abs(slope_40 / slope - 1) < 1e-3 and abs(e_40 / efficiency - 1) < 1e-3  # the reference has converged
    area = RECT_SPAN * RECT_CHORD
    cl, cdi = _coefficients(results["clean"], "rect", area)
    assert abs(cl / ALPHA / slope - 1.0) < 0.01, (cl / ALPHA, slope)
    assert abs(cl**2 / (math.pi * 8.0 * cdi) / efficiency - 1.0) < 0.01, (cl**2 / (math.pi * 8.0 * cdi), efficiency)
    cl_2n, _ = _coefficients(results["clean"], "rect_2n", area)
    assert abs(cl_2n / cl - 1.0) < 0.005


def test_clean_and_uniform_flows_give_no_delta(results):
    for case in ("clean", "uniform"):
        row = results[case]
        for name, scale_name in (("elliptic_delta", "elliptic"), ("rect_delta", "rect")):
            force, moment = _wrench(row, name)
            full_force, _ = _wrench(row, scale_name)
            scale = np.linalg.norm(full_force)
            assert np.abs(force).max() <= 1e-10 * scale, (case, name, force)
            assert np.abs(moment).max() <= 1e-10 * scale * RECT_SPAN, (case, name, moment)
    # The uniform wind is the mean wind, and it changes the loads (it is not ignored).
    assert np.allclose([results["uniform"][f"rect_mean_wind.{c}"] for c in "xyz"], (3.0, -2.0, 1.5), rtol=0, atol=1e-12)
    assert abs(results["uniform"]["rect.force.z"] - results["clean"]["rect.force.z"]) > 100.0


def test_symmetric_flow_has_no_side_force_roll_or_yaw(results):
    row = results["symmetric"]
    for name in ("rect", "rect_delta", "elliptic", "elliptic_delta"):
        force, moment = _wrench(row, name)
        lift_span = abs(row[name.split("_")[0] + ".force.z"]) * RECT_SPAN
        assert abs(force[1]) <= 1e-12 * lift_span and abs(moment[0]) <= 1e-12 * lift_span and abs(moment[2]) <= 1e-12 * lift_span, (name, force, moment)
    # The wake is felt: its downwash lowers the lift, and its non-uniformity (strongest near the cores,
    # 1 m beyond the tips) gives a delta lift that is not small.
    assert abs(row["rect.force.z"]) < 0.8 * abs(results["clean"]["rect.force.z"])
    assert abs(row["rect_delta.force.z"]) > 0.01 * abs(row["rect.force.z"])


def test_vortex_on_the_left_rolls_the_right_wing_down(results):
    """The pair's left core (circulation +G about +x) at y = -2.5: outboard of it (the left wing tip) the
    air rises, inboard (the rest of the span, toward the right core) it sinks. More lift on the left, less
    on the right: a rolling moment about +x that puts the right wing down, L > 0 in x-forward, y-right,
    z-down axes."""
    left, right = results["vortex_left"], results["vortex_right"]
    angle = [left[f"rect_alpha.{k}"] for k in range(1, 41)]
    assert angle[0] > angle[-1]  # the left tip meets the air at a higher angle than the right tip
    lift_span = abs(left["rect.force.z"]) * RECT_SPAN
    assert left["rect_delta.moment.x"] > 1e-3 * lift_span
    # The mirror image rolls the other way by as much; the lift is the same.
    assert math.isclose(right["rect_delta.moment.x"], -left["rect_delta.moment.x"], rel_tol=1e-9)
    assert math.isclose(right["rect.force.z"], left["rect.force.z"], rel_tol=1e-9)
    assert math.isclose(right["rect_delta.force.y"], -left["rect_delta.force.y"], rel_tol=1e-9, abs_tol=1e-9 * lift_span)


def test_spanwise_columns_are_described():
    """describe lists one column per strip for the spanwise queries and the density input."""
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "aerotest.world").write_text(WORLD)
        (Path(folder) / "elliptic.sections").write_text(_sections())
        code, out, err = run_cli("describe", str(Path(folder) / "aerotest.world"))
    assert code == 0, err
    assert "input  Rect2N.density  kg/m^3" in out
    assert "output  rect_gamma.40  m^2/s  rect_gamma: circulation of strip 40 of 40" in out
    assert "output  rect_gamma.41" not in out
    assert "output  rect_delta.moment.x  N.m" in out


def test_shape_input_reshapes_the_surface_each_step(results):
    """'shape input': Flex is declared 6 m wide with 0.8 m chords, and its inputs give it the rectangle's
    sections in every row; its loads are then Rect's, in clean air, in the wake and rolling (the winds
    are evaluated at the reshaped control points)."""
    for case, row in results.items():
        for part in ("force", "moment"):
            for kind in ("", "_delta"):
                got = np.array([row[f"flex{kind}.{part}.{c}"] for c in "xyz"])
                want = np.array([row[f"rect{kind}.{part}.{c}"] for c in "xyz"])
                scale = abs(row["rect.force.z"]) * (RECT_SPAN if part == "moment" else 1.0)
                assert np.abs(got - want).max() <= 1e-9 * scale, (case, kind, part, got, want)


def test_incidence_is_twist_and_a_steeper_flow(results, reset):
    """A surface's incidence and zero-lift angle set by World::reset (issue 14): IncidenceWing reset 2 deg
    up with a zero-lift angle 1 deg lower circulates in every row (clean, uniform wind, vortex pair,
    rolling) as RaisedWing, compiled with every twist 3 deg higher, and loads its element alike; and as
    PitchedWing, the wing without incidence on an element pitched 3 deg up (the flow 3 deg steeper in
    its axes; its fixed wake is along its own -x, so only the circulation compares). At their defaults
    (the first run) IncidenceWing is 4 deg less steep: not the same."""
    for case, row in reset.items():
        gamma = np.array([row[f"incidence_gamma.{k}"] for k in range(1, 41)])
        peak = np.abs(gamma).max()
        assert peak > 1.0, case
        for other in ("raised_gamma", "pitched_gamma"):
            want = np.array([row[f"{other}.{k}"] for k in range(1, 41)])
            assert np.abs(gamma - want).max() <= 1e-12 * peak, (case, other, np.abs(gamma - want).max() / peak)
        scale = np.linalg.norm(_wrench(row, "raised")[0])
        for name, reference in (("incidence", "raised"), ("incidence_delta", "raised_delta")):
            (force, moment), (want_force, want_moment) = _wrench(row, name), _wrench(row, reference)
            assert np.abs(force - want_force).max() <= 1e-12 * scale, (case, name, force, want_force)
            assert np.abs(moment - want_moment).max() <= 1e-12 * scale * RECT_SPAN, (case, name, moment, want_moment)
        before = np.array([results[case][f"incidence_gamma.{k}"] for k in range(1, 41)])
        assert np.abs(gamma - before).max() > 0.1 * peak, case
        # The elements without a parameter that changed give the same numbers, bit for bit.
        same = [c for c in row if not c.startswith(("incidence", "elliptic_planform", "elliptic_coefficients"))]
        assert len(same) > 200 and all(row[c] == results[case][c] for c in same), case


def test_a_reset_lift_slope_is_prandtl_s(results, reset):
    """The elliptic planform's section lift slope set by World::reset to 4 per rad: CL / alpha is
    Prandtl's a0 / (1 + a0 / (pi AR)) for it, within 0.25 % as for the compiled 5.7 (AERODYNAMICS.md §13),
    and e = 1; the coefficients query sees it."""
    area = math.pi * ELLIPTIC_SPAN * ELLIPTIC_ROOT / 4.0
    aspect = ELLIPTIC_SPAN**2 / area
    for a0, rows in ((A0, results), (RESET["EllipticPlanformWing.lift_slope"], reset)):
        cl, cdi = _coefficients(rows["clean"], "elliptic_planform", area)
        prandtl = a0 / (1.0 + a0 / (math.pi * aspect))
        print(f"elliptic planform, a0 {a0}: CL/alpha / Prandtl - 1 = {cl / ALPHA / prandtl - 1:+.5f}")
        assert abs(cl / ALPHA / prandtl - 1.0) < 0.0025, (a0, cl / ALPHA, prandtl)  # measured -0.20 % and -0.15 %
        assert abs(cl**2 / (math.pi * aspect * cdi) - 1.0) < 0.005
        assert abs(rows["clean"]["elliptic_coefficients.CL"] / cl - 1.0) < 1e-9


def test_a_reset_out_of_its_domain_is_refused(folder, results, cache):
    """World::reset refuses a surface's parameter outside its domain, naming the surface and the field;
    run writes nothing."""
    for setting, message in (("IncidenceWing.incidence=1.6", "'IncidenceWing' incidence is outside its domain [-pi/2, pi/2] rad"),
                             ("EllipticPlanformWing.lift_slope=0", "'EllipticPlanformWing' lift_slope is outside its domain [1e-3, 1e3] 1/rad")):
        out = folder / "refused.csv"
        done = run_worldc_here("run", str(folder / "aerotest.world"), "--inputs", str(folder / "in.csv"), "-o", str(out), "--param", setting,
                          env=cache)
        assert done.returncode == 1 and message in done.stderr, (setting, done.stderr)
        assert not out.exists()
