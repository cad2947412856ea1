// Closed forms with explicit numbers.
//   - motion.world's rotor turns at Omega = 2 rad/s about the lab's z axis (a constant
//     `angular_velocity (0, 0, 2) rad/s in Lab`): a point fixed at r from the rotor's origin moves
//     at Omega x r relative to the lab, whatever the lab's and the rotor's offsets.
//   - refueling.world's tanker_ned_rate at latitude 45 deg, h = 10 km, v_north = 200 m/s,
//     v_east = 50 m/s: (v_e / (N + h), -v_n / (M + h), -v_e tan(lat) / (N + h)) in NED axes, with
//     M and N computed here from a and f; the down velocity does not turn the NED frame.
// Tolerances: the generated values are a few rounded operations (products of rotations with
// entries <= 1, cross products) away from the exact numbers: 1e-14 relative to the largest
// magnitude involved (|r| |Omega| for velocities, |r| |F| for moments), 1e-13 for the transport
// rate (one division and a tangent that differ in the last bits from the reference's).
#include <gtest/gtest.h>

#include <cmath>
#include <motion.hpp>
#include <refueling.hpp>

#include "../support/valid_arguments.hpp"
#include "trajectories.hpp"

namespace {

using traj::deg;
using traj::V3;

void expect_vec(const V3& got, const V3& expected, double tol, const char* what) {
  EXPECT_LE((got - expected).norm(), tol)
      << what << "\n  generated " << got.transpose() << "\n  expected  " << expected.transpose();
}

const motion::View& rotor_at(motion::World& world, double yaw, double pitch, double roll) {
  motion::Inputs in;  // everything else at its default: valid (latitude 0, identity quaternion)
  in.Rotor.orientation = {yaw, pitch, roll};
  worldc::Status status;
  const motion::View& v = world.synchronize(in, status);
  EXPECT_TRUE(status.is_ok()) << status.element() << "." << status.field() << " " << status.what();
  return v;
}

TEST(ClosedForm, RotorPointVelocityIsOmegaCrossR) {
  motion::World world;
  const double tol = 1e-14 * 6.0;  // |Omega| |r| = 2 rad/s * 3 m

  // yaw 0: the blade at r = (3, 0, 0) m moves at (0, 0, 2) x (3, 0, 0) = (0, 6, 0) m/s.
  const motion::View& v0 = rotor_at(world, 0.0, 0.0, 0.0);
  expect_vec(v0.blade_velocity().xyz(), V3(0.0, 6.0, 0.0), tol, "blade_velocity, yaw 0");
  // In the rotor's own axes the twist is {(0, 0, 2), (0, 6, 0)} at every yaw.
  expect_vec(v0.blade_twist().value().angular, V3(0.0, 0.0, 2.0), 1e-15,
             "blade_twist.angular, yaw 0");
  expect_vec(v0.blade_twist().value().linear, V3(0.0, 6.0, 0.0), tol, "blade_twist.linear, yaw 0");
  // A point at (1, 1, 0) m of the rotor: (0, 0, 2) x (1, 1, 0) = (-2, 2, 0) m/s; one on the axis
  // (0, 0, 7) m does not move.
  expect_vec(v0.rotor_point(worldc::Point<motion::frame::Rotor>(1.0, 1.0, 0.0), valid_arguments()).xyz(),
             V3(-2.0, 2.0, 0.0), 1e-14 * 3, "rotor_point (1, 1, 0)");
  expect_vec(v0.rotor_point(worldc::Point<motion::frame::Rotor>(0.0, 0.0, 7.0), valid_arguments()).xyz(),
             V3(0.0, 0.0, 0.0), 1e-14 * 14, "rotor_point (0, 0, 7)");

  // yaw 30 deg: r = (3 cos 30, 3 sin 30, 0) in lab axes, v = (-3, 3 sqrt(3), 0) m/s.
  const motion::View& v30 = rotor_at(world, deg(30), 0.0, 0.0);
  expect_vec(v30.blade_velocity().xyz(), V3(-3.0, 5.196152422706632, 0.0), tol,
             "blade_velocity, yaw 30 deg");
  expect_vec(v30.blade_twist().value().linear, V3(0.0, 6.0, 0.0), tol,
             "blade_twist.linear, yaw 30 deg");

  // Pitch 90 deg: the rotor's x axis points along the lab's -z, the spin axis, so the blade at
  // (3, 0, 0) m lies on the axis and is at rest; in rotor axes the rate (0, 0, 2) in lab is
  // Ry(90)^T (0, 0, 2) = (-2, 0, 0).
  const motion::View& vp = rotor_at(world, 0.0, deg(90), 0.0);
  expect_vec(vp.blade_velocity().xyz(), V3(0.0, 0.0, 0.0), tol, "blade_velocity, pitch 90 deg");
  expect_vec(vp.blade_twist().value().angular, V3(-2.0, 0.0, 0.0), 1e-15,
             "blade_twist.angular, pitch 90 deg");

  // A point fixed in the lab at (0, 5, 0) m, i.e. r = (-1, 3, -3) m from the rotor's origin, seen
  // from the rotor: -Omega x r = (6, 2, 0) m/s in lab axes; in rotor axes at yaw 0 the same, at
  // yaw 90 deg Rz(90 deg)^T (6, 2, 0) = (2, -6, 0).
  expect_vec(rotor_at(world, 0.0, 0.0, 0.0).lab_point().xyz(), V3(6.0, 2.0, 0.0), 1e-14 * 9,
             "lab_point, yaw 0");
  expect_vec(rotor_at(world, deg(90), 0.0, 0.0).lab_point().xyz(), V3(2.0, -6.0, 0.0), 1e-14 * 9,
             "lab_point, yaw 90 deg");

  // A force (0, 100, 0) N at (0, 0, 1) km of the blade, yaw 0, moved to the lab's origin: the
  // point is at (1, 2, 3) + (3, 0, 0) + (0, 0, 1000) = (4, 2, 1003) m in the lab, so the moment is
  // (4, 2, 1003) x (0, 100, 0) = (-100300, 0, 400) N m.
  const motion::View& vw = rotor_at(world, 0.0, 0.0, 0.0);
  const worldc::Wrench w =
      vw.blade_load(worldc::WrenchAt<worldc::PointOf<motion::frame::Blade>, motion::frame::Blade>(
                        V3(0.0, 100.0, 0.0), V3(0.0, 0.0, 0.0)), valid_arguments())
          .value();
  expect_vec(w.force, V3(0.0, 100.0, 0.0), 1e-14 * 100, "blade_load.force");
  expect_vec(w.moment, V3(-100300.0, 0.0, 400.0), 1e-14 * 1003 * 100, "blade_load.moment");
}

// A frame with constant position and orientation relative to its pose parent, which is its twist
// parent, is at rest relative to it: the end of the six-segment boom, anywhere on it, relative to
// the body, whatever the body does.
TEST(ClosedForm, FixedChainIsAtRestRelativeToItsMovingBase) {
  motion::World world;
  motion::Inputs in;
  traj::motion_inputs(4.2, in);
  worldc::Status status;
  const motion::View& v = world.synchronize(in, status);
  ASSERT_TRUE(status.is_ok());
  EXPECT_EQ(v.boom_rest().value().angular, V3::Zero());
  EXPECT_EQ(v.boom_rest().value().linear, V3::Zero());
  // ... while relative to the NED frame it moves (the body turns and shifts).
  EXPECT_GT(v.chain_tip().xyz().norm(), 0.1);
}

TEST(ClosedForm, TankerNedRateAt45DegreesNorth) {
  const double lat = deg(45.0), h = 10000.0, vn = 200.0, ve = 50.0;
  // Radii of curvature from a and f (trajectories.hpp), checked against their values at 45 deg
  // (computed with 40-digit decimal arithmetic from the same formulas).
  const double N = traj::radius_n(lat), M = traj::radius_m(lat);
  EXPECT_NEAR(N, 6388838.290121148, 1e-8);
  EXPECT_NEAR(M, 6367381.815619549, 1e-8);
  const V3 expected(ve / (N + h), -vn / (M + h), -ve * std::tan(lat) / (N + h));
  // The same numbers written out: (7.813918360336210e-06, -3.136083204398362e-05, -7.81...e-06).
  EXPECT_NEAR(expected.x(), 7.813918360336210e-06, 1e-20);
  EXPECT_NEAR(expected.y(), -3.136083204398362e-05, 1e-19);

  refueling::World world;
  refueling::Inputs in;
  traj::refueling_inputs(0.0, in);  // a valid step, then the tanker's NED frame as stated
  in.TankerCarriedNED.position = {lat, deg(-3.0), h};
  // The body's velocity, which the carried frame takes (velocity from TankerBody): (vn, ve, -7) m/s in
  // NED axes, climbing at 7 m/s (no effect on the rate).
  const V3 v_body = traj::kTankerAttitude.R(0.0).transpose() * V3(vn, ve, -7.0);
  in.TankerBody.velocity = {v_body.x(), v_body.y(), v_body.z()};
  worldc::Status status;
  const refueling::View& v = world.synchronize(in, status);
  ASSERT_TRUE(status.is_ok());
  expect_vec(v.tanker_ned_rate().xyz(), expected, 1e-13 * expected.norm(), "tanker_ned_rate");
}

}  // namespace
