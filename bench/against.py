"""worldc build of the 10,000-frame world against an earlier commit's worldc: no slower?

    /usr/bin/python3 bench/against.py [REV] [--runs N] [-o RESULT.json]

Extracts REV (default c142a5f, the commit before the typed plan of #12) with `git archive` into a
temporary folder, then runs `worldc build --sources 2` of the same synthetic world (bench/synth.py,
10,000 frames, seed 1) with REV's worldc and with this checkout's, alternately, N times each (default
9), and records the CPU time (user + sys, os.wait4) and peak resident memory of each process. Medians,
because the machine may be shared; alternation, so that a change of load touches both alike.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import synth

ROOT = Path(__file__).resolve().parent.parent
BEFORE_THE_TYPED_PLAN = "c142a5f"
FRAMES, SEED, SOURCES = 10000, 1, 2


def measure(worldc: Path, world: Path, output: Path) -> tuple[float, float]:
    """(CPU seconds, peak MiB) of one `worldc build`, which must succeed."""
    shutil.rmtree(output, ignore_errors=True)
    process = subprocess.Popen([str(worldc), "build", str(world), "-o", str(output), "--sources", str(SOURCES)],
                               stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"against: {worldc} build failed")
    return usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("rev", nargs="?", default=BEFORE_THE_TYPED_PLAN)
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("-o", "--output", type=Path, help="write the result as JSON here")
    args = parser.parse_args(argv)
    head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()
    with tempfile.TemporaryDirectory(prefix="worldc-against-") as folder:
        work = Path(folder)
        before = work / "before"
        before.mkdir()
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.rev], capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(before)], input=archive, check=True)
        world = work / f"synth{FRAMES}.world"
        world.write_text(synth.world_text(synth.make_world(FRAMES, SEED), SEED))
        sides = {args.rev: before / "worldc", head: ROOT / "worldc"}
        for worldc in sides.values():  # a first run of each compiles its .pyc files: not measured
            measure(worldc, world, work / "out")
        runs: dict[str, list[tuple[float, float]]] = {name: [] for name in sides}
        for _ in range(args.runs):
            for name, worldc in sides.items():
                runs[name].append(measure(worldc, world, work / "out"))
    result = {"frames": FRAMES, "seed": SEED, "sources": SOURCES, "runs": args.runs, "before": args.rev, "after": head,
              "load_after": open("/proc/loadavg").read().split()[0]}
    for side, name in (("before", args.rev), ("after", head)):
        cpu = [c for c, _ in runs[name]]
        result[side + "_cpu_s"] = statistics.median(cpu)
        result[side + "_cpu_range_s"] = [min(cpu), max(cpu)]
        result[side + "_peak_mib"] = max(m for _, m in runs[name])
    text = json.dumps(result, indent=1)
    if args.output:
        args.output.write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
