"""The CI sample of the fuzz campaign (docs/reliability.md): 700 mutants and 60 random valid worlds
(compiled in batches), about 15 s on 2 cores. Any hang, traceback, unlocated error, accepted world
that fails to build, C++98 compile failure or disagreement with the numpy evaluator fails the test;
the output names each failing case and the command that replays it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

RUN = Path(__file__).resolve().parent / "run.py"


def test_fuzz_ci_sample_finds_no_failure():
    done = subprocess.run([sys.executable, str(RUN), "--mutants", "700", "--valid", "60", "--seed", "20261221",
                           "--jobs", "2", "--seconds", "80", "--alone", "4"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-8000:] + done.stderr[-4000:]
