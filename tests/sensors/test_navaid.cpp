// worldc::sensors::Station (VOR, DME, TACAN, ILS) against closed forms: points placed at known NED
// offsets from stations (the azimuth is then exact), the cardinal directions on the equator and at
// the pole, the wrapping to [0, 2 pi), the points on the station's normal, and the localizer and
// glide-slope angles at known geometries.  The random comparison with GeographicLib and numpy is
// check_navaid.py.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <worldc/geodesy.hpp>
#include <worldc/sensors/navaid.hpp>

namespace {

using worldc::Geodetic;
using worldc::Mat3;
using worldc::Vec3;
using worldc::sensors::Station;

const double kNavaidPi = 3.14159265358979323846;
const double kNavaidDeg = kNavaidPi / 180.0;
const double kNavaidEps = std::numeric_limits<double>::epsilon();

Geodetic navaid_geodetic(double latitude_deg, double longitude_deg, double height) {
  Geodetic g = {latitude_deg * kNavaidDeg, longitude_deg * kNavaidDeg, height};
  return g;
}

/// The ECEF position of a point at the offset (north, east, down) [m] in the NED frame at g.
Vec3 navaid_at_ned_offset(const Geodetic& g, const Vec3& ned) {
  Vec3 p;
  Mat3 R_ecef_ned;
  worldc::ned_frame_at(g, p, R_ecef_ned);
  return p + R_ecef_ned * ned;
}

/// The difference a - b of two angles, wrapped to (-pi, pi].
double navaid_angle_difference(double a, double b) {
  double d = std::fmod(a - b, 2 * kNavaidPi);
  if (d > kNavaidPi) d -= 2 * kNavaidPi;
  if (d <= -kNavaidPi) d += 2 * kNavaidPi;
  return d;
}

TEST(Navaid, Defaults) {
  const Station station;
  EXPECT_EQ(station.variation(), 0.0);
  EXPECT_DOUBLE_EQ(station.glide_angle(), 3.0 * kNavaidDeg);
  Station set;
  set.set_variation(-0.2);
  set.set_glide_angle(0.05);
  EXPECT_EQ(set.variation(), -0.2);
  EXPECT_EQ(set.glide_angle(), 0.05);
}

// On the equator at Greenwich, north is +z_ecef and east +y_ecef: the four cardinal points.
TEST(Navaid, CardinalDirectionsOnTheEquator) {
  const Station station;
  const Vec3 s(worldc::wgs84::a, 0.0, 0.0);
  EXPECT_EQ(station.radial(s, s + Vec3(0.0, 0.0, 1000.0)), 0.0);
  EXPECT_DOUBLE_EQ(station.radial(s, s + Vec3(0.0, 1000.0, 0.0)), kNavaidPi / 2);
  EXPECT_DOUBLE_EQ(station.radial(s, s + Vec3(0.0, 0.0, -1000.0)), kNavaidPi);
  EXPECT_DOUBLE_EQ(station.radial(s, s + Vec3(0.0, -1000.0, 0.0)), 3 * kNavaidPi / 2);
  EXPECT_DOUBLE_EQ(station.radial(s, s + Vec3(0.0, 1000.0, 1000.0)), kNavaidPi / 4);
}

// An east variation turns magnetic north east of true north: a point due true north is on the
// radial 360 deg - variation; a west variation the other way.
TEST(Navaid, VariationIsSubtracted) {
  Station station;
  const Geodetic g = navaid_geodetic(47.3, 8.5, 420.0);
  const Vec3 s = worldc::ecef_from_geodetic(g);
  const Vec3 north = navaid_at_ned_offset(g, Vec3(20000.0, 0.0, 0.0));
  const Vec3 east = navaid_at_ned_offset(g, Vec3(0.0, 20000.0, 0.0));
  const double tolerance = 8 * kNavaidEps * worldc::wgs84::a / 20000.0;  // ECEF rounding / distance
  station.set_variation(10 * kNavaidDeg);
  EXPECT_NEAR(station.radial(s, north), 350 * kNavaidDeg, tolerance);
  EXPECT_NEAR(station.radial(s, east), 80 * kNavaidDeg, tolerance);
  EXPECT_NEAR(station.azimuth(s, east), 90 * kNavaidDeg, tolerance);
  station.set_variation(-10 * kNavaidDeg);
  EXPECT_NEAR(station.radial(s, north), 10 * kNavaidDeg, tolerance);
  EXPECT_NEAR(station.radial(s, east), 100 * kNavaidDeg, tolerance);
}

// A point at the NED offset (n, e, d) of the station has the azimuth atan2(e, n), whatever d (the
// vertical plane through the station's normal) and whatever the station's height (the normal is
// the same line): exact up to rounding, at stations from the equator to near the poles.
TEST(Navaid, AzimuthIsTheStationsNedAzimuth) {
  const Station station;
  const double latitudes[] = {-89.5, -60.0, -12.0, 0.0, 33.3, 71.0, 89.9};
  const double offsets[][3] = {{1000.0, 0.0, 0.0},        {3.0, 4.0, -12000.0},
                               {-250000.0, 90000.0, 9000.0}, {-1.0, -1.0, 0.0},
                               {0.5, -300000.0, -15000.0},  {350000.0, -200000.0, 12000.0}};
  for (double latitude : latitudes) {
    for (const double* o : offsets) {
      for (double height : {-50.0, 900.0, 11000.0}) {
        const Geodetic g = navaid_geodetic(latitude, -123.4, height);
        const Vec3 s = worldc::ecef_from_geodetic(g);
        const Vec3 p = navaid_at_ned_offset(g, Vec3(o[0], o[1], o[2]));
        double expected = std::atan2(o[1], o[0]);
        if (expected < 0) expected += 2 * kNavaidPi;
        // The rounding of |p| ~ 6.4e6 m (1e-9 m) over the horizontal distance, and of the normal.
        const double tolerance = 8 * kNavaidEps * (worldc::wgs84::a + std::fabs(o[2])) / std::hypot(o[0], o[1]);
        EXPECT_NEAR(navaid_angle_difference(station.azimuth(s, p), expected), 0.0, tolerance)
            << "latitude " << latitude << " offset " << o[0] << " " << o[1] << " " << o[2] << " height "
            << height;
      }
    }
  }
}

// Air-to-air TACAN: the station moves; the bearing is in the NED of where it is now.
TEST(Navaid, MovingStation) {
  const Station station;
  const Geodetic here = navaid_geodetic(10.0, 20.0, 9000.0), there = navaid_geodetic(10.5, 20.0, 9000.0);
  const Vec3 tanker = worldc::ecef_from_geodetic(there);
  const Vec3 receiver = navaid_at_ned_offset(there, Vec3(0.0, 30000.0, 0.0));
  EXPECT_NEAR(station.radial(tanker, receiver), kNavaidPi / 2, 8 * kNavaidEps * worldc::wgs84::a / 30000.0);
  EXPECT_NEAR(station.slant_range(tanker, receiver), 30000.0, 1e-8);
  // The same receiver seen from the tanker's earlier position, half a degree (55 km) south.
  const double from_here = station.radial(worldc::ecef_from_geodetic(here), receiver);
  EXPECT_NEAR(from_here, std::atan2(30000.0, 55300.0), 0.01);
  // From a point 10 km east of `there`, the receiver is not due east in that point's NED: the
  // meridians converge by 10 km / N tan(phi) = 2.9e-4 rad, and the bearing is that of the NED there.
  const Vec3 east_of_there = navaid_at_ned_offset(there, Vec3(0.0, 10000.0, 0.0));
  const double convergence = 10000.0 / worldc::prime_vertical_radius(there.latitude) * std::tan(there.latitude);
  EXPECT_NEAR(station.radial(east_of_there, receiver), kNavaidPi / 2 + convergence, 2e-6);
}

// At the north pole geodetic_from_ecef gives longitude 0, so north is -x_ecef and east +y_ecef.
TEST(Navaid, NorthPole) {
  const Station station;
  const Vec3 pole(0.0, 0.0, worldc::wgs84::b);
  EXPECT_EQ(station.radial(pole, pole + Vec3(-1000.0, 0.0, -10.0)), 0.0);
  EXPECT_DOUBLE_EQ(station.radial(pole, pole + Vec3(0.0, 1000.0, -10.0)), kNavaidPi / 2);
  EXPECT_DOUBLE_EQ(station.radial(pole, pole + Vec3(1000.0, 0.0, -10.0)), kNavaidPi);
}

// On the station's normal (overhead or below) north = east = 0: azimuth 0, radial -variation.
TEST(Navaid, PointOnTheNormal) {
  Station station;
  const Geodetic g = navaid_geodetic(-33.9, 151.2, 6.0);
  const Vec3 s = worldc::ecef_from_geodetic(g);
  EXPECT_EQ(station.azimuth(s, s), 0.0);
  station.set_variation(12.5 * kNavaidDeg);
  EXPECT_DOUBLE_EQ(station.radial(s, s), 2 * kNavaidPi - 12.5 * kNavaidDeg);
  // 10 km overhead: north and east are rounding, the result is still an angle of [0, 2 pi).
  const double r = station.radial(s, navaid_at_ned_offset(g, Vec3(0.0, 0.0, -10000.0)));
  EXPECT_GE(r, 0.0);
  EXPECT_LT(r, 2 * kNavaidPi);
}

// Every result in [0, 2 pi): large variations of either sign, and a true azimuth a hair below 0,
// whose sum with 2 pi rounds to 2 pi itself (which belongs to 0).
TEST(Navaid, WrapsToZeroTwoPi) {
  Station station;
  const Vec3 s(worldc::wgs84::a, 0.0, 0.0);
  const Vec3 hair_west = s + Vec3(0.0, -1e-9, 20000.0);  // azimuth -5e-14: 2 pi - 5e-14
  EXPECT_LT(station.radial(s, hair_west), 2 * kNavaidPi);
  EXPECT_NEAR(station.radial(s, hair_west), 2 * kNavaidPi, 1e-13);
  const Vec3 tiny_west = s + Vec3(0.0, -1e-300, 1.0);  // atan2 = -1e-300, 2 pi - 1e-300 rounds to 2 pi
  EXPECT_EQ(station.azimuth(s, tiny_west), 0.0);
  const Vec3 east = s + Vec3(0.0, 1000.0, 0.0);
  for (double variation : {-7.0, -2 * kNavaidPi, -kNavaidPi / 2, 0.0, kNavaidPi / 2, 2 * kNavaidPi, 7.0, 100.0}) {
    station.set_variation(variation);
    for (const Vec3& p : {hair_west, tiny_west, east}) {
      const double r = station.radial(s, p);
      EXPECT_GE(r, 0.0) << variation;
      EXPECT_LT(r, 2 * kNavaidPi) << variation;
      EXPECT_NEAR(navaid_angle_difference(r, station.azimuth(s, p) - variation), 0.0, 1e-13) << variation;
    }
  }
}

TEST(Navaid, SlantRange) {
  const Station station;
  const Vec3 s(worldc::wgs84::a, 0.0, 0.0);
  EXPECT_EQ(station.slant_range(s, s), 0.0);
  EXPECT_EQ(station.slant_range(s, s + Vec3(3000.0, 4000.0, 0.0)), 5000.0);
  EXPECT_EQ(station.slant_range(s, s + Vec3(0.0, -2000.0, 0.0)), 2000.0);
  const Vec3 a(-2694892.46, -4297418.45, 3854579.18), b(-2600000.0, -4400000.0, 3800000.0);
  EXPECT_EQ(station.slant_range(a, b), station.slant_range(b, a));
  EXPECT_NEAR(station.slant_range(a, b), (b - a).norm(), 4 * kNavaidEps * (b - a).norm());
  // DME reads the slant, not the ground distance: 10 km overhead is 10 km.
  const Geodetic g = navaid_geodetic(51.47, -0.45, 25.0);
  EXPECT_NEAR(station.slant_range(worldc::ecef_from_geodetic(g), navaid_at_ned_offset(g, Vec3(0.0, 0.0, -10000.0))),
              10000.0, 1e-8);
}

TEST(Navaid, Localizer) {
  const Station station;
  // On the course line, on approach (x < 0), at any height.
  EXPECT_EQ(station.localizer_deviation(Vec3(-5000.0, 0.0, -300.0)), 0.0);
  EXPECT_EQ(station.localizer_deviation(Vec3(-5000.0, -0.0, 0.0)), 0.0);
  // Right of course is positive, left negative.
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(-1000.0, 1000.0, -50.0)), kNavaidPi / 4);
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(-1000.0, -1000.0, -50.0)), -kNavaidPi / 4);
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(-10000.0, 87.5, -500.0)), std::atan(87.5 / 10000.0));
  // Abeam the antenna, and behind it (the back course).
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(0.0, 200.0, 0.0)), kNavaidPi / 2);
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(0.0, -200.0, 0.0)), -kNavaidPi / 2);
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(3000.0, 0.0, 0.0)), kNavaidPi);
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(3000.0, -0.0, 0.0)), kNavaidPi);  // (-pi, pi]
  EXPECT_DOUBLE_EQ(station.localizer_deviation(Vec3(3000.0, -3000.0, 0.0)), -3 * kNavaidPi / 4);
  // The antenna and its vertical: 0, for x = +0 and x = -0.
  EXPECT_EQ(station.localizer_deviation(Vec3(0.0, 0.0, 0.0)), 0.0);
  EXPECT_EQ(station.localizer_deviation(Vec3(-0.0, 0.0, -100.0)), 0.0);
}

TEST(Navaid, GlideSlope) {
  Station station;
  const double angle = 3 * kNavaidDeg;
  // On the 3 deg path, straight in and off the course line (the path is a cone about the antenna).
  const double d = 9260.0;  // 5 NM
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-d, 0.0, -d * std::tan(angle))), 0.0, 2 * kNavaidEps);
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-0.6 * d, 0.8 * d, -d * std::tan(angle))), 0.0, 2 * kNavaidEps);
  // Above the path positive, below negative, on the ground -angle.
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-d, 0.0, -d * std::tan(4 * kNavaidDeg))), kNavaidDeg, 1e-15);
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-d, 0.0, -d * std::tan(2 * kNavaidDeg))), -kNavaidDeg, 1e-15);
  EXPECT_DOUBLE_EQ(station.glide_slope_deviation(Vec3(-d, 0.0, 0.0)), -angle);
  // Straight above and below the antenna, and the antenna itself.
  EXPECT_DOUBLE_EQ(station.glide_slope_deviation(Vec3(0.0, 0.0, -100.0)), kNavaidPi / 2 - angle);
  EXPECT_DOUBLE_EQ(station.glide_slope_deviation(Vec3(0.0, 0.0, 100.0)), -kNavaidPi / 2 - angle);
  EXPECT_DOUBLE_EQ(station.glide_slope_deviation(Vec3(0.0, 0.0, 0.0)), -angle);
  // Another glide angle.
  station.set_glide_angle(5.5 * kNavaidDeg);
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-d, 0.0, -d * std::tan(5.5 * kNavaidDeg))), 0.0, 2 * kNavaidEps);
  EXPECT_NEAR(station.glide_slope_deviation(Vec3(-d, 0.0, -d)), 39.5 * kNavaidDeg, 1e-15);
}

}  // namespace
