"""Issue 11, defects 7 and 10: run-time values are validated against their documented domains (query
arguments and `t` included), an accepted row never gives a non-finite output, and a bad CSV header
is described in words. The domains below are those of the reference (dsl/REFERENCE.md §6.3), stated
here again, independently of the compiler's table."""

from __future__ import annotations

import math
import re
import os
import subprocess

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import ROOT, run_worldc_here

from compiler import pipeline
from compiler.cli import runner
from compiler.kinds import domains

REFUELING = ROOT / "examples" / "refueling.world"
UAV = ROOT / "examples" / "uav_camera.world"

BIG = {"length": 1e9, "angle": 1e6, "velocity": 1e5, "angular_velocity": 1e3, "load": 1e12}
# Wind parameters given as inputs in the examples, and the run-time delay of a delayed query ('delayed
# input up_to 0.2 s'): their domains, by column.
WIND = {"probe_in_drogue_then.delay": (0.0, 0.2), "TankerVortices.airspeed": (1.0, 1e5), "TankerPathWake.airspeed": (1.0, 1e5), "ReceiverBowWave.airspeed": (0.0, 1e5), "Turbulence.time_step": (0.0, 1e6),
        "Turbulence.airspeed": (0.0, 1e5), "Breeze.speed": (0.0, 1e5)}
NOMINAL = {"probe_in_drogue_then.delay": 0.1, "latitude": 0.785, "longitude": 0.1745, "height": 7600.0, "TankerVortices.airspeed": 200.0, "TankerPathWake.airspeed": 200.0, "ReceiverBowWave.airspeed": 200.0,
           "Turbulence.time_step": 0.02, "Turbulence.airspeed": 200.0, "Breeze.speed": 5.0, "Body.orientation.w": 1.0,
           "Target.position.range": 100.0, "ray_in_runway.at.range": 50.0, "Drogue.position.x": -25.0, "ReceiverCarriedNED.position.height": 7590.0}


def domain_of(column: str) -> tuple[float, float] | None:
    """The documented domain [low, high] of an input column; None for a quaternion component."""
    if column in WIND:
        return WIND[column]
    last = column.rsplit(".", 1)[1]
    if ".orientation." in column and last in "wxyz":
        return None
    if last == "latitude":
        return (-math.pi / 2, math.pi / 2)
    if last == "height":
        return (-1e6, 1e9)
    if last == "elevation":  # from the x-y plane, issue 18
        return (-math.pi / 2, math.pi / 2)
    if last in ("longitude", "yaw", "pitch", "roll", "azimuth"):
        return (-BIG["angle"], BIG["angle"])
    if ".angular_velocity." in column:
        return (-BIG["angular_velocity"], BIG["angular_velocity"])
    if ".velocity." in column:
        return (-BIG["velocity"], BIG["velocity"])
    if ".given." in column:
        return (-BIG["load"], BIG["load"])
    assert last in ("x", "y", "z", "range", "radius"), column
    return (-BIG["length"], BIG["length"])


def input_columns(world) -> list[str]:
    done = run_worldc_here("describe", str(world))
    assert done.returncode == 0, done.stderr
    return [line.split("  ")[1] for line in done.stdout.splitlines() if line.startswith("input")]


def nominal_row(columns: list[str]) -> dict[str, float]:
    row = {}
    for column in columns:
        last = column.rsplit(".", 1)[-1]
        row[column] = NOMINAL.get(column, NOMINAL.get(last, 0.0))
    return row


def write_csv(path, columns, rows) -> None:
    lines = [",".join(columns)] + [",".join(repr(float(r[c])) for c in columns) for r in rows]
    path.write_text("\n".join(lines) + "\n")


def run(world, tmp_path, cache, text: str | bytes) -> subprocess.CompletedProcess:
    path = tmp_path / "in.csv"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return run_worldc_here("run", str(world), "--inputs", str(path), "-o", str(tmp_path / "out.csv"), env=cache)


def csv_text(columns, rows) -> str:
    return "\n".join([",".join(columns)] + [",".join(str(r[c]) for c in columns) for r in rows]) + "\n"


def refused(world, tmp_path, cache, column, value, message):
    columns = input_columns(world)
    good = nominal_row(columns)
    bad = dict(good, **{column: value})
    done = run(world, tmp_path, cache, csv_text(columns, [good, bad]))
    assert done.returncode == 1, done.stdout[-2000:]
    assert f"in.csv:3: error: {message}" in done.stderr, done.stderr
    return done


# ---- Defect 7: garbage out, exit 0

def test_nan_query_argument(tmp_path, cache):
    refused(REFUELING, tmp_path, cache, "probe_load.given.force.x", "nan", "'probe_load' given.force.x is not finite")


def test_nan_at_range(tmp_path, cache):
    refused(UAV, tmp_path, cache, "ray_in_runway.at.range", "nan", "'ray_in_runway' at.range is not finite")
    refused(UAV, tmp_path, cache, "gimbal_load.at.y", "-inf", "'gimbal_load' at.y is not finite")


@pytest.mark.parametrize("value, what", [("nan", "NaN"), ("inf", "infinite"), ("-inf", "infinite")])
def test_t_nan_inf(tmp_path, cache, value, what):
    refused(UAV, tmp_path, cache, "t", value, f"column 't' is {what}")


def test_spherical_elevation_input_beyond_90_deg_is_refused(tmp_path, cache):
    """Issue 18: a polar angle (2 rad from +z) read as an elevation would put the point far off; refused."""
    refused(UAV, tmp_path, cache, "Target.position.elevation", "2",
            "'Target' position.elevation is outside its domain [-pi/2, pi/2] rad")
    refused(UAV, tmp_path, cache, "ray_in_runway.at.elevation", "-1.5708",
            "'ray_in_runway' at.elevation is outside its domain [-pi/2, pi/2] rad")


def test_field_5_nul_garbage(tmp_path, cache):
    columns = input_columns(UAV)
    good = nominal_row(columns)
    text = csv_text(columns, [good, dict(good, **{"Body.position.x": "5\0garbage"})])
    done = run(UAV, tmp_path, cache, text)
    assert done.returncode == 1
    assert "in.csv:3: error: column 'Body.position.x': '5\\x00garbage' is not a number" in done.stderr, done.stderr


def test_vortex_airspeed_1e_300(tmp_path, cache):
    refused(REFUELING, tmp_path, cache, "TankerVortices.airspeed", "1e-300",
            "'TankerVortices' airspeed is outside its domain [1, 1e5] m/s")


def test_receiver_angular_velocity_z_1e200(tmp_path, cache):
    refused(REFUELING, tmp_path, cache, "ReceiverBody.angular_velocity.z", "1e200",
            "'ReceiverBody' angular_velocity.z is outside its domain [-1e3, 1e3] rad/s")


def test_bounds_themselves_are_accepted_and_finite(tmp_path, cache):
    """Every column at either end of its domain, all at once: accepted, every output finite."""
    for world in (REFUELING, UAV):
        columns = input_columns(world)
        rows = []
        for end in (0, 1):
            row = nominal_row(columns)
            for column in columns:
                domain = domain_of(column) if column != "t" else None
                if domain is not None:
                    row[column] = domain[end]
            rows.append(row)
        done = run(world, tmp_path, cache, csv_text(columns, rows))
        assert done.returncode == 0, done.stderr
        assert_finite(done.stdout or (tmp_path / "out.csv").read_text())


def assert_finite(text: str) -> None:
    """Every output finite, but a delayed query's before its history covers the delay (NaN, §5.1): the
    queries declared `delayed` in the examples."""
    lines = text.splitlines()
    header = lines[0].split(",")
    delayed = {m.group(1) for world in (REFUELING, UAV)
               for m in re.finditer(r"^query\s+(\w+)\s*=.*\bdelayed\b", world.read_text(), re.M)}
    for number, line in enumerate(lines[1:], start=2):
        values = [float(v) for v in line.split(",")]
        bad = [name for name, v in zip(header, values) if not math.isfinite(v) and name.split(".")[0] not in delayed]
        assert not bad, f"output row {number}: {len(bad)} non-finite columns, e.g. {bad[:5]}"


def test_reference_states_every_domain():
    """The reference's table of domains is the compiler's (one table, the checks derive from it)."""
    text = (ROOT / "dsl" / "REFERENCE.md").read_text()
    for domain in domains.DOMAINS.values():
        assert f"| `{domain.name}` | {domain.text} |" in text, domain.name


# ---- The property: every accepted row gives finite outputs; a refused one names its field

def _scalar(low: float, high: float):
    inside = [v for v in (low, high, 0.0, 1.0, -1.0, math.nextafter(high, low), math.nextafter(low, high), high / 2, low / 2)
              if low <= v <= high]
    return st.one_of(st.sampled_from(inside), st.floats(low, high, allow_nan=False),
                     st.floats(max(low, -10.0), min(high, 10.0), allow_nan=False))


_QUATERNIONS = st.one_of(
    st.sampled_from([(1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.5, 0.5, 0.5, 0.5), (-1.0, 0.0, 0.0, 0.0)]),
    st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4).filter(lambda q: sum(c * c for c in q) > 1e-6)
    .map(lambda q: tuple(c / math.sqrt(sum(d * d for d in q)) for c in q)))


def _rows(columns: list[str]):
    """A strategy of one valid row: each column from its domain, quaternions unit."""
    parts = {}
    quaternions = sorted({c.rsplit(".", 1)[0] for c in columns if c != "t" and domain_of(c) is None})
    for column in columns:
        if column == "t":
            parts[column] = st.floats(-1e300, 1e300, allow_nan=False)
        elif domain_of(column) is not None:
            parts[column] = _scalar(*domain_of(column))
    for q in quaternions:
        parts[q] = _QUATERNIONS

    def flatten(drawn):
        row = {}
        for key, value in drawn.items():
            if key in quaternions:
                row.update(zip((f"{key}.{c}" for c in "wxyz"), value))
            else:
                row[key] = value
        return row

    return st.fixed_dictionaries(parts).map(flatten)


def _bad_values(low: float, high: float):
    return st.sampled_from([math.nan, math.inf, -math.inf, math.nextafter(high, math.inf), math.nextafter(low, -math.inf),
                            high + abs(high) + 1, low - abs(low) - 1, 1e300, -1e300])  # low * 2 - 1 is low itself for low = 1


def _program(world, cache, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", cache["XDG_CACHE_HOME"])
    result, plan = pipeline.plan_world(str(world), 1)
    assert plan is not None
    return runner.build_program(plan)


def _expected_message(columns, column: str) -> str:
    element, field = column.split(".", 1)
    if ".orientation." in column and field.rsplit(".", 1)[1] in "wxyz" and domain_of(column) is None:
        field = "orientation"
    return f"'{element}' {field} is "


@pytest.mark.parametrize("world", [REFUELING, UAV], ids=["refueling", "uav_camera"])
def test_property_accepted_rows_are_finite(world, tmp_path, cache, monkeypatch):
    program = _program(world, cache, monkeypatch)
    columns = input_columns(world)
    scalars = [c for c in columns if c != "t" and domain_of(c) is not None]
    path, out = tmp_path / "in.csv", tmp_path / "out.csv"

    @settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck), database=None)
    @given(rows=st.lists(_rows(columns), min_size=1, max_size=40), bad=st.none() | st.tuples(st.sampled_from(scalars), st.data()))
    def check(rows, bad):
        expected = None
        # The steps in time order: a world with a history refuses a step earlier than the last (§5.1).
        rows = [dict(row, t=t) for row, t in zip(rows, sorted(row["t"] for row in rows))]
        if bad is not None:
            column, data = bad
            value = data.draw(_bad_values(*domain_of(column)))
            rows = rows + [dict(rows[-1], **{column: value})]
            expected = (len(rows) + 1, _expected_message(columns, column))
        write_csv(path, columns, rows)
        done = subprocess.run([str(program), str(path), str(out), "in.csv"], capture_output=True, text=True)
        if expected is None:
            assert done.returncode == 0, done.stderr
        else:
            assert done.returncode == 1, f"the bad row was accepted: {bad[0]}"
            line, message = expected
            assert f"in.csv:{line}: error: {message}" in done.stderr, done.stderr
        assert_finite(out.read_text())

    check()


# ---- Defect 10: messages about the CSV header

def _header_and_row(world=UAV):
    columns = input_columns(world)
    return columns, nominal_row(columns)


def test_bom_is_skipped(tmp_path, cache):
    columns, row = _header_and_row()
    plain = run(UAV, tmp_path, cache, csv_text(columns, [row]))
    assert plain.returncode == 0, plain.stderr
    expected = (tmp_path / "out.csv").read_text()
    with_bom = run(UAV, tmp_path, cache, b"\xef\xbb\xbf" + csv_text(columns, [row]).encode())
    assert with_bom.returncode == 0, with_bom.stderr
    assert (tmp_path / "out.csv").read_text() == expected


def test_newline_only_file(tmp_path, cache):
    done = run(UAV, tmp_path, cache, "\n")
    assert done.returncode == 1
    assert "in.csv:1: error: the file has no header, only blank lines: expected 't' and the input columns of 'worldc describe'" in done.stderr, done.stderr


def test_empty_file(tmp_path, cache):
    done = run(UAV, tmp_path, cache, "")
    assert done.returncode == 1 and "in.csv:1: error: the file is empty" in done.stderr, done.stderr


def test_duplicate_column(tmp_path, cache):
    columns, row = _header_and_row()
    done = run(UAV, tmp_path, cache, ",".join(columns + ["Body.position.x"]) + "\n")
    assert done.returncode == 1 and "in.csv:1: error: column 'Body.position.x' is given twice" in done.stderr, done.stderr


def test_column_name_with_a_space(tmp_path, cache):
    columns, row = _header_and_row()
    columns[2] = "Body. position.y"
    done = run(UAV, tmp_path, cache, ",".join(columns) + "\n")
    assert done.returncode == 1
    assert "in.csv:1: error: column 3 of the header, 'Body. position.y', contains a space" in done.stderr, done.stderr


def test_trailing_comma(tmp_path, cache):
    columns, row = _header_and_row()
    done = run(UAV, tmp_path, cache, ",".join(columns) + ",\n")
    assert done.returncode == 1
    assert f"in.csv:1: error: column {len(columns) + 1} of the header has no name (a comma at the end of the line?)" in done.stderr, done.stderr


def test_crlf_line_ends_are_accepted(tmp_path, cache):
    columns, row = _header_and_row()
    plain = run(UAV, tmp_path, cache, csv_text(columns, [row, row]))
    expected = (tmp_path / "out.csv").read_text()
    crlf = run(UAV, tmp_path, cache, csv_text(columns, [row, row]).replace("\n", "\r\n"))
    assert plain.returncode == 0 and crlf.returncode == 0, crlf.stderr
    assert (tmp_path / "out.csv").read_text() == expected


def test_invisible_bytes_in_an_unknown_column_are_shown(tmp_path, cache):
    columns, row = _header_and_row()
    columns[1] = "Body.position.x\x01"
    done = run(UAV, tmp_path, cache, ",".join(columns) + "\n")
    assert done.returncode == 1 and "unknown column 'Body.position.x\\x01'" in done.stderr, done.stderr
