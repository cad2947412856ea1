"""A `turbulence_field` in a world (MOTION-AND-WIND.md §10.5): frozen in the air mass of its frame, so
that turbulence drifting with a steady wind is the field hung on a frame that the mean wind carries;
periodic over its box; made again at a World::reset only for a new seed; its intensities a per-step
scaling. The statistics of the field itself are tested in tests/wind/test_turbulence_field.cpp."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from conftest import run_worldc_here

pytestmark = pytest.mark.compiles

WORLD = """world drift
    earth Earth

frame Earth : RootFrame
frame AirMass : Earth                  # carried by the mean wind: p(t) = p0 + W t
    position cartesian input
frame Probe : Earth
    position cartesian input

wind Mean : Earth
    model    steady
    velocity (10, 3, 0) m/s
wind Turbulence : AirMass
    model    turbulence_field
    spectrum von_karman
    seed     parameter 5
    sigma    input
    scale    (100, 100, 100) m
    points   (32, 16, 8)
    spacing  (8, 8, 8) m

query w     = wind of Probe in Earth from Turbulence
query total = wind of Probe in Earth
"""
MEAN = np.array([10.0, 3.0, 0.0])
COLUMNS = ["t", "AirMass.position.x", "AirMass.position.y", "AirMass.position.z", "Probe.position.x", "Probe.position.y",
           "Probe.position.z", "Turbulence.sigma.x", "Turbulence.sigma.y", "Turbulence.sigma.z"]


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    folder = tmp_path_factory.mktemp("drift")
    (folder / "drift.world").write_text(WORLD)
    return folder / "drift.world"


def _winds(world, rows, cache, *extra) -> np.ndarray:
    folder = world.parent
    with open(folder / "in.csv", "w", newline="") as handle:
        csv.writer(handle).writerows([COLUMNS] + rows)
    done = run_worldc_here("run", str(world), "--inputs", str(folder / "in.csv"), "-o", str(folder / "out.csv"), *extra, env=cache)
    assert done.returncode == 0, done.stderr
    with open(folder / "out.csv") as handle:
        out = list(csv.DictReader(handle))
    return np.array([[float(r[f"{q}.{c}"]) for q in ("w", "total") for c in "xyz"] for r in out])


def _row(t, air, probe, sigma=(1.0, 1.0, 1.0)):
    return [t, *air, *probe, *sigma]


def test_turbulence_drifts_with_the_mean_wind(world, cache):
    """The air mass carried by the wind (AirMass at W t): a fixed probe sees the field at x - W t, and a
    probe that drifts with the air sees the same turbulence all the time (frozen: Taylor's hypothesis)."""
    times = np.linspace(0.0, 20.0, 9)
    x0 = np.array([3.0, -7.0, 2.0])
    carried = _winds(world, [_row(t, MEAN * t, x0) for t in times], cache)
    still = _winds(world, [_row(t, (0, 0, 0), x0 - MEAN * t) for t in times], cache)
    assert np.allclose(carried[:, :3], still[:, :3], rtol=0, atol=1e-12)
    assert np.ptp(carried[:, 0]) > 0.05  # the fixed probe does see the turbulence pass
    assert np.allclose(carried[:, 3:] - carried[:, :3], MEAN, rtol=0, atol=1e-12)  # the total: mean + turbulence
    drifting = _winds(world, [_row(t, MEAN * t, x0 + MEAN * t) for t in times], cache)
    assert np.allclose(drifting[:, :3], drifting[0, :3], rtol=0, atol=1e-12)


def test_the_box_repeats_and_the_intensities_scale(world, cache):
    box = np.array([32 * 8.0, 16 * 8.0, 8 * 8.0])
    x = np.array([11.0, 5.0, -3.0])
    rows = [_row(0, (0, 0, 0), x), _row(1, (0, 0, 0), x + box * np.array([1, -2, 3])),
            _row(2, (0, 0, 0), x, (2.0, 0.5, 0.0))]
    w = _winds(world, rows, cache)
    assert np.allclose(w[1, :3], w[0, :3], rtol=0, atol=1e-12)
    assert np.array_equal(w[2, :3], w[0, :3] * np.array([2.0, 0.5, 0.0]))


def test_a_seed_is_a_field(world, cache):
    """The same seed: the same field, bit for bit; another seed: another field (World::reset makes it;
    that the two are uncorrelated is tests/wind's)."""
    rng = np.random.default_rng(3)
    rows = [_row(k, (0, 0, 0), rng.uniform(-100, 100, 3)) for k in range(40)]
    five = _winds(world, rows, cache)
    assert np.array_equal(_winds(world, rows, cache, "--param", "Turbulence.seed=5"), five)
    six = _winds(world, rows, cache, "--param", "Turbulence.seed=6")
    assert not np.allclose(six[:, :3], five[:, :3], atol=0.05)
