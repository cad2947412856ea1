#!/usr/bin/python3
"""Plots of a refueling_sim run: reads history.csv, circulation.csv and summary.txt from a results
directory and writes PNG figures into it (matplotlib, Agg backend), plus the pose and twist trees of
the world through `worldc graph`.

Usage: plot_refueling.py [RESULTS_DIR] [--world FILE.world] [--no-graph]
RESULTS_DIR defaults to build/refueling-sim. Prints the files it wrote; exit 1 if the results cannot
be read or a figure cannot be written.
"""
from __future__ import annotations

import argparse
import csv
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
WORLDC = HERE.parent / "worldc"
AXES = "xyz"


def read_history(path: Path) -> dict[str, np.ndarray]:
    """The columns of history.csv as float arrays, by name."""
    with path.open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(v) for v in row] for row in reader if row]
    if not rows:
        raise ValueError(f"{path}: no rows")
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(header)}


def read_circulation(path: Path) -> dict[str, dict[str, np.ndarray]]:
    """The snapshots of circulation.csv: label -> column -> array (in strip order)."""
    snapshots: dict[str, dict[str, list[float]]] = {}
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            columns = snapshots.setdefault(row["snapshot"], {})
            for key, value in row.items():
                if key != "snapshot":
                    columns.setdefault(key, []).append(float(value))
    return {label: {k: np.array(v) for k, v in cols.items()} for label, cols in snapshots.items()}


def read_summary(path: Path) -> dict[str, float]:
    """summary.txt as key -> number."""
    summary: dict[str, float] = {}
    for line in path.read_text().splitlines():
        if "=" in line and not line.lstrip().startswith("#"):
            key, value = line.split("=", 1)
            summary[key.strip()] = float(value)
    return summary


def mark_events(ax, h: dict[str, np.ndarray], summary: dict[str, float]) -> None:
    """Shades the closing phases and marks the contact on a time axis."""
    t, phase = h["time"], h["phase"]
    closing = phase == 1
    edges = np.flatnonzero(np.diff(closing.astype(int)))
    starts = list(t[edges[closing[edges + 1]] + 1]) if edges.size else []
    ends = list(t[edges[~closing[edges + 1]] + 1]) if edges.size else []
    if closing[0]:
        starts.insert(0, t[0])
    if len(ends) < len(starts):
        ends.append(t[-1])
    for i, (a, b) in enumerate(zip(starts, ends)):
        ax.axvspan(a, b, color="tab:green", alpha=0.08, label="closing" if i == 0 else None)
    if summary.get("contact_reached", 0) == 1:
        ax.axvline(summary["contact_time"], color="k", lw=0.8, ls=":", label="contact")


def save(fig, out: Path, written: list[Path]) -> None:
    """Writes the figure to out and records it."""
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


def plot_relative_position(h, summary, out: Path, written: list[Path]) -> None:
    """The probe tip relative to the drogue and the aim point, and the distance, against time."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for k, c in zip(AXES, ("tab:blue", "tab:orange", "tab:red")):
        a.plot(h["time"], h["rel_" + k], color=c, label=f"{k} (drogue axes)")
    a.plot(h["time"], h["aim_x"], color="tab:blue", lw=0.8, ls="--", label="aim point x")
    a.set_ylabel("probe tip - drogue [m]")
    a.set_title("Probe tip relative to the drogue")
    mark_events(a, h, summary)
    a.legend(loc="lower right", fontsize=8)
    a.grid(alpha=0.3)
    b.semilogy(h["time"], np.maximum(h["distance"], 1e-3), color="k", label="|probe tip - drogue|")
    b.axhline(summary["contact_tolerance"], color="tab:green", ls="--", label="contact tolerance")
    mark_events(b, h, summary)
    b.set_xlabel("time [s]")
    b.set_ylabel("distance [m]")
    b.legend(fontsize=8)
    b.grid(alpha=0.3, which="both")
    save(fig, out, written)


def plot_trajectory(h, summary, out: Path, written: list[Path]) -> None:
    """The probe tip's path relative to the drogue, from above and from the side."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.5))
    tol = summary["contact_tolerance"]
    for ax, k, name in ((a, "y", "right"), (b, "z", "down")):
        ax.plot(h["rel_x"], h["rel_" + k], color="tab:blue", lw=1)
        ax.plot(h["rel_x"][0], h["rel_" + k][0], "o", color="tab:blue", label="start")
        ax.plot(h["rel_x"][-1], h["rel_" + k][-1], "s", color="tab:red", label="end")
        ax.add_patch(plt.Circle((0, 0), tol, fill=False, color="tab:green", label="contact tolerance"))
        ax.plot(0, 0, "+", color="k", ms=12, label="drogue")
        ax.set_xlabel("x, forward [m]")
        ax.set_ylabel(f"{k}, {name} [m]")
        ax.grid(alpha=0.3)
    b.invert_yaxis()
    a.set_title("Top view (drogue axes)")
    b.set_title("Side view (drogue axes, z down)")
    a.legend(fontsize=8)
    save(fig, out, written)


def plot_winds(h, summary, out: Path, written: list[Path]) -> None:
    """The winds at the probe tip and at the drogue, and the mean wind over the lifting line."""
    fig, axes = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True)
    colors = ("tab:blue", "tab:orange", "tab:red")
    for k, c in zip(AXES, colors):
        axes[0].plot(h["time"], h["probe_wind_" + k], color=c, label=k)
        axes[1].plot(h["time"], h["drogue_wind_" + k], color=c, label=f"{k}, all fields")
        axes[1].plot(h["time"], h["drogue_wake_" + k], color=c, ls="--", lw=0.8, label=f"{k}, tanker wake")
        axes[2].plot(h["time"], h["mean_wind_" + k], color=c, label=k)
    axes[0].set_title("Wind at the probe tip (ProbeTip axes = receiver body axes)")
    axes[1].set_title("Wind at the drogue (tanker body axes)")
    axes[2].set_title("Mean wind over the receiver's lifting line (receiver body axes)")
    for ax in axes:
        ax.set_ylabel("[m/s]")
        mark_events(ax, h, summary)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=3, loc="upper left")
    axes[-1].set_xlabel("time [s]")
    save(fig, out, written)


def plot_drogue(h, summary, out: Path, written: list[Path]) -> None:
    """The drogue's displacement from its still-air position, and its equilibrium."""
    fig, ax = plt.subplots(figsize=(9, 4.5))
    colors = ("tab:blue", "tab:orange", "tab:red")
    for k, c in zip(AXES, colors):
        ax.plot(h["time"], h["drogue_" + k] - summary["drogue_still_air_" + k], color=c, label=f"{k}")
        ax.plot(h["time"], h["drogue_eq_" + k] - summary["drogue_still_air_" + k], color=c, ls=":", lw=0.8,
                label=f"{k}, equilibrium")
    ax.set_title("Drogue displacement from its still-air position (hose exit axes)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[m]")
    mark_events(ax, h, summary)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=4)
    save(fig, out, written)


def plot_delta_wrench(h, summary, out: Path, written: list[Path]) -> None:
    """The delta force and moment of the lifting line, and the baseline force of the mean wind."""
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True)
    colors = ("tab:blue", "tab:orange", "tab:red")
    for k, col in zip(AXES, colors):
        a.plot(h["time"], h["delta_f" + k], color=col, label=f"F{k}")
        b.plot(h["time"], h["delta_m" + k] / 1000.0, color=col, label=f"M{k}")
        c.plot(h["time"], h["baseline_f" + k] / 1000.0, color=col, label=f"F{k}")
    a.set_title("Delta force of the inhomogeneous flow (full minus mean flow, receiver body axes)")
    a.set_ylabel("[N]")
    b.set_title("Delta moment about the receiver's reference point (roll, pitch, yaw)")
    b.set_ylabel("[kN m]")
    c.set_title("Baseline force of the mean wind (receiver body axes)")
    c.set_ylabel("[kN]")
    for ax in (a, b, c):
        mark_events(ax, h, summary)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=3, loc="upper left")
    c.set_xlabel("time [s]")
    save(fig, out, written)


def plot_circulation(snapshots, out: Path, written: list[Path]) -> None:
    """The wing's spanwise circulation and effective angle of attack at each snapshot."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for label, s in snapshots.items():
        name = f"{label.replace('_', ' ')}, t = {s['time'][0]:.2f} s"
        a.plot(s["station_y"], s["circulation"], marker=".", label=name)
        b.plot(s["station_y"], s["alpha_deg"], marker=".", label=name)
    a.set_title("Spanwise circulation of the receiver's wing")
    a.set_ylabel("circulation [m^2/s]")
    b.set_title("Effective angle of attack")
    b.set_ylabel("alpha [deg]")
    b.set_xlabel("span station y (right) [m]")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, written)


def draw_trees(world: Path, results: Path, written: list[Path]) -> None:
    """The pose and twist trees through `worldc graph`: PNG if worldc writes it, else through the .dot
    and Graphviz, else SVG."""
    png = results / "frame_trees.png"
    done = subprocess.run([str(WORLDC), "graph", str(world), "-o", str(png)], capture_output=True, text=True)
    if done.returncode == 0 and png.is_file():
        written.append(png)
        return
    dot = results / "frame_trees.dot"
    done = subprocess.run([str(WORLDC), "graph", str(world), "-o", str(dot)], capture_output=True, text=True)
    if done.returncode == 0:
        converted = subprocess.run(["dot", "-Tpng", str(dot), "-o", str(png)], capture_output=True, text=True)
        if converted.returncode == 0 and png.is_file():
            written.append(png)
            return
    svg = results / "frame_trees.svg"
    done = subprocess.run([str(WORLDC), "graph", str(world), "-o", str(svg)], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError("worldc graph failed: " + done.stderr.strip())
    written.append(svg)


def main(argv: list[str]) -> int:
    """The command line (module docstring); 0 when every file was written."""
    parser = argparse.ArgumentParser(description="Plots of a refueling_sim run.")
    parser.add_argument("results", nargs="?", default="build/refueling-sim", help="the results directory")
    parser.add_argument("--world", default=str(HERE / "refueling.world"), help="the world of the tree pictures")
    parser.add_argument("--no-graph", action="store_true", help="leave out the pose and twist trees")
    args = parser.parse_args(argv)
    results = Path(args.results)
    try:
        h = read_history(results / "history.csv")
        snapshots = read_circulation(results / "circulation.csv")
        summary = read_summary(results / "summary.txt")
    except (OSError, ValueError, KeyError, StopIteration) as e:
        print(f"plot_refueling: cannot read the results in {results}: {e}", file=sys.stderr)
        return 1
    written: list[Path] = []
    try:
        plot_relative_position(h, summary, results / "relative_position.png", written)
        plot_trajectory(h, summary, results / "trajectory.png", written)
        plot_winds(h, summary, results / "winds.png", written)
        plot_drogue(h, summary, results / "drogue.png", written)
        plot_delta_wrench(h, summary, results / "delta_wrench.png", written)
        plot_circulation(snapshots, results / "circulation.png", written)
        if not args.no_graph:
            draw_trees(Path(args.world), results, written)
    except (OSError, RuntimeError, KeyError) as e:
        print(f"plot_refueling: {e}", file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
