// The cost of each method of worldc::sensors::Station (worldc/sensors/navaid.hpp), one call per
// iteration, on realistic cases: a VOR/DME at 47.3 N 8.5 E (420 m) with 2.5 deg east variation and
// an aircraft 120 km from it at FL350; an ILS approach 8 km out, 150 m right of the course line and
// 20 m above the 3 deg glide path.  The arguments are read through DoNotOptimize each iteration, so
// the calls are not hoisted out of the loop.
//
// navaid/radial          VOR radial, TACAN bearing (the station's geodetic position, then NED)
// navaid/azimuth         the same without the variation
// navaid/slant_range     DME, TACAN range
// navaid/localizer       ILS localizer deviation
// navaid/glide_slope     ILS glide-slope deviation
//
// Numbers: docs/sensor-navaid.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include <worldc/geodesy.hpp>
#include <worldc/sensors/navaid.hpp>

namespace {

using worldc::Geodetic;
using worldc::Mat3;
using worldc::Vec3;
using worldc::sensors::Station;

const double kNavaidBenchDeg = 3.14159265358979323846 / 180.0;

struct Vor {
  Station station;
  Vec3 station_ecef;
  Vec3 aircraft_ecef;
  Vor() {
    station.set_variation(2.5 * kNavaidBenchDeg);
    const Geodetic g = {47.3 * kNavaidBenchDeg, 8.5 * kNavaidBenchDeg, 420.0};
    Mat3 R_ecef_ned;
    worldc::ned_frame_at(g, station_ecef, R_ecef_ned);
    // 120 km on the radial 060, at FL350 (10668 m) above the ellipsoid: 10.25 km above the
    // station plus the 1.13 km drop of the Earth's surface below its tangent plane.
    const double d = 120000.0, az = 62.5 * kNavaidBenchDeg;
    aircraft_ecef = station_ecef + R_ecef_ned * Vec3(d * std::cos(az), d * std::sin(az), -9120.0);
  }
};

// 8 km before the localizer, 150 m right, 20 m above the glide path (in the station frame).
const Vec3 kIlsPoint(-8000.0, 150.0, -(8000.0 * std::tan(3.0 * kNavaidBenchDeg) + 20.0));

void BM_Radial(benchmark::State& state) {
  Vor vor;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vor.station_ecef);
    benchmark::DoNotOptimize(vor.aircraft_ecef);
    benchmark::DoNotOptimize(vor.station.radial(vor.station_ecef, vor.aircraft_ecef));
  }
}
BENCHMARK(BM_Radial)->Name("navaid/radial");

void BM_Azimuth(benchmark::State& state) {
  Vor vor;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vor.station_ecef);
    benchmark::DoNotOptimize(vor.aircraft_ecef);
    benchmark::DoNotOptimize(vor.station.azimuth(vor.station_ecef, vor.aircraft_ecef));
  }
}
BENCHMARK(BM_Azimuth)->Name("navaid/azimuth");

void BM_SlantRange(benchmark::State& state) {
  Vor vor;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vor.station_ecef);
    benchmark::DoNotOptimize(vor.aircraft_ecef);
    benchmark::DoNotOptimize(vor.station.slant_range(vor.station_ecef, vor.aircraft_ecef));
  }
}
BENCHMARK(BM_SlantRange)->Name("navaid/slant_range");

void BM_Localizer(benchmark::State& state) {
  Station station;
  Vec3 p = kIlsPoint;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(station.localizer_deviation(p));
  }
}
BENCHMARK(BM_Localizer)->Name("navaid/localizer");

void BM_GlideSlope(benchmark::State& state) {
  Station station;
  Vec3 p = kIlsPoint;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(station.glide_slope_deviation(p));
  }
}
BENCHMARK(BM_GlideSlope)->Name("navaid/glide_slope");

}  // namespace

BENCHMARK_MAIN();
