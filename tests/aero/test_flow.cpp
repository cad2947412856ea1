// The lifting line in non-uniform flows: mirror symmetry, the rolling moment a wake vortex induces
// (its sign derived from the physics), the AMEIF delta (zero for a uniform wind, equal to the roll
// rate it mimics for a linear wind), the trailing-leg alignment and two surfaces.
//
// Axes of A: x forward, y right, z down.  Rolling moment L = M_x about +x: positive rolls the right
// wing down.  Moments are normalized by (lift x span), forces by the lift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <worldc/aero/lifting_line.hpp>
#include <worldc/wind/vortex_pair.hpp>

#include "wings.hpp"

namespace {

using namespace aero_test;  // the shared wings and flight condition (wings.hpp)
using worldc::Twist;
using worldc::Vec3;
using worldc::Wrench;
using worldc::aero::aligned_wake;
using worldc::aero::default_stations;
using worldc::aero::fixed_wake;
using worldc::aero::LiftingLine;
using worldc::aero::Loads;
using worldc::aero::Section;
using worldc::aero::SurfaceSpec;

// The wing moving at V (cos alpha, 0, sin alpha) relative to the Earth: the air meets it at
// freestream(V, alpha) in calm air.
Twist forward(double alpha = kAlpha) { return Twist(Vec3::Zero(), -freestream(kSpeed, alpha)); }

// A tapered, swept, washed-out wing with dihedral, listed left tip, root, right tip: mirror
// symmetric about y = 0.
const Section kSymmetricWing[] = {{{-0.6, -5.0, -0.4}, 0.6, -2.0 * kDeg},
                                  {{0.0, 0.0, 0.0}, 1.4, 1.0 * kDeg},
                                  {{-0.6, 5.0, -0.4}, 0.6, -2.0 * kDeg}};

SurfaceSpec symmetric_spec(std::size_t stations) {
  SurfaceSpec s = {kSymmetricWing, 3, stations, worldc::aero::cosine, 5.9, -1.5 * kDeg, 0.0};
  return s;
}

double lift_of(const Wrench& w, double alpha = kAlpha) {
  return w.force.dot(Vec3(std::sin(alpha), 0.0, -std::cos(alpha)));
}

TEST(Symmetry, MirrorSymmetricFlowHasNoLateralLoads) {
  const SurfaceSpec spec = symmetric_spec(default_stations);
  LiftingLine line(&spec, 1, fixed_wake);
  // A wind symmetric in y: u and w even in y, v odd (the mirror image of the field is itself).
  std::vector<Vec3> wind(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Vec3& p = line.strip(i).control_point;
    const double eta = 2.0 * p.y() / kSpan;
    wind[i] = Vec3(2.0 * std::cos(kPi * eta / 2.0), 1.5 * eta * eta * eta, -3.0 * (1.0 - eta * eta));
  }
  // Pitch rate and forward flight keep the symmetry.
  const Twist motion(Vec3(0.0, 0.2, 0.0), -freestream(kSpeed, kAlpha));
  line.step(wind.data(), motion, kDensity);
  for (int flow = 0; flow < 2; ++flow) {
    const Wrench& w = flow == 0 ? line.full().wrench : line.average().wrench;
    const double lift = lift_of(w);
    ASSERT_GT(lift, 0.0);
    std::printf("symmetric (%s): side %.2e roll %.2e yaw %.2e of lift, lift x span\n",
                flow == 0 ? "full" : "average", w.force.y() / lift, w.moment.x() / (lift * kSpan),
                w.moment.z() / (lift * kSpan));
    EXPECT_LT(std::fabs(w.force.y()) / lift, 1e-12);
    EXPECT_LT(std::fabs(w.moment.x()) / (lift * kSpan), 1e-12);
    EXPECT_LT(std::fabs(w.moment.z()) / (lift * kSpan), 1e-12);
  }
  // The mirror strips carry the same circulation.
  const std::size_t n = line.size();
  for (std::size_t i = 0; i < n / 2; ++i) {
    EXPECT_NEAR(line.full().circulation(i), line.full().circulation(n - 1 - i),
                1e-12 * line.full().circulation.cwiseAbs().maxCoeff());
  }
}

// A single Hallock-Burnham line vortex along x through (y_c, z_c), circulation s about +x (s > 0
// turns y toward z), core radius r_c: at d = (y - y_c, z - z_c), W = s / (2 pi (|d|^2 + r_c^2)) *
// (0, -d_z, d_y).  On the wing (z = 0), inboard of a vortex at the left tip (d_y > 0), W_z has the
// sign of s: s < 0 gives upwash (-z) over the whole wing, strongest on the left half.
std::vector<Vec3> line_vortex(const LiftingLine& line, double s, double yc, double zc, double rc) {
  std::vector<Vec3> w(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Vec3& p = line.strip(i).control_point;
    const double dy = p.y() - yc, dz = p.z() - zc;
    const double k = s / (2.0 * kPi * (dy * dy + dz * dz + rc * rc));
    w[i] = Vec3(0.0, -k * dz, k * dy);
  }
  return w;
}

// Upwash on the left wing raises its lift (force along -z at y < 0): M_x = y F_z - z F_y =
// y (-dL) > 0 for y < 0, the right wing rolls down: L > 0.  The opposite circulation reverses it.
// Whether the vortex passes below or above the wing changes only W_y, which is along the span of a
// flat wing and changes neither its angles of attack nor its vortex force: the same L.
TEST(WakeVortex, UpwashOnTheLeftWingRollsRightWingDown) {
  const Wing wing = rectangular_wing(kSpan, 6.0);
  const SurfaceSpec spec = wing.spec(default_stations, 2.0 * kPi);
  LiftingLine line(&spec, 1, fixed_wake);
  const double strength = 0.2 * kSpeed * kSpan;  // [m^2/s]
  const double rc = 0.05 * kSpan;
  double roll[2][2];
  for (int side = 0; side < 2; ++side) {
    for (int sign = 0; sign < 2; ++sign) {
      const double zc = (side == 0 ? 1.0 : -1.0) * 0.1 * kSpan;  // below (+z), then above
      const double s = sign == 0 ? -strength : strength;
      const std::vector<Vec3> wind = line_vortex(line, s, -0.5 * kSpan, zc, rc);
      line.step(wind.data(), forward(), kDensity);
      const Wrench& w = line.full().wrench;
      roll[side][sign] = w.moment.x() / (lift_of(w) * kSpan);
      // The average flow of this symmetric wing has no rolling moment: delta carries it all.
      EXPECT_NEAR(line.delta().moment.x(), w.moment.x(), 1e-12 * lift_of(w) * kSpan);
    }
  }
  std::printf("line vortex at the left tip: L / (lift b) below %+.4e / %+.4e, above %+.4e / %+.4e "
              "(upwash / downwash)\n",
              roll[0][0], roll[0][1], roll[1][0], roll[1][1]);
  EXPECT_GT(roll[0][0], 1e-3);
  EXPECT_GT(roll[1][0], 1e-3);
  EXPECT_LT(roll[0][1], -1e-3);
  EXPECT_LT(roll[1][1], -1e-3);
  EXPECT_NEAR(roll[0][0], roll[1][0], 1e-12);
  EXPECT_NEAR(roll[0][1], roll[1][1], 1e-12);
}

// A leader's wake pair (worldc::wind::VortexPair, G > 0: its lift along -z) lies to our left, its
// right core (s = -G) at our left tip, 1 m below.  The whole wing is outboard of that core, in its
// upwash (the left core's downwash is farther and weaker): the left wing gains the most lift, the
// right wing rolls down, L > 0; the lift rises.
TEST(WakeVortex, LeaderPairToTheLeftRollsUsAway) {
  const Wing wing = rectangular_wing(kSpan, 8.0);
  const SurfaceSpec spec = wing.spec(default_stations, 2.0 * kPi);
  LiftingLine line(&spec, 1, fixed_wake);
  const double b_leader = 30.0;
  const worldc::wind::VortexPair pair(worldc::wind::hallock_burnham, 300.0,
                                      worldc::wind::vortex_spacing(b_leader), 1.0);
  // Pair axes = A axes; the pair centre at y = -b/2 - b0/2, z = 1 m in A.
  const Vec3 centre(0.0, -0.5 * kSpan - 0.5 * pair.spacing(), 1.0);
  std::vector<Vec3> wind(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) wind[i] = pair.at(line.strip(i).control_point - centre);
  line.step(wind.data(), forward(), kDensity);
  const double lift = lift_of(line.full().wrench);
  std::printf("leader pair to the left: L / (lift b) %+.4e, lift gain %+.3e\n",
              line.full().wrench.moment.x() / (lift * kSpan),
              lift / lift_of(line.average().wrench) - 1.0);
  EXPECT_GT(line.full().wrench.moment.x() / (lift * kSpan), 1e-3);
  EXPECT_GT(line.delta().moment.x(), 0.0);
  // Mean upwash: the average flow already has more lift than calm air.
  Loads still;
  std::vector<Vec3> v(line.size(), freestream(kSpeed, kAlpha));
  line.solve(v.data(), kDensity, still);
  EXPECT_GT(lift_of(line.average().wrench), lift_of(still.wrench));
}

TEST(Delta, UniformWindGivesZero) {
  const SurfaceSpec spec = symmetric_spec(default_stations);
  for (int influence = 0; influence < 2; ++influence) {
    LiftingLine line(&spec, 1, influence == 0 ? fixed_wake : aligned_wake);
    const std::vector<Vec3> wind(line.size(), Vec3(3.0, -2.0, 1.5));
    const Twist motion(Vec3(0.1, 0.05, -0.02), Vec3(55.0, 1.0, 4.0));
    line.step(wind.data(), motion, kDensity);
    const Wrench& full = line.full().wrench;
    const Wrench d = line.delta();
    const double f = full.force.norm();
    std::printf("uniform wind (%s): |dF|/|F| %.2e, |dM|/(|F| b) %.2e\n",
                influence == 0 ? "fixed" : "aligned", d.force.norm() / f,
                d.moment.norm() / (f * kSpan));
    EXPECT_LT(d.force.norm() / f, 1e-10);
    EXPECT_LT(d.moment.norm() / (f * kSpan), 1e-10);
    EXPECT_NEAR((line.mean_wind() - Vec3(3.0, -2.0, 1.5)).norm(), 0.0, 1e-14);
  }
}

// Galilean: the wind field W(r) = -Omega x r meets every point as the roll rate Omega would.  With
// that wind and no roll, the full flow equals the rolling one.  Its strip-area mean is
// (0, p zbar, 0), zbar the area-weighted mean height of the control points (the dihedral), so the
// average flow is calm air crossed at V_O - wbar, and delta = (rolling) - (that).
TEST(Delta, LinearWindIsARollRate) {
  const SurfaceSpec spec = symmetric_spec(default_stations);
  LiftingLine line(&spec, 1, fixed_wake);
  const Vec3 omega(0.3, 0.0, 0.0);  // p b / (2 V) = 0.03
  std::vector<Vec3> wind(line.size());
  double area = 0.0, zbar = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    wind[i] = -omega.cross(line.strip(i).control_point);
    area += line.strip(i).area;
    zbar += line.strip(i).area * line.strip(i).control_point.z();
  }
  zbar /= area;
  line.step(wind.data(), forward(), kDensity);
  const Wrench windy = line.full().wrench;
  const Wrench delta = line.delta();
  const Vec3 wbar(0.0, omega.x() * zbar, 0.0);
  EXPECT_LT((line.mean_wind() - wbar).norm(), 1e-14);
  EXPECT_GT(std::fabs(wbar.y()), 0.01);

  const std::vector<Vec3> calm(line.size(), Vec3::Zero());
  line.step(calm.data(), Twist(omega, forward().linear), kDensity);
  const Wrench rolling = line.full().wrench;
  line.step(calm.data(), Twist(Vec3::Zero(), forward().linear - wbar), kDensity);
  const Wrench average = line.full().wrench;
  const double scale = lift_of(average) * kSpan;
  EXPECT_LT((windy.force - rolling.force).norm() * kSpan / scale, 1e-12);
  EXPECT_LT((windy.moment - rolling.moment).norm() / scale, 1e-12);
  EXPECT_LT((delta.force - (rolling.force - average.force)).norm() * kSpan / scale, 1e-12);
  EXPECT_LT((delta.moment - (rolling.moment - average.moment)).norm() / scale, 1e-12);
  EXPECT_LT(delta.moment.x(), -1e-3 * scale);  // roll damping
}

TEST(Realign, AlignedWakeFollowsTheMeanAirVelocity) {
  const Wing wing = rectangular_wing(kSpan, 6.0);
  const SurfaceSpec spec = wing.spec(default_stations, 2.0 * kPi);
  LiftingLine aligned(&spec, 1, aligned_wake);
  LiftingLine fixed(&spec, 1, fixed_wake);
  EXPECT_EQ(aligned.trailing_direction(), Vec3(-1.0, 0.0, 0.0));
  const std::vector<Vec3> wind(aligned.size(), Vec3(0.0, 4.0, 0.0));
  aligned.step(wind.data(), forward(), kDensity);
  fixed.step(wind.data(), forward(), kDensity);
  const Vec3 v = Vec3(0.0, 4.0, 0.0) + freestream(kSpeed, kAlpha);
  EXPECT_LT((aligned.trailing_direction() - v.normalized()).norm(), 1e-15);
  EXPECT_EQ(fixed.trailing_direction(), Vec3(-1.0, 0.0, 0.0));
  // Same flow, different wake: different loads, close to each other.
  const double lf = lift_of(fixed.full().wrench), la = lift_of(aligned.full().wrench);
  EXPECT_NE(lf, la);
  EXPECT_NEAR(la / lf, 1.0, 0.01);

  // realign by hand, back to -x: the fixed line's loads again.
  aligned.realign(Vec3(-2.0, 0.0, 0.0));
  Loads loads;
  std::vector<Vec3> flow(aligned.size(), v);
  aligned.solve(flow.data(), kDensity, loads);
  EXPECT_LT((loads.wrench.force - fixed.full().wrench.force).norm(), 1e-12 * lf);
  // A zero or non-finite direction falls back to -x.
  aligned.realign(Vec3::Zero());
  EXPECT_EQ(aligned.trailing_direction(), Vec3(-1.0, 0.0, 0.0));
  aligned.realign(Vec3(std::nan(""), 0.0, 1.0));
  EXPECT_EQ(aligned.trailing_direction(), Vec3(-1.0, 0.0, 0.0));
}

// What `wake fixed` costs at a finite angle of attack (dsl/AERODYNAMICS.md §12.1): its trailing legs go
// along -x, the aligned wake's along the free stream, tilted by alpha from -x. The lifts differ by a
// relative amount of order alpha^2 (the tilt's cosine), small beside the lifting line's own
// approximations: less than 0.5 % at 5 deg, and four times as much at twice the angle.
TEST(Realign, FixedWakeChangesTheLiftByOrderAlphaSquared) {
  const Wing wing = rectangular_wing(kSpan, 8.0);
  const SurfaceSpec spec = wing.spec(default_stations, 2.0 * kPi);
  const double degrees[] = {2.5, 5.0, 10.0};
  double change[3];
  for (int k = 0; k < 3; ++k) {
    const double alpha = degrees[k] * kDeg;
    LiftingLine fixed(&spec, 1, fixed_wake), aligned(&spec, 1, aligned_wake);
    const std::vector<Vec3> calm(fixed.size(), Vec3::Zero());
    fixed.step(calm.data(), forward(alpha), kDensity);
    aligned.step(calm.data(), forward(alpha), kDensity);
    change[k] = lift_of(fixed.full().wrench, alpha) / lift_of(aligned.full().wrench, alpha) - 1.0;
    std::printf("  AR 8, %4.1f deg: CL(fixed) / CL(aligned) - 1 = %+.3f %%\n", degrees[k], 100.0 * change[k]);
  }
  EXPECT_LT(std::fabs(change[1]), 0.005);
  EXPECT_NEAR(change[1] / change[0], 4.0, 0.4);  // alpha^2: doubling the angle quadruples the change
  EXPECT_NEAR(change[2] / change[1], 4.0, 0.4);
}

// Wing (AR 6, b = 10 m) and a horizontal tail 5 m behind and 0.6 m above, one line.  The wing's
// downwash lowers the tail's angle of attack; the tail's lift behind O_A pitches the nose down
// (M_y < 0 about +y, x forward, z down); the wing's quarter-chord line through O_A has no moment.
TEST(TwoSurfaces, WingAndTailBuildAndSolve) {
  const Wing wing = rectangular_wing(kSpan, 6.0);
  const Section tail_sections[] = {{{-5.0, -1.75, -0.6}, 0.9, -1.0 * kDeg},
                                   {{-5.0, 1.75, -0.6}, 0.9, -1.0 * kDeg}};
  SurfaceSpec surfaces[2] = {wing.spec(default_stations, 2.0 * kPi),
                             {tail_sections, 2, 20, worldc::aero::cosine, 5.5, 0.0, 0.0}};
  for (int influence = 0; influence < 2; ++influence) {
    LiftingLine both(surfaces, 2, influence == 0 ? fixed_wake : aligned_wake);
    LiftingLine wing_alone(&surfaces[0], 1, fixed_wake);
    LiftingLine tail_alone(&surfaces[1], 1, fixed_wake);
    ASSERT_EQ(both.size(), default_stations + 20);
    std::vector<Vec3> wind(both.size());
    for (std::size_t i = 0; i < both.size(); ++i)
      wind[i] = Vec3(0.0, 0.0, 0.3 * std::sin(both.strip(i).control_point.y()));
    both.step(wind.data(), forward(), kDensity);
    const Loads& loads = both.full();
    for (std::size_t i = 0; i < both.size(); ++i) {
      ASSERT_TRUE(std::isfinite(loads.circulation(i))) << i;
      ASSERT_TRUE(std::isfinite(loads.alpha_effective(i))) << i;
      ASSERT_TRUE(loads.induced_velocity.col(i).allFinite()) << i;
    }
    ASSERT_TRUE(loads.wrench.force.allFinite() && loads.wrench.moment.allFinite());
    ASSERT_TRUE(both.delta().force.allFinite() && both.delta().moment.allFinite());

    const std::vector<Vec3> calm(both.size(), Vec3::Zero());
    both.step(calm.data(), forward(), kDensity);
    wing_alone.step(calm.data(), forward(), kDensity);
    tail_alone.step(calm.data() + default_stations, forward(), kDensity);
    const double tail_in_downwash = both.full().circulation.tail(20).sum();
    const double tail_free = tail_alone.full().circulation.sum();
    std::printf("wing + tail (%s): tail circulation %.4f of the isolated tail's, pitching moment "
                "%.1f N m\n",
                influence == 0 ? "fixed" : "aligned", tail_in_downwash / tail_free,
                both.full().wrench.moment.y());
    EXPECT_LT(tail_in_downwash, 0.8 * tail_free);
    EXPECT_GT(tail_in_downwash, 0.0);
    EXPECT_LT(both.full().wrench.moment.y(), 0.0);
    EXPECT_LT(std::fabs(wing_alone.full().wrench.moment.y()),
              1e-12 * lift_of(wing_alone.full().wrench));
    EXPECT_NEAR(both.full().circulation.head(default_stations).sum() /
                    wing_alone.full().circulation.sum(),
                1.0, 0.03);
  }
}

}  // namespace

// Deforming geometry: reshaping a surface to new sections gives the line that was built with them
// (strips, influence matrix and loads), and reshaping back restores the first one.
TEST(Reshape, EqualsALineBuiltWithTheNewSections) {
  const Section tail[] = {{{-5.0, -1.75, -0.6}, 0.9, 0.0}, {{-5.0, 1.75, -0.6}, 0.9, 0.0}};
  const Section bent[] = {{{-5.2, -1.9, -1.1}, 0.8, 2.0 * kDeg}, {{-4.9, 1.7, -0.4}, 1.0, -1.0 * kDeg}};
  const Wing wing = rectangular_wing(kSpan, 6.0);
  SurfaceSpec first[2] = {wing.spec(default_stations, 2.0 * kPi), {tail, 2, 20, worldc::aero::cosine, 5.5, 0.0, 0.0}};
  SurfaceSpec second[2] = {first[0], {bent, 2, 20, worldc::aero::cosine, 5.5, 0.0, 0.0}};
  for (int influence = 0; influence < 2; ++influence) {
    const worldc::aero::Influence wake = influence == 0 ? fixed_wake : aligned_wake;
    LiftingLine reshaped(first, 2, wake);
    const LiftingLine built(second, 2, wake);
    reshaped.reshape(1, bent);
    std::vector<Vec3> wind(reshaped.size());
    for (std::size_t i = 0; i < reshaped.size(); ++i) {
      const Vec3& p = built.strip(i).control_point;
      ASSERT_LT((reshaped.strip(i).control_point - p).norm(), 1e-15) << i;
      wind[i] = Vec3(0.1 * p.x(), 0.2 * std::sin(p.y()), 0.5 * std::cos(p.y()));
    }
    LiftingLine copy = built;
    reshaped.step(wind.data(), forward(), kDensity);
    copy.step(wind.data(), forward(), kDensity);
    EXPECT_LT((reshaped.full().circulation - copy.full().circulation).norm(), 1e-12 * copy.full().circulation.norm());
    EXPECT_LT((reshaped.delta().moment - copy.delta().moment).norm(), 1e-12 * lift_of(copy.full().wrench) * kSpan);
    EXPECT_DOUBLE_EQ(reshaped.reference_area(), built.reference_area());
    // And the loads did change: the tail's sections moved and twisted.
    LiftingLine original(first, 2, wake);
    original.step(wind.data(), forward(), kDensity);
    EXPECT_GT((original.full().circulation - copy.full().circulation).norm(), 1e-3 * copy.full().circulation.norm());
    reshaped.reshape(1, tail);
    reshaped.step(wind.data(), forward(), kDensity);
    EXPECT_LT((reshaped.full().circulation - original.full().circulation).norm(), 1e-12 * original.full().circulation.norm());
  }
}
