// The sun's position and its direction from a point.  Conventions, formulas, references and
// accuracy: worldc/sensors/sun.hpp.
#include <worldc/sensors/sun.hpp>

#include <worldc/geodesy.hpp>
#include <worldc/numeric.hpp>

#include <cmath>

namespace worldc {
namespace sensors {

namespace {

const double deg = pi / 180.0;
const double j2000_posix = 946728000.0;  // 2000-01-01T12:00:00 UTC, JD 2451545.0
const double seconds_per_day = 86400.0;

// x reduced to [0, 360) degrees before the conversion to radians, so that the sines keep their
// digits (the linear terms reach 18000 deg at the ends of the validity).
double reduced_radians(double degrees) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  return r * deg;
}

// The elevation and azimuth of the unit vector u (ECEF) in the NED frame R_ecef_ned.
SunSeen seen_in(const Vec3& u, const Mat3& R_ecef_ned) {
  const Vec3 ned = R_ecef_ned.transpose() * u;
  SunSeen s;
  s.ecef = u;
  s.elevation = std::atan2(-ned(2), hypot2(ned(0), ned(1)));
  double az = std::atan2(ned(1), ned(0));  // (-pi, pi]
  if (az < 0) az += 2 * pi;
  // -tiny + 2 pi rounds to 2 pi, which is outside [0, 2 pi); NaN stays NaN.
  s.azimuth = az >= 2 * pi ? 0.0 : az;
  return s;
}

}  // namespace

Sun::Sun() : utc_(0.0), position_(Vec3::Zero()), direction_(Vec3::Zero()) {
  set_time(j2000_posix);
}

void Sun::set_time(double utc) {
  utc_ = utc;
  const double n = (utc - j2000_posix) / seconds_per_day;  // days from J2000.0, UT1 = UTC
  const double g = reduced_radians(357.528 + 0.9856003 * n);
  const double lambda = reduced_radians(280.460 + 0.9856474 * n) +
                        (1.915 * std::sin(g) + 0.020 * std::sin(2 * g)) * deg;
  const double eps = (23.439 - 0.0000004 * n) * deg;
  const double r_au = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2 * g);
  // The direction in the mean equator and equinox of date.
  const double sl = std::sin(lambda), cl = std::cos(lambda);
  const double x = cl, y = std::cos(eps) * sl, z = std::sin(eps) * sl;
  // GMST: 360.98564736629 n split as 360 n + 0.98564736629 n, the first a whole number of turns
  // plus 360 times the fraction of n, so that no digits go in the large product.
  const double t = n / 36525.0;
  const double n_frac = n - std::floor(n);
  const double gmst = reduced_radians(280.46061837 + 360.0 * n_frac + 0.98564736629 * n +
                                      (0.000387933 - t / 38710000.0) * t * t);
  // u_ecef = Rz(-gmst) u.
  const double sg = std::sin(gmst), cg = std::cos(gmst);
  direction_ = Vec3(cg * x + sg * y, -sg * x + cg * y, z);
  position_ = (r_au * astronomical_unit) * direction_;
}

SunSeen Sun::seen_from(const Vec3& p_ecef) const {
  const Geodetic g = geodetic_from_ecef(p_ecef);
  Mat3 R_ecef_ned;
  rotation_ecef_from_ned(g.latitude, g.longitude, R_ecef_ned);
  return seen_from(p_ecef, R_ecef_ned);
}

SunSeen Sun::seen_from(const Vec3& p_ecef, const Mat3& R_ecef_ned) const {
  return seen_in((position_ - p_ecef).normalized(), R_ecef_ned);
}

}  // namespace sensors
}  // namespace worldc
