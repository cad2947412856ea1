"""`velocity wgs84_rates input` (issue 18): a NED frame's velocity given as the rates of its latitude,
longitude and height. Run end to end and checked against numpy: the velocity in NED and in ECEF axes
(the WGS-84 radii of curvature computed here), the transport rate it drives, and a body that takes it
with `velocity from`. The runtime's conversion itself is checked against GeographicLib
(tests/runtime/test_geodesy.cpp)."""

from __future__ import annotations

import math

import numpy as np

from conftest import euler321, run_csv_rows, transport_rate, wgs84_radii

RATES = """world rates

frame ECEF : RootFrame
    ellipsoid wgs84

frame NED : ECEF
    position         wgs84 input
    orientation      ned
    velocity         wgs84_rates input
    angular_velocity transport_rate

frame Body : NED
    twist_parent     ECEF
    orientation      euler321 input
    velocity         from NED
    angular_velocity input in Body

query v_ned  = velocity of NED relative_to ECEF in NED
query v_ecef = velocity of NED relative_to ECEF in ECEF
query w_ned  = angular_velocity of NED relative_to ECEF in NED
query v_body = velocity of Body relative_to ECEF in Body
"""

COLUMNS = ["NED.position.latitude", "NED.position.longitude", "NED.position.height", "NED.velocity.latitude_rate",
           "NED.velocity.longitude_rate", "NED.velocity.height_rate", "Body.orientation.yaw", "Body.orientation.pitch",
           "Body.orientation.roll", "Body.angular_velocity.x", "Body.angular_velocity.y", "Body.angular_velocity.z"]


def ned_axes(lat: float, lon: float) -> np.ndarray:
    """R_ECEF_NED: north, east and down at (lat, lon), as columns in ECEF."""
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return np.array([[-sl * co, -so, -cl * co], [-sl * so, co, -cl * so], [cl, 0.0, -sl]])


def test_a_velocity_given_as_geodetic_rates(tmp_path, cache):
    rng = np.random.default_rng(1812)
    rows = [[0.1 * k, rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1), rng.uniform(0.0, 12000.0),
             rng.uniform(-4e-5, 4e-5), rng.uniform(-4e-5, 4e-5), rng.uniform(-30.0, 30.0),
             rng.uniform(-3.1, 3.1), rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1), 0.01, -0.02, 0.03] for k in range(30)]
    for row, got in zip(rows, run_csv_rows(tmp_path, cache, RATES, ["t", *COLUMNS], rows)):
        v = dict(zip(COLUMNS, row[1:]))
        lat, lon, h = v["NED.position.latitude"], v["NED.position.longitude"], v["NED.position.height"]
        M, N = wgs84_radii(lat)
        v_ned = np.array([(M + h) * v["NED.velocity.latitude_rate"], (N + h) * math.cos(lat) * v["NED.velocity.longitude_rate"],
                          -v["NED.velocity.height_rate"]])
        transport = transport_rate(lat, h, v_ned)
        R_ned_body = euler321(v["Body.orientation.yaw"], v["Body.orientation.pitch"], v["Body.orientation.roll"])
        for name, want, scale in (("v_ned", v_ned, 1.0), ("v_ecef", ned_axes(lat, lon) @ v_ned, 1.0),
                                  ("w_ned", transport, 1e-5), ("v_body", R_ned_body.T @ v_ned, 1.0)):
            have = np.array([float(got[f"{name}.{c}"]) for c in "xyz"])
            assert np.allclose(have, want, rtol=1e-9, atol=1e-9 * scale), (name, have, want)
