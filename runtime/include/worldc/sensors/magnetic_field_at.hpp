/**
 * \file worldc/sensors/magnetic_field_at.hpp
 * \brief What a `magnetic_field` query returns: the geomagnetic field at a
 *   point of frame At, its vector in the axes of frame In, with the elements
 *   of the local north-east-down frame there (worldc/sensors/magnetic.hpp).
 *
 * The frames are tags, as in worldc/typed.hpp: a field in one frame's axes
 * cannot be taken for one in another's.  Teslas and radians.
 **********************************************************************/

#ifndef WORLDC_SENSORS_MAGNETIC_FIELD_AT_HPP
#define WORLDC_SENSORS_MAGNETIC_FIELD_AT_HPP

#include <worldc/sensors/magnetic.hpp>
#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// The field at a point of At, in In axes, and its elements.
template <class At, class In>
class MagneticFieldAt {
 public:
  /// `xyz`: the field's vector in In axes [T].
  MagneticFieldAt(const MagneticElements& elements, const Vec3& xyz)
      : elements_(elements), xyz_(xyz) {}

  const Vec3& xyz() const { return xyz_; }
  double x() const { return xyz_.x(); }
  double y() const { return xyz_.y(); }
  double z() const { return xyz_.z(); }
  double north() const { return elements_.ned.x(); }  ///< X [T]
  double east() const { return elements_.ned.y(); }   ///< Y [T]
  double down() const { return elements_.ned.z(); }   ///< Z [T]
  double declination() const { return elements_.declination; }  ///< D [rad], east positive
  double inclination() const { return elements_.inclination; }  ///< I [rad], down positive
  double horizontal() const { return elements_.horizontal; }    ///< H [T]
  double total() const { return elements_.total; }              ///< F [T]
  const MagneticElements& elements() const { return elements_; }

 private:
  MagneticElements elements_;
  Vec3 xyz_;
};

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_MAGNETIC_FIELD_AT_HPP
