// The code worldc generates for examples/refueling.world against independent references:
// hand-computed values at two literal configurations, then every query over a deterministic
// pseudo-random sample and edge cases against GeographicLib (WGS-84, the local frame) and KDL
// (rotations and frame composition).  Tolerances and their reasons: reference.hpp.
#include "../support/valid_arguments.hpp"
#include "refueling_reference.hpp"

#include <GeographicLib/Ellipsoid.hpp>
#include <gtest/gtest.h>

namespace {

using ref::deg;
using ref::kPi;

// ---- The references' own conventions, on cases whose answer is known without them.

TEST(RefuelingReference, NedAtTheEquatorAndThePole) {
  // lat 0, lon 0: north = +z_ecef, east = +y_ecef, down = -x_ecef, origin (a, 0, 0).
  KDL::Frame f = ref::ecef_from_ned(0.0, 0.0, 0.0);
  EXPECT_TRUE(KDL::Equal(f.M, KDL::Rotation(0, 0, -1, 0, 1, 0, 1, 0, 0), 1e-15));
  EXPECT_NEAR(f.p.x(), 6378137.0, 1e-9);
  // lat 0, lon 90 deg: east = -x_ecef.
  f = ref::ecef_from_ned(0.0, 90.0, 0.0);
  EXPECT_TRUE(KDL::Equal(f.M.UnitY(), KDL::Vector(-1, 0, 0), 1e-15));
  // North pole, lon 0: north = -x_ecef, east = +y_ecef, down = -z_ecef, origin (0, 0, b).
  f = ref::ecef_from_ned(90.0, 0.0, 100.0);
  EXPECT_TRUE(KDL::Equal(f.M, KDL::Rotation(-1, 0, 0, 0, 1, 0, 0, 0, -1), 1e-15));
  EXPECT_NEAR(f.p.z(), 6378137.0 * (1 - 1 / 298.257223563) + 100.0, 1e-9);
}

TEST(RefuelingReference, KdlRpyIsAerospace321) {
  // Yaw 90 deg turns x (north) into y (east); pitch 10 deg raises the nose (-z is up in NED).
  EXPECT_TRUE(KDL::Equal(KDL::Rotation::RPY(0, 0, deg(90)) * KDL::Vector(1, 0, 0),
                         KDL::Vector(0, 1, 0), 1e-15));
  EXPECT_TRUE(KDL::Equal(KDL::Rotation::RPY(0, deg(10), 0) * KDL::Vector(1, 0, 0),
                         KDL::Vector(std::cos(deg(10)), 0, -std::sin(deg(10))), 1e-15));
  // Rz(yaw) Ry(pitch) Rx(roll): the roll acts first, about the body x axis.
  const double y = 0.3, p = -0.4, r = 1.1;
  EXPECT_TRUE(KDL::Equal(KDL::Rotation::RPY(r, p, y),
                         KDL::Rotation::RotZ(y) * KDL::Rotation::RotY(p) * KDL::Rotation::RotX(r),
                         1e-15));
}

TEST(RefuelingReference, TransportRateAgainstFiniteDifferencesOfTheNedFrame) {
  // Omega defined by d/dt R_ecef_ned = R_ecef_ned [Omega]x: central differences of GeographicLib's
  // NED frames along a geodetic track with lat' = v_n / (M + h), lon' = v_e / ((N + h) cos lat).
  const GeographicLib::Ellipsoid& e = GeographicLib::Ellipsoid::WGS84();
  for (double lat : {-70.0, -10.0, 0.0, 35.0, 80.0})
    for (double h : {0.0, 11000.0}) {
      const double vn = 180.0, ve = -140.0,
                   dt = 0.1;  // s: rounding ~1e-16 / dt, truncation ~(rate dt)^2
      const double lat_rate = vn / (e.MeridionalCurvatureRadius(lat) + h) * (180 / kPi);
      const double lon_rate =
          ve / ((e.TransverseCurvatureRadius(lat) + h) * std::cos(deg(lat))) * (180 / kPi);
      const KDL::Rotation R0 = ref::ecef_from_ned(lat, 20.0, h).M;
      const KDL::Rotation Rp = ref::ecef_from_ned(lat + lat_rate * dt, 20.0 + lon_rate * dt, h).M;
      const KDL::Rotation Rm = ref::ecef_from_ned(lat - lat_rate * dt, 20.0 - lon_rate * dt, h).M;
      // [Omega]x ~ R0^T (Rp - Rm) / (2 dt); its (2,1), (0,2), (1,0) entries.
      double W[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          W[i][j] = 0;
          for (int k = 0; k < 3; ++k) W[i][j] += R0(k, i) * (Rp(k, j) - Rm(k, j)) / (2 * dt);
        }
      const KDL::Vector fd(W[2][1], W[0][2], W[1][0]);
      const KDL::Vector closed = ref::transport_rate_ned(lat, h, vn, ve);
      EXPECT_LT((fd - closed).Norm(), 1e-9 * closed.Norm()) << lat << " deg, " << h << " m";
    }
}

// ---- Hand-computed values (no library in the expectation).

TEST(Refueling, LiteralAtTheEquatorLevelFlight) {
  // Both aircraft at lat 0, lon 0, h 0, all angles 0, drogue at the hose exit: body axes = NED =
  // (+z_ecef, +y_ecef, -x_ecef).
  refueling::World world;
  worldc::Status status;
  const refueling::View& v = world.synchronize(ref::valid_defaults(), status);
  ASSERT_TRUE(status.is_ok());

  // ProbeTip - HoseExit = (8.2 + 20.1, 0.6 - 8.5, -1.1 - 1.2).
  const auto pid = v.probe_in_drogue();
  EXPECT_NEAR(pid.position().x(), 28.3, 1e-9);
  EXPECT_NEAR(pid.position().y(), -7.9, 1e-9);
  EXPECT_NEAR(pid.position().z(), -2.3, 1e-9);
  EXPECT_TRUE(pid.orientation().matrix().isIdentity(1e-15));

  // (a, 0, 0) + 8.2 z + 0.6 y - 1.1 (-x).
  const auto pp = v.probe_position();
  EXPECT_NEAR(pp.x(), 6378137.0 + 1.1, 1e-9);
  EXPECT_NEAR(pp.y(), 0.6, 1e-9);
  EXPECT_NEAR(pp.z(), 8.2, 1e-9);

  const auto rit = v.receiver_in_tanker();
  EXPECT_NEAR(rit.position().xyz().norm(), 0.0, 1e-9);
  EXPECT_TRUE(rit.orientation().matrix().isIdentity(1e-15));

  // Drogue - HDU = (-26.1, 8.5, 1.7) in body axes, in HDU axes Ry(10 deg)^T of it.
  const double c = std::cos(deg(10)), s = std::sin(deg(10));
  const auto dih = v.drogue_in_hdu();
  EXPECT_NEAR(dih.x(), c * -26.1 - s * 1.7, 1e-9);
  EXPECT_NEAR(dih.y(), 8.5, 1e-9);
  EXPECT_NEAR(dih.z(), s * -26.1 + c * 1.7, 1e-9);
  EXPECT_NEAR(dih.spherical().range, std::sqrt(26.1 * 26.1 + 8.5 * 8.5 + 1.7 * 1.7), 1e-9);

  // The HDU point (1, 0, 0): the HDU origin (a + 0.5, 0, 6) plus its x axis, (sin 10, 0, cos 10).
  const auto hpw = v.hdu_point_wgs84(worldc::Point<refueling::frame::ReceiverHDU>(1.0, 0.0, 0.0), valid_arguments());
  EXPECT_NEAR(hpw.x(), 6378137.0 + 0.5 + s, 1e-9);
  EXPECT_NEAR(hpw.y(), 0.0, 1e-9);
  EXPECT_NEAR(hpw.z(), 6.0 + c, 1e-9);

  // TankerWake: yaw 180 deg, x aft.  Yaw is documented in (-pi, pi]: +pi.
  const auto wa = v.wake_attitude();
  EXPECT_TRUE(wa.matrix().isApprox(worldc::Vec3(-1, -1, 1).asDiagonal().toDenseMatrix(), 1e-15));
  EXPECT_NEAR(wa.euler321().yaw, kPi, 1e-15);
  EXPECT_NEAR(wa.euler321().pitch, 0.0, 1e-15);
  EXPECT_NEAR(wa.euler321().roll, 0.0, 1e-15);
}

TEST(Refueling, LiteralMotionAtTheEquator) {
  // Both aircraft at lat 0, lon 0, h 0 heading north at 200 m/s, the receiver yawing at 0.1 rad/s,
  // the drogue moving at (1, -2, 0.5) m/s in HoseExit axes (= the tanker's body = NED axes).
  refueling::Inputs in = ref::valid_defaults();
  in.TankerBody.velocity.x = 200.0;
  in.ReceiverBody.velocity.x = 200.0;
  in.ReceiverBody.angular_velocity.z = 0.1;
  in.Drogue.velocity.x = 1.0;
  in.Drogue.velocity.y = -2.0;
  in.Drogue.velocity.z = 0.5;
  refueling::World world;
  worldc::Status status;
  const refueling::View& v = world.synchronize(in, status);
  ASSERT_TRUE(status.is_ok());

  // The probe moves by (0, 0, 0.1) x (8.2, 0.6, -1.1) = (-0.06, 0.82, 0) relative to the tanker,
  // the drogue by (1, -2, 0.5): the closure velocity is their difference.
  EXPECT_NEAR(v.closure_velocity().x(), -0.06 - 1.0, 1e-9);
  EXPECT_NEAR(v.closure_velocity().y(), 0.82 + 2.0, 1e-9);
  EXPECT_NEAR(v.closure_velocity().z(), -0.5, 1e-9);
  EXPECT_NEAR(v.receiver_rate().z(), 0.1, 1e-15);
  EXPECT_NEAR(v.probe_twist().linear().y(), 0.82, 1e-9);
  EXPECT_NEAR(v.probe_twist().angular().z(), 0.1, 1e-15);
  // Northbound at the equator: the NED frame pitches about east at -v_n / M, M = a (1 - e2).
  const double f = 1 / 298.257223563, a = 6378137.0, e2 = f * (2 - f);
  EXPECT_NEAR(v.tanker_ned_rate().x(), 0.0, 1e-20);
  EXPECT_NEAR(v.tanker_ned_rate().y(), -200.0 / (a * (1 - e2)), 1e-18);
  EXPECT_NEAR(v.tanker_ned_rate().z(), 0.0, 1e-20);
  // The HDU point (1, 0, 0) is (6 + cos 10, 0, -0.5 - sin 10) in body axes; with r = 0.1 rad/s it
  // moves at (200 - 0.1 * 0, 0.1 * (6 + cos 10), 0) in NED axes.
  const auto hpm = v.hdu_point_motion(worldc::Point<refueling::frame::ReceiverHDU>(1.0, 0.0, 0.0), valid_arguments());
  EXPECT_NEAR(hpm.x(), 200.0, 1e-9);
  EXPECT_NEAR(hpm.y(), 0.1 * (6.0 + std::cos(deg(10))), 1e-9);
  EXPECT_NEAR(hpm.z(), 0.0, 1e-9);
  // 1000 N pulling the probe up (-z), moved to the body origin: moment r x F = (-600, 8200, 0).
  const auto load =
      v.probe_load(worldc::WrenchAt<refueling::frame::ProbeTip, refueling::frame::ProbeTip>(
          worldc::Vec3(0.0, 0.0, -1000.0), worldc::Vec3(0.0, 0.0, 0.0)), valid_arguments());
  EXPECT_NEAR(load.force().z(), -1000.0, 1e-12);
  EXPECT_NEAR(load.moment().x(), -600.0, 1e-9);
  EXPECT_NEAR(load.moment().y(), 8200.0, 1e-9);
  EXPECT_NEAR(load.moment().z(), 0.0, 1e-9);
}

TEST(Refueling, LiteralAtTheNorthPole) {
  // Lat 90 deg, lon 0: NED = (-x_ecef, +y_ecef, -z_ecef) at (0, 0, b).
  refueling::Inputs in = ref::valid_defaults();
  in.TankerCarriedNED.position.latitude = deg(90);
  in.ReceiverCarriedNED.position.latitude = deg(90);
  refueling::World world;
  worldc::Status status;
  const refueling::View& v = world.synchronize(in, status);
  ASSERT_TRUE(status.is_ok());
  const double b = 6378137.0 * (1 - 1 / 298.257223563);
  const auto pp = v.probe_position();
  EXPECT_NEAR(pp.x(), -8.2, 1e-9);
  EXPECT_NEAR(pp.y(), 0.6, 1e-9);
  EXPECT_NEAR(pp.z(), b + 1.1, 1e-9);
  const worldc::Geodetic g = worldc::geodetic(pp);
  // 8.2 m from the axis at the pole: latitude 90 deg - 8.2 / (polar radius of curvature a^2 / b).
  EXPECT_NEAR(g.latitude, kPi / 2 - std::hypot(8.2, 0.6) / (6378137.0 * 6378137.0 / b), 1e-12);
  // The probe is 8.2 m from the axis: an ECEF rounding error of ~1e-9 m turns the longitude by
  // ~1e-9 / 8.2 rad.
  EXPECT_NEAR(g.longitude, std::atan2(0.6, -8.2), 1e-8 / std::hypot(8.2, 0.6));
  EXPECT_NEAR(g.height, 1.1, 1e-5);  // 1.1 m plus the curvature drop hypot^2 / (2 rho) ~ 5e-6 m
}

// ---- The deterministic sample against GeographicLib and KDL.

TEST(Refueling, EveryQueryMatchesTheReferencesOverASample) {
  ref::RefuelingSampler sampler(0x5eed0001ULL);
  std::vector<ref::RefuelingCase> cases;
  for (int i = 0; i < 3000; ++i) cases.push_back(sampler.next());

  refueling::World world;  // one world for the whole sequence: each step must overwrite the last
  worldc::Status status;
  ref::ErrorTable table;
  int failed_steps = 0;
  for (int i = 0; i < static_cast<int>(cases.size()); ++i) {
    const refueling::View& v = world.synchronize(ref::inputs_of(cases[i]), status);
    if (!status.is_ok()) {
      ++failed_steps;
      continue;
    }
    ref::check_refueling(v, cases[i], table, i);
  }
  EXPECT_EQ(failed_steps, 0);
  table.check("refueling, 3000 pseudo-random steps", [&](int i) { return cases.at(i).describe(); });
}

TEST(Refueling, EveryQueryMatchesTheReferencesAtEdgeCases) {
  const std::vector<ref::RefuelingCase> cases = ref::refueling_edge_cases();
  refueling::World world;
  worldc::Status status;
  ref::ErrorTable table;
  for (int i = 0; i < static_cast<int>(cases.size()); ++i) {
    const refueling::View& v = world.synchronize(ref::inputs_of(cases[i]), status);
    ASSERT_TRUE(status.is_ok()) << cases[i].describe() << ": " << status.element() << " "
                                << status.field() << " " << status.what();
    ref::check_refueling(v, cases[i], table, i);
  }
  table.check("refueling, edge cases", [&](int i) { return cases.at(i).describe(); });
}

}  // namespace
