"""Run-time parameters of wind fields (issue 14, part 1): `NAME parameter DEFAULT` in a wind block,
listed by describe, set by `run --param NAME=VALUE` / `--params FILE`, applied by World::reset. The C++
side (reset to a new world's state bit for bit, another seed's statistics, refused sets, no allocation)
is tests/generated/test_reset.cpp and test_no_allocation.cpp."""

from __future__ import annotations

import csv
import math
import subprocess
from pathlib import Path

import pytest

from conftest import ROOT, run_worldc_here

REFUELING = ROOT / "examples" / "refueling.world"


def test_describe_lists_the_parameters_first_with_their_defaults():
    lines = run_worldc_here("describe", str(REFUELING)).stdout.splitlines()
    parameters = [line for line in lines if line.startswith("parameter ")]
    assert lines[:len(parameters)] == parameters
    assert "parameter  Turbulence.seed  1  seed of the field's own random sequence (wind 'Turbulence'), default 7" in parameters
    assert "parameter  Turbulence.sigma.z  m/s  z of intensities (u, v, w) (wind 'Turbulence'), default 0.7" in parameters
    assert "parameter  TankerVortices.mass  kg  aircraft mass M, for circulation M g / (rho V b0) (wind 'TankerVortices'), " \
           "default 120000.0" in parameters


def _rows(path: Path) -> list[dict[str, float]]:
    with open(path) as handle:
        # NaN kept as its text, so that rows compare equal (a delayed query's before it covers its delay)
        return [{k: v if v in ("nan", "-nan") else float(v) for k, v in r.items()} for r in csv.DictReader(handle)]


def _inputs(tmp_path: Path, steps: int = 30) -> Path:
    """Steady flight: every input 0 but the time step, the airspeeds and unit quaternions."""
    columns = [line.split("  ")[1] for line in run_worldc_here("describe", str(REFUELING)).stdout.splitlines()
               if line.startswith("input ") and line.split("  ")[1] != "t"]
    path = tmp_path / "in.csv"
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t"] + columns)
        for k in range(steps):
            row = [0.1 * k]
            for c in columns:
                row.append(0.1 if c.endswith("time_step") else 190.0 if c.endswith("airspeed") else
                           0.78 if c.endswith("latitude") else 7000.0 if c.endswith("height") else
                           190.0 if c.endswith("velocity.x") and "Body" in c else -25.0 if c == "Drogue.position.x" else 0.0)
            writer.writerow(row)
    return path


@pytest.mark.compiles
def test_run_sets_parameters_for_a_run(tmp_path, cache):
    inputs = _inputs(tmp_path)
    outputs = {}
    for name, settings in (("plain", []), ("defaults", ["--param", "Turbulence.seed=7", "--param", "TankerVortices.mass=120000"]),
                           ("seed", ["--param", "Turbulence.seed=8"]), ("heavy", ["--param", "TankerVortices.mass=240000"]),
                           ("dense", ["--param", "ReceiverAero.density=1.1"])):
        done = run_worldc_here("run", str(REFUELING), "--inputs", str(inputs), "-o", str(tmp_path / f"{name}.csv"), *settings, env=cache)
        assert done.returncode == 0, done.stderr
        outputs[name] = _rows(tmp_path / f"{name}.csv")
    assert outputs["defaults"] == outputs["plain"]
    turbulence = [c for c in outputs["plain"][0] if c.startswith("probe_turbulence.")]
    wake = [c for c in outputs["plain"][0] if c.startswith("probe_wake.")]
    # Another seed: other turbulence, the same wake.
    assert any(a[c] != b[c] for a, b in zip(outputs["plain"], outputs["seed"]) for c in turbulence)
    assert all(a[c] == b[c] for a, b in zip(outputs["plain"], outputs["seed"]) for c in wake)
    # Twice the tanker's mass, twice its vortices' circulation: twice the wake at the probe.
    for a, b in zip(outputs["plain"], outputs["heavy"]):
        for c in wake:
            assert math.isclose(b[c], 2.0 * a[c], rel_tol=1e-12, abs_tol=1e-12), c
    # The lifting line's forces are rho V Gamma per strip, its circulation independent of rho: twice the
    # density (an aero element's parameter), twice the delta wrench, the wind unchanged.
    delta = [c for c in outputs["plain"][0] if c.startswith("receiver_delta.")]
    for a, b in zip(outputs["plain"], outputs["dense"]):
        for c in delta:
            assert math.isclose(b[c], 2.0 * a[c], rel_tol=1e-12, abs_tol=1e-9), c
        assert all(a[c] == b[c] for c in wake + turbulence)
    assert any(abs(a[c]) > 1.0 for a in outputs["plain"] for c in delta)
    # A file of settings is the same as the options.
    (tmp_path / "study.params").write_text("# approach 12\nTurbulence.seed = 8   # another realisation\n\n")
    done = run_worldc_here("run", str(REFUELING), "--inputs", str(inputs), "-o", str(tmp_path / "file.csv"),
                      "--params", str(tmp_path / "study.params"), env=cache)
    assert done.returncode == 0, done.stderr
    assert _rows(tmp_path / "file.csv") == outputs["seed"]


@pytest.mark.compiles
def test_a_bad_setting_is_named_and_writes_nothing(tmp_path, cache):
    inputs = _inputs(tmp_path, 3)
    out = tmp_path / "out.csv"
    cases = [
        (["--param", "Turbulence.sead=3"], "--param Turbulence.sead=3: error: world 'refueling' has no parameter 'Turbulence.sead' "
                                          "(did you mean 'Turbulence.seed'?)"),
        (["--param", "Turbulence.seed=2.5"], "--param Turbulence.seed=2.5: error: 'Turbulence.seed' is a whole number from 0, not '2.5'"),
        (["--param", "TankerVortices.mass=heavy"], "--param TankerVortices.mass=heavy: error: 'heavy' is not a number"),
        (["--param", "TankerVortices.mass"], "--param TankerVortices.mass: error: 'TankerVortices.mass' is not NAME=VALUE"),
        (["--param", "Turbulence.seed=1", "--param", "Turbulence.seed=2"], "--param Turbulence.seed=2: error: 'Turbulence.seed' is "
                                                                         "given twice (also at --param Turbulence.seed=1)"),
        # The domain is checked by World::reset, which names the wind and the field.
        (["--param", "Turbulence.sigma.y=-1"], "--param: error: 'Turbulence' sigma.y is outside its domain [0, 1e5] m/s"),
    ]
    for settings, message in cases:
        done = run_worldc_here("run", str(REFUELING), "--inputs", str(inputs), "-o", str(out), *settings, env=cache)
        assert done.returncode == 1 and message in done.stderr, (settings, done.stderr)
        assert "Traceback" not in done.stderr and not out.exists(), settings


@pytest.mark.compiles
def test_ten_thousand_resets_leak_nothing_under_valgrind(tmp_path):
    """bench/reset_memory.cpp on the committed refueling world: 10,000 resets with other seeds and
    masses and every seventh set refused. Natively the resident memory after 100 resets is what it is
    after 10,000; under valgrind's memcheck, every leak kind and any invalid access is an error."""
    from compiler.cli import runner

    archive = runner.runtime_archive()
    program = tmp_path / "reset_memory"
    world = ROOT / "generated" / "refueling"
    subprocess.run(runner._world_command(world, archive) + [str(ROOT / "bench" / "reset_memory.cpp"),
                                                            str(world / "refueling.cpp"), str(archive), "-o",
                                                            str(program)], check=True)

    def counts(line: str) -> dict[str, int]:
        words = line.split()
        return {words[i]: int(words[i + 1]) for i in range(0, len(words) - 1, 2)}

    native = counts(subprocess.run([str(program), "10000"], capture_output=True, text=True, check=True).stdout)
    assert native["resets"] == 10000 and native["refused"] == 1429
    assert native["resident_kib_after_all"] == native["resident_kib_after_100"], native
    checked = subprocess.run(["valgrind", "--quiet", "--leak-check=full", "--show-leak-kinds=all",
                              "--errors-for-leak-kinds=all", "--error-exitcode=1", str(program), "10000"],
                             capture_output=True, text=True, timeout=300)
    assert checked.returncode == 0, checked.stderr[-2000:]
    assert counts(checked.stdout)["resets"] == 10000
