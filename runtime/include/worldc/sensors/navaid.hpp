/**
 * \file worldc/sensors/navaid.hpp
 * \brief Radio navigation aids as geometry: VOR radial, DME and TACAN range and bearing (TACAN
 *   also air to air), ILS localizer and glide-slope deviations.
 *
 * A Station holds what the ground (or airborne) equipment is set to: its magnetic variation and,
 * for an ILS glide slope, its glide-path angle.  The positions are arguments, so one Station serves
 * a fixed beacon and a moving one (air-to-air TACAN: pass the other aircraft's position each step).
 *
 * VOR, TACAN bearing (radial).  Positions in ECEF [m] (geodesy.hpp).  The station's local NED
 * frame is the WGS-84 one at the station's geodetic latitude and longitude (the normal through
 * the antenna; its height does not matter).  With d = R_ned_ecef (p_point - p_station):
 *
 *     radial = wrap_[0, 2 pi)( atan2(d_east, d_north) - variation )
 *
 * the azimuth of the point from true north, clockwise seen from above (north 0, east pi/2), minus
 * the variation (east positive: magnetic north lies east of true north, so a magnetic bearing is
 * the true one minus an east variation), i.e. the magnetic bearing FROM the station TO the point:
 * the VOR radial the aircraft is on.  This is the angle that the antenna's rotating pattern
 * encodes: the azimuth of the vertical plane through the station's normal that contains the
 * point.  It is not the azimuth of the geodesic from the station to the point's foot point; the
 * two differ by the normal section's angle to the geodesic, about (e'^2 / 12) (s / N)^2 cos^2(phi)
 * sin(2 alpha) at the distance s, and by the skew of the normals, (e'^2 h / (2 N)) cos^2(phi)
 * sin(2 alpha) at the point's height h (e'^2 = 0.00674, N ~ 6.38e6 m; phi the station's latitude,
 * alpha the azimuth).  Up to s = 400 km and h = 15 km that is at most 2.2e-6 + 7.9e-6 = 1.0e-5 rad
 * (2 arc seconds); docs/sensor-navaid.md gives the derivation and the measured differences.  A
 * point on the station's normal (overhead: d_north = d_east = 0) gives atan2(0, 0) = 0, i.e.
 * radial = wrap(-variation); at a pole, north is that of the meridian of the longitude that
 * geodetic_from_ecef returns (0 on the axis).
 *
 * DME, TACAN range (slant_range): |p_point - p_station| [m], the straight line.
 *
 * ILS.  The point is given in the station frame: a level frame at the antenna (z down along the
 * local normal), x along the approach course in the landing direction, y to the right of it
 * (x, y, z right-handed); metres.  The localizer antenna sits beyond the stop end of the runway,
 * so an aircraft on approach has x < 0; the glide-slope antenna stands beside the touchdown zone,
 * and its frame is the same with its own origin (one Station per antenna, or one frame each).
 *
 *     localizer_deviation   = atan2(y, -x)                       right of course > 0, (-pi, pi]
 *     glide_slope_deviation = atan2(-z, hypot(x, y)) - angle     above the glide path > 0
 *
 * The localizer angle is the azimuth from the antenna's boresight (toward the approaching
 * aircraft), so it is 0 on the course line, +-pi/2 abeam the antenna, and near +-pi behind it
 * (the back course, x > 0, where the real sense reverses: not treated specially here).  The
 * glide-slope angle is the elevation above the antenna's horizontal plane, minus the glide angle.
 * On the antenna's vertical (x = y = 0, atan2 of zeros) the localizer gives 0 (for x = -0 too),
 * the glide slope +-pi/2 - angle straight above or below, -angle at the antenna itself.
 *
 * Not modelled: these are the geometric angles that the antenna patterns encode, nothing of the
 * radio: no difference in depth of modulation (DDM) nor its linear course width, no scalloping,
 * multipath or terrain masking, no coverage limits (range, cone of confusion above a VOR, the
 * localizer's +-35 deg sector), no signal timing (DME slant range is geometric: no transponder
 * delay, no propagation through the atmosphere, no Earth curvature of the ray), no station error
 * and no receiver noise (add them in the world).  The magnetic variation is a constant of the
 * station (a VOR is aligned once, so its variation is the one of its last survey, not of the WMM
 * today).
 *
 * Accuracy (tests/sensors/check_navaid.py, 600 random cases): the radial within 8.9e-16 rad of
 * numpy's exact NED azimuth (the bound is the rounding of the components, a few eps of the offset
 * over the horizontal distance) and within 7.7e-6 rad of GeographicLib's geodesic azimuth (the
 * difference above); the slant range within 5.8e-11 m, the ILS angles within 4.4e-16 rad of numpy.
 *
 * Allocation-free, no static state, no exceptions; the methods are const.
 **********************************************************************/

#ifndef WORLDC_SENSORS_NAVAID_HPP
#define WORLDC_SENSORS_NAVAID_HPP

#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// A navigation-aid station: its magnetic variation and glide-path angle (conventions above).
class Station {
 public:
  /// No magnetic variation, a glide angle of 3 deg.
  Station();

  /// Magnetic variation (declination) at the station [rad], east positive.
  void set_variation(double east);
  /// Glide path angle above the horizontal [rad].
  void set_glide_angle(double angle);

  /// The magnetic variation set [rad], east positive.
  double variation() const { return variation_; }
  /// The glide angle set [rad].
  double glide_angle() const { return glide_angle_; }

  /// True azimuth from the station to the point, [0, 2 pi) [rad]: the point's azimuth in the local
  /// NED of the station, north 0, east pi/2 (the radial without the variation).
  double azimuth(const Vec3& station_ecef, const Vec3& point_ecef) const;

  /// Magnetic bearing from the station to the point, [0, 2 pi) [rad]: the point's azimuth in the
  /// local NED of the station (WGS-84 geodetic at the station's position), minus the variation: a
  /// VOR radial, a TACAN bearing (the station may move: air-to-air TACAN).
  double radial(const Vec3& station_ecef, const Vec3& point_ecef) const;

  /// Distance from the station to the point [m]: DME, TACAN range.
  double slant_range(const Vec3& station_ecef, const Vec3& point_ecef) const;

  /// ILS localizer, `point` in the station frame [m] (x along the approach course, y right, z
  /// down): atan2(y, -x) [rad], right of course > 0.
  double localizer_deviation(const Vec3& point) const;

  /// ILS glide slope, `point` in the station frame [m]: atan2(-z, hypot(x, y)) - glide angle
  /// [rad], above the glide path > 0.
  double glide_slope_deviation(const Vec3& point) const;

 private:
  double variation_;    // [rad], east positive
  double glide_angle_;  // [rad]
};

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_NAVAID_HPP
