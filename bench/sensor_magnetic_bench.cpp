// worldc::sensors::MagneticModel (WMM2025): each public method once per iteration on a realistic
// case (an aircraft at 10 km over Europe, mid-2027). The lead wires it into bench/CMakeLists.txt.
#include <worldc/geodesy.hpp>
#include <worldc/sensors/magnetic.hpp>

#include <benchmark/benchmark.h>

namespace {

const double kMagBenchLat = 0.8377580409572781;   // 48 deg
const double kMagBenchLon = 0.19198621771937624;  // 11 deg
const double kMagBenchH = 10000;                  // [m]

void BM_MagneticSetDate(benchmark::State& state) {
  worldc::sensors::MagneticModel model;
  double year = 2027.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(year);
    model.set_date(year);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MagneticSetDate);

void BM_MagneticAtGeodetic(benchmark::State& state) {
  worldc::sensors::MagneticModel model;
  model.set_date(2027.5);
  double lat = kMagBenchLat, lon = kMagBenchLon, h = kMagBenchH;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lat);
    benchmark::DoNotOptimize(lon);
    benchmark::DoNotOptimize(h);
    worldc::sensors::MagneticElements e = model.at_geodetic(lat, lon, h);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_MagneticAtGeodetic);

void BM_MagneticAtEcef(benchmark::State& state) {
  worldc::sensors::MagneticModel model;
  model.set_date(2027.5);
  const worldc::Geodetic g = {kMagBenchLat, kMagBenchLon, kMagBenchH};
  worldc::Vec3 p = worldc::ecef_from_geodetic(g);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    worldc::sensors::MagneticElements e = model.at(p);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_MagneticAtEcef);

}  // namespace

BENCHMARK_MAIN();
