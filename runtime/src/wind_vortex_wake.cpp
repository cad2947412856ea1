// worldc::wind::VortexWake's out-of-line parts: the Biot-Savart sum of at(), the refresh of
// shed(), and the decay model, Sarpkaya's onset (demise) time T_c*(eps*), its weak-turbulence
// branch solved by Newton's method (see worldc/wind/vortex_wake.hpp for the equations and their
// sources).
#include <worldc/wind/vortex_wake.hpp>

#include <cmath>
#include <limits>

namespace worldc {
namespace wind {

double sarpkaya_onset_time(double eps_star) {
  if (!(eps_star >= 0.0)) return std::numeric_limits<double>::quiet_NaN();  // NaN too
  if (eps_star == 0.0) return std::numeric_limits<double>::infinity();
  if (eps_star >= sarpkaya_threshold)  // eps* T^(4/3) = 0.7475; +inf gives 0
    return std::pow(sarpkaya_strong_constant / eps_star, 0.75);
  // eps* = T^(1/4) exp(-a T) on the branch T >= 1 / (4 a) where it falls: the root of
  //     g(T) = a T - ln(T) / 4 + ln(eps*) = 0,
  // g increasing (g' = a - 1 / (4 T) > 0) and convex (g'' = 1 / (4 T^2)) there.  From
  // T = 2.25, where g <= 0 for eps* <= 0.2535 (g = 1.3723 + ln eps*), Newton's first
  // step lands right of the root, and the steps after it decrease to the root
  // monotonically (convexity): quadratic convergence, a dozen steps at most from
  // eps* = 1e-300 (T ~ 990), four or five near the threshold.
  const double a = sarpkaya_weak_rate;
  const double log_eps = std::log(eps_star);
  double t = 2.25;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double g = a * t - 0.25 * std::log(t) + log_eps;
    const double step = g / (a - 0.25 / t);
    const double next = t - step;
    if (!(next > 0.25 / a)) return t;  // cannot happen from the right of the root; a guard
    if (iteration > 0 && !(step > 4.0 * std::numeric_limits<double>::epsilon() * next))
      return next;  // the decreasing sequence has stopped: at the root to rounding
    t = next;
  }
  return t;
}

double wake_onset_time(WakeDecay decay, double spacing, double circulation,
                       double eddy_dissipation) {
  const double eps_star = normalized_dissipation(eddy_dissipation, spacing, circulation);
  if (eps_star != eps_star) return eps_star;  // invalid arguments: NaN
  if (decay != sarpkaya || circulation == 0.0) return std::numeric_limits<double>::infinity();
  return sarpkaya_onset_time(eps_star);
}

namespace {

/// a x b, written out: MatrixBase::cross() is defined in <Eigen/Geometry>, which the header does
/// not include (worldc/types.hpp includes <Eigen/Core> only).
Vec3 wake_cross(const Vec3& a, const Vec3& b) {
  return Vec3(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

/// r / |r|, 0 for r = 0.
Vec3 wake_unit(const Vec3& r) {
  const double n = r.norm();
  return n > 0.0 ? Vec3(r * (1.0 / n)) : Vec3(0.0 * r);
}

/// vortex_core_factor(profile, r_c, h2) with the constants of set().
double wake_core_factor(const VortexWakeCore& core, double h2) {
  if (core.profile == lamb_oseen) {
    const double q = core.scale * h2;
    if (q > 40.0) return core.scale * (1.0 / q);
    return core.scale * one_minus_exp_over(q);
  }
  return 1.0 / (h2 + core.rc2);
}

}  // namespace

Vec3 vortex_wake_sum(const Vec3& point, const VortexWakeState* state, std::size_t count,
                     const Vec3* tail, const VortexWakeCore& core) {
  Vec3 total = Vec3::Zero();
  for (int side = 0; side < 2; ++side) {
    Vec3 sum = Vec3::Zero();
    Vec3 r1 = point - state[0].position[side];
    Vec3 e1 = wake_unit(r1);
    {  // the tail, from infinity along tail[side] to the oldest node
      const Vec3 c = wake_cross(tail[side], r1);
      sum += (state[0].circulation * wake_core_factor(core, c.squaredNorm()) *
              (1.0 - tail[side].dot(e1))) * c;
    }
    for (std::size_t k = 0; k < count; ++k) {  // segment k -> k + 1 (k + 1 = count: live)
      const Vec3 r2 = point - state[k + 1].position[side];
      const Vec3 e2 = wake_unit(r2);
      const double inverse_length2 = state[k].inverse_length2[side];
      if (inverse_length2 > 0.0) {
        const Vec3 c = wake_cross(r1, r2);
        const double h2 = c.squaredNorm() * inverse_length2;
        sum += (state[k].segment_circulation * wake_core_factor(core, h2) * (r1 - r2).dot(e1 - e2) *
                inverse_length2) * c;
      }
      r1 = r2;
      e1 = e2;
    }
    if (side == 0)
      total += sum;
    else
      total -= sum;
  }
  return total * (1.0 / (4.0 * pi));
}

bool vortex_wake_refresh(const VortexWakeNode* nodes, std::size_t capacity, std::size_t head,
                         std::size_t count, double now, double spacing, const Vec3* live,
                         double live_circulation, VortexWakeState* state, Vec3* tail) {
  for (std::size_t i = 0; i < count; ++i) {
    const VortexWakeNode& n = nodes[(head + i) % capacity];
    const double age = now - n.time;
    const double w0 = vortex_descent_velocity(n.circulation, spacing);
    const double age_star = age * std::fabs(w0) / spacing;
    double descent = w0 * age, f = 1.0;
    if (age_star > n.onset) {  // past the onset (never without decay)
      f = wake_normalized_decay(age_star, n.onset);
      descent = (w0 < 0.0 ? -spacing : spacing) * wake_normalized_descent(age_star, n.onset);
    }
    VortexWakeState& s = state[i];
    s.position[0] = n.core[0] + descent * n.down;
    s.position[1] = n.core[1] + descent * n.down;
    s.circulation = n.circulation * f;
  }
  bool calm = live_circulation == 0.0;
  for (std::size_t i = 0; i < count; ++i) calm = calm && state[i].circulation == 0.0;
  VortexWakeState& end = state[count];
  end.position[0] = live[0];
  end.position[1] = live[1];
  end.circulation = live_circulation;
  end.segment_circulation = 0.0;
  end.inverse_length2[0] = end.inverse_length2[1] = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    VortexWakeState& s = state[k];
    s.segment_circulation = 0.5 * (s.circulation + state[k + 1].circulation);
    for (int side = 0; side < 2; ++side) {
      const double l2 = (state[k + 1].position[side] - s.position[side]).squaredNorm();
      s.inverse_length2[side] = l2 > 0.0 ? 1.0 / l2 : 0.0;
    }
  }
  for (int side = 0; side < 2; ++side) {
    if (count >= 2 && state[0].inverse_length2[side] > 0.0)
      tail[side] = (state[1].position[side] - state[0].position[side]) *
                   std::sqrt(state[0].inverse_length2[side]);
    else
      tail[side] = nodes[head % capacity].forward;
  }
  return calm;
}

}  // namespace wind
}  // namespace worldc
