#!/usr/bin/python3
"""docs/performance.md's section on the history of a world (issue 16), from the Google Benchmark results of
bench/history_bench.cpp and bench/vortex_wake_bench.cpp that bench/run.sh writes (history.json,
vortex_wake.json): a delayed query's record and read, and the wake along the tanker's path per step.

    bench/history_wake.py RESULTS     writes RESULTS/sections/4-history-wake.md (bench/report.py includes it)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import sections


def _medians(path: Path) -> dict[str, dict]:
    data = json.loads(path.read_text())
    return {b["run_name"]: b for b in data["benchmarks"] if b.get("aggregate_name") == "median"}, data["context"]


def section(results: Path) -> str:
    history, context = _medians(results / "history.json")
    wake, _ = _medians(results / "vortex_wake.json")
    load = context.get("load_avg", [None])[0]
    lines = ["### The history and the wake along the path (issue 16)", "",
             "`bench/history_bench.cpp` and `bench/vortex_wake_bench.cpp` (in `bench/run.sh`), Release -O2, CPU time, "
             f"the median of five repetitions (load {load:.2f} when they ran).", "",
             "**A delayed query** (`worldc/history.hpp`), for a recorded pose (96 bytes) in a buffer of 7 samples "
             "(the refueling world's camera latency, 0.05 s at 100 Hz) and of 1002 (10 s at 100 Hz):", "",
             "| samples | record, each step | read between two samples (search, lerp, slerp) | read at a sample's time |",
             "| ---: | ---: | ---: | ---: |"]
    for n in (7, 1002):
        push, read, exact = (sections.ns(history[f"history/{what}/{n}"]) for what in ("push", "read", "exact"))
        lines.append(f"| {n} | {push:.1f} ns | {read:.0f} ns | {exact:.0f} ns |")
    lines += ["", "A step records each delayed query's value once (its undelayed query's cost, plus this copy); a read "
              "is a binary search, log2(samples) steps, then one interpolation.", "",
              "**The wake along the tanker's path** (`worldc::wind::VortexWake`): 61 points (a receiver's 60 lifting-line "
              "control points and its drogue) against the nodes kept, and one step's `shed` (the world at 1 kHz, a node "
              "every 0.25 s):", "",
              "| nodes | wake kept | at() of 61 points, Hallock-Burnham | per point and segment | Lamb-Oseen | shed, each step |",
              "| ---: | ---: | ---: | ---: | ---: | ---: |"]
    for n in (40, 120, 240):
        hb, lo, shed = wake[f"wake/at/{n}/0"], wake[f"wake/at/{n}/1"], wake[f"wake/shed/{n}/0"]
        lines.append(f"| {n} | {n * 0.25:g} s | {sections.ns(hb) / 1e3:.1f} µs | {hb['per_segment'] * 1e9:.1f} ns | "
                     f"{sections.ns(lo) / 1e3:.1f} µs | {sections.ns(shed) / 1e3:.2f} µs |")
    per = wake["wake/at/40/0"]["per_segment"] * 1e9
    lines += ["", f"The cost is linear in the nodes, {per:.1f} ns per point and segment. The refueling world's "
              "`TankerPathWake` keeps 15 s (61 nodes): about half the 120-node row, some 50 µs a step for the lifting "
              "line and the drogue; a wake without circulation (its `mass` parameter 0, the default) costs nothing.", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(sections.main(sys.argv, "4-history-wake.md", section, __doc__))
