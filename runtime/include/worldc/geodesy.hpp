/**
 * \file worldc/geodesy.hpp
 * \brief WGS-84 geodetic <-> Earth-centred Earth-fixed (ECEF) coordinates and
 *   the local north-east-down (NED) frame.
 *
 * ECEF frame: origin at the Earth's centre of mass, z axis toward the north
 * pole (the IERS reference pole), x axis toward the intersection of the
 * equator and the Greenwich (IERS reference) meridian, y = z cross x (toward
 * 90 deg east); right-handed; metres.
 *
 * Geodetic coordinates on the WGS-84 ellipsoid (a = 6378137 m, f =
 * 1/298.257223563, both exact by definition, NIMA TR8350.2): latitude phi
 * is the angle between the equatorial plane and the ellipsoid normal through
 * the point (positive north), longitude lambda the angle from the Greenwich
 * meridian about +z (positive east), height h the signed distance along
 * that normal from the ellipsoid (positive outside).  Radians and metres.
 *
 *     N(phi) = a / sqrt(1 - e2 sin^2 phi)          (prime-vertical radius)
 *     X = (N + h) cos phi cos lambda
 *     Y = (N + h) cos phi sin lambda
 *     Z = (N (1 - e2) + h) sin phi
 *
 * Local NED frame at (phi, lambda): x north, y east, z down (along the
 * inward ellipsoid normal), all tangent to / normal to the ellipsoid at the
 * point; right-handed.  Its orientation relative to ECEF is R_ecef_ned
 * (rotation.hpp convention: v_ecef = R_ecef_ned * v_ned).
 *
 * Accuracy (measured against GeographicLib 2.1 Geocentric, see
 * tests/runtime/test_geodesy.cpp): forward within 3 nm and reverse within
 * 6 nm (latitude and longitude errors times a + |h|, height error) for
 * heights from -10 km to 1000 km and for any point within 8000 km of the
 * centre, poles and equator included.  The one place where the latitude is
 * ill-conditioned is near the cusp of the evolute (z ~ 0, hypot(x, y) ~ a e2
 * ~ 42.7 km, deep inside the Earth), where it varies like a root of the
 * distance to the cusp; the height and the position re-projected from the
 * result stay within nanometres there too.
 **********************************************************************/

#ifndef WORLDC_GEODESY_HPP
#define WORLDC_GEODESY_HPP

#include <worldc/types.hpp>

namespace worldc {

/// The WGS-84 ellipsoid.  Written from literals only so that each constant
/// is a C++98 arithmetic constant expression (static initialisation, no
/// initialisation order issue); internal linkage, one copy per unit.
namespace wgs84 {
/// Equatorial radius (semi-major axis) a [m], exact.
const double a = 6378137.0;
/// Flattening f = (a - b) / a, exact by definition.
const double f = 1.0 / 298.257223563;
/// Polar radius (semi-minor axis) b = a (1 - f) [m].
const double b = 6378137.0 * (1.0 - 1.0 / 298.257223563);
/// First eccentricity squared e2 = f (2 - f) = (a^2 - b^2) / a^2.
const double e2 = (1.0 / 298.257223563) * (2.0 - 1.0 / 298.257223563);
/// Second eccentricity squared ep2 = e2 / (1 - e2) = (a^2 - b^2) / b^2.
const double ep2 = (1.0 / 298.257223563) * (2.0 - 1.0 / 298.257223563) /
                   ((1.0 - 1.0 / 298.257223563) * (1.0 - 1.0 / 298.257223563));
}  // namespace wgs84

/**
 * ECEF position [m] of a geodetic point (closed form above).  Any height is
 * accepted; the latitude should be in [-pi/2, pi/2] (validated by
 * check_latitude in status.hpp), the longitude may be any angle.
 **********************************************************************/
Vec3 ecef_from_geodetic(const Geodetic& g);

/**
 * Geodetic coordinates of an ECEF position [m], exact (closed form, no
 * iteration): the method of H. Vermeille, "Direct transformation from
 * geocentric coordinates to geodetic coordinates", J. Geodesy 76 (2002)
 * 451-454, with the fixes of C. F. F. Karney, "Geodesics on an ellipsoid of
 * revolution" (2011, arXiv:1102.1215, appendix B) as used by GeographicLib's
 * Geocentric: the cubic is solved without division by r, with the sign of
 * the square root that avoids cancellation, with the trigonometric root
 * inside the evolute (near the centre), the quantities u + v and k
 * rearranged to avoid cancellation, and the equatorial plane inside the
 * evolute handled by its limit.  Independently implemented.
 *
 * Returns the point of the ellipsoid nearest to p_ecef, i.e. the solution
 * with the smallest |h|.  Ranges and special values:
 *   - latitude in [-pi/2, pi/2]; on the equatorial plane within a e2 ~ 42.7
 *     km of the centre (two nearest points) the northern one is returned;
 *     the centre itself gives latitude pi/2, height -b;
 *   - longitude = atan2(y, x) in (-pi, pi]; on the polar axis (x = y = 0,
 *     where it is undefined) longitude = 0;
 *   - beyond 2 a / DBL_EPSILON (~5.7e22 m) the Earth is a point: latitude =
 *     atan2(z, hypot(x, y)), height = |p_ecef|.
 * NaN components give NaN results; no other input does.
 **********************************************************************/
Geodetic geodetic_from_ecef(const Vec3& p_ecef);

/**
 * R_ecef_ned at geodetic latitude phi and longitude lambda [rad]: columns
 * are the north, east and down unit vectors written in ECEF (equivalently,
 * the rows of R_ned_ecef = R_ecef_ned^T):
 *
 *     north = (-sin phi cos lambda, -sin phi sin lambda,  cos phi)
 *     east  = (-sin lambda,          cos lambda,          0      )
 *     down  = (-cos phi cos lambda, -cos phi sin lambda, -sin phi)
 *
 * v_ecef = R_ecef_ned * v_ned.  Independent of height.  At the poles north
 * and east are those of the meridian lambda (e.g. north = -x_ecef at the
 * north pole for lambda = 0).
 **********************************************************************/
Mat3 rotation_ecef_from_ned(double latitude, double longitude);

// ecef_from_geodetic and rotation_ecef_from_ned written into their last argument, out of line: the form
// generated code uses, for the reason given in transform.hpp ("Parts of poses, in place").
void ecef_from_geodetic(const Geodetic& g, Vec3& p_ecef);
void rotation_ecef_from_ned(double latitude, double longitude, Mat3& R_ecef_ned);

/// Both ecef_from_geodetic(g) and rotation_ecef_from_ned(g.latitude, g.longitude), bit for bit, from
/// one sine and cosine of each angle: the pose of a NED frame carried by a geodetic position.
void ned_frame_at(const Geodetic& g, Vec3& p_ecef, Mat3& R_ecef_ned);

/// Meridian radius of curvature [m]: M = a (1 - e2) / (1 - e2 sin^2 phi)^(3/2).
double meridian_radius(double latitude);

/// Prime-vertical radius of curvature [m]: N = a / sqrt(1 - e2 sin^2 phi).
double prime_vertical_radius(double latitude);

}  // namespace worldc

#endif  // WORLDC_GEODESY_HPP
