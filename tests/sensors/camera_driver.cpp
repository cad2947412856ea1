// The driver of check_camera.py: each line of stdin is a case
//   fx fy cx cy width height k1 k2 p1 p2 k3 X Y Z
// and gets one line on stdout
//   u v range in_front in_view valid_r2
// from worldc::sensors::Camera (numbers with %.17g, flags 0 or 1).
#include <worldc/sensors/camera.hpp>

#include <cstdio>

int main() {
  double c[14];
  worldc::sensors::Camera camera;
  for (;;) {
    for (int i = 0; i < 14; ++i)
      if (std::scanf("%lf", &c[i]) != 1) return i == 0 ? 0 : 1;
    camera.set(c[0], c[1], c[2], c[3], c[4], c[5]);
    camera.set_distortion(c[6], c[7], c[8], c[9], c[10]);
    const worldc::sensors::ImagePoint p = camera.image(worldc::Vec3(c[11], c[12], c[13]));
    std::printf("%.17g %.17g %.17g %d %d %.17g\n", p.u, p.v, p.range, p.in_front ? 1 : 0,
                p.in_view ? 1 : 0, camera.valid_r2());
  }
}
