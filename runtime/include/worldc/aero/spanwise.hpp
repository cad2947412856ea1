/**
 * \file worldc/aero/spanwise.hpp
 * \brief A spanwise distribution of one lifting surface: one value per strip.
 *
 * Strip i of a surface of N strips is numbered from the surface's first
 * section (for a wing, the left tip) to its last.  station(i) is the strip's
 * control point in the coordinates of the aero element that holds the
 * surface [m]; value(i) is what the query names (circulation [m^2/s], local
 * angle of attack [rad]).  `Surface` is the generated tag of the surface, so
 * that distributions of two surfaces cannot be mixed up.  Fixed size, no
 * heap: a copy is N values and N points.
 **********************************************************************/

#ifndef WORLDC_AERO_SPANWISE_HPP
#define WORLDC_AERO_SPANWISE_HPP

#include <cstddef>

#include <worldc/types.hpp>

namespace worldc {
namespace aero {

template <class Surface, std::size_t N>
class Spanwise {
public:
    Spanwise()
    {
        for (std::size_t i = 0; i < N; ++i) {
            station_[i] = Vec3::Zero();
            value_[i] = 0.0;
        }
    }

    static std::size_t size() { return N; }
    double value(std::size_t i) const { return value_[i]; }
    const Vec3& station(std::size_t i) const { return station_[i]; }

    void set(std::size_t i, const Vec3& station, double value)
    {
        station_[i] = station;
        value_[i] = value;
    }

private:
    Vec3 station_[N];
    double value_[N];
};

}  // namespace aero
}  // namespace worldc

#endif  // WORLDC_AERO_SPANWISE_HPP
