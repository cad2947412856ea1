/**
 * \file worldc/sensors/sun_direction_at.hpp
 * \brief What a `sun_direction` query returns: the unit vector from a point of
 *   frame At toward the sun, in the axes of frame In, with the sun's elevation
 *   and azimuth in the local north-east-down frame there
 *   (worldc/sensors/sun.hpp); and the angle of a direction from +z, which a
 *   `sun_angle` query gives (the sun's angle from a camera's boresight).
 *
 * The frames are tags, as in worldc/typed.hpp.  Radians.
 **********************************************************************/

#ifndef WORLDC_SENSORS_SUN_DIRECTION_AT_HPP
#define WORLDC_SENSORS_SUN_DIRECTION_AT_HPP

#include <cmath>

#include <worldc/sensors/sun.hpp>
#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// The sun seen from a point of At, its direction in In axes.
template <class At, class In>
class SunDirectionAt {
 public:
  /// `xyz`: the unit vector toward the sun in In axes.
  SunDirectionAt(const SunSeen& seen, const Vec3& xyz) : seen_(seen), xyz_(xyz) {}

  const Vec3& xyz() const { return xyz_; }
  double x() const { return xyz_.x(); }
  double y() const { return xyz_.y(); }
  double z() const { return xyz_.z(); }
  double elevation() const { return seen_.elevation; }  ///< above the local horizontal [rad]
  double azimuth() const { return seen_.azimuth; }      ///< clockwise from north, [0, 2 pi) [rad]

 private:
  SunSeen seen_;
  Vec3 xyz_;
};

/// The angle of `direction` from +z, in [0, pi] [rad]: atan2 of its x-y length and z (accurate
/// near 0 and pi, where acos is not).
inline double boresight_angle(const Vec3& direction) {
  const double across = std::sqrt(direction.x() * direction.x() + direction.y() * direction.y());
  return std::atan2(across, direction.z());
}

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_SUN_DIRECTION_AT_HPP
