// The cost of the sun sensor (worldc::sensors::Sun), each public method once per call, on a
// simulator's case: a step of 1 ms from 2024-06-20T12:00Z, an aircraft at 10 km over 48 N 11 E.
//
// sun/set_time            the Almanac's formulas and the sidereal time (once per step)
// sun/position            the stored ECEF position
// sun/seen_from           direction from the point, its geodetic coordinates and NED frame,
//                         elevation and azimuth
// sun/seen_from_ned       the same with the point's NED frame given (no geodetic conversion)
//
// Numbers: docs/sensor-sun.md.
#include <benchmark/benchmark.h>

#include <worldc/geodesy.hpp>
#include <worldc/sensors/sun.hpp>

namespace {

using worldc::Vec3;
using worldc::sensors::Sun;
using worldc::sensors::SunSeen;

const double kStart = 1718884800.0;  // 2024-06-20T12:00:00Z
const double kDeg = worldc::pi / 180.0;

Vec3 aircraft() {
  const worldc::Geodetic g = {48.0 * kDeg, 11.0 * kDeg, 10000.0};
  return worldc::ecef_from_geodetic(g);
}

void set_time(benchmark::State& state) {
  Sun sun;
  double t = kStart;
  for (auto _ : state) {
    sun.set_time(t);
    t += 0.001;
    benchmark::DoNotOptimize(sun);
  }
}
BENCHMARK(set_time)->Name("sun/set_time");

void position(benchmark::State& state) {
  Sun sun;
  sun.set_time(kStart);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sun);
    Vec3 p = sun.position();
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(position)->Name("sun/position");

void seen_from(benchmark::State& state) {
  Sun sun;
  sun.set_time(kStart);
  Vec3 p = aircraft();
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    SunSeen s = sun.seen_from(p);
    benchmark::DoNotOptimize(s);
    p(0) += 1e-3;  // a moving point: nothing hoisted
  }
}
BENCHMARK(seen_from)->Name("sun/seen_from");

void seen_from_ned(benchmark::State& state) {
  Sun sun;
  sun.set_time(kStart);
  Vec3 p = aircraft();
  const worldc::Mat3 R = worldc::rotation_ecef_from_ned(48.0 * kDeg, 11.0 * kDeg);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    SunSeen s = sun.seen_from(p, R);
    benchmark::DoNotOptimize(s);
    p(0) += 1e-3;
  }
}
BENCHMARK(seen_from_ned)->Name("sun/seen_from_ned");

}  // namespace

BENCHMARK_MAIN();
