/**
 * \file worldc/coordinates.hpp
 * \brief Spherical and cylindrical coordinates <-> Cartesian coordinates in
 *   the axes (x, y, z) of one and the same frame.
 *
 * The frame's axes are whatever frame the values belong to; these functions
 * only change the parametrisation, never the frame.  Lengths in metres,
 * angles in radians.
 *
 * Spherical, aerospace form (range r >= 0, azimuth az, elevation el):
 *
 *     x = r cos(el) cos(az),   y = r cos(el) sin(az),   z = r sin(el)
 *
 * Azimuth is measured in the xy-plane from +x toward +y (a right-handed
 * rotation about +z); elevation from the xy-plane toward +z.  So in a NED
 * or body (z down) frame a positive azimuth turns toward +y (east, right)
 * and a positive elevation points DOWN; in an ENU frame it points up.  This
 * is neither the physics/ISO form (polar angle from +z) nor the mathematics
 * form (the letters swapped).
 *
 * Spherical polar, physics/ISO 80000-2 form (range r >= 0, polar angle
 * theta from +z in [0, pi], azimuth az as above):
 *
 *     x = r sin(theta) cos(az),   y = r sin(theta) sin(az),   z = r cos(theta)
 *
 * so theta = pi/2 - el for the same point and azimuth.
 *
 * Cylindrical (radius rho >= 0 from the z axis, azimuth az as above, z):
 *
 *     x = rho cos(az),   y = rho sin(az),   z = z
 *
 * Singular points: the inverse functions return azimuth = 0 on the z axis
 * (x = y = 0) and, for spherical, elevation = 0 (spherical polar: polar
 * angle = 0) at the origin.
 **********************************************************************/

#ifndef WORLDC_COORDINATES_HPP
#define WORLDC_COORDINATES_HPP

#include <worldc/types.hpp>

namespace worldc {

/// (x, y, z) = r (cos el cos az, cos el sin az, sin el) [m].  Any values are
/// accepted; a negative range gives the opposite point.
Vec3 cartesian_from_spherical(const Spherical& s);

/**
 * The spherical coordinates of v: range = |v| >= 0, azimuth = atan2(y, x)
 * in (-pi, pi], elevation = atan2(z, hypot(x, y)) in [-pi/2, pi/2].  On the
 * z axis azimuth = 0 (and elevation = +-pi/2); at the origin range =
 * azimuth = elevation = 0.
 **********************************************************************/
Spherical spherical_from_cartesian(const Vec3& v);

/// (x, y, z) = r (sin theta cos az, sin theta sin az, cos theta) [m].  Any
/// values are accepted; a negative range gives the opposite point.
Vec3 cartesian_from_spherical_polar(const SphericalPolar& s);

/**
 * The spherical polar coordinates of v: range = |v| >= 0, polar angle =
 * atan2(hypot(x, y), z) in [0, pi], azimuth = atan2(y, x) in (-pi, pi].  On
 * the z axis azimuth = 0 (and polar angle = 0 or pi); at the origin range =
 * polar angle = azimuth = 0.
 **********************************************************************/
SphericalPolar spherical_polar_from_cartesian(const Vec3& v);

/// (x, y, z) = (rho cos az, rho sin az, z) [m].
Vec3 cartesian_from_cylindrical(const Cylindrical& c);

// The same conversions (and to_vec3) written into their last argument, out of line: the form generated
// code uses, for the reason given in transform.hpp ("Parts of poses, in place").
void to_vec3(const Cartesian& c, Vec3& v);
void cartesian_from_spherical(const Spherical& s, Vec3& v);
void cartesian_from_spherical_polar(const SphericalPolar& s, Vec3& v);
void cartesian_from_cylindrical(const Cylindrical& c, Vec3& v);

/// The cylindrical coordinates of v: radius = hypot(x, y) >= 0, azimuth =
/// atan2(y, x) in (-pi, pi], z = z.  On the z axis azimuth = 0.
Cylindrical cylindrical_from_cartesian(const Vec3& v);

}  // namespace worldc

#endif  // WORLDC_COORDINATES_HPP
