/**
 * \file worldc/aero/lifting_line.hpp
 * \brief The numerical lifting line (Phillips and Snyder, "Modern adaptation
 *   of Prandtl's classic lifting-line theory", J. Aircraft 37(4), 2000),
 *   linearized, with a constant LU-factorized influence matrix, and the
 *   AMEIF delta wrench of an inhomogeneous flow.
 *
 * Frame: all geometry, velocities and loads are in the axes of one aero
 * frame A (planform.hpp: x forward, y right, z down, right-handed); the
 * origin O_A of A is the moment reference point.  Units: m, s, rad, kg/m^3,
 * N, N m; circulations in m^2/s.
 *
 * Horseshoe vortices.  Strip j (planform.hpp) carries a horseshoe of
 * circulation Gamma_j: a semi-infinite leg from infinity to the node P_j,
 * the bound segment P_j -> P_{j+1} and a leg from P_{j+1} to infinity, the
 * legs along the unit trailing direction u (default -x of A, "fixed wake").
 * The velocity a unit horseshoe induces at a point P (horseshoe_velocity),
 * with r1 = P - P_j, r2 = P - P_{j+1}:
 *
 *     4 pi W = u x r2 / (|r2| (|r2| - u.r2))
 *            + (|r1| + |r2|) (r1 x r2) / (|r1| |r2| (|r1| |r2| + r1.r2))
 *            - u x r1 / (|r1| (|r1| - u.r1)).
 *
 * With the strips of a wing listed left to right and u = -x, a positive
 * Gamma gives lift toward +n (up, -z) and downwash (+z) between the legs.
 * Guard: a point that lies on a vortex line gets 0 (never NaN or inf) from
 * that line.  "On the line" means, for the bound segment, that the angle
 * P_j P P_{j+1} is within 1.4e-6 rad of pi, (|r1||r2| + r1.r2) <=
 * vortex_line_guard |r1||r2|, and for a leg from node Q that the angle
 * between P - Q and u is below 1.4e-6 rad, (|r| - u.r) <= vortex_line_guard
 * |r|, with vortex_line_guard = 1e-12 (sqrt(2e-12) = 1.4e-6); both include P
 * at a node.  This is what makes the bound segment of strip i contribute 0
 * at its own control point, as in Phillips and Snyder.  Both differences
 * are computed without cancellation (through |r1 x r2|^2 and |u x r|^2 when
 * they are small), so the guard acts only within about 1.4e-6 |r| of a line.
 *
 * Local flow at control point i: v_i, the velocity of the air relative to
 * the strip [m/s, A axes] (forward flight: v ~ (-V, 0, 0)), with a_i, n_i
 * the strip's aft and normal directions:
 *
 *     V_i     = sqrt((v_i.a_i)^2 + (v_i.n_i)^2)      speed in the section plane
 *     alpha_i = atan2(v_i.n_i, v_i.a_i) + twist_i     geometric angle of attack
 *     w_i     = sum_j W_ij Gamma_j                     induced velocity [m/s]
 *
 * W_ij = horseshoe_velocity(control point i, horseshoe j).  Lifting
 * condition, linear (Cl = a0 (alpha_eff - alpha_L0), lift per unit length
 * rho V Gamma = 1/2 rho V^2 c Cl, alpha_eff = alpha + n.w / V):
 *
 *     Gamma_i = 1/2 c_i a0_i (V_i (alpha_i - alpha_L0,i) + n_i.w_i),
 *
 * i.e. M Gamma = rhs with
 *
 *     M_ij  = delta_ij - 1/2 c_i a0_i n_i.W_ij,
 *     rhs_i = 1/2 c_i a0_i V_i (alpha_i - alpha_L0,i).
 *
 * W depends on the geometry and u only, M also on the lift slopes: M is
 * built and LU-factorized (partial pivoting) at construction, by realign()
 * and reshape(), and by set_lift() when a lift slope changes; each solve is
 * two triangular solves and one product W Gamma.  The zero-lift angles and
 * the incidences (in twist_i) enter rhs only.
 *
 * Reported angle: alpha_effective_i = alpha_i + n_i.w_i / V_i (the angle the
 * linear section sees, so that Gamma_i = 1/2 c_i a0_i V_i (alpha_effective_i
 * - alpha_L0,i) holds exactly); alpha_effective_i = alpha_i where V_i = 0.
 * The induced angle is alpha_effective - alpha.
 *
 * Loads: the 3-D vortex lifting law at each control point, with
 * dl_i = P_{i+1} - P_i and r_i the control point,
 *
 *     dF_i = rho Gamma_i (v_i + w_i) x dl_i,      F = sum dF_i,
 *     M_O  = sum r_i x dF_i,
 *
 * a Wrench reduced at O_A in A axes.  It includes the induced drag (from
 * w x dl) and no profile drag.
 *
 * Inhomogeneous flow (step).  The caller gives the wind wind_i (velocity of
 * the air relative to the Earth frame, A axes) at every control point, and
 * the twist of A relative to the Earth frame reduced at O_A in A axes,
 * {Omega, V_O}.  The control point moves at velocity_i = V_O + Omega x r_i.
 *
 *     full flow:     v_i = wind_i - velocity_i
 *     average flow:  v_i = wbar - velocity_i,   wbar = sum S_i wind_i / sum S_i
 *
 * (wbar is mean_wind(), strip-area weighted).  Both are solved with the same
 * factorization, and delta() = full().wrench - average().wrench is the
 * correction that an aerodynamic database fed with wbar and the same
 * rigid-body motion needs for the inhomogeneity; a uniform wind gives
 * delta() = 0 up to rounding.
 *
 * Influence.  fixed_wake keeps u = -x.  aligned_wake realigns the legs in
 * every step, before solving, to the mean air velocity of the average flow:
 * u = sum_i v_i / |sum_i v_i| (unweighted mean over the strips), or -x if
 * that sum is zero or not finite; this rebuilds W and M and refactorizes
 * (about 0.07 ms per step for 40 strips and 0.7 ms for 120 on one x86-64
 * core, against 0.005 and 0.025 ms with fixed_wake).
 *
 * Limits: linear section lift (no stall), no profile drag, steady (no wake
 * history: each step is a quasi-steady solution), straight trailing legs.
 * The linearization shows at finite angles: with fixed_wake the induced
 * velocity is normal to x rather than to v, which lowers the lift by about
 * alpha_i sin(alpha) (0.2 % at AR 6 and 5 deg); with aligned_wake the
 * lifting condition takes n.w along the untilted normal, which raises it by
 * about (1 - cos alpha) (a0 / pi AR) / (1 + a0 / pi AR) (0.1 %).  A wind
 * feature narrower than about two strips is not resolved (planform.hpp,
 * default_stations).  Lifting-line theory over-predicts the lift slope of
 * low-aspect-ratio wings compared with lifting-surface methods.
 *
 * Memory: the constructor allocates everything (5 n^2 doubles for n strips:
 * W, M and its LU factors); solve and step allocate nothing.  realign (so
 * also step with aligned_wake), reshape and set_lift with another lift
 * slope refactorize in place and allocate nothing up to about 380 strips;
 * beyond, Eigen's blocked LU needs a matrix-product workspace of about
 * n^2 bytes, which it takes from the stack below EIGEN_STACK_ALLOCATION_LIMIT
 * (128 KB) and from the heap above (measured: 0 allocations at 380 strips,
 * 4 at 400).  No static mutable state, no virtual functions.  Copyable.
 **********************************************************************/

#ifndef WORLDC_AERO_LIFTING_LINE_HPP
#define WORLDC_AERO_LIFTING_LINE_HPP

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <worldc/aero/coefficients.hpp>
#include <worldc/aero/planform.hpp>
#include <worldc/screw.hpp>
#include <worldc/types.hpp>

namespace worldc {
namespace aero {

/// How the trailing legs are aligned (see the file comment).
enum Influence {
  fixed_wake,   ///< u = -x of A, matrix built once
  aligned_wake  ///< u along the mean air velocity, rebuilt in every step
};

/// The guard of horseshoe_velocity (see the file comment), dimensionless.
const double vortex_line_guard = 1e-12;

/**
 * The velocity [m/s per m^2/s of circulation, i.e. 1/m] induced at point
 * [m] by a horseshoe vortex of unit circulation: leg from infinity to node_a,
 * bound segment node_a -> node_b, leg from node_b to infinity along the unit
 * vector trailing (all in the same axes; the equation and the guard are in
 * the file comment).  No heap.
 **********************************************************************/
Vec3 horseshoe_velocity(const Vec3& point, const Vec3& node_a, const Vec3& node_b,
                        const Vec3& trailing);

/// The solution for one flow, per strip i = 0 .. n-1 in strip order.
struct Loads {
  Eigen::VectorXd circulation;         ///< Gamma_i [m^2/s]
  Eigen::VectorXd alpha;               ///< alpha_i, geometric, twist included [rad]
  Eigen::VectorXd alpha_effective;     ///< alpha_i + n_i.w_i / V_i [rad]
  Eigen::VectorXd speed;               ///< V_i [m/s]
  Eigen::Matrix3Xd induced_velocity;   ///< w_i, column i, A axes [m/s]
  Wrench wrench;                       ///< {F, M_O}, at O_A, A axes [N, N m]

  /// Sizes every member for n strips (allocates unless already that size)
  /// and zeroes it.
  void resize(std::size_t n);
};

/// The numerical lifting line over one or more surfaces (see the file
/// comment).
class LiftingLine {
public:
  /**
   * Discretizes surfaces[0 .. surface_count-1] (make_strips, strips in
   * surface order), allocates all storage, builds W and M for u = -x and
   * factorizes M.  Precondition: is_valid(surfaces[k]) for every k (else the
   * strips and every result are NaN).  surface_count 0 gives an empty line
   * whose loads are zero.
   **********************************************************************/
  LiftingLine(const SurfaceSpec* surfaces, std::size_t surface_count, Influence influence);

  std::size_t size() const { return strips_.size(); }        ///< n, the number of strips
  const Strip& strip(std::size_t i) const { return strips_[i]; }  ///< strip i (i < n)
  Influence influence() const { return influence_; }
  const Vec3& trailing_direction() const { return trailing_; }   ///< u, unit, A axes
  double reference_area() const { return area_; }                ///< sum S_i [m^2]

  /**
   * Rebuilds W and M for the trailing direction d (A axes, any length;
   * u = d / |d|, or -x if |d| is zero or not finite) and refactorizes.  No
   * heap up to about 380 strips (file comment).  With fixed_wake the next
   * step does not undo it.
   **********************************************************************/
  void realign(const Vec3& trailing_direction);

  /**
   * Deforming geometry: replaces the sections of surface k (k < the
   * surface count of the constructor) by sections[0 .. m-1], m its section
   * count at construction, re-discretizes its strips (same stations,
   * spacing, lift slope, zero-lift angle and incidence: the last set_lift's
   * or the constructor's), then rebuilds W and M for the current trailing
   * direction and refactorizes.  No heap up to about 380
   * strips (as realign).  Sections that fail is_valid give NaN strips and
   * loads.
   **********************************************************************/
  void reshape(std::size_t k, const Section* sections);

  /**
   * The constants of surface k (k < the surface count of the constructor)
   * that are not geometry: its section lift slope a0 [1/rad], zero-lift
   * angle [rad] and incidence [rad] (SurfaceSpec), as if constructed with
   * them.  Rewrites its strips' lift slope, zero-lift angle and twist
   * (section_twist + incidence); if the lift slope changed, rebuilds M from
   * W (unchanged: the geometry is) and refactorizes it in place, bit for
   * bit as the constructor would.  No heap (with another lift slope: up to
   * about 380 strips, as realign).  The values are not checked.
   **********************************************************************/
  void set_lift(std::size_t k, double lift_slope, double zero_lift_angle, double incidence);

  /**
   * Solves one flow: air_velocity[i] = v_i at control point i [m/s, A axes]
   * (i < n), density rho [kg/m^3]; writes out (resized first: no heap if out
   * already has n strips, e.g. a Loads a previous solve of this line filled).
   * Uses the current trailing direction (no realignment).
   **********************************************************************/
  void solve(const Vec3* air_velocity, double density, Loads& out);

  /**
   * One step of the inhomogeneous flow (file comment): wind[i] at control
   * point i [m/s, A axes], motion = {Omega(A/Earth), V(O_A/Earth)} at O_A in
   * A axes [rad/s, m/s], density [kg/m^3].  Solves the full and the average
   * flow (after realigning if aligned_wake).  No heap (with aligned_wake:
   * up to about 380 strips, see realign).
   **********************************************************************/
  void step(const Vec3* wind, const Twist& motion, double density);

  const Loads& full() const { return full_; }        ///< the full flow of the last step
  const Loads& average() const { return average_; }  ///< the average flow of the last step
  /// full().wrench - average().wrench [N, N m, at O_A, A axes].
  Wrench delta() const { return full_.wrench - average_.wrench; }
  /// wbar of the last step [m/s, A axes]; zero before the first.
  const Vec3& mean_wind() const { return mean_wind_; }
  /// wbar - V(O_A/Earth) of the last step: the mean flow's air velocity at the
  /// element's origin [m/s, A axes]; zero before the first.
  const Vec3& mean_air_velocity() const { return mean_air_velocity_; }
  /// The air density of the last step [kg/m^3]; zero before the first.
  double density() const { return density_; }
  /// The coefficients (coefficients.hpp) of the full flow's wrench, for the
  /// mean flow's airspeed and direction at the origin.
  Coefficients full_coefficients(const Reference& reference) const {
    return coefficients(full_.wrench, mean_air_velocity_, density_, reference);
  }

private:
  void build_influence();  ///< W for the current trailing direction, then build_system
  void build_system();     ///< M from W and the strips, then its LU factors

  std::vector<Strip> strips_;
  std::vector<SurfaceSpec> surfaces_;  ///< as constructed, then set_lift; section pointers not kept
  std::vector<std::size_t> offsets_;   ///< index of the first strip of each surface
  Influence influence_;
  Vec3 trailing_;
  double area_;
  Eigen::MatrixXd influence_matrix_;  ///< W: row 3 i + c = component c of W_ij (3 n x n)
  Eigen::MatrixXd system_;            ///< M (n x n)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd rhs_;
  std::vector<Vec3> flow_;            ///< v_i of the flow being solved by step
  Loads full_;
  Loads average_;
  Vec3 mean_wind_;
  Vec3 mean_air_velocity_;
  double density_;
};

}  // namespace aero
}  // namespace worldc

#endif  // WORLDC_AERO_LIFTING_LINE_HPP
