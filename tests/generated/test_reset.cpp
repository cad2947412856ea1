// World::reset (issue 14): with the default parameters a world that has run becomes, bit for bit,
// a new world; another turbulence seed gives another realisation with the same statistics (stated
// uncertainty below), and the first seed again repeats the first realisation; an invalid parameter
// is refused with the wind and the field named, and the world is kept as it was.
#include "refueling_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

// The bits of every query of `world` over `count` cases of the sampler seeded with `seed`.
std::vector<std::vector<unsigned long long> > run(refueling::World& world, unsigned long long seed, int count) {
  ref::RefuelingSampler sampler(seed);
  std::vector<std::vector<unsigned long long> > bits;
  worldc::Status status;
  for (int i = 0; i < count; ++i) {
    const ref::RefuelingCase c = sampler.next();
    const refueling::View& view = world.synchronize(ref::inputs_of(c), status);
    EXPECT_TRUE(status.is_ok());
    bits.push_back(ref::refueling_bits(view, ref::hdu_point_of(c)));
  }
  return bits;
}

TEST(Reset, WithTheDefaultsAWorldThatRanIsANewWorld) {
  refueling::World used, fresh;
  run(used, 0x5eed0020ULL, 40);
  worldc::Status status;
  used.reset(refueling::Parameters(), status);
  ASSERT_TRUE(status.is_ok());
  EXPECT_TRUE(run(used, 0x5eed0021ULL, 40) == run(fresh, 0x5eed0021ULL, 40));
}

TEST(Reset, AnotherSeedDiffersAndTheFirstRepeats) {
  refueling::World world, fresh;
  const std::vector<std::vector<unsigned long long> > first = run(fresh, 0x5eed0022ULL, 30);
  refueling::Parameters other;
  other.Turbulence.seed = 8;
  worldc::Status status;
  world.reset(other, status);
  ASSERT_TRUE(status.is_ok());
  EXPECT_EQ(world.parameters().Turbulence.seed, 8ul);
  EXPECT_FALSE(run(world, 0x5eed0022ULL, 30) == first);
  world.reset(refueling::Parameters(), status);
  ASSERT_TRUE(status.is_ok());
  EXPECT_TRUE(run(world, 0x5eed0022ULL, 30) == first);
}

TEST(Reset, AParameterTakesEffect) {
  // The circulation of the tanker's vortices is M g / (rho V b0): twice the mass, twice the wake.
  refueling::World a, b;
  refueling::Parameters heavier;
  heavier.TankerVortices.mass = 2.0 * refueling::Parameters().TankerVortices.mass;
  worldc::Status status;
  b.reset(heavier, status);
  ASSERT_TRUE(status.is_ok());
  ref::RefuelingSampler sampler(0x5eed0023ULL);
  for (int i = 0; i < 40; ++i) {
    const ref::RefuelingCase c = sampler.next();
    const worldc::Vec3 wa = a.synchronize(ref::inputs_of(c), status).probe_wake().xyz();
    const worldc::Vec3 wb = b.synchronize(ref::inputs_of(c), status).probe_wake().xyz();
    ASSERT_TRUE(status.is_ok());
    EXPECT_GT(wa.norm(), 0.0) << i;
    EXPECT_NEAR((wb - 2.0 * wa).norm(), 0.0, 1e-12 * wb.norm()) << i;
  }
}

TEST(Reset, ParametersByIndexAreTheStructsFields) {
  // parameter_name/unit, set_parameter and get_parameter reach the same fields as the structs, in
  // describe's order; a seed takes whole numbers of 32 bits only.
  ASSERT_EQ(refueling::parameter_count, 8);
  EXPECT_EQ(std::string(refueling::parameter_name(0)), "TankerVortices.mass");
  EXPECT_EQ(std::string(refueling::parameter_unit(0)), "kg");
  EXPECT_EQ(std::string(refueling::parameter_name(4)), "Turbulence.sigma.z");
  EXPECT_EQ(std::string(refueling::parameter_name(7)), "ReceiverAero.density");
  EXPECT_TRUE(refueling::parameter_name(8) == 0);
  EXPECT_TRUE(refueling::parameter_name(-1) == 0);
  EXPECT_TRUE(refueling::parameter_unit(8) == 0);
  refueling::Parameters p;
  ASSERT_TRUE(refueling::set_parameter(p, 0, 150000.0));
  ASSERT_TRUE(refueling::set_parameter(p, 4, 0.25));
  ASSERT_TRUE(refueling::set_parameter(p, 1, 4294967295.0));
  EXPECT_EQ(p.TankerVortices.mass, 150000.0);
  EXPECT_EQ(p.Turbulence.sigma.z, 0.25);
  EXPECT_EQ(p.Turbulence.seed, 4294967295ul);
  EXPECT_EQ(refueling::get_parameter(p, 4), 0.25);
  EXPECT_EQ(refueling::get_parameter(p, 1), 4294967295.0);
  EXPECT_FALSE(refueling::set_parameter(p, 1, 7.5));
  EXPECT_FALSE(refueling::set_parameter(p, 1, -1.0));
  EXPECT_FALSE(refueling::set_parameter(p, 1, 4294967296.0));
  EXPECT_FALSE(refueling::set_parameter(p, 1, std::nan("")));
  EXPECT_FALSE(refueling::set_parameter(p, 8, 1.0));
  EXPECT_EQ(p.Turbulence.seed, 4294967295ul);
  EXPECT_EQ(refueling::get_parameter(p, 8), 0.0);
  const refueling::Parameters defaults;
  for (int i = 0; i < refueling::parameter_count; ++i) {
    refueling::Parameters q;
    ASSERT_TRUE(refueling::set_parameter(q, i, refueling::get_parameter(defaults, i) + 1.0)) << i;
    EXPECT_EQ(refueling::get_parameter(q, i), refueling::get_parameter(defaults, i) + 1.0) << i;
  }
}

TEST(Reset, AnInvalidParameterIsRefusedAndTheWorldKept) {
  refueling::World world, untouched;
  run(world, 0x5eed0024ULL, 10);
  run(untouched, 0x5eed0024ULL, 10);
  refueling::Parameters bad;
  bad.Turbulence.seed = 9;
  bad.Turbulence.sigma.y = -1.0;
  worldc::Status status;
  world.reset(bad, status);
  ASSERT_FALSE(status.is_ok());
  EXPECT_EQ(std::string(status.element()), "Turbulence");
  EXPECT_EQ(std::string(status.field()), "sigma.y");
  EXPECT_EQ(world.parameters().Turbulence.seed, 7ul);
  EXPECT_TRUE(run(world, 0x5eed0025ULL, 20) == run(untouched, 0x5eed0025ULL, 20));
}

// The turbulence at the probe over a long steady flight: one-point Dryden turbulence, so its squared
// norm has the mean sigma_u^2 + sigma_v^2 + sigma_w^2 = 2.49 m^2/s^2 whatever the axes. With V = 200
// m/s, L = 533.4 m and dt = 1 s (the realisation is exact for any step), the correlation time L/V is
// about 2.7 steps: 2,000 steps are about 370 independent samples, so the mean's relative standard
// error is about 0.07; the test allows 3 of them (0.21). Two seeds' series are independent: their
// correlation is within 0.2 (3 / sqrt(370)).
std::vector<double> turbulence(unsigned long seed) {
  refueling::World world;
  refueling::Parameters parameters;
  parameters.Turbulence.seed = seed;
  worldc::Status status;
  world.reset(parameters, status);
  EXPECT_TRUE(status.is_ok());
  ref::RefuelingSampler sampler(0x5eed0026ULL);
  refueling::Inputs inputs = ref::inputs_of(sampler.next());
  inputs.Turbulence.time_step = 1.0;
  inputs.Turbulence.airspeed = 200.0;
  std::vector<double> u;
  for (int i = 0; i < 2000; ++i) {
    const worldc::Vec3 w = world.synchronize(inputs, status).probe_turbulence().xyz();
    u.push_back(w.x());
    u.push_back(w.squaredNorm());
  }
  return u;
}

TEST(Reset, AnotherSeedHasTheSameStatistics) {
  const std::vector<double> a = turbulence(7), b = turbulence(8);
  double mean_a = 0, mean_b = 0, ab = 0, aa = 0, bb = 0;
  const int n = static_cast<int>(a.size() / 2);
  for (int i = 0; i < n; ++i) {
    mean_a += a[2 * i + 1] / n;
    mean_b += b[2 * i + 1] / n;
    ab += a[2 * i] * b[2 * i];
    aa += a[2 * i] * a[2 * i];
    bb += b[2 * i] * b[2 * i];
  }
  EXPECT_NEAR(mean_a, 2.49, 0.21 * 2.49);
  EXPECT_NEAR(mean_b, 2.49, 0.21 * 2.49);
  EXPECT_LT(std::fabs(ab / std::sqrt(aa * bb)), 0.2);
}

}  // namespace
