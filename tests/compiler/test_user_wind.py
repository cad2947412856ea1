"""Wind fields written in C++ by users (`wind_model`, dsl/MOTION-AND-WIND.md §10.6): declared with their
header, type, parameters and inputs, compiled into the world and called directly. The downburst of
examples/downburst.world against the equations of Oseguera and Bowles (NASA TM-100632, 1988), written
here again in numpy from the paper's cylindrical form; a small field of the test's own with every kind of
quantity; a mistake in the user's type named where the user wrote it; the header in worldc run's cache
key and in the FMU's sources."""

from __future__ import annotations

import csv
import functools
import math
import zipfile

import numpy as np
import pytest

from conftest import ROOT, run_cli, run_worldc_here

pytestmark = pytest.mark.compiles

DOWNBURST = ROOT / "examples" / "downburst.world"
BURST_X = -3000.0  # BurstCentre in Airfield (examples/downburst.world)


def oseguera_bowles(x, y, h, radius, depth, eps, peak, intensity):
    """(u_x, u_y, u_z) [m/s] in axes x, y horizontal and z down at height h above the burst's centre: the
    radial outflow u_r = (lam R^2 / 2r)(1 - exp(-r^2/R^2))(exp(-h/z*) - exp(-h/eps)) and the vertical
    w = -lam exp(-r^2/R^2)(eps (exp(-h/eps) - 1) - z* (exp(-h/z*) - 1)) (up), with lam chosen so that the
    largest radial wind, found here numerically over r and h, is `peak`."""
    lam = _scaling(radius, depth, eps, peak)
    r = math.hypot(x, y)
    shape = np.exp(-h / depth) - np.exp(-h / eps)
    u_r = lam * radius ** 2 / (2.0 * r) * (1.0 - math.exp(-(r / radius) ** 2)) * shape if r > 0 else 0.0
    w_up = -lam * math.exp(-(r / radius) ** 2) * (eps * (math.exp(-h / eps) - 1.0) - depth * (math.exp(-h / depth) - 1.0))
    return intensity * np.array([u_r * x / r if r > 0 else 0.0, u_r * y / r if r > 0 else 0.0, -w_up])


@functools.lru_cache(maxsize=None)
def _scaling(radius, depth, eps, peak):
    """lam, from the largest of the radial and vertical shapes found on fine grids (to 1e-11)."""
    rs = np.linspace(1e-6, 4.0, 400001) * radius
    hs = np.linspace(0.0, 10.0 * depth, 400001)
    radial = np.max((1.0 - np.exp(-(rs / radius) ** 2)) / rs) * radius ** 2 / 2.0
    vertical = np.max(np.exp(-hs / depth) - np.exp(-hs / eps))
    return peak / (radial * vertical)


def _run(folder, world, columns, rows, cache, *extra):
    inputs, output = folder / "in.csv", folder / "out.csv"
    with open(inputs, "w", newline="") as handle:
        csv.writer(handle).writerows([columns] + rows)
    done = run_worldc_here("run", str(world), "--inputs", str(inputs), "-o", str(output), *extra, env=cache)
    assert done.returncode == 0, done.stderr
    with open(output) as handle:
        return list(csv.DictReader(handle))


def test_downburst_world_follows_the_published_equations(tmp_path, cache):
    """Along the 3-degree glide path and at random points around the burst, with the intensity input and
    the run-time parameters changed: the world's wind is the paper's, to 1e-9 of the peak."""
    rng = np.random.default_rng(15)
    columns = ["t", "Aircraft.position.x", "Aircraft.position.y", "Aircraft.position.z", "Aircraft.orientation.yaw",
               "Aircraft.orientation.pitch", "Aircraft.orientation.roll", "Burst.intensity"]
    points = [(x, 0.0, x * math.tan(math.radians(3.0))) for x in np.linspace(-9000.0, -200.0, 12)]
    points += [(BURST_X + rng.uniform(-4000, 4000), rng.uniform(-4000, 4000), -rng.uniform(1.0, 800.0)) for _ in range(12)]
    points.append((BURST_X, 0.0, -300.0))  # on the axis: the downdraft alone
    intensities = rng.uniform(0.0, 1.0, len(points))
    rows = [[k, *p, 0.1, -0.05, 0.02, s] for k, (p, s) in enumerate(zip(points, intensities))]
    for settings, values in (((), (1400.0, 280.0, 30.0, 11.0)),
                             (("--param", "Burst.outflow_depth=400", "--param", "Burst.peak_outflow=20"), (1400.0, 400.0, 30.0, 20.0))):
        out = _run(tmp_path, DOWNBURST, columns, rows, cache, *settings)
        for row, (x, y, z), s in zip(out, points, intensities):
            got = np.array([float(row[f"wind_in_airfield.{c}"]) for c in "xyz"])
            want = oseguera_bowles(x - BURST_X, y, -z, *values, s)
            assert np.allclose(got, want, rtol=0.0, atol=1e-9 * values[3]), (x, y, z, got, want)
    peak = max(abs(float(r["wind_in_airfield.x"])) for r in _run(tmp_path, DOWNBURST, columns,
               [[k, BURST_X + d, 0.0, -75.05, 0, 0, 0, 1.0] for k, d in enumerate(np.linspace(-2500, 2500, 201))], cache))
    assert peak == pytest.approx(11.0, rel=1e-3)  # the peak outflow, 75 m up at 1.1209 R


FIELD = """// A field of the test's own: every kind of quantity.
#include <worldc/wind/user_field.hpp>
namespace test_fields {
struct Linear {
  struct Parameters { double length; worldc::Vec3 origin; unsigned long times; };
  struct Inputs { double gain; worldc::Vec3 offset; };
  void set(const Parameters& p) { parameters_ = p; }
  void step(const Inputs& i) { inputs_ = i; }
  worldc::Vec3 at(const worldc::Vec3& x) const {
    return inputs_.gain * double(parameters_.times) * (x - parameters_.origin) / parameters_.length + inputs_.offset;
  }
  Parameters parameters_;
  Inputs inputs_;
};
WORLDC_USER_WIND_FIELD_WITH_INPUTS(test_fields::Linear);
}  // namespace test_fields
"""

WORLD = """world mine
    earth Earth

frame Earth : RootFrame
frame Air : Earth
    position    cartesian (10, 0, 0) m
    orientation euler321 (90, 0, 0) deg
frame Probe : Earth
    position cartesian input

wind_model Linear
    header    "fields/linear.hpp"
    type      "test_fields::Linear"
    parameter length m
    parameter origin vector m
    parameter times  integer
    input     gain   1
    input     offset vector m/s

wind W : Air
    model  Linear
    length parameter 2 km
    origin (1, 2, 3) ft
    times  3
    gain   input
    offset (0.5, 0, 0) m/s

query w = wind of Probe in Earth
query many = wind of Probe at points in Earth
"""


def _mine(tmp_path, header=FIELD):
    (tmp_path / "fields").mkdir(exist_ok=True)
    (tmp_path / "fields" / "linear.hpp").write_text(header)
    world = tmp_path / "mine.world"
    world.write_text(WORLD)
    return world


def _expected(p, gain, length, times=3):
    """The field in Earth's axes: Air is at (10, 0, 0) turned 90 deg about z."""
    r = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # R_Earth_Air
    local = r.T @ (np.asarray(p) - np.array([10.0, 0.0, 0.0]))
    field = gain * times * (local - 0.3048 * np.array([1.0, 2.0, 3.0])) / length + np.array([0.5, 0.0, 0.0])
    return r @ field


def test_every_kind_of_quantity_reaches_the_type_in_si(tmp_path, cache):
    world = _mine(tmp_path)
    done = run_worldc_here("describe", str(world))
    assert "parameter  W.length  m" in done.stdout and "input  W.gain  1" in done.stdout and "input  W.offset.x  m/s" not in done.stdout
    columns = ["t", "Probe.position.x", "Probe.position.y", "Probe.position.z", "W.gain"]
    rows = [[0, 1.0, 2.0, 3.0, 1.0], [1, -40.0, 7.0, 0.5, 2.5]]
    for extra, length in (((), 2000.0), (("--param", "W.length=10"), 10.0)):
        for row, given in zip(_run(tmp_path, world, columns, rows, cache, *extra), rows):
            got = [float(row[f"w.{c}"]) for c in "xyz"]
            assert np.allclose(got, _expected(given[1:4], given[4], length), rtol=1e-14, atol=1e-14), (got, given)
    # the generated code calls the type itself, through the runtime's wrapper: no virtual call
    code, _, err = run_cli("build", str(world), "-o", str(tmp_path / "out"))
    assert code == 0, err
    header = (tmp_path / "out" / "mine.hpp").read_text()
    assert "worldc::wind::UserWindFieldWithInputs<test_fields::Linear> wind_W_;" in header
    assert '#include "fields/linear.hpp"' in header and "virtual" not in header


def test_a_changed_header_is_compiled_again(tmp_path, cache):
    """worldc run's cache is keyed by the header too: a new field is compiled, not the old one reused."""
    world = _mine(tmp_path)
    columns = ["t", "Probe.position.x", "Probe.position.y", "Probe.position.z", "W.gain"]
    rows = [[0, 1.0, 2.0, 3.0, 1.0]]
    _run(tmp_path, world, columns, rows, cache)
    _mine(tmp_path, FIELD.replace("double(parameters_.times)", "2.0 * double(parameters_.times)"))
    row = _run(tmp_path, world, columns, rows, cache)[0]
    assert np.allclose([float(row[f"w.{c}"]) for c in "xyz"], _expected((1.0, 2.0, 3.0), 1.0, 2000.0, times=6), atol=1e-14)


def test_a_type_that_misses_the_interface_is_named_at_its_header(tmp_path, cache):
    """`at` not const: the C++ compiler's error points at the user's header line of the macro and names
    the part of the interface (worldc/wind/user_field.hpp); worldc run says the compile failed."""
    world = _mine(tmp_path, FIELD.replace("worldc::Vec3 at(const worldc::Vec3& x) const {", "worldc::Vec3 at(const worldc::Vec3& x) {"))
    inputs = tmp_path / "in.csv"
    inputs.write_text("t,Probe.position.x,Probe.position.y,Probe.position.z,W.gain\n0,1,2,3,1\n")
    done = run_worldc_here("run", str(world), "--inputs", str(inputs), env=cache)
    assert done.returncode != 0
    line = FIELD.splitlines().index("WORLDC_USER_WIND_FIELD_WITH_INPUTS(test_fields::Linear);") + 1
    assert f"linear.hpp:{line}:" in done.stderr and "user_wind_field_at" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


def test_the_fmu_ships_the_header(tmp_path):
    """The FMU's sources hold the header under the name the generated code includes (no compile here:
    the binary is given)."""
    world = _mine(tmp_path)
    binary = tmp_path / "mine.so"
    binary.write_bytes(b"not a library: only packed")
    code, _, err = run_cli("fmu", str(world), "-o", str(tmp_path / "mine.fmu"), "--binary", str(binary))
    assert code == 0, err
    with zipfile.ZipFile(tmp_path / "mine.fmu") as fmu:
        assert fmu.read("sources/fields/linear.hpp").decode() == FIELD


def test_the_references_complete_example_runs(tmp_path, cache):
    """The header and the declaration of MOTION-AND-WIND.md §10.6, as printed there, in a world: the
    updraft's closed form at a few points."""
    text = (ROOT / "dsl" / "MOTION-AND-WIND.md").read_text(encoding="utf-8")
    section = text[text.index("### 10.6"):text.index("### 10.7")]
    header = section.split("```cpp\n", 1)[1].split("```", 1)[0]
    declarations = section.split("and the .world file:\n\n```world\n", 1)[1].split("```", 1)[0]
    (tmp_path / "thermals").mkdir()
    (tmp_path / "thermals" / "updraft.hpp").write_text(header)
    world = tmp_path / "thermal.world"
    world.write_text("world thermal\n    earth Airfield\n\nframe Airfield : RootFrame\nframe Glider : Airfield\n"
                     "    position cartesian input\n\n" + declarations + "\nquery w = wind of Glider in Airfield\n")
    points = [(0.0, 0.0, -500.0), (120.0, -250.0, -800.0), (300.0, 0.0, -100.0)]
    rows = [[k, *p, 0.5 * (k + 1)] for k, p in enumerate(points)]
    out = _run(tmp_path, world, ["t", "Glider.position.x", "Glider.position.y", "Glider.position.z", "Column.gain"], rows, cache,
               "--param", "Column.peak=3")
    for row, (x, y, _), (_, *_, gain) in zip(out, points, rows):
        want = -3.0 * gain * math.exp(-(x * x + y * y) / 300.0 ** 2)
        assert [float(row[f"w.{c}"]) for c in "xyz"] == pytest.approx([0.0, 0.0, want], abs=1e-12)
