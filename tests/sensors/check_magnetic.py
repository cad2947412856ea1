#!/usr/bin/env python3
"""worldc::sensors::MagneticModel (through magnetic_driver) against NOAA NCEI's 100 published WMM2025 test
values (magnetic_test_values.csv: the field printed to 1e-6 nT, declination and inclination to 0.01 deg).

Each published point is computed twice: by at_geodetic, and by at from its ECEF position (the WGS-84
closed form, here); the ECEF vector, rotated back to NED here, is compared too. The tolerances:
  Y: half a unit of the printed last digit (0.5e-6 nT) plus 1e-8 nT for the roundoff of two
     double-precision implementations (ours and GeographicLib's agree within 1e-10 nT, test_magnetic.cpp);
  X, H, F: 1e-3 nT, and Z: 3e-6 nT. The published X and Z carry an error of their own beyond their
     printing, up to 7.2e-4 nT in X and 2.2e-6 nT in Z: GeographicLib's MagneticModel on the same
     coefficients differs from them by the same amounts as we do (test_magnetic.cpp,
     NoaaTestValuesThroughGeographicLib, checks it). H and F inherit X's (|dH|, |dF| <= |dX| + |dZ|).
  D, I: half a unit of the printed 0.01 deg, plus 1e-6 deg (X's 7.2e-4 nT moves D by < 1e-6 deg).

Then 300 random points and dates (fixed seed) through both entry points must agree within 1e-9 nT
(both paths are the same sums at positions that differ by the nanometres of the geodetic round trip),
and dates outside [2025, 2030] must give NaN.

    /usr/bin/python3 check_magnetic.py --driver build/.../magnetic_driver
Exit 1 beyond a tolerance, printing the worst errors.
"""

import argparse
import csv
import math
import pathlib
import subprocess
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)
NT = 1e-9
TOL_NT = {"x": 1e-3, "y": 0.5e-6 + 1e-8, "z": 3e-6, "h": 1e-3, "f": 1e-3}  # [nT], see above
TOL_DEG = 0.005 + 1e-6       # [deg]
TOL_PATHS_NT = 1e-9          # [nT]: at(ecef) against at_geodetic


def ecef(lat: float, lon: float, h: float) -> np.ndarray:
    """The WGS-84 ECEF position [m] of a geodetic point [rad, rad, m]."""
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
                     (n * (1 - E2) + h) * math.sin(lat)])


def r_ecef_ned(lat: float, lon: float) -> np.ndarray:
    """The columns: north, east, down in ECEF."""
    sp, cp, sl, cl = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return np.array([[-sp * cl, -sl, -cp * cl], [-sp * sl, cl, -cp * sl], [cp, 0.0, -sp]])


def run(driver: str, cases: list[str]) -> np.ndarray:
    out = subprocess.run([driver], input="\n".join(cases) + "\n", capture_output=True, text=True,
                         check=True, timeout=60).stdout
    rows = np.array([[float(v) for v in line.split()] for line in out.splitlines()])
    if rows.shape != (len(cases), 10):
        sys.exit("the driver printed %s results for %d cases" % (rows.shape, len(cases)))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True)
    args = parser.parse_args()
    lines = [l for l in open(HERE / "magnetic_test_values.csv", encoding="ascii") if not l.startswith("#")]
    published = list(csv.DictReader(lines))
    assert len(published) == 100, len(published)
    cases = []
    for p in published:
        lat, lon, h = math.radians(float(p["lat"])), math.radians(float(p["lon"])), 1000 * float(p["alt"])
        cases.append("g %s %.17g %.17g %.17g" % (p["date"], lat, lon, h))
        cases.append("e %s %.17g %.17g %.17g" % ((p["date"],) + tuple(ecef(lat, lon, h))))
    got = run(args.driver, cases)
    worst = {}  # name -> (error, what)

    def note(name: str, error: float, what: str) -> None:
        if not error <= worst.get(name, (-1.0, ""))[0]:
            worst[name] = (error, what)

    for i, p in enumerate(published):
        lat, lon = math.radians(float(p["lat"])), math.radians(float(p["lon"]))
        for path, row in (("at_geodetic", got[2 * i]), ("at", got[2 * i + 1])):
            where = "%s %s km %s %s (%s)" % (p["date"], p["alt"], p["lat"], p["lon"], path)
            ned = row[0:3] / NT
            ned_from_ecef = r_ecef_ned(lat, lon).T @ row[3:6] / NT
            for k, name in enumerate("xyz"):
                note(name + " [nT]", abs(ned[k] - float(p[name])), where)
                note(name + " from ecef [nT]", abs(ned_from_ecef[k] - float(p[name])), where)
            note("h [nT]", abs(row[8] / NT - float(p["h"])), where)
            note("f [nT]", abs(row[9] / NT - float(p["f"])), where)
            note("decl [deg]", abs(math.degrees(row[6]) - float(p["decl"])), where)
            note("incl [deg]", abs(math.degrees(row[7]) - float(p["incl"])), where)

    # Random points and dates: the two entry points agree; dates outside the validity give NaN.
    rng = np.random.default_rng(20250)
    random_cases = []
    for _ in range(300):
        lat = math.asin(rng.uniform(-1, 1))
        lon, h, year = rng.uniform(-math.pi, math.pi), rng.uniform(-1e3, 850e3), rng.uniform(2025, 2030)
        random_cases.append("g %.17g %.17g %.17g %.17g" % (year, lat, lon, h))
        random_cases.append("e %.17g %.17g %.17g %.17g" % ((year,) + tuple(ecef(lat, lon, h))))
    outside = ["g 2024.999 0.5 0.5 0", "e 2030.001 7e6 0 0", "g nan 0.5 0.5 0"]
    random_got = run(args.driver, random_cases + outside)
    paths = np.abs(random_got[0:600:2, 0:6] - random_got[1:600:2, 0:6]).max(axis=1) / NT
    k = int(np.argmax(paths))
    note("at(ecef) - at_geodetic [nT]", float(paths[k]), random_cases[2 * k])
    nan_ok = bool(np.isnan(random_got[600:]).all())

    failed = not nan_ok
    for name, (error, what) in sorted(worst.items()):
        tol = TOL_PATHS_NT if "at(ecef)" in name else TOL_DEG if "deg" in name else TOL_NT[name[0]]
        bad = not error <= tol
        failed |= bad
        print("%-30s worst %.3g (tolerance %.3g) at %s%s" % (name, error, tol, what, "  FAIL" if bad else ""))
    print("dates outside [2025, 2030] and NaN give NaN: %s" % ("yes" if nan_ok else "NO  FAIL"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
