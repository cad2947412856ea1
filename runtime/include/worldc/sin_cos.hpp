// The sine and cosine of one angle together, inline, for the runtime's edge math (Euler angles,
// geodetic latitude and longitude, spherical and cylindrical azimuths).
//
// Why not std::sin and std::cos: g++ fuses them into one call of glibc's sincos, which handles every
// double (Payne-Hanek reduction for huge arguments) and costs about 110 instructions; the sines and
// cosines were half of a refueling step.  Angles in a world are small, so this does the common case
// inline in about a third of that, and hands anything else to the C library:
//
//   - |x| <= max_fast_angle: x = n pi/2 + r with |r| <= pi/4 (Cody-Waite reduction with pi/2 in three
//     pieces, fdlibm's constants, exact products for n < 2^17, about 118 bits of pi/2), then the
//     minimax polynomials of fdlibm's __kernel_sin and __kernel_cos (as musl writes them) on r and its
//     rounding tail, and the quadrant's signs and swap;
//   - otherwise (and NaN, infinities): std::sin, std::cos.
//
// Accuracy (tests/runtime/test_sin_cos.cpp, against long double sinl/cosl): under one ulp of the result
// for |x| <= 8, and an absolute error under 2^-53 up to max_fast_angle; sin^2 + cos^2 = 1 to 2 ulps.
// Results may differ from glibc's in the last bit.  sin_cos(-0.0) = (-0.0, 1).
#ifndef WORLDC_SIN_COS_HPP
#define WORLDC_SIN_COS_HPP

#include <cmath>

namespace worldc {

// Beyond this, n pi/2 no longer has an exact product with the first piece of pi/2 (n < 2^17).
const double max_fast_angle = 1.0e5;

namespace detail {

// sin(x + y) for |x| <= pi/4, y the rounding tail of x (|y| <= ulp(x) / 2).
inline double kernel_sin(double x, double y) {
  const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
               S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
               S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z;
  const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double v = z * x;
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

// cos(x + y), same domain.  1 - z/2 is split so that its rounding error is added back.
inline double kernel_cos(double x, double y) {
  const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
               C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
               C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z;
  const double one_minus_hz = 1.0 - hz;
  return one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * r - x * y));
}

}  // namespace detail

// s = sin(x), c = cos(x).
inline void sin_cos(double x, double& s, double& c) {
  if (!(std::fabs(x) <= max_fast_angle)) {  // also NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const double two_over_pi = 6.36619772367581382433e-01;
  const double pio2_1 = 1.57079632673412561417e+00;   // the first 33 bits of pi/2
  const double pio2_2 = 6.07710050630396597660e-11;   // the next 33 bits
  const double pio2_2t = 2.02226624879595063154e-21;  // pi/2 - (pio2_1 + pio2_2)
  const int n = static_cast<int>(x * two_over_pi + (x < 0 ? -0.5 : 0.5));  // nearest, ties away
  const double fn = n;
  const double t = x - fn * pio2_1;  // exact: fn * pio2_1 has at most 50 bits
  const double w0 = fn * pio2_2;      // exact, 50 bits
  const double r = t - w0;
  const double w = fn * pio2_2t - ((t - r) - w0);  // what r lost, plus the third piece
  const double hi = r - w;
  const double lo = (r - hi) - w;
  const double sr = detail::kernel_sin(hi, lo), cr = detail::kernel_cos(hi, lo);
  switch (n & 3) {  // x = n pi/2 + (hi + lo); two's complement n & 3 is n mod 4 also for n < 0
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace worldc

#endif  // WORLDC_SIN_COS_HPP
