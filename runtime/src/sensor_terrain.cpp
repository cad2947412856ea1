// worldc::sensors::Terrain: the height above the terrain and the range along a ray by a
// conservative (Lipschitz) march and bisection.  Conventions, method and guarantees:
// worldc/sensors/terrain.hpp.
#include <worldc/sensors/terrain.hpp>

#include <cmath>
#include <limits>

#include <worldc/geodesy.hpp>
#include <worldc/numeric.hpp>
#include <worldc/status.hpp>

namespace worldc {
namespace sensors {

const int Terrain::max_steps;

// Named for this source: the tests build the runtime as one unity unit (tests/CMakeLists.txt), in
// which the anonymous namespaces of all its sources are one.
namespace {

// Functions, not constants: numeric_limits is not a constant expression in C++98, and a constant
// initialised at run time is mutable state (runtime_no_heap_no_mutable_state).
double terrain_nan() { return std::numeric_limits<double>::quiet_NaN(); }
double terrain_infinity() { return std::numeric_limits<double>::infinity(); }
const double terrain_two_pi = 2.0 * pi;
// The lowest elevation a geodetic grid may hold: its radii of curvature (below) stay positive.
const double terrain_lowest_geodetic = -1e6;
const int terrain_max_bisections = 64;

inline double terrain_larger(double a, double b) { return a > b ? a : b; }
inline double terrain_smaller(double a, double b) { return a < b ? a : b; }

/// The index of the cell holding the fractional node coordinate u, clamped to [0, n - 1], and the
/// fraction t within it.
unsigned long terrain_cell(double u, unsigned long n, double& t) {
  const double last = static_cast<double>(n - 1);
  if (!(u > 0.0)) u = 0.0;  // also NaN: the caller's gap is NaN anyway
  if (u > last) u = last;
  unsigned long i = static_cast<unsigned long>(u);
  if (i > n - 2) i = n - 2;
  t = u - static_cast<double>(i);
  return i;
}

}  // namespace

Terrain::Terrain()
    : kind_(plane), valid_(true), height_(0.0), peak_(0.0), width_(1.0), elevations_(0), nx_(0),
      ny_(0), x0_(0.0), y0_(0.0), dx_(1.0), dy_(1.0), slope_(0.0), slope_lat_(0.0),
      slope_lon_(0.0), lowest_(0.0), tolerance_(1e-3), max_range_(1e4) {}

void Terrain::invalidate() {
  valid_ = false;
  elevations_ = 0;
}

void Terrain::set_plane(double height) {
  kind_ = plane;
  valid_ = is_finite(height);
  height_ = height;
  slope_ = 0.0;
  if (!valid_) invalidate();
}

void Terrain::set_sphere(double radius) {
  kind_ = sphere;
  valid_ = is_finite(radius) && radius >= 0.0;
  height_ = radius;
  slope_ = 0.0;
  if (!valid_) invalidate();
}

void Terrain::set_hill(double base, double peak, double width) {
  kind_ = hill;
  valid_ = is_finite(base) && is_finite(peak) && is_finite(width) && width > 0.0;
  height_ = base;
  peak_ = peak;
  width_ = width;
  // |dh/dr| = |peak| (r / width^2) exp(-r^2 / (2 width^2)), largest at r = width.
  slope_ = valid_ ? std::fabs(peak) / width * std::exp(-0.5) : 0.0;
  if (!valid_) invalidate();
}

void Terrain::set_grid(const double* elevations, unsigned long nx, unsigned long ny, double x0,
                       double y0, double dx, double dy) {
  kind_ = grid;
  slope_ = 0.0;
  valid_ = elevations != 0 && nx >= 2 && ny >= 2 && is_finite(x0) && is_finite(y0) &&
           is_finite(dx) && is_finite(dy) && dx > 0.0 && dy > 0.0;
  if (!valid_) return invalidate();
  elevations_ = elevations;
  nx_ = nx;
  ny_ = ny;
  x0_ = x0;
  y0_ = y0;
  dx_ = dx;
  dy_ = dy;
  for (unsigned long k = 0; k < nx * ny; ++k)
    if (!is_finite(elevations[k])) return invalidate();
  // Within a cell the bilinear slope along x is a blend of the differences of its two x edges
  // (along y the same): |grad h| <= hypot of the larger of each pair over the spacing.
  for (unsigned long j = 0; j + 1 < ny; ++j)
    for (unsigned long i = 0; i + 1 < nx; ++i) {
      const double* e = elevations + i + nx * j;
      const double sx = terrain_larger(std::fabs(e[1] - e[0]), std::fabs(e[nx + 1] - e[nx])) / dx;
      const double sy = terrain_larger(std::fabs(e[nx] - e[0]), std::fabs(e[nx + 1] - e[1])) / dy;
      slope_ = terrain_larger(slope_, hypot2(sx, sy));
    }
}

void Terrain::set_geodetic_grid(const double* elevations, unsigned long nlat, unsigned long nlon,
                                double lat0, double lon0, double dlat, double dlon) {
  kind_ = geodetic_grid;
  slope_ = 0.0;
  const double top = lat0 + static_cast<double>(nlat - 1) * dlat;
  valid_ = elevations != 0 && nlat >= 2 && nlon >= 2 && is_finite(lat0) && is_finite(lon0) &&
           is_finite(dlat) && is_finite(dlon) && dlat > 0.0 && dlon > 0.0 &&
           lat0 >= -0.5 * pi - 1e-12 && top <= 0.5 * pi + 1e-12;
  if (!valid_) return invalidate();
  elevations_ = elevations;
  nx_ = nlat;
  ny_ = nlon;
  x0_ = lat0;
  y0_ = lon0;
  dx_ = dlat;
  dy_ = dlon;
  lowest_ = terrain_infinity();
  double along_lat = 0.0, along_lon = 0.0;  // the largest steps [m]
  for (unsigned long j = 0; j < nlon; ++j)
    for (unsigned long i = 0; i < nlat; ++i) {
      const double* e = elevations + i + nlat * j;
      if (!is_finite(*e)) return invalidate();
      lowest_ = terrain_smaller(lowest_, *e);
      if (i + 1 < nlat) along_lat = terrain_larger(along_lat, std::fabs(e[1] - e[0]));
      if (j + 1 < nlon) along_lon = terrain_larger(along_lon, std::fabs(e[nlat] - e[0]));
    }
  if (!(lowest_ > terrain_lowest_geodetic)) return invalidate();
  slope_lat_ = along_lat / dlat;  // [m/rad], divided by the radii in lipschitz()
  slope_lon_ = along_lon / dlon;
}

void Terrain::set_ray(double tolerance, double max_range) {
  if (!(is_finite(tolerance) && is_finite(max_range) && tolerance > 0.0 && max_range > 0.0)) {
    tolerance_ = terrain_nan();
    max_range_ = terrain_nan();
    return invalidate();
  }
  tolerance_ = tolerance;
  max_range_ = max_range;
}

double Terrain::bilinear(double u, double v) const {
  double t, w;
  const unsigned long i = terrain_cell(u, nx_, t), j = terrain_cell(v, ny_, w);
  const double* e = elevations_ + i + nx_ * j;
  return (1.0 - w) * ((1.0 - t) * e[0] + t * e[1]) + w * ((1.0 - t) * e[nx_] + t * e[nx_ + 1]);
}

double Terrain::gap(const Vec3& p, double& latitude) const {
  latitude = 0.0;
  switch (kind_) {
  case plane:
    return -p(2) - height_;
  case sphere:
    return p.norm() - height_;
  case hill: {
    const double r2 = p(0) * p(0) + p(1) * p(1);
    return -p(2) - (height_ + peak_ * std::exp(-r2 / (2.0 * width_ * width_)));
  }
  case grid:
    return -p(2) - bilinear((p(0) - x0_) / dx_, (p(1) - y0_) / dy_);
  case geodetic_grid: {
    const Geodetic g = geodetic_from_ecef(p);
    latitude = g.latitude;
    // The longitude within pi of the grid's middle meridian.
    const double half = 0.5 * static_cast<double>(ny_ - 1) * dy_;
    double east = g.longitude - (y0_ + half);
    east -= terrain_two_pi * std::floor((east + pi) / terrain_two_pi);
    return g.height - bilinear((g.latitude - x0_) / dx_, (east + half) / dy_);
  }
  }
  return terrain_nan();
}

double Terrain::height_above(const Vec3& p) const {
  if (!(valid_ && is_finite(p(0) + p(1) + p(2)))) return terrain_nan();  // NaN in, NaN out
  double latitude;
  return gap(p, latitude);
}

double Terrain::lipschitz(const Vec3& d, double latitude, double g) const {
  if (kind_ == sphere) return 1.0;
  if (kind_ != geodetic_grid) return std::fabs(d(2)) + slope_ * hypot2(d(0), d(1));
  // The geodetic height changes by at most 1 m per metre.  Over a step (at most max(g,
  // tolerance) long, as L >= 1) the height stays above lowest_ - tolerance (it is g + E >= g +
  // lowest_ at the start), so the radii M + h >= a (1 - e2) + lowest_ - tolerance and (N + h) >=
  // a + lowest_ - tolerance, and the latitude moves by at most the step over that meridian radius.
  const double meridian = wgs84::a * (1.0 - wgs84::e2) + lowest_ - tolerance_;
  const double normal = wgs84::a + lowest_ - tolerance_;
  const double reach = std::fabs(latitude) + terrain_larger(g, tolerance_) / meridian;
  const double c = reach < 0.5 * pi ? std::cos(reach) : 0.0;
  if (!(c > 1e-12)) return slope_lon_ > 0.0 ? terrain_infinity() : 1.0 + slope_lat_ / meridian;
  return 1.0 + hypot2(slope_lat_ / meridian, slope_lon_ / (normal * c));
}

double Terrain::range(const Vec3& p, const Vec3& direction) const {
  if (!(valid_ && is_finite(p(0) + p(1) + p(2)))) return terrain_nan();
  const double length = direction.norm();
  if (!(length > 0.0 && is_finite(length))) return terrain_nan();
  const Vec3 d = direction / length;
  double latitude;
  double g = gap(p, latitude);
  if (!(g > 0.0)) return 0.0;  // on or under the terrain
  // The last sample above the terrain and the first on or under it, with their gaps.
  double below = 0.0, above = terrain_nan(), g_below = g, g_above = 0.0;
  for (int step = 0; step < max_steps; ++step) {
    const double bound = lipschitz(d, latitude, g_below);
    const double ahead = bound > 0.0 ? g_below / bound : terrain_infinity();
    double s = below + terrain_larger(ahead, tolerance_);
    if (!(s < max_range_)) s = max_range_;
    g = gap(p + s * d, latitude);
    if (!(g > 0.0)) {
      if (g != g) return terrain_nan();
      above = s;
      g_above = g;
      break;
    }
    if (s == max_range_) return terrain_nan();
    below = s;
    g_below = g;
  }
  if (above != above) return terrain_nan();  // past the step bound
  if (above - below > tolerance_) {
    // Only a step of g / L (longer than the tolerance) lands here, which cannot pass the terrain:
    // it lands on it but for rounding, and one probe a tolerance back brackets the crossing.
    const double back = above - tolerance_;
    g = gap(p + back * d, latitude);
    if (g > 0.0) {
      below = back;
      g_below = g;
    }
  }
  for (int k = 0; k < terrain_max_bisections && above - below > tolerance_; ++k) {
    const double middle = 0.5 * (below + above);
    g = gap(p + middle * d, latitude);
    if (g > 0.0) {
      below = middle;
      g_below = g;
    } else {
      above = middle;
      g_above = g;
    }
  }
  // The secant's root within the bracket (g_below > 0 >= g_above): exact for a plane, and never
  // outside the bracket, which holds a crossing and is at most one tolerance wide.
  return below + (above - below) * (g_below / (g_below - g_above));
}

}  // namespace sensors
}  // namespace worldc
