// Compositions of the parts of poses, in place.  Conventions: worldc/transform.hpp.
//
// Out of line on purpose: generated code makes one call per composition, tens of thousands in a large
// world, and g++ -O2 takes milliseconds to optimize each one inlined (about 3 ms, against microseconds
// for a call: a 10,000-frame world would take many minutes to compile), while a call costs about a
// tenth of a 3x3 product.  The 3x3 products are Eigen column expressions (vectorized); the vector
// ones share one loop on the coefficients, every result computed before the first is stored (the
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

namespace {

// Entry i of offset + M (x, y, z) (offset added first, or left out when null), M = R or, when
// kTransposed, R^T; R's data is column-major, r[i + 3 j] = R(i, j).
template <bool kTransposed>
inline double entry(const double* r, int i, double x, double y, double z, const double* offset) {
  const double* m = r + (kTransposed ? 3 * i : i);  // M(i, 0)
  const int across = kTransposed ? 1 : 3;           // from M(i, j) to M(i, j + 1)
  double s = m[0] * x;
  if (offset) s = offset[i] + s;
  s += m[across] * y;
  return s + m[2 * across] * z;
}

// result = offset + M (x, y, z), every entry computed before the first is stored.
template <bool kTransposed>
inline void product(const Mat3& R, double x, double y, double z, const double* offset, Vec3& result) {
  const double* r = R.data();
  const double u0 = entry<kTransposed>(r, 0, x, y, z, offset);
  const double u1 = entry<kTransposed>(r, 1, x, y, z, offset);
  const double u2 = entry<kTransposed>(r, 2, x, y, z, offset);
  double* out = result.data();
  out[0] = u0;
  out[1] = u1;
  out[2] = u2;
}
}  // namespace

void rotate(const Mat3& R_a_b, const Vec3& v_b, Vec3& v_a) {
  product<false>(R_a_b, v_b(0), v_b(1), v_b(2), 0, v_a);
}

void rotate_back(const Mat3& R_a_b, const Vec3& v_a, Vec3& v_b) {
  product<true>(R_a_b, v_a(0), v_a(1), v_a(2), 0, v_b);
}

void compose_positions(const Vec3& p_a_b, const Mat3& R_a_b, const Vec3& p_b_c, Vec3& p_a_c) {
  product<false>(R_a_b, p_b_c(0), p_b_c(1), p_b_c(2), p_a_b.data(), p_a_c);
}

void relative_position(const Mat3& R_l_b, const Vec3& p_l_b, const Vec3& p_l_a, Vec3& p_b_a) {
  product<true>(R_l_b, p_l_a(0) - p_l_b(0), p_l_a(1) - p_l_b(1), p_l_a(2) - p_l_b(2), 0, p_b_a);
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
