// worldc::sensors::Terrain against closed forms and at its edges: planes, spheres, Gaussian hills,
// grids sampled from a plane (bilinear is exact there), geodetic grids of constant elevation against
// ecef_from_geodetic, invalid settings, max_range, the step bound.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

#include <worldc/geodesy.hpp>
#include <worldc/sensors/terrain.hpp>

namespace {

using worldc::Vec3;
using worldc::sensors::Terrain;

const double kTerrainDeg = 3.14159265358979323846 / 180.0;

TEST(Terrain, DefaultIsThePlaneAtZero) {
  Terrain t;
  EXPECT_TRUE(t.valid());
  EXPECT_DOUBLE_EQ(t.height_above(Vec3(3, -4, -12.5)), 12.5);
  EXPECT_NEAR(t.range(Vec3(0, 0, -10), Vec3(0, 0, 1)), 10.0, 0.5 * t.tolerance());
  EXPECT_EQ(t.tolerance(), 1e-3);
  EXPECT_EQ(t.max_range(), 1e4);
}

TEST(Terrain, PlaneHeightAndSlantRange) {
  Terrain t;
  t.set_plane(120.0);
  t.set_ray(1e-4, 1e5);
  EXPECT_DOUBLE_EQ(t.height_above(Vec3(1, 2, -500)), 380.0);
  EXPECT_DOUBLE_EQ(t.height_above(Vec3(1, 2, -100)), -20.0);
  for (double angle = 0.0; angle < 85.0; angle += 7.5) {  // from the vertical
    const double a = angle * kTerrainDeg;
    const Vec3 d(std::sin(a) * 0.6, std::sin(a) * 0.8, std::cos(a));
    EXPECT_NEAR(t.range(Vec3(5, -7, -500), d), 380.0 / std::cos(a), 0.5e-4) << angle;
  }
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, 0, -500), Vec3(1, 0, 0))));      // parallel
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, 0, -500), Vec3(0.1, 0, -1))));  // upward
  EXPECT_EQ(t.range(Vec3(0, 0, -120), Vec3(0, 0, 1)), 0.0);              // on it
  EXPECT_EQ(t.range(Vec3(0, 0, -50), Vec3(0, 0, -1)), 0.0);              // under it
}

TEST(Terrain, DirectionIsNormalised) {
  Terrain t;
  t.set_plane(0.0);
  const double unit = t.range(Vec3(0, 0, -100), Vec3(0.6, 0, 0.8));
  EXPECT_NEAR(unit, 125.0, 0.5e-3);
  EXPECT_NEAR(t.range(Vec3(0, 0, -100), Vec3(3, 0, 4)), unit, 1e-9);
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, 0, -100), Vec3(0, 0, 0))));
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, 0, -100), Vec3(0, std::numeric_limits<double>::infinity(), 1))));
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, std::nan(""), -100), Vec3(0, 0, 1))));
}

TEST(Terrain, MaxRange) {
  Terrain t;
  t.set_plane(0.0);
  t.set_ray(1e-3, 100.0);
  EXPECT_NEAR(t.range(Vec3(0, 0, -99.5), Vec3(0, 0, 1)), 99.5, 0.5e-3);
  EXPECT_TRUE(std::isnan(t.range(Vec3(0, 0, -100.5), Vec3(0, 0, 1))));
}

TEST(Terrain, SphereRadialHeightAndRaySphere) {
  Terrain t;
  const double R = 6.371e6;
  t.set_sphere(R);
  t.set_ray(1e-3, 1e7);
  const Vec3 p(1e6, -2e6, 6.2e6);
  EXPECT_NEAR(t.height_above(p), p.norm() - R, 1e-8);
  EXPECT_NEAR(t.range(p, -p), p.norm() - R, 0.5e-3);  // head-on
  // An oblique ray: s = -b - sqrt(b^2 - c), b = p.d, c = |p|^2 - R^2.
  const Vec3 d = Vec3(-0.3, 0.5, -0.9).normalized();
  const double b = p.dot(d), c = p.squaredNorm() - R * R;
  EXPECT_NEAR(t.range(p, d), -b - std::sqrt(b * b - c), 0.5e-3);
  EXPECT_TRUE(std::isnan(t.range(p, p)));  // away from it
  const Vec3 side = Vec3(1, 0, 0).cross(p).normalized();
  EXPECT_TRUE(std::isnan(t.range(p, side)));  // a miss: its tangent point is 1e5 m away
}

TEST(Terrain, HillHeightSlopeAndVerticalRange) {
  Terrain t;
  t.set_hill(10.0, 300.0, 400.0);
  EXPECT_NEAR(t.slope(), 300.0 / 400.0 * std::exp(-0.5), 1e-15);
  EXPECT_DOUBLE_EQ(t.height_above(Vec3(0, 0, -1000)), 690.0);
  const double x = 250.0, y = -320.0, h = 10.0 + 300.0 * std::exp(-(x * x + y * y) / (2 * 400.0 * 400.0));
  EXPECT_NEAR(t.height_above(Vec3(x, y, -800)), 800.0 - h, 1e-12);
  EXPECT_NEAR(t.range(Vec3(x, y, -800), Vec3(0, 0, 1)), 800.0 - h, 0.5e-3);
  t.set_hill(10.0, -300.0, 400.0);  // a hollow: same slope
  EXPECT_NEAR(t.slope(), 300.0 / 400.0 * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(t.range(Vec3(0, 0, -100), Vec3(0, 0, 1)), 390.0, 0.5e-3);
}

TEST(Terrain, HillSideIsHitNotSteppedOver) {
  // A horizontal ray at 200 m towards a 300 m hill hits its near side: h(r) = 200 at
  // r = width sqrt(2 ln(300 / 190)).
  Terrain t;
  t.set_hill(0.0, 300.0, 400.0);
  t.set_ray(1e-6, 1e5);
  const double r = 400.0 * std::sqrt(2.0 * std::log(300.0 / 200.0));
  EXPECT_NEAR(t.range(Vec3(-3000, 0, -200), Vec3(1, 0, 0)), 3000.0 - r, 0.5e-6);
}

// A grid sampled from the plane h = c + a x + b y: bilinear interpolation reproduces it exactly.
struct PlaneGrid {
  std::vector<double> e;
  PlaneGrid(unsigned long nx, unsigned long ny, double x0, double y0, double dx, double dy) : e(nx * ny) {
    for (unsigned long j = 0; j < ny; ++j)
      for (unsigned long i = 0; i < nx; ++i) e[i + nx * j] = h(x0 + i * dx, y0 + j * dy);
  }
  static double h(double x, double y) { return 50.0 + 0.2 * x - 0.1 * y; }
};

TEST(Terrain, GridOfAPlaneIsExactInsideAndFlatOutside) {
  const PlaneGrid g(7, 5, -300.0, -200.0, 100.0, 100.0);
  Terrain t;
  t.set_grid(g.e.data(), 7, 5, -300.0, -200.0, 100.0, 100.0);
  ASSERT_TRUE(t.valid());
  EXPECT_NEAR(t.slope(), std::hypot(0.2, 0.1), 1e-12);
  for (double x = -300.0; x <= 300.0; x += 37.5)
    for (double y = -200.0; y <= 200.0; y += 31.25)
      EXPECT_NEAR(t.height_above(Vec3(x, y, -400)), 400.0 - PlaneGrid::h(x, y), 1e-11) << x << " " << y;
  // Outside: the edge node's elevation (clamped), per index.
  EXPECT_NEAR(t.height_above(Vec3(1000, 0, -400)), 400.0 - PlaneGrid::h(300, 0), 1e-11);
  EXPECT_NEAR(t.height_above(Vec3(-1000, -1000, -400)), 400.0 - PlaneGrid::h(-300, -200), 1e-11);
  EXPECT_NEAR(t.height_above(Vec3(50, 900, -400)), 400.0 - PlaneGrid::h(50, 200), 1e-11);
  // The range to a plane along an oblique ray: s with -(z + s dz) = h(x + s dx, y + s dy).
  const Vec3 p(-250, 120, -400), d = Vec3(0.5, -0.2, 0.7).normalized();
  const double s = (-p(2) - PlaneGrid::h(p(0), p(1))) / (d(2) + 0.2 * d(0) - 0.1 * d(1));
  EXPECT_NEAR(t.range(p, d), s, 0.5e-3);
}

TEST(Terrain, GeodeticGridOfConstantElevation) {
  const double E = 350.0;
  std::vector<double> e(4 * 6, E);
  Terrain t;
  t.set_geodetic_grid(e.data(), 4, 6, 40.0 * kTerrainDeg, -3.0 * kTerrainDeg, 0.5 * kTerrainDeg, 0.5 * kTerrainDeg);
  ASSERT_TRUE(t.valid());
  for (double lat = -80.0; lat <= 80.0; lat += 20.0)
    for (double lon = -170.0; lon < 180.0; lon += 50.0) {
      const worldc::Geodetic g = {lat * kTerrainDeg, lon * kTerrainDeg, 1234.5};
      EXPECT_NEAR(t.height_above(worldc::ecef_from_geodetic(g)), 1234.5 - E, 1e-7) << lat << " " << lon;
    }
  // Straight down along the normal: the range is the height above the terrain.
  const worldc::Geodetic g = {41.0 * kTerrainDeg, -1.5 * kTerrainDeg, 5000.0};
  const worldc::Mat3 R = worldc::rotation_ecef_from_ned(g.latitude, g.longitude);
  EXPECT_NEAR(t.range(worldc::ecef_from_geodetic(g), R.col(2)), 5000.0 - E, 0.5e-3);
}

TEST(Terrain, GeodeticGridAcrossTheAntimeridian) {
  // 179 E to 181 E (-179): elevation 10 m per degree east; the longitude is taken within pi of
  // the middle meridian (180).
  const unsigned long nlat = 2, nlon = 5;
  std::vector<double> e(nlat * nlon);
  for (unsigned long j = 0; j < nlon; ++j) e[0 + nlat * j] = e[1 + nlat * j] = 10.0 * j * 0.5;
  Terrain t;
  t.set_geodetic_grid(e.data(), nlat, nlon, -10.0 * kTerrainDeg, 179.0 * kTerrainDeg, 1.0 * kTerrainDeg,
                      0.5 * kTerrainDeg);
  const worldc::Geodetic g = {-9.5 * kTerrainDeg, -179.25 * kTerrainDeg, 100.0};
  EXPECT_NEAR(t.height_above(worldc::ecef_from_geodetic(g)), 100.0 - 17.5, 1e-7);
  const worldc::Geodetic west = {-9.5 * kTerrainDeg, 170.0 * kTerrainDeg, 100.0};  // clamped to 179 E
  EXPECT_NEAR(t.height_above(worldc::ecef_from_geodetic(west)), 100.0, 1e-7);
}

TEST(Terrain, InvalidSettingsGiveNaNUntilAValidOne) {
  Terrain t;
  const double inf = std::numeric_limits<double>::infinity();
  const double e[4] = {0, 1, 2, 3};
  const double bad[4] = {0, 1, std::nan(""), 3};
  const Vec3 p(0, 0, -10), down(0, 0, 1);
  t.set_sphere(-1.0);
  EXPECT_FALSE(t.valid());
  EXPECT_TRUE(std::isnan(t.height_above(p)));
  EXPECT_TRUE(std::isnan(t.range(p, down)));
  t.set_plane(0.0);
  EXPECT_TRUE(t.valid());
  t.set_hill(0.0, 1.0, 0.0);
  EXPECT_FALSE(t.valid());
  t.set_plane(inf);
  EXPECT_FALSE(t.valid());
  t.set_grid(e, 2, 2, 0, 0, 1, 0);
  EXPECT_FALSE(t.valid());
  t.set_grid(e, 1, 4, 0, 0, 1, 1);
  EXPECT_FALSE(t.valid());
  t.set_grid(0, 2, 2, 0, 0, 1, 1);
  EXPECT_FALSE(t.valid());
  t.set_grid(bad, 2, 2, 0, 0, 1, 1);
  EXPECT_FALSE(t.valid());
  t.set_geodetic_grid(e, 2, 2, 89.5 * kTerrainDeg, 0, 1.0 * kTerrainDeg, 1.0 * kTerrainDeg);  // past the pole
  EXPECT_FALSE(t.valid());
  t.set_grid(e, 2, 2, 0, 0, 1, 1);
  EXPECT_TRUE(t.valid());
  t.set_ray(0.0, 10.0);
  EXPECT_FALSE(t.valid());
  EXPECT_TRUE(std::isnan(t.range(p, down)));
  t.set_ray(1e-3, 10.0);
  t.set_plane(0.0);
  EXPECT_NEAR(t.range(p, down), 10.0, 0.5e-3);
}

TEST(Terrain, GrazingRayEndsWithinTheStepBound) {
  // A horizontal ray 1 um over the top of a wide hill: the march's steps fall to the tolerance
  // there, more than max_steps of them: NaN (a miss, which it also is).
  Terrain t;
  t.set_hill(0.0, 100.0, 10000.0);
  t.set_ray(1e-3, 1e5);
  EXPECT_TRUE(std::isnan(t.range(Vec3(-5000, 0, -100.000001), Vec3(1, 0, 0))));
  EXPECT_EQ(Terrain::max_steps, 4096);
}

}  // namespace
