// worldc::aero::LiftingLine: horseshoe influence, the linear lifting
// condition, the 3-D vortex lifting law and the full/average flows of one
// step (see worldc/aero/lifting_line.hpp for the equations).
#include <worldc/aero/lifting_line.hpp>

#include <cmath>

#include <worldc/status.hpp>

namespace worldc {
namespace aero {

namespace {

const double four_pi = 4.0 * pi;

/// u x r / (|r| (|r| - u.r)), the leg from a node to infinity along the unit
/// u at r = P - node (times 4 pi); 0 on the leg (the guard).  |r| - u.r is
/// computed as |u x r|^2 / (|r| + u.r) where u.r > 0, without cancellation.
Vec3 leg(const Vec3& u, const Vec3& r) {
  const double length = r.norm();
  const double along = u.dot(r);
  const Vec3 c = u.cross(r);
  const double q = along > 0.0 ? c.squaredNorm() / (length + along) : length - along;
  if (!(q > vortex_line_guard * length)) return Vec3::Zero();
  return c / (length * q);
}

/// (|r1| + |r2|) (r1 x r2) / (|r1| |r2| (|r1| |r2| + r1.r2)), the bound
/// segment A -> B at r1 = P - A, r2 = P - B (times 4 pi); 0 on the segment
/// (the guard).  r1 x r2 = (B - A) x r1 exactly in real arithmetic, computed
/// so without cancellation; |r1||r2| + r1.r2 = |r1 x r2|^2 / (|r1||r2| -
/// r1.r2) where r1.r2 < 0.
Vec3 bound(const Vec3& segment, const Vec3& r1, const Vec3& r2) {
  const double l1 = r1.norm(), l2 = r2.norm();
  const double l12 = l1 * l2, dot = r1.dot(r2);
  const Vec3 c = segment.cross(r1);
  const double q = dot < 0.0 ? c.squaredNorm() / (l12 - dot) : l12 + dot;
  if (!(q > vortex_line_guard * l12)) return Vec3::Zero();
  return ((l1 + l2) / (l12 * q)) * c;
}

}  // namespace

Vec3 horseshoe_velocity(const Vec3& point, const Vec3& node_a, const Vec3& node_b,
                        const Vec3& trailing) {
  const Vec3 r1 = point - node_a, r2 = point - node_b;
  return (leg(trailing, r2) + bound(node_b - node_a, r1, r2) - leg(trailing, r1)) / four_pi;
}

void Loads::resize(std::size_t n) {
  const Eigen::Index m = static_cast<Eigen::Index>(n);
  circulation.setZero(m);
  alpha.setZero(m);
  alpha_effective.setZero(m);
  speed.setZero(m);
  induced_velocity.setZero(3, m);
  wrench = Wrench::zero();
}

LiftingLine::LiftingLine(const SurfaceSpec* surfaces, std::size_t surface_count,
                         Influence influence)
    : strips_(),
      surfaces_(surfaces, surfaces + surface_count),
      offsets_(surface_count, 0),
      influence_(influence),
      trailing_(-Vec3::UnitX()),
      area_(0.0),
      influence_matrix_(),
      system_(),
      lu_(),
      rhs_(),
      flow_(),
      full_(),
      average_(),
      mean_wind_(Vec3::Zero()),
      mean_air_velocity_(Vec3::Zero()),
      density_(0.0) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < surface_count; ++k) n += surfaces[k].stations;
  Strip blank;
  blank.node_a = blank.node_b = blank.control_point = blank.span = blank.aft = blank.normal =
      Vec3::Zero();
  blank.chord = blank.twist = blank.section_twist = blank.lift_slope = blank.zero_lift_angle =
      blank.area = 0.0;
  strips_.assign(n, blank);
  std::size_t offset = 0;
  for (std::size_t k = 0; k < surface_count; ++k) {
    offsets_[k] = offset;
    if (surfaces[k].stations > 0) make_strips(surfaces[k], &strips_[offset]);
    offset += surfaces[k].stations;
    surfaces_[k].sections = 0;  // the caller's array need not outlive the constructor
  }
  for (std::size_t i = 0; i < n; ++i) area_ += strips_[i].area;

  const Eigen::Index m = static_cast<Eigen::Index>(n);
  influence_matrix_.setZero(3 * m, m);
  system_.setZero(m, m);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(m);
  rhs_.setZero(m);
  flow_.assign(n, Vec3::Zero());
  full_.resize(n);
  average_.resize(n);
  build_influence();
}

void LiftingLine::build_influence() {
  const std::size_t n = strips_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Strip& horseshoe = strips_[j];
    for (std::size_t i = 0; i < n; ++i) {
      const Strip& at = strips_[i];
      const Vec3 w = horseshoe_velocity(at.control_point, horseshoe.node_a, horseshoe.node_b,
                                        trailing_);
      const Eigen::Index r = static_cast<Eigen::Index>(3 * i);
      const Eigen::Index c = static_cast<Eigen::Index>(j);
      influence_matrix_(r, c) = w.x();
      influence_matrix_(r + 1, c) = w.y();
      influence_matrix_(r + 2, c) = w.z();
    }
  }
  build_system();
}

void LiftingLine::build_system() {
  const std::size_t n = strips_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Index c = static_cast<Eigen::Index>(j);
    for (std::size_t i = 0; i < n; ++i) {
      const Strip& at = strips_[i];
      const Eigen::Index r = static_cast<Eigen::Index>(3 * i);
      const Vec3 w(influence_matrix_(r, c), influence_matrix_(r + 1, c),
                   influence_matrix_(r + 2, c));
      const double k = 0.5 * at.chord * at.lift_slope;
      system_(static_cast<Eigen::Index>(i), c) = (i == j ? 1.0 : 0.0) - k * at.normal.dot(w);
    }
  }
  if (n > 0) lu_.compute(system_);
}

void LiftingLine::realign(const Vec3& trailing_direction) {
  const double length = trailing_direction.norm();
  if (is_finite(length) && length > 0.0)
    trailing_ = trailing_direction / length;
  else
    trailing_ = -Vec3::UnitX();
  build_influence();
}

void LiftingLine::reshape(std::size_t k, const Section* sections) {
  SurfaceSpec spec = surfaces_[k];
  spec.sections = sections;
  if (spec.stations > 0) make_strips(spec, &strips_[offsets_[k]]);
  area_ = 0.0;
  for (std::size_t i = 0; i < strips_.size(); ++i) area_ += strips_[i].area;
  build_influence();
}

void LiftingLine::set_lift(std::size_t k, double lift_slope, double zero_lift_angle,
                           double incidence) {
  SurfaceSpec& spec = surfaces_[k];
  const bool rebuild = lift_slope != spec.lift_slope;  // M holds the lift slopes, not the angles
  spec.lift_slope = lift_slope;
  spec.zero_lift_angle = zero_lift_angle;
  spec.incidence = incidence;
  const std::size_t end = offsets_[k] + spec.stations;
  for (std::size_t i = offsets_[k]; i < end; ++i) {
    Strip& s = strips_[i];
    s.lift_slope = lift_slope;
    s.zero_lift_angle = zero_lift_angle;
    s.twist = s.section_twist + incidence;
  }
  if (rebuild) build_system();
}

void LiftingLine::solve(const Vec3* air_velocity, double density, Loads& out) {
  const std::size_t n = strips_.size();
  out.resize(n);
  if (n == 0) return;
  for (std::size_t i = 0; i < n; ++i) {
    const Strip& s = strips_[i];
    const Vec3& v = air_velocity[i];
    const double va = v.dot(s.aft), vn = v.dot(s.normal);
    const double speed = std::sqrt(va * va + vn * vn);
    const double alpha = std::atan2(vn, va) + s.twist;
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    out.speed(k) = speed;
    out.alpha(k) = alpha;
    rhs_(k) = 0.5 * s.chord * s.lift_slope * speed * (alpha - s.zero_lift_angle);
  }
  out.circulation = lu_.solve(rhs_);
  Eigen::Map<Eigen::VectorXd> induced(out.induced_velocity.data(),
                                      static_cast<Eigen::Index>(3 * n));
  induced.noalias() = influence_matrix_ * out.circulation;

  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Strip& s = strips_[i];
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const Vec3 w = out.induced_velocity.col(k);
    const double speed = out.speed(k);
    out.alpha_effective(k) = speed > 0.0 ? out.alpha(k) + s.normal.dot(w) / speed : out.alpha(k);
    const Vec3 df =
        (density * out.circulation(k)) * (air_velocity[i] + w).cross(s.node_b - s.node_a);
    force += df;
    moment += s.control_point.cross(df);
  }
  out.wrench = Wrench(force, moment);
}

void LiftingLine::step(const Vec3* wind, const Twist& motion, double density) {
  const std::size_t n = strips_.size();
  Vec3 weighted = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) weighted += strips_[i].area * wind[i];
  mean_wind_ = area_ > 0.0 ? Vec3(weighted / area_) : Vec3(Vec3::Zero());
  mean_air_velocity_ = mean_wind_ - motion.linear;
  density_ = density;

  // Average flow first: its mean air velocity aligns the wake.
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 velocity = motion.linear + motion.angular.cross(strips_[i].control_point);
    flow_[i] = mean_wind_ - velocity;
    sum += flow_[i];
  }
  if (influence_ == aligned_wake) realign(sum);
  solve(n > 0 ? &flow_[0] : 0, density, average_);

  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 velocity = motion.linear + motion.angular.cross(strips_[i].control_point);
    flow_[i] = wind[i] - velocity;
  }
  solve(n > 0 ? &flow_[0] : 0, density, full_);
}

}  // namespace aero
}  // namespace worldc
