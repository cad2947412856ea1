// worldc::sensors::Camera (worldc/sensors/camera.hpp) against closed forms: the principal point on
// the axis, points at known angles in a pinhole camera, the radial and tangential terms alone, the
// image's edges (OpenCV's pixel convention), points behind and at z = 0, and the fold-back guard
// (the first root of 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3, chosen with known roots). The comparison
// with OpenCV itself is check_camera.py.
#include <worldc/sensors/camera.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using worldc::Vec3;
using worldc::sensors::Camera;
using worldc::sensors::ImagePoint;
using worldc::sensors::radial_monotone_limit;

const double kCameraInf = std::numeric_limits<double>::infinity();
const double kCameraNaN = std::numeric_limits<double>::quiet_NaN();
const double kCameraPi = 3.141592653589793238462643383279502884;

// A 640 x 480 camera with distinct focal lengths and an off-centre principal point.
Camera vga() {
  Camera camera;
  camera.set(800.0, 780.0, 320.5, 240.25, 640.0, 480.0);
  return camera;
}

// The slope of the radial mapping, d/dr [r (1 + k1 r^2 + k2 r^4 + k3 r^6)], at s = r^2.
double radial_slope(double k1, double k2, double k3, double s) {
  return 1.0 + 3.0 * k1 * s + 5.0 * k2 * s * s + 7.0 * k3 * s * s * s;
}

TEST(Camera, DefaultIsAOnePixelPinhole) {
  const Camera camera;
  EXPECT_EQ(camera.fx(), 1.0);
  EXPECT_EQ(camera.fy(), 1.0);
  EXPECT_EQ(camera.cx(), 0.0);
  EXPECT_EQ(camera.cy(), 0.0);
  EXPECT_EQ(camera.width(), 1.0);
  EXPECT_EQ(camera.height(), 1.0);
  EXPECT_EQ(camera.valid_r2(), kCameraInf);
  const ImagePoint p = camera.image(Vec3(0.25, -0.5, 1.0));
  EXPECT_EQ(p.u, 0.25);
  EXPECT_EQ(p.v, -0.5);  // the top edge of the one pixel: in
  EXPECT_TRUE(p.in_front);
  EXPECT_TRUE(p.in_view);
  EXPECT_FALSE(camera.image(Vec3(0.5, 0.0, 1.0)).in_view);  // the right edge: out
}

TEST(Camera, PrincipalPointOnTheAxis) {
  Camera camera = vga();
  camera.set_distortion(-0.3, 0.1, 0.001, -0.002, 0.02);  // none of it moves the axis
  for (double z = 0.5; z < 1000.0; z *= 7.0) {
    const ImagePoint p = camera.image(Vec3(0.0, 0.0, z));
    EXPECT_EQ(p.u, 320.5);
    EXPECT_EQ(p.v, 240.25);
    EXPECT_EQ(p.range, z);
    EXPECT_TRUE(p.in_front);
    EXPECT_TRUE(p.in_view);
  }
}

TEST(Camera, PinholeAtKnownAngles) {
  const Camera camera = vga();
  const double angles[] = {1.0, 10.0, 30.0, 45.0, 60.0};
  for (int i = 0; i < 5; ++i) {
    const double a = angles[i] * kCameraPi / 180.0, d = 12.5;
    // Off-axis by a in the x-z plane (to the right), then in the y-z plane (down), then up-left.
    const ImagePoint right = camera.image(Vec3(d * std::sin(a), 0.0, d * std::cos(a)));
    EXPECT_NEAR(right.u, 320.5 + 800.0 * std::tan(a), 1e-12 * 800.0 * (1.0 + std::tan(a)));
    EXPECT_EQ(right.v, 240.25);
    EXPECT_NEAR(right.range, d, 4e-16 * d);
    const ImagePoint down = camera.image(Vec3(0.0, d * std::sin(a), d * std::cos(a)));
    EXPECT_EQ(down.u, 320.5);
    EXPECT_NEAR(down.v, 240.25 + 780.0 * std::tan(a), 1e-12 * 780.0 * (1.0 + std::tan(a)));
    const ImagePoint up_left = camera.image(Vec3(-std::tan(a), -std::tan(a), 1.0));
    EXPECT_NEAR(up_left.u, 320.5 - 800.0 * std::tan(a), 1e-12 * 800.0 * (1.0 + std::tan(a)));
    EXPECT_NEAR(up_left.v, 240.25 - 780.0 * std::tan(a), 1e-12 * 780.0 * (1.0 + std::tan(a)));
  }
  // 640 / 2 / 800 = tan(21.8 deg): 10 deg to the right is in view, 30 deg is not.
  EXPECT_TRUE(camera.image(Vec3(std::tan(10.0 * kCameraPi / 180.0), 0.0, 1.0)).in_view);
  EXPECT_FALSE(camera.image(Vec3(std::tan(30.0 * kCameraPi / 180.0), 0.0, 1.0)).in_view);
}

TEST(Camera, RadialTermsAlone) {
  Camera camera = vga();
  camera.set_distortion(-0.2, 0.05, 0.0, 0.0, 0.01);
  // x' = 0.3, y' = -0.4: r^2 = 0.25, radial = 1 - 0.05 + 0.003125 + 0.00015625.
  const double radial = 1.0 - 0.2 * 0.25 + 0.05 * 0.0625 + 0.01 * 0.015625;
  const ImagePoint p = camera.image(Vec3(0.6, -0.8, 2.0));
  EXPECT_NEAR(p.u, 320.5 + 800.0 * 0.3 * radial, 1e-12 * 800.0);
  EXPECT_NEAR(p.v, 240.25 - 780.0 * 0.4 * radial, 1e-12 * 780.0);
}

TEST(Camera, TangentialTermsAlone) {
  Camera camera = vga();
  camera.set_distortion(0.0, 0.0, 0.004, -0.003, 0.0);
  const double x = 0.3, y = 0.4, r2 = 0.25, p1 = 0.004, p2 = -0.003;
  const ImagePoint p = camera.image(Vec3(x, y, 1.0));
  EXPECT_NEAR(p.u, 320.5 + 800.0 * (x + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)), 1e-12 * 800.0);
  EXPECT_NEAR(p.v, 240.25 + 780.0 * (y + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y), 1e-12 * 780.0);
  EXPECT_EQ(camera.valid_r2(), kCameraInf);  // the tangential terms are not part of the guard
}

TEST(Camera, ImageEdgesArePixelCentresConvention) {
  Camera camera;
  camera.set(1.0, 1.0, 0.0, 0.0, 640.0, 480.0);  // u = x / z, v = y / z
  EXPECT_TRUE(camera.image(Vec3(-0.5, -0.5, 1.0)).in_view);
  EXPECT_FALSE(camera.image(Vec3(-0.5000001, 0.0, 1.0)).in_view);
  EXPECT_FALSE(camera.image(Vec3(0.0, -0.5000001, 1.0)).in_view);
  EXPECT_TRUE(camera.image(Vec3(639.4999, 479.4999, 1.0)).in_view);
  EXPECT_FALSE(camera.image(Vec3(639.5, 0.0, 1.0)).in_view);
  EXPECT_FALSE(camera.image(Vec3(0.0, 479.5, 1.0)).in_view);
}

TEST(Camera, BehindGetsTheFormulaButIsNotInView) {
  Camera camera = vga();
  const ImagePoint p = camera.image(Vec3(0.1, 0.2, -2.0));
  EXPECT_FALSE(p.in_front);
  EXPECT_FALSE(p.in_view);  // (320.5 - 40, 240.25 - 78) is inside the image
  EXPECT_EQ(p.u, 320.5 - 40.0);
  EXPECT_EQ(p.v, 240.25 - 78.0);
  EXPECT_NEAR(p.range, std::sqrt(0.01 + 0.04 + 4.0), 1e-15);
}

TEST(Camera, ZeroDepthIsNaN) {
  const Camera camera = vga();
  const ImagePoint p = camera.image(Vec3(3.0, 4.0, 0.0));
  EXPECT_TRUE(std::isnan(p.u));
  EXPECT_TRUE(std::isnan(p.v));
  EXPECT_EQ(p.range, 5.0);
  EXPECT_FALSE(p.in_front);
  EXPECT_FALSE(p.in_view);
  EXPECT_FALSE(camera.image(Vec3(0.0, 0.0, 0.0)).in_view);
}

TEST(CameraGuard, NoDistortionOrGrowingPolynomialNeverFolds) {
  EXPECT_EQ(radial_monotone_limit(0.0, 0.0, 0.0), kCameraInf);
  EXPECT_EQ(radial_monotone_limit(0.2, 0.1, 0.05), kCameraInf);
  // 1 - 1.5 s + 1.5 s^2 > 0 everywhere (a dip that stays above 0).
  EXPECT_EQ(radial_monotone_limit(-0.5, 0.3, 0.0), kCameraInf);
}

TEST(CameraGuard, SingleTermClosedForms) {
  // 1 + 3 k1 s = 0, 1 + 5 k2 s^2 = 0, 1 + 7 k3 s^3 = 0 (to 1e-14: PolynomialsWithKnownRoots).
  EXPECT_NEAR(radial_monotone_limit(-0.25, 0.0, 0.0), 4.0 / 3.0, 1e-14);
  EXPECT_NEAR(radial_monotone_limit(0.0, -0.05, 0.0), 2.0, 1e-14 * 2.0);
  EXPECT_NEAR(radial_monotone_limit(0.0, 0.0, -1.0 / 56.0), 2.0, 1e-14 * 2.0);
}

TEST(CameraGuard, PolynomialsWithKnownRoots) {
  // The root is known to the rounding of the slope near it (~8 eps times the sum of its terms'
  // magnitudes, <= 4 here) over |slope'| there (>= 0.375): 1e-14.
  // 0.5 (s - 1)(s - 2) = 1 - 1.5 s + 0.5 s^2: the first root, 1, between s = 0 and the minimum.
  EXPECT_NEAR(radial_monotone_limit(-0.5, 0.1, 0.0), 1.0, 1e-14);
  // (1 - s)(1 - s/2)(1 - s/4) = 1 - 1.75 s + 0.875 s^2 - 0.125 s^3: three roots, the first is 1.
  EXPECT_NEAR(radial_monotone_limit(-1.75 / 3.0, 0.875 / 5.0, -0.125 / 7.0), 1.0, 1e-14);
  // (1 - s/2)(1 + s + s^2) = 1 + 0.5 s + 0.5 s^2 - 0.5 s^3: rises to s = 1, then its root 2.
  EXPECT_NEAR(radial_monotone_limit(0.5 / 3.0, 0.1, -0.5 / 7.0), 2.0, 1e-14 * 2.0);
}

TEST(CameraGuard, TheLimitIsTheFirstTurn) {
  // Realistic barrel lenses: slope > 0 on a grid below s_max, ~0 at it, < 0 just beyond.
  const double ks[][3] = {{-0.45, 0.2, -0.05}, {-0.3, 0.02, 0.0}, {0.1, -0.25, 0.02},
                          {-0.1, -0.05, -0.01}};
  for (int i = 0; i < 4; ++i) {
    const double k1 = ks[i][0], k2 = ks[i][1], k3 = ks[i][2];
    const double s = radial_monotone_limit(k1, k2, k3);
    ASSERT_TRUE(s > 0.0 && s < kCameraInf) << i;
    for (int j = 0; j < 1000; ++j) EXPECT_GT(radial_slope(k1, k2, k3, s * j / 1000.0), 0.0) << i;
    EXPECT_NEAR(radial_slope(k1, k2, k3, s), 0.0, 1e-14) << i;
    EXPECT_LT(radial_slope(k1, k2, k3, s * (1.0 + 1e-9)), 0.0) << i;
  }
}

TEST(CameraGuard, NonFiniteCoefficientsShowNothing) {
  EXPECT_EQ(radial_monotone_limit(kCameraNaN, 0.0, 0.0), 0.0);
  EXPECT_EQ(radial_monotone_limit(0.0, kCameraInf, 0.0), 0.0);
  Camera camera = vga();
  camera.set_distortion(0.0, 0.0, 0.0, 0.0, kCameraNaN);
  EXPECT_FALSE(camera.image(Vec3(0.01, 0.0, 1.0)).in_view);
}

TEST(CameraGuard, AFoldedPointInsideTheImageIsNotInView) {
  Camera camera;
  camera.set(100.0, 100.0, 200.0, 150.0, 400.0, 300.0);
  camera.set_distortion(-0.25, 0.0, 0.0, 0.0, 0.0);  // s_max = 4/3, r_max = 1.1547
  EXPECT_NEAR(camera.valid_r2(), 4.0 / 3.0, 4e-16);
  // Just inside r_max: u = 200 + 100 * 1.15 (1 - 0.25 * 1.3225) = 276.98, in view.
  const ImagePoint inside = camera.image(Vec3(1.15, 0.0, 1.0));
  EXPECT_NEAR(inside.u, 200.0 + 115.0 * (1.0 - 0.25 * 1.3225), 1e-12);
  EXPECT_TRUE(inside.in_view);
  // 63 deg off-axis (x' = 2): radial = 1 - 0.25 * 4 = 0, so the point lands on the principal point.
  const ImagePoint folded = camera.image(Vec3(2.0, 0.0, 1.0));
  EXPECT_EQ(folded.u, 200.0);
  EXPECT_EQ(folded.v, 150.0);
  EXPECT_TRUE(folded.in_front);
  EXPECT_FALSE(folded.in_view);
  // Setting the distortion back to none lifts the guard.
  camera.set_distortion(0.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(camera.valid_r2(), kCameraInf);
  EXPECT_TRUE(camera.image(Vec3(1.5, 0.0, 1.0)).in_view);
}

}  // namespace
