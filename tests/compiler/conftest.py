"""Shared helpers of the compiler tests: the repository root and ways to run worldc."""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from compiler import cli  # noqa: E402

EXAMPLES = sorted((ROOT / "examples").glob("*.world"))
WORLDC = str(ROOT / "worldc")
CXX98 = ["g++", "-std=c++98", "-pedantic", "-Wall", "-Wextra", "-Werror", "-I", str(ROOT / "runtime" / "include"), "-isystem", "/usr/include/eigen3"]


def run_cli(*args: str) -> tuple[int, str, str]:
    """worldc in this process: (exit code, stdout, stderr). SystemExit from argparse is an exit code."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(list(args))
        except SystemExit as exit:
            code = exit.code if isinstance(exit.code, int) else 2
    return code, out.getvalue(), err.getvalue()


def run_worldc(*args: str, cwd: Path | None = None, env: dict | None = None) -> subprocess.CompletedProcess:
    """worldc as a user runs it: the launcher in a new process."""
    full_env = dict(os.environ, **(env or {}))
    return subprocess.run([WORLDC, *args], cwd=cwd, env=full_env, capture_output=True, text=True)


@pytest.fixture(scope="session")
def cache(tmp_path_factory) -> dict[str, str]:
    """The environment of a `worldc run` with a compile cache of its own, shared by the whole session:
    the runtime archive is then compiled once, not once per module (entries are keyed by content)."""
    return {"XDG_CACHE_HOME": str(tmp_path_factory.mktemp("cache"))}


@pytest.fixture(params=EXAMPLES, ids=[p.stem for p in EXAMPLES])
def example(request) -> Path:
    return request.param
