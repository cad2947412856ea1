/**
 * \file worldc/transform.hpp
 * \brief The pose of a child frame relative to a parent frame (a rigid
 *   transform), its composition, inverse and the relative pose of two frames;
 *   the same compositions on a pose's two parts, rotation and position, in
 *   place, as generated code writes them.
 *
 * T_parent_child = (R, p):
 *   - R = R_parent_child, the orientation of the child's axes in the
 *     parent's (rotation.hpp convention: v_parent = R * v_child);
 *   - p = p_parent, the position of the child's origin relative to the
 *     parent's origin, in the parent's axes [m].
 *
 * A point with coordinates x_child in the child frame has coordinates
 *
 *     x_parent = R x_child + p           (T_parent_child.apply(x_child))
 *
 * in the parent frame.  Names read right to left: T_a_c = T_a_b * T_b_c.
 * Directions (velocities, forces) transform with R alone, not with apply.
 *
 * R is expected to be orthonormal (det +1); inverse() and relative() use
 * R^T as its inverse.  Only fixed-size Eigen members: no alignment
 * requirement, no allocation.  Transform is inline; the part functions are
 * out of line (see below).
 **********************************************************************/

#ifndef WORLDC_TRANSFORM_HPP
#define WORLDC_TRANSFORM_HPP

#include <worldc/types.hpp>

namespace worldc {

// ---- Parts of poses, in place -----------------------------------------------------------
//
// Generated code keeps a pose as its two parts, a rotation R (Mat3) and a position p (Vec3),
// and leaves out a part that is the identity or zero: a pure translation shares its parent's
// axes, a pure rotation its parent's origin. These functions write their last argument, which
// must not be one of the others (no aliasing). They are out of line (transform.cpp): a large world
// makes tens of thousands of them, which g++ -O2 compiles in seconds as calls and in many minutes
// inlined; the call costs about a tenth of the arithmetic.

/// R_a_c = R_a_b R_b_c: the rotation of T_a_c = T_a_b * T_b_c.
void compose_rotations(const Mat3& R_a_b, const Mat3& R_b_c, Mat3& R_a_c);

/// R_b_a = R_l_b^T R_l_a: the rotation of frame a relative to frame b, both
/// given relative to a common frame l.
void relative_rotation(const Mat3& R_l_b, const Mat3& R_l_a, Mat3& R_b_a);

/// v_a = R_a_b v_b: a vector given in b's axes, in a's (the position of
/// T_a_c = T_a_b * T_b_c when b's origin is a's).
void rotate(const Mat3& R_a_b, const Vec3& v_b, Vec3& v_a);

/// v_b = R_a_b^T v_a: a vector given in a's axes, in b's.
void rotate_back(const Mat3& R_a_b, const Vec3& v_a, Vec3& v_b);

/// p_a_c = p_a_b + R_a_b p_b_c [m]: the position of T_a_c = T_a_b * T_b_c.
void compose_positions(const Vec3& p_a_b, const Mat3& R_a_b, const Vec3& p_b_c, Vec3& p_a_c);

/// p_b_a = R_l_b^T (p_l_a - p_l_b) [m]: the origin of frame a relative to
/// frame b's, in b's axes, both given relative to a common frame l.
void relative_position(const Mat3& R_l_b, const Vec3& p_l_b, const Vec3& p_l_a, Vec3& p_b_a);

/// sum = a + b, difference = a - b, minus = -a: vectors in the same axes (these may alias).
void add_vectors(const Vec3& a, const Vec3& b, Vec3& sum);
void subtract_vectors(const Vec3& a, const Vec3& b, Vec3& difference);
void negate_vector(const Vec3& a, Vec3& minus);

// The same products returned, for the query functions of generated code (one per query: an inline
// Eigen product in each would cost g++ -O2 several milliseconds per query of a large world).
/// R_a_b v_b and R_a_b^T v_a.
Vec3 rotate(const Mat3& R_a_b, const Vec3& v_b);
Vec3 rotate_back(const Mat3& R_a_b, const Vec3& v_a);
/// R_a_b x_b + p_a_b: the coordinates in a of a point given by its coordinates x_b in b.
Vec3 transform_point(const Mat3& R_a_b, const Vec3& p_a_b, const Vec3& x_b);
/// p_a_b + x_b: the same when b's axes are a's.
Vec3 translate_point(const Vec3& p_a_b, const Vec3& x_b);

// ---- Whole poses ---------------------------------------------------------------------------

class Transform {
public:
  Mat3 R;  ///< R_parent_child (dimensionless, orthonormal)
  Vec3 p;  ///< child origin relative to the parent origin, parent axes [m]

  /// The identity: R = I, p = 0 (the child coincides with the parent).
  Transform() : R(Mat3::Identity()), p(Vec3::Zero()) {}

  /// T_parent_child from R_parent_child and the child's origin p_parent [m].
  Transform(const Mat3& R_parent_child, const Vec3& p_parent) : R(R_parent_child), p(p_parent) {}

  /// The identity, as a named constructor.
  static Transform identity() { return Transform(); }

  /**
   * Composition, T_a_c = T_a_b * T_b_c with *this = T_a_b, child = T_b_c:
   *
   *     R_a_c = R_a_b R_b_c,    p_a_c = p_a_b + R_a_b p_b_c
   *
   * so that (T_a_b * T_b_c).apply(x_c) = T_a_b.apply(T_b_c.apply(x_c)).
   **********************************************************************/
  Transform operator*(const Transform& child) const { return Transform(R * child.R, p + R * child.p); }

  /// T_b_a from *this = T_a_b: R_b_a = R_a_b^T, p_b_a = -R_a_b^T p_a_b.
  Transform inverse() const { return Transform(R.transpose(), -(R.transpose() * p)); }

  /// Coordinates in the parent of a point given in the child [m]: R x + p.
  Vec3 apply(const Vec3& point_in_child) const { return R * point_in_child + p; }
};

/**
 * The pose of frame a relative to frame b, given both relative to a common
 * frame l, without forming the inverse:
 *
 *     T_b_a = T_l_b^-1 * T_l_a:   R_b_a = R_l_b^T R_l_a,
 *                                 p_b_a = R_l_b^T (p_l_a - p_l_b)
 **********************************************************************/
inline Transform relative(const Transform& T_l_b, const Transform& T_l_a) {
  return Transform(T_l_b.R.transpose() * T_l_a.R, T_l_b.R.transpose() * (T_l_a.p - T_l_b.p));
}

}  // namespace worldc

#endif  // WORLDC_TRANSFORM_HPP
