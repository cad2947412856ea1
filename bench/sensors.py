#!/usr/bin/python3
"""docs/performance.md's section on the sensors (issue 17), from the Google Benchmark results that
bench/run.sh writes: sensor_queries.json (bench/sensor_queries_bench.cpp: each sensor query of the
generated approach world on a synchronized View, and the step) and, when present, sensor_CLASS.json
(bench/sensor_CLASS_bench.cpp: the runtime classes' methods, CLASS = camera, magnetic, sun, navaid,
terrain).

    bench/sensors.py RESULTS     writes RESULTS/sections/5-sensors.md (bench/report.py includes it)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import sections

# The approach world's sensor queries (examples/approach.world), in its order: what each computes, and
# the runtime call the generated View function makes (generated/approach/approach.cpp).
QUERIES = (
    ("localizer", "ILS localizer deviation of the aircraft", "`Station::localizer_deviation`"),
    ("glide_slope", "ILS glide-slope deviation", "`Station::glide_slope_deviation`"),
    ("radial", "VORTAC radial (magnetic bearing from the station)", "`Station::radial`"),
    ("dme", "VORTAC slant range", "`Station::slant_range`"),
    ("radar_altitude", "height of the radar antenna above the terrain grid", "`Terrain::height_above`"),
    ("laser_range", "range along the body's down axis to the terrain grid (ray march, bisection)",
     "`Terrain::range`"),
    ("field", "magnetic field at the aircraft in its NED axes (WMM2025)", "`MagneticModel::at`, a rotation"),
    ("field_in_body", "the same field in body axes (a magnetometer)", "`MagneticModel::at`, a rotation"),
    ("threshold_image", "image of the runway threshold in the nose camera", "`Camera::image`"),
    ("end_image", "image of the runway's far end", "`Camera::image`"),
    ("runway_image", "image of the runway's 4 corners, given at the call (`at points`)",
     "4 domain checks of 3 coordinates, 4 `Camera::image`"),
    ("sun", "direction, elevation and azimuth of the sun at the aircraft, NED axes", "`Sun::seen_from`"),
    ("glare", "angle between the sun and the camera's boresight", "`Sun::seen_from`, `boresight_angle`"),
)

# The runtime classes' benchmarks (run names as bench/sensor_CLASS_bench.cpp gives them).
METHODS = {
    "camera": (
        ("camera/image", "`Camera::image`, a point in front (most in view)"),
        ("camera/image_behind", "`Camera::image`, a point behind"),
        ("camera/set", "`Camera::set`, the intrinsics"),
        ("camera/set_distortion/1", "`Camera::set_distortion`, a lens that folds back (bisection)"),
        ("camera/set_distortion/0", "`Camera::set_distortion`, a lens that never folds back"),
    ),
    "magnetic": (
        ("BM_MagneticSetDate", "`MagneticModel::set_date` (the coefficients at a date: each reset)"),
        ("BM_MagneticAtEcef", "`MagneticModel::at`, an ECEF point"),
        ("BM_MagneticAtGeodetic", "`MagneticModel::at_geodetic`"),
    ),
    "sun": (
        ("sun/set_time", "`Sun::set_time` (the Almanac's formulas: each step when `utc` is an input)"),
        ("sun/position", "`Sun::position`"),
        ("sun/seen_from", "`Sun::seen_from`, an ECEF point (its geodetic position and NED frame)"),
        ("sun/seen_from_ned", "`Sun::seen_from` with the point's NED frame given"),
    ),
    "navaid": (
        ("navaid/radial", "`Station::radial` (VOR, TACAN)"),
        ("navaid/azimuth", "`Station::azimuth`"),
        ("navaid/slant_range", "`Station::slant_range` (DME)"),
        ("navaid/localizer", "`Station::localizer_deviation`"),
        ("navaid/glide_slope", "`Station::glide_slope_deviation`"),
    ),
    "terrain": (),
}


def _medians(path: Path) -> tuple[dict[str, dict], dict, int]:
    """{run_name: median aggregate}, the context, and the number of repetitions."""
    data = json.loads(path.read_text())
    runs = {b["run_name"]: b for b in data["benchmarks"] if b.get("aggregate_name") == "median"}
    cvs = {b["run_name"]: b["cpu_time"] for b in data["benchmarks"] if b.get("aggregate_name") == "cv"}
    for name, cv in cvs.items():
        runs[name] = dict(runs[name], cv=cv)
    reps = max((b.get("repetitions", 1) for b in data["benchmarks"]), default=1)
    return runs, data["context"], reps


def _cell(v: float) -> str:
    return f"{v:,.0f}" if v >= 100 else f"{v:.1f}"


def section(results: Path) -> str:
    """The Markdown of the section."""
    queries, context, reps = _medians(results / "sensor_queries.json")
    load = context.get("load_avg", [None])[0]
    cores = context.get("num_cpus", 0)
    load_text = ""
    if load is not None:
        load_text = f" (load {load:.2f} on {cores} cores when it started"
        load_text += ": other jobs shared the machine; the CV column is the spread over the repetitions)" \
            if cores and load >= 0.5 * cores else ")"
    q = {name[len("sensor_query/"):]: b for name, b in queries.items() if name.startswith("sensor_query/")}
    allocs = max((b.get("allocs_per_call", 0.0) for b in q.values()), default=0.0)
    states = context.get("sensor_states", "?")
    lines = ["## Sensors (issue 17)", "",
             "`bench/sensor_queries_bench.cpp` (in `bench/run.sh`): each sensor query of the approach world "
             "(`examples/approach.world` and its terrain grid, compiled by `worldc_add_world` as a user would), "
             f"called on synchronized Views: {states} Worlds, each synchronized once, outside the timed loop, to "
             "one state of a periodic table along the final approach to runway 22 (2.5 to 7.5 km out, on and "
             "around the 3 deg glide path, in a gentle S-turn, the afternoon sun ahead); an iteration queries the "
             "next one. Release -O2, CPU time, the median of "
             f"{reps} repetitions{load_text}.", "",
             "| query | what it computes | runtime call | ns per call | CV |",
             "| :--- | :--- | :--- | ---: | ---: |"]
    for name, what, call in QUERIES:
        b = q.get(name)
        if b is None:
            continue
        lines.append(f"| `{name}` | {what} | {call} | {_cell(sections.ns(b))} | {100 * b.get('cv', 0.0):.1f}% |")
    step = q.get("step")
    if step:
        lines.append(f"| step | `World::synchronize`: the inputs' checks, the frames' updates and compositions, "
                     f"`Sun::set_time` | | {_cell(sections.ns(step))} | {100 * step.get('cv', 0.0):.1f}% |")
    lines += ["", (f"No call allocates (the `allocs_per_call` counters: at most {allocs:g}" if allocs == 0 else
                   f"**Some calls allocate** (the `allocs_per_call` counters: up to {allocs:g}") +
              "; the executable also checks every query of every state, finite values and no allocation, "
              "before timing)."]
    notes = []
    if "radial" in q and "dme" in q:
        ratio = sections.ns(q["radial"]) / sections.ns(q["dme"])
        notes.append(f"`radial` ({_cell(sections.ns(q['radial']))} ns) costs {ratio:.0f} times `dme` "
                     f"({_cell(sections.ns(q['dme']))} ns): `Station::radial` takes the station's and the aircraft's "
                     "ECEF positions and finds the station's NED frame from its geodetic coordinates at each call. "
                     "Here the station's frame `VortacSite` is that NED frame (`orientation ned`, fixed), and the "
                     "View already holds the aircraft's position in its axes (for `dme`): the radial would be the "
                     "atan2 of its east and north components less the variation.")
    if "field" in q and "field_in_body" in q:
        notes.append(f"The two magnetic queries each evaluate the degree-12 model at the same point "
                     f"({_cell(sections.ns(q['field']))} and {_cell(sections.ns(q['field_in_body']))} ns): a world that asks "
                     "for both pays for the model twice per step.")
    if "sun" in q and "glare" in q:
        text = (f"`glare` costs as much as `sun` ({_cell(sections.ns(q['glare']))} against {_cell(sections.ns(q['sun']))} ns): "
                "both call `Sun::seen_from` of the point alone, which converts it to geodetic coordinates for "
                "an elevation and an azimuth; `glare` uses only the direction, and `sun`'s point is the origin "
                "of `CarriedNED`, whose NED frame the View holds.")
        sun_path = results / "sensor_sun.json"
        if sun_path.exists():
            sun_runs, _, _ = _medians(sun_path)
            if "sun/seen_from" in sun_runs and "sun/seen_from_ned" in sun_runs:
                text += (f" With that frame given, `seen_from(p, R_ecef_ned)` costs "
                         f"{_cell(sections.ns(sun_runs['sun/seen_from_ned']))} ns against "
                         f"{_cell(sections.ns(sun_runs['sun/seen_from']))} (the runtime's benchmark below).")
        notes.append(text)
    if "runway_image" in q and "threshold_image" in q:
        per_point = sections.ns(q["runway_image"]) / 4
        notes.append(f"`runway_image` costs {_cell(per_point)} ns per point against {_cell(sections.ns(q['threshold_image']))} "
                     "ns for a point the world declares: each point given at the call is checked against its "
                     "domain (three `check_within` calls, in a loop before the projections) and rotated into the "
                     "camera's axes.")
    if "laser_range" in q and "radar_altitude" in q:
        notes.append(f"`laser_range` marches along the ray over the grid ({_cell(sections.ns(q['laser_range']))} ns, the "
                     f"mean over the table's {states} states), where `radar_altitude` reads one bilinear height "
                     f"({_cell(sections.ns(q['radar_altitude']))} ns).")
    sun_path = results / "sensor_sun.json"
    if step and sun_path.exists():
        sun_runs, _, _ = _medians(sun_path)
        if "sun/set_time" in sun_runs:
            notes.append(f"Of the step's {_cell(sections.ns(step))} ns, `Sun::set_time` takes about "
                         f"{_cell(sections.ns(sun_runs['sun/set_time']))} (the runtime's benchmark below): `utc` is an "
                         "input, so the sun is recomputed at every step; the magnetic model's coefficients "
                         "(`set_date`) are computed at each reset, its `decimal_year` being a parameter.")
    for note in notes:
        lines += ["", note]
    lines += ["", "Reproduce: `cmake --build build/bench --target sensor_queries_bench` (configured as "
              "`bench/run.sh` does), then `build/bench/bench/sensor_queries_bench` (add "
              "`--benchmark_repetitions=11` for these medians; `bench/run.sh` runs 5); "
              "`/usr/bin/python3 bench/sensors.py build/bench/results` writes this section from the JSON."]
    rows = []
    for cls, methods in METHODS.items():
        path = results / f"sensor_{cls}.json"
        if not path.exists():
            continue
        runs, _, _ = _medians(path)
        known = {name for name, _ in methods}
        for name, what in methods:
            if name in runs:
                rows.append(f"| {what} | {_cell(sections.ns(runs[name]))} |")
        for name in sorted(set(runs) - known):
            rows.append(f"| `{name}` | {_cell(sections.ns(runs[name]))} |")
    if rows:
        lines += ["", "**The runtime classes' methods** (`bench/sensor_CLASS_bench.cpp`, each on its own case: "
                  "docs/sensor-camera.md, sensor-magnetic.md, sensor-sun.md and sensor-navaid.md describe them), "
                  "the same flags and repetitions:", "",
                  "| method | ns per call |", "| :--- | ---: |"] + rows
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(sections.main(sys.argv, "5-sensors.md", section, __doc__))
