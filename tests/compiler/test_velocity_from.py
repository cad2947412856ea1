"""`velocity from FRAME` (issue 18): a carried NED frame takes its body's velocity instead of a second
input. Run end to end and checked against numpy: the NED frame's origin moves as the body's, and its
transport rate (MOTION-AND-WIND.md §9.3) follows from the body's velocity turned into NED axes."""

from __future__ import annotations

import math

import numpy as np

from conftest import euler321, run_csv_rows, transport_rate

CARRIED = """world carried

frame ECEF : RootFrame
    ellipsoid wgs84

frame TankerNED : ECEF
    position         wgs84 input
    orientation      ned
    velocity         from TankerBody
    angular_velocity transport_rate

frame TankerBody : TankerNED
    twist_parent     ECEF
    orientation      euler321 input
    velocity         input in TankerBody
    angular_velocity input in TankerBody

frame Probe : TankerBody
    position cartesian (12, 1, 0.5) m

query ned_velocity  = velocity of TankerNED relative_to ECEF in TankerNED
query body_velocity = velocity of TankerBody relative_to ECEF in TankerNED
query ned_rate      = angular_velocity of TankerNED relative_to ECEF in TankerNED
query probe_in_ned  = velocity of Probe relative_to TankerNED in TankerNED
"""

COLUMNS = ["TankerNED.position.latitude", "TankerNED.position.longitude", "TankerNED.position.height",
           "TankerBody.orientation.yaw", "TankerBody.orientation.pitch", "TankerBody.orientation.roll",
           "TankerBody.velocity.x", "TankerBody.velocity.y", "TankerBody.velocity.z",
           "TankerBody.angular_velocity.x", "TankerBody.angular_velocity.y", "TankerBody.angular_velocity.z"]


def _rows(count: int):
    rng = np.random.default_rng(18)
    rows = []
    for k in range(count):
        lat, lon, h = rng.uniform(-1.3, 1.3), rng.uniform(-3.1, 3.1), rng.uniform(0.0, 12000.0)
        attitude = [rng.uniform(-3.1, 3.1), rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1)]
        velocity = [rng.uniform(-250.0, 250.0), rng.uniform(-40.0, 40.0), rng.uniform(-30.0, 30.0)]
        rate = [rng.uniform(-0.5, 0.5) for _ in range(3)]
        rows.append([0.1 * k, lat, lon, h, *attitude, *velocity, *rate])
    return rows


def test_a_carried_ned_frame_takes_its_bodys_velocity(tmp_path, cache):
    rows = _rows(30)
    for row, got in zip(rows, run_csv_rows(tmp_path, cache, CARRIED, ["t", *COLUMNS], rows)):
        v = dict(zip(COLUMNS, row[1:]))
        lat, h = v["TankerNED.position.latitude"], v["TankerNED.position.height"]
        R_ned_body = euler321(v["TankerBody.orientation.yaw"], v["TankerBody.orientation.pitch"], v["TankerBody.orientation.roll"])
        v_ned = R_ned_body @ np.array([v[f"TankerBody.velocity.{c}"] for c in "xyz"])
        transport = transport_rate(lat, h, v_ned)
        # The probe relative to the NED frame: the body's rate relative to NED (its own minus the
        # transport rate, both relative to ECEF) about the lever arm, in NED axes.
        omega_body = R_ned_body @ np.array([v[f"TankerBody.angular_velocity.{c}"] for c in "xyz"])
        probe = np.cross(omega_body - transport, R_ned_body @ np.array([12.0, 1.0, 0.5]))
        for name, want, scale in (("ned_velocity", v_ned, 1.0), ("body_velocity", v_ned, 1.0),
                                  ("ned_rate", transport, 1e-5), ("probe_in_ned", probe, 1.0)):
            have = np.array([float(got[f"{name}.{c}"]) for c in "xyz"])
            assert np.allclose(have, want, rtol=1e-9, atol=1e-9 * scale), (name, have, want)
