/**
 * \file worldc/sensors/magnetic.hpp
 * \brief The geomagnetic main field of the World Magnetic Model 2025 (WMM2025), valid from
 *   2025.0 to 2030.0: its vector in the local NED frame and in ECEF, and its elements.
 *
 * The model: A. Chulliat et al., "The US/UK World Magnetic Model for 2025-2030: Technical Report",
 * NOAA NCEI and BGS, 2025 (doi:10.25921/aqfd-sd83), its equations (section "Equations for
 * computing the magnetic field").  The field is B = -grad V of the potential
 *
 *     V(r, phi', lambda, t) = a sum_{n=1..12} (a / r)^(n+1)
 *                               sum_{m=0..n} (g_n^m(t) cos m lambda + h_n^m(t) sin m lambda)
 *                                            P_n^m(sin phi')
 *
 * in geocentric spherical coordinates: r the distance from the Earth's centre, phi' the geocentric
 * latitude, lambda the longitude; a = 6371200 m, the geomagnetic reference radius.  P_n^m are the
 * Schmidt semi-normalised associated Legendre functions (no Condon-Shortley phase).  The Gauss
 * coefficients change linearly with time: g(t) = g(t0) + (t - t0) dg/dt, t0 = 2025.0, in decimal
 * years (the user's input: no calendar here), the same for h.  The coefficients are NOAA's
 * (runtime/data/WMM2025.COF, tabulated in runtime/src/sensor_wmm2025.cpp by
 * runtime/data/make_wmm_table.py).
 *
 * Algorithm.  A geodetic point (WGS-84, worldc/geodesy.hpp) goes to ECEF, then to r, phi',
 * lambda.  The sums give the field in the geocentric spherical frame (X' along the meridian toward
 * the north, Y' east, Z' toward the centre), which is rotated about east by phi' - phi into the
 * geodetic NED frame (X north, Y east, Z down along the inward ellipsoid normal):
 *
 *     X = X' cos(phi' - phi) - Z' sin(phi' - phi),     Y = Y',
 *     Z = X' sin(phi' - phi) + Z' cos(phi' - phi).
 *
 * The Legendre functions are computed as P_n^m = cos^m(phi') R_n^m(sin phi') with the recurrences
 * of the polynomials R_n^m and of their derivatives, so that the east component's P_n^m / cos phi'
 * and the derivatives are computed without a division by cos phi': the field is finite and
 * continuous at the poles, where the technical report needs a special case.  The field in ECEF is
 * R_ecef_ned * ned.  Elements: H = hypot(X, Y), F = hypot(H, Z), D = atan2(Y, X) (east of true
 * north positive), I = atan2(Z, H) (down positive).  At a geographic pole D is relative to the
 * north of the meridian lambda (geodesy.hpp); where H = 0, D = atan2(0, 0) = 0.
 *
 * Units: metres, radians, teslas (the model's nanoteslas times 1e-9), decimal years.
 *
 * Accuracy.  Of the implementation (tests/sensors/, docs/sensor-magnetic.md): against GeographicLib
 * 2.1's MagneticModel on the same coefficients, within 9e-11 nT on 500 random points and dates
 * (heights -1 to 850 km) and at the poles; against NOAA's 100 published WMM2025 test values, Y
 * within their printing (0.5e-6 nT), X within 7.2e-4 nT and Z within 2.2e-6 nT, the published
 * values' own error (GeographicLib differs from them by the same amounts), D and I within their
 * printing (0.005 deg).  Of the model: the technical report's error model gives global
 * uncertainties of the order of 100 to 160 nT in X, Y, Z, H and F and 0.2 to 0.3 deg in D and I;
 * D is unreliable where H is small, near the magnetic poles (the report's "blackout zones",
 * H < 2000 nT), and the crustal field makes local errors of several degrees.
 *
 * Not modelled: the crustal field beyond degree 12, the external (magnetospheric, ionospheric)
 * fields and their daily and storm-time variation, the fields of the vehicle itself.  The model is
 * specified from 1 km below to 850 km above the ellipsoid; points outside are computed, not
 * refused (the potential diverges at the Earth's centre, where the results are NaN).  A date
 * outside [2025.0, 2030.0] (or NaN) gives NaN elements everywhere; the compiler's input checks
 * refuse such dates before.
 *
 * No allocation, no static state: a MagneticModel holds its 2 x 91 coefficients at its date.
 **********************************************************************/

#ifndef WORLDC_SENSORS_MAGNETIC_HPP
#define WORLDC_SENSORS_MAGNETIC_HPP

#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// The geomagnetic field at a point, its vector and elements.
struct MagneticElements {
  Vec3 ned;            ///< (X north, Y east, Z down) [T]
  Vec3 ecef;           ///< the same vector in ECEF axes [T]
  double declination;  ///< D = atan2(Y, X) [rad], east positive
  double inclination;  ///< I = atan2(Z, H) [rad], down positive
  double horizontal;   ///< H [T]
  double total;        ///< F [T]
};

/// WMM2025's validity, decimal years.
const double wmm_valid_from = 2025.0;
const double wmm_valid_until = 2030.0;

/// The model's coefficients (runtime/src/sensor_wmm2025.cpp, generated from
/// runtime/data/WMM2025.COF by runtime/data/make_wmm_table.py): g_n^m and h_n^m at index
/// n (n + 1) / 2 + m, n = 0..12, m = 0..n (the degree 0 is zero).
namespace wmm2025 {
/// The largest degree and order.
const int degree = 12;
/// The size of each table: (degree + 1) (degree + 2) / 2.
const int coefficient_count = 91;
/// The epoch t0 of the coefficients [decimal year].
const double epoch = 2025.0;
/// The geomagnetic reference radius a [m].
const double reference_radius = 6371200.0;
extern const double g[coefficient_count];       ///< g_n^m(t0) [nT]
extern const double h[coefficient_count];       ///< h_n^m(t0) [nT]
extern const double g_rate[coefficient_count];  ///< dg_n^m/dt [nT/yr]
extern const double h_rate[coefficient_count];  ///< dh_n^m/dt [nT/yr]
/// The Schmidt recurrences' constants, for n > m: 1 / sqrt(n^2 - m^2), sqrt((n - 1)^2 - m^2)
/// (else 0), and, by order, sqrt((2m - 1) / 2m) (1 for m < 2); computed by the generator.
extern const double recurrence_k[coefficient_count];
extern const double recurrence_b[coefficient_count];
extern const double sectoral[degree + 1];
}  // namespace wmm2025

/**
 * WMM2025 at one date.  set_date computes the coefficients once; at and at_geodetic are const.
 **********************************************************************/
class MagneticModel {
 public:
  /// The model at its epoch, 2025.0.
  MagneticModel();
  /// The coefficients at decimal_year (the secular variation applied once).  Outside
  /// [wmm_valid_from, wmm_valid_until], or NaN, every later result is NaN.
  void set_date(double decimal_year);
  /// The date set [decimal year].
  double date() const { return date_; }
  /// Whether the date is within the model's validity (else the results are NaN).
  bool valid() const { return valid_; }
  /// The field at an ECEF position [m]: WGS-84 geodetic coordinates from ECEF
  /// (geodetic_from_ecef) for the NED frame, then the field.
  MagneticElements at(const Vec3& p_ecef) const;
  /// The field at a WGS-84 geodetic latitude, longitude [rad] and height above the ellipsoid [m].
  MagneticElements at_geodetic(double latitude, double longitude, double height) const;

 private:
  MagneticElements field(const Vec3& p_ecef, double latitude, double longitude) const;

  double date_;
  bool valid_;
  double g_[wmm2025::coefficient_count];  // at date_ [nT]
  double h_[wmm2025::coefficient_count];
};

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_MAGNETIC_HPP
