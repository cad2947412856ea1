// Constructors of the runtime's plain structs as functions, so that C++98 code can build them inside
// an expression (aggregate initialisation needs a named variable). Arguments in SI units and radians.
#ifndef WORLDC_MAKE_HPP
#define WORLDC_MAKE_HPP

#include "worldc/types.hpp"

namespace worldc {

inline Cartesian cartesian(double x, double y, double z)
{
    Cartesian c = {x, y, z};
    return c;
}

inline Spherical spherical(double range, double azimuth, double elevation)
{
    Spherical s = {range, azimuth, elevation};
    return s;
}

inline SphericalPolar spherical_polar(double range, double polar_angle, double azimuth)
{
    SphericalPolar s = {range, polar_angle, azimuth};
    return s;
}

inline Cylindrical cylindrical(double radius, double azimuth, double z)
{
    Cylindrical c = {radius, azimuth, z};
    return c;
}

inline Geodetic geodetic(double latitude, double longitude, double height)
{
    Geodetic g = {latitude, longitude, height};
    return g;
}

inline Euler321 euler321(double yaw, double pitch, double roll)
{
    Euler321 e = {yaw, pitch, roll};
    return e;
}

inline Quaternion quaternion(double w, double x, double y, double z)
{
    Quaternion q = {w, x, y, z};
    return q;
}

}  // namespace worldc

#endif  // WORLDC_MAKE_HPP
