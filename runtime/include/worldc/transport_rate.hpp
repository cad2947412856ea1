/**
 * \file worldc/transport_rate.hpp
 * \brief The transport rate: the angular velocity of the local NED frame of a
 *   point moving over the WGS-84 ellipsoid, relative to ECEF.
 *
 * NED frame (geodesy.hpp): origin at the moving point, x local north, y local
 * east, z down along the ellipsoid normal; right-handed.  R_ecef_ned has the
 * north, east and down unit vectors, written in ECEF, as its columns.
 **********************************************************************/

#ifndef WORLDC_TRANSPORT_RATE_HPP
#define WORLDC_TRANSPORT_RATE_HPP

#include <worldc/types.hpp>

namespace worldc {

/// Omega(NED/ECEF) expressed in NED axes [rad/s]: the angular velocity,
/// relative to ECEF, of the NED frame carried by a point at geodetic latitude
/// phi and height h moving with north and east velocity components v_n, v_e
/// relative to ECEF.  It is the omega of
///
///     d/dt R_ecef_ned = R_ecef_ned [omega]x,
///
/// positive by the right-hand rule about each NED axis.  With
/// phi' = v_n / (M + h) and lambda' = v_e / ((N + h) cos phi):
///
///     omega = ( lambda' cos phi, -phi', -lambda' sin phi )
///           = ( v_e / (N + h), -v_n / (M + h), -v_e tan(phi) / (N + h) )
///
/// with N the prime-vertical and M the meridian radius of curvature at phi
/// (geodesy.hpp).  A northbound point (v_n > 0) pitches NED nose-down, i.e.
/// omega_y < 0; an eastbound one rolls it about north, omega_x > 0.
///
/// The reference is ECEF, so the Earth's rotation is NOT included: relative
/// to an inertial (ECI) frame the NED angular velocity is
/// omega + R_ned_ecef (0, 0, omega_earth).  The vertical velocity does not
/// rotate the frame and is not a parameter.
///
/// Singularity: at the poles (|phi| -> pi/2) north and east are undefined and,
/// for v_e != 0, the third component grows as tan(phi) (the longitude rate is
/// unbounded).  No guard is applied: the result is finite but meaningless
/// within a fraction of a degree of a pole, where a wander-azimuth frame is
/// needed instead.
///
/// \param latitude geodetic latitude phi [rad], |phi| < pi/2
/// \param height   height h above the ellipsoid [m]
/// \param v_north  north component v_n of the velocity relative to ECEF [m/s]
/// \param v_east   east component v_e of the velocity relative to ECEF [m/s]
Vec3 transport_rate(double latitude, double height, double v_north, double v_east);

/// The velocity relative to ECEF, in NED axes [m/s], of a point at geodetic
/// latitude phi and height h whose geodetic coordinates change at `rates`:
///
///     v = ( (M + h) phi',  (N + h) cos(phi) lambda',  -h' )
///
/// (M, N as above; the inverse of the rates in transport_rate's comment).
///
/// \param latitude geodetic latitude phi [rad]
/// \param height   height h above the ellipsoid [m]
/// \param rates    phi' and lambda' [rad/s], h' [m/s]
Vec3 ned_velocity_from_geodetic_rates(double latitude, double height, const GeodeticRates& rates);
/// The same, written into v_ned (the in-place form that generated code stores in a member).
void ned_velocity_from_geodetic_rates(double latitude, double height, const GeodeticRates& rates, Vec3& v_ned);

}  // namespace worldc

#endif  // WORLDC_TRANSPORT_RATE_HPP
