"""What the writers of docs/performance.md's sections share (bench/history_wake.py, bench/sensors.py): a
Google Benchmark result's CPU time in ns, and the command line that writes RESULTS/sections/NAME."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable


def ns(b: dict) -> float:
    """A benchmark's CPU time per iteration [ns]."""
    return b["cpu_time"] * {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]


def main(argv: list[str], name: str, section: Callable[[Path], str], usage: str) -> int:
    """`WRITER RESULTS`: writes section(RESULTS) into RESULTS/sections/NAME (bench/report.py includes it)."""
    if len(argv) != 2:
        print(usage, file=sys.stderr)
        return 2
    results = Path(argv[1])
    out = results / "sections" / name
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(section(results), encoding="utf-8")
    return 0
