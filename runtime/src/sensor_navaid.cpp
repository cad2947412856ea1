// Radio navigation aids (VOR, DME, TACAN, ILS) as geometry.  Conventions, the reference and what is
// not modelled: worldc/sensors/navaid.hpp.
#include <worldc/sensors/navaid.hpp>

#include <cmath>

#include <worldc/geodesy.hpp>
#include <worldc/numeric.hpp>

namespace worldc {
namespace sensors {

namespace {

// Named after the sensor: the runtime may be one unity unit (its sources share no file-scope name).
const double navaid_two_pi = 2 * pi;

// angle wrapped to [0, 2 pi): fmod keeps the sign of its argument, and a tiny negative remainder
// plus 2 pi rounds to 2 pi itself, which belongs to 0.
double navaid_wrap(double angle) {
  double a = std::fmod(angle, navaid_two_pi);
  if (a < 0) a += navaid_two_pi;
  return a < navaid_two_pi ? a : 0.0;
}

}  // namespace

Station::Station() : variation_(0.0), glide_angle_(3.0 * pi / 180.0) {}

void Station::set_variation(double east) { variation_ = east; }

void Station::set_glide_angle(double angle) { glide_angle_ = angle; }

double Station::azimuth(const Vec3& station_ecef, const Vec3& point_ecef) const {
  const Geodetic g = geodetic_from_ecef(station_ecef);
  const double sphi = std::sin(g.latitude), cphi = std::cos(g.latitude);
  const double slam = std::sin(g.longitude), clam = std::cos(g.longitude);
  const Vec3 d = point_ecef - station_ecef;
  // The north and east rows of R_ned_ecef (geodesy.hpp, rotation_ecef_from_ned); no down.
  const double north = -sphi * clam * d(0) - sphi * slam * d(1) + cphi * d(2);
  const double east = -slam * d(0) + clam * d(1);
  return navaid_wrap(std::atan2(east, north));
}

double Station::radial(const Vec3& station_ecef, const Vec3& point_ecef) const {
  return navaid_wrap(azimuth(station_ecef, point_ecef) - variation_);
}

double Station::slant_range(const Vec3& station_ecef, const Vec3& point_ecef) const {
  const Vec3 d = point_ecef - station_ecef;
  return hypot2(hypot2(d(0), d(1)), d(2));
}

double Station::localizer_deviation(const Vec3& point) const {
  // 0 - x, not -x: at x = +-0 the denominator is +0, so the antenna's own position and its
  // vertical give 0 (atan2(0, -0) would be pi); (-pi, pi] for y = -0 behind the antenna.
  return atan2_half_open(point(1), 0.0 - point(0));
}

double Station::glide_slope_deviation(const Vec3& point) const {
  return std::atan2(-point(2), hypot2(point(0), point(1))) - glide_angle_;
}

}  // namespace sensors
}  // namespace worldc
