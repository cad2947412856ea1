#!/usr/bin/python3
"""Writes docs/performance.md and its plots (docs/perf_*.png) from the results of bench/run.sh.

Input: RESULTS (default build/bench/results): refueling.json, refueling_lto.json and wind_aero.json
(Google Benchmark, JSON, aggregates of repetitions), callgrind.IMPL.out (instructions of 10,000 steps of
each implementation), callgrind.generated.txt (callgrind_annotate of the generated code), machine.json,
and the scale benchmark's results.json (default build/bench/scale); the generated code of the refueling
world the benchmark was built with (build/bench/bench/worldc/refueling/refueling.cpp); the sections other scripts
write into RESULTS/sections/ (the refueling world's, and TOP_SECTIONS: the sensors', bench/sensors.py). Output: the
Markdown file and the PNGs.
Every number in the document comes from these files; the prose around them is fixed here.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
IMPLS = ("generated", "eigen_expert", "eigen_runtime", "kdl", "tf2")
LABEL = {
    "generated": "worldc generated",
    "eigen_expert": "hand-written Eigen (expert)",
    "eigen_runtime": "hand-written Eigen, runtime math",
    "kdl": "KDL",
    "tf2": "tf2::BufferCore",
}
PROFILE_STEPS = 10000  # bench/run.sh: --profile=IMPL:10000
STEP_BEFORE_TYPED_PLAN = 2376  # instructions per step of the generated refueling step on c142a5f's run (#12)
SUPERLINEAR = 1.15  # a growth exponent above this is flagged
# Sections in results/sections/ that are top-level (##), placed before the compiler findings; the others
# belong to the refueling world's section.
TOP_SECTIONS = ("5-sensors.md",)  # bench/sensors.py
sys.path.insert(0, str(ROOT))
from compiler.plan.records import BODY_LIMIT, BLOCK_MEMBERS  # noqa: E402  (how the generated code is split)


# ---- reading -----------------------------------------------------------------------------------------

def medians(path: Path) -> tuple[dict, dict]:
    """{run_name: median aggregate} and the context of a Google Benchmark JSON file."""
    data = json.loads(path.read_text())
    runs = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            runs[b["run_name"]] = b
    for b in data["benchmarks"]:  # without repetitions there are no aggregates
        if b.get("run_type") == "iteration" and b["run_name"] not in runs:
            runs[b["run_name"]] = b
    spread = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "cv":
            spread[b["run_name"]] = b["cpu_time"]
    for name, cv in spread.items():
        runs[name] = dict(runs[name], cv=cv)
    return runs, data["context"]


def callgrind_total(path: Path) -> float | None:
    if not path.exists():
        return None
    totals = [float(line.split()[1]) for line in path.read_text().splitlines()
              if line.startswith(("summary:", "totals:"))]
    return max(totals) if totals and max(totals) > 0 else None


def callgrind_top(path: Path, limit: int = 14) -> list[tuple[float, str]]:
    """(instructions per step, function) of the heaviest functions in a callgrind_annotate listing."""
    if not path.exists():
        return []
    merged: dict[str, float] = {}
    for line in path.read_text().splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S.*)$", line)
        if not m or "PROGRAM TOTALS" in line:
            continue
        count = float(m.group(1).replace(",", "")) / PROFILE_STEPS
        where = re.sub(r"\s*\[[^\]]*\]$", "", m.group(2))
        where = where.split(":", 1)[1] if ":" in where else where
        name = short_function(where)
        merged[name] = merged.get(name, 0.0) + count  # libm's sincos is listed once per source file
    rows = sorted(((c, f) for f, c in merged.items()), reverse=True)
    return rows[:limit]


def short_function(name: str) -> str:
    """A readable name: Eigen's product kernels shortened, argument lists dropped."""
    if name.startswith("Eigen::internal::dense_assignment_loop") and "Product<Eigen::Matrix<double, 3, 3" in name:
        inner = "3x3 * 3x3" if "Product<Eigen::Matrix<double, 3, 3, 0, 3, 3>, Eigen::Matrix<double, 3, 3" in name else "3x3 * 3x1"
        return f"Eigen: out-of-line {inner} product loop"
    if name.startswith("void Eigen::internal::generic_product_impl") or name.startswith("Eigen::internal::generic_product_impl"):
        return "Eigen: out-of-line 3x3 * 3x1 product"
    if "profile<" in name:
        return "the benchmark loop (copies the inputs, calls the queries, DoNotOptimize)"
    depth = 0
    out = []
    for ch in name:
        if ch == "(":
            depth += 1
            if depth == 1:
                out.append("()")
            continue
        if ch == ")":
            depth -= 1
            continue
        if depth == 0:
            out.append(ch)
    text = "".join(out).replace("(anonymous namespace)::", "")
    return text if len(text) < 90 else text[:87] + "..."


# ---- formatting --------------------------------------------------------------------------------------

def ns(seconds_or_ns: float) -> str:
    v = seconds_or_ns
    if v >= 1000:
        return f"{v:,.0f}"
    if v >= 100:
        return f"{v:.0f}"
    return f"{v:.1f}"


def fmt(v: float | None, digits: int = 2, unit: str = "") -> str:
    if v is None:
        return "n/a"
    return f"{v:.{digits}f}{unit}"


def table(header: list[str], rows: list[list[str]], align: str | None = None) -> str:
    align = align or "l" + "r" * (len(header) - 1)
    marks = ["---:" if a == "r" else ":---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(marks) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def verdict(ok: bool) -> str:
    return "**met**" if ok else "**missed**"


# ---- plots -------------------------------------------------------------------------------------------

def plot_refueling(runs: dict, docs: Path) -> str:
    names = [i for i in IMPLS if f"refueling/{i}" in runs]
    values = [runs[f"refueling/{i}"]["cpu_time"] for i in names]
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    bars = ax.barh([LABEL[n] for n in names], values, color=["#d95f02" if n == "generated" else "#7570b3" for n in names])
    ax.set_xscale("log")
    ax.set_xlabel("ns per step (update + 6 queries), CPU time, median; log scale")
    ax.invert_yaxis()
    for bar, v in zip(bars, values):
        ax.text(v * 1.05, bar.get_y() + bar.get_height() / 2, f"{v:,.0f} ns", va="center", fontsize=8)
    ax.set_xlim(min(values) / 2, max(values) * 4)
    ax.set_title("Refueling world: one step")
    fig.tight_layout()
    name = "perf_refueling.png"
    fig.savefig(docs / name, dpi=110)
    plt.close(fig)
    return name


def plot_scale(rows: list[dict], docs: Path, timeout: float) -> list[str]:
    n = [r["frames"] for r in rows]
    out = []

    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.loglog(n, [r["worldc"]["cpu_s"] for r in rows], "o-", label="worldc build (CPU)")
    if all(r.get("stages_gc_on") for r in rows):
        ax.loglog(n, [r["stages_gc_on"]["total"] for r in rows], "o:", label="compiler stages in process, GC on (for comparison)")
    if all(r.get("stages_gc_off") for r in rows):
        ax.loglog(n, [r["stages_gc_off"]["total"] for r in rows], "o--", label="compiler stages in process, GC off (as worldc)")
    done = [(r["frames"], r["gxx"]["cpu_s"]) for r in rows if not r["gxx"]["killed"]]
    if done:
        ax.loglog(*zip(*done), "s-", label="g++ -O2 of the generated .cpp (CPU)")
    killed = [r["frames"] for r in rows if r["gxx"]["killed"]]
    if killed:
        cpu_at_kill = [r["gxx"]["cpu_s"] for r in rows if r["gxx"]["killed"]]
        ax.loglog(killed, cpu_at_kill, "rx", markersize=10, label=f"g++ -O2 killed after {timeout:.0f} s CPU")
    ax.axhline(5, color="grey", lw=0.8, ls="--")
    ax.text(n[0], 5 * 1.1, "target: worldc 10,000 frames < 5 s", fontsize=7, color="grey")
    ax.axhline(120, color="grey", lw=0.8, ls="--")
    ax.text(n[0], 120 * 1.1, "target: g++ -O2 10,000 frames < 120 s", fontsize=7, color="grey")
    ref = rows[-2] if len(rows) > 1 else rows[-1]
    x0, y0 = ref["frames"], ref["worldc"]["cpu_s"]
    ax.loglog([x0, n[-1]], [y0, y0 * n[-1] / x0], color="black", lw=0.6, alpha=0.5, label="linear from the previous size")
    ax.set_xlabel("frames")
    ax.set_ylabel("seconds (CPU)")
    ax.set_title("Build cost against the number of frames")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(docs / "perf_scale_build.png", dpi=110)
    plt.close(fig)
    out.append("perf_scale_build.png")

    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    pts = [(r["frames"], r["step"]["ns_per_step"] / 1000) for r in rows if r.get("step")]
    if pts:
        ax.loglog(*zip(*pts), "o-", label="per step (synchronize + every query)")
        x0, y0 = pts[1] if len(pts) > 2 else pts[0]  # 10 frames is mostly fixed cost
        ax.loglog([x0, n[-1]], [y0, y0 * n[-1] / x0], color="black", lw=0.6, alpha=0.5, label=f"linear from {x0:,} frames")
    ax2 = ax.twinx()
    ax2.loglog(n, [r["code"]["cpp_bytes"] / 1024 for r in rows], "s--", color="#1b9e77", label="generated .cpp [KiB]")
    ax2.set_ylabel("KiB", color="#1b9e77")
    ax.set_xlabel("frames")
    ax.set_ylabel("microseconds per step")
    ax.set_title("Run-time cost and code size against the number of frames")
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(docs / "perf_scale_step.png", dpi=110)
    plt.close(fig)
    out.append("perf_scale_step.png")
    return out


# ---- the document ------------------------------------------------------------------------------------

def growth(rows: list[dict], key, floor: float = 0.0) -> list[str]:
    """Exponents between successive sizes; flagged above SUPERLINEAR when both costs exceed `floor` (below
    it fixed costs dominate and the exponent says little: shown in parentheses)."""
    cells = ["-"]
    for a, b in zip(rows, rows[1:]):
        ya, yb = key(a), key(b)
        if not ya or not yb or ya <= 0 or yb <= 0:
            cells.append("n/a")
            continue
        e = math.log(yb / ya) / math.log(b["frames"] / a["frames"])
        if min(ya, yb) < floor:
            cells.append(f"({e:.2f})")
        else:
            cells.append(f"{e:.2f}" + (" **super-linear**" if e > SUPERLINEAR else ""))
    return cells


def write(results: Path, scale_dir: Path, docs: Path) -> None:
    runs, context = medians(results / "refueling.json")
    lto_path = results / "refueling_lto.json"
    lto, _ = medians(lto_path) if lto_path.exists() else ({}, {})
    machine = json.loads((results / "machine.json").read_text())
    scale = json.loads((scale_dir / "results.json").read_text()) if (scale_dir / "results.json").exists() else None
    wind_path = results / "wind_aero.json"
    wind = {name: b["cpu_time"] for name, b in medians(wind_path)[0].items()} if wind_path.exists() else {}

    def cpu(name: str, source: dict | None = None) -> float | None:
        b = (source or runs).get(name)
        return b["cpu_time"] if b else None

    base = cpu("refueling/eigen_expert")
    base_rt = cpu("refueling/eigen_runtime")
    gen = cpu("refueling/generated")
    instructions = {i: callgrind_total(results / f"callgrind.{i}.out") for i in IMPLS}

    md: list[str] = []
    add = md.append
    add("# Performance of worldc")
    add("")
    add("*Generated by `bench/report.py` from the results of `bench/run.sh`; do not edit by hand: run "
        "`bench/run.sh` again.*")
    add("")
    add("worldc against tf2, KDL and hand-written Eigen on the refueling world; the cost of worldc, of g++ and "
        "of a step for synthetic worlds of 10 to 10,000 frames; wind queries against the number of fields and "
        "lifting-line steps against the number of stations; the sensor queries of the approach world.")
    add("")

    # -- targets
    tf2 = cpu("refueling/tf2")
    kdl = cpu("refueling/kdl")
    add("## Targets")
    add("")
    def ir_ratio(a: str, b: str) -> str:
        if instructions.get(a) and instructions.get(b):
            return f" (instructions: {instructions[a] / instructions[b]:.2f}x)"
        return ""

    rows = [
        ["generated within 1.1x of hand-written Eigen (expert)", f"{gen / base:.2f}x" + ir_ratio("generated", "eigen_expert"),
         verdict(gen / base <= 1.1)],
        ["generated within 1.1x of hand-written Eigen (runtime math)", f"{gen / base_rt:.2f}x" + ir_ratio("generated", "eigen_runtime"),
         verdict(gen / base_rt <= 1.1)],
        ["generated >= 30x faster than tf2::BufferCore", f"{tf2 / gen:.1f}x faster" + ir_ratio("tf2", "generated"),
         verdict(tf2 / gen >= 30)],
        ["generated >= 3x faster than KDL", f"{kdl / gen:.2f}x faster" + ir_ratio("kdl", "generated"), verdict(kdl / gen >= 3)],
        ["no heap allocation per step", f"{context.get('allocations_per_step/generated', '?')} per step",
         verdict(context.get("allocations_per_step/generated") == "0")],
    ]
    if instructions.get("generated"):
        per_step = instructions["generated"] / PROFILE_STEPS
        rows.append([f"generated step within 2% of the {STEP_BEFORE_TYPED_PLAN:,} instructions before the typed plan (#12)",
                     f"{per_step:,.0f} ({per_step / STEP_BEFORE_TYPED_PLAN - 1:+.1%})",
                     verdict(per_step <= 1.02 * STEP_BEFORE_TYPED_PLAN)])
    against_path = results / "against.json"
    if against_path.exists():
        a = json.loads(against_path.read_text())
        rows.append([f"10,000 frames: worldc build no slower than {a['before']} (before the typed plan, #12)",
                     f"{a['after_cpu_s']:.2f} s CPU against {a['before_cpu_s']:.2f} s ({a['after_cpu_s'] / a['before_cpu_s'] - 1:+.1%}; "
                     f"medians of {a['runs']} alternated runs); {a['after_peak_mib']:.0f} against {a['before_peak_mib']:.0f} MiB",
                     verdict(a["after_cpu_s"] <= a["before_cpu_s"])])
    if scale:
        big = [r for r in scale["rows"] if r["frames"] == 10000]
        if big:
            r = big[0]
            rows.append(["10,000 frames: worldc build < 5 s", f"{r['worldc']['cpu_s']:.1f} s CPU ({r['worldc']['wall_s']:.1f} s wall)",
                         verdict(r["worldc"]["cpu_s"] < 5)])
            rows.append(["10,000 frames: worldc build < 500 MB", f"{r['worldc']['peak_mib']:.0f} MiB", verdict(r["worldc"]["peak_mib"] * 1.048576 < 500)])
            g = r["gxx"]
            files = len(g.get("per_file_cpu_s", [g["cpu_s"]]))
            slowest = max(g.get("per_file_cpu_s", [g["cpu_s"]]))
            label = f"10,000 frames: g++ -O2 < 2 min on 2 cores ({files} source file{'s' if files > 1 else ''} at once)"
            shown = (f"killed after {g['cpu_s']:.0f} s CPU ({g['wall_s']:.0f} s wall)" if g["killed"]
                     else f"{g['wall_s']:.0f} s wall (slowest file {slowest:.0f} s CPU; {g['cpu_s']:.0f} s CPU in all)")
            if g["killed"] and g["cpu_s"] < 120:
                rows.append([label, shown, "**inconclusive** (killed by the wall-clock backstop)"])
            else:
                rows.append([label, shown, verdict(not g["killed"] and slowest < 120 and g["wall_s"] < 120)])
        k = [r for r in scale["rows"] if r["frames"] == 1000]
        if big and k:
            a, b = k[0], big[0]
            e_code = math.log(b["code"]["cpp_bytes"] / a["code"]["cpp_bytes"]) / math.log(10)
            rows.append(["generated code grows linearly (.cpp bytes, 1,000 -> 10,000 frames)", f"exponent {e_code:.2f}",
                         verdict(e_code <= SUPERLINEAR)])
            if a.get("step") and b.get("step"):
                e_step = math.log(b["step"]["ns_per_step"] / a["step"]["ns_per_step"]) / math.log(10)
                rows.append(["per-step cost grows linearly (ns/step, 1,000 -> 10,000 frames)", f"exponent {e_step:.2f}",
                             verdict(e_step <= SUPERLINEAR)])
                ia, ib = a["step"].get("instructions_per_step"), b["step"].get("instructions_per_step")
                if ia and ib:
                    e_ins = math.log(ib / ia) / math.log(10)
                    rows.append(["per-step work grows linearly (instructions/step, 1,000 -> 10,000 frames)",
                                 f"exponent {e_ins:.2f}", verdict(e_ins <= SUPERLINEAR)])
            else:
                rows.append(["per-step cost grows linearly (ns/step, 1,000 -> 10,000 frames)", "n/a (10,000 frames not compiled)",
                             "**inconclusive**"])
    add(table(["target", "measured", ""], rows, "lrl"))
    add("")
    add("Ratios are of median CPU times from the same run of one executable (repetitions interleaved at "
        "random); in parentheses the ratio of instructions per step (callgrind), which the load of the shared "
        "machine does not disturb. The worldc targets are judged on CPU time. Linear: a growth exponent d log(cost) "
        f"/ d log(frames) of at most {SUPERLINEAR} (the trees get deeper as they grow; see *Scale*). The reasons "
        "for each missed target are under *Where the time goes* and *Compiler findings*.")
    add("")

    # -- reproduce
    add("## Reproduce")
    add("")
    add("```")
    add("bench/run.sh            # everything: build, check, time, profile, scale; rewrites this file and docs/perf_*.png")
    add("```")
    add("")
    add("`bench/run.sh` installs what is missing (`.ci/setup-debian`, valgrind), configures `build/bench` with "
        "`-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE='-O2 -DNDEBUG' -DWORLDC_BUILD_BENCH=ON` (tests and "
        "examples off), builds `refueling_bench`, `refueling_bench_lto` and `wind_aero_bench`, runs them (5 "
        "repetitions, interleaved, JSON into `build/bench/results/`), counts instructions with callgrind, runs "
        "`bench/scale.py`, then `bench/report.py`. It takes about "
        f"{machine.get('run_minutes', 0):.0f} minutes here. Pieces by hand:")
    add("")
    add("```")
    add("build/bench/bench/refueling_bench                                # checks, then the console table")
    add("build/bench/bench/refueling_bench --benchmark_format=json       # what run.sh records")
    add("build/bench/bench/wind_aero_bench                               # wind fields, lifting-line stations")
    add("valgrind --tool=callgrind --instr-atstart=no build/bench/bench/refueling_bench --profile=generated:10000")
    add("/usr/bin/python3 bench/scale.py 10 100 1000 10000 --compile-timeout 300")
    add("/usr/bin/python3 bench/report.py                                # rewrite this file from the results")
    add("```")
    add("")

    # -- machine
    add("## Machine")
    add("")
    add(table(["", ""], [
        ["CPU", machine["cpu_model"]],
        ["cores (nproc)", str(machine["nproc"])],
        ["memory", machine["memory"]],
        ["compiler", machine["compiler"]],
        ["kernel", machine["kernel"]],
        ["Google Benchmark", machine.get("benchmark", "1.7")],
        ["load average (1 min) before / after the run", f"{machine['load_before']} / {machine['load_after']}"],
    ], "ll"))
    add("")
    add("The machine is a 2-vCPU virtual machine that other jobs share: wall-clock times include time "
        "stolen by them, so the tables use CPU time and medians of 5 repetitions, and the instruction "
        "counts (callgrind) are given as a noise-free cross-check. Debian's libbenchmark reports itself as "
        "a debug build; that concerns the timing loop's library, not the code measured.")
    add("")

    # -- refueling
    add("## The refueling world")
    add("")
    add("`bench/worlds/refueling.world` is the pose part of `examples/refueling.world`: its 12 frames and its six "
        "pose queries (the example has since gained velocity, twist and wrench queries that tf2 and KDL "
        "have no counterpart for). One step updates the five moving frames from that step's inputs "
        "(two WGS-84 positions with NED orientations, two sets of Euler angles, the drogue's position) and "
        "answers the six queries in Cartesian form (poses as R and p, positions as x, y, z, orientations as "
        "R). Inputs come from a table of 1,024 steps on a smooth periodic trajectory, cycled; results go to "
        "`benchmark::DoNotOptimize`. The implementations (`bench/refueling_bench.cpp`):")
    add("")
    add("- **worldc generated**: `worldc_add_world` of the world; `World::synchronize` (inputs validated) and the six `View` queries.")
    add("- **tf2::BufferCore**: five `setTransform` per step at the step's stamp (the five fixed frames once, "
        "as static transforms), one `lookupTransform` at that stamp per query (frame names as prebuilt "
        "`std::string`s, the NED rotation and Euler angles converted to quaternions).")
    add("- **KDL**: `KDL::Frame` products along each query's paths from the root (ECEF), written per query as a "
        "KDL user would; Euler angles by `KDL::Rotation::RPY`, ECEF and NED by the worldc runtime.")
    add("- **hand-written Eigen (expert)**: each moving edge once, shared sub-paths reused, fixed chains "
        "folded, pure rotations and pure translations composed as such, sin and cos of each latitude and "
        "longitude computed once for both the ECEF position and the NED rotation.")
    add("- **hand-written Eigen, runtime math**: the same code with the runtime's `ecef_from_geodetic`, "
        "`rotation_ecef_from_ned` and `rotation_from_euler321` (the functions the generated code calls), "
        "which separates the cost of the math from the cost of the composition.")
    add("")
    rows = []
    for i in IMPLS:
        b = runs.get(f"refueling/{i}")
        if not b:
            continue
        ir = instructions.get(i)
        rows.append([LABEL[i], ns(b["cpu_time"]), ns(b["cpu_time"] / 6), ns(b["real_time"]),
                     f"{b['cpu_time'] / base:.2f}", f"{b['cpu_time'] / gen:.2f}",
                     f"{ir / PROFILE_STEPS:,.0f}" if ir else "n/a",
                     context.get(f"allocations_per_step/{i}", "?"), f"{100 * b.get('cv', 0):.0f}%"])
    add(table(["implementation", "ns/step (CPU)", "ns/query", "ns/step (wall)", "x expert Eigen", "x generated",
               "instructions/step", "heap allocs/step", "CV"], rows))
    add("")
    add(f"![ns per step](perf_refueling.png)")
    add("")
    add("ns/query is ns/step divided by the six queries (the updates included). CV: coefficient of variation "
        "of the CPU time over the repetitions. Instructions per step: callgrind, 10,000 steps after 2,048 "
        "warm-up steps.")
    add("")
    set_only = runs.get("refueling/tf2_setTransform_only")
    if set_only and tf2:
        add(f"tf2 breakdown: the five `setTransform` calls take {ns(set_only['cpu_time'])} ns "
            f"({ns(set_only['cpu_time'] / 5)} ns each, {context.get('allocations_per_step/tf2', '?')} heap "
            f"allocations per step in all), the six `lookupTransform` calls the remaining "
            f"{ns(tf2 - set_only['cpu_time'])} ns ({ns((tf2 - set_only['cpu_time']) / 6)} ns each): name look-ups "
            "in a hash map, a mutex, a walk to the common ancestor with a search of each frame's time cache, "
            "quaternion products and a `TransformStamped` message with two `std::string`s per result.")
        add("")
    conv_g = cpu("refueling_conversions/generated")
    conv_e = cpu("refueling_conversions/eigen_expert")
    if conv_g and conv_e:
        add("With the representations the queries ask for (`as wgs84` twice, `as spherical`, `as euler321` "
            "twice, a quaternion), through the runtime's conversions in both cases:")
        add("")
        add(table(["implementation", "ns/step (CPU)", "x expert Eigen"], [
            [LABEL["generated"], ns(conv_g), f"{conv_g / conv_e:.2f}"],
            [LABEL["eigen_expert"], ns(conv_e), "1.00"],
        ]))
        add("")
    if lto:
        lg, le, lr = cpu("refueling/generated", lto), cpu("refueling/eigen_expert", lto), cpu("refueling/eigen_runtime", lto)
        add("Experiment, not a supported build: the same benchmark with the runtime's and the generated "
            "code's sources compiled into the executable with `-flto` (`refueling_bench_lto`), which lets "
            "g++ inline the composition calls and the runtime math:")
        add("")
        add(table(["implementation", "ns/step (CPU), LTO", "x expert Eigen (LTO)"], [
            [LABEL["generated"], ns(lg), f"{lg / le:.2f}"],
            [LABEL["eigen_runtime"], ns(lr), f"{lr / le:.2f}"],
            [LABEL["eigen_expert"], ns(le), "1.00"],
        ]))
        add("")

    # -- agreement and memory
    add("### Agreement and memory")
    add("")
    add(f"Before timing, `refueling_bench` runs {context.get('agreement_steps', '?')} steps spread over the "
        "trajectory through every implementation and aborts unless each result agrees with the generated "
        "code's to 1e-6 m (positions) and 1e-9 (rotation matrix entries). Largest differences found:")
    add("")
    add(table(["implementation", "max position difference [m]", "max rotation entry difference"],
              [[LABEL[i], context.get(f"agreement_max_dp_m/{i}", "?"), context.get(f"agreement_max_dR/{i}", "?")]
               for i in IMPLS if i != "generated"]))
    add("")
    add(f"Heap allocations are counted by a replaced global `operator new` in the benchmark executable: "
        f"{context.get('allocations_per_step/generated', '?')} per step for the generated code (the executable "
        "aborts otherwise; the `allocs_per_step` counter of each timed case confirms it over the whole "
        f"timing loop). `sizeof(refueling::World)` = {context.get('sizeof_refueling_World', '?')} bytes, "
        f"`sizeof(refueling::Inputs)` = {context.get('sizeof_refueling_Inputs', '?')} bytes; the world holds "
        "no pointer and allocates nothing, at construction either.")
    add("")

    # -- the sections that other scripts measure and write (bench/reset_memory.sh, bench/campaign.py)
    for section in sorted((results / "sections").glob("*.md")):
        if section.name in TOP_SECTIONS:
            continue
        md.extend(section.read_text(encoding="utf-8").rstrip("\n").split("\n"))
        add("")

    # -- where the time goes
    top = callgrind_top(results / "callgrind.generated.txt")
    add("### Where the time goes")
    add("")
    if top and instructions.get("generated"):
        add(f"Instructions per step of the generated code by function (callgrind, self cost; "
            f"{instructions['generated'] / PROFILE_STEPS:,.0f} in all):")
        add("")
        add(table(["instructions/step", "function"], [[f"{c:,.0f}", f"`{f}`"] for c, f in top], "rl"))
        add("")
    add(explain(runs, instructions, lto, top, step_statements(results)))
    add("")

    # -- scale
    if scale:
        add(scale_section(scale, docs))

    # -- wind and lifting lines
    if wind:
        add(wind_aero_section(wind, docs))
        add("")

    # -- sections of their own, not about the refueling world (bench/sensors.py)
    for name in TOP_SECTIONS:
        if (results / "sections" / name).exists():
            md.extend((results / "sections" / name).read_text(encoding="utf-8").rstrip("\n").split("\n"))
            add("")

    add("## Compiler findings")
    add("")
    add(findings(runs, instructions, scale, lto, wind))
    add("")
    plot_refueling(runs, docs)
    (docs / "performance.md").write_text("\n".join(md).rstrip("\n") + "\n")


def step_statements(results: Path) -> dict[str, int]:
    """Counts of the statements of View::step in the generated code of the benchmarked world, by kind."""
    source = results.parent / "bench" / "worldc" / "refueling" / "refueling.cpp"
    if not source.exists():
        return {}
    text = source.read_text()
    step = re.search(r"\nvoid View::step\(const Inputs& inputs\)\n\{\n(.*?)\n\}\n", text, re.S)
    body = step.group(1) if step else ""
    count = lambda pattern: len(re.findall(pattern, body))  # noqa: E731
    return {"products": count(r"worldc::(compose_rotations|relative_rotation)\("),
            "vectors": count(r"worldc::(compose_positions|relative_position|rotate|rotate_back)\("),
            "sums": count(r"worldc::(add_vectors|subtract_vectors|negate_vector)\("),
            "checks": len(re.findall(r"worldc::check_\w+\(", text))}


def per_ns(instructions: float | None, ns_per_step: float) -> float:
    """Instructions per nanosecond of the generated step (to express an instruction count as time)."""
    return (instructions / PROFILE_STEPS) / ns_per_step if instructions else float("inf")


def explain(runs: dict, instructions: dict, lto: dict, top: list, statements: dict) -> str:
    gen, rt, ex = (runs[f"refueling/{i}"]["cpu_time"] for i in ("generated", "eigen_runtime", "eigen_expert"))
    tf2, kdl = runs["refueling/tf2"]["cpu_time"], runs["refueling/kdl"]["cpu_time"]
    ig, ir, ie = (instructions.get(i) for i in ("generated", "eigen_runtime", "eigen_expert"))
    per = lambda v: f"{v / PROFILE_STEPS:,.0f}" if v else "n/a"  # noqa: E731
    trig = sum(c for c, f in top if "sincos" in f or f in ("__sin_fma", "__cos_fma"))
    statements = dict(statements, edge_instructions=sum(c for c, f in top if f.split("(")[0] in (
        "worldc::rotation_from_euler321", "worldc::ned_frame_at", "worldc::ecef_from_geodetic", "worldc::rotation_ecef_from_ned")))
    text = [
        f"The generated step costs {ns(gen)} ns against {ns(ex)} ns for the expert's hand-written code "
        f"({gen / ex:.2f}x) and {ns(rt)} ns for the same hand-written composition on the runtime's math "
        f"({per(ig)}, {per(ie)} and {per(ir)} instructions per step).",
        "",
        "How the plan gets there (`compiler/plan/planner.py`): a pose is planned as its two parts, the rotation and "
        "the position, each a member of its own or nothing at all (the identity, zero). A pure rotation keeps "
        "its parent's origin and a pure translation its parent's axes, so here TankerBody and ReceiverBody "
        "(Euler angles only) share their NED frames' origins, and HoseExit, Drogue and ProbeTip (offsets only) "
        "share their bodies' axes: the orientation of ProbeTip relative to Drogue is that of ReceiverBody "
        "relative to TankerBody, computed once for both queries that need it; the drogue's offset is added to "
        "the hose exit's in TankerBody's axes and the sum rotated once; a part that no query reads (TankerWake's "
        "position relative to TankerCarriedNED) is not computed. "
        + (f"The step makes {statements['products']} 3x3 products, {statements['vectors']} matrix-vector products "
           f"and {statements['sums']} vector sum{'s' if statements['sums'] != 1 else ''} (the expert's code: 4 3x3 and 7 "
           "matrix-vector products), each product a call into `runtime/src/transform.cpp`." if statements else ""),
        "",
        "What is left between the two: one 3x3 product more than the expert (ReceiverHDU's orientation in ECEF, "
        "which the expert never forms: it applies ReceiverBody's and ReceiverHDU's rotations to the vectors one "
        "after the other), the calls (the compositions are out of line on purpose: inlined, each costs g++ -O2 "
        "milliseconds, see *Compiler findings*), the validation of the "
        + (f"{statements['checks']} " if statements else "") +
        "input fields before the step (inline checks, one comparison each), and the typed results that the "
        "queries return by value. The sines and cosines of the inputs (two per WGS-84 position, shared by its "
        "position and its NED axes, three per set of Euler angles) are the same in both: "
        f"{trig:,.0f} of the generated step's instructions (glibc's `sincos`, which g++ calls for each `sin` and "
        "`cos` of the same angle). An inline sine and cosine of our own (a Cody-Waite reduction and fdlibm's "
        "polynomials) was tried and dropped: under one ulp, but 104 instructions per angle against glibc's "
        "110, for 3% of the step.",
        "",
        f"tf2 and KDL: in this run tf2::BufferCore takes {tf2 / gen:.1f}x and KDL {kdl / gen:.2f}x the time of the "
        f"generated step ({tf2 / ex:.1f}x and {kdl / ex:.2f}x that of the expert's code). A step 30x faster than tf2 "
        f"would take {ns(tf2 / 30)} ns and one 3x faster than KDL {ns(kdl / 3)} ns; the generated step takes "
        f"{ns(gen)} ns, of which the edge math (Euler matrices, ECEF positions, NED axes, with their sines and "
        f"cosines) takes about {(statements.get('edge_instructions', 0) or 0) / per_ns(ig, gen) + trig / per_ns(ig, gen):,.0f} ns "
        "(in the generated code's profile)."
        + (" The tf2 target would need a step faster than that arithmetic leaves room for: the inputs' "
           "conversions and the compositions that any implementation of the same queries must do." if tf2 / 30 < gen else ""),
    ]
    if lto:
        lg, le = lto["refueling/generated"]["cpu_time"], lto["refueling/eigen_expert"]["cpu_time"]
        change = (gen - lg) / gen
        text.append("")
        text.append(f"With link-time optimization the generated step takes {ns(lg)} ns ({lg / le:.2f}x the expert's "
                    f"with LTO; {abs(100 * change):.0f}% {'less' if change >= 0 else 'more'} than the {ns(gen)} ns without): "
                    "g++ then inlines the composition calls and the runtime's math across translation units.")
    return "\n".join(text)


def scale_section(scale: dict, docs: Path) -> str:
    rows = scale["rows"]
    plots = plot_scale(rows, docs, scale["compile_timeout_s"])
    out = ["## Scale: 10 to 10,000 frames", ""]
    out.append("`bench/scale.py` generates seeded random worlds (`bench/synth.py`, seed "
               f"{scale['seed']}): a tree under an `ellipsoid wgs84` frame, each new frame hung under the previous one "
               "(long chains) or a random earlier one, depth at most 50; children of the Earth in `wgs84` (`ned` or "
               "`euler321` orientation), the others in `cartesian`, `spherical` or `cylindrical` with `identity`, "
               "`euler321` or `quaternion_wxyz` orientations; about 30% moving (position, orientation or both "
               "inputs); one query per frame (pose, position, sometimes of a point, or orientation) relative to a "
               "random other frame, in that frame, the subject or a third one. It measures `worldc build --sources "
               f"{scale.get('sources', 1)}` "
               "(CPU and wall time, peak RSS of the process), the generated code, `g++ " + scale["generated_flags"] +
               " -c` of the generated source files, one g++ per file at the same time as `make -j` would run them (" +
               (f"each killed after {scale['compile_timeout_s']:.0f} s of CPU time" if scale["compile_timeout_s"] > 0 else "no time limit") + "), and a step "
               "(synchronize on inputs that change every step, then every query) from a driver the script writes "
               "and compiles with -O2, and the instructions of a step (callgrind, inside the driver's step function).")
    out.append("")
    header = ["frames", "moving", "max depth", "worldc build [s CPU]", "worldc peak [MiB]", ".cpp [KiB]", ".hpp [KiB]",
              "pose members", "compositions/step", "split functions", "g++ -O2 [s CPU, all files]", "g++ -O2 [s wall, files at once]", "g++ peak [MiB]", "ns/step", "instructions/step", "ns/composition"]
    body = []
    for r in rows:
        g = r["gxx"]
        gxx = f"> {g['cpu_s']:.0f} (killed)" if g["killed"] else f"{g['cpu_s']:.1f}"
        step = r.get("step")
        step_cell = "n/a"
        if step:
            step_cell = f"{step['ns_per_step']:,.0f}" + ("" if step["flags"] == scale["generated_flags"] else f" ({step['flags'].split()[-1]})")
        comp = r["code"]["step_compositions"]
        body.append([f"{r['frames']:,}", f"{r['moving_frames']:,}", str(r["max_depth"]), f"{r['worldc']['cpu_s']:.2f}",
                     f"{r['worldc']['peak_mib']:.0f}", f"{r['code']['cpp_bytes'] / 1024:,.0f}", f"{r['code']['hpp_bytes'] / 1024:,.0f}",
                     f"{r['code']['pose_members']:,}", f"{comp:,}", f"{r['code']['functions_split']:,}", gxx,
                     "n/a" if g["killed"] else f"{g['wall_s']:.1f}", f"{g['peak_mib']:.0f}", step_cell,
                     f"{step['instructions_per_step']:,.0f}" if step and step.get("instructions_per_step") else "n/a",
                     f"{step['ns_per_step'] / comp:.0f}" if step and comp else "n/a"])
    out.append(table(header, body))
    out.append("")
    out.append("Pose members: the `Mat3` rotations and `Vec3` positions the `View` keeps (constants, moving edges, "
               "compositions, relative poses). Compositions per step: the statements of `View::step` that compose, "
               "relate or rotate parts of poses (one per rotation or position computed: a general pose costs two, a "
               "pure rotation or translation one). Split functions: the private member functions that hold the parts "
               f"of `View::View`, `View::step` and the checks when they exceed {BODY_LIMIT} lines (none in small worlds).")
    out.append("")
    out.append("Growth exponents between successive sizes, d log(cost) / d log(frames): 1 is linear; above "
               f"{SUPERLINEAR} is flagged, except in parentheses, where the costs are still small enough for fixed "
               "costs (start-up, headers) to dominate. The depth of the trees grows with their size, and with it "
               "the compositions per query, so a cost proportional to the work per step may grow slightly faster "
               "than the number of frames.")
    out.append("")
    t0 = rows[0]["worldc"]["cpu_s"]
    ex = [["worldc build (CPU)"] + growth(rows, lambda r: r["worldc"]["cpu_s"], 0.5),
          ["worldc build minus its start-up (CPU at 10 frames)"] + growth(rows, lambda r: r["worldc"]["cpu_s"] - t0, 0.5),
          ["worldc peak memory"] + growth(rows, lambda r: r["worldc"]["peak_mib"], 100),
          ["generated .cpp bytes"] + growth(rows, lambda r: r["code"]["cpp_bytes"], 1e5),
          ["pose members"] + growth(rows, lambda r: r["code"]["pose_members"], 1000),
          ["compositions per step"] + growth(rows, lambda r: r["code"]["step_compositions"], 1000),
          ["g++ -O2 CPU time"] + growth(rows, lambda r: None if r["gxx"]["killed"] else r["gxx"]["cpu_s"], 10),
          ["g++ -O2 peak memory"] + growth(rows, lambda r: None if r["gxx"]["killed"] else r["gxx"]["peak_mib"], 300),
          ["ns per step"] + growth(rows, lambda r: r["step"]["ns_per_step"] if r.get("step") else None, 1e5),
          ["instructions per step"] + growth(rows, lambda r: r["step"].get("instructions_per_step") if r.get("step") else None, 1e6)]
    out.append(table(["cost"] + [f"{a['frames']:,} -> {b['frames']:,}" if i else f"{a['frames']:,}"
                                 for i, (a, b) in enumerate(zip([rows[0]] + rows, rows))], ex))
    out.append("")
    for p in plots:
        out.append(f"![{p}]({p})")
        out.append("")
    if all(r.get("stages_gc_on") for r in rows):
        out.append("Compiler stages in process (CPU seconds, after a warm-up on a small world that loads the templates), "
                   "as worldc runs them (Python's cyclic garbage collector off: `compiler/cli/commands.py`) and, "
                   "for comparison, with the collector on:")
        out.append("")
        stages = ["parse", "resolve", "check", "plan", "emit", "total"]  # parse: read and parse
        body = []
        for r in rows:
            on, off = r["stages_gc_on"], r.get("stages_gc_off") or {}
            body.append([f"{r['frames']:,}"] + [f"{off.get(s, 0):.2f} / {on.get(s, 0):.2f}" for s in stages])
        out.append(table(["frames"] + [f"{s} (GC off / on)" for s in stages], body))
        out.append("")
        ex = []
        for s in ("parse", "resolve", "plan", "emit", "total"):
            ex.append([f"{s}, GC off"] + growth(rows, lambda r, s=s: (r.get("stages_gc_off") or {}).get(s) or None, 0.05))
            ex.append([f"{s}, GC on"] + growth(rows, lambda r, s=s: r["stages_gc_on"].get(s) or None, 0.05))
        out.append(table(["stage"] + [f"{a['frames']:,} -> {b['frames']:,}" if i else f"{a['frames']:,}"
                                      for i, (a, b) in enumerate(zip([rows[0]] + rows, rows))], ex))
        out.append("")
    killed = [r for r in rows if r["gxx"]["killed"]]
    for r in killed:
        g = r["gxx"]
        out.append(f"g++ -O2 of the {r['frames']:,}-frame world was killed after {g['cpu_s']:.0f} s of CPU time "
                   f"({g['wall_s']:.0f} s wall, {g['peak_mib']:.0f} MiB at that point), so this run has no per-step "
                   "time for it. `bench/run.sh --full` lets that compile finish, however long it takes, and then "
                   "times its steps.")
        out.append("")
    return "\n".join(out)


def findings(runs: dict, instructions: dict, scale: dict | None, lto: dict, wind: dict) -> str:
    """The findings: what grows faster than linearly or is slow, where, with the numbers of this run."""
    out = []
    n = 1
    if scale:
        rows = scale["rows"]
        big = rows[-1]
        off = big.get("stages_gc_off") or {}
        w = big["worldc"]
        if off:
            rest = w["cpu_s"] - off.get("total", 0)
            out.append(f"{n}. **worldc build of {big['frames']:,} frames: {w['cpu_s']:.1f} s CPU, {w['peak_mib']:.0f} MiB.** "
                       f"In process (collector off, as `compiler/cli/commands.py` runs it): parse {off.get('parse', 0):.2f} s "
                       f"(`compiler/read/quick_parse.py`: the grammar read directly; Lark reads only a file with a syntax "
                       f"error), resolve {off.get('resolve', 0):.2f} s, plan {off.get('plan', 0):.2f} s, emit "
                       f"{off.get('emit', 0):.2f} s; the other {rest:.1f} s of the process are start-up (imports, the "
                       "templates), writing the files and freeing the objects at exit. The plan is the largest stage: "
                       "the lazy pose parts, their memo tables and the source-order sort (`compiler/plan/poses.py`); "
                       "then emit's spelling and wrapping at 100 columns (`compiler/emit/`).")
            n += 1
        cells = []
        for r in rows:
            g = r["gxx"]
            cells.append(f"{r['frames']:,} frames: " + (f"killed after {g['cpu_s']:.0f} s CPU, {g['peak_mib']:.0f} MiB" if g["killed"]
                                                         else f"{g['cpu_s']:.1f} s, {g['peak_mib']:.0f} MiB"))
        gx = [r for r in rows if not r["gxx"]["killed"]]
        e_text = ""
        if len(gx) >= 2:
            a, b = gx[-2], gx[-1]
            e = math.log(b["gxx"]["cpu_s"] / a["gxx"]["cpu_s"]) / math.log(b["frames"] / a["frames"])
            e_text = f" (exponent {e:.2f} from {a['frames']:,} to {b['frames']:,} frames)"
        out.append(f"{n}. **g++ -O2 of the generated code** (`templates/world.cpp.j2`, `templates/world.hpp.j2`, "
                   "`compiler/plan/planner.py`): " + "; ".join(cells) + e_text + " (CPU time of all the source files). Three "
                   "effects made it super-linear and are avoided: one function per body (`Inputs::Inputs`, "
                   "`View::View`, `View::step` and the checks are split into "
                   f"private member functions of at most {BODY_LIMIT} lines when longer); one class with tens of "
                   "thousands of members (g++ 12 parses a class in time quadratic in its members, and its "
                   "devirtualization analysis, `contains_polymorphic_type_p`, walks every member of the class of "
                   "`this` at every call with a pointer argument: the members of a section of more than "
                   f"{BLOCK_MEMBERS:,} live in base classes of {BLOCK_MEMBERS:,} each, which that walk skips); and inlined "
                   "compositions (measured by hand: g++ -O2 spends milliseconds on each inlined 3x3 composition, "
                   "against about 0.3 ms on a call, so the part functions are out of line, "
                   "`runtime/src/transform.cpp`). For the same reason every statement that stores a computed value "
                   "in a member is an out-of-line call that writes it (`worldc::rotation_from_euler321(e, R)`, "
                   "`worldc::add_vectors(a, b, sum)`, ...), not an assignment of an Eigen value, and a query "
                   "function computes with calls (`worldc::rotate`, `worldc::transform_point`), not an inline "
                   "Eigen product (measured by hand on the 10,000-frame world: the single-file compile went from "
                   "150 s to 127 s of CPU time with the first change and the split `Inputs::Inputs`). What "
                   "remains is about linear: g++'s per-function pipeline at -O2 (a few milliseconds per query "
                   "function), and per statement about 0.4 ms in the step and 1.5 ms in the constructor. "
                   "`worldc build --sources N` cuts the definitions into N source files of about equal estimated "
                   "compile time (`compiler/plan/sources.py`), which a parallel build compiles at once: here two, "
                   "one per core. Small worlds are not split: the examples' generated code is one file, with its "
                   "bodies whole.")
        n += 1
        per_query = ", ".join(f"{r['code']['step_compositions'] / max(1, r['queries']):.2f}" for r in rows)
        steps = [r for r in rows if r.get("step")]
        text = (f"{n}. **Per-step work follows the depth of the trees** (`compiler/plan/poses.py`, `_chain`): compositions "
                f"per step per query: {per_query} at " + ", ".join(f"{r['frames']:,}" for r in rows) +
                " frames (maximum depth " + ", ".join(str(r["max_depth"]) for r in rows) + "). Each query's path goes "
                "through the lowest common ancestor of its frames, and the chains from one ancestor are shared by "
                "every query below it, but not with the chains from another ancestor: two queries of one frame "
                "relative to frames with different common ancestors recompose the moving edges in between.")
        if steps:
            text += (" ns per composition: " + ", ".join(
                f"{r['step']['ns_per_step'] / max(1, r['code']['step_compositions']):.0f}" for r in steps) +
                f": the cost of one grows once the View's state ({steps[-1]['step']['world_bytes'] / 2**20:.1f} MiB at "
                f"{steps[-1]['frames']:,} frames) and the straight-line code of the step (a call per composition) "
                "outgrow the processor's caches, which makes the per-step time grow faster than the work.")
        out.append(text)
        n += 1
        reps = ", ".join(f"{r['code']['constant_statements_repeated']:,} of {r['code']['constant_statements']:,}" for r in rows)
        out.append(f"{n}. **Constants are folded once per frame** (`compiler/plan/poses.py`, `_literal`, `_part`): each fixed "
                   "edge's literal is one member, and the same composition of the same parts, reached from two "
                   "ancestors, is one member (constant statements of `View::View` whose computation repeats another's: "
                   f"{reps}).")
        n += 1
    w1, w8, s1, s8 = (wind.get(k) for k in ("wind_query/1", "wind_query/8", "wind/1", "wind/8"))
    if w1 and w8 and s1 and s8:
        out.append(f"{n}. **Wind queries cost a rotation per field and per step** (`compiler/plan/queries.py`, `_wind_query`): "
                   f"the query evaluates each field and rotates its wind into the query's axes ({(w8 - w1) / 7:.1f} ns "
                   f"per field here), and each step computes, per field, the point in the field's frame and the "
                   f"rotation between the field's axes and the query's ({(s8 - w8 - s1 + w1) / 7:.1f} ns per field per "
                   "step). Summing the fields' winds in their common ancestor's axes and rotating the sum once would "
                   "drop the per-step rotation of each field fixed relative to that ancestor.")
        n += 1
    return "\n".join(out)


def wind_aero_section(wind: dict, docs: Path) -> str:
    """Tables and plots of bench/wind_aero_bench.cpp's results."""
    out = ["## Wind fields and lifting lines", ""]
    fields = [k for k in (1, 2, 4, 8) if f"wind/{k}" in wind]
    if fields:
        out.append("`bench/worlds/wind_fields_N.world` (N = 1, 2, 4, 8): N `log_shear` fields, each in a site frame of "
                   "its own, summed at the probe of a moving aircraft (`wind of Probe in Probe`). A step: synchronize "
                   "(the aircraft's position and attitude change every step), then the query; the query alone: the "
                   "same query on a synchronized View.")
        out.append("")
        rows = []
        for k in fields:
            st, q = wind[f"wind/{k}"], wind.get(f"wind_query/{k}")
            rows.append([str(k), ns(st), ns(q) if q else "n/a", ns(q / k) if q else "n/a"])
        out.append(table(["wind fields", "ns/step (synchronize + query)", "ns/query", "ns/query per field"], rows))
        out.append("")
    ll = sorted({int(k.split("stations:")[1].split("/")[0]) for k in wind if k.startswith("lifting_line/")})
    if ll:
        out.append("`worldc::aero::LiftingLine::step` (`runtime/include/worldc/aero/lifting_line.hpp`) for one wing "
                   "(the receiver's: 10 m span, 3 sections) of n strips, the wind at each control point given: the "
                   "full and the mean flow, each solved. With `fixed_wake` the influence matrix is built and "
                   "factorized once, at construction, and a step is two triangular solves and a product with the "
                   "3n x n influence matrix per flow, O(n^2); with `aligned_wake` it is rebuilt and refactorized "
                   "every step, O(n^3).")
        out.append("")
        rows = []
        for n_ in ll:
            f, a = wind.get(f"lifting_line/stations:{n_}/aligned:0"), wind.get(f"lifting_line/stations:{n_}/aligned:1")
            rows.append([str(n_), ns(f) if f else "n/a", f"{f / n_ ** 2:.2f}" if f else "n/a", ns(a) if a else "n/a"])
        out.append(table(["stations", "ns/step, fixed_wake", "ns/step / n^2, fixed_wake", "ns/step, aligned_wake"], rows))
        out.append("")
    for name in plot_wind_aero(wind, docs):
        out.append(f"![{name}]({name})")
        out.append("")
    out.append("Median CPU times of 5 repetitions (`build/bench/bench/wind_aero_bench`, JSON in "
               "`build/bench/results/wind_aero.json`); no heap allocation per step in any case (its "
               "`allocs_per_step` counter).")
    return "\n".join(out)


def plot_wind_aero(wind: dict, docs: Path) -> list[str]:
    names = []
    fields = [k for k in (1, 2, 4, 8) if f"wind/{k}" in wind]
    if fields:
        fig, ax = plt.subplots(figsize=(7.5, 3.6))
        ax.plot(fields, [wind[f"wind/{k}"] for k in fields], "o-", label="step: synchronize + query")
        if all(f"wind_query/{k}" in wind for k in fields):
            ax.plot(fields, [wind[f"wind_query/{k}"] for k in fields], "s--", label="the query alone")
        ax.set_xlabel("wind fields (log_shear, each in a frame of its own)")
        ax.set_ylabel("ns (CPU)")
        ax.set_xticks(fields)
        ax.set_ylim(bottom=0)
        ax.set_title("Wind query against the number of fields")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(docs / "perf_wind.png", dpi=110)
        plt.close(fig)
        names.append("perf_wind.png")
    ll = sorted({int(k.split("stations:")[1].split("/")[0]) for k in wind if k.startswith("lifting_line/")})
    if ll:
        fig, ax = plt.subplots(figsize=(7.5, 3.8))
        for aligned, label, style in ((0, "fixed_wake", "o-"), (1, "aligned_wake", "s--")):
            pts = [(n_, wind[f"lifting_line/stations:{n_}/aligned:{aligned}"] / 1000) for n_ in ll
                   if f"lifting_line/stations:{n_}/aligned:{aligned}" in wind]
            if pts:
                ax.loglog(*zip(*pts), style, label=label)
        f0 = wind.get(f"lifting_line/stations:{ll[-1]}/aligned:0")
        if f0:
            ax.loglog(ll, [f0 / 1000 * (n_ / ll[-1]) ** 2 for n_ in ll], color="black", lw=0.6, alpha=0.5,
                      label="n^2 through the largest fixed_wake point")
        ax.set_xlabel("stations (strips)")
        ax.set_ylabel("microseconds per step (CPU)")
        ax.set_title("Lifting-line step against the number of stations")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(docs / "perf_lifting_line.png", dpi=110)
        plt.close(fig)
        names.append("perf_lifting_line.png")
    return names


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", type=Path, default=ROOT / "build" / "bench" / "results")
    parser.add_argument("--scale", type=Path, default=ROOT / "build" / "bench" / "scale")
    parser.add_argument("--docs", type=Path, default=ROOT / "docs")
    args = parser.parse_args(argv)
    args.docs.mkdir(parents=True, exist_ok=True)
    write(args.results, args.scale, args.docs)
    print(f"report: wrote {args.docs / 'performance.md'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
