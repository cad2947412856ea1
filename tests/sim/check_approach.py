#!/usr/bin/python3
"""Checks of the approach simulation of the sensor example (examples/approach_sim.cpp), run by ctest
(tests/sim):

    check_approach.py run SIM PLOT_SCRIPT TERRAIN   the default run into a temporary folder: each
                                                    reading against a reference of this file, computed
                                                    with numpy from the truth columns (the aircraft's
                                                    latitude, longitude, height and attitude) and the
                                                    terrain grid file TERRAIN; the approach's
                                                    convergence; the command line; the PNGs of the
                                                    plot script
    check_approach.py heap SIM COUNTER              runs of 41 and 401 steps make the same number of
                                                    heap calls (COUNTER: count_malloc, LD_PRELOAD)

The references are closed forms (dsl/SENSORS.md §15): WGS-84 from geodetic coordinates to ECEF, the
local NED axes, the ILS angles of §15.4, the bilinear terrain of §15.5 (clamped to the edges) and a
bisection of the laser's ray against it, the pinhole and Brown-Conrady distortion of §15.1. The
geometry of the airfield, the stations, the antenna and the camera is examples/approach.world's,
written again here. Not referenced independently: the WMM field and the sun (their own tests,
tests/sensors); they are checked for consistency (the magnetic heading, the body-axes field, the
glare angle against the sun's direction). Each failed check is printed; exit 1 if any failed.
"""
from __future__ import annotations

import csv
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

failures: list[str] = []

# ---- examples/approach.world
DEG = math.pi / 180.0
AIRFIELD = (46.24 * DEG, 6.11 * DEG, 420.0)      # the threshold: Airfield (NED) and Runway
RUNWAY_YAW = 225.0 * DEG                         # Runway from Airfield
RUNWAY_END = (3900.0, 0.0, 0.0)                  # in Runway axes [m]
LOCALIZER_SITE = (4200.0, 0.0, 0.0)
GLIDE_SLOPE_SITE = (300.0, 120.0, 0.0)
GLIDE_ANGLE = 3.0 * DEG
VORTAC = (46.2527 * DEG, 6.0895 * DEG, 425.0)
VORTAC_VARIATION = 3.0 * DEG
ANTENNA = (2.0, 0.0, 2.0)                        # RadarAntenna in Body axes [m]
CAMERA_MOUNT = (6.0, 0.0, 1.2)                   # CameraMount in Body axes [m], pitch -8 deg
CAMERA_MOUNT_PITCH = -8.0 * DEG
CAMERA_QUATERNION = (0.5, 0.5, 0.5, 0.5)         # NoseCamera from CameraMount, w x y z
CAMERA = dict(fx=1100.0, fy=1100.0, cx=640.0, cy=480.0, width=1280, height=960, k1=-0.08, k2=0.012)
TERRAIN_TOLERANCE = 0.01                         # [m]: Ground's tolerance
CORNERS = ((0.0, -22.5), (0.0, 22.5), (3900.0, 22.5), (3900.0, -22.5))  # approach_sim's outline

# ---- Tolerances. The readings are the world's doubles, written with 17 digits; the references
# recompute them from positions rounded the same way (to a few nanometres). Seen in the default run
# (worst row): 4e-9 m for lengths, 2e-10 deg for angles, 1.4e-7 px, 4e-11 nT; the bounds leave a margin
# of 7 to 1000, and are far below what a wrong frame, offset or coefficient gives (metres, pixels).
ANGLE_TOL = 1e-8       # [deg]: ILS angles, radial, heading
LENGTH_TOL = 1e-6      # [m]: truth columns, DME, radar altitude, camera range
PIXEL_TOL = 1e-6       # [px], within 45 deg of the camera's axis
RELATIVE_PIXEL_TOL = 1e-4  # beyond, where the pixels run to 1e14 px near z = 0
FIELD_TOL = 1e-6       # [nT]
GLARE_TOL = 1e-6       # [deg]: through the sun's elevation and azimuth, written in degrees
# The runtime's stated accuracy (worldc/sensors/terrain.hpp): within the ray's tolerance of the
# crossing. Measured here within 1e-10 m (the secant's root in the last bracket, on a bilinear cell).
LASER_TOL = TERRAIN_TOLERANCE

# ---- The approach's bounds (examples/README-approach.md).
FINAL_LOCALIZER = 0.01   # [deg]
FINAL_GLIDE_SLOPE = 0.25  # [deg]: 300 m from the glide-slope antenna 120 m beside the centreline
FINAL_LATERAL = 1.0      # [m]
AT_1KM_GLIDE_SLOPE = 0.02  # [deg]


def check(condition: bool, message: str) -> None:
    """Records and prints a failed check."""
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def check_close(name: str, got: np.ndarray, want: np.ndarray, tol: float, period: float | None = None) -> None:
    """|got - want| <= tol everywhere (angles: modulo period), with the worst row in the message (the
    row among those compared)."""
    diff = np.asarray(got, dtype=float) - np.asarray(want, dtype=float)
    if period is not None:
        diff = (diff + period / 2) % period - period / 2
    if diff.size == 0:
        return
    worst = float(np.max(np.abs(diff)))
    ok = bool(np.all(np.isfinite(diff))) and worst <= tol
    check(ok, f"{name}: max |error| {worst:.3g} > {tol:g} (row {int(np.argmax(np.abs(diff)))})")


def read_key_values(text: str) -> dict[str, str]:
    """`key = value` lines, '#' comments removed."""
    values: dict[str, str] = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0]
        if "=" in line:
            key, value = line.split("=", 1)
            values[key.strip()] = value.strip()
    return values


def read_history(path: Path) -> dict[str, np.ndarray]:
    """history.csv's columns by name."""
    with path.open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader if row])
    return {name: data[:, i] for i, name in enumerate(header)}


def run(sim: str, *args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """Runs the simulation with args, capturing its output."""
    return subprocess.run([sim, *args], capture_output=True, text=True, timeout=60, env=env)


# ---- Geometry (WGS-84, NIMA TR8350.2), vectorised over rows.
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def ecef(lat, lon, h) -> np.ndarray:
    """ECEF [m] of geodetic coordinates [rad, rad, m]: rows of (x, y, z)."""
    lat, lon, h = np.broadcast_arrays(np.asarray(lat, float), np.asarray(lon, float), np.asarray(h, float))
    n = A / np.sqrt(1 - E2 * np.sin(lat) ** 2)
    return np.stack([(n + h) * np.cos(lat) * np.cos(lon), (n + h) * np.cos(lat) * np.sin(lon),
                     (n * (1 - E2) + h) * np.sin(lat)], -1)


def r_ecef_ned(lat, lon) -> np.ndarray:
    """R_ecef_ned: columns north, east, down in ECEF."""
    lat, lon = np.broadcast_arrays(np.asarray(lat, float), np.asarray(lon, float))
    sl, cl, so, co = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
    north = np.stack([-sl * co, -sl * so, cl], -1)
    east = np.stack([-so, co, np.zeros_like(so)], -1)
    down = np.stack([-cl * co, -cl * so, -sl], -1)
    return np.stack([north, east, down], -1)


def r321(yaw, pitch, roll) -> np.ndarray:
    """R_parent_child = Rz(yaw) Ry(pitch) Rx(roll)."""
    yaw, pitch, roll = np.broadcast_arrays(np.asarray(yaw, float), np.asarray(pitch, float), np.asarray(roll, float))
    cy, sy, cp, sp, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    return np.stack([np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
                     np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
                     np.stack([-sp, cp * sr, cp * cr], -1)], -2)


def r_quaternion(w: float, x: float, y: float, z: float) -> np.ndarray:
    """The rotation of a unit Hamilton quaternion, R_parent_child."""
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def apply(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    """r v, row by row (r: (n, 3, 3) or (3, 3); v: (n, 3) or (3,))."""
    return np.einsum("...ij,...j->...i", r, v)


def apply_back(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    """r^T v, row by row."""
    return np.einsum("...ji,...j->...i", r, v)


class Terrain:
    """A local terrain grid file, bilinear between the nodes, each index clamped to the edge outside
    (SENSORS.md §15.5, worldc/sensors/terrain.hpp). Its own reader: no code of the compiler's."""

    def __init__(self, path: Path) -> None:
        rows = [line.split("#", 1)[0].split() for line in path.read_text().splitlines()]
        rows = [r for r in rows if r]
        assert rows[0] == ["worldc-terrain-grid", "1"] and rows[1] == ["axes", "local"], path
        self.x0, self.y0 = (float(v) for v in rows[2][1:])
        self.dx, self.dy = (float(v) for v in rows[3][1:])
        self.nx, self.ny = (int(v) for v in rows[4][1:])
        self.h = np.array([float(r[0]) for r in rows[5:]]).reshape(self.ny, self.nx)  # [j, i]
        slope_x = np.abs(np.diff(self.h, axis=1)).max() / self.dx
        slope_y = np.abs(np.diff(self.h, axis=0)).max() / self.dy
        self.max_slope = math.hypot(slope_x, slope_y)  # bounds |grad h| of the bilinear surface

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        fx = np.clip((x - self.x0) / self.dx, 0.0, self.nx - 1.0)
        fy = np.clip((y - self.y0) / self.dy, 0.0, self.ny - 1.0)
        i = np.minimum(np.floor(fx).astype(int), self.nx - 2)
        j = np.minimum(np.floor(fy).astype(int), self.ny - 2)
        s, t = fx - i, fy - j
        h = self.h
        return ((1 - s) * (1 - t) * h[j, i] + s * (1 - t) * h[j, i + 1]
                + (1 - s) * t * h[j + 1, i] + s * t * h[j + 1, i + 1])


def project(c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """SENSORS.md §15.1: u, v [px], in front, in view of points c (rows, camera axes), and whether the
    pixels mean something: in front, within 45 deg of the axis (beyond, they grow as (x/z)^5, and a
    point near z = 0 amplifies the rounding of its position without bound)."""
    k = CAMERA
    x, y, z = c[:, 0] / c[:, 2], c[:, 1] / c[:, 2], c[:, 2]
    r2 = x * x + y * y
    radial = 1 + k["k1"] * r2 + k["k2"] * r2 * r2
    u = k["fx"] * x * radial + k["cx"]
    v = k["fy"] * y * radial + k["cy"]
    # The radial map r (1 + k1 r^2 + k2 r^4) grows while 1 + 3 k1 r^2 + 5 k2 r^4 > 0.
    roots = [q.real for q in np.roots([5 * k["k2"], 3 * k["k1"], 1.0]) if abs(q.imag) < 1e-12 and q.real > 0]
    fold = min(roots) if roots else math.inf
    front = z > 0
    view = (front & (u >= -0.5) & (u < k["width"] - 0.5) & (v >= -0.5) & (v < k["height"] - 0.5)
            & (r2 < fold))
    return u, v, front, view, front & (r2 < 1.0)


def laser_reference(terrain: Terrain, origin: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """The first s >= 0 where the ray origin + s direction (Airfield axes, z down) meets the terrain,
    by bisection to 1e-9 m. Unique: each ray descends faster than the steepest terrain rises
    (|d_z| > max slope |d_horizontal|, checked), so the gap falls monotonically along it."""
    d = direction / np.linalg.norm(direction, axis=1)[:, None]
    horizontal = np.hypot(d[:, 0], d[:, 1])
    check(bool(np.all(d[:, 2] > terrain.max_slope * horizontal + 0.1)),
          "the laser's rays descend faster than the terrain's steepest slope (a unique crossing)")

    def gap(s: np.ndarray) -> np.ndarray:
        p = origin + s[:, None] * d
        return -p[:, 2] - terrain(p[:, 0], p[:, 1])

    lo = np.zeros(len(d))
    hi = np.full(len(d), 1.0)
    while np.any(gap(hi) > 0):
        hi = np.where(gap(hi) > 0, 2 * hi, hi)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        above = gap(mid) > 0
        lo, hi = np.where(above, mid, lo), np.where(above, hi, mid)
    return 0.5 * (lo + hi)


def check_readings(h: dict[str, np.ndarray], terrain: Terrain) -> None:
    """Every reading of history.csv against its reference from the truth columns."""
    lat, lon = np.radians(h["latitude_deg"]), np.radians(h["longitude_deg"])
    p = ecef(lat, lon, h["height_wgs84"])
    p_airfield = ecef(*AIRFIELD)
    r_ecef_airfield = r_ecef_ned(AIRFIELD[0], AIRFIELD[1])
    r_ecef_runway = r_ecef_airfield @ r321(RUNWAY_YAW, 0.0, 0.0)
    in_runway = apply_back(r_ecef_runway, p - p_airfield)

    # The truth's own columns, and the ILS (§15.4).
    check_close("distance to the threshold", h["distance"], -in_runway[:, 0], LENGTH_TOL)
    check_close("lateral offset", h["lateral"], in_runway[:, 1], LENGTH_TOL)
    check_close("height above the runway", h["height"], -in_runway[:, 2], LENGTH_TOL)
    q = in_runway - np.array(LOCALIZER_SITE)
    check_close("localizer deviation", h["localizer_deg"], np.degrees(np.arctan2(q[:, 1], -q[:, 0])), ANGLE_TOL)
    q = in_runway - np.array(GLIDE_SLOPE_SITE)
    gs = np.arctan2(-q[:, 2], np.hypot(q[:, 0], q[:, 1])) - GLIDE_ANGLE
    check_close("glide-slope deviation", h["glide_slope_deg"], np.degrees(gs), ANGLE_TOL)

    # The VORTAC: DME and radial.
    p_vortac = ecef(*VORTAC)
    check_close("DME", h["dme"], np.linalg.norm(p - p_vortac, axis=1), LENGTH_TOL)
    ned = apply_back(r_ecef_ned(VORTAC[0], VORTAC[1]), p - p_vortac)
    radial = np.degrees(np.arctan2(ned[:, 1], ned[:, 0]) - VORTAC_VARIATION) % 360.0
    check_close("VORTAC radial", h["radial_deg"], radial, ANGLE_TOL, period=360.0)

    # The radar altimeter and the laser, at the antenna (§15.5).
    r_ned_body = r321(np.radians(h["yaw_deg"]), np.radians(h["pitch_deg"]), np.radians(h["roll_deg"]))
    r_ecef_body = r_ecef_ned(lat, lon) @ r_ned_body
    antenna = apply_back(r_ecef_airfield, p + apply(r_ecef_body, np.array(ANTENNA)) - p_airfield)
    radar = -antenna[:, 2] - terrain(antenna[:, 0], antenna[:, 1])
    check_close("radar altitude", h["radar_altitude"], radar, LENGTH_TOL)
    down = apply_back(r_ecef_airfield, apply(r_ecef_body, np.array([0.0, 0.0, 1.0])))
    laser = laser_reference(terrain, antenna, down)
    check_close("laser range", h["laser_range"], laser, LASER_TOL)
    body_height = -apply_back(r_ecef_airfield, p - p_airfield)[:, 2] - terrain(*apply_back(
        r_ecef_airfield, p - p_airfield)[:, :2].T)
    check(bool(np.max(np.abs(radar - body_height + 2.0)) > 0.1),
          "the antenna's offset matters over the ridge (the reference is not the body's height minus 2 m)")

    # The nose camera (§15.1): the threshold, the end, the outline's corners.
    r_ecef_camera = (r_ecef_body @ r321(0.0, CAMERA_MOUNT_PITCH, 0.0)) @ r_quaternion(*CAMERA_QUATERNION)
    camera = p + apply(r_ecef_body, np.array(CAMERA_MOUNT))
    points = {"threshold": (0.0, 0.0), "end": RUNWAY_END[:2]}
    points.update({f"corner{k}": xy for k, xy in enumerate(CORNERS)})
    in_view = np.zeros(len(p))
    for name, (x, y) in points.items():
        world = p_airfield + apply(r_ecef_runway, np.array([x, y, 0.0]))
        c = apply_back(r_ecef_camera, world - camera)
        u, v, front, view, meaningful = project(c)
        check(bool(np.all(meaningful[view])), f"{name}: in view within 45 deg of the axis")
        for axis, want in (("u", u), ("v", v)):
            got = h[f"{name}_{axis}"]
            check_close(f"{name} {axis}", got[meaningful], want[meaningful], PIXEL_TOL)
            check_close(f"{name} {axis} (relative, elsewhere)", (got / want)[~meaningful & np.isfinite(want)], 1.0,
                        RELATIVE_PIXEL_TOL)
        if name.startswith("corner"):
            in_view += view
        else:
            check_close(f"{name} range", h[f"{name}_range"], np.linalg.norm(c, axis=1), LENGTH_TOL)
            check(bool(np.all(h[f"{name}_in_front"] == front)), f"{name}: in front")
            check(bool(np.all(h[f"{name}_in_view"] == view)), f"{name}: in view")
    check(bool(np.all(h["corners_in_view"] == in_view)), "the corners in view")
    check(bool(np.any(h["threshold_in_view"] == 1) and np.any(h["corners_in_view"] < 4)),
          "the threshold is seen, and the outline leaves the image at the end")

    # Consistency of the magnetic field and the sun (their models are tested in tests/sensors).
    check_close("magnetic heading = true heading - declination", h["magnetic_heading_deg"],
                h["yaw_deg"] - h["declination_deg"], ANGLE_TOL, period=360.0)
    check_close("declination = atan2(east, north)", h["declination_deg"],
                np.degrees(np.arctan2(h["field_east"], h["field_north"])), ANGLE_TOL)
    field_ned = np.stack([h["field_north"], h["field_east"], h["field_down"]], -1)
    body = apply_back(r_ned_body, field_ned)
    for k, axis in enumerate("xyz"):
        check_close(f"field in body axes, {axis}", h[f"field_body_{axis}"], body[:, k], FIELD_TOL)
    el, az = np.radians(h["sun_elevation_deg"]), np.radians(h["sun_azimuth_deg"])
    sun = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), -np.sin(el)], -1)
    boresight = apply(r_ecef_ned(lat, lon).transpose(0, 2, 1) @ r_ecef_camera, np.array([0.0, 0.0, 1.0]))
    glare = np.degrees(np.arccos(np.clip(np.sum(sun * boresight, axis=1), -1.0, 1.0)))
    check_close("glare = angle(sun, camera axis)", h["glare_deg"], glare, GLARE_TOL)


def check_convergence(h: dict[str, np.ndarray], s: dict[str, str]) -> None:
    """The approach: from its offset onto the localizer and the glide path, to the threshold."""
    steps = int(s["steps"])
    check(len(h["time"]) == steps and abs(float(s["final_time"]) - 0.05 * (steps - 1)) < 1e-9,
          f"{steps} steps of 0.05 s, one row each")
    check(s["end_reason"] in ("threshold", "height"), f"the run ends at the threshold or 15 m: {s['end_reason']}")
    check(abs(float(s["final_distance"])) < 10.0 and 10.0 < float(s["final_height"]) < 20.0,
          f"it ends over the threshold: distance {s['final_distance']}, height {s['final_height']}")
    check(h["localizer_deg"][0] > 0.9 and h["glide_slope_deg"][0] > 0.2,
          "it starts right of the course and above the glide path")
    check(abs(float(s["final_localizer_deg"])) < FINAL_LOCALIZER, f"final localizer {s['final_localizer_deg']} deg")
    check(abs(float(s["final_glide_slope_deg"])) < FINAL_GLIDE_SLOPE,
          f"final glide slope {s['final_glide_slope_deg']} deg")
    check(abs(float(s["final_lateral"])) < FINAL_LATERAL, f"final lateral offset {s['final_lateral']} m")
    k = int(np.argmin(np.abs(h["distance"] - 1000.0)))
    check(abs(h["glide_slope_deg"][k]) < AT_1KM_GLIDE_SLOPE and abs(h["localizer_deg"][k]) < FINAL_LOCALIZER,
          f"at 1 km: localizer {h['localizer_deg'][k]:.4f}, glide slope {h['glide_slope_deg'][k]:.4f} deg")
    check(float(s["max_bank_deg"]) < 25.0, f"bank {s['max_bank_deg']} deg within 25")
    check(int(s["nan_count"]) == 0 and int(s["laser_no_return_steps"]) == 0, "no NaN, a laser return each step")
    check(float(s["max_position_error"]) < 1e-6, f"the world's in_runway is the state: {s['max_position_error']}")
    check(float(s["max_attitude_error"]) < 1e-12, f"the world's attitude is the input: {s['max_attitude_error']}")
    # The summary's extremes are the history's.
    check(float(s["min_radar_altitude"]) == h["radar_altitude"].min(), "min_radar_altitude")
    far = h["distance"] > 3000.0
    check(float(s["min_radar_altitude_beyond_3km"]) == h["radar_altitude"][far].min(), "min radar beyond 3 km")
    check(90.0 < float(s["min_radar_altitude_beyond_3km"]) < 180.0, "the ridge shows in the radar altitude")
    check(float(s["glare_min_deg"]) == h["glare_deg"].min(), "glare_min_deg")
    # The default time: the sun low in the south-west, in the camera's field (glare); WMM near Geneva.
    check(0.0 < float(s["sun_elevation_deg"]) < 5.0 and 220.0 < float(s["sun_azimuth_deg"]) < 245.0,
          f"the sun low in the south-west: elevation {s['sun_elevation_deg']}, azimuth {s['sun_azimuth_deg']}")
    check(float(s["glare_min_deg"]) < math.degrees(math.atan(480 / 1100)), "the sun within the image: glare")
    check(2.0 < float(s["declination_deg"]) < 4.5, f"declination {s['declination_deg']} deg east")
    check(abs(float(s["decimal_year"]) - (2026 + (348 + 15.5 / 24) / 365)) < 1e-9,
          f"the decimal year of 2026-12-15 15:30 UTC: {s['decimal_year']}")


def check_command_line(sim: str, tmp: Path) -> None:
    """Errors exit with 2 (1 for an input the world refuses) and a message; the options act."""
    for args, status, words in ((["--bogus", "1"], 2, "unknown option"), (["--utc", "abc"], 2, "not a finite"),
                                (["--progress", "2"], 2, "not 0 or 1"), (["--utc", "1e300"], 2, "beyond"),
                                (["--duration"], 2, "needs a value"),
                                (["--duration", "-1"], 2, ">= 0"),
                                (["--decimal-year", "2031"], 2, "refuses its parameter Geomagnetism.decimal_year"),
                                (["--utc", "4e9", "--decimal-year", "2027"], 1, "Sun field utc")):
        done = run(sim, "--output", str(tmp / "bad"), "--progress", "0", *args)
        check(done.returncode == status and words in done.stderr,
              f"{args}: exit {done.returncode} (want {status}), {done.stderr.strip()!r}")
    done = run(sim, "--help")
    check(done.returncode == 0 and "--decimal-year" in done.stdout, "--help")
    out = tmp / "options"
    done = run(sim, "--output", str(out), "--progress", "0", "--duration", "1", "--decimal-year", "2029.5",
               "--utc", "1800000000")
    s = read_key_values((out / "summary.txt").read_text()) if done.returncode == 0 else {}
    check(done.returncode == 0 and s.get("steps") == "21" and s.get("end_reason") == "duration"
          and float(s.get("decimal_year", 0)) == 2029.5 and float(s.get("utc", 0)) == 1.8e9,
          f"--duration, --decimal-year, --utc: exit {done.returncode}, {s}")


def check_plots(plot: str, results: Path, terrain: str) -> None:
    """The plot script writes its four PNGs."""
    done = subprocess.run([sys.executable, plot, str(results), "--terrain", terrain], capture_output=True, text=True,
                          timeout=60)
    check(done.returncode == 0, f"plot_approach.py exit {done.returncode}: {done.stderr.strip()[-400:]}")
    for name in ("approach_profile", "approach_ils", "approach_sensors", "approach_camera"):
        path = results / f"{name}.png"
        ok = path.is_file() and path.stat().st_size > 20000 and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        check(ok, f"{path.name} written")


def check_run(sim: str, plot: str, terrain_file: str) -> None:
    """The default run (module docstring)."""
    with tempfile.TemporaryDirectory(prefix="approach_sim_") as tmp:
        out = Path(tmp) / "results"
        done = run(sim, "--output", str(out), "--progress", "0")
        check(done.returncode == 0, f"approach_sim exit {done.returncode}: {done.stderr.strip()}")
        if done.returncode != 0:
            return
        h = read_history(out / "history.csv")
        s = read_key_values((out / "summary.txt").read_text())
        check_readings(h, Terrain(Path(terrain_file)))
        check_convergence(h, s)
        check_command_line(sim, Path(tmp))
        check_plots(plot, out, terrain_file)


def check_heap(sim: str, preload: str) -> None:
    """The same number of heap calls for runs of 41 and 401 steps: none per step."""
    counts = {}
    with tempfile.TemporaryDirectory(prefix="approach_sim_") as tmp:
        for duration in ("2", "20"):
            out = Path(tmp) / duration
            done = run(sim, "--output", str(out), "--duration", duration, "--progress", "0",
                       env={"LD_PRELOAD": preload})
            found = read_key_values(done.stderr).get("heap_calls")
            check(done.returncode == 0 and found is not None, f"{duration} s: exit {done.returncode}, {done.stderr}")
            steps = read_key_values((out / "summary.txt").read_text()).get("steps") if done.returncode == 0 else None
            counts[steps] = found
    check(list(counts) == ["41", "401"], f"steps {list(counts)}")
    check(all(v is not None and int(v) > 0 for v in counts.values()), f"the counter counts: {counts}")
    check(len(set(counts.values())) == 1, f"heap calls independent of the number of steps: {counts}")


def main(argv: list[str]) -> int:
    """The command line (module docstring); 0 when every check passed."""
    if argv[:1] == ["run"] and len(argv) == 4:
        check_run(argv[1], argv[2], argv[3])
    elif argv[:1] == ["heap"] and len(argv) == 3:
        check_heap(argv[1], argv[2])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    print(f"{len(failures)} failure(s)" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
