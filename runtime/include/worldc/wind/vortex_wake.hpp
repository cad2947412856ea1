/**
 * \file worldc/wind/vortex_wake.hpp
 * \brief The trailing vortex pair of a tanker, shed along the path it flew:
 *   two filaments of straight vortex segments between stored nodes, with the
 *   viscous core of VortexPair (Hallock-Burnham or Lamb-Oseen), descending by
 *   mutual induction and decaying with age (none, or Sarpkaya's model).
 *
 * Frames (right-handed, metres).
 *   - The FIELD's frame F: fixed in the air mass (the .world file moves it
 *     with the mean wind, so nodes fixed in F are convected by the air).
 *     Its axes are the user's; nothing here assumes z down in F.  shed()
 *     and at() take and give F coordinates.
 *   - The SHEDDING frame S at each step: origin at the centre of the wake
 *     (midway between the two cores), x forward along the flight path, y
 *     spanwise to the right, z down, the lift along -z: VortexPair's local
 *     convention.  shed() takes its pose in F: R_field_shed (a rotation,
 *     v_F = R_field_shed v_S) and p_field_shed (S's origin in F).
 *   The cores are c_L = p + R (0, -b0/2, 0) (left) and c_R = p + R (0, b0/2, 0)
 *   (right).  Each filament is oriented along the flight (from older to
 *   newer points); the left one carries +G, the right one -G (right-hand
 *   rule about that orientation).  A straight, steady path thus gives, far
 *   behind the tanker, VortexPair's field: downwash between the cores for
 *   G > 0.
 *
 * History.  The first shed() after clear() stores node 0 at its time t_0;
 * then a node is stored at the first shed() whose time reaches t_0 + k D,
 * k = 1, 2, ... (D = node_interval; a time less than 1e-6 D before that
 * counts as reaching it), whatever the world's step: the schedule does not
 * drift.  A node records its shed time t_i, the circulation G0_i shed then,
 * both core positions, and the shedding frame's z axis (its descent
 * direction d_i) and x axis (its flight direction), all in F.  Nodes keep
 * only every D; the world may step at any rate (up to ~1 kHz) in between.
 * The ring buffer holds Nodes nodes (the template parameter; the compiler
 * computes it from a declared wake duration and D); when it is full, a new
 * node drops the oldest.  A shed() at the time of the previous one replaces
 * the live position and circulation (and the newest node, if it was stored
 * at that time); an earlier time is refused.
 *
 * Each filament is, from old to new:
 *   - a SEMI-INFINITE straight filament ending at the oldest node: it lies
 *     behind that node on the line of the oldest segment (from the oldest
 *     node to the next, at their current positions); while one node is
 *     stored, or if that segment has zero length, on the line of the oldest
 *     node's flight direction (at the first step: along the shedding
 *     frame's -x axis, behind the tanker).  It carries the oldest node's
 *     (decayed) circulation.  So the wake never ends in the air: a short
 *     history is VortexPair behind its oldest node.  A fading tail is not
 *     modelled (not needed: the history is declared longer than the part of
 *     the wake that matters);
 *   - straight segments between consecutive nodes;
 *   - the LIVE segment from the newest node to the cores' current position
 *     (the last shed()), so that the wake always starts at the wingtips.
 * A segment's circulation is the mean of its two ends' G_i = G0_i f(age_i)
 * (age_i = now - t_i, now the time of the last shed(); the live end has age
 * 0 and the circulation of the last shed()).
 *
 * Descent.  Node i's cores move along d_i by the distance the pair's mutual
 * induction carries them, w = G_i(age) / (2 pi b0), integrated exactly over
 * the age (closed form, wake_descent_distance(); w0 age without decay).
 * G < 0 (lift along +z) makes the pair rise.  Not modelled: ground effect
 * (the world has no ground: no image vortices), stratification, vortex
 * transport other than the air's (the frame) and this descent, the pair's
 * own spreading and rebound, and the self-induced motion of curved parts.
 *
 * Velocity at P: the sum over every segment and both tails.  A segment from
 * A to B with circulation G, r1 = P - A, r2 = P - B, r0 = B - A:
 *
 *     v = (G / 4 pi) (r1 x r2) / |r1 x r2|^2 (r0 . (r1 / |r1| - r2 / |r2|))
 *
 * (Biot-Savart), the field of the potential line vortex, 1 / h at the
 * perpendicular distance h = |r1 x r2| / |r0| from its line.  Regularized
 * by the core profile: that 1/h factor is replaced by 2 pi v_t(h) / G, with
 * v_t the profile's tangential velocity (vortex_pair.hpp), i.e.
 *
 *     v = (G / 4 pi) k(h^2) (r0 . (r1 / |r1| - r2 / |r2|)) (r1 x r2) / |r0|^2,
 *     k = 1 / (h^2 + r_c^2)                          (Hallock-Burnham)
 *     k = (beta / r_c^2) (1 - exp(-q)) / q, q = beta h^2 / r_c^2   (Lamb-Oseen)
 *
 * (k = vortex_core_factor(): v_t(h) = (G / 2 pi) h k(h^2)), so that an
 * infinite line gives exactly vortex_tangential_velocity().  The semi-
 * infinite tail ending at B with unit direction u is the limit A -> B -
 * inf u: v = (G / 4 pi) k(h^2) (1 - u . r2 / |r2|) (u x r2), h = |u x r2|.
 * At the starting plane of a semi-infinite filament (u . r2 = 0) that is
 * half the infinite line's.  Singular points: none.  On a segment's line or
 * its extension (h = 0, a node included) the segment contributes zero (r1 x
 * r2 = 0, k finite); a segment of zero length contributes zero.
 *
 * Accuracy.  A straight path is represented exactly.  On a curved path a
 * chord of length l = V D (airspeed V) departs from an arc of radius R by
 * its sagitta l^2 / (8 R): 4.4 cm for 200 m/s, D = 0.25 s and a 30-degree
 * bank turn (R = 7.1 km), against a core radius of metres.  A closed ring of
 * n chords gives at its centre tan(pi/n) / (pi/n) times G / (2R), 1 + (pi/n)^2
 * / 3 + O(n^-4) (tests/wind/test_vortex_wake.cpp checks the order).  A
 * segment's circulation varies along the wake but is constant along the
 * segment; its vorticity is therefore not exactly solenoidal at the nodes
 * where the decay changes it (a model, not a solution of the vorticity
 * equation).
 *
 * DECAY MODELS (Gamma / Gamma0 = f against the age t of a node; b0 the
 * spacing, w0 = G0 / (2 pi b0) the initial descent speed, eps the eddy
 * dissipation rate [m^2/s^3]):
 *
 *     T* = t |w0| / b0,    eps* = (eps b0)^(1/3) / |w0|.
 *
 *   no_decay:  f = 1.
 *   sarpkaya:  T. Sarpkaya, "New model for vortex decay in the atmosphere",
 *     J. Aircraft 37(1), 2000.  The pair keeps its circulation until
 *     the onset (demise) time T_c*, when the Crow instability has linked
 *     the vortices, and decays exponentially after it:
 *
 *       f = 1                                 T* <= T_c*
 *       f = exp(-0.185 (T* - T_c*))           T* >  T_c*
 *
 *     T_c*(eps*): Sarpkaya's fit, on Crow and Bate's lifespan of trailing
 *     vortices in turbulence (S. C. Crow and E. R. Bate, J. Aircraft 13(7),
 *     1976) for weak turbulence:
 *
 *       eps* T_c*^(4/3) = 0.7475,             eps* >= 0.2535
 *       eps* = T_c*^(1/4) exp(-0.70 T_c*),    eps* <= 0.2535 (the root T_c* >= 2.25)
 *
 *     (eps* = 0: T_c* = infinity, no decay.)  The two branches meet at
 *     eps* = 0.2535: T_c* = 2.250220 and 2.250211 (4e-6 apart: the
 *     constants' rounding).
 *     The descent distance is b0 times the integral of f over T*:
 *     sign(G0) b0 (T_c* + (1 - exp(-0.185 (T* - T_c*))) / 0.185) after the
 *     onset, w0 t before it.
 *
 *     VERIFICATION.  Neither Sarpkaya (2000) nor Proctor, Hamilton and Han
 *     (AIAA 2000-0757) was among the stored copies searched for this model.
 *     The onset law above is corroborated: its three constants agree with
 *     an independent public implementation of "Sarpkaya's fit" of Crow and
 *     Bate, and the two branches, with their exponents 4/3 and 1/4, meet at
 *     eps* = 0.2535 to 4e-6 (they would not with other exponents).  The decay rate
 *     0.185 after the onset is recalled, NOT read from the paper: check it
 *     (sarpkaya_decay_rate) against Sarpkaya (2000) before offering the
 *     model in a .world file.  Proctor, Hamilton and Han's two-phase model
 *     is not implemented.
 *
 * Parameters are those of set() and apply to the whole history (a change
 * recomputes the stored nodes' onset, decay and descent; their shed core
 * positions stay).
 *
 * Memory and cost.  sizeof(VortexWake<N>) = 200 N + 288 bytes (x86-64): per
 * node 120 bytes of history (shed time, G0, onset time, two cores, two
 * directions) and 80 of the state shed() computes for at() (descended
 * cores, circulations, inverse squared segment lengths); 24.3 kB for 30 s at
 * D = 0.25 s (N = 120).  shed(): O(N), up to two exp() per node past its
 * onset, and the onset law (a few Newton steps) once per stored node.
 * at(): O(N), 2 (N + 1) segments and 2 tails, each a cross product, a
 * square root and two divisions (Lamb-Oseen: and an exp() within 5.64 r_c
 * of the segment's line); docs/vortex-wake.md gives the measured times.
 * The sum of at(), the refresh of shed() and the onset law are out of line
 * (runtime/src/wind_vortex_wake.cpp: a world that holds a wake does not
 * compile them again); no heap, no static mutable state, no virtual function.
 **********************************************************************/

#ifndef WORLDC_WIND_VORTEX_WAKE_HPP
#define WORLDC_WIND_VORTEX_WAKE_HPP

#include <cmath>
#include <cstddef>
#include <limits>

#include <worldc/status.hpp>
#include <worldc/types.hpp>
#include <worldc/wind/vortex_pair.hpp>

namespace worldc {
namespace wind {

/// How a node's circulation decays with its age (see the file comment).
enum WakeDecay {
  no_decay,  ///< f = 1
  sarpkaya   ///< Sarpkaya (2000): constant to the onset T_c*(eps*), exponential after it
};

/// Sarpkaya's onset law: eps* T_c*^(4/3) = this, for eps* >= sarpkaya_threshold.
const double sarpkaya_strong_constant = 0.7475;
/// The eps* at which the onset law changes branch.
const double sarpkaya_threshold = 0.2535;
/// Crow and Bate's weak-turbulence lifespan: eps* = T_c*^(1/4) exp(-this T_c*).
const double sarpkaya_weak_rate = 0.70;
/// The normalized decay rate after the onset: f = exp(-this (T* - T_c*)).
/// UNVERIFIED (recalled; see the file comment).
const double sarpkaya_decay_rate = 0.185;

/// A shed() less than this many node intervals before a node's due time
/// stores it (the world's accumulated time may fall short by rounding).
const double wake_schedule_tolerance = 1e-6;

/**
 * The normalized eddy-dissipation rate eps* = (eps b0)^(1/3) / |w0|, w0 =
 * G0 / (2 pi b0), for eps = eddy_dissipation >= 0 [m^2/s^3], b0 = spacing
 * > 0 [m], G0 = circulation [m^2/s].  +infinity for G0 = 0 < eps, 0 for eps
 * = 0; NaN for invalid arguments.
 **********************************************************************/
inline double normalized_dissipation(double eddy_dissipation, double spacing, double circulation) {
  if (!(is_finite(eddy_dissipation) && is_finite(spacing) && is_finite(circulation) &&
        eddy_dissipation >= 0.0 && spacing > 0.0))
    return std::numeric_limits<double>::quiet_NaN();
  if (eddy_dissipation == 0.0) return 0.0;
  const double w0 = std::fabs(vortex_descent_velocity(circulation, spacing));
  if (w0 == 0.0) return std::numeric_limits<double>::infinity();
  return std::pow(eddy_dissipation * spacing, 1.0 / 3.0) / w0;
}

/// Sarpkaya's onset time T_c* (normalized, b0 / |w0| units) for eps* >= 0
/// (the law in the file comment; the weak branch solved by Newton's method
/// to double precision): +infinity for eps* = 0, NaN for eps* < 0 or NaN.
double sarpkaya_onset_time(double normalized_dissipation);

/// The onset time T_c* of the decay model (normalized): +infinity for
/// no_decay, or for sarpkaya with eps = 0 or G0 = 0; NaN for invalid
/// arguments (those of normalized_dissipation()).
double wake_onset_time(WakeDecay decay, double spacing, double circulation,
                       double eddy_dissipation);

/// f(T*) = Gamma / Gamma0 at the normalized age T* >= 0, onset T_c* (the
/// sarpkaya law; 1 for T_c* = infinity, i.e. no decay).
inline double wake_normalized_decay(double age_star, double onset_star) {
  if (age_star <= onset_star) return 1.0;
  return std::exp(-sarpkaya_decay_rate * (age_star - onset_star));
}

/// The integral of f from 0 to T* (normalized descent, in b0 units): T* up
/// to the onset, T_c* + (1 - exp(-k (T* - T_c*))) / k after it (k =
/// sarpkaya_decay_rate), computed without cancellation.
inline double wake_normalized_descent(double age_star, double onset_star) {
  if (age_star <= onset_star) return age_star;
  const double x = age_star - onset_star;
  return onset_star + x * one_minus_exp_over(sarpkaya_decay_rate * x);
}

/**
 * Gamma / Gamma0 of a node of the given decay model at the age t >= 0 [s],
 * spacing b0 > 0 [m], initial circulation G0 [m^2/s], eddy dissipation eps
 * >= 0 [m^2/s^3].  1 for G0 = 0; NaN for invalid or negative arguments.
 **********************************************************************/
inline double wake_decay_factor(WakeDecay decay, double age, double spacing, double circulation,
                                double eddy_dissipation) {
  const double onset = wake_onset_time(decay, spacing, circulation, eddy_dissipation);
  if (!(is_finite(age) && age >= 0.0) || onset != onset)
    return std::numeric_limits<double>::quiet_NaN();
  const double w0 = std::fabs(vortex_descent_velocity(circulation, spacing));
  return wake_normalized_decay(age * w0 / spacing, onset);
}

/**
 * The distance [m] a node's cores have descended along its descent
 * direction at the age t >= 0 [s]: the integral of G0 f / (2 pi b0) over
 * the age, exactly (G0 t / (2 pi b0) without decay; negative for G0 < 0).
 * Arguments as wake_decay_factor().
 **********************************************************************/
inline double wake_descent_distance(WakeDecay decay, double age, double spacing,
                                    double circulation, double eddy_dissipation) {
  const double onset = wake_onset_time(decay, spacing, circulation, eddy_dissipation);
  if (!(is_finite(age) && age >= 0.0) || onset != onset)
    return std::numeric_limits<double>::quiet_NaN();
  const double w0 = vortex_descent_velocity(circulation, spacing);
  const double age_star = age * std::fabs(w0) / spacing;
  if (age_star <= onset) return w0 * age;
  return (w0 < 0.0 ? -spacing : spacing) * wake_normalized_descent(age_star, onset);
}

/**
 * k(r^2) = 2 pi v_t(r) / (G r) [1/m^2] of the core profile at r^2 = r2 >= 0
 * from the axis, core radius r_c > 0 [m]: 1 / (r^2 + r_c^2) (Hallock-
 * Burnham), (beta / r_c^2) (1 - exp(-q)) / q with q = beta r^2 / r_c^2
 * (Lamb-Oseen), so that vortex_tangential_velocity(profile, G, r_c, r) =
 * (G / 2 pi) r k(r^2).  Finite at r = 0 (solid-body rotation).
 **********************************************************************/
inline double vortex_core_factor(VortexProfile profile, double core_radius, double r2) {
  const double rc2 = core_radius * core_radius;
  if (profile == lamb_oseen) {
    const double q = lamb_oseen_beta * r2 / rc2;
    // Beyond q = 40, exp(-q) < 2^-57: 1 - exp(-q) rounds to 1, the same result without exp().
    if (q > 40.0) return (lamb_oseen_beta / rc2) * (1.0 / q);
    return (lamb_oseen_beta / rc2) * one_minus_exp_over(q);
  }
  return 1.0 / (r2 + rc2);
}

/// A node of a VortexWake's history: 120 bytes.
struct VortexWakeNode {
  double time;         ///< t_i [s]
  double circulation;  ///< G0_i [m^2/s]
  double onset;        ///< T_c* of G0_i and set()'s parameters (normalized)
  Vec3 core[2];        ///< left, right core at t_i [m, field]
  Vec3 down;           ///< descent direction, the shedding frame's z [field]
  Vec3 forward;        ///< flight direction, the shedding frame's x [field]
};

/// A point of a VortexWake's filaments now, from its refresh: 80 bytes.
struct VortexWakeState {
  Vec3 position[2];            ///< left, right core [m, field]
  double circulation;          ///< G0 f(age) (live: the last shed()'s G) [m^2/s]
  double segment_circulation;  ///< of the segment to the next point [m^2/s]
  double inverse_length2[2];   ///< 1 / |segment|^2, 0 for a zero length [1/m^2]
};

/// The constants of a VortexWake's sum (its profile and core), for the functions below.
struct VortexWakeCore {
  VortexProfile profile;
  double rc2;    ///< r_c^2 [m^2]
  double scale;  ///< beta / r_c^2 [1/m^2]
};

/// VortexWake::at()'s sum over both filaments, out of line (runtime/src/wind_vortex_wake.cpp):
/// `state` holds count + 1 points (the live end last), `tail` the tails' unit directions.
Vec3 vortex_wake_sum(const Vec3& point, const VortexWakeState* state, std::size_t count,
                     const Vec3* tail, const VortexWakeCore& core);

/// VortexWake's refresh, out of line: every node's circulation and descended cores at `now`, the
/// segments' lengths and circulations, the tails' directions; nodes[(head + i) % capacity] is
/// node i. Returns whether every circulation is zero (a calm wake).
bool vortex_wake_refresh(const VortexWakeNode* nodes, std::size_t capacity, std::size_t head,
                         std::size_t count, double now, double spacing, const Vec3* live,
                         double live_circulation, VortexWakeState* state, Vec3* tail);

/// The wake of a tanker along its path (see the file comment); Nodes >= 1
/// is the capacity of its history.
template <std::size_t Nodes>
class VortexWake {
  // The typedef trick for a compile-time assertion in C++98.
  typedef char nodes_must_be_positive[Nodes >= 1 ? 1 : -1];

public:
  /// The profile of both cores and the decay model; an empty history (at()
  /// = 0), b0 = 1 m, r_c = 0.1 m, D = 0.25 s, eps = 0 until set().
  explicit VortexWake(VortexProfile profile = hallock_burnham, WakeDecay decay = no_decay)
      : profile_(profile), decay_(decay), spacing_(1.0), core_radius_(0.1), node_interval_(0.25),
        eddy_dissipation_(0.0), valid_(true) {
    core_constants();
    clear();
  }

  /**
   * spacing: b0 > 0 [m] between the cores (vortex_spacing(span));
   * core_radius: r_c > 0 [m]; node_interval: D > 0 [s], the time between
   * stored nodes; eddy_dissipation: eps >= 0 [m^2/s^3] (used by sarpkaya).
   * False, and at() = NaN and shed() refused until a valid set(), for a
   * non-finite value or one outside those ranges.  The same values again
   * cost nothing; new ones apply to the whole history.  A new D restarts
   * the node schedule at the newest node.
   **********************************************************************/
  bool set(double spacing, double core_radius, double node_interval, double eddy_dissipation) {
    const bool ok = is_finite(spacing) && is_finite(core_radius) && is_finite(node_interval) &&
                    is_finite(eddy_dissipation) && spacing > 0.0 && core_radius > 0.0 &&
                    node_interval > 0.0 && eddy_dissipation >= 0.0;
    if (!ok) {
      valid_ = false;
      return false;
    }
    if (valid_ && spacing == spacing_ && core_radius == core_radius_ &&
        node_interval == node_interval_ && eddy_dissipation == eddy_dissipation_)
      return true;
    const bool new_interval = node_interval != node_interval_;
    spacing_ = spacing;
    core_radius_ = core_radius;
    node_interval_ = node_interval;
    eddy_dissipation_ = eddy_dissipation;
    valid_ = true;
    core_constants();
    if (count_ > 0) {
      if (new_interval) {
        anchor_ = node(count_ - 1).time;
        anchor_steps_ = 0.0;
      }
      for (std::size_t i = 0; i < count_; ++i) node(i).onset = onset(node(i).circulation);
      refresh();
    }
    return true;
  }

  /// Empties the history (World::reset): at() = 0 until the next shed(),
  /// which may have any time.
  void clear() {
    head_ = 0;
    count_ = 0;
    now_ = 0.0;
    anchor_ = 0.0;
    anchor_steps_ = 0.0;
    calm_ = true;
  }

  /**
   * One step of the world at `time` [s]: the pose (R_field_shed, a
   * rotation, and p_field_shed [m]) of the shedding frame in the field's
   * frame and the circulation G [m^2/s] shed now (initial_circulation()).
   * Stores a node when one is due (see the file comment), then computes
   * every node's decay and descent at this time.  False, and nothing
   * changes, for a non-finite value, a time before the previous one, or
   * invalid parameters.
   **********************************************************************/
  bool shed(double time, const Mat3& R_field_shed, const Vec3& p_field_shed, double circulation) {
    if (!valid_ || !is_finite(time) || !is_finite(circulation) || !finite(p_field_shed) ||
        !finite(R_field_shed.col(0)) || !finite(R_field_shed.col(1)) || !finite(R_field_shed.col(2)))
      return false;
    if (count_ > 0 && time < now_) return false;
    const Vec3 half_span = (0.5 * spacing_) * R_field_shed.col(1);
    live_[0] = p_field_shed - half_span;
    live_[1] = p_field_shed + half_span;
    live_circulation_ = circulation;
    if (count_ > 0 && time == now_) {
      if (node(count_ - 1).time == time) record(count_ - 1, time, R_field_shed, circulation);
    } else if (count_ == 0) {
      anchor_ = time;
      anchor_steps_ = 0.0;
      store(time, R_field_shed, circulation);
    } else if (time >= anchor_ + (anchor_steps_ + 1.0) * node_interval_ -
                           wake_schedule_tolerance * node_interval_) {
      // The next due time after this one: the schedule is t_0 + k D, whatever the step.
      anchor_steps_ = std::floor((time - anchor_) / node_interval_ + wake_schedule_tolerance);
      if (anchor_steps_ < 1.0) anchor_steps_ = 1.0;
      store(time, R_field_shed, circulation);
    }
    now_ = time;
    refresh();
    return true;
  }

  /// The wind [m/s, field's axes] at a point [m, field's coordinates]: the
  /// sum over both filaments (see the file comment).  0 with no history;
  /// NaN after an invalid set() or for a non-finite point.
  Vec3 at(const Vec3& point) const {
    if (!valid_) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    // No history, or no circulation anywhere (a wake switched off by its mass): no sum over segments.
    if (count_ == 0 || calm_) return 0.0 * point;
    const VortexWakeCore core = {profile_, core_rc2_, core_scale_};
    return vortex_wake_sum(point, state_, count_, tail_, core);
  }

  /// Stored nodes, 0 to Nodes.
  std::size_t nodes() const { return count_; }
  /// The capacity Nodes.
  std::size_t capacity() const { return Nodes; }
  /// The time of the last accepted shed() [s] (0 with no history).
  double time() const { return now_; }
  /// Node i's shed time [s]; i = 0 is the oldest, nodes() - 1 the newest.
  /// NaN for i >= nodes() (so are the other node accessors).
  double node_time(std::size_t i) const { return i < count_ ? node(i).time : nan(); }
  /// Node i's age, time() - node_time(i) [s].
  double node_age(std::size_t i) const { return i < count_ ? now_ - node(i).time : nan(); }
  /// The circulation G0 shed with node i [m^2/s].
  double node_initial_circulation(std::size_t i) const {
    return i < count_ ? node(i).circulation : nan();
  }
  /// Node i's circulation now, G0 f(age) [m^2/s].
  double node_circulation(std::size_t i) const {
    return i < count_ ? state_[i].circulation : nan();
  }
  /// Node i's left (y = -b0/2) core now, descended [m, field's coordinates].
  Vec3 node_left(std::size_t i) const { return i < count_ ? state_[i].position[0] : nan3(); }
  /// Node i's right (y = +b0/2) core now [m, field's coordinates].
  Vec3 node_right(std::size_t i) const { return i < count_ ? state_[i].position[1] : nan3(); }
  /// Node i's descent direction (its shedding frame's z axis) [field's axes].
  Vec3 node_descent_direction(std::size_t i) const { return i < count_ ? node(i).down : nan3(); }
  /// The cores' current (live) positions, from the last shed() [m].
  Vec3 live_left() const { return count_ > 0 ? live_[0] : nan3(); }
  Vec3 live_right() const { return count_ > 0 ? live_[1] : nan3(); }
  /// The unit direction of the left (0) or right (1) tail, from infinity
  /// toward the oldest node [field's axes].
  Vec3 tail_direction(int side) const { return count_ > 0 ? tail_[side != 0] : nan3(); }

  VortexProfile profile() const { return profile_; }
  WakeDecay decay() const { return decay_; }
  double spacing() const { return spacing_; }                    ///< b0 [m]
  double core_radius() const { return core_radius_; }            ///< r_c [m]
  double node_interval() const { return node_interval_; }        ///< D [s]
  double eddy_dissipation() const { return eddy_dissipation_; }  ///< eps [m^2/s^3]
  bool valid() const { return valid_; }                          ///< the last set() was valid

private:
  typedef VortexWakeNode Node;
  typedef VortexWakeState State;

  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  static Vec3 nan3() { return Vec3::Constant(nan()); }
  static bool finite(const Vec3& v) { return is_finite(v(0)) && is_finite(v(1)) && is_finite(v(2)); }

  Node& node(std::size_t i) { return nodes_[(head_ + i) % Nodes]; }
  const Node& node(std::size_t i) const { return nodes_[(head_ + i) % Nodes]; }

  void core_constants() {
    core_rc2_ = core_radius_ * core_radius_;
    core_scale_ = lamb_oseen_beta / core_rc2_;
  }
  double onset(double circulation) const {
    return wake_onset_time(decay_, spacing_, circulation, eddy_dissipation_);
  }

  void record(std::size_t i, double time, const Mat3& R, double circulation) {
    Node& n = node(i);
    n.time = time;
    n.circulation = circulation;
    n.onset = onset(circulation);
    n.core[0] = live_[0];
    n.core[1] = live_[1];
    n.down = R.col(2);
    n.forward = R.col(0);
  }
  void store(double time, const Mat3& R, double circulation) {
    if (count_ == Nodes)
      head_ = (head_ + 1) % Nodes;  // drop the oldest
    else
      ++count_;
    record(count_ - 1, time, R, circulation);
  }

  /// Every node's circulation and descended cores at now_, the segments' lengths and
  /// circulations, the tails' directions (out of line: vortex_wake_refresh).
  void refresh() {
    calm_ = vortex_wake_refresh(nodes_, Nodes, head_, count_, now_, spacing_, live_, live_circulation_,
                                state_, tail_);
  }

  VortexProfile profile_;
  WakeDecay decay_;
  double spacing_;           ///< b0 [m]
  double core_radius_;       ///< r_c [m]
  double node_interval_;     ///< D [s]
  double eddy_dissipation_;  ///< eps [m^2/s^3]
  double core_rc2_;          ///< r_c^2 [m^2]
  double core_scale_;        ///< beta / r_c^2 [1/m^2]
  bool valid_;

  Node nodes_[Nodes];        ///< ring buffer: node(i) = nodes_[(head_ + i) % Nodes]
  std::size_t head_;         ///< index of the oldest node
  std::size_t count_;        ///< stored nodes
  double now_;               ///< the last accepted shed()'s time [s]
  double anchor_;            ///< the node schedule's origin t_0 [s]
  double anchor_steps_;      ///< nodes due since anchor_ so far: the next is due at anchor_ + (this + 1) D
  Vec3 live_[2];             ///< the cores at now_ [m]
  double live_circulation_;  ///< G of the last shed() [m^2/s]
  State state_[Nodes + 1];   ///< oldest node first; state_[count_] is the live end
  Vec3 tail_[2];             ///< unit directions of the tails [field]
  bool calm_;                ///< every circulation is zero: at() is zero without the sum
};

}  // namespace wind
}  // namespace worldc

#endif  // WORLDC_WIND_VORTEX_WAKE_HPP
