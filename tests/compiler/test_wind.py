"""Wind fields attached to frames: each written in its frame's coordinates, moved and turned with it,
summed over every field (or a named subset) at any point; cost linear in the number of fields; no heap
allocation per step. The models' own numbers are tested against closed forms in tests/wind/."""

from __future__ import annotations

import csv
import math
import subprocess

import numpy as np
import pytest

from compiler.cli import runner
from conftest import CXX98, ROOT, run_cli, run_worldc_here

WORLD = """world windy
    earth Earth

frame Earth : RootFrame
frame Body : Earth
    position    cartesian input
    orientation euler321 input
    velocity         input in Earth
    angular_velocity input in Body
frame Nose : Body
    position cartesian (5, 0, 0) m

wind BodyWind : Body                   # a steady wind written in body axes: it turns with the body
    model    steady
    velocity (10, 0, 0) m/s
wind Vortices : Nose                   # a vortex pair trailing along Nose's x axis
    model       vortex_pair
    profile     lamb_oseen
    span        40 m
    core_radius 2 m
    circulation input
wind Ground : Earth
    model        steady
    speed        4 m/s
    from_azimuth 90 deg

query all      = wind of Body at cartesian input in Earth
query body     = wind of Body at cartesian input in Earth from BodyWind
query rest     = wind of Body at cartesian input in Earth from Vortices Ground
query in_body  = wind of Body at cartesian input in Body
query airflow  = relative_wind of Body in Body
query many     = wind of Body at points in Earth
"""


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    folder = tmp_path_factory.mktemp("windy")
    path = folder / "windy.world"
    path.write_text(WORLD)
    return path


def _run(world, rows, tmp_path, cache):
    header = ["t", "Body.position.x", "Body.position.y", "Body.position.z", "Body.orientation.yaw", "Body.orientation.pitch",
              "Body.orientation.roll", "Body.velocity.x", "Body.velocity.y", "Body.velocity.z", "Body.angular_velocity.x",
              "Body.angular_velocity.y", "Body.angular_velocity.z", "Vortices.circulation"]
    for q in ("all", "body", "rest", "in_body"):
        header += [f"{q}.at.x", f"{q}.at.y", f"{q}.at.z"]
    with open(tmp_path / "in.csv", "w", newline="") as handle:
        csv.writer(handle).writerows([header] + [[row.get(h, 0.0) for h in header] for row in rows])
    done = run_worldc_here("run", str(world), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "out.csv") as handle:
        return list(csv.DictReader(handle))


def _vec(row, name):
    return np.array([float(row[f"{name}.{c}"]) for c in "xyz"])


def lamb_oseen_pair(p, gamma, b0, rc):
    """Two line vortices along x at y = -b0/2 and +b0/2, downwash (+z) between them."""
    total = np.zeros(3)
    for y0, sign in ((-b0 / 2, -1.0), (b0 / 2, 1.0)):
        dy, dz = p[1] - y0, p[2]
        r = math.hypot(dy, dz)
        if r == 0:
            continue
        vt = gamma / (2 * math.pi * r) * (1 - math.exp(-1.25643 * r * r / rc / rc))
        # The right vortex (y0 > 0) turns so that the flow at its inboard side (dy < 0) goes down (+z).
        total += sign * vt * np.array([0.0, dz / r, -dy / r])
    return total


def test_a_body_wind_turns_with_the_body_and_fields_sum(world, tmp_path, cache):
    rows = []
    rng = np.random.default_rng(5)
    for yaw in np.linspace(-3.0, 3.0, 13):
        rows.append({"Body.position.x": rng.uniform(-100, 100), "Body.position.y": rng.uniform(-100, 100), "Body.position.z": -500.0,
                     "Body.orientation.yaw": yaw, "Body.orientation.pitch": rng.uniform(-0.3, 0.3), "Body.orientation.roll": rng.uniform(-0.5, 0.5),
                     "Vortices.circulation": rng.uniform(100, 500),
                     **{f"{q}.at.{c}": v for q in ("all", "body", "rest", "in_body") for c, v in zip("xyz", (-60.0, rng.uniform(-30, 30), rng.uniform(-5, 5)))}})
    # The same point for all four queries of a row, so that their values can be compared.
    for row in rows:
        for q in ("body", "rest", "in_body"):
            for c in "xyz":
                row[f"{q}.at.{c}"] = row[f"all.at.{c}"]
    out = _run(world, rows, tmp_path, cache)
    for row, got in zip(rows, out):
        yaw, pitch, roll = row["Body.orientation.yaw"], row["Body.orientation.pitch"], row["Body.orientation.roll"]
        cy, sy, cp, sp, cr, sr = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch), math.cos(roll), math.sin(roll)
        r = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]) @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]) @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
        at = np.array([row[f"all.at.{c}"] for c in "xyz"])
        body_wind = r @ np.array([10.0, 0.0, 0.0])
        vortices = r @ lamb_oseen_pair(at - np.array([5.0, 0, 0]), row["Vortices.circulation"], math.pi / 4 * 40, 2.0)
        ground = np.array([-4.0 * math.cos(math.pi / 2), -4.0 * math.sin(math.pi / 2), 0.0])
        assert np.allclose(_vec(got, "body"), body_wind, atol=1e-12)
        assert np.allclose(_vec(got, "rest"), vortices + ground, atol=1e-12)
        assert np.allclose(_vec(got, "all"), _vec(got, "body") + _vec(got, "rest"), atol=1e-12)
        assert np.allclose(_vec(got, "all"), body_wind + vortices + ground, atol=1e-12)
        assert np.allclose(_vec(got, "in_body"), r.T @ _vec(got, "all"), atol=1e-12)


def test_relative_wind_subtracts_the_point_velocity(world, tmp_path, cache):
    row = {"Body.velocity.x": 80.0, "Body.velocity.y": -3.0, "Body.velocity.z": 1.0, "Body.position.z": -100.0, "Vortices.circulation": 0.0}
    got = _run(world, [row], tmp_path, cache)[0]
    # Identity attitude: the body wind (10, 0, 0) and the ground wind (0, -4, 0) minus the velocity.
    assert np.allclose(_vec(got, "airflow"), np.array([10.0 - 80.0, -4.0 + 3.0, -1.0]), atol=1e-12)


def test_cost_is_linear_in_the_number_of_fields(tmp_path):
    """Each wind query evaluates each field once: K calls, in straight-line code, for K fields."""
    for k in (1, 2, 4, 8, 16):
        lines = ["world w", "frame A : RootFrame", "    position cartesian input"]
        for i in range(k):
            lines += [f"wind W{i} : A", "    model steady", f"    velocity ({i}, 0, 0) m/s"]
        lines.append("query q = wind of A in A")
        (tmp_path / "w.world").write_text("\n".join(lines) + "\n")
        assert run_cli("build", str(tmp_path / "w.world"), "-o", str(tmp_path / f"out{k}"))[0] == 0
        source = (tmp_path / f"out{k}" / "w.cpp").read_text()
        accessor = source.split("q_type View::q() const", 1)[1].split("\n}\n", 1)[0]
        assert accessor.count(".at(") == k
        assert "for (" not in accessor and "virtual" not in source


ALLOCATIONS = r"""
#include "windy.hpp"
#include <cstdio>
#include <cstdlib>
#include <new>
static unsigned long allocations = 0;
void* operator new(std::size_t size) { ++allocations; void* p = std::malloc(size ? size : 1); if (!p) throw std::bad_alloc(); return p; }
void* operator new[](std::size_t size) { ++allocations; void* p = std::malloc(size ? size : 1); if (!p) throw std::bad_alloc(); return p; }
void operator delete(void* p) throw() { std::free(p); }
void operator delete[](void* p) throw() { std::free(p); }
int main()
{
    windy::World world;
    windy::Inputs inputs;
    worldc::Status status;
    worldc::Point<windy::frame::Body> points[4];
    worldc::WindAt<worldc::PointOf<windy::frame::Body>, windy::frame::Earth> winds[4];
    double sum = 0.0;
    int* probe = new int(1);  // the counter must see this one
    delete probe;
    const unsigned long before = allocations;
    for (int step = 0; step < 100; ++step) {
        inputs.Body.position.x = step;
        inputs.Body.orientation.yaw = 0.01 * step;
        inputs.Vortices.circulation = 300.0;
        const windy::View& view = world.synchronize(inputs, status);
        const worldc::Point<windy::frame::Body> at(-50.0, 3.0, 1.0);
        sum += view.all(at, status).x() + view.body(at, status).y() + view.rest(at, status).z() + view.in_body(at, status).x()
             + view.airflow().y();
        view.many(points, 4, winds, status);
        sum += winds[3].z();
    }
    std::printf("%lu %lu %g\n", before, allocations - before, sum);
    return 0;
}
"""


def test_no_heap_allocation_per_step(world, tmp_path, cache, monkeypatch):
    assert run_cli("build", str(world), "-o", str(tmp_path))[0] == 0
    (tmp_path / "main.cpp").write_text(ALLOCATIONS)
    monkeypatch.setenv("XDG_CACHE_HOME", cache["XDG_CACHE_HOME"])
    archive = runner.runtime_archive()  # worldc run's, compiled once per session; main.cpp's operator new replaces its too
    sources = [str(tmp_path / "main.cpp"), str(tmp_path / "windy.cpp"), str(archive)]
    done = subprocess.run(CXX98 + ["-O1", "-Wno-mismatched-new-delete", "-I", str(tmp_path), *sources, "-o", str(tmp_path / "a.out")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    before, during, _ = subprocess.run([str(tmp_path / "a.out")], capture_output=True, text=True, check=True).stdout.split()
    assert int(before) >= 1  # the counter works
    assert int(during) == 0


GUST = """world gusty
    earth Earth
frame Earth : RootFrame
frame Nose : Earth
    position cartesian input
wind Cs25 : Earth
    model              gust
    gradient           200 ft
    direction          (0, 0, -1)
    start              100 m
    reference_velocity 50 ft/s
    alleviation        0.8
    density            0.6 kg/m^3
query w = wind of Nose in Earth
"""


def test_cs25_gust_is_fixed_in_the_air_and_penetrated_along_x(tmp_path, cache):
    (tmp_path / "gusty.world").write_text(GUST)
    h = 200 * 0.3048
    xs = [0.0, 100.0, 100 + h / 2, 100 + h, 100 + 1.5 * h, 100 + 2 * h, 300.0]
    with open(tmp_path / "in.csv", "w", newline="") as handle:
        csv.writer(handle).writerows([["t", "Nose.position.x", "Nose.position.y", "Nose.position.z"]] + [[i, x, 7.0, -3.0] for i, x in enumerate(xs)])
    done = run_worldc_here("run", str(tmp_path / "gusty.world"), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "out.csv") as handle:
        out = list(csv.DictReader(handle))
    # U_ds = U_ref F_g (H / 350 ft)^(1/6) in EAS, then TAS = EAS sqrt(1.225 / rho).
    u_ds = 50 * 0.3048 * 0.8 * (200 / 350) ** (1 / 6) * math.sqrt(1.225 / 0.6)
    for x, got in zip(xs, out):
        s = x - 100.0
        expected = u_ds / 2 * (1 - math.cos(math.pi * s / h)) if 0 <= s <= 2 * h else 0.0
        assert np.allclose(_vec(got, "w"), [0.0, 0.0, -expected], atol=1e-12), x
    assert math.isclose(-float(out[3]["w.z"]), u_ds, rel_tol=1e-14)  # the peak, at s = H
