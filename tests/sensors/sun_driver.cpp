// The driver of check_sun.py: reads cases "t x y z" (POSIX seconds UTC, a point in ECEF [m]) from
// stdin, one per line, and prints for each the sun's position() (ECEF [m]), then seen_from(point):
// its ECEF unit vector, elevation and azimuth [rad]; 8 numbers with %.17g.
#include <worldc/sensors/sun.hpp>

#include <cstdio>

int main() {
  double t, x, y, z;
  worldc::sensors::Sun sun;
  while (std::scanf("%lf %lf %lf %lf", &t, &x, &y, &z) == 4) {
    sun.set_time(t);
    const worldc::Vec3 p = sun.position();
    const worldc::sensors::SunSeen s = sun.seen_from(worldc::Vec3(x, y, z));
    std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p(0), p(1), p(2), s.ecef(0),
                s.ecef(1), s.ecef(2), s.elevation, s.azimuth);
  }
  return 0;
}
