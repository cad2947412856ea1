// The cost of each sensor query of the generated approach world (examples/approach.world, its
// terrain examples/approach.terrain), as a user calls it: a View function on a synchronized View.
//
// sensor_query/<query>  the query alone. kStates Worlds, each synchronized once (outside the timed
//                       loop) to one state of a periodic table along the final approach (2.5 to
//                       7.5 km from the threshold of runway 22, on and around the 3 deg glide path,
//                       in a gentle S-turn, the sun's time advancing): an iteration queries the
//                       next World's View, so that the terrain ray and the camera see varied cases.
// sensor_query/runway_image  the runway's outline: its 4 corners in one call (ns per call; the
//                       report divides by 4 for a point).
// sensor_query/step     World::synchronize alone over the same table (the inputs' checks, the
//                       frames' updates and compositions, and the sun's set_time: utc is an input).
//
// Before timing, every query of every state is checked to be finite (a NaN laser range, a ray that
// meets no terrain, would time the march to max_range instead of a hit), and no call may allocate:
// the program aborts otherwise; each timed case's allocs_per_call counter confirms it.
//
// Numbers: docs/performance.md ("Sensors").
#include "alloc_count.hpp"
#include "approach.hpp"

#include <benchmark/benchmark.h>

#include <worldc/geodesy.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

const int kStates = 16;  // a power of two: the index is masked
const double kDeg = worldc::pi / 180.0;
const double kUtc0 = 1805814000.0;  // 2027-03-23T15:00:00Z: the afternoon sun, south-west, ahead

// The runway's corners in Runway axes: 3900 m by 45 m.
const worldc::Point<approach::frame::Runway> kCorners[4] = {
    worldc::Point<approach::frame::Runway>(worldc::Vec3(0.0, -22.5, 0.0)),
    worldc::Point<approach::frame::Runway>(worldc::Vec3(0.0, 22.5, 0.0)),
    worldc::Point<approach::frame::Runway>(worldc::Vec3(3900.0, 22.5, 0.0)),
    worldc::Point<approach::frame::Runway>(worldc::Vec3(3900.0, -22.5, 0.0)),
};

// State k of the table: d from the threshold along the extended centreline (north-east of it), on
// the 3 deg path to the glide-slope antenna (300 m past the threshold), off it by up to 40 m
// sideways and 15 m vertically; heading 225 deg, 2.5 deg nose up, up to 6 deg of bank.
approach::Inputs approach_state(int k) {
  const double a = 2.0 * worldc::pi * k / kStates;
  const double d = 5000.0 + 2500.0 * std::sin(a);
  const double side = 40.0 * std::sin(2.0 * a), above = 15.0 * std::cos(3.0 * a);
  const worldc::Geodetic airfield = {46.24 * kDeg, 6.11 * kDeg, 420.0};
  worldc::Vec3 p_airfield;
  worldc::Mat3 R_ecef_ned;
  worldc::ned_frame_at(airfield, p_airfield, R_ecef_ned);
  const double course = 225.0 * kDeg;  // the landing direction: Runway's x in the airfield's NED
  const worldc::Vec3 along(std::cos(course), std::sin(course), 0.0);
  const worldc::Vec3 right(-std::sin(course), std::cos(course), 0.0);
  const double height = (d + 300.0) * std::tan(3.0 * kDeg) + above;
  const worldc::Vec3 ned = -d * along + side * right + worldc::Vec3(0.0, 0.0, -height);
  approach::Inputs inputs;
  inputs.CarriedNED.position = worldc::geodetic_from_ecef(p_airfield + R_ecef_ned * ned);
  inputs.Body.orientation.yaw = course + 0.03 * std::cos(2.0 * a);
  inputs.Body.orientation.pitch = 2.5 * kDeg;
  inputs.Body.orientation.roll = 6.0 * kDeg * std::sin(2.0 * a);
  inputs.Sun.utc = kUtc0 + 0.01 * k;
  return inputs;
}

std::vector<approach::Inputs> approach_table() {
  std::vector<approach::Inputs> table;
  for (int k = 0; k < kStates; ++k) table.push_back(approach_state(k));
  return table;
}

// kStates Worlds, World k synchronized to state k.
struct Synchronized {
  approach::World worlds[kStates];
  const approach::View* views[kStates];
  Synchronized() {
    const std::vector<approach::Inputs> table = approach_table();
    worldc::Status status;
    for (int k = 0; k < kStates; ++k) {
      views[k] = &worlds[k].synchronize(table[k], status);
      if (!status.is_ok()) {
        std::fprintf(stderr, "sensor_queries_bench: state %d is invalid\n", k);
        std::abort();
      }
    }
  }
};

Synchronized& synchronized() {
  static Synchronized* s = new Synchronized;  // once, before any count of allocations
  return *s;
}

bool finite(double x) { return x == x && x - x == 0.0; }

// Every query of every state is finite, and the approach sees what it should: the threshold in the
// camera's view, the laser hitting the ground.
void check_queries() {
  const Synchronized& s = synchronized();
  int in_view = 0;
  double worst = 0.0;
  const unsigned long long before = bench::allocations();
  for (int k = 0; k < kStates; ++k) {
    const approach::View& v = *s.views[k];
    worldc::sensors::ImagePoint images[4];
    worldc::Status status;
    v.runway_image(kCorners, 4, images, status);
    const approach::threshold_image_type t = v.threshold_image();
    const approach::end_image_type e = v.end_image();
    const double values[] = {v.localizer(), v.glide_slope(), v.radial(), v.dme(),
                             v.radar_altitude(), v.laser_range(), v.field().x(),
                             v.field_in_body().z(), t.u, t.v, e.u, e.v, images[0].u, images[3].v,
                             v.sun().z(), v.glare()};
    for (std::size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i) {
      if (!finite(values[i])) {
        std::fprintf(stderr, "sensor_queries_bench: state %d: value %d is not finite\n", k,
                     static_cast<int>(i));
        std::abort();
      }
    }
    if (!status.is_ok()) {
      std::fprintf(stderr, "sensor_queries_bench: state %d: runway_image failed\n", k);
      std::abort();
    }
    in_view += t.in_view ? 1 : 0;
    const double glide = std::fabs(v.glide_slope()) / kDeg;
    worst = glide > worst ? glide : worst;
  }
  if (bench::allocations() != before) {
    std::fprintf(stderr, "sensor_queries_bench: a query allocated\n");
    std::abort();
  }
  if (in_view < kStates / 2 || worst > 1.0) {
    std::fprintf(stderr, "sensor_queries_bench: the table is not an approach (%d of %d in view, "
                 "%.2f deg off the glide path)\n", in_view, kStates, worst);
    std::abort();
  }
  benchmark::AddCustomContext("sensor_states", std::to_string(kStates));
  benchmark::AddCustomContext("sensor_threshold_in_view", std::to_string(in_view));
  benchmark::AddCustomContext("sizeof_approach_World", std::to_string(sizeof(approach::World)));
}

void allocs_counter(benchmark::State& state, unsigned long long before) {
  state.counters["allocs_per_call"] = benchmark::Counter(
      static_cast<double>(bench::allocations() - before) / static_cast<double>(state.iterations()));
}

// One query of the next View per iteration.
template <class Query>
void query(benchmark::State& state, Query q) {
  const Synchronized& s = synchronized();
  unsigned k = 0;
  const unsigned long long before = bench::allocations();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q(*s.views[k++ & (kStates - 1)]));
  }
  allocs_counter(state, before);
}

#define SENSOR_QUERY(NAME)                                                     \
  struct Query_##NAME {                                                        \
    approach::NAME##_type operator()(const approach::View& v) const {         \
      return v.NAME();                                                         \
    }                                                                          \
  };                                                                           \
  void BM_##NAME(benchmark::State& state) { query(state, Query_##NAME()); }   \
  BENCHMARK(BM_##NAME)->Name("sensor_query/" #NAME)

SENSOR_QUERY(localizer);
SENSOR_QUERY(glide_slope);
SENSOR_QUERY(radial);
SENSOR_QUERY(dme);
SENSOR_QUERY(radar_altitude);
SENSOR_QUERY(laser_range);
SENSOR_QUERY(field);
SENSOR_QUERY(field_in_body);
SENSOR_QUERY(threshold_image);
SENSOR_QUERY(end_image);
SENSOR_QUERY(sun);
SENSOR_QUERY(glare);

void BM_runway_image(benchmark::State& state) {
  const Synchronized& s = synchronized();
  worldc::sensors::ImagePoint images[4];
  worldc::Status status;
  unsigned k = 0;
  const unsigned long long before = bench::allocations();
  for (auto _ : state) {
    s.views[k++ & (kStates - 1)]->runway_image(kCorners, 4, images, status);
    benchmark::DoNotOptimize(images);
    benchmark::ClobberMemory();
  }
  allocs_counter(state, before);
  if (!status.is_ok()) state.SkipWithError("runway_image failed");
}
BENCHMARK(BM_runway_image)->Name("sensor_query/runway_image");

void BM_step(benchmark::State& state) {
  const std::vector<approach::Inputs> table = approach_table();
  approach::World world;
  worldc::Status status;
  unsigned k = 0;
  const unsigned long long before = bench::allocations();
  for (auto _ : state) {
    benchmark::DoNotOptimize(&world.synchronize(table[k++ & (kStates - 1)], status));
    benchmark::ClobberMemory();
  }
  allocs_counter(state, before);
  if (!status.is_ok()) state.SkipWithError("invalid input");
}
BENCHMARK(BM_step)->Name("sensor_query/step");

}  // namespace

int main(int argc, char** argv) {
  check_queries();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
