// worldc/sensors/sun.hpp against known dates and closed forms: the equinoxes' and solstices'
// declinations (the sun overhead at the equator and the tropics), the perihelion and aphelion
// distances, the azimuth at local noon, the mirror symmetry about the sun's meridian, ranges and
// special values. The comparison with astropy over 1950-2050 is check_sun.py.
#include <worldc/geodesy.hpp>
#include <worldc/sensors/sun.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using worldc::Geodetic;
using worldc::Vec3;
using worldc::sensors::Sun;
using worldc::sensors::SunSeen;

const double kSunDeg = worldc::pi / 180.0;
// The stated accuracy of the Almanac's formulas (alpha and delta), what the dates below test.
const double kSunTol = 0.01 * kSunDeg;
// The mean obliquity of the ecliptic in 2024 (IAU 2006: 23.4393 - 0.0130 T deg, T = 0.24).
const double kSunObliquity2024 = 23.4362 * kSunDeg;

// Declination of the sun's geocentric direction [rad].
double declination(const Sun& sun) { return std::asin(sun.direction()(2)); }

// The sun at POSIX time t.
Sun sun_at(double t) {
  Sun sun;
  sun.set_time(t);
  return sun;
}

// The point of the ellipsoid at geodetic latitude lat [rad] under the sun's meridian.
Vec3 under_meridian(const Sun& sun, double lat) {
  const Vec3 d = sun.direction();
  const Geodetic g = {lat, std::atan2(d(1), d(0)), 0.0};
  return worldc::ecef_from_geodetic(g);
}

// Times of the equinoxes and solstices of 2024 (U.S. Naval Observatory, to the minute: the
// declination moves by 0.0003 deg in a minute at the equinoxes, far less at the solstices).
const double kMarchEquinox2024 = 1710903960.0;  // 2024-03-20T03:06Z
const double kJuneSolstice2024 = 1718916660.0;  // 2024-06-20T20:51Z
const double kSeptEquinox2024 = 1727009040.0;   // 2024-09-22T12:44Z
const double kDecSolstice2024 = 1734772800.0;   // 2024-12-21T09:20Z

TEST(Sun, EquinoxesPutTheSunOverTheEquator) {
  const double times[] = {kMarchEquinox2024, kSeptEquinox2024};
  for (int i = 0; i < 2; ++i) {
    const Sun sun = sun_at(times[i]);
    EXPECT_NEAR(declination(sun), 0.0, kSunTol) << times[i];
    const SunSeen s = sun.seen_from(under_meridian(sun, 0.0));
    EXPECT_GT(s.elevation, worldc::pi / 2 - kSunTol) << times[i];
  }
}

TEST(Sun, SolsticesPutTheSunOverTheTropics) {
  const Sun june = sun_at(kJuneSolstice2024), december = sun_at(kDecSolstice2024);
  EXPECT_NEAR(declination(june), kSunObliquity2024, kSunTol);
  EXPECT_NEAR(declination(december), -kSunObliquity2024, kSunTol);
  // Overhead at the geodetic latitude equal to the declination (the rays are parallel; the
  // ellipsoid's normal there makes that angle with the equator).
  EXPECT_GT(june.seen_from(under_meridian(june, kSunObliquity2024)).elevation,
            worldc::pi / 2 - kSunTol);
  EXPECT_GT(december.seen_from(under_meridian(december, -kSunObliquity2024)).elevation,
            worldc::pi / 2 - kSunTol);
  // The declination is highest at the solstice: a day before or after, lower by about
  // tan(eps) dlambda^2 / 2 = 0.0034 deg (dlambda = 0.953 deg, the sun's motion in a June day).
  const double before = declination(sun_at(kJuneSolstice2024 - 86400.0));
  const double after = declination(sun_at(kJuneSolstice2024 + 86400.0));
  EXPECT_GT(declination(june), before);
  EXPECT_GT(declination(june), after);
  EXPECT_NEAR(declination(june) - after, 0.0034 * kSunDeg, 0.0003 * kSunDeg);
  EXPECT_NEAR(declination(june) - before, 0.0034 * kSunDeg, 0.0003 * kSunDeg);
}

TEST(Sun, PerihelionAndAphelionDistances) {
  const double au = worldc::sensors::astronomical_unit;
  // 2025-01-04T13:28Z, 0.983 327 au; 2025-07-03T19:55Z, 1.016 644 au (USNO; the formula's
  // 1e-4 au, the Moon's share included).
  EXPECT_NEAR(sun_at(1735997280.0).position().norm() / au, 0.983327, 1e-4);
  EXPECT_NEAR(sun_at(1751572500.0).position().norm() / au, 1.016644, 1e-4);
}

// The time [s] within +-1 h of t0 when the sun crosses the meridian of p: its east component
// (positive before the crossing, the sun moving west) changes sign. Bisection to 1 ms.
double transit(Sun& sun, const Vec3& p, double t0) {
  double lo = t0 - 3600.0, hi = t0 + 3600.0;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    sun.set_time(mid);
    if (std::sin(sun.seen_from(p).azimuth) > 0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Sun, NoonAzimuthIsSouthInTheNorthAndNorthInTheSouth) {
  // At 45 deg N and S, longitude 10 deg E, on four dates of 2024: the sun crosses the meridian
  // within 17 minutes of local mean noon (the equation of time), due south (north) of the point,
  // at the elevation 90 deg - |latitude - declination| (to the parallax, under 0.0024 deg).
  const double days[] = {1704067200.0, 1714521600.0, 1722470400.0, 1733011200.0};  // Jan, May, Aug, Dec 1
  const double lon = 10.0 * kSunDeg;
  for (int i = 0; i < 4; ++i) {
    const double noon = days[i] + 43200.0 - lon / (2 * worldc::pi) * 86400.0;
    for (int hemisphere = -1; hemisphere <= 1; hemisphere += 2) {
      const Geodetic g = {hemisphere * 45.0 * kSunDeg, lon, 300.0};
      const Vec3 p = worldc::ecef_from_geodetic(g);
      Sun sun;
      const double t = transit(sun, p, noon);
      EXPECT_NEAR(t, noon, 17 * 60.0) << days[i];
      sun.set_time(t);
      const SunSeen s = sun.seen_from(p);
      // Due south in the north (azimuth pi), due north in the south (azimuth 0 or 2 pi).
      EXPECT_NEAR(std::cos(s.azimuth), -hemisphere, 1e-9) << days[i];
      EXPECT_NEAR(s.elevation, worldc::pi / 2 - std::fabs(g.latitude - declination(sun)), kSunTol)
          << days[i];
    }
    // Mean noon, with no search: within 8 deg of south (the equation of time's 4.1 deg of hour
    // angle, times up to 1.9 in azimuth at these elevations).
    Sun sun = sun_at(noon);
    const Geodetic g = {45.0 * kSunDeg, lon, 0.0};
    EXPECT_NEAR(sun.seen_from(worldc::ecef_from_geodetic(g)).azimuth, worldc::pi, 8 * kSunDeg);
  }
}

TEST(Sun, MirrorSymmetryAboutTheSunsMeridian) {
  // Points mirrored about the meridian plane that holds the sun see it at the same elevation and
  // at azimuths az and 2 pi - az.
  const double times[] = {-600000000.0, 0.0, 1234567890.0, 2500000000.0};
  const double lats[] = {-70.0, -20.0, 0.0, 35.0, 60.0, 85.0};
  for (int i = 0; i < 4; ++i) {
    const Sun sun = sun_at(times[i]);
    const Vec3 d = sun.direction();
    const double lon_sun = std::atan2(d(1), d(0));
    for (int j = 0; j < 6; ++j) {
      for (double dl = 10.0; dl < 180.0; dl += 40.0) {
        const Geodetic a = {lats[j] * kSunDeg, lon_sun + dl * kSunDeg, 5000.0};
        const Geodetic b = {lats[j] * kSunDeg, lon_sun - dl * kSunDeg, 5000.0};
        const SunSeen sa = sun.seen_from(worldc::ecef_from_geodetic(a));
        const SunSeen sb = sun.seen_from(worldc::ecef_from_geodetic(b));
        EXPECT_NEAR(sa.elevation, sb.elevation, 1e-12);
        EXPECT_NEAR(sa.azimuth + sb.azimuth, 2 * worldc::pi, 1e-11);
      }
    }
  }
}

TEST(Sun, ParallaxAndGeocentricDirection) {
  const Sun sun = sun_at(kJuneSolstice2024);
  const Vec3 d = sun.direction();
  EXPECT_NEAR(d.norm(), 1.0, 1e-15);
  EXPECT_LT((sun.position().normalized() - d).norm(), 1e-15);
  // From the centre the direction is the geocentric one; from a point on the ground at right
  // angles to the sun, it differs by the horizontal parallax, a / R ~ 4.3e-5 rad.
  EXPECT_LT((sun.seen_from(Vec3::Zero()).ecef - d).norm(), 1e-15);
  const Vec3 side = Vec3(-d(1), d(0), 0.0).normalized() * worldc::wgs84::a;
  const double parallax = std::acos(sun.seen_from(side).ecef.dot(d));
  EXPECT_NEAR(parallax, worldc::wgs84::a / sun.position().norm(), 1e-9);
}

TEST(Sun, FrameOverloadMatchesTheGeodeticOne) {
  const Sun sun = sun_at(1600000000.0);
  const Geodetic g = {0.9, -2.1, 12000.0};
  const Vec3 p = worldc::ecef_from_geodetic(g);
  const SunSeen a = sun.seen_from(p);
  const SunSeen b = sun.seen_from(p, worldc::rotation_ecef_from_ned(g.latitude, g.longitude));
  EXPECT_NEAR(a.elevation, b.elevation, 1e-14);
  EXPECT_NEAR(a.azimuth, b.azimuth, 1e-14);
  EXPECT_EQ(a.ecef, b.ecef);
}

TEST(Sun, DefaultTimeValidityAndRanges) {
  const Sun j2000;
  EXPECT_EQ(j2000.time(), 946728000.0);
  const Sun same = sun_at(946728000.0);
  EXPECT_EQ(j2000.position(), same.position());
  EXPECT_TRUE(j2000.within_validity());
  EXPECT_TRUE(sun_at(worldc::sensors::sun_valid_from).within_validity());
  EXPECT_TRUE(sun_at(worldc::sensors::sun_valid_until).within_validity());
  EXPECT_FALSE(sun_at(worldc::sensors::sun_valid_until + 1.0).within_validity());
  EXPECT_FALSE(sun_at(worldc::sensors::sun_valid_from - 1.0).within_validity());
  // Azimuths in [0, 2 pi), elevations in [-pi/2, pi/2], over a day at a few places.
  Sun sun;
  const Geodetic places[] = {{0.7, 0.1, 0.0}, {-1.5, 3.0, 100.0}, {1.57, -1.0, 20000.0}};
  for (double t = 0.0; t < 86400.0; t += 1800.0) {
    sun.set_time(1700000000.0 + t);
    for (int i = 0; i < 3; ++i) {
      const SunSeen s = sun.seen_from(worldc::ecef_from_geodetic(places[i]));
      EXPECT_GE(s.azimuth, 0.0);
      EXPECT_LT(s.azimuth, 2 * worldc::pi);
      EXPECT_LE(std::fabs(s.elevation), worldc::pi / 2);
    }
  }
}

TEST(Sun, NonFiniteTimeGivesNaN) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 2; ++i) {
    const Sun sun = sun_at(bad[i]);
    EXPECT_FALSE(sun.within_validity());
    EXPECT_TRUE(std::isnan(sun.position()(0)));
    const SunSeen s = sun.seen_from(Vec3(worldc::wgs84::a, 0.0, 0.0));
    EXPECT_TRUE(std::isnan(s.elevation));
    EXPECT_TRUE(std::isnan(s.azimuth));
    EXPECT_TRUE(std::isnan(s.ecef(2)));
  }
}

}  // namespace
