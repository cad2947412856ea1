/**
 * \file worldc/aero/coefficients.hpp
 * \brief Force and moment coefficients of an aero element's wrench, in the
 *   conventions of flight mechanics.
 *
 * Axes A of the element: x forward, y right, z down.  V = (u, v, w) is the
 * velocity of the element's origin relative to the air (minus the air's
 * velocity relative to the element), |V| its airspeed:
 *
 *     alpha = atan2(w, u),   beta = asin(v / |V|),   q = rho |V|^2 / 2
 *     x_w = V / |V| = (cos a cos b, sin b, sin a cos b)     (wind axes)
 *     z_w = (-sin a, 0, cos a),   y_w = z_w x x_w
 *
 *     CL = -F . z_w / (q S)   lift, normal to V in the x-z plane
 *     CD = -F . x_w / (q S)   drag, against V (the lifting line's: induced)
 *     CY =  F . y_w / (q S)   side force
 *     Cl = M_x / (q S b),  Cm = M_y / (q S c),  Cn = M_z / (q S b)
 *
 * with the moments about the element's origin in its own axes, S, b and c the
 * reference area, span and chord.  All zero (and alpha, beta zero) when the
 * airspeed is zero.
 **********************************************************************/

#ifndef WORLDC_AERO_COEFFICIENTS_HPP
#define WORLDC_AERO_COEFFICIENTS_HPP

#include <worldc/screw.hpp>
#include <worldc/types.hpp>

namespace worldc {
namespace aero {

/// The coefficients of one wrench (file comment).
struct Coefficients {
  double lift;              ///< CL
  double drag;              ///< CD
  double side;              ///< CY
  double roll;              ///< Cl, about x, over the span
  double pitch;             ///< Cm, about y, over the chord
  double yaw;               ///< Cn, about z, over the span
  double alpha;             ///< angle of attack [rad]
  double beta;              ///< sideslip angle [rad]
  double dynamic_pressure;  ///< q [Pa]
};

/// The reference geometry of the coefficients: S [m^2], b [m], c [m], all > 0.
struct Reference {
  double area;
  double span;
  double chord;
};

/// A Reference from its area [m^2], span [m] and chord [m].
inline Reference reference(double area, double span, double chord) {
  Reference r = {area, span, chord};
  return r;
}

/// The coefficients of `wrench` (at the element's origin, in its axes) for the
/// air moving at `air_velocity` relative to the element (its axes) [m/s], of
/// `density` [kg/m^3].
Coefficients coefficients(const Wrench& wrench, const Vec3& air_velocity, double density, const Reference& reference);

}  // namespace aero
}  // namespace worldc

#endif  // WORLDC_AERO_COEFFICIENTS_HPP
