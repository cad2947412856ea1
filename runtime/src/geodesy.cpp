// WGS-84 geodetic <-> ECEF and the NED frame.  Conventions, references and
// special values: worldc/geodesy.hpp.
#include <worldc/geodesy.hpp>
#include <worldc/numeric.hpp>

#include <cfloat>
#include <cmath>

namespace worldc {

namespace {

const double e2m = (1.0 - 1.0 / 298.257223563) * (1.0 - 1.0 / 298.257223563);  // 1 - e2
const double e4 = wgs84::e2 * wgs84::e2;
// Beyond this distance from the centre the ellipsoid's size is below the
// rounding of the distance: treat the Earth as a point (and avoid overflow).
const double max_radius = 2 * wgs84::a / DBL_EPSILON;
}  // namespace

Vec3 ecef_from_geodetic(const Geodetic& g) {
  const double sphi = std::sin(g.latitude), cphi = std::cos(g.latitude);
  const double slam = std::sin(g.longitude), clam = std::cos(g.longitude);
  const double n = wgs84::a / std::sqrt(1 - wgs84::e2 * sphi * sphi);
  const double r = (n + g.height) * cphi;
  return Vec3(r * clam, r * slam, (e2m * n + g.height) * sphi);
}

Geodetic geodetic_from_ecef(const Vec3& p_ecef) {
  const double X = p_ecef(0), Y = p_ecef(1), Z = p_ecef(2);
  const double a = wgs84::a, e2 = wgs84::e2;
  const double R = hypot2(X, Y);  // distance from the polar axis
  Geodetic g;
  g.longitude = R != 0 ? atan2_half_open(Y, X) : 0;
  const double distance = hypot2(R, Z);  // from the centre
  if (distance > max_radius) {
    g.latitude = std::atan2(Z, R);
    g.height = distance;
    return g;
  }
  // Vermeille's p, q, r.
  const double p = (R / a) * (R / a);
  const double q = e2m * (Z / a) * (Z / a);
  const double r = (p + q - e4) / 6;
  if (!(e4 * q == 0 && r <= 0)) {
    // The cubic in Vermeille's s, t multiplied through by r^3 (S = r^3 s)
    // and r (T = r t), so that r = 0 needs no division.
    const double S = e4 * p * q / 4;
    const double r2 = r * r, r3 = r * r2;
    const double disc = S * (2 * r3 + S);
    double u = r;
    if (disc >= 0) {
      double T3 = S + r3;
      // The sign of the root that maximises |T3| (no cancellation); u is
      // symmetric in T and r^2 / T, so either sign gives the same u.
      T3 += T3 < 0 ? -std::sqrt(disc) : std::sqrt(disc);
      const double T = cbrt_real(T3);
      u += T + (T != 0 ? r2 / T : 0);
    } else {
      // Inside the evolute (within ~43 km of the centre): three real roots,
      // take the one without cancellation (disc < 0 implies r < 0).
      const double ang = std::atan2(std::sqrt(-disc), -(S + r3));
      u += 2 * r * std::cos(ang / 3);
    }
    const double v = std::sqrt(u * u + e4 * q);  // > 0
    // u + v, rewritten when u < 0 to avoid cancellation.
    const double uv = u < 0 ? e4 * q / (v - u) : u + v;
    double w = e2 * (uv - q) / (2 * v);
    if (w < 0) w = 0;  // roundoff in uv - q
    // Vermeille's k = sqrt(u + v + w^2) - w, without the cancellation.
    const double k = uv / (std::sqrt(uv + w * w) + w);
    const double k2 = k + e2;
    const double d = k * R / k2;
    // Vermeille: latitude = atan2(z, D), with both sides divided by k.
    g.latitude = std::atan2(Z / k, R / k2);
    g.height = (1 - e2m / k) * hypot2(d, Z);
  } else {
    // On the equatorial plane (q = 0) inside the evolute (R <= a e2): the
    // general formulas give 0 / 0; their limit as z -> 0.  The nearest
    // ellipsoid points are at cos(phi) / sqrt(1 - e2 sin^2 phi) = R / (a e2)
    // and h = -N (1 - e2).
    const double zz = std::sqrt((e4 - p) / e2m);
    const double xx = std::sqrt(p);
    const double H = hypot2(zz, xx);
    g.latitude = std::atan2(Z < 0 ? -zz : zz, xx);
    g.height = -a * e2m * H / e2;
  }
  return g;
}

Mat3 rotation_ecef_from_ned(double latitude, double longitude) {
  const double sphi = std::sin(latitude), cphi = std::cos(latitude);
  const double slam = std::sin(longitude), clam = std::cos(longitude);
  Mat3 R;
  // Column 0: north; column 1: east; column 2: down.
  R(0, 0) = -sphi * clam;  R(0, 1) = -slam;  R(0, 2) = -cphi * clam;
  R(1, 0) = -sphi * slam;  R(1, 1) = clam;   R(1, 2) = -cphi * slam;
  R(2, 0) = cphi;          R(2, 1) = 0;      R(2, 2) = -sphi;
  return R;
}

void ecef_from_geodetic(const Geodetic& g, Vec3& p_ecef) { p_ecef = ecef_from_geodetic(g); }
void rotation_ecef_from_ned(double latitude, double longitude, Mat3& R_ecef_ned) {
  R_ecef_ned = rotation_ecef_from_ned(latitude, longitude);
}

void ned_frame_at(const Geodetic& g, Vec3& p_ecef, Mat3& R_ecef_ned) {
  // The same expressions as ecef_from_geodetic and rotation_ecef_from_ned, sharing one sin/cos each.
  const double sphi = std::sin(g.latitude), cphi = std::cos(g.latitude);
  const double slam = std::sin(g.longitude), clam = std::cos(g.longitude);
  const double n = wgs84::a / std::sqrt(1 - wgs84::e2 * sphi * sphi);
  const double r = (n + g.height) * cphi;
  p_ecef = Vec3(r * clam, r * slam, (e2m * n + g.height) * sphi);
  R_ecef_ned(0, 0) = -sphi * clam;  R_ecef_ned(0, 1) = -slam;  R_ecef_ned(0, 2) = -cphi * clam;
  R_ecef_ned(1, 0) = -sphi * slam;  R_ecef_ned(1, 1) = clam;   R_ecef_ned(1, 2) = -cphi * slam;
  R_ecef_ned(2, 0) = cphi;          R_ecef_ned(2, 1) = 0;      R_ecef_ned(2, 2) = -sphi;
}

double meridian_radius(double latitude) {
  const double s = std::sin(latitude);
  const double w2 = 1 - wgs84::e2 * s * s;
  return wgs84::a * e2m / (w2 * std::sqrt(w2));
}

double prime_vertical_radius(double latitude) {
  const double s = std::sin(latitude);
  return wgs84::a / std::sqrt(1 - wgs84::e2 * s * s);
}
}  // namespace worldc
