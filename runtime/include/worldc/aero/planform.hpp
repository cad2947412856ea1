/**
 * \file worldc/aero/planform.hpp
 * \brief Lifting surfaces described by sections along their quarter-chord
 *   line, and their discretization into the strips (horseshoe vortices) of
 *   the numerical lifting line (lifting_line.hpp).
 *
 * Frame: every point and direction is in the axes of one "aero frame" A,
 * like body axes: x forward, y right, z down, right-handed; lengths in
 * metres, angles in radians.  The origin of A is the moment reference point
 * of the lifting line (it plays no role here).
 *
 * A surface is an ordered list of m >= 2 sections Q_0 .. Q_{m-1} from one
 * tip to the other (a wing: left tip to right tip, y increasing).  Between
 * consecutive sections the quarter-chord line is straight and chord and
 * twist are linear in the arc length s along that polyline, of total
 * length L:
 *
 *     s_0 = 0,  s_j = s_{j-1} + |Q_j - Q_{j-1}|,  L = s_{m-1} > 0.
 *
 * Stations: N >= 1 strips on N + 1 nodes at the arc lengths s = L t_k,
 * k = 0 .. N, on the polyline:
 *
 *     uniform:  t_k = k / N
 *     cosine:   t_k = (1 - cos(pi k / N)) / 2 = sin^2(pi k / (2 N))
 *
 * (cosine clusters the nodes toward both tips, where the circulation
 * varies fastest; Phillips and Snyder, J. Aircraft 37(4), 2000).  Strip i,
 * i = 0 .. N-1, spans the nodes P_i and P_{i+1}; its bound vortex is the
 * straight segment P_i -> P_{i+1} (a chord of the polyline where it spans a
 * kink).  Its control point lies on that segment at the parameter
 *
 *     t_c = (1 - cos(pi (i + 1/2) / N)) / 2 = sin^2(pi (i + 1/2) / (2 N)),
 *     control_point = P_i + (t_c - t_i) / (t_{i+1} - t_i) (P_{i+1} - P_i),
 *
 * the midpoint in theta (t = (1 - cos theta) / 2), as Phillips and Snyder
 * recommend; for uniform spacing the same formula with t_c = (i + 1/2) / N
 * gives the segment midpoint.  The convergence study behind the choice
 * (elliptic wing, AR 6, a0 = 2 pi, cosine spacing, N = 40): at the theta
 * midpoint the downwash is uniform to 5e-13 and e = 1.000007 at every N,
 * and the lift slope is within 0.02 % of its N -> infinity value; at the
 * segment midpoint the downwash varies by 160 % along the span, e = 1.03
 * and the lift slope is still 0.8 % from its limit (0.2 % at N = 160).
 * Chord and twist of the strip are interpolated from the sections at the
 * arc length L t_c; the surface's incidence (SurfaceSpec) is added to
 * that twist.
 *
 * Strip axes (unit vectors):
 *
 *     dl = P_{i+1} - P_i                 bound vortex [m]
 *     s  = dl / |dl|                     span direction
 *     a  = (-x - (-x . s) s) / |...|     aft: -x of A made orthogonal to s
 *     n  = a x s                         normal
 *
 * For a wing listed left to right (s = +y) a = -x and n = -z: n points up,
 * and a positive circulation gives lift along +n.  A fin listed from root
 * to tip upward (s = -z) has n = -y.  Precondition: no bound segment is
 * parallel to x (a is then undefined).
 *
 * Strip area: S = chord |dl|, the area of the strip in its own plane, as
 * Phillips and Snyder's dA = c dl (for a dihedral wing the true, not the
 * projected area; for a swept wing the chord is the section chord normal to
 * the quarter-chord line).  Sum S over the strips of a flat unswept wing is
 * its planform area up to the linear interpolation of the chord.
 *
 * Everything here is allocation-free and holds no static state.
 **********************************************************************/

#ifndef WORLDC_AERO_PLANFORM_HPP
#define WORLDC_AERO_PLANFORM_HPP

#include <cstddef>

#include <worldc/status.hpp>
#include <worldc/types.hpp>

namespace worldc {
namespace aero {

/// The spacing of the strip nodes along a surface (see the file comment).
enum Spacing {
  uniform,  ///< t_k = k / N
  cosine    ///< t_k = (1 - cos(pi k / N)) / 2
};

/// The default number of strips per surface, from the convergence study in
/// tests/aero/test_convergence.cpp (cosine spacing, alpha = 5 deg, AR 6: a
/// rolling elliptic wing, a rolling rectangular wing, a rectangular wing in
/// a tip vortex of core radius b/20 and one of b/50).  The largest change
/// of lift, rolling moment or induced drag from N to 2 N strips is 0.90 % at
/// N = 10, 0.12 % at N = 20 and 0.031 % at N = 40: 20 strips would meet a
/// 0.5 % criterion, 40 keep a margin of 16 for sharper flows at a cost of
/// about 5 us a step.  A wind feature narrower than about two strips (a
/// strip is about pi b / (2 N) wide at mid-span) is not resolved: a core of
/// radius b/50 centred 0.02 b below mid-left-wing still moves the rolling
/// moment by 1 % from 40 to 80 strips.  Raise the count for such flows.
const std::size_t default_stations = 40;

/**
 * One section of a lifting surface: a POD, so that generated code can hold
 * static const arrays of them with C++98 aggregate initialisation and no
 * dynamic initialisation:
 *
 *     static const worldc::aero::Section wing[] = {
 *         {{0.25, -5.0, 0.0}, 1.0, 0.0}, {{0.25, 5.0, 0.0}, 1.0, 0.0}};
 **********************************************************************/
struct Section {
  Cartesian quarter_chord;  ///< point of the quarter-chord line, in A [m]
  double chord;             ///< section chord c > 0 [m] (c >= 0 at the two tips)
  double twist;             ///< [rad], positive leading edge up (adds to the angle of attack)
};

/// A Section from its quarter-chord point [m], chord [m] and twist [rad]
/// (C++98 cannot assign a braced list).
inline Section section(double x, double y, double z, double chord, double twist) {
  Section s;
  s.quarter_chord.x = x;
  s.quarter_chord.y = y;
  s.quarter_chord.z = z;
  s.chord = chord;
  s.twist = twist;
  return s;
}

/// A lifting surface: its sections, its discretization, its linear
/// section lift curve Cl = lift_slope (alpha - zero_lift_angle) and its
/// incidence, the setting angle of the whole surface: a strip's twist is
/// that of the sections at its control point plus the incidence.  POD.
struct SurfaceSpec {
  const Section* sections;    ///< section_count sections, tip to tip (not owned)
  std::size_t section_count;  ///< m >= 2
  std::size_t stations;       ///< N >= 1 strips (default_stations)
  Spacing spacing;            ///< node spacing (cosine)
  double lift_slope;          ///< a0, section lift slope [1/rad] (2 pi for thin airfoil theory)
  double zero_lift_angle;     ///< alpha_L0, section zero-lift angle [rad] (< 0 for positive camber)
  double incidence;           ///< [rad], leading edge up, added to every section's twist (0)
};

/// One strip of a discretized surface (see the file comment).  All vectors
/// in A axes.
struct Strip {
  Vec3 node_a;             ///< P_i, start of the bound vortex [m]
  Vec3 node_b;             ///< P_{i+1}, end of the bound vortex [m]
  Vec3 control_point;      ///< on the bound segment, at the theta midpoint [m]
  Vec3 span;               ///< s = (P_{i+1} - P_i) / |P_{i+1} - P_i|
  Vec3 aft;                ///< a: -x made orthogonal to s, unit
  Vec3 normal;             ///< n = a x s, unit
  double chord;            ///< c at the control point [m]
  double twist;            ///< section_twist + the surface's incidence [rad]
  double section_twist;    ///< the sections' twist at the control point [rad]
  double lift_slope;       ///< a0 of the surface [1/rad]
  double zero_lift_angle;  ///< alpha_L0 of the surface [rad]
  double area;             ///< S = c |P_{i+1} - P_i| [m^2]
};

/**
 * True if spec can be discretized: sections non-null, section_count >= 2,
 * stations >= 1, every number finite (the incidence too), every chord > 0 (>= 0 at the two tips,
 * one of them > 0 when there are only two sections), L > 0, and no strip
 * whose bound segment is parallel to x (|s x x| <= 1e-9).
 **********************************************************************/
bool is_valid(const SurfaceSpec& spec);

/**
 * The sections of a deforming surface (`shape input`), checked as a whole
 * after each value was checked against its domain: true if is_valid for
 * these count sections with the surface's stations and spacing; else
 * records (shape_not_valid, element, "shape") in status and returns false.
 * Sections that pass their domains can still give no strips (two sections
 * at one point, a strip along x), and then NaN loads.
 **********************************************************************/
bool check_shape(const Section* sections, std::size_t count, std::size_t stations, Spacing spacing,
                 const char* element, Status& status);

/**
 * Writes the spec.stations strips of one surface to out[0 .. stations-1],
 * in node order (see the file comment).  If !is_valid(spec) the strips are
 * written with every number NaN (so that a solve gives NaN, not undefined
 * behaviour), except when spec.sections is null or section_count < 2, which
 * are still never read.  No heap.
 **********************************************************************/
void make_strips(const SurfaceSpec& spec, Strip* out);

}  // namespace aero
}  // namespace worldc

#endif  // WORLDC_AERO_PLANFORM_HPP
