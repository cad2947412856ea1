// The driver of check_magnetic.py: worldc::sensors::MagneticModel on the cases of stdin, one per line:
//   g YEAR LATITUDE LONGITUDE HEIGHT   (decimal year, rad, rad, m): at_geodetic
//   e YEAR X Y Z                       (decimal year, ECEF m): at
// and, per case, one line: ned (3), ecef (3) [T], declination, inclination [rad], horizontal, total [T].
#include <worldc/sensors/magnetic.hpp>

#include <cstdio>

int main() {
  worldc::sensors::MagneticModel model;
  char kind;
  double year, a, b, c;
  while (std::scanf(" %c %lf %lf %lf %lf", &kind, &year, &a, &b, &c) == 5) {
    if (year != model.date()) model.set_date(year);
    const worldc::sensors::MagneticElements e =
        kind == 'e' ? model.at(worldc::Vec3(a, b, c)) : model.at_geodetic(a, b, c);
    std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", e.ned(0), e.ned(1),
                e.ned(2), e.ecef(0), e.ecef(1), e.ecef(2), e.declination, e.inclination, e.horizontal,
                e.total);
  }
  return 0;
}
