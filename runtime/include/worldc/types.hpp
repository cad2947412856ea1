/**
 * \file worldc/types.hpp
 * \brief Plain value types shared by the worldc runtime and generated code.
 *
 * Every coordinate struct is a POD without constructors, so that C++98
 * aggregate initialisation works in generated code:
 *
 *     worldc::Geodetic g = {0.7853981633974483, 0.0, 1000.0};
 *
 * Units: lengths in metres, angles in radians, everywhere.  The structs only
 * carry numbers; the conventions that give them meaning are stated next to
 * the functions that interpret them (coordinates.hpp, geodesy.hpp,
 * rotation.hpp).
 *
 * Linear algebra uses Eigen 3.4 fixed-size 3-vectors and 3x3 matrices of
 * doubles only.  Neither is a "fixed-size vectorizable" type (24 and 72 bytes
 * are not multiples of 16), so they need no alignment macros or aligned
 * allocators, may be members of any struct and may be passed by value,
 * although the runtime passes them by const reference.
 **********************************************************************/

#ifndef WORLDC_TYPES_HPP
#define WORLDC_TYPES_HPP

#include <Eigen/Core>

namespace worldc {

/// A column 3-vector [m, or whatever the context states].
typedef Eigen::Matrix<double, 3, 1> Vec3;
/// A 3x3 matrix, usually a rotation R_to_from (see rotation.hpp).
typedef Eigen::Matrix<double, 3, 3> Mat3;

/// pi to double precision (C++98 has no standard M_PI).
const double pi = 3.141592653589793238462643383279502884;

/// Cartesian coordinates (x, y, z) [m] in the axes of a frame stated by the
/// user of the struct.
struct Cartesian {
  double x;  ///< [m]
  double y;  ///< [m]
  double z;  ///< [m]
};

/// Spherical coordinates, aerospace form (see coordinates.hpp):
/// x = r cos(el) cos(az), y = r cos(el) sin(az), z = r sin(el).
struct Spherical {
  double range;      ///< r >= 0 [m]
  double azimuth;    ///< az, in the xy-plane from +x toward +y [rad]
  double elevation;  ///< el, from the xy-plane toward +z [rad]
};

/// Spherical coordinates, physics (ISO 80000-2) form (see coordinates.hpp):
/// x = r sin(theta) cos(az), y = r sin(theta) sin(az), z = r cos(theta).
struct SphericalPolar {
  double range;        ///< r >= 0 [m]
  double polar_angle;  ///< theta, from +z, [0, pi] [rad]
  double azimuth;      ///< az, in the xy-plane from +x toward +y [rad]
};

/// Cylindrical coordinates (see coordinates.hpp):
/// x = rho cos(az), y = rho sin(az), z = z.
struct Cylindrical {
  double radius;   ///< rho >= 0, distance from the z axis [m]
  double azimuth;  ///< az, in the xy-plane from +x toward +y [rad]
  double z;        ///< [m]
};

/// Geodetic coordinates on the WGS-84 ellipsoid (see geodesy.hpp).
struct Geodetic {
  double latitude;   ///< geodetic latitude, [-pi/2, pi/2], positive north [rad]
  double longitude;  ///< longitude, positive east of Greenwich [rad]
  double height;     ///< height above the WGS-84 ellipsoid, along the normal [m]
};

/// The rates of a point's geodetic coordinates (Geodetic): the velocity of the
/// point relative to the Earth-centred, Earth-fixed frame, written as the time
/// derivatives of its latitude, longitude and height.
struct GeodeticRates {
  double latitude_rate;   ///< d(latitude)/dt, positive northward [rad/s]
  double longitude_rate;  ///< d(longitude)/dt, positive eastward [rad/s]
  double height_rate;     ///< d(height)/dt, positive up [m/s]
};

/// Aerospace 3-2-1 Euler angles from a parent frame to a child frame (see
/// rotation.hpp): R_parent_child = Rz(yaw) * Ry(pitch) * Rx(roll).
struct Euler321 {
  double yaw;    ///< psi, about the parent's z axis [rad]
  double pitch;  ///< theta, about the intermediate y axis [rad]
  double roll;   ///< phi, about the child's x axis [rad]
};

/// Hamilton quaternion, scalar first: q = w + x i + y j + z k with
/// i^2 = j^2 = k^2 = ijk = -1 (see rotation.hpp for the rotation it stands
/// for).  Not JPL/Shuster: the scalar is first and the product is Hamilton's.
struct Quaternion {
  double w;  ///< scalar part
  double x;  ///< i component
  double y;  ///< j component
  double z;  ///< k component
};

/// Cartesian -> Vec3: (x, y, z).
inline Vec3 to_vec3(const Cartesian& c) { return Vec3(c.x, c.y, c.z); }

/// Vec3 -> Cartesian: {v(0), v(1), v(2)}.
inline Cartesian to_cartesian(const Vec3& v) {
  Cartesian c = {v(0), v(1), v(2)};
  return c;
}

}  // namespace worldc

#endif  // WORLDC_TYPES_HPP
