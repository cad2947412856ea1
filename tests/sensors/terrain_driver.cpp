// The reference comparison's driver of worldc::sensors::Terrain (tests/sensors/check_terrain.py): reads
// commands from stdin, one a line, and prints each measurement with %.17g, one a line.
//   plane H | sphere R | hill BASE PEAK WIDTH             the surface
//   grid NX NY X0 Y0 DX DY E...                            a local grid (elevations, first index fastest)
//   geogrid NLAT NLON LAT0 LON0 DLAT DLON E...             a geodetic grid [rad]
//   ray TOLERANCE MAX_RANGE
//   h X Y Z                                                 prints height_above
//   r X Y Z DX DY DZ                                        prints range (nan when none)
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <worldc/sensors/terrain.hpp>

int main() {
  worldc::sensors::Terrain terrain;
  std::vector<double> elevations;  // kept alive: the terrain keeps the pointer
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string word;
    if (!(in >> word)) continue;
    if (word == "plane") {
      double h;
      in >> h;
      terrain.set_plane(h);
    } else if (word == "sphere") {
      double r;
      in >> r;
      terrain.set_sphere(r);
    } else if (word == "hill") {
      double b, p, w;
      in >> b >> p >> w;
      terrain.set_hill(b, p, w);
    } else if (word == "grid" || word == "geogrid") {
      unsigned long nx, ny;
      double x0, y0, dx, dy;
      in >> nx >> ny >> x0 >> y0 >> dx >> dy;
      elevations.assign(nx * ny, 0.0);
      for (double& e : elevations) in >> e;
      if (word == "grid")
        terrain.set_grid(elevations.data(), nx, ny, x0, y0, dx, dy);
      else
        terrain.set_geodetic_grid(elevations.data(), nx, ny, x0, y0, dx, dy);
    } else if (word == "ray") {
      double t, m;
      in >> t >> m;
      terrain.set_ray(t, m);
    } else if (word == "h") {
      double x, y, z;
      in >> x >> y >> z;
      std::printf("%.17g\n", terrain.height_above(worldc::Vec3(x, y, z)));
    } else if (word == "r") {
      double x, y, z, a, b, c;
      in >> x >> y >> z >> a >> b >> c;
      std::printf("%.17g\n", terrain.range(worldc::Vec3(x, y, z), worldc::Vec3(a, b, c)));
    } else {
      std::fprintf(stderr, "terrain_driver: unknown command '%s'\n", word.c_str());
      return 2;
    }
    if (!in) {
      std::fprintf(stderr, "terrain_driver: bad line '%s'\n", line.c_str());
      return 2;
    }
  }
  return 0;
}
