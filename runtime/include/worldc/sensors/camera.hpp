/**
 * \file worldc/sensors/camera.hpp
 * \brief A pinhole camera with Brown-Conrady lens distortion: where a point
 *   of the camera's frame falls in its image (OpenCV's camera model).
 *
 * Camera frame: origin at the centre of projection, x right, y down, z
 * forward along the optical axis; right-handed; metres.  Image: pixels,
 * u right, v down; pixel (i, j) is centred at (u, v) = (i, j), so an image
 * of width W and height H spans -0.5 <= u < W - 0.5, -0.5 <= v < H - 0.5
 * (OpenCV's convention).
 *
 * Model (OpenCV's calib3d "pinhole camera model", with the Brown-Conrady
 * radial and tangential terms: D. C. Brown, "Decentering distortion of
 * lenses", Photogrammetric Engineering 32(3), 1966; A. E. Conrady, MNRAS 79,
 * 1919; coefficients in OpenCV's order (k1, k2, p1, p2, k3)), for a point
 * (X, Y, Z):
 *
 *     x' = X / Z,  y' = Y / Z,  r^2 = x'^2 + y'^2
 *     radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
 *     x'' = x' radial + 2 p1 x' y' + p2 (r^2 + 2 x'^2)
 *     y'' = y' radial + p1 (r^2 + 2 y'^2) + 2 p2 x' y'
 *     u = fx x'' + cx,  v = fy y'' + cy
 *
 * evaluated in the order of OpenCV's cv::projectPoints (x' = X (1 / Z)), so
 * that the two agree to rounding.  Z = 0 gives NaN pixels (OpenCV uses 1 / Z
 * = 1 there).  Points behind (Z < 0) get the formula's values, as in OpenCV:
 * they are meaningful only in front (a point behind maps through the centre
 * of projection to where the point -(X, Y, Z) would, for no distortion).
 *
 * The fold-back guard: the radial mapping r -> r radial(r^2) increases from
 * 0 until its derivative 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3 (s = r^2) first
 * vanishes; beyond, a strong polynomial folds back and far off-axis points
 * (even points far outside the lens's field) land inside the image again.
 * set_distortion() finds that first root s_max (valid_r2(): +inf when the
 * mapping never turns back, as with no distortion) once, by bisection on
 * the cubic's monotone pieces (between the roots of its derivative) to the
 * last bit of s; image() calls a point in view only for r^2 <= s_max.  The
 * tangential terms (p1, p2, small in real lenses) are not part of the
 * guard.  A calibration is in any case valid only over the field of view
 * it was fitted on, which may end before s_max.
 *
 * Accuracy: the formula's rounding, under 1e-12 of the pixel magnitude
 * (|fx| |x''| + |cx|); measured against OpenCV 4.6's cv::projectPoints
 * (tests/sensors/check_camera.py, docs/sensor-camera.md).
 *
 * Not modelled: OpenCV's rational (k4..k6), thin-prism (s1..s4) and tilt
 * terms, skew, fisheye and omnidirectional models, rolling shutter, motion
 * blur, the sensor's noise and quantisation, occlusion, depth of field.
 *
 * No validation: a non-finite camera parameter gives NaN pixels and
 * in_view false; non-finite distortion coefficients give s_max = 0.
 * Allocation-free, no static state; the computation is in
 * runtime/src/sensor_camera.cpp.
 **********************************************************************/

#ifndef WORLDC_SENSORS_CAMERA_HPP
#define WORLDC_SENSORS_CAMERA_HPP

#include <worldc/types.hpp>

namespace worldc {
namespace sensors {

/// Where a point falls in a camera's image.
struct ImagePoint {
  double u, v;    ///< pixel coordinates [px], u right, v down (NaN when z == 0)
  double range;   ///< distance of the point from the camera's origin [m]
  bool in_front;  ///< z > 0
  bool in_view;   ///< in front, inside the image, and inside the distortion model's valid radius
};

/// A pinhole camera with Brown-Conrady distortion (see the file comment).
class Camera {
public:
  /// fx = fy = 1 px, cx = cy = 0, a 1 x 1 image, no distortion.
  Camera();

  /// Focal lengths fx, fy and principal point cx, cy [px], image width and
  /// height [px] (the image spans -0.5 <= u < width - 0.5, likewise v).
  void set(double fx, double fy, double cx, double cy, double width, double height);

  /// Brown-Conrady radial (k1, k2, k3) and tangential (p1, p2) coefficients,
  /// OpenCV's order, dimensionless.  Computes the fold-back guard valid_r2().
  void set_distortion(double k1, double k2, double p1, double p2, double k3);

  /// `point`: coordinates in the camera's frame [m]: x right, y down, z
  /// forward (the optical axis).
  ImagePoint image(const Vec3& point) const;

  /// s_max: the largest r^2 = x'^2 + y'^2 up to which the radial mapping
  /// r (1 + k1 r^2 + k2 r^4 + k3 r^6) increases (+inf if it always does).
  double valid_r2() const { return valid_r2_; }

  double fx() const { return fx_; }          ///< [px]
  double fy() const { return fy_; }          ///< [px]
  double cx() const { return cx_; }          ///< [px]
  double cy() const { return cy_; }          ///< [px]
  double width() const { return width_; }    ///< [px]
  double height() const { return height_; }  ///< [px]

private:
  double fx_, fy_, cx_, cy_, width_, height_;
  double k1_, k2_, p1_, p2_, k3_;
  double valid_r2_;  ///< s_max
};

/// s_max of the radial coefficients (k1, k2, k3): the smallest s > 0 at
/// which 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3 reaches 0, +inf if none, 0 if a
/// coefficient is not finite (what Camera::set_distortion() stores).
double radial_monotone_limit(double k1, double k2, double k3);

}  // namespace sensors
}  // namespace worldc

#endif  // WORLDC_SENSORS_CAMERA_HPP
