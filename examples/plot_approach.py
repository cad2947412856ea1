#!/usr/bin/python3
"""Plots of an approach_sim run (examples/approach_sim.cpp): reads history.csv and summary.txt from a
results directory, and the terrain grid of examples/approach.world, and writes PNG figures into the
directory (matplotlib, Agg backend):

    approach_profile.png   the flown path and the 3 deg glide path above the terrain along the course,
                           and the radar altitude
    approach_ils.png       the localizer and glide-slope deviations against the distance, the lateral
                           track and the height error
    approach_sensors.png   the radar altitude against the height above the terrain, the laser range; the
                           magnetic heading against the true heading, with the declination; the VORTAC's
                           radial and DME
    approach_camera.png    the runway's outline in the nose camera's image at several distances, and
                           the sun's angle from the camera's axis (the glare)

Usage: plot_approach.py [RESULTS_DIR] [--terrain FILE]
RESULTS_DIR defaults to build/approach-sim, FILE to examples/approach.terrain. Prints the files it
wrote; exit 1 if the results or the terrain cannot be read.
"""
from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
RUNWAY_HEADING = math.radians(225.0)  # the Runway frame's x from the Airfield frame's north
GLIDE_ANGLE = math.radians(3.0)
GLIDE_SLOPE_SITE = (300.0, 120.0)     # in Runway axes [m]
IMAGE_SIZE = (1280, 960)              # the nose camera's [px]
FOCAL = 1100.0                        # [px]
OUTLINE_DISTANCES = (10000.0, 6000.0, 3000.0, 1500.0, 600.0, 150.0)  # [m]


def read_history(path: Path) -> dict[str, np.ndarray]:
    """The columns of history.csv as float arrays, by name."""
    with path.open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader if row])
    if data.size == 0:
        raise ValueError(f"{path}: no rows")
    return {name: data[:, i] for i, name in enumerate(header)}


def read_summary(path: Path) -> dict[str, float | str]:
    """summary.txt as key -> number (or word)."""
    summary: dict[str, float | str] = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0]
        if "=" in line:
            key, value = (w.strip() for w in line.split("=", 1))
            try:
                summary[key] = float(value)
            except ValueError:
                summary[key] = value
    return summary


class Terrain:
    """A local terrain grid file (dsl/SENSORS.md §15.5), bilinear, clamped to the edges outside."""

    def __init__(self, path: Path) -> None:
        rows = [line.split("#", 1)[0].split() for line in path.read_text().splitlines()]
        rows = [r for r in rows if r]
        header = {r[0]: r[1:] for r in rows[:5]}
        if rows[0] != ["worldc-terrain-grid", "1"] or header.get("axes") != ["local"]:
            raise ValueError(f"{path}: not a local worldc terrain grid")
        self.origin = [float(v) for v in header["origin"]]
        self.spacing = [float(v) for v in header["spacing"]]
        self.size = [int(v) for v in header["size"]]
        values = np.array([float(r[0]) for r in rows[5:]])
        self.h = values.reshape(self.size[1], self.size[0])  # [j][i]: x (i) fastest

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """The elevation [m] at north x, east y [m] of the airfield frame."""
        fx = np.clip((np.asarray(x) - self.origin[0]) / self.spacing[0], 0, self.size[0] - 1)
        fy = np.clip((np.asarray(y) - self.origin[1]) / self.spacing[1], 0, self.size[1] - 1)
        i = np.minimum(np.floor(fx).astype(int), self.size[0] - 2)
        j = np.minimum(np.floor(fy).astype(int), self.size[1] - 2)
        s, t = fx - i, fy - j
        h = self.h
        return ((1 - s) * (1 - t) * h[j, i] + s * (1 - t) * h[j, i + 1]
                + (1 - s) * t * h[j + 1, i] + s * t * h[j + 1, i + 1])

    def in_runway_axes(self, x_rw: np.ndarray, y_rw: np.ndarray) -> np.ndarray:
        """The elevation at a point given in Runway axes (the airfield frame turned by 225 deg)."""
        c, s = math.cos(RUNWAY_HEADING), math.sin(RUNWAY_HEADING)
        return self(c * x_rw - s * y_rw, s * x_rw + c * y_rw)


def glide_path_height(distance: np.ndarray, lateral: np.ndarray | float = 0.0) -> np.ndarray:
    """The glide path's height above the runway's plane [m] at a distance before the threshold."""
    return np.hypot(distance + GLIDE_SLOPE_SITE[0], np.asarray(lateral) - GLIDE_SLOPE_SITE[1]) * math.tan(GLIDE_ANGLE)


def save(fig, out: Path, written: list[Path]) -> None:
    """Writes the figure to out and records it."""
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    written.append(out)


def km(h: dict[str, np.ndarray]) -> np.ndarray:
    return h["distance"] / 1000.0


def reverse_distance(*axes) -> None:
    """Distance axes run from far (left) to the threshold (right), as the aircraft flies."""
    for ax in axes:
        if not ax.xaxis_inverted():
            ax.invert_xaxis()


def plot_profile(h, s, terrain: Terrain, out: Path, written: list[Path]) -> None:
    """(a) The vertical profile and the radar altitude."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(11, 7.5), sharex=True, gridspec_kw={"height_ratios": (2.2, 1)})
    d = h["distance"]
    line = np.linspace(min(d.min(), 0.0), d.max() + 500.0, 600)
    centreline = terrain.in_runway_axes(-line, 0.0 * line)
    a.fill_between(line / 1000.0, 0.0, centreline, color="tab:brown", alpha=0.35, lw=0,
                   label="terrain along the centreline")
    a.plot(km(h), terrain.in_runway_axes(-d, h["lateral"]), color="tab:brown", lw=1, ls="--",
           label="terrain under the flown track")
    a.plot(line / 1000.0, glide_path_height(line), color="tab:green", lw=1.2, ls="--",
           label="3 deg glide path (on the centreline)")
    a.plot(km(h), h["height"], color="tab:blue", lw=1.6, label="flown path (height above the runway)")
    far = float(s["min_radar_altitude_beyond_3km_distance"])
    a.annotate(f"radar altitude {float(s['min_radar_altitude_beyond_3km']):.0f} m over the ridge",
               xy=(far / 1000.0, float(np.interp(-far, -d, h["height"]))), xytext=(far / 1000.0 + 2.5, 150),
               arrowprops=dict(arrowstyle="->", lw=0.8), fontsize=9)
    a.set_ylabel("height above the runway [m]")
    a.set_title("Vertical profile of the approach to runway 22 (landing 225 deg)")
    a.legend(loc="upper left", fontsize=9)
    a.grid(alpha=0.3)
    a.set_ylim(bottom=0)
    b.plot(km(h), h["radar_altitude"], color="tab:purple", lw=1.3, label="radar altitude (antenna)")
    b.plot(km(h), h["height"] - terrain.in_runway_axes(-d, h["lateral"]), color="tab:blue", lw=0.8, ls=":",
           label="height of the body's origin above the terrain")
    b.set_xlabel("distance to the threshold [km]")
    b.set_ylabel("radar altitude [m]")
    b.set_ylim(bottom=0)
    b.legend(loc="upper right", fontsize=9)
    b.grid(alpha=0.3)
    reverse_distance(a)
    save(fig, out, written)


def plot_ils(h, s, out: Path, written: list[Path]) -> None:
    """(b) The ILS deviations against the distance, the lateral track and the vertical error."""
    fig, axes = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    a, b, c = axes
    a.plot(km(h), h["localizer_deg"], color="tab:blue", label="localizer (right of the course +)")
    a.plot(km(h), h["glide_slope_deg"], color="tab:green", label="glide slope (above the path +)")
    a.axhline(0.0, color="k", lw=0.6)
    a.set_ylabel("deviation [deg]")
    a.set_title("ILS deviations as the world measures them, and what the autopilot makes of them")
    a.legend(fontsize=9)
    a.grid(alpha=0.3)
    b.plot(km(h), h["lateral"], color="tab:blue", label="lateral offset (right +)")
    b.set_ylabel("lateral offset [m]", color="tab:blue")
    b.grid(alpha=0.3)
    b2 = b.twinx()
    b2.plot(km(h), h["track_deg"], color="tab:orange", lw=1, label="track from the course")
    b2.plot(km(h), h["track_cmd_deg"], color="tab:orange", lw=0.8, ls=":", label="its command")
    b2.plot(km(h), h["roll_deg"], color="tab:red", lw=0.8, label="bank")
    b2.set_ylabel("[deg]")
    lines = b.get_lines() + b2.get_lines()
    b.legend(lines, [l.get_label() for l in lines], fontsize=9, loc="lower right")
    err = h["height"] - glide_path_height(h["distance"], h["lateral"])
    c.plot(km(h), err, color="tab:green", label="height above the glide path [m]")
    c.set_ylabel("[m]")
    c2 = c.twinx()
    c2.plot(km(h), h["flight_path_deg"], color="tab:gray", lw=1, label="flight path [deg]")
    c2.plot(km(h), h["flight_path_cmd_deg"], color="tab:gray", lw=0.8, ls=":", label="its command [deg]")
    c2.set_ylabel("[deg]")
    lines = c.get_lines() + c2.get_lines()
    c.legend(lines, [l.get_label() for l in lines], fontsize=9, loc="lower right")
    c.grid(alpha=0.3)
    c.set_xlabel("distance to the threshold [km]")
    text = (f"final: localizer {float(s['final_localizer_deg']):+.4f} deg, glide slope "
            f"{float(s['final_glide_slope_deg']):+.4f} deg, lateral {float(s['final_lateral']):+.2f} m")
    a.text(0.01, 0.06, text, transform=a.transAxes, fontsize=9)
    reverse_distance(a)
    save(fig, out, written)


def plot_sensors(h, s, terrain: Terrain, out: Path, written: list[Path]) -> None:
    """(c) The radar altimeter and the laser, the magnetic heading, the VORTAC."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    (a, b), (c, d) = axes
    clearance = h["height"] - terrain.in_runway_axes(-h["distance"], h["lateral"])
    a.plot(km(h), h["radar_altitude"] - clearance, color="tab:purple", lw=1.2,
           label="radar altitude - (height - terrain)")
    a.axhline(-2.0, color="k", lw=0.7, ls=":", label="-2 m: the antenna below the body's origin")
    a.set_xlabel("distance to the threshold [km]")
    a.set_ylabel("[m]")
    a.set_title("Radar altitude minus the body's height above the terrain below it")
    a.text(0.02, 0.04, "off -2 m: the antenna 2 m ahead over sloping ground, the bank and the pitch",
           transform=a.transAxes, fontsize=8)
    a.legend(fontsize=9, loc="upper left")
    a.grid(alpha=0.3)
    reverse_distance(a)
    b.plot(km(h), h["radar_altitude"], color="tab:purple", lw=1.2, label="radar altitude (vertical)")
    b.plot(km(h), h["laser_range"], color="tab:cyan", lw=1, ls="--", label="laser range (along body z)")
    b.set_ylabel("[m]")
    b2 = b.twinx()
    b2.plot(km(h), h["laser_range"] - h["radar_altitude"], color="tab:gray", lw=0.8, label="laser - radar")
    b2.set_ylabel("laser - radar [m]")
    lines = b.get_lines() + b2.get_lines()
    b.legend(lines, [l.get_label() for l in lines], fontsize=9, loc="upper right")
    b.set_xlabel("distance to the threshold [km]")
    b.set_title("Laser range along the body's z (the bank and the pitch tilt it)")
    b.grid(alpha=0.3)
    reverse_distance(b)
    t = h["time"]
    c.plot(t, h["yaw_deg"], color="tab:blue", label="true heading")
    c.plot(t, h["magnetic_heading_deg"], color="tab:red", label="magnetic heading")
    c.set_xlabel("time [s]")
    c.set_ylabel("heading [deg]")
    c.grid(alpha=0.3)
    c2 = c.twinx()
    c2.plot(t, h["declination_deg"], color="tab:green", lw=0.9, ls="--", label="declination (east +)")
    c2.set_ylabel("declination [deg]", color="tab:green")
    lines = c.get_lines() + c2.get_lines()
    c.legend(lines, [l.get_label() for l in lines], fontsize=9, loc="upper right")
    c.set_title(f"Magnetic heading = true - declination (WMM2025, {float(s['decimal_year']):.3f})")
    d.plot(t, h["radial_deg"], color="tab:blue", label="VORTAC radial")
    d.set_xlabel("time [s]")
    d.set_ylabel("radial [deg magnetic]", color="tab:blue")
    d.grid(alpha=0.3)
    d2 = d.twinx()
    d2.plot(t, h["dme"] / 1852.0, color="tab:orange", label="DME")
    d2.set_ylabel("DME [NM]", color="tab:orange")
    lines = d.get_lines() + d2.get_lines()
    d.legend(lines, [l.get_label() for l in lines], fontsize=9, loc="center right")
    d.set_title("The VORTAC 2 km north-west of the threshold")
    save(fig, out, written)


def rotation_321(yaw: np.ndarray, pitch: np.ndarray, roll: np.ndarray) -> np.ndarray:
    """R_parent_child = Rz(yaw) Ry(pitch) Rx(roll), stacked along the first axis [rad]."""
    cy, sy, cp, sp, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    return np.stack([np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
                     np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
                     np.stack([-sp, cp * sr, cp * cr], -1)], -2)


def sun_in_image(h) -> tuple[np.ndarray, np.ndarray]:
    """The sun's pixel in the nose camera (approach.world's mount: 8 deg down, then the camera's axes
    x right, y down, z forward; its distortion k1, k2), from the sun's elevation and azimuth."""
    el, az = np.radians(h["sun_elevation_deg"]), np.radians(h["sun_azimuth_deg"])
    sun_ned = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), -np.sin(el)], -1)
    zero = np.zeros_like(el)
    r_ned_body = rotation_321(np.radians(h["yaw_deg"]), np.radians(h["pitch_deg"]), np.radians(h["roll_deg"]))
    r_body_mount = rotation_321(zero, zero + math.radians(-8.0), zero)
    r_mount_camera = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    r_ned_camera = r_ned_body @ r_body_mount @ r_mount_camera
    c = np.einsum("nji,nj->ni", r_ned_camera, sun_ned)
    x, y = c[:, 0] / c[:, 2], c[:, 1] / c[:, 2]
    r2 = x * x + y * y
    radial = 1 - 0.08 * r2 + 0.012 * r2 * r2
    return FOCAL * x * radial + IMAGE_SIZE[0] / 2, FOCAL * y * radial + IMAGE_SIZE[1] / 2


def draw_outlines(ax, h, distances, colors, sun: tuple[np.ndarray, np.ndarray] | None) -> None:
    """The runway's outline (its four corners) and the threshold at each distance."""
    d = h["distance"]
    for distance, color in zip(distances, colors):
        k = int(np.argmin(np.abs(d - distance)))
        u = [h[f"corner{n}_u"][k] for n in (0, 1, 2, 3, 0)]
        v = [h[f"corner{n}_v"][k] for n in (0, 1, 2, 3, 0)]
        ax.fill(u, v, color=color, alpha=0.25, lw=0)
        ax.plot(u, v, color=color, lw=1.2,
                label=f"{d[k] / 1000.0:.2f} km ({int(h['corners_in_view'][k])}/4 corners in view)")
        ax.plot(h["threshold_u"][k], h["threshold_v"][k], "o", color=color, ms=3)
        if sun is not None:
            ax.plot(sun[0][k], sun[1][k], "*", color=color, ms=11, mec="tab:orange")


def plot_camera(h, s, out: Path, written: list[Path]) -> None:
    """(d) The runway's outline in the nose camera's image, the sun in it, and the glare angle."""
    fig, (a, z, b) = plt.subplots(1, 3, figsize=(17, 5.6), gridspec_kw={"width_ratios": (1.35, 1, 1.05)})
    width, height = IMAGE_SIZE
    d = h["distance"]
    distances = [x for x in OUTLINE_DISTANCES if d.min() <= x <= d.max()]
    colors = plt.cm.viridis(np.linspace(0.0, 0.9, len(distances)))
    sun = sun_in_image(h)
    a.add_patch(plt.Rectangle((-0.5, -0.5), width, height, fill=False, color="k", lw=1))
    draw_outlines(a, h, distances, colors, sun)
    view = h["threshold_in_view"] == 1
    a.plot(h["threshold_u"][view], h["threshold_v"][view], color="tab:red", lw=0.6, ls=":",
           label="the threshold's path (in view)")
    a.plot([], [], "*", color="w", mec="tab:orange", ms=11, label="the sun (from its direction)")
    a.set_xlim(-40, width + 40)
    a.set_ylim(height + 40, -40)  # v down
    a.set_aspect("equal")
    a.set_xlabel("u [px] (right)")
    a.set_ylabel("v [px] (down)")
    a.set_title("Nose camera (1280 x 960, 8 deg down): the runway, the sun")
    a.legend(fontsize=7.5, loc="lower left")
    a.grid(alpha=0.2)
    draw_outlines(z, h, distances, colors, None)
    far = [k for k, x in enumerate(distances) if x >= 1000.0]
    us = np.concatenate([[h[f"corner{n}_u"][int(np.argmin(np.abs(d - distances[k])))] for n in range(4)]
                         for k in far]) if far else np.array([600.0, 680.0])
    vs = np.concatenate([[h[f"corner{n}_v"][int(np.argmin(np.abs(d - distances[k])))] for n in range(4)]
                         for k in far]) if far else np.array([380.0, 440.0])
    mid_u, mid_v = 0.5 * (us.min() + us.max()), 0.5 * (vs.min() + vs.max())
    half = 0.6 * max(us.max() - us.min(), vs.max() - vs.min(), 20.0)
    z.set_xlim(mid_u - half, mid_u + half)
    z.set_ylim(mid_v + half, mid_v - half)
    z.set_aspect("equal")
    z.set_xlabel("u [px]")
    z.set_ylabel("v [px]")
    z.set_title("The same, zoomed on the far outlines")
    z.grid(alpha=0.2)
    t = h["time"]
    b.plot(t, h["glare_deg"], color="tab:orange", label="sun from the camera's axis (glare)")
    half_h = math.degrees(math.atan((width / 2) / FOCAL))
    half_v = math.degrees(math.atan((height / 2) / FOCAL))
    b.axhline(half_v, color="k", lw=0.7, ls="--", label=f"half the vertical field of view ({half_v:.1f} deg)")
    b.axhline(half_h, color="k", lw=0.7, ls=":", label=f"half the horizontal field ({half_h:.1f} deg)")
    b.set_xlabel("time [s]")
    b.set_ylabel("angle [deg]")
    b.set_ylim(0, max(35.0, float(h["glare_deg"].max()) + 3))
    b.grid(alpha=0.3)
    b2 = b.twinx()
    b2.plot(t, h["sun_elevation_deg"], color="tab:red", lw=0.8, ls="-.", label="sun elevation")
    b2.set_ylabel("sun elevation [deg]", color="tab:red")
    lines = b.get_lines() + b2.get_lines()
    b.legend(lines, [l.get_label() for l in lines], fontsize=8, loc="lower right")
    b.set_title(f"Glare: minimum {float(s['glare_min_deg']):.1f} deg; sun at azimuth "
                f"{float(s['sun_azimuth_deg']):.0f} deg")
    save(fig, out, written)


def main(argv: list[str]) -> int:
    """The command line (module docstring); 0 when every file was written."""
    parser = argparse.ArgumentParser(description="Plots of an approach_sim run.")
    parser.add_argument("results", nargs="?", default="build/approach-sim", help="the results directory")
    parser.add_argument("--terrain", default=str(HERE / "approach.terrain"), help="the terrain grid file")
    args = parser.parse_args(argv)
    results = Path(args.results)
    try:
        h = read_history(results / "history.csv")
        s = read_summary(results / "summary.txt")
        terrain = Terrain(Path(args.terrain))
    except (OSError, ValueError, KeyError, IndexError, StopIteration) as e:
        print(f"plot_approach.py: error: {e}", file=sys.stderr)
        return 1
    written: list[Path] = []
    plot_profile(h, s, terrain, results / "approach_profile.png", written)
    plot_ils(h, s, results / "approach_ils.png", written)
    plot_sensors(h, s, terrain, results / "approach_sensors.png", written)
    plot_camera(h, s, results / "approach_camera.png", written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
