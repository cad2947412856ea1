// Force and moment coefficients of a wrench (see worldc/aero/coefficients.hpp).
#include <worldc/aero/coefficients.hpp>

#include <cmath>

namespace worldc {
namespace aero {

Coefficients coefficients(const Wrench& wrench, const Vec3& air_velocity, double density, const Reference& reference) {
  Coefficients c = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const Vec3 v = -air_velocity;  // the element relative to the air
  const double speed = v.norm();
  if (!(speed > 0.0)) return c;
  c.alpha = std::atan2(v.z(), v.x());
  c.beta = std::asin(v.y() / speed);
  c.dynamic_pressure = 0.5 * density * speed * speed;
  const Vec3 x_w = v / speed;
  const Vec3 z_w(-std::sin(c.alpha), 0.0, std::cos(c.alpha));
  const Vec3 y_w = z_w.cross(x_w);
  const double qs = c.dynamic_pressure * reference.area;
  c.lift = -wrench.force.dot(z_w) / qs;
  c.drag = -wrench.force.dot(x_w) / qs;
  c.side = wrench.force.dot(y_w) / qs;
  c.roll = wrench.moment.x() / (qs * reference.span);
  c.pitch = wrench.moment.y() / (qs * reference.chord);
  c.yaw = wrench.moment.z() / (qs * reference.span);
  return c;
}

}  // namespace aero
}  // namespace worldc
