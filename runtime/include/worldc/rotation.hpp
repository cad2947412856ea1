/**
 * \file worldc/rotation.hpp
 * \brief Rotation matrices, aerospace 3-2-1 Euler angles and Hamilton
 *   quaternions, and the conversions between them.
 *
 * Convention (one for the whole runtime).  A rotation matrix R_parent_child
 * maps the coordinates of a vector in the child frame's axes to its
 * coordinates in the parent frame's axes:
 *
 *     v_parent = R_parent_child * v_child
 *
 * Its columns are the child's unit axes written in the parent's axes, its
 * rows the parent's axes written in the child's; R_child_parent is its
 * transpose.  Names read right to left: v_ned = R_ned_body * v_body,
 * R_a_c = R_a_b * R_b_c.
 *
 * Elementary rotations (active, right-handed, angle a):
 *
 *     Rx(a) = [1 0 0; 0 c -s; 0 s c]
 *     Ry(a) = [c 0 s; 0 1 0; -s 0 c]
 *     Rz(a) = [c -s 0; s c 0; 0 0 1]      with c = cos a, s = sin a.
 *
 * Aerospace 3-2-1 Euler angles (yaw psi, pitch theta, roll phi) turn the
 * parent's axes into the child's: yaw about the parent's z, then pitch about
 * the new y, then roll about the newest x (= the child's x):
 *
 *     R_parent_child = Rz(psi) * Ry(theta) * Rx(phi)
 *
 * With a NED parent and a body (x forward, y right, z down) child these are
 * the usual heading, pitch (nose up positive) and bank (right wing down
 * positive).  They are singular ("gimbal lock") at theta = +-pi/2, where only
 * psi - phi (theta = +pi/2) or psi + phi (theta = -pi/2) is defined.
 *
 * Quaternions are Hamilton's, scalar first, q = (w, x, y, z), and act
 * actively on vectors of the child frame:
 *
 *     v_parent = q (x) v_child (x) q*         ((x) the Hamilton product)
 *
 * so q = (cos(a/2), sin(a/2) u) is the rotation by angle a about the unit
 * axis u (right-handed), and the matrix of q (x) r is R(q) * R(r).  q and -q
 * are the same rotation.  This is the convention of Eigen's Quaterniond and
 * of Hamilton, not JPL/Shuster (scalar last, opposite product order).
 *
 * All angles in radians.  No function allocates, throws or keeps state.
 **********************************************************************/

#ifndef WORLDC_ROTATION_HPP
#define WORLDC_ROTATION_HPP

#include <worldc/types.hpp>

namespace worldc {

/**
 * R_parent_child = Rz(e.yaw) * Ry(e.pitch) * Rx(e.roll).  Explicitly, with
 * c* = cos, s* = sin of psi = yaw, theta = pitch, phi = roll:
 *
 *     [ cpsi cth   cpsi sth sphi - spsi cphi   cpsi sth cphi + spsi sphi ]
 *     [ spsi cth   spsi sth sphi + cpsi cphi   spsi sth cphi - cpsi sphi ]
 *     [ -sth       cth sphi                    cth cphi                  ]
 *
 * Any angle values are accepted (they are not reduced).
 **********************************************************************/
Mat3 rotation_from_euler321(const Euler321& e);

/**
 * The 3-2-1 angles of a rotation matrix R_parent_child (orthonormal, det +1),
 * the inverse of rotation_from_euler321:
 *
 *     roll  = atan2(R(2,1), R(2,2))
 *     pitch = atan2(-R(2,0), hypot(R(2,1), R(2,2)))        in [-pi/2, pi/2]
 *     yaw   = atan2(-M(0,1), M(1,1))  with M = R * Rx(roll)^T = Rz(yaw) Ry(pitch)
 *
 * yaw and roll are in (-pi, pi] (an atan2 result of -pi is returned as +pi).
 * Yaw is taken from M, i.e. after removing the computed roll, rather than
 * from atan2(R(1,0), R(0,0)): near gimbal lock the individual angles are
 * ill-conditioned (an error of ~1e-16 / cos(pitch)), but this way they stay
 * consistent with each other and rotation_from_euler321 of the result
 * reproduces R to a few 1e-16 at any pitch.
 *
 * Gimbal lock: when cos(pitch) = hypot(R(2,1), R(2,2)) <= 1e-15 (about 4.5
 * machine epsilons, i.e. |pitch -+ pi/2| <= 1e-15 rad), roll is set to 0 and
 * the whole rotation about z goes into yaw = atan2(-R(0,1), R(1,1)).  The
 * test is made on cos(pitch) and not on |R(2,0)| >= 1 - tiny because
 * 1 - cos^2/2 rounds to 1 already for cos(pitch) < 1.5e-8: forcing roll = 0
 * there would misplace up to 1.5e-8 of the rotation, whereas below 1e-15 the
 * error of forcing roll = 0 is below the rounding of R itself.
 **********************************************************************/
Euler321 euler321_from_rotation(const Mat3& R_parent_child);

/**
 * The rotation matrix of a quaternion, v_parent = q (x) v_child (x) q*:
 *
 *     [ 1 - 2(y^2+z^2)   2(xy - wz)       2(xz + wy)     ]
 *     [ 2(xy + wz)       1 - 2(x^2+z^2)   2(yz - wx)     ]
 *     [ 2(xz - wy)       2(yz + wx)       1 - 2(x^2+y^2) ]
 *
 * q should be a unit quaternion.  The factor 2 is computed as 2 / |q|^2, so a
 * slightly non-unit q (within quaternion_unit_tolerance of status.hpp) still
 * gives an orthonormal matrix, that of q / |q|.  A zero q gives NaN entries.
 **********************************************************************/
Mat3 rotation_from_quaternion(const Quaternion& q);

// rotation_from_euler321 and rotation_from_quaternion written into their last argument, out of line:
// the form generated code uses, for the reason given in transform.hpp ("Parts of poses, in place").
void rotation_from_euler321(const Euler321& e, Mat3& R);
void rotation_from_quaternion(const Quaternion& q, Mat3& R);

/**
 * The unit quaternion of a rotation matrix R_parent_child (orthonormal,
 * det +1), by Shepperd's method: of 4w^2 = 1 + tr R, 4x^2 = 1 + 2R(0,0) - tr R,
 * 4y^2 = 1 + 2R(1,1) - tr R, 4z^2 = 1 + 2R(2,2) - tr R the largest is taken
 * by square root, the other three components follow from the off-diagonal
 * sums and differences divided by it (no cancellation, accurate for every
 * rotation).  The result has w >= 0 (of q and -q the one with w >= 0; for a
 * half-turn, w = 0, the sign is the one the largest component gives).
 **********************************************************************/
Quaternion quaternion_from_rotation(const Mat3& R);

/**
 * q = qz(yaw) (x) qy(pitch) (x) qx(roll), with qz(a) = (cos(a/2), 0, 0,
 * sin(a/2)) etc., so rotation_from_quaternion of the result equals
 * rotation_from_euler321(e).  With half angles c*, s* of psi, theta, phi:
 *
 *     w = cpsi cth cphi + spsi sth sphi     x = cpsi cth sphi - spsi sth cphi
 *     y = cpsi sth cphi + spsi cth sphi     z = spsi cth cphi - cpsi sth sphi
 *
 * The product is returned as it is (w may be negative); it is a unit
 * quaternion to rounding.
 **********************************************************************/
Quaternion quaternion_from_euler321(const Euler321& e);

/// euler321_from_rotation(rotation_from_quaternion(q)): same ranges, same
/// gimbal-lock rule.
Euler321 euler321_from_quaternion(const Quaternion& q);

/// |q| = sqrt(w^2 + x^2 + y^2 + z^2).
double quaternion_norm(const Quaternion& q);

/// q / |q|.  A zero quaternion gives NaN components (0 / 0), which
/// check_unit_quaternion (status.hpp) rejects.
Quaternion normalized(const Quaternion& q);

}  // namespace worldc

#endif  // WORLDC_ROTATION_HPP
