// The reference comparison's driver for worldc::sensors::Station (check_navaid.py): one case per line
// of stdin, eleven numbers
//     station_x station_y station_z point_x point_y point_z variation glide_angle x y z
// (the station and the point in ECEF [m], the variation and glide angle [rad], the ILS point in the
// station frame [m]); one line out per case, %.17g:
//     radial azimuth slant_range localizer_deviation glide_slope_deviation
#include <cstdio>

#include <worldc/sensors/navaid.hpp>

int main() {
  double v[11];
  while (std::scanf("%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                    &v[5], &v[6], &v[7], &v[8], &v[9], &v[10]) == 11) {
    worldc::sensors::Station station;
    station.set_variation(v[6]);
    station.set_glide_angle(v[7]);
    const worldc::Vec3 s(v[0], v[1], v[2]), p(v[3], v[4], v[5]), ils(v[8], v[9], v[10]);
    std::printf("%.17g %.17g %.17g %.17g %.17g\n", station.radial(s, p), station.azimuth(s, p),
                station.slant_range(s, p), station.localizer_deviation(ils),
                station.glide_slope_deviation(ils));
  }
  return 0;
}
