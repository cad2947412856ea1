// Compiled, never run: every aero header together, as C++98 with -pedantic -Wall -Wextra -Werror
// (see CMakeLists.txt), used the way generated code uses them: static const Section arrays
// (aggregate-initialised PODs, no dynamic initialisation), one LiftingLine member per aero element
// constructed in the initialiser list, per-step winds computed at strip(i).control_point into a
// member array, and the results read back.
#include <cstddef>

#include <worldc/aero/lifting_line.hpp>
#include <worldc/aero/planform.hpp>
#include <worldc/screw.hpp>

namespace {

const worldc::aero::Section wing_sections[] = {{{0.25, -5.0, -0.2}, 0.8, -0.03},
                                               {{0.0, 0.0, 0.0}, 1.6, 0.0},
                                               {{0.25, 5.0, -0.2}, 0.8, -0.03}};
const worldc::aero::Section tail_sections[] = {{{-4.0, -1.5, -0.5}, 0.7, -0.02},
                                               {{-4.0, 1.5, -0.5}, 0.7, -0.02}};
const worldc::aero::SurfaceSpec surfaces[] = {
    {wing_sections, 3, worldc::aero::default_stations, worldc::aero::cosine, 6.0, -0.035, 0.01},
    {tail_sections, 2, 20, worldc::aero::cosine, 5.5, 0.0, 0.0}};

// The typedef trick for a compile-time assertion in C++98: Section stays a POD of five doubles.
typedef char section_is_five_doubles[sizeof(worldc::aero::Section) == 5 * sizeof(double) ? 1 : -1];

class AeroElement {
public:
  AeroElement() : line_(surfaces, 2, worldc::aero::aligned_wake) {}

  worldc::Wrench step(const worldc::Twist& motion, double density) {
    for (std::size_t i = 0; i < line_.size() && i < max_strips; ++i) {
      const worldc::Vec3& p = line_.strip(i).control_point;
      wind_[i] = worldc::Vec3(0.0, 0.0, 0.1 * p.y());
    }
    line_.step(wind_, motion, density);
    return line_.delta();
  }

  double alpha_effective(std::size_t i) const {
    return line_.full().alpha_effective(static_cast<Eigen::Index>(i));
  }

private:
  static const std::size_t max_strips = 60;
  worldc::aero::LiftingLine line_;
  worldc::Vec3 wind_[max_strips];
};

}  // namespace

double worldc_aero_headers_cxx98(double x);
double worldc_aero_headers_cxx98(double x) {
  AeroElement element;
  const worldc::Wrench d =
      element.step(worldc::Twist(worldc::Vec3::Zero(), worldc::Vec3(50.0, 0.0, x)), 1.2);
  worldc::aero::SurfaceSpec one = surfaces[1];
  one.stations = 1;
  worldc::aero::Strip strip;
  worldc::aero::make_strips(one, &strip);
  return d.force.z() + element.alpha_effective(0) + strip.area +
         (worldc::aero::is_valid(surfaces[0]) ? 1.0 : 0.0) +
         worldc::aero::horseshoe_velocity(worldc::Vec3(x, 0.0, 0.0), worldc::Vec3(0.0, -1.0, 0.0),
                                          worldc::Vec3(0.0, 1.0, 0.0), -worldc::Vec3::UnitX())
             .z();
}
