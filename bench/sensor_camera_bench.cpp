// The cost of the camera (worldc::sensors::Camera), one call of each public method per iteration,
// on a 1280 x 960 camera with fx = 1000 px, fy = 998 px and a barrel lens (k1 = -0.28, k2 = 0.09,
// p1 = 1e-3, p2 = -5e-4, k3 = -0.01: it folds back at r^2 = 4.455, 64.6 deg off-axis).
//
// camera/image              a point of 64 in front (most in view, some beyond the image).
// camera/image_behind       a point of 64 behind the camera (the formula, in_view false).
// camera/set                the intrinsics.
// camera/set_distortion/<L> the coefficients and the fold-back guard: L = 1 the lens above
//                           (bisection to the last bit of s), L = 0 a lens that never folds back
//                           (k1 = 0.05, k2 = k3 = 0: no search).
//
// Numbers: docs/sensor-camera.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include <worldc/sensors/camera.hpp>

namespace {

using worldc::Vec3;
using worldc::sensors::Camera;
using worldc::sensors::ImagePoint;

const int kCameraPoints = 64;

Camera lens() {
  Camera camera;
  camera.set(1000.0, 998.0, 641.3, 479.6, 1280.0, 960.0);
  camera.set_distortion(-0.28, 0.09, 1e-3, -5e-4, -0.01);
  return camera;
}

// Points on a spiral out to 45 deg off-axis, 5 to 200 m ahead (or behind: sign -1).
void points(Vec3 (&p)[kCameraPoints], double sign) {
  for (int i = 0; i < kCameraPoints; ++i) {
    const double t = static_cast<double>(i) / kCameraPoints, z = sign * (5.0 + 195.0 * t);
    p[i] = Vec3(t * std::cos(12.0 * t), 0.8 * t * std::sin(12.0 * t), 1.0) * z;
  }
}

void image(benchmark::State& state, double sign) {
  const Camera camera = lens();
  Vec3 p[kCameraPoints];
  points(p, sign);
  int i = 0;
  for (auto _ : state) {
    const ImagePoint q = camera.image(p[i]);
    benchmark::DoNotOptimize(q);
    i = (i + 1) % kCameraPoints;
  }
}

void BM_camera_image(benchmark::State& state) { image(state, 1.0); }
void BM_camera_image_behind(benchmark::State& state) { image(state, -1.0); }

void BM_camera_set(benchmark::State& state) {
  Camera camera = lens();
  double fx = 1000.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fx);
    camera.set(fx, 998.0, 641.3, 479.6, 1280.0, 960.0);
    benchmark::DoNotOptimize(camera);
  }
}

void BM_camera_set_distortion(benchmark::State& state) {
  Camera camera = lens();
  const bool folds = state.range(0) == 1;
  double k1 = folds ? -0.28 : 0.05, k2 = folds ? 0.09 : 0.0, k3 = folds ? -0.01 : 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(k1);
    benchmark::DoNotOptimize(k2);
    benchmark::DoNotOptimize(k3);
    camera.set_distortion(k1, k2, 1e-3, -5e-4, k3);
    benchmark::DoNotOptimize(camera);
  }
}

}  // namespace

BENCHMARK(BM_camera_image)->Name("camera/image");
BENCHMARK(BM_camera_image_behind)->Name("camera/image_behind");
BENCHMARK(BM_camera_set)->Name("camera/set");
BENCHMARK(BM_camera_set_distortion)->Name("camera/set_distortion")->Arg(1)->Arg(0);

BENCHMARK_MAIN();
