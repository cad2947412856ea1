#!/usr/bin/python3
"""The scale benchmark: synthetic worlds of 10 to 10,000 frames through worldc, g++ and a timing driver.

Input: the sizes to run (default 10 100 1000 10000), an output folder; output: OUT/results.json and, per
size, OUT/N/ with the .world file, the generated code, the driver and the logs. For each size it measures

  - `worldc build`: wall time and peak resident memory of the child process (os.wait4's rusage);
  - the in-process time of each compiler stage, with Python's cyclic garbage collector on (as worldc
    runs) and off (an experiment that shows what the collector costs; worldc itself is not changed);
  - the size of the generated code (bytes, lines, pose members, compositions per step, split functions);
  - `g++ -std=c++98 -O2 -c` of the generated .cpp: wall and user time, peak memory, with a time limit;
  - per step (synchronize on inputs that change every step, then every query), from a driver that
    bench/synth.py writes for the world, compiled with -O2 and linked with the generated object.

A compile that exceeds its time limit is killed and recorded as such; that size then has no per-step
measurement (--compile-timeout 0: no limit). Times are CPU times of the child processes (user + sys):
the machine may be shared, and wall time would count the other jobs' turns; wall time is recorded too.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import synth

ROOT = Path(__file__).resolve().parent.parent
WORLDC = ROOT / "worldc"
RUNTIME_INCLUDE = ROOT / "runtime" / "include"
EIGEN_INCLUDE = Path("/usr/include/eigen3")
CXX = os.environ.get("CXX", "g++")
SEED = 1
GENERATED_FLAGS = ["-std=c++98", "-O2"]  # as a user's g++ -O2; the runtime and the driver get the same
SOURCES = 2  # worldc build --sources: one source file per core of the benchmark machine


def group_usage(pgid: int) -> tuple[float, float]:
    """CPU seconds (user + sys) and resident MiB, summed over the live processes of a process group
    (/proc): what a process that is about to be killed, and the children it has not reaped, have used."""
    tick, page = os.sysconf("SC_CLK_TCK"), os.sysconf("SC_PAGE_SIZE")
    cpu = rss = 0.0
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid:  # fields after the command: state, ppid, pgrp, ...
            cpu += (int(fields[11]) + int(fields[12])) / tick
            rss += int(fields[21]) * page / 2**20
    return cpu, rss


def run_measured(cmd: list[str], timeout: float, cwd: Path | None = None, env: dict | None = None,
                 cpu_limit: float = float("inf")) -> dict:
    """Run `cmd`, return wall and user+sys seconds, peak RSS [MiB] (its descendants included), the exit
    code (None when killed) and its output. It is killed after `timeout` wall seconds or once its process
    group has used `cpu_limit` CPU seconds (sampled every second); a killed run reports the CPU time and
    memory the group had reached."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        process = subprocess.Popen(cmd, stdout=out, stderr=err, cwd=cwd, env=env, start_new_session=True)
        killed = False
        sampled_cpu = sampled_rss = 0.0
        next_sample = start + 1.0
        while True:
            pid, status, usage = os.wait4(process.pid, os.WNOHANG)
            if pid:
                break
            now = time.perf_counter()
            if now >= next_sample:
                cpu, rss = group_usage(process.pid)
                sampled_cpu, sampled_rss = max(sampled_cpu, cpu), max(sampled_rss, rss)
                next_sample = now + 1.0
            if now - start > timeout or sampled_cpu > cpu_limit:
                cpu, rss = group_usage(process.pid)
                sampled_cpu, sampled_rss = max(sampled_cpu, cpu), max(sampled_rss, rss)
                os.killpg(process.pid, signal.SIGKILL)  # the compiler and everything it started
                pid, status, usage = os.wait4(process.pid, 0)
                killed = True
                break
            time.sleep(0.005)
        wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        return {
            "wall_s": wall,
            "cpu_s": sampled_cpu if killed else usage.ru_utime + usage.ru_stime,
            "peak_mib": sampled_rss if killed else usage.ru_maxrss / 1024.0,
            "returncode": None if killed else process.returncode,
            "killed": killed,
            "stdout": out.read().decode(errors="replace"),
            "stderr": err.read().decode(errors="replace"),
        }


STAGE_PROBE = r"""
import gc, json, sys, time
sys.path.insert(0, sys.argv[1])
from compiler import pipeline

clock = time.process_time  # CPU time: the machine may be shared

def compile_world(path, times):
    build = pipeline.Build(path)
    for stage in pipeline.STAGES:  # read and parse, resolve, check, plan, emit
        begin = clock()
        stage.run(build)
        times[stage.name.split()[-1]] = clock() - begin

compile_world(sys.argv[3], {})  # warm up: imports and the templates (constant costs)
if sys.argv[4] == "off":
    gc.disable()
times = {}
compile_world(sys.argv[2], times)
print(json.dumps(times))
"""


def stage_times(world: Path, small: Path, gc_mode: str) -> dict | None:
    """In-process CPU seconds per compiler stage, after a warm-up on `small`. None if the compiler's
    internal API has changed so that the probe no longer runs."""
    r = run_measured([sys.executable, "-P", "-c", STAGE_PROBE, str(ROOT), str(world), str(small), gc_mode], timeout=300)
    if r["returncode"] != 0:
        print(f"scale: stage probe failed ({gc_mode}): {r['stderr'].strip().splitlines()[-1:]}", file=sys.stderr)
        return None
    times = json.loads(r["stdout"])
    times["total"] = sum(times.values())
    return times


def _bodies(text: str, pattern: str) -> list[str]:
    """The bodies of the functions whose definition line matches `pattern` (a function body ends at the
    first '}' in column 0)."""
    return re.findall(r"\n" + pattern + r"\n\{\n(.*?)\n\}\n", text, re.S)


COMPOSITION = re.compile(r"worldc::(compose_rotations|compose_positions|rotate|rotate_back|relative_rotation|relative_position"
                         r"|add_vectors|subtract_vectors|negate_vector)\(")


def _logical_lines(body: str) -> list[str]:
    """The statements of a body, each on one line: generated lines are wrapped at 100 columns, so a
    statement may span several (comment lines left out)."""
    lines, pending = [], []
    for line in body.splitlines():
        line = line.strip()
        if not line or line.startswith("//"):
            continue
        pending.append(line)
        if line.endswith((";", "{", "}")):
            lines.append(" ".join(pending))
            pending = []
    return lines


def code_stats(cpps: list[Path], hpp: Path) -> dict:
    """Sizes and a count of the per-step work in the generated code (View::step and its parts)."""
    text = "\n".join(cpp.read_text() for cpp in cpps)
    header = hpp.read_text()
    step = "\n".join(_bodies(text, r"void View::step(?:_\d+_)?\(const Inputs& inputs\)"))
    statements = [line for line in _logical_lines(step) if line.endswith(";") and not re.match(r"step_\d+_\(", line)]
    constructor = "\n".join(_bodies(text, r"View::View\(\)(?:\n    : [^\n]*)?") + _bodies(text, r"void View::construct_\d+_\(\)"))
    # Constant statements whose computation (the statement without the member it writes) repeats an earlier one's.
    computed = []
    for line in _logical_lines(constructor):
        if re.match(r"\w+_ = ", line):
            computed.append(line.split(" = ", 1)[1])  # an assignment: its value
        elif re.match(r"worldc::\w+\(.*, \w+_\);$", line):
            computed.append(line.rsplit(", ", 1)[0])  # an in-place call: without the member it writes
    return {
        "cpp_bytes": sum(cpp.stat().st_size for cpp in cpps),
        "hpp_bytes": hpp.stat().st_size,
        "cpp_lines": text.count("\n"),
        "hpp_lines": header.count("\n"),
        "pose_members": len(re.findall(r"^    worldc::(?:Mat3|Vec3) \w+_;", header, re.M)),
        "functions_split": len(re.findall(r"^void (?:View::(?:step|construct)|World::check)_\d+_\(", text, re.M)),
        "step_statements": len(statements),
        "step_compositions": sum(1 for line in statements if COMPOSITION.search(line)),
        "constant_statements": len(computed),
        "constant_statements_repeated": len(computed) - len(set(computed)),
    }


def build_runtime(folder: Path) -> list[Path]:
    """The runtime's sources compiled once with -O2 (what the generated code links against)."""
    folder.mkdir(parents=True, exist_ok=True)
    objects = []
    for source in sorted((ROOT / "runtime" / "src").glob("*.cpp")):
        obj = folder / (source.stem + ".o")
        r = run_measured([CXX, *GENERATED_FLAGS, "-I", str(RUNTIME_INCLUDE), "-isystem", str(EIGEN_INCLUDE),
                          "-c", str(source), "-o", str(obj)], timeout=300)
        if r["returncode"] != 0:
            sys.exit(f"scale: cannot compile {source}:\n{r['stderr']}")
        objects.append(obj)
    return objects


def measure(n: int, out: Path, runtime: list[Path], compile_timeout: float, step_seconds: float) -> dict:
    folder = out / str(n)
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    world = synth.make_world(n, SEED)
    world_file = folder / f"{world.name}.world"
    world_file.write_text(synth.world_text(world, SEED))
    driver = folder / "driver.cpp"
    driver.write_text(synth.driver_text(world, SEED))
    depths = [f.depth for f in world.frames]
    row: dict = {"frames": n, "moving_frames": len(world.moving), "queries": len(world.queries),
                 "max_depth": max(depths), "mean_depth": sum(depths) / len(depths),
                 "world_bytes_source": world_file.stat().st_size}
    print(f"scale: {n} frames: worldc build", file=sys.stderr, flush=True)

    gen = folder / "generated"
    build = run_measured([str(WORLDC), "build", str(world_file), "-o", str(gen), "--sources", str(SOURCES)], timeout=600)
    if build["returncode"] != 0:
        sys.exit(f"scale: worldc build failed for {n} frames:\n{build['stderr']}")
    row["worldc"] = {k: build[k] for k in ("wall_s", "cpu_s", "peak_mib")}
    cpps = [gen / f"{world.name}.cpp"] + [gen / f"{world.name}_{k}.cpp" for k in range(2, SOURCES + 1)]
    hpp = gen / f"{world.name}.hpp"
    row["code"] = code_stats(cpps, hpp)
    small = out / "warmup.world"
    if not small.exists():
        small.write_text(synth.world_text(synth.make_world(10, SEED), SEED).replace("world synth10", "world warmup"))
    row["stages_gc_on"] = stage_times(world_file, small, "on")
    row["stages_gc_off"] = stage_times(world_file, small, "off")

    limit = f"limit {compile_timeout:.0f} s CPU" if compile_timeout > 0 else "no limit"
    print(f"scale: {n} frames: g++ -O2 of the generated code ({limit})", file=sys.stderr, flush=True)
    include = ["-I", str(gen), "-I", str(RUNTIME_INCLUDE), "-isystem", str(EIGEN_INCLUDE)]
    objs = [folder / (cpp.stem + ".o") for cpp in cpps]
    # The source files at once, one g++ per core, as `make -j2` would. The limit is on each one's CPU
    # time (the machine may be shared), with a generous wall-clock backstop.
    limited = compile_timeout > 0
    start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(len(cpps)) as pool:
        runs = list(pool.map(lambda job: run_measured([CXX, *GENERATED_FLAGS, *include, "-c", str(job[0]), "-o", str(job[1])],
                                                      timeout=4 * compile_timeout if limited else float("inf"),
                                                      cpu_limit=compile_timeout if limited else float("inf")),
                             zip(cpps, objs)))
    cc = {"wall_s": time.perf_counter() - start, "cpu_s": sum(r["cpu_s"] for r in runs),
          "peak_mib": sum(r["peak_mib"] for r in runs), "killed": any(r["killed"] for r in runs),
          "returncode": next((r["returncode"] for r in runs if r["returncode"] != 0), 0),
          "stderr": "".join(r["stderr"] for r in runs)}
    row["gxx"] = {k: cc[k] for k in ("wall_s", "cpu_s", "peak_mib", "killed")}
    row["gxx"]["per_file_cpu_s"] = [r["cpu_s"] for r in runs]
    row["gxx"]["flags"] = " ".join(GENERATED_FLAGS)
    if cc["killed"]:
        print(f"scale: {n} frames: g++ killed after {cc['cpu_s']:.0f} s CPU: no per-step measurement",
              file=sys.stderr, flush=True)
        row["step"] = None
        return row
    if cc["returncode"] != 0:
        sys.exit(f"scale: g++ failed for {n} frames:\n{cc['stderr'][-4000:]}")
    row["gxx"]["object_bytes"] = sum(obj.stat().st_size for obj in objs)

    print(f"scale: {n} frames: driver", file=sys.stderr, flush=True)
    exe = folder / "driver"
    dd = run_measured([CXX, "-std=c++11", "-O2", *include, str(driver), *map(str, objs), *map(str, runtime), "-o", str(exe)],
                      timeout=1800)
    if dd["returncode"] != 0:
        sys.exit(f"scale: driver build failed for {n} frames:\n{dd['stderr'][-4000:]}")
    row["driver_build"] = {k: dd[k] for k in ("wall_s", "cpu_s", "peak_mib")}
    run = run_measured([str(exe), str(step_seconds)], timeout=300)
    if run["returncode"] != 0:
        sys.exit(f"scale: driver failed for {n} frames:\n{run['stderr']}")
    values = dict(line.split() for line in run["stdout"].splitlines() if line.strip())
    row["step"] = {"ns_per_step": float(values["ns_per_step"]), "world_bytes": int(values["world_bytes"]),
                   "flags": " ".join(GENERATED_FLAGS), "instructions_per_step": instructions_per_step(exe, folder)}
    return row


def instructions_per_step(exe: Path, folder: Path) -> float | None:
    """Instructions per step (callgrind, counting inside the driver's step function only): the work of a
    step without the caches' say in it, so that its growth shows whether the time's is the code's doing.
    With a timing budget of 0 the driver makes 1 + 5 * kTable = 41 steps. None without valgrind."""
    if shutil.which("valgrind") is None:
        return None
    out = folder / "callgrind.out"
    run = run_measured(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                        "--toggle-collect=(anonymous namespace)::step*", str(exe), "0"], timeout=1800)
    match = re.search(r"Collected : (\d+)", run["stderr"])
    if run["returncode"] != 0 or match is None:
        sys.exit(f"scale: callgrind of the driver failed:\n{run['stderr'][-4000:]}")
    return int(match.group(1)) / (1 + 5 * synth.TABLE_STEPS)


def exponents(rows: list[dict], key) -> list[float | None]:
    """The local growth exponent d log(y) / d log(frames) between successive sizes (1 = linear)."""
    import math
    result: list[float | None] = [None]
    for a, b in zip(rows, rows[1:]):
        ya, yb = key(a), key(b)
        result.append(math.log(yb / ya) / math.log(b["frames"] / a["frames"]) if ya and yb else None)
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=[10, 100, 1000, 10000])
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "build" / "bench" / "scale")
    parser.add_argument("--compile-timeout", type=float, default=150.0,
                        help="CPU seconds after which g++ -O2 of one generated world is killed; 0: no limit (default 150)")
    parser.add_argument("--step-seconds", type=float, default=0.5, help="timing budget of each driver (default 0.5)")
    args = parser.parse_args(argv)
    args.output.mkdir(parents=True, exist_ok=True)
    runtime = build_runtime(args.output / "runtime")
    rows = [measure(n, args.output, runtime, args.compile_timeout, args.step_seconds) for n in sorted(args.sizes)]
    result = {
        "seed": SEED,
        "compile_timeout_s": args.compile_timeout,
        "generated_flags": " ".join(GENERATED_FLAGS),
        "sources": SOURCES,
        "rows": rows,
        "exponents": {
            "worldc_wall": exponents(rows, lambda r: r["worldc"]["wall_s"]),
            "worldc_peak": exponents(rows, lambda r: r["worldc"]["peak_mib"]),
            "cpp_bytes": exponents(rows, lambda r: r["code"]["cpp_bytes"]),
            "gxx_cpu": exponents(rows, lambda r: None if r["gxx"]["killed"] else r["gxx"]["cpu_s"]),
            "worldc_cpu": exponents(rows, lambda r: r["worldc"]["cpu_s"]),
            "ns_per_step": exponents(rows, lambda r: r["step"]["ns_per_step"] if r.get("step") else None),
            "instructions_per_step": exponents(
                rows, lambda r: r["step"].get("instructions_per_step") if r.get("step") else None),
        },
    }
    (args.output / "results.json").write_text(json.dumps(result, indent=1) + "\n")
    print(f"scale: wrote {args.output / 'results.json'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
