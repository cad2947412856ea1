"""The sensor queries (dsl/SENSORS.md) through `worldc run`: one world with a sensor of each kind, flown over
random poses near a site, each reading against numpy's independent computation of the same geometry
(the frames' poses from their WGS-84 and Euler inputs, then the sensor's formula as SENSORS.md states
it). The sensors' models themselves are checked against their references (OpenCV, the WMM's test
values and GeographicLib, astropy, GeographicLib's geodesics, closed forms) in tests/sensors/; here,
that the world gives each sensor the right point in the right axes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import euler321, run_csv, run_csv_rows, run_worldc_here

WORLD = """world sensed
    earth ECEF

frame ECEF : RootFrame
    ellipsoid wgs84

frame Ned : ECEF
    position    wgs84 input
    orientation ned

frame Body : Ned
    orientation euler321 input

frame Optics : Body                         # x right, y down, z forward
    position    cartesian (2, 0.5, -0.3) m
    orientation quaternion_wxyz (0.5, 0.5, 0.5, 0.5)

frame Target : Body
    position cartesian input

frame Site : ECEF
    position    wgs84 (45 deg, 7 deg, 300 m)
    orientation ned

frame Runway : Site
    position    cartesian (500, 200, 0) m
    orientation euler321 (30 deg, 0 deg, 0 deg)

camera Cam : Optics
    model  brown_conrady
    fx     900 px
    fy     880 px
    cx     640 px
    cy     360 px
    width  1280 px
    height 720 px
    k1     -0.05
    k2     0.01
    p1     0.001
    p2     -0.002
    k3     0.0005

magnetic_model Wmm : ECEF
    model        wmm2025
    decimal_year input

sun Sun : ECEF
    model almanac
    utc   input

station Vor : Site
    model              vortac
    magnetic_variation 3 deg

station Loc : Runway
    model localizer

station Gs : Runway
    model       glide_slope
    glide_angle 2.8 deg

station Tacan : Body                        # air to air: the station rides on the aircraft
    model              tacan
    magnetic_variation -1 deg

terrain Ground : Site
    model     hill
    height    -100 m
    peak      200 m
    width     800 m
    tolerance 0.001 m
    max_range 50 km

query pixel     = image of Target by Cam
query field     = magnetic_field of Body in Body by Wmm
query field_ned = magnetic_field of Ned in Ned by Wmm
query sun_ned   = sun_direction of Ned in Ned by Sun
query sun_cam   = sun_direction of Optics in Optics by Sun
query glare     = sun_angle of Optics by Sun
query radial    = radial of Body by Vor
query range     = slant_range of Body by Vor
query loc       = localizer_deviation of Body by Loc
query gs        = glide_slope_deviation of Body by Gs
query tacan_bearing = radial of Target by Tacan
query tacan_range   = slant_range of Target by Tacan
query height    = height_above_terrain of Body by Ground
query lidar     = terrain_range of Ned by Ground
"""

COLUMNS = ["t", "Ned.position.latitude", "Ned.position.longitude", "Ned.position.height", "Body.orientation.yaw",
           "Body.orientation.pitch", "Body.orientation.roll", "Target.position.x", "Target.position.y", "Target.position.z",
           "Wmm.decimal_year", "Sun.utc"]
A, F = 6378137.0, 1.0 / 298.257223563
E2 = F * (2 - F)


def ecef(lat: float, lon: float, h: float) -> np.ndarray:
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon), (n * (1 - E2) + h) * math.sin(lat)])


def ned_axes(lat: float, lon: float) -> np.ndarray:
    """R_ECEF_NED: the columns are north, east, down in ECEF."""
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return np.array([[-sl * co, -so, -cl * co], [-sl * so, co, -cl * so], [cl, 0.0, -sl]])


R_BODY_OPTICS = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # optics x, y, z = body y, z, x
SITE = (math.radians(45), math.radians(7), 300.0)


def _rows(count: int) -> list[list[float]]:
    rng = np.random.default_rng(20261225)
    rows = []
    for k in range(count):
        lat = SITE[0] + rng.uniform(-0.002, 0.002)  # within about 15 km of the site
        lon = SITE[1] + rng.uniform(-0.003, 0.003)
        rows.append([k, lat, lon, rng.uniform(400, 3000), rng.uniform(-math.pi, math.pi), rng.uniform(-0.3, 0.3),
                     rng.uniform(-0.5, 0.5), rng.uniform(-50, 200), rng.uniform(-60, 60), rng.uniform(-40, 40),
                     rng.uniform(2025, 2030), rng.uniform(1.7356e9, 1.8934e9)])
    return rows


@pytest.fixture(scope="module")
def flown(tmp_path_factory, cache):
    rows = _rows(40)
    return rows, run_csv_rows(tmp_path_factory.mktemp("sensors"), cache, WORLD, COLUMNS, rows)


def _pose(row):
    """(p_ECEF of O_Body, R_ECEF_Body, R_ECEF_NED) from a row's inputs."""
    lat, lon, h = row[1:4]
    r_ned = ned_axes(lat, lon)
    return ecef(lat, lon, h), r_ned @ euler321(*row[4:7]), r_ned


def _project(p):
    """SENSORS.md §15.1, the camera of WORLD."""
    fx, fy, cx, cy, k1, k2, p1, p2, k3 = 900, 880, 640, 360, -0.05, 0.01, 0.001, -0.002, 0.0005
    x, y = p[0] / p[2], p[1] / p[2]
    r2 = x * x + y * y
    radial = 1 + k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return fx * xd + cx, fy * yd + cy, r2


def test_the_camera_sees_the_target_where_the_pinhole_and_distortion_put_it(flown):
    rows, out = flown
    in_view = 0
    for row, got in zip(rows, out):
        p = R_BODY_OPTICS.T @ (np.array(row[7:10]) - np.array([2, 0.5, -0.3]))
        u, v, r2 = _project(p)
        assert math.isclose(float(got["pixel.range"]), np.linalg.norm(p), rel_tol=1e-12)
        assert float(got["pixel.in_front"]) == (p[2] > 0)
        if p[2] > 0:
            assert abs(float(got["pixel.u"]) - u) < 1e-6 * max(1, abs(u)) and abs(float(got["pixel.v"]) - v) < 1e-6 * max(1, abs(v))
            # the fold-back radius of this lens is far out (r^2 > 6): inside it, in view is inside the image
            if r2 < 5:
                expected = -0.5 <= u < 1279.5 and -0.5 <= v < 719.5
                assert float(got["pixel.in_view"]) == expected, (u, v)
                in_view += expected
        else:
            assert float(got["pixel.in_view"]) == 0
    assert 5 <= in_view < len(rows)  # the cases cover both sides of the image's edges


def test_the_magnetic_field_is_turned_into_the_frames_axes_and_its_elements_agree(flown):
    rows, out = flown
    for row, got in zip(rows, out):
        _, r_body, r_ned = _pose(row)
        ned = np.array([float(got[f"field_ned.{c}"]) for c in ("north", "east", "down")])
        assert np.allclose([float(got[f"field_ned.{c}"]) for c in "xyz"], ned, rtol=0, atol=1e-15)  # NED axes: x, y, z are N, E, D
        body = (r_body.T @ r_ned) @ ned
        assert np.allclose([float(got[f"field.{c}"]) for c in "xyz"], body, rtol=0, atol=1e-13)
        assert 2e-5 < np.linalg.norm(ned) < 7e-5  # tens of microteslas, as everywhere on the Earth
        assert math.isclose(float(got["field.total"]), np.linalg.norm(ned), rel_tol=1e-12)
        assert math.isclose(float(got["field.horizontal"]), math.hypot(ned[0], ned[1]), rel_tol=1e-12)
        assert math.isclose(float(got["field.declination"]), math.atan2(ned[1], ned[0]), abs_tol=1e-12)
        assert math.isclose(float(got["field.inclination"]), math.atan2(ned[2], math.hypot(ned[0], ned[1])), abs_tol=1e-12)
        # 45 N, 7 E (the Alps) in 2025-2030: declination about +3 deg, inclination about +61 deg
        assert 1 < math.degrees(float(got["field.declination"])) < 6
        assert 58 < math.degrees(float(got["field.inclination"])) < 64


def test_the_sun_is_turned_into_the_frames_axes_and_its_angle_is_from_the_boresight(flown):
    rows, out = flown
    for row, got in zip(rows, out):
        _, r_body, r_ned = _pose(row)
        ned = np.array([float(got[f"sun_ned.{c}"]) for c in "xyz"])
        assert math.isclose(np.linalg.norm(ned), 1.0, rel_tol=1e-14)
        assert math.isclose(float(got["sun_ned.elevation"]), math.asin(-ned[2]), abs_tol=1e-9)
        assert math.isclose(float(got["sun_ned.azimuth"]), math.atan2(ned[1], ned[0]) % (2 * math.pi), abs_tol=1e-9)
        # O_Optics is 2 m from O_Ned: the same direction to 1e-11 rad (the sun is 1.5e11 m away)
        cam = (r_body @ R_BODY_OPTICS).T @ r_ned @ ned
        assert np.allclose([float(got[f"sun_cam.{c}"]) for c in "xyz"], cam, rtol=0, atol=1e-9)
        assert math.isclose(float(got["glare"]), math.acos(max(-1.0, min(1.0, cam[2]))), abs_tol=1e-7)


def test_the_radio_aids_measure_from_their_stations(flown):
    rows, out = flown
    site, r_site = ecef(*SITE), ned_axes(*SITE[:2])
    r_runway = r_site @ euler321(math.radians(30), 0, 0)
    runway = site + r_site @ np.array([500.0, 200.0, 0.0])
    for row, got in zip(rows, out):
        p, _, _ = _pose(row)
        n, e, _ = r_site.T @ (p - site)
        assert math.isclose(float(got["radial"]), (math.atan2(e, n) - math.radians(3)) % (2 * math.pi), abs_tol=1e-12)
        assert math.isclose(float(got["range"]), np.linalg.norm(p - site), rel_tol=1e-13)
        x, y, z = r_runway.T @ (p - runway)
        assert math.isclose(float(got["loc"]), math.atan2(y, -x), abs_tol=1e-12)
        assert math.isclose(float(got["gs"]), math.atan2(-z, math.hypot(x, y)) - math.radians(2.8), abs_tol=1e-12)


def test_an_air_to_air_tacan_measures_from_the_aircraft_that_carries_it(flown):
    """A TACAN on the moving Body: the bearing of Target in the NED of the station's own WGS-84 position
    (O_Body, which moves every step), less its variation, and their distance."""
    rows, out = flown
    for row, got in zip(rows, out):
        p, r_body, _ = _pose(row)
        target = p + r_body @ np.array(row[7:10])
        lat, lon = row[1:3]  # O_Body is O_Ned: the station's geodetic position is the row's
        n, e, _ = ned_axes(lat, lon).T @ (target - p)
        assert math.isclose(float(got["tacan_bearing"]), (math.atan2(e, n) + math.radians(1)) % (2 * math.pi), abs_tol=1e-12)
        assert math.isclose(float(got["tacan_range"]), np.linalg.norm(row[7:10]), rel_tol=1e-12)


def _hill(x: float, y: float) -> float:
    return -100.0 + 200.0 * math.exp(-(x * x + y * y) / (2 * 800.0 ** 2))


def test_the_radar_altimeter_and_the_lidar_see_the_hill(flown):
    rows, out = flown
    site, r_site = ecef(*SITE), ned_axes(*SITE[:2])
    for row, got in zip(rows, out):
        p, _, r_ned = _pose(row)
        x, y, z = r_site.T @ (p - site)
        assert math.isclose(float(got["height"]), -z - _hill(x, y), abs_tol=1e-9)
        # the lidar looks down the aircraft's own NED down, in the site's axes: the first root of the gap,
        # bracketed by marching 1 m steps and bisected to 1e-9 m
        d = r_site.T @ r_ned[:, 2]
        start = np.array([x, y, z])
        gap = lambda s: -(start + s * d)[2] - _hill(*(start + s * d)[:2])
        s = 0.0
        while gap(s + 1.0) > 0:
            s += 1.0
        low, high = s, s + 1.0
        while high - low > 1e-9:
            low, high = ((low + high) / 2, high) if gap((low + high) / 2) > 0 else (low, (low + high) / 2)
        assert abs(float(got["lidar"]) - low) <= 0.001 + 1e-9, (got["lidar"], low)


def test_describe_names_each_reading_and_its_unit(tmp_path):
    world = tmp_path / "sensed.world"
    world.write_text(WORLD)
    done = run_worldc_here("describe", str(world))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    for column, unit in (("pixel.u", "px"), ("pixel.in_view", "1"), ("field.total", "T"), ("field.declination", "rad"),
                         ("sun_cam.elevation", "rad"), ("glare", "rad"), ("radial", "rad"), ("range", "m"), ("lidar", "m")):
        assert any(line.startswith(f"output  {column}  {unit}  ") for line in lines), column
    assert any(line.startswith("input  Wmm.decimal_year  1  ") for line in lines)
    assert any(line.startswith("input  Sun.utc  s  ") for line in lines)


@pytest.mark.parametrize("column, value, domain", [("Wmm.decimal_year", 2030.01, "[2025, 2030]"),
                                                   ("Wmm.decimal_year", 2024.99, "[2025, 2030]"),
                                                   ("Sun.utc", 2.6e9, "[-631152000, 2524608000] s")])
def test_a_date_outside_the_models_validity_is_refused(tmp_path, cache, column, value, domain):
    """The WMM2025 is valid from 2025.0 to 2030.0, the Almanac's sun from 1950 to 2050: a step outside
    is refused, naming the sensor and its input, and the world keeps its last valid step."""
    good = _rows(1)[0]
    bad = list(good)
    bad[COLUMNS.index(column)] = value
    done, _ = run_csv(tmp_path, cache, WORLD, COLUMNS, [good, bad])
    assert done.returncode == 1, done.stdout[-2000:]
    element, field = column.split(".", 1)
    assert f"in.csv:3: error: '{element}' {field} is outside its domain {domain}" in done.stderr, done.stderr
