// Rotation matrices, 3-2-1 Euler angles, Hamilton quaternions.  Conventions
// and formulas: worldc/rotation.hpp.
#include <worldc/rotation.hpp>
#include <worldc/numeric.hpp>

#include <cmath>

namespace worldc {

namespace {

// cos(pitch) at or below which euler321_from_rotation treats R as gimbal
// locked (see the header for why this value and why on cos(pitch)).
const double gimbal_lock_cos_pitch = 1e-15;
}  // namespace

Mat3 rotation_from_euler321(const Euler321& e) {
  Mat3 R;
  rotation_from_euler321(e, R);
  return R;
}

// The in-place form is the implementation: the generated step calls it for every Euler-angle input,
// and writing the result where it is kept saves the copy.
void rotation_from_euler321(const Euler321& e, Mat3& R) {
  const double cy = std::cos(e.yaw), sy = std::sin(e.yaw);
  const double cp = std::cos(e.pitch), sp = std::sin(e.pitch);
  const double cr = std::cos(e.roll), sr = std::sin(e.roll);
  R(0, 0) = cy * cp;
  R(0, 1) = cy * sp * sr - sy * cr;
  R(0, 2) = cy * sp * cr + sy * sr;
  R(1, 0) = sy * cp;
  R(1, 1) = sy * sp * sr + cy * cr;
  R(1, 2) = sy * sp * cr - cy * sr;
  R(2, 0) = -sp;
  R(2, 1) = cp * sr;
  R(2, 2) = cp * cr;
}

Euler321 euler321_from_rotation(const Mat3& R) {
  Euler321 e;
  const double cos_pitch = hypot2(R(2, 1), R(2, 2));
  e.pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch <= gimbal_lock_cos_pitch) {
    e.roll = 0;
    e.yaw = atan2_half_open(-R(0, 1), R(1, 1));
  } else {
    e.roll = atan2_half_open(R(2, 1), R(2, 2));
    const double cr = std::cos(e.roll), sr = std::sin(e.roll);
    // Column 1 of M = R * Rx(roll)^T = Rz(yaw) * Ry(pitch): (-sin yaw, cos yaw, 0).
    const double m01 = R(0, 1) * cr - R(0, 2) * sr;
    const double m11 = R(1, 1) * cr - R(1, 2) * sr;
    e.yaw = atan2_half_open(-m01, m11);
  }
  return e;
}

Mat3 rotation_from_quaternion(const Quaternion& q) {
  Mat3 R;
  rotation_from_quaternion(q, R);
  return R;
}

void rotation_from_quaternion(const Quaternion& q, Mat3& R) {
  const double s = 2 / (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double xx = s * q.x * q.x, yy = s * q.y * q.y, zz = s * q.z * q.z;
  const double xy = s * q.x * q.y, xz = s * q.x * q.z, yz = s * q.y * q.z;
  const double wx = s * q.w * q.x, wy = s * q.w * q.y, wz = s * q.w * q.z;
  R(0, 0) = 1 - (yy + zz);
  R(0, 1) = xy - wz;
  R(0, 2) = xz + wy;
  R(1, 0) = xy + wz;
  R(1, 1) = 1 - (xx + zz);
  R(1, 2) = yz - wx;
  R(2, 0) = xz - wy;
  R(2, 1) = yz + wx;
  R(2, 2) = 1 - (xx + yy);
}

Quaternion quaternion_from_rotation(const Mat3& R) {
  const double trace = R(0, 0) + R(1, 1) + R(2, 2);
  // 4 w^2, 4 x^2, 4 y^2, 4 z^2.
  const double w4 = 1 + trace;
  const double x4 = 1 + 2 * R(0, 0) - trace;
  const double y4 = 1 + 2 * R(1, 1) - trace;
  const double z4 = 1 + 2 * R(2, 2) - trace;
  Quaternion q;
  if (w4 >= x4 && w4 >= y4 && w4 >= z4) {
    const double t = std::sqrt(w4);  // 2 |w|
    q.w = 0.5 * t;
    q.x = (R(2, 1) - R(1, 2)) / (2 * t);
    q.y = (R(0, 2) - R(2, 0)) / (2 * t);
    q.z = (R(1, 0) - R(0, 1)) / (2 * t);
  } else if (x4 >= y4 && x4 >= z4) {
    const double t = std::sqrt(x4);
    q.x = 0.5 * t;
    q.w = (R(2, 1) - R(1, 2)) / (2 * t);
    q.y = (R(0, 1) + R(1, 0)) / (2 * t);
    q.z = (R(0, 2) + R(2, 0)) / (2 * t);
  } else if (y4 >= z4) {
    const double t = std::sqrt(y4);
    q.y = 0.5 * t;
    q.w = (R(0, 2) - R(2, 0)) / (2 * t);
    q.x = (R(0, 1) + R(1, 0)) / (2 * t);
    q.z = (R(1, 2) + R(2, 1)) / (2 * t);
  } else {
    const double t = std::sqrt(z4);
    q.z = 0.5 * t;
    q.w = (R(1, 0) - R(0, 1)) / (2 * t);
    q.x = (R(0, 2) + R(2, 0)) / (2 * t);
    q.y = (R(1, 2) + R(2, 1)) / (2 * t);
  }
  if (q.w < 0) {
    q.w = -q.w;
    q.x = -q.x;
    q.y = -q.y;
    q.z = -q.z;
  }
  return q;
}

Quaternion quaternion_from_euler321(const Euler321& e) {
  const double cy = std::cos(0.5 * e.yaw), sy = std::sin(0.5 * e.yaw);
  const double cp = std::cos(0.5 * e.pitch), sp = std::sin(0.5 * e.pitch);
  const double cr = std::cos(0.5 * e.roll), sr = std::sin(0.5 * e.roll);
  Quaternion q;
  q.w = cy * cp * cr + sy * sp * sr;
  q.x = cy * cp * sr - sy * sp * cr;
  q.y = cy * sp * cr + sy * cp * sr;
  q.z = sy * cp * cr - cy * sp * sr;
  return q;
}

Euler321 euler321_from_quaternion(const Quaternion& q) {
  return euler321_from_rotation(rotation_from_quaternion(q));
}

double quaternion_norm(const Quaternion& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

Quaternion normalized(const Quaternion& q) {
  const double n = quaternion_norm(q);
  Quaternion r = {q.w / n, q.x / n, q.y / n, q.z / n};
  return r;
}
}  // namespace worldc
