// worldc::aero::make_strips: the arc-length parametrisation of a surface's
// quarter-chord polyline and its strips (see worldc/aero/planform.hpp for
// the equations).
#include <worldc/aero/planform.hpp>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <worldc/status.hpp>

namespace worldc {
namespace aero {

namespace {

/// Below this |s x x| a bound segment counts as parallel to x (is_valid).
const double parallel_tolerance = 1e-9;

Vec3 quarter_chord(const Section& section) { return to_vec3(section.quarter_chord); }

/// The node parameter t_k (k = 0 .. N), and with k2 = 2 i + 1 the control
/// point parameter of strip i: t = sin^2(pi k2 / (4 N)) for cosine spacing,
/// which is (1 - cos(pi k / N)) / 2 for k2 = 2 k, and (k2 / 2) / N for
/// uniform spacing.  Half-integer k as k2 = 2 k.
double parameter(Spacing spacing, std::size_t k2, std::size_t stations) {
  const double n2 = 2.0 * static_cast<double>(stations);
  const double k = static_cast<double>(k2);
  if (spacing == cosine) {
    const double s = std::sin(pi * k / (2.0 * n2));
    return s * s;
  }
  return k / n2;
}

/// Interpolation along the polyline at increasing arc lengths.  The state
/// is the current segment [Q_j, Q_{j+1}] and its start s_j: a query at
/// s >= the previous one walks forward only.
class Cursor {
public:
  explicit Cursor(const SurfaceSpec& spec) : spec_(spec), j_(0), start_(0.0), length_(segment(0)) {}

  /// Moves to the segment holding s and returns lambda in [0, 1] on it.
  double seek(double s) {
    while (j_ + 2 < spec_.section_count && s > start_ + length_) {
      start_ += length_;
      ++j_;
      length_ = segment(j_);
    }
    if (!(length_ > 0.0)) return 0.0;
    double lambda = (s - start_) / length_;
    if (lambda < 0.0) lambda = 0.0;
    if (lambda > 1.0) lambda = 1.0;
    return lambda;
  }

  /// (1 - lambda) v_j + lambda v_{j+1}: exactly Q_j at 0 and Q_{j+1} at 1.
  Vec3 point(double lambda) const {
    return (1.0 - lambda) * quarter_chord(spec_.sections[j_]) +
           lambda * quarter_chord(spec_.sections[j_ + 1]);
  }
  double chord(double lambda) const {
    return (1.0 - lambda) * spec_.sections[j_].chord + lambda * spec_.sections[j_ + 1].chord;
  }
  double twist(double lambda) const {
    return (1.0 - lambda) * spec_.sections[j_].twist + lambda * spec_.sections[j_ + 1].twist;
  }

private:
  double segment(std::size_t j) const {
    return (quarter_chord(spec_.sections[j + 1]) - quarter_chord(spec_.sections[j])).norm();
  }

  const SurfaceSpec& spec_;
  std::size_t j_;
  double start_;
  double length_;
};

double polyline_length(const SurfaceSpec& spec) {
  double length = 0.0;
  for (std::size_t j = 0; j + 1 < spec.section_count; ++j)
    length += (quarter_chord(spec.sections[j + 1]) - quarter_chord(spec.sections[j])).norm();
  return length;
}

/// The basic checks of is_valid, without the strip geometry.
bool sections_valid(const SurfaceSpec& spec) {
  if (spec.sections == 0 || spec.section_count < 2 || spec.stations < 1) return false;
  if (!is_finite(spec.lift_slope) || !is_finite(spec.zero_lift_angle) || !is_finite(spec.incidence))
    return false;
  bool area = false;
  for (std::size_t j = 0; j < spec.section_count; ++j) {
    const Section& q = spec.sections[j];
    // A tip's chord may be zero (an elliptic or pointed tip): the strips' chords, interpolated at
    // their control points inside the span, stay positive if any section's is.
    const bool tip = j == 0 || j + 1 == spec.section_count;
    if (!is_finite(q.quarter_chord.x) || !is_finite(q.quarter_chord.y) ||
        !is_finite(q.quarter_chord.z) || !is_finite(q.chord) || !is_finite(q.twist) ||
        !(tip ? q.chord >= 0.0 : q.chord > 0.0))
      return false;
    area = area || q.chord > 0.0;
  }
  return area && polyline_length(spec) > 0.0;
}

/// Writes the strips (no checks); returns false if a bound segment is
/// parallel to x.
bool build(const SurfaceSpec& spec, Strip* out) {
  const double length = polyline_length(spec);
  const std::size_t n = spec.stations;
  Cursor cursor(spec);
  bool ok = true;
  double t_a = 0.0;
  Vec3 p_a = cursor.point(cursor.seek(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double t_c = parameter(spec.spacing, 2 * i + 1, n);
    const double t_b = parameter(spec.spacing, 2 * i + 2, n);
    const double lambda_c = cursor.seek(length * t_c);
    const double chord = cursor.chord(lambda_c), twist = cursor.twist(lambda_c);
    const Vec3 p_b = cursor.point(cursor.seek(length * t_b));

    Strip& strip = out[i];
    strip.node_a = p_a;
    strip.node_b = p_b;
    const Vec3 dl = p_b - p_a;
    strip.control_point = p_a + ((t_c - t_a) / (t_b - t_a)) * dl;
    strip.span = dl / dl.norm();
    const Vec3 aft_raw = -Vec3::UnitX() + strip.span.x() * strip.span;  // -x - (-x . s) s
    if (!(strip.span.cross(Vec3::UnitX()).norm() > parallel_tolerance)) ok = false;
    strip.aft = aft_raw / aft_raw.norm();
    strip.normal = strip.aft.cross(strip.span);
    strip.chord = chord;
    strip.section_twist = twist;
    strip.twist = twist + spec.incidence;
    strip.lift_slope = spec.lift_slope;
    strip.zero_lift_angle = spec.zero_lift_angle;
    strip.area = chord * dl.norm();

    t_a = t_b;
    p_a = p_b;
  }
  return ok;
}

void fill_nan(std::size_t n, Strip* out) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 v = Vec3::Constant(nan);
  for (std::size_t i = 0; i < n; ++i) {
    Strip& s = out[i];
    s.node_a = s.node_b = s.control_point = s.span = s.aft = s.normal = v;
    s.chord = s.twist = s.section_twist = s.lift_slope = s.zero_lift_angle = s.area = nan;
  }
}

}  // namespace

bool is_valid(const SurfaceSpec& spec) {
  if (!sections_valid(spec)) return false;
  // The strip geometry without storing it: one strip at a time.
  const double length = polyline_length(spec);
  Cursor cursor(spec);
  Vec3 p_a = cursor.point(cursor.seek(0.0));
  for (std::size_t i = 0; i < spec.stations; ++i) {
    const Vec3 p_b =
        cursor.point(cursor.seek(length * parameter(spec.spacing, 2 * i + 2, spec.stations)));
    const Vec3 dl = p_b - p_a;
    const double d = dl.norm();
    if (!(d > 0.0) || !((dl / d).cross(Vec3::UnitX()).norm() > parallel_tolerance)) return false;
    p_a = p_b;
  }
  return true;
}

bool check_shape(const Section* sections, std::size_t count, std::size_t stations, Spacing spacing,
                 const char* element, Status& status) {
  // The geometry only: a lift slope of 1, no zero-lift angle or incidence (is_valid checks them to be
  // finite).
  const SurfaceSpec spec = {sections, count, stations, spacing, 1.0, 0.0, 0.0};
  if (is_valid(spec)) return true;
  status.fail(Status::shape_not_valid, element, "shape");
  return false;
}

void make_strips(const SurfaceSpec& spec, Strip* out) {
  if (spec.sections == 0 || spec.section_count < 2) {
    fill_nan(spec.stations, out);
    return;
  }
  if (!sections_valid(spec) || !build(spec, out)) fill_nan(spec.stations, out);
}

}  // namespace aero
}  // namespace worldc
