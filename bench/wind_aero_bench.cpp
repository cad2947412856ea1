// The cost of wind queries against the number of wind fields, and of a lifting-line step against the
// number of stations (issue #5, item 3).
//
// wind/N      (N = 1, 2, 4, 8): bench/worlds/wind_fields_N.world, N log_shear fields, each in a site
//             frame of its own; one step = synchronize (the aircraft moves every step) then the query
//             `wind of Probe in Probe`, the sum of the N fields at the probe.
// wind_query/N: the query alone, on a synchronized View (the per-field work the query does itself:
//             evaluate the field at the point, rotate its wind into the probe's axes, add).
// lifting_line/n/wake: worldc::aero::LiftingLine::step (the full and the mean flow, each a solve with
//             the factorized influence matrix) for one wing of n strips, wake 0 = fixed_wake (matrix
//             factorized once, at construction), 1 = aligned_wake (rebuilt and refactorized every step).
//
// Inputs come from small periodic tables; results go to benchmark::DoNotOptimize.
#include "alloc_count.hpp"
#include "wind_fields_1.hpp"
#include "wind_fields_2.hpp"
#include "wind_fields_4.hpp"
#include "wind_fields_8.hpp"

#include <benchmark/benchmark.h>

#include <worldc/aero/lifting_line.hpp>
#include <worldc/rotation.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

const int kTable = 64;  // a power of two: the step index is masked
const double kDeg = worldc::pi / 180;

// ---- wind fields --------------------------------------------------------------------------------

struct AircraftState {
  worldc::Cartesian position;  // Aircraft relative to Airfield [m]
  worldc::Euler321 attitude;   // Aircraft relative to Airfield [rad]
};

// An approach over the airfield: 3 deg glide slope, a gentle S-turn, 5 to 60 m above the ground.
std::vector<AircraftState> approach() {
  std::vector<AircraftState> table(kTable);
  for (int k = 0; k < kTable; ++k) {
    const double a = 2 * worldc::pi * k / kTable;
    AircraftState& s = table[k];
    s.position.x = -1000 + 1000 * std::sin(a);
    s.position.y = 30 * std::sin(2 * a);
    s.position.z = -(32 + 27 * std::sin(a));
    s.attitude.yaw = 0.05 * std::cos(2 * a);
    s.attitude.pitch = -3 * kDeg;
    s.attitude.roll = 5 * kDeg * std::sin(2 * a);
  }
  return table;
}

template <class Inputs>
void set(Inputs& inputs, const AircraftState& s) {
  inputs.Aircraft.position = s.position;
  inputs.Aircraft.orientation = s.attitude;
}

template <class World, class Inputs>
void BM_wind_step(benchmark::State& state) {
  const std::vector<AircraftState> table = approach();
  World world;
  Inputs inputs;
  worldc::Status status;
  unsigned i = 0;
  const unsigned long long before = bench::allocations();
  for (auto _ : state) {
    set(inputs, table[i++ & (kTable - 1)]);
    benchmark::DoNotOptimize(world.synchronize(inputs, status).wind_at_probe());
  }
  if (!status.is_ok()) state.SkipWithError("invalid input");
  state.counters["allocs_per_step"] = benchmark::Counter(static_cast<double>(bench::allocations() - before) / state.iterations());
}

template <class World, class Inputs>
void BM_wind_query(benchmark::State& state) {
  const std::vector<AircraftState> table = approach();
  World world;
  Inputs inputs;
  worldc::Status status;
  set(inputs, table[5]);
  const auto& view = world.synchronize(inputs, status);
  if (!status.is_ok()) state.SkipWithError("invalid input");
  for (auto _ : state) {
    benchmark::DoNotOptimize(view.wind_at_probe());
    benchmark::ClobberMemory();
  }
}

// ---- lifting line ---------------------------------------------------------------------------------

// The receiver's wing of examples/refueling.world: 10 m span, 3 m root chord, 1.2 m tips, 2 deg washout.
const worldc::aero::Section kWing[] = {
    {{-1.0, -5.0, -0.2}, 1.2, -2 * kDeg},
    {{-0.3, 0.0, 0.0}, 3.0, 0.0},
    {{-1.0, 5.0, -0.2}, 1.2, -2 * kDeg},
};

void BM_lifting_line(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const worldc::aero::Influence influence = state.range(1) ? worldc::aero::aligned_wake : worldc::aero::fixed_wake;
  const worldc::aero::SurfaceSpec wing = {kWing, 3, n, worldc::aero::cosine, 5.7, -2 * kDeg, 0.0};
  worldc::aero::LiftingLine line(&wing, 1, influence);
  // Two wind distributions, alternated: a vortex core passing over the left half span (A axes, z down).
  std::vector<worldc::Vec3> wind[2];
  for (int w = 0; w < 2; ++w) {
    wind[w].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double y = line.strip(i).control_point.y() + 2.5 + w;
      wind[w][i] = worldc::Vec3(0.0, 0.0, 6.0 * y / (y * y + 1.5 * 1.5));
    }
  }
  const worldc::Twist motion(worldc::Vec3(0.0, 0.01, 0.0), worldc::Vec3(120.0, 0.0, 4.0));
  unsigned i = 0;
  const unsigned long long before = bench::allocations();
  for (auto _ : state) {
    line.step(wind[i++ & 1].data(), motion, 0.55);
    benchmark::DoNotOptimize(line.delta());
  }
  state.counters["allocs_per_step"] = benchmark::Counter(static_cast<double>(bench::allocations() - before) / state.iterations());
  state.counters["strips"] = benchmark::Counter(static_cast<double>(line.size()));
}

}  // namespace

BENCHMARK_TEMPLATE(BM_wind_step, wind_fields_1::World, wind_fields_1::Inputs)->Name("wind/1");
BENCHMARK_TEMPLATE(BM_wind_step, wind_fields_2::World, wind_fields_2::Inputs)->Name("wind/2");
BENCHMARK_TEMPLATE(BM_wind_step, wind_fields_4::World, wind_fields_4::Inputs)->Name("wind/4");
BENCHMARK_TEMPLATE(BM_wind_step, wind_fields_8::World, wind_fields_8::Inputs)->Name("wind/8");
BENCHMARK_TEMPLATE(BM_wind_query, wind_fields_1::World, wind_fields_1::Inputs)->Name("wind_query/1");
BENCHMARK_TEMPLATE(BM_wind_query, wind_fields_2::World, wind_fields_2::Inputs)->Name("wind_query/2");
BENCHMARK_TEMPLATE(BM_wind_query, wind_fields_4::World, wind_fields_4::Inputs)->Name("wind_query/4");
BENCHMARK_TEMPLATE(BM_wind_query, wind_fields_8::World, wind_fields_8::Inputs)->Name("wind_query/8");
BENCHMARK(BM_lifting_line)->Name("lifting_line")->ArgsProduct({{10, 20, 40, 80, 160}, {0, 1}})->ArgNames({"stations", "aligned"});

BENCHMARK_MAIN();
