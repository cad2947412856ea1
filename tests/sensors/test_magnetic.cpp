// worldc::sensors::MagneticModel (WMM2025) against GeographicLib 2.1's MagneticModel, loading the same model
// (runtime/data/WMM2025.COF, converted here into GeographicLib's file format in the build folder), and
// against closed forms: the elements, the dipole far field, a curl- and divergence-free field, the linear
// secular variation, the poles, the validity dates.
#include <worldc/geodesy.hpp>
#include <worldc/sensors/magnetic.hpp>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticModel.hpp>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using worldc::Vec3;
using worldc::sensors::MagneticElements;
using worldc::sensors::MagneticModel;

const double kMagPi = 3.14159265358979323846;
const double kMagDeg = kMagPi / 180;
const double kMagNT = 1e-9;

// The COF file's coefficients, by (n, m): g, h [nT], their rates [nT/yr].
struct MagCof {
  double g[13][13] = {}, h[13][13] = {}, gt[13][13] = {}, ht[13][13] = {};
};

MagCof read_cof() {
  std::ifstream in(WORLDC_WMM_COF);
  EXPECT_TRUE(in.good()) << WORLDC_WMM_COF;
  MagCof c;
  std::string line;
  std::getline(in, line);  // the header
  int count = 0;
  while (std::getline(in, line) && line.compare(0, 4, "9999") != 0) {
    std::istringstream fields(line);
    int n, m;
    fields >> n >> m;
    fields >> c.g[n][m] >> c.h[n][m] >> c.gt[n][m] >> c.ht[n][m];
    ++count;
  }
  EXPECT_EQ(count, 90);
  return c;
}

// Writes `bytes` to `path` through a file of this process, renamed: the tests run in parallel processes.
void write_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << bytes;
  }
  ASSERT_EQ(std::rename(tmp.c_str(), path.c_str()), 0) << path;
}

// The model in GeographicLib's format (its MagneticModel documentation, "the format of the magnetic model
// files"): NAME.wmm, text metadata, and NAME.wmm.cof, the 8-byte ID then, for the main field and its
// secular variation, N and M as 4-byte integers and the C (cosine, m = 0..M, n = m..N) then S (m = 1..M)
// coefficients as little-endian doubles in column-major order.
const GeographicLib::MagneticModel& geographiclib_wmm2025() {
  static const GeographicLib::MagneticModel* model = [] {
    const MagCof c = read_cof();
    const std::string dir = WORLDC_MAGNETIC_MODEL_DIR;
    write_atomically(dir + "/wmm2025test.wmm",
                     "WMMF-1\n"
                     "Name wmm2025test\n"
                     "Description WMM2025 from worldc's runtime/data/WMM2025.COF\n"
                     "ReleaseDate 2024-11-13\n"
                     "Radius 6371200\n"
                     "NumModels 1\n"
                     "Epoch 2025\n"
                     "DeltaEpoch 5\n"
                     "MinTime 2025\n"
                     "MaxTime 2030\n"
                     "MinHeight -1000\n"
                     "MaxHeight 850000\n"
                     "Normalization Schmidt\n"
                     "ByteOrder Little\n"
                     "ID WMM2025W\n");
    std::string bytes = "WMM2025W";
    auto put_int = [&bytes](std::int32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
    auto put_double = [&bytes](double v) { bytes.append(reinterpret_cast<const char*>(&v), 8); };
    for (int set = 0; set < 2; ++set) {
      put_int(12);
      put_int(12);
      for (int m = 0; m <= 12; ++m)
        for (int n = m; n <= 12; ++n) put_double(set == 0 ? c.g[n][m] : c.gt[n][m]);
      for (int m = 1; m <= 12; ++m)
        for (int n = m; n <= 12; ++n) put_double(set == 0 ? c.h[n][m] : c.ht[n][m]);
    }
    write_atomically(dir + "/wmm2025test.wmm.cof", bytes);
    return new GeographicLib::MagneticModel("wmm2025test", dir);
  }();
  return *model;
}

double max_abs(const Vec3& v) { return v.cwiseAbs().maxCoeff(); }

// Random points over the sphere, heights over the model's range [-1 km, 850 km], dates over its validity.
struct MagCase {
  double year, lat, lon, h;  // [yr], [rad], [rad], [m]
};
std::vector<MagCase> random_cases(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), heights(-1e3, 850e3), years(2025, 2030);
  std::vector<MagCase> cases;
  for (int i = 0; i < count; ++i) {
    const double lat = std::asin(unit(rng)), lon = kMagPi * unit(rng);
    cases.push_back({years(rng), lat, lon, heights(rng)});
  }
  return cases;
}

// The field of GeographicLib [nT]: NED and ECEF.
void geographiclib_field(const MagCase& c, Vec3& ned, Vec3& ecef) {
  double east, north, up;
  geographiclib_wmm2025()(c.year, c.lat / kMagDeg, c.lon / kMagDeg, c.h, east, north, up);
  ned = Vec3(north, east, -up);
  double X, Y, Z;
  std::vector<double> M(9);  // ENU -> ECEF, row-major
  GeographicLib::Geocentric::WGS84().Forward(c.lat / kMagDeg, c.lon / kMagDeg, c.h, X, Y, Z, M);
  ecef = Vec3(M[0] * east + M[1] * north + M[2] * up, M[3] * east + M[4] * north + M[5] * up,
              M[6] * east + M[7] * north + M[8] * up);
}

// 500 random points and dates: the NED and ECEF vectors against GeographicLib's, through both entry points.
// The tolerance, 1e-9 nT = 1.4e-14 of the largest field (~7e4 nT), is about 60 ulp: two double-precision
// sums of 90 terms by different algorithms (GeographicLib's Clenshaw summation in Cartesian coordinates).
TEST(MagneticModel, AgreesWithGeographicLib) {
  MagneticModel model;
  double worst_ned = 0, worst_ecef = 0, worst_at = 0;
  for (const MagCase& c : random_cases(500, 17)) {
    model.set_date(c.year);
    Vec3 ned_ref, ecef_ref;
    geographiclib_field(c, ned_ref, ecef_ref);
    const MagneticElements e = model.at_geodetic(c.lat, c.lon, c.h);
    const worldc::Geodetic g = {c.lat, c.lon, c.h};
    const MagneticElements f = model.at(worldc::ecef_from_geodetic(g));
    worst_ned = std::max(worst_ned, max_abs(e.ned / kMagNT - ned_ref));
    worst_ecef = std::max(worst_ecef, max_abs(e.ecef / kMagNT - ecef_ref));
    worst_at = std::max(worst_at, std::max(max_abs(f.ned / kMagNT - ned_ref), max_abs(f.ecef / kMagNT - ecef_ref)));
  }
  std::printf("worst against GeographicLib [nT]: ned %.3g, ecef %.3g, at(ecef) %.3g\n", worst_ned, worst_ecef,
              worst_at);
  EXPECT_LT(worst_ned, 1e-9);
  EXPECT_LT(worst_ecef, 1e-9);
  EXPECT_LT(worst_at, 1e-9);
}

// NOAA's 100 published test values (magnetic_test_values.csv, the reference of check_magnetic.py): ours and
// GeographicLib agree there within 1e-9 nT, and both differ from the published X by up to 7.2e-4 nT and Z by up
// to 2.2e-6 nT, beyond the printing's 0.5e-6 nT (Y within it): the published values' own error, the same for
// two independent implementations. check_magnetic.py's tolerances are these bounds.
TEST(MagneticModel, NoaaTestValuesThroughGeographicLib) {
  std::ifstream in(WORLDC_WMM_TEST_VALUES);
  ASSERT_TRUE(in.good()) << WORLDC_WMM_TEST_VALUES;
  std::string line;
  MagneticModel model;
  int count = 0;
  double worst_ours = 0, worst_noaa[3] = {0, 0, 0};
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'd') continue;  // comments, the header
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double year, alt, lat, lon, noaa[3];
    fields >> year >> alt >> lat >> lon >> noaa[0] >> noaa[1] >> noaa[2];
    const MagCase c = {year, lat * kMagDeg, lon * kMagDeg, 1000 * alt};
    Vec3 ned_ref, ecef_ref;
    geographiclib_field(c, ned_ref, ecef_ref);
    model.set_date(year);
    worst_ours = std::max(worst_ours, max_abs(model.at_geodetic(c.lat, c.lon, c.h).ned / kMagNT - ned_ref));
    for (int k = 0; k < 3; ++k) worst_noaa[k] = std::max(worst_noaa[k], std::abs(ned_ref(k) - noaa[k]));
    ++count;
  }
  EXPECT_EQ(count, 100);
  std::printf("NOAA's points: ours - GeographicLib %.3g nT; GeographicLib - NOAA: X %.3g, Y %.3g, Z %.3g nT\n",
              worst_ours, worst_noaa[0], worst_noaa[1], worst_noaa[2]);
  EXPECT_LT(worst_ours, 1e-9);
  EXPECT_LT(worst_noaa[0], 1e-3);
  EXPECT_LT(worst_noaa[1], 0.5e-6 + 1e-8);
  EXPECT_LT(worst_noaa[2], 3e-6);
}

// GeographicLib at the poles and on the polar axis (its own handling of the poles differs: Cartesian).
TEST(MagneticModel, AgreesWithGeographicLibAtThePoles) {
  MagneticModel model;
  model.set_date(2027.25);
  for (double lat : {90.0, -90.0, 90 - 1e-7, -90 + 1e-9})
    for (double lon : {0.0, 37.0, -120.0})
      for (double h : {0.0, 400e3}) {
        const MagCase c = {2027.25, lat * kMagDeg, lon * kMagDeg, h};
        Vec3 ned_ref, ecef_ref;
        geographiclib_field(c, ned_ref, ecef_ref);
        const MagneticElements e = model.at_geodetic(c.lat, c.lon, c.h);
        EXPECT_LT(max_abs(e.ned / kMagNT - ned_ref), 1e-9) << lat << " " << lon;
        EXPECT_LT(max_abs(e.ecef / kMagNT - ecef_ref), 1e-9) << lat << " " << lon;
      }
  // On the polar axis, at(): longitude 0 by geodetic_from_ecef's convention; the ECEF vector is the same.
  const MagCase c = {2027.25, kMagPi / 2, 0, 1000};
  Vec3 ned_ref, ecef_ref;
  geographiclib_field(c, ned_ref, ecef_ref);
  const MagneticElements e = model.at(Vec3(0, 0, worldc::wgs84::b + 1000));
  EXPECT_LT(max_abs(e.ecef / kMagNT - ecef_ref), 1e-9);
  EXPECT_LT(max_abs(e.ned / kMagNT - ned_ref), 1e-9);
}

TEST(MagneticModel, ElementsAreThoseOfTheVector) {
  MagneticModel model;
  model.set_date(2028.5);
  for (const MagCase& c : random_cases(50, 5)) {
    const MagneticElements e = model.at_geodetic(c.lat, c.lon, c.h);
    const double X = e.ned(0), Y = e.ned(1), Z = e.ned(2);
    EXPECT_NEAR(e.horizontal, std::hypot(X, Y), 1e-15 * e.total);
    EXPECT_NEAR(e.total, e.ned.norm(), 1e-15 * e.total);
    EXPECT_NEAR(e.total, e.ecef.norm(), 1e-15 * e.total);
    EXPECT_NEAR(e.declination, std::atan2(Y, X), 1e-15);
    EXPECT_NEAR(e.inclination, std::atan2(Z, e.horizontal), 1e-15);
    const Vec3 back = worldc::rotation_ecef_from_ned(c.lat, c.lon).transpose() * e.ecef;
    EXPECT_LT(max_abs(back - e.ned), 1e-15 * e.total);
    // The Earth's field: 20 000 to 70 000 nT at the surface, weaker above (~(a / r)^3).
    EXPECT_GT(e.total, 15000 * kMagNT);
    EXPECT_LT(e.total, 70000 * kMagNT);
  }
}

// Far from the Earth the dipole (n = 1) dominates: B = a^3 (3 (g.u) u - g) / r^3 in ECEF, g = (g11, h11, g10)
// at the date, u = p / r: the axes, signs and units of the ECEF vector. The quadrupole is at most about
// (3 / 2) (a / r) |g2| / |g1| sqrt(3) = 4.7e-5 of it at r = 1e4 a (|g2| / |g1| = 5334 / 29735 at the epoch).
TEST(MagneticModel, FarFieldIsTheDipole) {
  MagneticModel model;
  model.set_date(2030.0);
  const double a = 6371200.0, r = 1e4 * a, t = 5;
  const Vec3 gv(-1410.8 + t * 9.7, 4545.4 + t * -21.5, -29351.8 + t * 12.0);  // g11, h11, g10 [nT]
  for (const MagCase& c : random_cases(20, 9)) {
    const Vec3 u(std::cos(c.lat) * std::cos(c.lon), std::cos(c.lat) * std::sin(c.lon), std::sin(c.lat));
    const Vec3 dipole = (3 * gv.dot(u) * u - gv) * std::pow(a / r, 3) * kMagNT;
    const MagneticElements e = model.at(r * u);
    EXPECT_LT((e.ecef - dipole).norm(), 1e-4 * dipole.norm());
  }
}

// Outside the Earth's sources the field is a potential field: curl B = 0 and div B = 0, by central differences
// of the ECEF vector (step 10 m: truncation ~ (10 m)^2 |B'''| ~ 1e-9 of |B| / 1 m, roundoff ~ 1e-16 |B| / 10 m).
TEST(MagneticModel, FieldIsCurlAndDivergenceFree) {
  MagneticModel model;
  model.set_date(2026.0);
  const double step = 10;
  for (const MagCase& c : random_cases(10, 3)) {
    const worldc::Geodetic g = {c.lat, c.lon, c.h};
    const Vec3 p = worldc::ecef_from_geodetic(g);
    Vec3 d[3];  // d[j] = dB/dx_j
    for (int j = 0; j < 3; ++j) {
      const Vec3 dp = Vec3::Unit(j) * step;
      d[j] = (model.at(p + dp).ecef - model.at(p - dp).ecef) / (2 * step);
    }
    const double gradient = std::max({d[0].norm(), d[1].norm(), d[2].norm()});
    const Vec3 curl(d[1](2) - d[2](1), d[2](0) - d[0](2), d[0](1) - d[1](0));
    EXPECT_LT(curl.norm(), 1e-7 * gradient);
    EXPECT_LT(std::abs(d[0](0) + d[1](1) + d[2](2)), 1e-7 * gradient);
  }
}

// The coefficients are linear in time, so is the field.
TEST(MagneticModel, SecularVariationIsLinear) {
  MagneticModel a, b, m;
  a.set_date(2025.0);
  b.set_date(2030.0);
  m.set_date(2027.5);
  for (const MagCase& c : random_cases(20, 11)) {
    const Vec3 mean = (a.at_geodetic(c.lat, c.lon, c.h).ned + b.at_geodetic(c.lat, c.lon, c.h).ned) / 2;
    EXPECT_LT(max_abs(m.at_geodetic(c.lat, c.lon, c.h).ned - mean), 1e-14 * 7e4 * kMagNT);
  }
}

TEST(MagneticModel, DefaultIsTheEpoch) {
  MagneticModel d, e;
  e.set_date(2025.0);
  EXPECT_EQ(d.date(), 2025.0);
  EXPECT_TRUE(d.valid());
  const MagneticElements x = d.at_geodetic(0.3, -1.2, 500), y = e.at_geodetic(0.3, -1.2, 500);
  EXPECT_EQ(x.ned, y.ned);
}

// At a pole the NED frame is the meridian's: the ECEF vector does not depend on the longitude, and the
// field is continuous as the pole is approached.
TEST(MagneticModel, PolesAreRegular) {
  MagneticModel model;
  for (double lat : {kMagPi / 2, -kMagPi / 2}) {
    const Vec3 b0 = model.at_geodetic(lat, 0, 0).ecef;
    for (double lon : {0.5, 2.0, -3.0}) {
      EXPECT_LT(max_abs(model.at_geodetic(lat, lon, 0).ecef - b0), 1e-20);
      EXPECT_TRUE(model.at_geodetic(lat, lon, 0).ned.allFinite());
    }
    const double near = lat > 0 ? lat - 1e-9 : lat + 1e-9;  // 6 mm from the pole
    EXPECT_LT((model.at_geodetic(near, 1.0, 0).ecef - b0).norm(), 1e-6 * b0.norm());
    const Vec3 axis(0, 0, lat > 0 ? worldc::wgs84::b : -worldc::wgs84::b);
    EXPECT_LT(max_abs(model.at(axis).ecef - b0), 1e-18);
  }
}

TEST(MagneticModel, DatesOutsideTheValidityGiveNaN) {
  MagneticModel model;
  for (double year : {2024.999999, 2030.000001, -1e300, std::nan("")}) {
    model.set_date(year);
    EXPECT_FALSE(model.valid()) << year;
    const MagneticElements e = model.at_geodetic(0.5, 0.5, 0);
    EXPECT_TRUE(std::isnan(e.ned(0)) && std::isnan(e.ned(1)) && std::isnan(e.ned(2)));
    EXPECT_TRUE(std::isnan(e.ecef(0)) && std::isnan(e.ecef(1)) && std::isnan(e.ecef(2)));
    EXPECT_TRUE(std::isnan(e.declination) && std::isnan(e.inclination));
    EXPECT_TRUE(std::isnan(e.horizontal) && std::isnan(e.total));
    EXPECT_TRUE(std::isnan(model.at(Vec3(7e6, 0, 0)).total));
  }
  for (double year : {worldc::sensors::wmm_valid_from, worldc::sensors::wmm_valid_until}) {
    model.set_date(year);
    EXPECT_TRUE(model.valid());
    EXPECT_TRUE(model.at_geodetic(0.5, 0.5, 0).ned.allFinite());
  }
}

// The generated table is the COF file's.
TEST(MagneticModel, TableIsTheCofFile) {
  const MagCof c = read_cof();
  namespace w = worldc::sensors::wmm2025;
  for (int n = 1; n <= 12; ++n)
    for (int m = 0; m <= n; ++m) {
      const int k = n * (n + 1) / 2 + m;
      EXPECT_EQ(w::g[k], c.g[n][m]);
      EXPECT_EQ(w::h[k], c.h[n][m]);
      EXPECT_EQ(w::g_rate[k], c.gt[n][m]);
      EXPECT_EQ(w::h_rate[k], c.ht[n][m]);
    }
  EXPECT_EQ(w::g[0], 0.0);
}

}  // namespace
