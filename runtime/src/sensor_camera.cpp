// The pinhole camera with Brown-Conrady distortion.  Conventions, model,
// reference and the fold-back guard: worldc/sensors/camera.hpp.
#include <worldc/sensors/camera.hpp>
#include <worldc/status.hpp>

#include <cmath>
#include <limits>

namespace worldc {
namespace sensors {

namespace {

// The derivative of r (1 + k1 r^2 + k2 r^4 + k3 r^6) with respect to r, as
// a polynomial in s = r^2 (Horner: no inf - inf for large s).
double slope(double c1, double c2, double c3, double s) {
  return 1.0 + s * (c1 + s * (c2 + s * c3));
}

// The root of slope in (lo, hi], given slope(lo) > 0 >= slope(hi): the
// largest s found with slope(s) > 0 (the mapping still increasing there).
// Bisection until the interval is two adjacent doubles (at most ~2100 steps
// from [0, DBL_MAX]).
double bisect(double c1, double c2, double c3, double lo, double hi) {
  for (int i = 0; i < 2200; ++i) {
    const double mid = lo + 0.5 * (hi - lo);
    if (!(mid > lo && mid < hi)) break;
    if (slope(c1, c2, c3, mid) > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace

double radial_monotone_limit(double k1, double k2, double k3) {
  if (!(is_finite(k1) && is_finite(k2) && is_finite(k3))) return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const double c1 = 3.0 * k1, c2 = 5.0 * k2, c3 = 7.0 * k3;
  // The positive roots of slope' = c1 + 2 c2 s + 3 c3 s^2 split (0, inf) into
  // pieces on which slope is monotone: a piece holds a root of slope if and
  // only if slope changes sign over it.
  double ends[3];
  int n = 0;
  if (c3 != 0.0) {
    const double disc = c2 * c2 - 3.0 * c3 * c1;  // of 3 c3 s^2 + 2 c2 s + c1, over 4
    if (disc >= 0.0) {
      // The root without cancellation, then the other from the product.
      const double q = -(c2 + (c2 < 0.0 ? -std::sqrt(disc) : std::sqrt(disc)));
      if (q != 0.0) {
        const double a = q / (3.0 * c3), b = c1 / q;
        const double first = a < b ? a : b, second = a < b ? b : a;
        if (first > 0.0) ends[n++] = first;
        if (second > 0.0) ends[n++] = second;
      }
    }
  } else if (c2 != 0.0) {
    const double a = -c1 / (2.0 * c2);
    if (a > 0.0) ends[n++] = a;
  }
  double lo = 0.0;  // slope(0) = 1 > 0
  for (int i = 0; i < n; ++i) {
    if (slope(c1, c2, c3, ends[i]) <= 0.0) return bisect(c1, c2, c3, lo, ends[i]);
    lo = ends[i];
  }
  // The last piece, [lo, inf): slope tends to the sign of its leading term.
  const double lead = c3 != 0.0 ? c3 : (c2 != 0.0 ? c2 : c1);
  if (!(lead < 0.0)) return inf;
  double hi = lo > 0.5 ? 2.0 * lo : 1.0;
  for (int i = 0; i < 2100 && slope(c1, c2, c3, hi) > 0.0; ++i) {
    lo = hi;
    hi *= 2.0;
  }
  return bisect(c1, c2, c3, lo, hi);
}

Camera::Camera()
    : fx_(1.0), fy_(1.0), cx_(0.0), cy_(0.0), width_(1.0), height_(1.0), k1_(0.0), k2_(0.0),
      p1_(0.0), p2_(0.0), k3_(0.0), valid_r2_(std::numeric_limits<double>::infinity()) {}

void Camera::set(double fx, double fy, double cx, double cy, double width, double height) {
  fx_ = fx;
  fy_ = fy;
  cx_ = cx;
  cy_ = cy;
  width_ = width;
  height_ = height;
}

void Camera::set_distortion(double k1, double k2, double p1, double p2, double k3) {
  k1_ = k1;
  k2_ = k2;
  p1_ = p1;
  p2_ = p2;
  k3_ = k3;
  valid_r2_ = radial_monotone_limit(k1, k2, k3);
}

ImagePoint Camera::image(const Vec3& point) const {
  const double X = point(0), Y = point(1), Z = point(2);
  ImagePoint out;
  out.range = point.norm();
  out.in_front = Z > 0.0;
  // OpenCV's order of operations (cv::projectPoints, no rational or tilt terms).
  const double inv = Z != 0.0 ? 1.0 / Z : std::numeric_limits<double>::quiet_NaN();
  const double x = X * inv, y = Y * inv;
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = 1.0 + k1_ * r2 + k2_ * r4 + k3_ * r6;
  const double a1 = 2.0 * x * y, a2 = r2 + 2.0 * x * x, a3 = r2 + 2.0 * y * y;
  const double xd = x * radial + p1_ * a1 + p2_ * a2;
  const double yd = y * radial + p1_ * a3 + p2_ * a1;
  out.u = xd * fx_ + cx_;
  out.v = yd * fy_ + cy_;
  out.in_view = out.in_front && r2 <= valid_r2_ && out.u >= -0.5 && out.u < width_ - 0.5 &&
                out.v >= -0.5 && out.v < height_ - 0.5;
  return out;
}

}  // namespace sensors
}  // namespace worldc
