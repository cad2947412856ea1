// Compositions of the parts of poses, in place.  Conventions: worldc/transform.hpp.
//
// Out of line on purpose: generated code makes one call per composition, tens of thousands in a large
// world, and g++ -O2 takes milliseconds to optimize each one inlined (about 3 ms, against microseconds
// for a call: a 10,000-frame world would take many minutes to compile), while a call costs about a
// tenth of a 3x3 product.  The 3x3 products are Eigen column expressions (vectorized); the vector
// ones are written out on the coefficients, every result computed before the first is stored (the
// output does not alias an input, but the compiler cannot know it).
#include <worldc/transform.hpp>

namespace worldc {

void compose_rotations(const Mat3& R_a_b, const Mat3& R_b_c, Mat3& R_a_c) {
  R_a_c.col(0) = R_a_b.col(0) * R_b_c(0, 0) + R_a_b.col(1) * R_b_c(1, 0) + R_a_b.col(2) * R_b_c(2, 0);
  R_a_c.col(1) = R_a_b.col(0) * R_b_c(0, 1) + R_a_b.col(1) * R_b_c(1, 1) + R_a_b.col(2) * R_b_c(2, 1);
  R_a_c.col(2) = R_a_b.col(0) * R_b_c(0, 2) + R_a_b.col(1) * R_b_c(1, 2) + R_a_b.col(2) * R_b_c(2, 2);
}

void relative_rotation(const Mat3& R_l_b, const Mat3& R_l_a, Mat3& R_b_a) {
  const Mat3 R_b_l = R_l_b.transpose();
  R_b_a.col(0) = R_b_l.col(0) * R_l_a(0, 0) + R_b_l.col(1) * R_l_a(1, 0) + R_b_l.col(2) * R_l_a(2, 0);
  R_b_a.col(1) = R_b_l.col(0) * R_l_a(0, 1) + R_b_l.col(1) * R_l_a(1, 1) + R_b_l.col(2) * R_l_a(2, 1);
  R_b_a.col(2) = R_b_l.col(0) * R_l_a(0, 2) + R_b_l.col(1) * R_l_a(1, 2) + R_b_l.col(2) * R_l_a(2, 2);
}

void rotate(const Mat3& R_a_b, const Vec3& v_b, Vec3& v_a) {
  const double* r = R_a_b.data();
  const double* v = v_b.data();
  const double u0 = r[0] * v[0] + r[3] * v[1] + r[6] * v[2];
  const double u1 = r[1] * v[0] + r[4] * v[1] + r[7] * v[2];
  const double u2 = r[2] * v[0] + r[5] * v[1] + r[8] * v[2];
  double* u = v_a.data();
  u[0] = u0;
  u[1] = u1;
  u[2] = u2;
}

void rotate_back(const Mat3& R_a_b, const Vec3& v_a, Vec3& v_b) {
  const double* r = R_a_b.data();
  const double* v = v_a.data();
  const double u0 = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  const double u1 = r[3] * v[0] + r[4] * v[1] + r[5] * v[2];
  const double u2 = r[6] * v[0] + r[7] * v[1] + r[8] * v[2];
  double* u = v_b.data();
  u[0] = u0;
  u[1] = u1;
  u[2] = u2;
}

void compose_positions(const Vec3& p_a_b, const Mat3& R_a_b, const Vec3& p_b_c, Vec3& p_a_c) {
  const double* p = p_a_b.data();
  const double* r = R_a_b.data();
  const double* v = p_b_c.data();
  const double u0 = p[0] + r[0] * v[0] + r[3] * v[1] + r[6] * v[2];
  const double u1 = p[1] + r[1] * v[0] + r[4] * v[1] + r[7] * v[2];
  const double u2 = p[2] + r[2] * v[0] + r[5] * v[1] + r[8] * v[2];
  double* u = p_a_c.data();
  u[0] = u0;
  u[1] = u1;
  u[2] = u2;
}

void relative_position(const Mat3& R_l_b, const Vec3& p_l_b, const Vec3& p_l_a, Vec3& p_b_a) {
  const double* r = R_l_b.data();
  const double* b = p_l_b.data();
  const double* a = p_l_a.data();
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  const double u0 = r[0] * x + r[1] * y + r[2] * z;
  const double u1 = r[3] * x + r[4] * y + r[5] * z;
  const double u2 = r[6] * x + r[7] * y + r[8] * z;
  double* u = p_b_a.data();
  u[0] = u0;
  u[1] = u1;
  u[2] = u2;
}

void add_vectors(const Vec3& a, const Vec3& b, Vec3& sum) { sum = a + b; }
void subtract_vectors(const Vec3& a, const Vec3& b, Vec3& difference) { difference = a - b; }
void negate_vector(const Vec3& a, Vec3& minus) { minus = -a; }

Vec3 rotate(const Mat3& R_a_b, const Vec3& v_b) {
  Vec3 v_a;
  rotate(R_a_b, v_b, v_a);
  return v_a;
}

Vec3 rotate_back(const Mat3& R_a_b, const Vec3& v_a) {
  Vec3 v_b;
  rotate_back(R_a_b, v_a, v_b);
  return v_b;
}

Vec3 transform_point(const Mat3& R_a_b, const Vec3& p_a_b, const Vec3& x_b) {
  Vec3 x_a;
  compose_positions(p_a_b, R_a_b, x_b, x_a);
  return x_a;
}

Vec3 translate_point(const Vec3& p_a_b, const Vec3& x_b) { return p_a_b + x_b; }

}  // namespace worldc
