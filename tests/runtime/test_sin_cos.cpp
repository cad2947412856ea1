// worldc::sin_cos against long double sinl/cosl (x86-64: 64-bit significands, 11 bits more than the
// double results), and against the C library where it hands over.
#include <worldc/sin_cos.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using worldc::sin_cos;

// The error of `value` against `exact` in units of the last place of the double nearest `exact`.
double ulps(double value, long double exact) {
  const double nearest = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(nearest), std::numeric_limits<double>::infinity()) -
                     std::fabs(nearest);
  return static_cast<double>(std::fabs(static_cast<long double>(value) - exact) / ulp);
}

// Random angles in [-bound, bound], plus the quadrant boundaries (odd multiples of pi/4, where the
// reduction switches n) and the multiples of pi/2 (where the reduced angle cancels), each with its
// neighbouring doubles.
std::vector<double> angles(double bound, int count) {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> uniform(-bound, bound);
  std::vector<double> xs;
  for (int i = 0; i < count; ++i) xs.push_back(uniform(random));
  const long double quarter_pi = 0.785398163397448309615660845819875721L;
  for (long k = -static_cast<long>(bound / quarter_pi); k * quarter_pi <= bound; ++k) {
    const double x = static_cast<double>(k * quarter_pi);
    xs.push_back(x);
    xs.push_back(std::nextafter(x, -1e300));
    xs.push_back(std::nextafter(x, 1e300));
  }
  return xs;
}

struct Worst {
  double error = 0, at = 0;
  void see(double e, double x) {
    if (e > error) error = e, at = x;
  }
};

TEST(SinCos, UnderOneUlpForSmallAngles) {
  Worst sin_worst, cos_worst;
  for (double x : angles(8.0, 400000)) {
    double s, c;
    sin_cos(x, s, c);
    sin_worst.see(ulps(s, sinl(x)), x);
    cos_worst.see(ulps(c, cosl(x)), x);
  }
  EXPECT_LT(sin_worst.error, 1.0) << "at x = " << sin_worst.at;
  EXPECT_LT(cos_worst.error, 1.0) << "at x = " << cos_worst.at;
}

TEST(SinCos, AbsoluteErrorUnderHalfAnUlpOfOneUpToTheFastBound) {
  Worst worst;
  for (double x : angles(worldc::max_fast_angle, 200000)) {
    double s, c;
    sin_cos(x, s, c);
    worst.see(static_cast<double>(std::fabs(s - sinl(x))), x);
    worst.see(static_cast<double>(std::fabs(c - cosl(x))), x);
  }
  EXPECT_LT(worst.error, std::ldexp(1.0, -53)) << "at x = " << worst.at;
}

TEST(SinCos, PythagoreanIdentity) {
  for (double x : angles(100.0, 100000)) {
    double s, c;
    sin_cos(x, s, c);
    ASSERT_NEAR(s * s + c * c, 1.0, 4.5e-16) << "x = " << x;
  }
}

TEST(SinCos, ExactValuesAndSymmetry) {
  double s, c;
  sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_FALSE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
  sin_cos(-0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_TRUE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
  for (double x : angles(50.0, 20000)) {  // odd sine, even cosine: the reduction is symmetric
    double sp, cp, sm, cm;
    sin_cos(x, sp, cp);
    sin_cos(-x, sm, cm);
    ASSERT_EQ(sp, -sm) << "x = " << x;
    ASSERT_EQ(cp, cm) << "x = " << x;
  }
}

TEST(SinCos, HandsLargeAndNonFiniteAnglesToTheCLibrary) {
  const double big[] = {std::nextafter(worldc::max_fast_angle, 1e300), 1e6, -3.5e9, 1e300};
  for (double x : big) {
    double s, c;
    sin_cos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  const double odd[] = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()};
  for (double x : odd) {
    double s, c;
    sin_cos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << x;
    EXPECT_TRUE(std::isnan(c)) << x;
  }
}

}  // namespace
