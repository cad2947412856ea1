/**
 * \file worldc/sensors/sun.hpp
 * \brief The sun's position in ECEF and its direction, elevation and azimuth
 *   as seen from a point near the Earth, at a given UTC time.
 *
 * Time: POSIX seconds t since 1970-01-01T00:00:00 UTC, leap seconds not
 * counted (every day has 86400 s, as time(2) and astropy's "unix" format).
 * UT1 is taken as UTC, and so is the formulas' time argument (TT or UT1 in
 * the source; TT - UTC < 70 s moves the sun by under 0.001 deg).
 *
 * Axes: ECEF as in geodesy.hpp (the IERS reference pole and meridian);
 * elevation and azimuth in the local NED frame of geodesy.hpp at the point:
 * elevation = asin(-u_down), above the plane normal to the WGS-84 ellipsoid
 * normal through the point, in [-pi/2, pi/2]; azimuth = atan2(u_east,
 * u_north), clockwise from north seen from above, in [0, 2 pi).  Radians,
 * metres.
 *
 * Algorithm (set_time, once per step): the low-precision formulas for the
 * sun of the Astronomical Almanac (section C, "Low-precision formulas for
 * the Sun's coordinates"), with n = JD - 2451545.0 the days from
 * 2000-01-01T12:00:00:
 *
 *     mean longitude   L = 280.460 + 0.9856474 n          [deg, aberration included]
 *     mean anomaly     g = 357.528 + 0.9856003 n          [deg]
 *     ecliptic long.   lambda = L + 1.915 sin g + 0.020 sin 2g   (latitude 0)
 *     obliquity        eps = 23.439 - 0.0000004 n         [deg]
 *     distance         R = 1.00014 - 0.01671 cos g - 0.00014 cos 2g   [au]
 *
 * whose direction in the equator and equinox of date is u = (cos lambda,
 * cos eps sin lambda, sin eps sin lambda) (the Almanac's alpha and delta,
 * stated to 0.01 deg from 1950 to 2050); then the Earth's rotation by the
 * Greenwich mean sidereal time (IAU 1982, S. Aoki et al., Astron.
 * Astrophys. 105, 1982, 359-361, in the form of J. Meeus, "Astronomical
 * Algorithms", 2nd ed., 1998, eq. 12.4: GMST = 280.46061837 +
 * 360.98564736629 n + 0.000387933 T^2 - T^3 / 38710000 deg, T = n / 36525):
 *
 *     u_ecef = Rz(-GMST) u,   position = R * 149597870700 m * u_ecef.
 *
 * The mean sidereal time, not the apparent one, on purpose: lambda has no
 * nutation, so it is a longitude from the mean equinox, and the hour angle
 * GMST - alpha_mean equals GAST - alpha_apparent to within the nutation's
 * small effect on the declination (under 0.003 deg); measured, adding the
 * equation of the equinoxes makes the worst error 0.0135 deg, not 0.0108.
 * Polar motion is neglected (under 0.5 arcsec).  seen_from (cheap: no
 * trigonometry of the time) takes the direction from the point, position -
 * p: the parallax, up to 8.8 arcsec (0.0024 deg) on the ground, is modelled.
 *
 * Accuracy claimed between 1950 and 2050 (sun_valid_from, sun_valid_until):
 * the direction within 0.02 deg of the true (apparent, topocentric) one, the
 * Almanac's 0.01 deg in alpha and in delta (at most 0.0142 deg together)
 * plus 0.004 deg from UT1 = UTC (|UT1 - UTC| < 0.9 s) plus the neglected
 * polar motion, diurnal aberration and TT - UT (0.00015, 0.0001 and 0.001
 * deg).  Elevation within the same, azimuth within it divided by
 * cos(elevation).  Distance within 1e-4 au (the Moon moves the Earth by
 * 4700 km about their barycentre).  Measured against astropy (see
 * docs/sensor-sun.md and tests/sensors/check_sun.py, 5000 cases): the
 * direction within 0.011 deg (mean 0.003 deg), the elevation within 0.0101
 * deg, the distance within 8.7e-5 au.
 * Outside 1950-2050 the formulas still give a result, degrading slowly
 * (within_validity() says which).
 *
 * Not modelled: atmospheric refraction (up to 0.6 deg at the horizon; the
 * elevation is geometric), the sun's disc (the centre only), eclipses and
 * the Earth's shadow, light-time beyond what the Almanac's L contains.
 *
 * No allocation, no static state; a non-finite time gives NaN results.
 **********************************************************************/

#ifndef WORLDC_SENSORS_SUN_HPP
#define WORLDC_SENSORS_SUN_HPP

#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// The sun as seen from a point.
struct SunSeen {
  Vec3 ecef;         ///< unit vector from the point toward the sun's centre, ECEF axes
  double elevation;  ///< above the local horizontal (normal to the WGS-84 ellipsoid) [rad], no
                     ///< refraction
  double azimuth;    ///< clockwise from north, in [0, 2 pi) [rad]
};

/// The algorithm's validity, POSIX seconds (1950-01-01 to 2050-01-01 UTC).
const double sun_valid_from = -631152000.0;
const double sun_valid_until = 2524608000.0;

/// The astronomical unit [m] (IAU 2012 resolution B2, exact).
const double astronomical_unit = 149597870700.0;

/// The sun at one time (see the file comment).
class Sun {
public:
  /// 2000-01-01T12:00:00 UTC (POSIX 946728000).
  Sun();

  /// The time, POSIX seconds since 1970-01-01T00:00:00 UTC (no leap seconds counted): computes the
  /// sun's position (the costly part, once per step).  Any finite time is computed; a non-finite
  /// one makes every result NaN.
  void set_time(double utc);

  /// The time of the last set_time [s, POSIX].
  double time() const { return utc_; }

  /// Whether time() is within [sun_valid_from, sun_valid_until], where the accuracy is claimed.
  bool within_validity() const { return utc_ >= sun_valid_from && utc_ <= sun_valid_until; }

  /// The sun's centre, ECEF [m] (geocentric).
  Vec3 position() const { return position_; }

  /// The unit vector from the Earth's centre toward the sun's centre, ECEF axes.
  Vec3 direction() const { return direction_; }

  /// The sun seen from the point p_ecef [m] (topocentric: the direction from the point, and the
  /// elevation and azimuth in the NED frame of the point's geodetic coordinates).
  SunSeen seen_from(const Vec3& p_ecef) const;

  /// The same, with the NED frame at the point given (R_ecef_ned, columns north, east, down in
  /// ECEF, as geodesy.hpp's rotation_ecef_from_ned of the point's latitude and longitude): no
  /// geodetic conversion, for a caller that already has the frame.
  SunSeen seen_from(const Vec3& p_ecef, const Mat3& R_ecef_ned) const;

private:
  double utc_;
  Vec3 position_;   ///< [m], ECEF
  Vec3 direction_;  ///< unit, ECEF
};

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_SUN_HPP
