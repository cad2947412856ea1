// The World Magnetic Model 2025.  Conventions, the model's source, accuracy and what is not
// modelled: worldc/sensors/magnetic.hpp.  The coefficients: sensor_wmm2025.cpp (generated).
#include <worldc/geodesy.hpp>
#include <worldc/sensors/magnetic.hpp>

#include <cmath>
#include <limits>

namespace worldc {
namespace sensors {

namespace {

const int N = wmm2025::degree;
const double nT = 1e-9;  // [T]

inline int coefficient_index(int n, int m) { return n * (n + 1) / 2 + m; }

MagneticElements nan_elements() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MagneticElements e;
  e.ned = Vec3(nan, nan, nan);
  e.ecef = e.ned;
  e.declination = e.inclination = e.horizontal = e.total = nan;
  return e;
}
}  // namespace

MagneticModel::MagneticModel() { set_date(wmm2025::epoch); }

void MagneticModel::set_date(double decimal_year) {
  date_ = decimal_year;
  valid_ = decimal_year >= wmm_valid_from && decimal_year <= wmm_valid_until;  // false for NaN
  const double dt = decimal_year - wmm2025::epoch;
  for (int k = 0; k < wmm2025::coefficient_count; ++k) {
    g_[k] = wmm2025::g[k] + dt * wmm2025::g_rate[k];
    h_[k] = wmm2025::h[k] + dt * wmm2025::h_rate[k];
  }
}

MagneticElements MagneticModel::at(const Vec3& p_ecef) const {
  const Geodetic g = geodetic_from_ecef(p_ecef);
  return field(p_ecef, g.latitude, g.longitude);
}

MagneticElements MagneticModel::at_geodetic(double latitude, double longitude,
                                            double height) const {
  const Geodetic g = {latitude, longitude, height};
  return field(ecef_from_geodetic(g), latitude, longitude);
}

MagneticElements MagneticModel::field(const Vec3& p, double latitude, double longitude) const {
  if (!valid_) return nan_elements();
  // Geocentric spherical coordinates: t = sin(phi'), u = cos(phi') >= 0.  The longitude is the
  // geodetic one (the same angle; on the polar axis it fixes the meridian of the NED frame).
  const double rho = std::sqrt(p(0) * p(0) + p(1) * p(1));
  const double r = std::sqrt(rho * rho + p(2) * p(2));
  const double t = p(2) / r, u = rho / r;
  // (a / r)^(n + 2), n = 0..N.
  double ar[N + 1];
  const double q = wmm2025::reference_radius / r;
  ar[0] = q * q;
  for (int n = 1; n <= N; ++n) ar[n] = ar[n - 1] * q;
  const double cl = std::cos(longitude), sl = std::sin(longitude);

  // X' (north), Y' (east), Z' (down) of the geocentric frame [nT].
  double Xs = 0, Ys = 0, Zs = 0;
  double cm = 1, sm = 0;     // cos(m lambda), sin(m lambda)
  double um1 = 0, um = 1;    // u^(m - 1) (for m >= 1), u^m
  double Rmm = 1;            // R_m^m: P_m^m = u^m R_m^m
  for (int m = 0; m <= N; ++m) {
    if (m > 0) {
      const double c = cm * cl - sm * sl;
      sm = sm * cl + cm * sl;
      cm = c;
      um1 = um;
      um *= u;
      // Schmidt: P_1^1 = u, P_m^m = sqrt((2m - 1) / 2m) u P_(m-1)^(m-1) for m >= 2 (the table's
      // sectoral factor, 1 for m = 1).
      Rmm *= wmm2025::sectoral[m];
    }
    // R_n^m and dR_n^m/dt along n, from n = m: R, dR at n - 1 and n - 2.
    double R1 = Rmm, dR1 = 0, R2 = 0, dR2 = 0;
    for (int n = m; n <= N; ++n) {
      double R = R1, dR = dR1;
      const int i = coefficient_index(n, m);
      if (n > m) {
        // P_n^m = ((2n - 1) t P_(n-1)^m - sqrt((n-1)^2 - m^2) P_(n-2)^m) / sqrt(n^2 - m^2),
        // and its derivative in t; the square roots tabulated.
        const double k = wmm2025::recurrence_k[i], b = wmm2025::recurrence_b[i];
        R = ((2 * n - 1) * t * R1 - b * R2) * k;
        dR = ((2 * n - 1) * (R1 + t * dR1) - b * dR2) * k;
        R2 = R1;
        dR2 = dR1;
        R1 = R;
        dR1 = dR;
      }
      if (n == 0) continue;
      const double gc = g_[i] * cm + h_[i] * sm;
      const double gs = g_[i] * sm - h_[i] * cm;
      // dP/dphi' = d(u^m R)/dphi' = u^(m-1) (u^2 dR/dt - m t R); P / u = u^(m-1) R (m >= 1).
      const double dP = m == 0 ? u * dR : um1 * (u * u * dR - m * t * R);
      Xs -= ar[n] * gc * dP;
      if (m > 0) Ys += ar[n] * m * gs * um1 * R;
      Zs -= (n + 1) * ar[n] * gc * um * R;
    }
  }

  // Rotation by phi' - phi about east, from the geocentric to the geodetic NED frame.
  const double sp = std::sin(latitude), cp = std::cos(latitude);
  const double sd = t * cp - u * sp, cd = u * cp + t * sp;  // sin, cos of (phi' - phi)
  MagneticElements e;
  e.ned = Vec3((Xs * cd - Zs * sd) * nT, Ys * nT, (Xs * sd + Zs * cd) * nT);
  e.ecef = rotation_ecef_from_ned(latitude, longitude) * e.ned;
  e.horizontal = std::sqrt(e.ned(0) * e.ned(0) + e.ned(1) * e.ned(1));
  e.total = std::sqrt(e.horizontal * e.horizontal + e.ned(2) * e.ned(2));
  e.declination = std::atan2(e.ned(1), e.ned(0));
  e.inclination = std::atan2(e.ned(2), e.horizontal);
  return e;
}

}  // namespace sensors
}  // namespace worldc
