// No heap allocation in LiftingLine::solve, step (both influences), realign, reshape and set_lift,
// with one to three surfaces (up to 120 strips).  tests/support/counting_new counts both operator
// new (the runtime's std::vector, and anything else in C++) and malloc & co., which Eigen's dynamic
// matrices and their temporaries use.
// Inputs are prepared before each counted window, and no GoogleTest macro runs inside one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include <Eigen/Core>

#include <worldc/aero/lifting_line.hpp>

#include "../support/counting_new.hpp"
#include "wings.hpp"

namespace {

using namespace aero_test;  // the shared wings and flight condition (wings.hpp)
using counting_new::escape;
using worldc::Twist;
using worldc::Vec3;
using worldc::aero::aligned_wake;
using worldc::aero::default_stations;
using worldc::aero::fixed_wake;
using worldc::aero::Influence;
using worldc::aero::LiftingLine;
using worldc::aero::Loads;
using worldc::aero::Section;
using worldc::aero::SurfaceSpec;

struct Calls {
  unsigned long news, mallocs;
};

template <class F>
Calls count(F&& f) {
  const counting_new::HeapCalls c = counting_new::count_heap_calls(f);
  return Calls{c.allocations, c.mallocs};
}

TEST(AeroAllocationCounter, SeesOperatorNewAndEigen) {
  const Calls v = count([] {
    std::vector<double> x(3);
    escape(x.data());
  });
  EXPECT_GE(v.news, 1u);
  const Calls e = count([] {
    Eigen::MatrixXd m(50, 50);
    escape(m.data());
  });
  EXPECT_EQ(e.news, 0u);  // why operator new alone is not enough
  ASSERT_TRUE(counting_new::counts_malloc()) << "malloc is not counted here: the no-allocation tests see only operator new";
  EXPECT_GE(e.mallocs, 1u);
  EXPECT_GE(v.mallocs, 1u);  // operator new forwards to malloc
}

const Section kTail[] = {{{-5.0, -1.75, -0.6}, 0.9, -0.02}, {{-5.0, 1.75, -0.6}, 0.9, -0.02}};
const Section kFin[] = {{{-5.2, 0.0, -0.6}, 1.0, 0.0}, {{-5.6, 0.0, -2.4}, 0.6, 0.0}};

void expect_no_heap(std::size_t surface_count, Influence influence) {
  const aero_test::Wing wing = aero_test::rectangular_wing(10.0, 6.0);
  const SurfaceSpec surfaces[3] = {wing.spec(default_stations, 2.0 * kPi),
                                   {kTail, 2, default_stations, worldc::aero::cosine, 5.5, 0.0, 0.0},
                                   {kFin, 2, default_stations, worldc::aero::cosine, 5.5, 0.0, 0.0}};
  LiftingLine line(surfaces, surface_count, influence);
  const std::size_t n = line.size();
  std::vector<Vec3> wind(n), flow(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = line.strip(i).control_point;
    wind[i] = Vec3(0.5 * std::sin(p.y()), 0.2 * p.z(), 1.0 + 0.3 * std::cos(p.y()));
    flow[i] = freestream(50.0, 4.0 * kDeg) - wind[i];
  }
  const Twist motion(Vec3(0.05, -0.02, 0.01), Vec3(50.0, 0.5, 3.0));
  Loads loads;
  line.solve(flow.data(), 1.2, loads);  // sizes loads (allocates once)
  const Vec3 direction(-1.0, 0.05, -0.1);

  double sink = 0.0;
  const Calls solve = count([&] {
    for (int k = 0; k < 3; ++k) {
      line.solve(flow.data(), 1.2, loads);
      sink += loads.wrench.force.z();
    }
  });
  const Calls step = count([&] {
    for (int k = 0; k < 3; ++k) {
      line.step(wind.data(), motion, 1.1);
      sink += line.delta().moment.x() + line.mean_wind().z() + line.full().circulation(0);
    }
  });
  const Calls realign = count([&] {
    line.realign(direction);
    sink += line.trailing_direction().x();
  });
  const Calls reshape = count([&] {
    line.reshape(0, &wing.sections[0]);
    sink += line.strip(0).control_point.y();
  });
  // The constants that are not geometry (World::reset): the angles alone, then another lift slope,
  // which refactorizes the system in place.
  const Calls angles = count([&] {
    line.set_lift(surface_count - 1, 5.5, -0.03, 0.02);
    sink += line.strip(n - 1).twist;
  });
  const Calls slope = count([&] {
    line.set_lift(0, 5.0, 0.01, -0.02);
    line.step(wind.data(), motion, 1.1);
    sink += line.full().circulation(0);
  });
  escape(&sink);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(angles.news + angles.mallocs, 0u);
  EXPECT_EQ(slope.news + slope.mallocs, 0u);
  EXPECT_EQ(solve.news, 0u);
  EXPECT_EQ(step.news, 0u);
  EXPECT_EQ(realign.news, 0u);
  EXPECT_EQ(solve.mallocs, 0u);
  EXPECT_EQ(step.mallocs, 0u);
  EXPECT_EQ(realign.mallocs, 0u);
  EXPECT_EQ(reshape.news, 0u);
  EXPECT_EQ(reshape.mallocs, 0u);
}

TEST(AeroNoAllocation, OneSurfaceFixedWake) { expect_no_heap(1, fixed_wake); }
TEST(AeroNoAllocation, OneSurfaceAlignedWake) { expect_no_heap(1, aligned_wake); }
TEST(AeroNoAllocation, ThreeSurfacesFixedWake) { expect_no_heap(3, fixed_wake); }
TEST(AeroNoAllocation, ThreeSurfacesAlignedWake) { expect_no_heap(3, aligned_wake); }

}  // namespace
