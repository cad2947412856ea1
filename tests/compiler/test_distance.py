"""`distance of A [at POINT] relative_to B`: |p_B_A|, the distance of O_A (or of a point of A) from O_B,
through `worldc run`, against closed forms and against numpy's norm of the same frames."""

from __future__ import annotations

import csv
import math

import numpy as np

from conftest import euler321, run_csv, run_worldc_here

WORLD = """world d
frame A : RootFrame
    position cartesian (3, 4, 0) m
frame B : RootFrame
    position    cartesian input
    orientation euler321 input
frame C : B
    position    spherical (10 m, 30 deg, 0 deg)
    orientation euler321 (0, 45, 0) deg
query a_from_b = distance of A relative_to B
query point_of_b = distance of B at cartesian input relative_to A
query c_from_a = distance of C at cartesian (1, 0, 0) m relative_to A
query b_from_c = distance of B relative_to C
"""

COLUMNS = ["t", "B.position.x", "B.position.y", "B.position.z", "B.orientation.yaw", "B.orientation.pitch",
           "B.orientation.roll", "point_of_b.at.x", "point_of_b.at.y", "point_of_b.at.z"]


def _run(tmp_path, cache, rows):
    done, output = run_csv(tmp_path, cache, WORLD, COLUMNS, rows)
    assert done.returncode == 0, done.stderr
    with open(output) as handle:
        return list(csv.DictReader(handle))


def test_distance_is_the_norm_of_the_offset_in_closed_form(tmp_path, cache):
    # B at the origin: |O_A| = 5 (a 3-4-5 triangle). B at (3, 0, 0) turned 90 deg: the point (0, 4, 0) of B is
    # at (-1, 0, 0), sqrt(4^2 + 4^2) from O_A. C is 10 m from O_B whatever B's attitude.
    out = _run(tmp_path, cache, [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
                                 [1, 3, 0, 0, math.pi / 2, 0, 0, 0, 4, 0]])
    assert float(out[0]["a_from_b"]) == 5.0
    assert math.isclose(float(out[1]["a_from_b"]), 4.0, rel_tol=1e-15)
    assert math.isclose(float(out[1]["point_of_b"]), math.sqrt(32.0), rel_tol=1e-15)
    for row in out:
        assert math.isclose(float(row["b_from_c"]), 10.0, rel_tol=1e-14)


def test_distance_matches_numpy_for_random_poses(tmp_path, cache):
    rng = np.random.default_rng(7)
    rows = []
    for k in range(20):
        rows.append([k, *rng.uniform(-50, 50, 3), *rng.uniform(-3, 3, 1), *rng.uniform(-1.5, 1.5, 1), *rng.uniform(-3, 3, 1),
                     *rng.uniform(-20, 20, 3)])
    out = _run(tmp_path, cache, rows)
    a = np.array([3.0, 4.0, 0.0])
    az = math.radians(30)
    c_in_b = 10 * np.array([math.cos(az), math.sin(az), 0.0])
    R_b_c = euler321(0, math.radians(45), 0)
    for row, got in zip(rows, out):
        p_b, R_b, point = np.array(row[1:4]), euler321(*row[4:7]), np.array(row[7:10])
        c = p_b + R_b @ c_in_b
        expected = {"a_from_b": np.linalg.norm(a - p_b),
                    "point_of_b": np.linalg.norm(p_b + R_b @ point - a),
                    "c_from_a": np.linalg.norm(c + R_b @ R_b_c @ np.array([1.0, 0, 0]) - a),
                    "b_from_c": 10.0}
        for name, value in expected.items():
            assert math.isclose(float(got[name]), value, rel_tol=1e-12, abs_tol=1e-12), (name, got[name], value)


def test_describe_lists_one_column_in_metres(tmp_path):
    world = tmp_path / "d.world"
    world.write_text(WORLD)
    done = run_worldc_here("describe", str(world))
    assert done.returncode == 0, done.stderr
    assert "output  a_from_b  m  a_from_b: distance of O_A from O_B" in done.stdout.splitlines()


def test_distance_takes_no_axes(tmp_path):
    world = tmp_path / "d.world"
    world.write_text(WORLD + "query bad = distance of A relative_to B in B\n")
    done = run_worldc_here("check", str(world))
    assert done.returncode == 1
    assert "error[E403]: a distance query takes no 'in' clause" in done.stderr
