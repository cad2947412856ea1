// Test wings and the coefficients the aero tests compare: planforms built from sections, uniform
// flows at an angle of attack, and force and moment coefficients in wind axes.  Everything in the
// aero frame A (x forward, y right, z down); the wings lie in the plane z = 0 along y, quarter-chord
// line on x = 0, so that the origin O_A is the middle of the quarter-chord line.
#ifndef WORLDC_TESTS_AERO_WINGS_HPP
#define WORLDC_TESTS_AERO_WINGS_HPP

#include <cmath>
#include <cstddef>
#include <vector>

#include <worldc/aero/lifting_line.hpp>

namespace aero_test {

using worldc::Vec3;
using worldc::aero::Section;
using worldc::aero::SurfaceSpec;

const double kPi = 3.14159265358979323846;
const double kDeg = kPi / 180.0;

// The flight condition of the tests: a 10 m span at 50 m/s, sea-level density, alpha = 5 deg.
const double kSpan = 10.0;      // [m]
const double kSpeed = 50.0;     // [m/s]
const double kDensity = 1.225;  // [kg/m^3]
const double kAlpha = 5.0 * kDeg;

// Sections in the data of one surface, and its reference geometry.
struct Wing {
  std::vector<Section> sections;
  double span;    // b [m]
  double area;    // S [m^2], exact (not the sum of strip areas)
  double aspect;  // AR = b^2 / S

  SurfaceSpec spec(std::size_t stations, double lift_slope, double zero_lift_angle = 0.0,
                   worldc::aero::Spacing spacing = worldc::aero::cosine) const {
    SurfaceSpec s = {sections.data(), sections.size(), stations, spacing, lift_slope,
                     zero_lift_angle, 0.0};
    return s;
  }
};

// The number of intervals between the sections of elliptic_wing: every node (theta = pi k / N) and
// every theta-midpoint control point (theta = pi (i + 1/2) / N) of cosine spacing falls on a section
// when N divides kEllipticIntervals / 2 = 320 (N = 10, 20, 40, 80, 160, 320), so the chord at every
// control point is the exact elliptic chord (up to rounding).
const int kEllipticIntervals = 640;

// Elliptic planform c(y) = c0 sqrt(1 - (2y/b)^2), c0 = 4 b / (pi AR): 641 sections at
// y_j = -(b/2) cos(pi j / 640), chord c0 sin(pi j / 640); the two tip chords, which must be > 0, are
// 1e-9 c0 (never used by a control point: see kEllipticIntervals).
inline Wing elliptic_wing(double span, double aspect) {
  Wing w;
  w.span = span;
  w.aspect = aspect;
  w.area = span * span / aspect;
  const double c0 = 4.0 * span / (kPi * aspect);
  for (int j = 0; j <= kEllipticIntervals; ++j) {
    const double theta = kPi * j / kEllipticIntervals;
    Section s = {{0.0, -0.5 * span * std::cos(theta), 0.0}, c0 * std::sin(theta), 0.0};
    if (j == 0 || j == kEllipticIntervals) s.chord = 1e-9 * c0;
    w.sections.push_back(s);
  }
  return w;
}

// Rectangular planform: chord c = b / AR, two sections at the tips.
inline Wing rectangular_wing(double span, double aspect) {
  Wing w;
  w.span = span;
  w.aspect = aspect;
  w.area = span * span / aspect;
  const double c = span / aspect;
  const Section left = {{0.0, -0.5 * span, 0.0}, c, 0.0};
  const Section right = {{0.0, 0.5 * span, 0.0}, c, 0.0};
  w.sections.push_back(left);
  w.sections.push_back(right);
  return w;
}

// The air velocity relative to the wing at the angle of attack alpha (no sideslip): the wing moves
// at V (cos alpha, 0, sin alpha) in A, so the air meets it at v = -V (cos alpha, 0, sin alpha),
// coming from below for alpha > 0.
inline Vec3 freestream(double speed, double alpha) {
  return Vec3(-speed * std::cos(alpha), 0.0, -speed * std::sin(alpha));
}

// Coefficients of a wrench at O_A in wind axes: drag along the freestream v, lift perpendicular to
// v and to y, upward (-z side); side force along +y; moments about O_A in A axes over q S b (roll
// about +x, positive right wing down; yaw about +z, positive nose right).
struct Coefficients {
  double lift, drag, side, roll, yaw;  // CL, CD, CY, Cl, Cn
};

inline Coefficients coefficients(const worldc::Wrench& w, double speed, double alpha,
                                 double density, double area, double span) {
  const double q = 0.5 * density * speed * speed;
  const Vec3 drag_axis = freestream(1.0, alpha);                      // along v
  const Vec3 lift_axis(std::sin(alpha), 0.0, -std::cos(alpha));      // perpendicular, up
  Coefficients c;
  c.lift = w.force.dot(lift_axis) / (q * area);
  c.drag = w.force.dot(drag_axis) / (q * area);
  c.side = w.force.y() / (q * area);
  c.roll = w.moment.x() / (q * area * span);
  c.yaw = w.moment.z() / (q * area * span);
  return c;
}

// The same air velocity at every control point of a line.
inline std::vector<Vec3> uniform(const worldc::aero::LiftingLine& line, const Vec3& v) {
  return std::vector<Vec3>(line.size(), v);
}

}  // namespace aero_test

#endif  // WORLDC_TESTS_AERO_WINGS_HPP
