/**
 * \file worldc/sensors/terrain.hpp
 * \brief The terrain under a vehicle: the height above it (a radar altimeter)
 *   and the range to it along a ray (a lidar or a laser range finder).
 *
 * Terrain frame: right-handed, metres.  For the plane, the hill and the local
 * grid, z is down and a height is -z (x, y horizontal, e.g. a NED frame); the
 * sphere is centred at the frame's origin; the geodetic grid's frame is ECEF
 * (worldc/geodesy.hpp).  The surfaces:
 *
 *     plane          h(x, y) = H
 *     sphere         |p| = R
 *     hill           h(x, y) = base + peak exp(-(x^2 + y^2) / (2 width^2))
 *     grid           h(x, y) bilinear between the nodes (x0 + i dx, y0 + j dy),
 *                    elevation[i + nx j], i along x (first index fastest)
 *     geodetic grid  elevation E(lat, lon) above the WGS-84 ellipsoid, bilinear
 *                    in (latitude, longitude) between the nodes (lat0 + i dlat,
 *                    lon0 + j dlon), elevation[i + nlat j], latitude first
 *
 * Outside a grid the terrain continues flat: each index is clamped to the edge
 * node (a point beyond a corner takes the corner's elevation).  Longitudes are
 * taken within pi of the grid's middle meridian, so the geodetic terrain is
 * continuous except on the meridian opposite that middle, where the clamps to
 * the grid's east and west edges meet (unless both edges have equal columns);
 * no wrap-around interpolation for a grid spanning the whole globe.
 *
 * height_above (the radar altimeter): the vertical gap g(p), positive above
 * the terrain, negative below it:
 *     local surfaces  g = -z - h(x, y)
 *     sphere          g = |p| - R (radial)
 *     geodetic grid   g = height(p) - E(lat(p), lon(p)), geodetic coordinates of p
 *                     from geodetic_from_ecef (within nanometres, geodesy.hpp)
 * A radar altimeter measures the nearest return in its beam, not the vertical
 * gap; over a slope the two differ (not modelled).
 *
 * range (the lidar): the first s >= 0 with g(p + s d) <= 0, d the unit ray
 * direction (the argument is normalised: its length does not matter).  0 when
 * p is on or under the terrain; NaN when the ray meets none within max_range,
 * for a zero or non-finite direction, or past the step bound (height_above and
 * range: NaN for a non-finite point).
 *
 * The method: a conservative march ("sphere tracing", J. C. Hart, "Sphere
 * tracing: a geometric method for the antialiased ray tracing of implicit
 * surfaces", The Visual Computer 12, 1996) on the Lipschitz bound L of g along
 * the ray,
 *     |dg/ds| <= L = |d_z| + m |d_horizontal|   (local surfaces; sphere: L = 1)
 * with m the surface's largest slope, fixed by set_*: 0 for a plane,
 * |peak| e^(-1/2) / width for the hill (at r = width), the steepest cell of a
 * grid (from its edge differences).  The geodetic grid: L = 1 + |grad E|, the
 * elevation's gradient in metres per metre bounded from the grid's steepest
 * steps along latitude and along longitude, the smallest radii of curvature
 * for heights above the lowest node, and the latitude nearest the pole that
 * the step can reach (L grows near the poles, where a metre spans more
 * longitude).  From a point where g > 0 the step is max(g / L, tolerance):
 * the step g / L cannot pass the terrain (g falls by at most L per metre), so
 * the march only steps over terrain that the ray enters and leaves within one
 * tolerance.  The first sample with g <= 0 brackets the crossing with the
 * previous one (a step g / L lands under the terrain by rounding only, and a
 * probe one tolerance back brackets it), bisection narrows the bracket to at
 * most the tolerance, and the result is the secant's root in that bracket:
 * within one tolerance of a crossing (the first one, but for the sliver
 * above), in practice far closer (exact to rounding on a plane).  The march
 * takes at most max_steps samples, the bisection at most 64; NaN past the
 * march's bound, which a ray grazing the terrain for more than about
 * max_steps tolerances reaches.  Samples for a ray 30 deg off the vertical
 * from 300 m: 3 for a plane, 9 or 10 for a hill or a grid, 19 for a geodetic
 * grid (its L counts the height's full rate, 1, whatever the direction).
 *
 * Accuracy: height_above is exact to rounding (geodetic: geodesy.hpp's
 * nanometres); range within the tolerance of the crossing, measured within
 * 3e-6 tolerances (1e-7 m) by tests/sensors/check_terrain.py against closed
 * forms and independent roots (docs/sensor-terrain.md).
 *
 * Not modelled: beam widths and footprints (one ray), multiple returns,
 * reflectivity, noise, biases and lags (the caller's), the Earth's curvature
 * in the local surfaces (use the geodetic grid), anything above the ground
 * (trees, buildings), refraction.
 *
 * The grid's elevations are not copied: set_grid and set_geodetic_grid keep
 * the pointer, and the array must outlive the Terrain (generated code passes a
 * constant array).  No heap, no static state; invalid settings (a non-finite
 * number, a radius < 0, a width, spacing, tolerance or max_range <= 0, fewer
 * than 2 nodes along an axis, a non-finite elevation, a null pointer) leave
 * valid() false, and height_above and range return NaN until a valid set_*.
 **********************************************************************/

#ifndef WORLDC_SENSORS_TERRAIN_HPP
#define WORLDC_SENSORS_TERRAIN_HPP

#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// The terrain and the two measurements (see the file comment).
class Terrain {
public:
  /// The march's bound on the samples of range() (then the bisection's at most 64).
  static const int max_steps = 4096;

  /// A plane at height 0; tolerance 1e-3 m, max_range 1e4 m.
  Terrain();

  /// The plane z = -height [m].
  void set_plane(double height);
  /// The sphere |p| = radius [m] (>= 0) centred at the origin.
  void set_sphere(double radius);
  /// h(x, y) = base + peak exp(-(x^2 + y^2) / (2 width^2)) [m]; width > 0 (peak < 0: a hollow).
  void set_hill(double base, double peak, double width);
  /// Bilinear heights [m] above the x-y plane at the nodes (x0 + i dx, y0 + j dy) [m],
  /// elevations[i + nx j], nx, ny >= 2, dx, dy > 0.  Keeps the pointer.
  void set_grid(const double* elevations, unsigned long nx, unsigned long ny, double x0, double y0,
                double dx, double dy);
  /// Elevations [m] above the WGS-84 ellipsoid at (lat0 + i dlat, lon0 + j dlon) [rad],
  /// elevations[i + nlat j], nlat, nlon >= 2, dlat, dlon > 0, the grid within [-pi/2, pi/2] of
  /// latitude; the terrain frame is ECEF.  Keeps the pointer.
  void set_geodetic_grid(const double* elevations, unsigned long nlat, unsigned long nlon,
                         double lat0, double lon0, double dlat, double dlon);
  /// range()'s bisection tolerance [m] (> 0) and its largest range [m] (> 0).
  void set_ray(double tolerance, double max_range);

  /// Radar altimeter: the height of p above the terrain below it, along the vertical (local:
  /// -z - h(x, y); sphere: |p| - radius; geodetic: the geodetic height minus the elevation
  /// there) [m]; < 0 below it.
  double height_above(const Vec3& p) const;
  /// Lidar: the distance [m] along the ray from p in `direction` (the frame's axes; normalised
  /// here) to the first point of the terrain, within the tolerance; 0 when p is on or under it;
  /// NaN when it meets none within max_range.
  double range(const Vec3& p, const Vec3& direction) const;

  /// False after an invalid set_* (height_above and range then return NaN).
  bool valid() const { return valid_; }
  /// The surface's largest slope m [m/m] (local surfaces; 0 for the sphere and the geodetic grid).
  double slope() const { return slope_; }
  double tolerance() const { return tolerance_; }  ///< [m]
  double max_range() const { return max_range_; }  ///< [m]

private:
  enum Kind { plane, sphere, hill, grid, geodetic_grid };

  /// The elevation [m] of the grid at fractional node coordinates (u, v), clamped to the grid.
  double bilinear(double u, double v) const;
  /// g and, for the geodetic grid, the latitude of p (else 0).
  double gap(const Vec3& p, double& latitude) const;
  /// The Lipschitz bound of g along the unit direction d for a step from a point of latitude
  /// `latitude` with gap g > 0.
  double lipschitz(const Vec3& d, double latitude, double g) const;
  void invalidate();

  Kind kind_;
  bool valid_;
  double height_;  ///< plane H, sphere R, hill base [m]
  double peak_;    ///< [m]
  double width_;   ///< [m]
  const double* elevations_;
  unsigned long nx_, ny_;
  double x0_, y0_, dx_, dy_;  ///< [m] or [rad]
  double slope_;              ///< m [m/m]
  double slope_lat_;          ///< geodetic: max |dE/dlat| [m/rad] / the smallest meridian radius
  double slope_lon_;          ///< geodetic: max |dE/dlon| [m/rad] / the smallest (N + h) [m]
  double lowest_;             ///< geodetic: the lowest elevation [m]
  double tolerance_, max_range_;
};

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_TERRAIN_HPP
