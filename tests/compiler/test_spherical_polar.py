"""Issue 18: `spherical_polar` (range, polar angle from +z, azimuth from x toward y), the physics/ISO
80000-2 convention, as a frame's position, a query's point and a query's result, through `worldc run`,
against numpy's closed form x = r (sin t cos a, sin t sin a, cos t); and its polar angle checked against
[0, pi] rad at run time."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from conftest import euler321, run_csv

WORLD = """world sp
frame A : RootFrame
    position spherical_polar (100 m, 30 deg, 60 deg)
frame B : RootFrame
    position    spherical_polar input
    orientation euler321 input
frame C : B
    position spherical_polar (10 m, 120 deg, -45 deg)
query a = position of A relative_to RootFrame in RootFrame
query c = position of C relative_to RootFrame in RootFrame
query c_in_b = position of C relative_to B in B as spherical_polar
query a_back = position of A relative_to RootFrame in RootFrame as spherical_polar
query p = position of B at spherical_polar input relative_to RootFrame in RootFrame
"""

COLUMNS = ["t", "B.position.range", "B.position.polar_angle", "B.position.azimuth", "B.orientation.yaw",
           "B.orientation.pitch", "B.orientation.roll", "p.at.range", "p.at.polar_angle", "p.at.azimuth"]


def _polar(r, theta, azimuth):
    return r * np.array([math.sin(theta) * math.cos(azimuth), math.sin(theta) * math.sin(azimuth), math.cos(theta)])


def _run(tmp_path, cache, rows):
    return run_csv(tmp_path, cache, WORLD, COLUMNS, rows)


def _vector(row, name):
    return np.array([float(row[f"{name}.{c}"]) for c in "xyz"])


def test_spherical_polar_positions_match_the_closed_form(tmp_path, cache):
    rng = np.random.default_rng(18)
    rows = [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
            [1, 5, math.pi, 0, math.pi / 2, 0, 0, 2, math.pi / 2, math.pi / 2]]  # B on -z; the point on +y
    for t in range(2, 12):
        rows.append([t, rng.uniform(0, 1e3), rng.uniform(0, math.pi), rng.uniform(-7, 7), *rng.uniform(-3, 3, 3),
                     rng.uniform(0, 50), rng.uniform(0, math.pi), rng.uniform(-7, 7)])
    done, output = _run(tmp_path, cache, rows)
    assert done.returncode == 0, done.stderr
    with open(output) as handle:
        out = list(csv.DictReader(handle))
    # A: 100 (sin 30 cos 60, sin 30 sin 60, cos 30) = (25, 25 sqrt 3, 50 sqrt 3), a constant
    assert np.allclose(_vector(out[0], "a"), [25, 25 * math.sqrt(3), 50 * math.sqrt(3)], rtol=0, atol=1e-12)
    # read back as spherical_polar: the values given
    assert math.isclose(float(out[0]["a_back.range"]), 100, rel_tol=1e-15)
    assert math.isclose(float(out[0]["a_back.polar_angle"]), math.radians(30), rel_tol=1e-14)
    assert math.isclose(float(out[0]["a_back.azimuth"]), math.radians(60), rel_tol=1e-14)
    # C in B: its own constant, azimuth -45 deg in (-pi, pi]
    assert math.isclose(float(out[0]["c_in_b.range"]), 10, rel_tol=1e-15)
    assert math.isclose(float(out[0]["c_in_b.polar_angle"]), math.radians(120), rel_tol=1e-14)
    assert math.isclose(float(out[0]["c_in_b.azimuth"]), math.radians(-45), rel_tol=1e-14)
    # row 1: O_B = (0, 0, -5); the point (0, 2, 0) of B turned 90 deg about z is (-2, 0, -5)
    assert np.allclose(_vector(out[1], "p"), [-2, 0, -5], rtol=0, atol=1e-14)
    for row, given in zip(out, rows):
        _, r, theta, azimuth, yaw, pitch, roll, pr, ptheta, pazimuth = given
        origin, rotation = _polar(r, theta, azimuth), euler321(yaw, pitch, roll)
        scale = 1 + abs(r)
        want_c = origin + rotation @ _polar(10, math.radians(120), math.radians(-45))
        assert np.allclose(_vector(row, "c"), want_c, rtol=0, atol=1e-13 * scale)
        assert np.allclose(_vector(row, "p"), origin + rotation @ _polar(pr, ptheta, pazimuth), rtol=0, atol=1e-13 * scale)


@pytest.mark.parametrize("column, value", [("B.position.polar_angle", -0.01), ("B.position.polar_angle", 3.1416),
                                           ("p.at.polar_angle", 4.0)])
def test_spherical_polar_angle_input_outside_0_pi_is_refused(tmp_path, cache, column, value):
    good = [0, 1, 0.5, 0, 0, 0, 0, 1, 0.5, 0]
    bad = list(good)
    bad[COLUMNS.index(column)] = value
    done, _ = _run(tmp_path, cache, [good, bad])
    assert done.returncode == 1, done.stdout[-2000:]
    element, field = column.split(".", 1)
    assert f"in.csv:3: error: '{element}' {field} is outside its domain [0, pi] rad" in done.stderr, done.stderr
