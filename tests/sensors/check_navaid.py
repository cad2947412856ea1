#!/usr/bin/python3
"""worldc::sensors::Station (worldc/sensors/navaid.hpp) against independent references.

Random cases with a fixed seed: stations anywhere on the Earth (uniform on the sphere) from -100 m
to 12 km high (ground beacons and airborne TACAN), points up to 400 km away along the geodesic
(GeographicLib's Direct) and 0 to 15 km high, variations in [-pi, pi), glide angles in [2, 6] deg,
ILS points around the antennas.  The driver (navaid_driver.cpp) gets ECEF positions that numpy
computes from the geodetic ones (closed form); its results are compared with:

- radial and azimuth, against numpy's exact NED azimuth: the ECEF offset's north and east
  components in the station's NED.  The two compute the same thing from the same doubles, so the
  tolerance is rounding: a few eps of |d| in the components over the horizontal distance d_h
  (3 eps from the dot products, 5 eps from the tilt of the normal that the runtime's reverse
  geodetic conversion leaves, 6 nm over 6.4e6 m), plus a few ulps of 2 pi from the wraps:
      eps (8 |d| / d_h + 32).
- radial, against GeographicLib's geodesic azimuth (Geodesic.WGS84.Inverse from the station to
  the point's foot point, 'azi1', minus the variation).  That is not the same angle (the header's
  file comment, docs/sensor-navaid.md): the normal section through the station's normal leaves at
  (e'^2 / 12) (s / N)^2 cos^2(phi) sin(2 alpha) from the geodesic, and the point at the height h
  above its foot point is seen turned by -(e'^2 h / (2 N)) cos^2(phi) sin(2 alpha) (the skew of
  the normals).  With N >= a, cos^2 <= 1, |sin 2 alpha| <= 1, s <= 400 km and h <= 15 km the
  difference is at most B = e'^2 (h_max / (2 a) + (s_max / a)^2 / 12) = 1.013e-5 rad, to first
  order: the terms left out are smaller by O(s / N) = 0.063 or O(e^2), so the tolerance is 1.1 B.
  Each case is also checked against the first-order difference itself, within 0.1 of its bound
  e'^2 (h / (2 N) + (s / N)^2 / 12) (the same neglected orders), plus the rounding above.
- slant range, against numpy's norm of the ECEF offset: the same offset, two orders of summation
  and roundings of the squares and root, within 4 eps of the range.
- localizer and glide-slope deviations, against numpy's arctan2 and hypot of the same coordinates:
  one or two ulps of the angle from each side, within 4 eps pi.

Prints the worst error of each and its tolerance; exits 1 when one is exceeded.
"""

from __future__ import annotations

import argparse
import subprocess
import sys

import numpy as np
from geographiclib.geodesic import Geodesic

EPS = np.finfo(float).eps
A = Geodesic.WGS84.a
F = Geodesic.WGS84.f
E2 = F * (2 - F)
EP2 = E2 / (1 - E2)

S_MAX = 400e3  # [m] geodesic distance of the point's foot point from the station's
H_MAX = 15e3  # [m] the point's height


def ecef(lat: np.ndarray, lon: np.ndarray, h: np.ndarray) -> np.ndarray:
    """ECEF [m] of geodetic latitude, longitude [rad] and height [m] (WGS-84 closed form)."""
    n = A / np.sqrt(1 - E2 * np.sin(lat) ** 2)
    return np.stack([(n + h) * np.cos(lat) * np.cos(lon), (n + h) * np.cos(lat) * np.sin(lon),
                     (n * (1 - E2) + h) * np.sin(lat)], axis=1)


def wrap_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a - b wrapped to [-pi, pi)."""
    return (a - b + np.pi) % (2 * np.pi) - np.pi


def make_cases(count: int, seed: int) -> dict[str, np.ndarray]:
    """The random stations, points, settings and ILS points, and the geodesic references."""
    rng = np.random.default_rng(seed)
    lat_s = np.degrees(np.arcsin(rng.uniform(-1, 1, count)))
    lon_s = rng.uniform(-180, 180, count)
    h_s = rng.uniform(-100, 12e3, count)
    s = rng.uniform(0, S_MAX, count)
    azi = rng.uniform(-180, 180, count)
    h_p = rng.uniform(0, H_MAX, count)
    lat_p = np.empty(count)
    lon_p = np.empty(count)
    azi1 = np.empty(count)
    for i in range(count):
        direct = Geodesic.WGS84.Direct(lat_s[i], lon_s[i], azi[i], s[i])
        lat_p[i], lon_p[i] = direct["lat2"], direct["lon2"]
        azi1[i] = Geodesic.WGS84.Inverse(lat_s[i], lon_s[i], lat_p[i], lon_p[i])["azi1"]
    # ILS points: three in four on an approach (x < 0, within 3 km of the course line, below 3 km),
    # the others anywhere within 20 km of the antenna (abeam, behind, below).
    approach = rng.uniform(0, 1, count) < 0.75
    ils = np.where(approach[:, None],
                   np.stack([rng.uniform(-40e3, 0, count), rng.uniform(-3e3, 3e3, count),
                             rng.uniform(-3e3, 0, count)], axis=1),
                   rng.uniform(-20e3, 20e3, (count, 3)))
    return {
        "lat_s": np.radians(lat_s), "lon_s": np.radians(lon_s), "h_s": h_s,
        "lat_p": np.radians(lat_p), "lon_p": np.radians(lon_p), "h_p": h_p, "s": s,
        "azi1": np.radians(azi1),
        "station": ecef(np.radians(lat_s), np.radians(lon_s), h_s),
        "point": ecef(np.radians(lat_p), np.radians(lon_p), h_p),
        "variation": rng.uniform(-np.pi, np.pi, count),
        "glide": np.radians(rng.uniform(2, 6, count)),
        "ils": ils,
    }


def run_driver(driver: str, c: dict[str, np.ndarray]) -> np.ndarray:
    """The driver's five results per case."""
    rows = np.column_stack([c["station"], c["point"], c["variation"], c["glide"], c["ils"]])
    text = "".join(" ".join(f"{v:.17g}" for v in row) + "\n" for row in rows)
    out = subprocess.run([driver], input=text, capture_output=True, text=True, check=True).stdout
    result = np.array([[float(v) for v in line.split()] for line in out.splitlines()])
    if result.shape != (len(rows), 5):
        raise SystemExit(f"check_navaid: the driver printed {result.shape}, expected {(len(rows), 5)}")
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True)
    parser.add_argument("--cases", type=int, default=600)
    parser.add_argument("--seed", type=int, default=17)
    args = parser.parse_args()

    c = make_cases(args.cases, args.seed)
    radial, azimuth, slant, loc, gs = run_driver(args.driver, c).T
    failed = False

    def report(name: str, error: np.ndarray, tolerance: np.ndarray | float, unit: str) -> None:
        nonlocal failed
        ratio = np.abs(error) / tolerance
        i = int(np.argmax(ratio))
        tol = tolerance if np.isscalar(tolerance) else tolerance[i]
        bad = not np.all(ratio <= 1)  # NaN fails
        failed |= bad
        print(f"{'FAIL' if bad else 'ok  '} {name}: worst |error| {np.max(np.abs(error)):.3g} {unit}, "
              f"worst error/tolerance {ratio[i]:.3g} (case {i}: error {error[i]:.3g}, tolerance {tol:.3g})")

    # The exact NED azimuth (numpy), from the station's geodetic latitude and longitude.
    d = c["point"] - c["station"]
    sp, cp = np.sin(c["lat_s"]), np.cos(c["lat_s"])
    sl, cl = np.sin(c["lon_s"]), np.cos(c["lon_s"])
    north = -sp * cl * d[:, 0] - sp * sl * d[:, 1] + cp * d[:, 2]
    east = -sl * d[:, 0] + cl * d[:, 1]
    ned = np.arctan2(east, north)
    d_norm = np.linalg.norm(d, axis=1)
    rounding = EPS * (8 * d_norm / np.hypot(north, east) + 32)
    for name, value in (("radial", radial), ("azimuth", azimuth)):
        inside = (value >= 0) & (value < 2 * np.pi)
        if not np.all(inside):
            failed = True
            print(f"FAIL {name}: {np.count_nonzero(~inside)} results outside [0, 2 pi)")
    report("azimuth vs numpy's exact NED azimuth", wrap_difference(azimuth, ned), rounding, "rad")
    report("radial vs numpy's exact NED azimuth - variation",
           wrap_difference(radial, ned - c["variation"]), rounding, "rad")

    # GeographicLib's geodesic azimuth: within the bound of the two angles' difference.
    n_s = A / np.sqrt(1 - E2 * sp**2)
    bound = EP2 * (H_MAX / (2 * A) + (S_MAX / A) ** 2 / 12)
    geodesic = wrap_difference(radial, c["azi1"] - c["variation"])
    report(f"radial vs GeographicLib's geodesic azimuth - variation (bound B = {bound:.4g} rad, "
           "tolerance 1.1 B)", geodesic, 1.1 * bound, "rad")
    first_order = EP2 * cp**2 * np.sin(2 * c["azi1"]) * ((c["s"] / n_s) ** 2 / 12 - c["h_p"] / (2 * n_s))
    report("  the same, less the first-order difference (tolerance 0.1 of its bound)",
           geodesic - first_order,
           0.1 * EP2 * (c["h_p"] / (2 * n_s) + (c["s"] / n_s) ** 2 / 12) + rounding, "rad")
    print(f"     the NED and geodesic azimuths differ by up to {np.max(np.abs(wrap_difference(ned, c['azi1']))):.3g} "
          f"rad ({np.degrees(np.max(np.abs(wrap_difference(ned, c['azi1'])))) * 3600:.2f} arc seconds) here")

    exact_range = np.linalg.norm(ecef(c["lat_p"], c["lon_p"], c["h_p"]) - ecef(c["lat_s"], c["lon_s"], c["h_s"]),
                                 axis=1)
    report("slant range vs numpy", slant - exact_range, 4 * EPS * np.maximum(exact_range, 1e-300), "m")

    x, y, z = c["ils"].T
    report("localizer vs numpy", wrap_difference(loc, np.arctan2(y, -x)), 4 * EPS * np.pi, "rad")
    report("glide slope vs numpy", gs - (np.arctan2(-z, np.hypot(x, y)) - c["glide"]), 4 * EPS * np.pi, "rad")

    print(f"check_navaid: {args.cases} cases, seed {args.seed}: {'FAILED' if failed else 'passed'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
