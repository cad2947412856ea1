"""`worldc run` end to end: generate, compile, run over a CSV; the numbers against an independent
numpy computation of the same frames, and bad CSV input reported with its line, changing nothing."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from conftest import ROOT, run_worldc, run_worldc_here

UAV = ROOT / "examples" / "uav_camera.world"
REFUELING = ROOT / "examples" / "refueling.world"


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def euler(yaw, pitch, roll):
    return rz(yaw) @ ry(pitch) @ rx(roll)


def quat(w, x, y, z):
    """Hamilton, scalar first, v_parent = q v_child q*."""
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def spherical(r, az, el):
    return np.array([r * math.cos(el) * math.cos(az), r * math.cos(el) * math.sin(az), r * math.sin(el)])


def _write(path, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        for row in rows:
            writer.writerow(row)


def _uav_rows(n):
    rng = np.random.default_rng(3)
    header = ["t", "Body.position.x", "Body.position.y", "Body.position.z", "Body.orientation.w", "Body.orientation.x",
              "Body.orientation.y", "Body.orientation.z", "GimbalYaw.orientation.yaw", "GimbalYaw.orientation.pitch",
              "GimbalYaw.orientation.roll", "Target.position.range", "Target.position.azimuth", "Target.position.elevation",
              "ray_in_runway.at.range", "ray_in_runway.at.azimuth", "ray_in_runway.at.elevation",
              "Body.velocity.x", "Body.velocity.y", "Body.velocity.z", "Body.angular_velocity.x", "Body.angular_velocity.y",
              "Body.angular_velocity.z", "GimbalYaw.angular_velocity.x", "GimbalYaw.angular_velocity.y", "GimbalYaw.angular_velocity.z",
              "Target.velocity.x", "Target.velocity.y", "Target.velocity.z",
              "gimbal_load.given.force.x", "gimbal_load.given.force.y", "gimbal_load.given.force.z",
              "gimbal_load.given.moment.x", "gimbal_load.given.moment.y", "gimbal_load.given.moment.z",
              "gimbal_load.at.x", "gimbal_load.at.y", "gimbal_load.at.z", "Breeze.speed"]
    rows = []
    for k in range(n):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        rows.append([k * 0.1, *rng.uniform(-500, 500, 2), -rng.uniform(50, 300), *q, rng.uniform(-3, 3), rng.uniform(-1.4, 0.3), 0.0,
                     rng.uniform(10, 2000), rng.uniform(-3, 3), rng.uniform(-0.5, 0.5), rng.uniform(1, 50), rng.uniform(-3, 3), rng.uniform(-1, 1),
                     *rng.uniform(-40, 40, 3), *rng.uniform(-1, 1, 3), *rng.uniform(-2, 2, 3), *rng.uniform(-20, 20, 3),
                     *rng.uniform(-100, 100, 3), *rng.uniform(-10, 10, 3), *rng.uniform(-0.2, 0.2, 3), rng.uniform(0, 12)])
    return header, rows


def test_uav_camera_against_numpy(tmp_path, cache):
    header, rows = _uav_rows(25)
    _write(tmp_path / "in.csv", [header] + rows)
    done = run_worldc_here("run", str(UAV), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "out.csv") as handle:
        out = list(csv.DictReader(handle))
    assert len(out) == len(rows)
    runway = (euler(math.radians(75), 0, 0), np.array([120.0, -40.0, 0.0]))
    for row, got in zip(rows, out):
        v = dict(zip(header, row))
        body = (quat(v["Body.orientation.w"], v["Body.orientation.x"], v["Body.orientation.y"], v["Body.orientation.z"]),
                np.array([v["Body.position.x"], v["Body.position.y"], v["Body.position.z"]]))
        gimbal = euler(v["GimbalYaw.orientation.yaw"], v["GimbalYaw.orientation.pitch"], v["GimbalYaw.orientation.roll"])
        # Camera relative to Airfield: Body * GimbalBase(0.3, 0, 0.15) * GimbalYaw * Camera(0.04, 0, 0.02; q = (.5,.5,.5,.5))
        r_gimbal = body[0] @ gimbal
        p_gimbal = body[1] + body[0] @ np.array([0.3, 0.0, 0.15])
        r_cam = r_gimbal @ quat(0.5, 0.5, 0.5, 0.5)
        p_cam = p_gimbal + r_gimbal @ np.array([0.04, 0.0, 0.02])
        p_target = runway[1] + runway[0] @ spherical(v["Target.position.range"], v["Target.position.azimuth"], v["Target.position.elevation"])
        expect = {
            "target_in_camera": r_cam.T @ (p_target - p_cam),
            "camera_pose.position": p_cam,
            "antenna_in_body": np.array([0.25 * math.cos(math.pi / 2), 0.25, -0.1]),
            "ray_in_runway": p_cam + r_cam @ spherical(v["ray_in_runway.at.range"], v["ray_in_runway.at.azimuth"], v["ray_in_runway.at.elevation"]) - runway[1],
        }
        scale = 1e-9 * (1 + np.abs(p_target).max())
        for name, vector in expect.items():
            assert np.allclose([float(got[f"{name}.{c}"]) for c in "xyz"], vector, rtol=0, atol=scale), name
        uav = runway[0].T @ (body[1] - runway[1])
        assert math.isclose(float(got["uav_from_runway.radius"]), math.hypot(uav[0], uav[1]), abs_tol=1e-9)
        assert math.isclose(float(got["uav_from_runway.azimuth"]), math.atan2(uav[1], uav[0]), abs_tol=1e-12)
        assert math.isclose(float(got["uav_from_runway.z"]), uav[2], abs_tol=1e-9)
        yaw, pitch, roll = (float(got[f"camera_pose.orientation.{c}"]) for c in ("yaw", "pitch", "roll"))
        assert np.allclose(euler(yaw, pitch, roll), r_cam, atol=1e-12)
        attitude = np.array([[float(got[f"camera_attitude.r{i}{j}"]) for j in (1, 2, 3)] for i in (1, 2, 3)])
        assert np.allclose(attitude, gimbal @ quat(0.5, 0.5, 0.5, 0.5), atol=1e-12)

        # Motion by rigid-body kinematics in Airfield axes: omega adds along the chain, point velocities
        # carry the transport term omega x r.
        def vec(prefix):
            return np.array([v[f"{prefix}.{c}"] for c in "xyz"])

        omega_body = body[0] @ vec("Body.angular_velocity")
        omega_cam = omega_body + r_gimbal @ vec("GimbalYaw.angular_velocity")
        v_body = vec("Body.velocity")
        v_cam = v_body + np.cross(omega_body, p_gimbal - body[1]) + np.cross(omega_cam, p_cam - p_gimbal)
        v_target = runway[0] @ vec("Target.velocity")
        v_target_as_camera_point = v_cam + np.cross(omega_cam, p_target - p_cam)
        far = p_cam + r_cam @ np.array([0.0, 0.0, 100.0])
        given_f, given_m, at = vec("gimbal_load.given.force"), vec("gimbal_load.given.moment"), vec("gimbal_load.at")
        r_body_cam = body[0].T @ r_cam
        point_in_body = body[0].T @ (p_cam + r_cam @ at - body[1])
        expect = {
            "camera_rate": (r_cam.T @ omega_cam, 1e-12),
            "target_motion": (r_cam.T @ (v_target - v_target_as_camera_point), 1e-9 * (1 + np.abs(p_target).max())),
            "camera_twist.angular": (omega_cam, 1e-12),
            "camera_twist.linear": (v_cam + np.cross(omega_cam, far - p_cam), 1e-9 * (1 + np.abs(p_target).max())),
            "gimbal_load.force": (r_body_cam @ given_f, 1e-11),
            "gimbal_load.moment": (r_body_cam @ given_m + np.cross(point_in_body, r_body_cam @ given_f), 1e-10),
        }
        for name, (vector, tolerance) in expect.items():
            assert np.allclose([float(got[f"{name}.{c}"]) for c in "xyz"], vector, rtol=0, atol=tolerance), name

        # Winds, each written in its own frame: the log shear and the breeze in Airfield, the grid in Runway.
        def shear(p):
            height, z0 = -p[2], 2 * 0.3048
            speed = 6.0 * math.log(height / z0) / math.log(20 * 0.3048 / z0) if height > z0 else 0.0
            return speed * np.array([math.cos(math.radians(200)), math.sin(math.radians(200)), 0.0])

        def terrain(p_airfield):
            x, y, z = runway[0].T @ (p_airfield - runway[1])
            if not (-300 <= x <= 300 and -200 <= y <= 200 and -120 <= z <= 0):
                return np.zeros(3)
            local = np.array([2 + 0.5 * (x + 300) / 200 - (z + 120) / 120, -1 + 0.5 * (y + 200) / 200, 0.1 * (x + 300) / 200])
            return runway[0] @ local

        breeze = np.array([0.0, v["Breeze.speed"], 0.0])  # from 270 deg: blowing toward +y (east)
        wind_camera = shear(p_cam) + terrain(p_cam) + breeze
        assert np.allclose([float(got[f"wind_at_camera.{c}"]) for c in "xyz"], wind_camera, atol=1e-12)
        assert np.allclose([float(got[f"camera_airflow.{c}"]) for c in "xyz"], r_cam.T @ (wind_camera - v_cam), atol=1e-9)
        assert np.allclose([float(got[f"terrain_at_body.{c}"]) for c in "xyz"], body[0].T @ terrain(body[1]), atol=1e-12)


def test_output_to_stdout_and_header(tmp_path, cache):
    header, rows = _uav_rows(2)
    _write(tmp_path / "in.csv", [header] + rows)
    done = run_worldc("run", str(UAV), "--inputs", str(tmp_path / "in.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    described = run_worldc("describe", str(UAV))
    outputs = [line.split("  ")[1] for line in described.stdout.splitlines() if line.startswith("output")]
    assert lines[0].split(",") == outputs
    assert len(lines) == 3


@pytest.mark.parametrize("edit,message,line", [
    (lambda h, r: (h[:-1], [x[:-1] for x in r]), "missing column 'Breeze.speed'", 1),
    (lambda h, r: (h + ["bogus"], [x + [0] for x in r]), "unknown column 'bogus'", 1),
    (lambda h, r: (h, r[:1] + [r[1][:-1]]), "38 values for 39 columns", 3),
    (lambda h, r: (h, r[:1] + [["x"] + r[1][1:]]), "column 't': 'x' is not a number", 3),
    (lambda h, r: (h, r[:1] + [r[1][:4] + ["nan"] + r[1][5:]]), "'Body' orientation", 3),
])
def test_bad_csv_is_located_and_writes_nothing(tmp_path, cache, edit, message, line):
    header, rows = _uav_rows(2)
    header, rows = edit(header, rows)
    _write(tmp_path / "in.csv", [header] + rows)
    done = run_worldc_here("run", str(UAV), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"), env=cache)
    assert done.returncode == 1
    assert f"in.csv:{line}: error: {message}" in done.stderr, done.stderr
    assert not (tmp_path / "out.csv").exists()
    assert list(tmp_path.iterdir()) == [tmp_path / "in.csv"]


def test_refueling_latitude_out_of_range(tmp_path, cache):
    described = run_worldc_here("describe", str(REFUELING)).stdout.splitlines()
    header = [line.split("  ")[1] for line in described if line.startswith("input")]
    row = [0.0] * len(header)
    row[header.index("TankerCarriedNED.position.latitude")] = 2.0
    _write(tmp_path / "in.csv", [header, row])
    done = run_worldc_here("run", str(REFUELING), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"), env=cache)
    assert done.returncode == 1 and "'TankerCarriedNED' position.latitude" in done.stderr, done.stderr


def test_world_without_queries_and_unwritable_output(tmp_path, cache):
    (tmp_path / "w.world").write_text("world w\nframe A : RootFrame\n    position cartesian input\n")
    (tmp_path / "in.csv").write_text("t,A.position.x,A.position.y,A.position.z\n0,1,2,3\n")
    done = run_worldc("run", str(tmp_path / "w.world"), "--inputs", str(tmp_path / "in.csv"), env=cache)
    assert done.returncode == 0 and done.stdout == "t\n0\n", done.stderr
    done = run_worldc("run", str(tmp_path / "w.world"), "--inputs", str(tmp_path / "in.csv"), "-o", "/proc/no/out.csv", env=cache)
    assert done.returncode == 1 and "/proc/no/out.csv: error: cannot write the output" in done.stderr and "internal error" not in done.stderr
