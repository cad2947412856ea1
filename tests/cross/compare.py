"""The same results on other processors and compilers (issue 13): the refueling world and its CSV driver
(`worldc run`'s program) compiled for each target below with -std=c++98 -pedantic -Wall -Wextra -Werror,
run over one input CSV (aarch64 and armhf under qemu-user), and every output compared with x86-64 g++'s:
within 1e-12 relative, or 1e-9 in the column's SI unit where the value is near zero.

    /usr/bin/python3 tests/cross/compare.py [--steps N] [--keep DIR]

Exit 1 with the differing targets and columns, 0 when every target agrees. tests/cross/run.sh installs
the compilers and runs it.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from compiler import emit, pipeline  # noqa: E402

WORLD = ROOT / "examples" / "refueling.world"
STRICT = ["-std=c++98", "-O2", "-pedantic", "-Wall", "-Wextra", "-Werror"]
# Debian puts the 32-bit <asm/...> headers in gcc-multilib, which conflicts with the cross compilers; the
# only one the runtime reaches (through <cerrno>) is asm/errno.h, whose numbers are x86-64's too.
I386_ASM = ["-idirafter", "/usr/include/x86_64-linux-gnu"]
# name: (compiler, extra flags, how to run the program)
TARGETS = {
    "x86-64 g++": ("g++", [], []),
    "x86-64 clang++": ("clang++", [], []),
    "x86-64 g++ -fno-exceptions -fno-rtti": ("g++", ["-fno-exceptions", "-fno-rtti"], []),
    "x86-64 clang++ -fno-exceptions -fno-rtti": ("clang++", ["-fno-exceptions", "-fno-rtti"], []),
    "i386 g++ -m32 (x87, qemu)": ("g++", ["-m32", "-static", *I386_ASM], ["qemu-i386"]),
    "i386 g++ -m32 -msse2 -mfpmath=sse (qemu)": ("g++", ["-m32", "-msse2", "-mfpmath=sse", "-static", *I386_ASM], ["qemu-i386"]),
    "aarch64 g++ (qemu)": ("aarch64-linux-gnu-g++", ["-static"], ["qemu-aarch64"]),
    "aarch64 g++ -ffp-contract=off (qemu)": ("aarch64-linux-gnu-g++", ["-static", "-ffp-contract=off"], ["qemu-aarch64"]),
    "armhf g++ (qemu)": ("arm-linux-gnueabihf-g++", ["-static"], ["qemu-arm"]),
}
REFERENCE = "x86-64 g++"
RELATIVE, ABSOLUTE = 1e-12, 1e-9


def sources(folder: Path) -> list[Path]:
    """The world, its CSV driver and the runtime's sources, as `worldc run` compiles them."""
    _, plan = pipeline.plan_world(str(WORLD))
    files = emit.emit_world(plan)
    files["main.cpp"] = emit.emit_driver(plan)
    emit.write_files(folder, files)
    return [folder / n for n in sorted(files) if n.endswith(".cpp")] + sorted((ROOT / "runtime" / "src").glob("*.cpp"))


def inputs(path: Path, steps: int) -> None:
    """A refueling approach: every input column of the world, smooth in time, around 45 deg N at 7600 m."""
    _, plan = pipeline.plan_world(str(WORLD))
    columns = [c.name for c in plan.input_columns] + [c.name for q in plan.queries for c in q.argument_columns]
    rows = []
    for k in range(steps):
        t = 0.01 * k
        row = [repr(t)]
        for j, c in enumerate(columns):
            wave = math.sin(0.7 * t + 0.37 * j)
            last = c.rsplit(".", 1)[1]
            if c.endswith(".latitude"):
                value = 0.785 + 1e-6 * wave
            elif c.endswith(".longitude"):
                value = 0.1745 + 1e-6 * wave
            elif c.endswith(".height"):
                value = 7600.0 + wave
            elif "airspeed" in c:
                value = 192.0 + wave
            elif c.endswith("time_step"):
                value = 0.0 if k == 0 else 0.01
            elif ".orientation." in c:
                value = 0.1 * wave
            elif c.endswith("velocity.x") and "angular" not in c and "Body" in c:
                value = 192.0 + wave
            elif "Drogue.position" in c:
                value = {"x": -25.0, "y": 0.5, "z": 3.0}[last] + 0.2 * wave
            else:
                value = wave
            row.append(repr(value))
        rows.append(row)
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t"] + columns)
        writer.writerows(rows)


def build_and_run(name: str, units: list[Path], folder: Path, csv_in: Path) -> tuple[str, str | None, list[dict]]:
    compiler, flags, runner = TARGETS[name]
    out = folder / (name.replace(" ", "_").replace("/", "_") + ".exe")
    command = [compiler, *STRICT, *flags, "-I", str(units[0].parent), "-I", str(ROOT / "runtime" / "include"),
               "-isystem", "/usr/include/eigen3", *map(str, units), "-o", str(out)]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        return name, f"does not compile:\n{done.stderr[-3000:]}", []
    result = folder / (out.stem + ".csv")
    run = subprocess.run([*runner, str(out), str(csv_in), str(result), csv_in.name], capture_output=True, text=True)
    if run.returncode != 0:
        return name, f"exits {run.returncode}:\n{run.stderr[-2000:]}", []
    with open(result) as handle:
        return name, None, [{k: float(v) for k, v in r.items()} for r in csv.DictReader(handle)]


def differences(reference: list[dict], other: list[dict]) -> tuple[float, list[str]]:
    """The largest relative difference, and the values beyond the tolerance."""
    worst, bad = 0.0, []
    for k, (a, b) in enumerate(zip(reference, other)):
        for column, x in a.items():
            y = b[column]
            scale = max(abs(x), abs(y))
            if x != y and scale > 0:
                worst = max(worst, abs(x - y) / scale)
            if abs(x - y) > max(RELATIVE * scale, ABSOLUTE):
                bad.append(f"row {k + 1} {column}: {x!r} against {y!r}")
    if len(reference) != len(other):
        bad.append(f"{len(other)} rows against {len(reference)}")
    return worst, bad


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--keep", metavar="DIR", help="build into DIR and keep it")
    args = parser.parse_args(argv)
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="worldc-cross-"))
    folder.mkdir(parents=True, exist_ok=True)
    try:
        units = sources(folder / "src")
        inputs(folder / "in.csv", args.steps)
        with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
            results = {name: (error, rows) for name, error, rows in
                       pool.map(lambda n: build_and_run(n, units, folder, folder / "in.csv"), TARGETS)}
        failed = False
        error, reference = results[REFERENCE]
        if error:
            print(f"FAIL {REFERENCE}: {error}")
            return 1
        columns = len(reference[0]) - 1
        print(f"{WORLD.name}: {len(reference)} steps, {columns} outputs each, against {REFERENCE}")
        for name, (error, rows) in results.items():
            if name == REFERENCE:
                continue
            if error:
                print(f"FAIL {name}: {error}")
                failed = True
                continue
            worst, bad = differences(reference, rows)
            verdict = "ok  " if not bad else "FAIL"
            print(f"{verdict} {name}: largest relative difference {worst:.3g}" + (f"; {len(bad)} beyond the tolerance, e.g. {bad[0]}" if bad else ""))
            failed = failed or bool(bad)
        return 1 if failed else 0
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
