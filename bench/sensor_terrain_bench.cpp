// Google Benchmark of worldc::sensors::Terrain (worldc/sensors/terrain.hpp): each public query once per
// call on a realistic case: a vehicle 300 m above the terrain, the lidar 30 deg off the vertical.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <worldc/geodesy.hpp>
#include <worldc/sensors/terrain.hpp>

namespace {

using worldc::Vec3;
using worldc::sensors::Terrain;

const double kBenchDeg = 3.14159265358979323846 / 180.0;
const Vec3 kLook(0.5 * 0.6, 0.5 * 0.8, 0.8660254037844386);  // 30 deg from down

// 101 x 101 nodes 30 m apart of a hill (the size of a 3 km DEM tile at SRTM's 1 arc-second).
std::vector<double> hill_nodes(double spacing) {
  std::vector<double> e(101 * 101);
  for (int j = 0; j < 101; ++j)
    for (int i = 0; i < 101; ++i) {
      const double x = (i - 50) * spacing, y = (j - 50) * spacing;
      e[i + 101 * j] = 250.0 * std::exp(-(x * x + y * y) / (2 * 600.0 * 600.0));
    }
  return e;
}

void BM_PlaneHeight(benchmark::State& state) {
  Terrain t;
  t.set_plane(120.0);
  Vec3 p(10, 20, -420);
  for (auto _ : state) benchmark::DoNotOptimize(t.height_above(p));
}
BENCHMARK(BM_PlaneHeight);

void BM_PlaneRange(benchmark::State& state) {
  Terrain t;
  t.set_plane(120.0);
  Vec3 p(10, 20, -420);
  for (auto _ : state) benchmark::DoNotOptimize(t.range(p, kLook));
}
BENCHMARK(BM_PlaneRange);

void BM_SphereRange(benchmark::State& state) {
  Terrain t;
  t.set_sphere(6371000.0);
  Vec3 p(0, 0, -6371300.0);
  const Vec3 d(0.5, 0.0, 0.8660254037844386);
  for (auto _ : state) benchmark::DoNotOptimize(t.range(p, d));
}
BENCHMARK(BM_SphereRange);

void BM_HillHeight(benchmark::State& state) {
  Terrain t;
  t.set_hill(0.0, 250.0, 600.0);
  Vec3 p(-400, 300, -450);
  for (auto _ : state) benchmark::DoNotOptimize(t.height_above(p));
}
BENCHMARK(BM_HillHeight);

void BM_HillRange(benchmark::State& state) {
  Terrain t;
  t.set_hill(0.0, 250.0, 600.0);
  Vec3 p(-400, 300, -450);
  for (auto _ : state) benchmark::DoNotOptimize(t.range(p, kLook));
}
BENCHMARK(BM_HillRange);

void BM_GridHeight(benchmark::State& state) {
  const std::vector<double> e = hill_nodes(30.0);
  Terrain t;
  t.set_grid(e.data(), 101, 101, -1500.0, -1500.0, 30.0, 30.0);
  Vec3 p(-400, 300, -450);
  for (auto _ : state) benchmark::DoNotOptimize(t.height_above(p));
}
BENCHMARK(BM_GridHeight);

void BM_GridRange(benchmark::State& state) {
  const std::vector<double> e = hill_nodes(30.0);
  Terrain t;
  t.set_grid(e.data(), 101, 101, -1500.0, -1500.0, 30.0, 30.0);
  Vec3 p(-400, 300, -450);
  for (auto _ : state) benchmark::DoNotOptimize(t.range(p, kLook));
}
BENCHMARK(BM_GridRange);

void BM_SetGrid(benchmark::State& state) {  // its slope bound: one pass over the 10,201 nodes
  const std::vector<double> e = hill_nodes(30.0);
  Terrain t;
  for (auto _ : state) {
    t.set_grid(e.data(), 101, 101, -1500.0, -1500.0, 30.0, 30.0);
    benchmark::DoNotOptimize(t.slope());
  }
}
BENCHMARK(BM_SetGrid);

// The same hill on a geodetic grid of 1 arc-second nodes at 45 N.
struct Geo {
  std::vector<double> e;
  Terrain t;
  Vec3 p, look;
  Geo() : e(hill_nodes(30.0)) {
    const double step = kBenchDeg / 3600.0, lat = 45.0 * kBenchDeg, lon = 7.0 * kBenchDeg;
    t.set_geodetic_grid(e.data(), 101, 101, lat - 50 * step, lon - 50 * step, step, step);
    const worldc::Geodetic g = {lat - 10 * step, lon + 10 * step, 450.0};
    p = worldc::ecef_from_geodetic(g);
    look = worldc::rotation_ecef_from_ned(g.latitude, g.longitude) * kLook;
  }
};

void BM_GeodeticGridHeight(benchmark::State& state) {
  Geo g;
  for (auto _ : state) benchmark::DoNotOptimize(g.t.height_above(g.p));
}
BENCHMARK(BM_GeodeticGridHeight);

void BM_GeodeticGridRange(benchmark::State& state) {
  Geo g;
  for (auto _ : state) benchmark::DoNotOptimize(g.t.range(g.p, g.look));
}
BENCHMARK(BM_GeodeticGridRange);

}  // namespace

BENCHMARK_MAIN();
