"""Shared helpers of the compiler tests: the repository root and ways to run worldc."""

from __future__ import annotations

import contextlib
import io
import locale
import os
import selectors
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from compiler import cli  # noqa: E402

EXAMPLES = sorted((ROOT / "examples").glob("*.world"))
WORLDC = str(ROOT / "worldc")
CXX98 = ["g++", "-std=c++98", "-pedantic", "-Wall", "-Wextra", "-Werror", "-I", str(ROOT / "runtime" / "include"), "-isystem", "/usr/include/eigen3"]


# The `compiles` marker: a test that runs a C++ compiler (g++, clang++, or `worldc run`, which compiles
# on a cache miss). tests/run.sh --quick leaves them out (-m "not compiles"). A test using the `cache`
# fixture is marked by that; any other marks itself, and a test that runs a compiler unmarked fails, so
# the quick selection cannot drift.
COMPILERS = frozenset({"g++", "clang++", "c++", "gcc", "cc", "clang"})
_compilers_seen: list[str] = []


class _WatchedPopen(subprocess.Popen):
    """subprocess.Popen that notes each compiler or `worldc run` it starts."""

    def __init__(self, args, *rest, **options):
        argv = [args] if isinstance(args, (str, bytes, os.PathLike)) else list(args)
        first = Path(os.fsdecode(argv[0])).name if argv else ""
        if first in COMPILERS or (os.fsdecode(argv[0]) == WORLDC and argv[1:2] == ["run"]):
            _compilers_seen.append(" ".join(os.fsdecode(a) for a in argv[:2]))
        super().__init__(args, *rest, **options)


def pytest_configure(config):
    config.addinivalue_line("markers", "compiles: runs a C++ compiler; tests/run.sh --quick leaves it out")
    subprocess.Popen = _WatchedPopen


def pytest_collection_modifyitems(items):
    for item in items:
        if "cache" in item.fixturenames:
            item.add_marker(pytest.mark.compiles)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_setup(item):
    _compilers_seen.clear()
    yield


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    yield
    if _compilers_seen and item.get_closest_marker("compiles") is None:
        raise AssertionError(f"this test runs a compiler ({_compilers_seen[0]}) but is not marked "
                             "@pytest.mark.compiles: tests/run.sh --quick would run it")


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


def run_worldc_forked(*args: str, env: dict | None = None, timeout: float | None = None) -> subprocess.CompletedProcess:
    """run_worldc's result (exit code, stdout, stderr, subprocess.TimeoutExpired after `timeout` s, the
    process killed) from worldc's main in a child forked from this process, which has worldc imported:
    a process of its own, with real pipes for its standard streams (as the interpreter opens them) and
    `env` added to this one's environment, without the 0.2 s of a new Python and worldc's imports that
    each launcher takes (docs/test-time.md). For the defects' tests, whose every run is a process with
    a time limit. The launcher itself (the shell script, `python3 -P -m compiler`, a hash seed of its
    own) is run_worldc's; with another thread running (a fork keeps only this one) it is run_worldc."""
    if threading.active_count() > 1:
        full_env = dict(os.environ, **(env or {}))
        return subprocess.run([WORLDC, *args], env=full_env, capture_output=True, text=True, timeout=timeout)
    if args[:1] == ("run",):
        _compilers_seen.append(f"{WORLDC} run")  # what the launcher's Popen would have noted
    pipes = [os.pipe() for _ in range(3)]  # stdin, stdout, stderr
    pid = os.fork()
    if pid == 0:  # the child: ends in os._exit, never returns into the test session
        code = 1
        try:
            for target, fd in zip((0, 1, 2), (pipes[0][0], pipes[1][1], pipes[2][1])):
                os.dup2(fd, target)
            for read, write in pipes:
                os.close(read)
                os.close(write)
            os.environ.update(env or {})
            streams = [(sys.__stdin__, "r"), (sys.__stdout__, "w"), (sys.__stderr__, "w")]
            sys.stdin, sys.stdout, sys.stderr = (
                io.TextIOWrapper(io.FileIO(fd, mode, closefd=False), encoding=like.encoding, errors=like.errors,
                                 line_buffering=fd == 2) for fd, (like, mode) in enumerate(streams))
            try:
                code = cli.main(list(args))  # what `python3 -m compiler` passes to sys.exit
            except SystemExit as exit:  # argparse's usage errors, as the interpreter ends on them
                code = exit.code if isinstance(exit.code, int) or exit.code is None else 1
                if not isinstance(exit.code, (int, type(None))):
                    print(exit.code, file=sys.stderr)
            code = 0 if code is None else code
            try:
                sys.stdout.flush()
            except OSError:
                code = 120  # the interpreter's status when it cannot flush stdout at exit
            sys.stderr.flush()
        except BaseException:  # a traceback, as the interpreter prints it
            import traceback

            traceback.print_exc()
            sys.stderr.flush()
        finally:
            os._exit(code)
    for fd in (pipes[0][0], pipes[1][1], pipes[2][1], pipes[0][1]):
        os.close(fd)  # the child has them; stdin: nothing to read
    output = {pipes[1][0]: [], pipes[2][0]: []}
    deadline = None if timeout is None else time.monotonic() + timeout
    with selectors.DefaultSelector() as selector:
        for fd in output:
            selector.register(fd, selectors.EVENT_READ)
        while selector.get_map():
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                for fd in output:
                    os.close(fd)
                raise subprocess.TimeoutExpired([WORLDC, *args], timeout)
            for key, _ in selector.select(left):
                data = os.read(key.fd, 65536)
                if data:
                    output[key.fd].append(data)
                else:
                    selector.unregister(key.fd)
                    os.close(key.fd)
    _, status = os.waitpid(pid, 0)
    # decoded as subprocess.run(text=True) does: the locale's encoding, universal newlines
    encoding = locale.getpreferredencoding(False)
    out, err = (b"".join(output[pipes[k][0]]).decode(encoding).replace("\r\n", "\n").replace("\r", "\n") for k in (1, 2))
    return subprocess.CompletedProcess([WORLDC, *args], os.waitstatus_to_exitcode(status), out, err)


def run_worldc_here(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    """run_worldc's result (exit code, stdout, stderr) from worldc's main in this process, as run_cli
    runs it, with `env` set meanwhile: without the 0.2 s of a new Python and worldc's imports that each
    launcher takes (docs/test-time.md). For what worldc computes and reports; what only the launcher
    does (a new process, its working directory and hash seed, real pipes, devices and stdout) stays
    with run_worldc (test_cli, test_generated, test_defects_frontend and _redteam, test_fmu, ...)."""
    saved = {name: os.environ.get(name) for name in env or {}}
    os.environ.update(env or {})
    try:
        code, out, err = run_cli(*args)
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
    return subprocess.CompletedProcess([WORLDC, *args], code, out, err)


@pytest.fixture(scope="session")
def cache(tmp_path_factory) -> dict[str, str]:
    """The environment of a `worldc run` with a compile cache of its own, shared by the whole session:
    the runtime archive is then compiled once, not once per module (entries are keyed by content).
    WORLDC_TEST_CACHE (tests/run.sh): that folder, its worldc cache emptied first, so that the fuzz
    sample after this session links the runtime archive compiled here instead of compiling its own."""
    shared = os.environ.get("WORLDC_TEST_CACHE")
    if shared:
        import shutil

        shutil.rmtree(Path(shared) / "worldc", ignore_errors=True)  # a session starts from an empty cache
        Path(shared).mkdir(parents=True, exist_ok=True)
        return {"XDG_CACHE_HOME": shared}
    return {"XDG_CACHE_HOME": str(tmp_path_factory.mktemp("cache"))}


@pytest.fixture(scope="session")
def cxx98_eigen(tmp_path_factory) -> list[str]:
    """Flags to add to CXX98 (and nothing else: GCC refuses a precompiled header built with other
    options, and -Winvalid-pch with -Werror makes that an error) for a unit that starts from
    <Eigen/Core> precompiled once per session, instead of parsing it in each of some twenty syntax
    checks. It hides no missing include: generated code names nothing of Eigen (the checks that use
    this assert it), it reaches Eigen through worldc/types.hpp, whose first include is <Eigen/Core>,
    and each runtime header compiles alone in the C++ build's header checks."""
    shared = os.environ.get("WORLDC_TEST_CACHE")  # tests/run.sh: the fuzz sample after it takes it too
    folder = Path(shared) / "cxx98-eigen" if shared else tmp_path_factory.mktemp("cxx98-eigen")
    folder.mkdir(parents=True, exist_ok=True)
    header = folder / "eigen_core.hpp"
    header.write_text("#include <Eigen/Core>\n")
    subprocess.run(CXX98 + ["-x", "c++-header", str(header), "-o", f"{header}.gch"], check=True)
    return ["-include", str(header), "-Winvalid-pch"]


@pytest.fixture(params=EXAMPLES, ids=[p.stem for p in EXAMPLES])
def example(request) -> Path:
    return request.param


def euler321(yaw: float, pitch: float, roll: float):
    """R_parent_frame of aerospace 3-2-1 Euler angles (dsl/REFERENCE.md §3.2), by numpy, for the tests'
    independent computations."""
    import math

    import numpy as np

    cy, sy, cp, sp, cr, sr = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch), math.cos(roll), math.sin(roll)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1.0]])
    ry = np.array([[cp, 0, sp], [0, 1.0, 0], [-sp, 0, cp]])
    rx = np.array([[1.0, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def wgs84_radii(latitude: float) -> tuple[float, float]:
    """(M, N): the meridian and prime-vertical radii of curvature of WGS-84 at a geodetic latitude [m],
    for the tests' independent computations."""
    import math

    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2.0 - f)
    w = math.sqrt(1.0 - e2 * math.sin(latitude) ** 2)
    return a * (1.0 - e2) / w ** 3, a / w


def transport_rate(latitude: float, height: float, v_ned):
    """Omega(NED/ECEF) in NED axes from the velocity in NED axes (MOTION-AND-WIND.md §9.3), by numpy."""
    import math

    import numpy as np

    M, N = wgs84_radii(latitude)
    return np.array([v_ned[1] / (N + height), -v_ned[0] / (M + height), -v_ned[1] * math.tan(latitude) / (N + height)])


def run_csv(folder: Path, cache: dict, world: str, columns: list[str], rows: list) -> tuple[subprocess.CompletedProcess, Path]:
    """`worldc run` of the world text over a CSV of `columns` and `rows`, in `folder` (in this process:
    run_worldc_here): its result and the output file (read it with csv.DictReader when the run
    succeeded)."""
    import csv

    path = folder / "w.world"
    path.write_text(world)
    inputs, output = folder / "in.csv", folder / "out.csv"
    with open(inputs, "w", newline="") as handle:
        csv.writer(handle).writerows([columns] + rows)
    return run_worldc_here("run", str(path), "--inputs", str(inputs), "-o", str(output), env=cache), output


def run_csv_rows(folder: Path, cache: dict, world: str, columns: list[str], rows: list) -> list[dict[str, str]]:
    """`run_csv` that must succeed: its output rows, one for each input row."""
    import csv

    done, output = run_csv(folder, cache, world, columns, rows)
    assert done.returncode == 0, done.stderr
    with open(output) as handle:
        out = list(csv.DictReader(handle))
    assert len(out) == len(rows)
    return out
