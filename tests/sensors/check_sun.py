#!/usr/bin/python3
"""The sun (worldc/sensors/sun.hpp) against astropy: random times 1950-2050 and random points.

Makes CASES cases with a fixed seed (times uniform over the validity, points on the ground and up to
20 km, a quarter of them above 80 deg of latitude), runs the driver (sun_driver.cpp) on them, and
compares with astropy's sun (get_sun: the apparent geocentric sun, GCRS):
  - position(): the angle between its direction and astropy's ITRS geocentric direction, and the
    distance error;
  - seen_from(): elevation and azimuth against astropy's AltAz at the point (WGS-84 EarthLocation,
    pressure 0: no refraction), and the angle between the ECEF unit vector and the one made from
    astropy's elevation and azimuth in the point's NED frame.
Prints the worst of each and exits 1 beyond the tolerances (below), 0 within.

Tolerances, from the accuracy the header claims: the Almanac's low-precision formulas give alpha and
delta within 0.01 deg each (within 0.0142 deg together), UT1 = UTC adds up to 0.004 deg (0.9 s of the
Earth's rotation), the neglected polar motion, diurnal aberration and TT - UT 0.0014 deg together:
0.02 deg for the directions and the elevation, and for the azimuth times cos(elevation) (the azimuth
itself is ill-conditioned near the zenith). Distance: 1e-4 au, what the formula leaves out added
up: the Earth's motion about the Earth-Moon barycentre (4700 km = 3.1e-5 au), the planets'
perturbations (Venus and Jupiter, about 3e-5 au), the eccentricity's drift over 50 years from 2000
(4.2e-5 per century: 2.1e-5 au) and the rounded and truncated terms (under 5e-6 au).

UT1 in the reference: astropy works offline (auto_download = False): its bundled IERS-B table gives
UT1 - UTC and the polar motion from 1962 to the table's end (2022-11-29 in Debian 12's astropy 5.2.1);
outside it (1950-1962, and after the table's last date) iers_degraded_accuracy = "ignore" makes
astropy hold the table's first or last UT1 - UTC (some |UT1 - UTC| < 0.9 s, as the real one is) and
take the 50-year mean polar motion. So within the table the comparison measures the model's UT1 =
UTC too; outside it, an error of the same size. The warnings silenced, each deliberately: ERFA's
"dubious year" (UTC before 1960, and after the leap-second file's end, has no defined leap seconds;
TT - UTC then moves the sun by far less than the tolerance), astropy's IERSStaleWarning (the bundled
leap-second file has expired; no leap second has been added since 2017) and its notice that the
polar motion defaults to the 50-year mean (above).
"""

import argparse
import subprocess
import sys
import warnings

import numpy as np

CASES = 400
SEED = 20261225
VALID_FROM = -631152000.0   # 1950-01-01T00:00:00 UTC
VALID_UNTIL = 2524608000.0  # 2050-01-01T00:00:00 UTC
AU = 149597870700.0
TOL_ANGLE_DEG = 0.02
TOL_DISTANCE_AU = 1e-4


def make_cases(rng):
    """Times [s, POSIX], latitudes and longitudes [deg], heights [m]."""
    t = rng.uniform(VALID_FROM, VALID_UNTIL, CASES)
    lat = np.degrees(np.arcsin(rng.uniform(-1.0, 1.0, CASES)))
    polar = rng.random(CASES) < 0.25
    lat[polar] = rng.choice([-1.0, 1.0], polar.sum()) * rng.uniform(80.0, 89.9, polar.sum())
    lon = rng.uniform(-180.0, 180.0, CASES)
    h = np.where(rng.random(CASES) < 0.3, 0.0, rng.uniform(0.0, 20000.0, CASES))
    return t, lat, lon, h


def run_driver(driver, t, xyz):
    text = "".join("%.17g %.17g %.17g %.17g\n" % (t[i], *xyz[:, i]) for i in range(len(t)))
    out = subprocess.run([driver], input=text, capture_output=True, text=True, check=True).stdout
    return np.array([[float(v) for v in line.split()] for line in out.splitlines()])


def angle_deg(a, b):
    """Angles between the columns of a and b (3 x N), by atan2 (accurate for small angles)."""
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b, axis=0), axis=0),
                                 np.sum(a * b, axis=0)))


def unit(v):
    return v / np.linalg.norm(v, axis=0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True)
    args = parser.parse_args()

    from astropy.utils import iers
    iers.conf.auto_download = False
    iers.conf.iers_degraded_accuracy = "ignore"
    import astropy.units as u
    from astropy.coordinates import AltAz, EarthLocation, ITRS, get_sun
    from astropy.time import Time
    from astropy.utils.exceptions import AstropyWarning
    from astropy.utils.iers import IERSStaleWarning
    from erfa import ErfaWarning

    t, lat, lon, h = make_cases(np.random.default_rng(SEED))
    loc = EarthLocation.from_geodetic(lon * u.deg, lat * u.deg, h * u.m, ellipsoid="WGS84")
    xyz = np.array([loc.x.to_value(u.m), loc.y.to_value(u.m), loc.z.to_value(u.m)])
    got = run_driver(args.driver, t, xyz)
    if got.shape != (CASES, 8):
        print("sun: the driver printed %s numbers, not (%d, 8)" % (got.shape, CASES))
        return 1

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ErfaWarning)
        warnings.simplefilter("ignore", IERSStaleWarning)
        warnings.filterwarnings("ignore", "Tried to get polar motions", AstropyWarning)
        time = Time(t, format="unix", scale="utc")
        sun = get_sun(time)
        geo = sun.transform_to(ITRS(obstime=time)).cartesian.xyz.to_value(u.m)
        seen = sun.transform_to(AltAz(obstime=time, location=loc, pressure=0 * u.hPa))
        el_ref = seen.alt.to_value(u.rad)
        az_ref = seen.az.to_value(u.rad)

    pos = got[:, 0:3].T
    err_geo = angle_deg(unit(pos), unit(geo))
    err_dist = np.abs(np.linalg.norm(pos, axis=0) - np.linalg.norm(geo, axis=0)) / AU

    # astropy's elevation and azimuth as an ECEF unit vector, in the point's NED frame (geodesy.hpp).
    phi, lam = np.radians(lat), np.radians(lon)
    north = np.array([-np.sin(phi) * np.cos(lam), -np.sin(phi) * np.sin(lam), np.cos(phi)])
    east = np.array([-np.sin(lam), np.cos(lam), np.zeros_like(lam)])
    down = np.array([-np.cos(phi) * np.cos(lam), -np.cos(phi) * np.sin(lam), -np.sin(phi)])
    ned_ref = np.array([np.cos(el_ref) * np.cos(az_ref), np.cos(el_ref) * np.sin(az_ref),
                        -np.sin(el_ref)])
    dir_ref = north * ned_ref[0] + east * ned_ref[1] + down * ned_ref[2]
    err_dir = angle_deg(got[:, 3:6].T, dir_ref)
    err_el = np.degrees(np.abs(got[:, 6] - el_ref))
    daz = np.angle(np.exp(1j * (got[:, 7] - az_ref)))  # wrapped to (-pi, pi]
    err_az = np.degrees(np.abs(daz)) * np.cos(el_ref)
    az_range = bool(np.all((got[:, 7] >= 0) & (got[:, 7] < 2 * np.pi)))
    norm_err = np.max(np.abs(np.linalg.norm(got[:, 3:6], axis=1) - 1))

    failed = False
    for name, err, tol, unit_name in (
            ("position() direction", err_geo, TOL_ANGLE_DEG, "deg"),
            ("position() distance", err_dist, TOL_DISTANCE_AU, "au"),
            ("seen_from() direction", err_dir, TOL_ANGLE_DEG, "deg"),
            ("seen_from() elevation", err_el, TOL_ANGLE_DEG, "deg"),
            ("seen_from() azimuth * cos(el)", err_az, TOL_ANGLE_DEG, "deg")):
        i = int(np.argmax(err))
        bad = not err[i] <= tol  # NaN fails too
        failed |= bad
        print("sun: %-30s worst %.3g %s (tolerance %g; mean %.3g) at t = %.0f, lat %.2f, lon %.2f, "
              "h %.0f%s" % (name, err[i], unit_name, tol, np.mean(err), t[i], lat[i], lon[i], h[i],
                            "  FAILED" if bad else ""))
    if not az_range:
        print("sun: an azimuth outside [0, 2 pi)  FAILED")
        failed = True
    if not norm_err <= 1e-15:
        print("sun: seen_from().ecef not a unit vector (| |u| - 1 | = %g)  FAILED" % norm_err)
        failed = True
    print("sun: %d cases, %s" % (CASES, "FAILED" if failed else "passed"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
