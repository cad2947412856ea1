"""The same results on other processors and compilers (issue 13): the refueling world and its CSV driver
(`worldc run`'s program) compiled for each target below with `worldc run`'s flags (runner.COMPILE_FLAGS:
-std=c++98 -O2 -ffp-contract=off and the strict warnings), run over one input CSV (foreign processors
under qemu-user), and every output compared with x86-64 g++'s.

A value agrees when it is within 1e-12 relative of x86-64's, or within 1e-9 in its SI unit (1e-9 m), or,
for a value that its inputs determine less precisely than that, within how far x86-64's own value
moves when every input moves by 2 ulps (the largest move over four such perturbations). The last
clause is the conditioning of the problem, measured on x86-64 alone: the relative position of the
receiver in the tanker is a difference of two ECEF positions of 6.4e6 m, and the delta wrench of a
lifting line in a vortex changes by about 25 N per metre of position, so a one-ulp difference in a
processor's cos() moves them by more than 1e-12 of themselves. A processor that computes differently
(fused multiply-adds, x87's 80-bit registers) moves them by 10^4 to 10^5 times more: see --findings.

    /usr/bin/python3 tests/cross/compare.py [--targets SUBSTRING ...] [--findings] [--control SUBSTRING]
                                            [--unity] [--steps N] [--keep DIR]

--targets keeps the targets whose names contain one of the substrings (default: every supported one);
--findings also runs the configurations that docs/cross-platform.md shows differ or do not compile
(reported, never failing); --control runs the finding named by the substring and fails unless it
differs (the comparison can tell); --unity compiles each program as one translation unit (the same
code, a third of the compile time; the results are the same bits on x86-64). Exit 1 with the
differing targets and columns, 0 when every target agrees. tests/cross/run.sh installs the compilers
and runs every target, the findings and the control; tests/run.sh runs armhf and x86-64 clang++ without
exceptions and RTTI for -march=haswell (ctest cross.refueling).
"""
from __future__ import annotations

import argparse
import concurrent.futures
import csv
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from compiler import emit, pipeline  # noqa: E402
from compiler.cli import runner  # noqa: E402

WORLD = ROOT / "examples" / "refueling.world"
# Debian puts the 32-bit <asm/...> headers in gcc-multilib, which conflicts with the cross compilers; the
# only one the runtime reaches (through <cerrno>) is asm/errno.h, whose numbers are x86-64's too.
I386 = ["-m32", "-static", "-idirafter", "/usr/include/x86_64-linux-gnu"]
# SSE2 arithmetic on 32-bit x86, not x87's; Eigen 3.4 does not compile its SSE code there under C++98
# (make_unsigned<long long>), so it stays scalar.
I386_SSE2 = ["-msse2", "-mfpmath=sse", "-DEIGEN_DONT_VECTORIZE"]
# name: (compiler, flags after runner.COMPILE_FLAGS, how to run the program)
TARGETS = {
    "x86-64 g++": ("g++", [], []),
    "x86-64 clang++": ("clang++", [], []),
    "x86-64 g++ -fno-exceptions -fno-rtti": ("g++", ["-fno-exceptions", "-fno-rtti"], []),
    "x86-64 clang++ -fno-exceptions -fno-rtti": ("clang++", ["-fno-exceptions", "-fno-rtti"], []),
    # A desktop's -march=native: AVX2 and fused multiply-adds, which worldc's -ffp-contract=off leaves
    # unused for a*b + c (under qemu, which emulates them, whatever the machine has).
    "x86-64 g++ -march=haswell (qemu)": ("g++", ["-static", "-march=haswell"], ["qemu-x86_64", "-cpu", "max"]),
    # All three at once, for tests/run.sh: the other compiler, a real-time target's flags, FMA hardware.
    "x86-64 clang++ -fno-exceptions -fno-rtti -march=haswell (qemu)":
        ("clang++", ["-static", "-fno-exceptions", "-fno-rtti", "-march=haswell"], ["qemu-x86_64", "-cpu", "max"]),
    "i386 g++ SSE2 (qemu)": ("g++", [*I386, *I386_SSE2], ["qemu-i386"]),
    "aarch64 g++ (qemu)": ("aarch64-linux-gnu-g++", ["-static"], ["qemu-aarch64"]),
    "armhf g++ (qemu)": ("arm-linux-gnueabihf-g++", ["-static"], ["qemu-arm"]),
}
# What docs/cross-platform.md reports as not giving the same results, or not compiling.
FINDINGS = {
    "i386 g++ x87 (qemu)": ("g++", I386, ["qemu-i386"]),
    "i386 g++ SSE2, Eigen vectorized (qemu)": ("g++", [*I386, "-msse2", "-mfpmath=sse"], ["qemu-i386"]),
    "aarch64 g++ fused multiply-adds (qemu)": ("aarch64-linux-gnu-g++", ["-static", "-ffp-contract=fast"], ["qemu-aarch64"]),
    "x86-64 g++ -march=haswell fused multiply-adds (qemu)":
        ("g++", ["-static", "-march=haswell", "-ffp-contract=fast"], ["qemu-x86_64", "-cpu", "max"]),
}
REFERENCE = "x86-64 g++"
RELATIVE, ABSOLUTE = 1e-12, 1e-9
ULPS, PERTURBATIONS = 2, 4
FIXED = ("t", "time_step")  # columns never perturbed: the time, and the step (0 on the first row)


def sources(plan, folder: Path) -> list[Path]:
    """The world, its CSV driver and the runtime's sources, as `worldc run` compiles them."""
    files = emit.emit_world(plan)
    files["main.cpp"] = emit.emit_driver(plan)
    emit.write_files(folder, files)
    runtime = sorted((ROOT / "runtime" / "src").glob("*.cpp"))
    # The sensors' sources only for a world with sensors (one unit: what the world does not call is
    # compiled for nothing; the refueling world has none).
    if not plan.sensors:
        runtime = [path for path in runtime if not path.name.startswith("sensor_")]
    return [folder / n for n in sorted(files) if n.endswith(".cpp")] + runtime


def inputs(plan, path: Path, steps: int) -> None:
    """A refueling approach: every input column of the world, smooth in time, around 45 deg N at 7600 m."""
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
            elif c.endswith(".delay"):  # a delayed query's run-time delay, within its bound
                value = 0.1 + 0.05 * wave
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


def perturbed(path: Path, out: Path, seed: int) -> None:
    """The CSV at path with every input but FIXED moved by ULPS ulps: all up (seed 0), or each value up
    or down at random."""
    pick = random.Random(seed)
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    head = rows[0]
    moved = [head]
    for row in rows[1:]:
        new = []
        for column, text in zip(head, row):
            value = float(text)
            if column.rsplit(".", 1)[-1] not in FIXED:
                direction = math.inf if seed == 0 or pick.random() < 0.5 else -math.inf
                for _ in range(ULPS):
                    value = math.nextafter(value, direction)
            new.append(repr(value))
        moved.append(new)
    with open(out, "w", newline="") as handle:
        csv.writer(handle).writerows(moved)


def unity(units: list[Path], folder: Path) -> list[Path]:
    """One source that includes every unit (their file-scope names do not collide)."""
    path = folder / "unity.cpp"
    path.write_text("".join(f'#include "{u}"\n' for u in units))
    return [path]


def build(name: str, target: tuple, units: list[Path], folder: Path) -> tuple[Path | None, str | None]:
    compiler, flags, _ = target
    out = folder / (name.replace(" ", "_").replace("/", "_").replace(",", "") + ".exe")
    if shutil.which(compiler) is None:
        return None, f"{compiler} not found (.ci/setup-debian --tests installs the armhf one, --cross every one)"
    command = [compiler, *runner.COMPILE_FLAGS, *flags, "-I", str(folder / "src"), "-I", str(ROOT / "runtime" / "include"),
               "-isystem", runner.eigen_include(), *map(str, units), "-o", str(out)]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        return None, f"does not compile:\n{done.stderr[-3000:]}"
    return out, None


def run(program: Path, target: tuple, csv_in: Path) -> tuple[list[dict] | None, str | None]:
    result = program.with_name(f"{program.stem}-{csv_in.stem}.csv")
    done = subprocess.run([*target[2], str(program), str(csv_in), str(result), csv_in.name], capture_output=True, text=True)
    if done.returncode != 0:
        return None, f"exits {done.returncode}:\n{done.stderr[-2000:]}"
    with open(result) as handle:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(handle)], None


def differences(reference: list[dict], spread: list[dict], other: list[dict]) -> tuple[float, list[str]]:
    """The largest relative difference, and the values beyond the tolerance."""
    worst, bad = 0.0, []
    for k, (a, moved, b) in enumerate(zip(reference, spread, other)):
        for column, x in a.items():
            y = b[column]
            if math.isnan(x) and math.isnan(y):  # a delayed query before its history covers the delay
                continue
            scale = max(abs(x), abs(y))
            if x != y and scale > 0:
                worst = max(worst, abs(x - y) / scale)
            if not abs(x - y) <= max(RELATIVE * scale, ABSOLUTE, moved[column]):
                bad.append(f"row {k + 1} {column}: {x!r} against {y!r} (inputs 2 ulps away move it {moved[column]:.2g})")
    if len(reference) != len(other):
        bad.append(f"{len(other)} rows against {len(reference)}")
    return worst, bad


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--targets", nargs="+", metavar="SUBSTRING", help="only the targets whose names contain one")
    parser.add_argument("--findings", action="store_true", help="also the configurations known to differ")
    parser.add_argument("--control", metavar="SUBSTRING", help="the finding that must differ")
    parser.add_argument("--unity", action="store_true", help="one translation unit per program")
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--keep", metavar="DIR", help="build into DIR and keep it")
    args = parser.parse_args(argv)
    chosen = {n: t for n, t in TARGETS.items() if n != REFERENCE and (not args.targets or any(s in n for s in args.targets))}
    if args.targets and not chosen:
        print(f"no target matches {args.targets}; the targets: {', '.join(TARGETS)}")
        return 2
    known = {n: t for n, t in FINDINGS.items() if args.findings or (args.control and args.control in n)}
    if args.control and not any(args.control in n for n in known):
        print(f"no finding matches {args.control!r}; the findings: {', '.join(FINDINGS)}")
        return 2
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="worldc-cross-"))
    folder.mkdir(parents=True, exist_ok=True)
    try:
        _, plan = pipeline.plan_world(str(WORLD))
        units = sources(plan, folder / "src")
        if args.unity:
            units = unity(units, folder)
        inputs(plan, folder / "in.csv", args.steps)
        for seed in range(PERTURBATIONS):
            perturbed(folder / "in.csv", folder / f"moved{seed}.csv", seed)
        everything = {REFERENCE: TARGETS[REFERENCE], **chosen, **known}
        with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
            built = dict(zip(everything, pool.map(lambda n: build(n, everything[n], units, folder), everything)))
        program, error = built[REFERENCE]
        if error:
            print(f"FAIL {REFERENCE}: {error}")
            return 1
        reference, error = run(program, TARGETS[REFERENCE], folder / "in.csv")
        if error:
            print(f"FAIL {REFERENCE}: {error}")
            return 1
        spread = [{c: 0.0 for c in row} for row in reference]
        for seed in range(PERTURBATIONS):
            moved, error = run(program, TARGETS[REFERENCE], folder / f"moved{seed}.csv")
            if error:
                print(f"FAIL {REFERENCE} on inputs moved by {ULPS} ulps: {error}")
                return 1
            for row, m, r in zip(spread, moved, reference):
                for c in row:
                    row[c] = max(row[c], abs(m[c] - r[c]))
        print(f"{WORLD.name}: {len(reference)} steps, {len(reference[0]) - 1} outputs each, against {REFERENCE}")
        failed = False
        for name in [*chosen, *known]:
            program, error = built[name]
            rows = None
            if not error:
                rows, error = run(program, everything[name], folder / "in.csv")
            if not error:
                worst, bad = differences(reference, spread, rows)
                error = f"{len(bad)} values beyond the tolerance, e.g. {bad[0]}" if bad else None
            if name in known:
                print(f"known {name}: {error or 'agrees'}".splitlines()[0])
                if args.control and args.control in name and (error is None or "beyond the tolerance" not in error):
                    print(f"FAIL the control {name} should differ beyond the tolerance: the comparison cannot tell")
                    failed = True
                continue
            if error:
                print(f"FAIL {name}: {error}")
                failed = True
            else:
                print(f"ok   {name}: largest relative difference {worst:.3g}")
        return 1 if failed else 0
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
