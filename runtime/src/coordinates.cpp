// Spherical, spherical polar and cylindrical coordinates.  Conventions: worldc/coordinates.hpp.
#include <worldc/coordinates.hpp>
#include <worldc/numeric.hpp>

#include <cmath>

namespace worldc {

namespace {

// Azimuth atan2(y, x) in (-pi, pi], 0 on the z axis (x = y = 0, of either
// sign, where atan2 would give 0 or +-pi).
double azimuth_of(double x, double y) {
  if (x == 0 && y == 0) return 0;
  return atan2_half_open(y, x);
}
}  // namespace

Vec3 cartesian_from_spherical(const Spherical& s) {
  const double horizontal = s.range * std::cos(s.elevation);
  return Vec3(horizontal * std::cos(s.azimuth), horizontal * std::sin(s.azimuth),
              s.range * std::sin(s.elevation));
}

Spherical spherical_from_cartesian(const Vec3& v) {
  const double horizontal = hypot2(v(0), v(1));
  Spherical s;
  s.range = hypot2(horizontal, v(2));
  s.azimuth = azimuth_of(v(0), v(1));
  s.elevation = s.range == 0 ? 0 : std::atan2(v(2), horizontal);
  return s;
}

Vec3 cartesian_from_spherical_polar(const SphericalPolar& s) {
  const double horizontal = s.range * std::sin(s.polar_angle);
  return Vec3(horizontal * std::cos(s.azimuth), horizontal * std::sin(s.azimuth),
              s.range * std::cos(s.polar_angle));
}

SphericalPolar spherical_polar_from_cartesian(const Vec3& v) {
  const double horizontal = hypot2(v(0), v(1));
  SphericalPolar s;
  s.range = hypot2(horizontal, v(2));
  s.polar_angle = s.range == 0 ? 0 : std::atan2(horizontal, v(2));
  s.azimuth = azimuth_of(v(0), v(1));
  return s;
}

Vec3 cartesian_from_cylindrical(const Cylindrical& c) {
  return Vec3(c.radius * std::cos(c.azimuth), c.radius * std::sin(c.azimuth), c.z);
}

void to_vec3(const Cartesian& c, Vec3& v) { v = to_vec3(c); }
void cartesian_from_spherical(const Spherical& s, Vec3& v) { v = cartesian_from_spherical(s); }
void cartesian_from_spherical_polar(const SphericalPolar& s, Vec3& v) {
  v = cartesian_from_spherical_polar(s);
}
void cartesian_from_cylindrical(const Cylindrical& c, Vec3& v) { v = cartesian_from_cylindrical(c); }

Cylindrical cylindrical_from_cartesian(const Vec3& v) {
  Cylindrical c;
  c.radius = hypot2(v(0), v(1));
  c.azimuth = azimuth_of(v(0), v(1));
  c.z = v(2);
  return c;
}
}  // namespace worldc
