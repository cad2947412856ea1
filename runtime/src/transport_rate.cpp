// The transport rate of a local NED frame over the WGS-84 ellipsoid.
#include <worldc/transport_rate.hpp>

#include <cmath>

#include <worldc/geodesy.hpp>

namespace worldc {

// omega = ( v_e / (N + h), -v_n / (M + h), -v_e tan(lat) / (N + h) ).
Vec3 transport_rate(double latitude, double height, double v_north, double v_east) {
  const double n_plus_h = prime_vertical_radius(latitude) + height;
  const double m_plus_h = meridian_radius(latitude) + height;
  const double east_over_n = v_east / n_plus_h;
  return Vec3(east_over_n, -v_north / m_plus_h, -east_over_n * std::tan(latitude));
}

// v = ( (M + h) lat', (N + h) cos(lat) lon', -h' ).
Vec3 ned_velocity_from_geodetic_rates(double latitude, double height, const GeodeticRates& rates) {
  return Vec3((meridian_radius(latitude) + height) * rates.latitude_rate,
              (prime_vertical_radius(latitude) + height) * std::cos(latitude) * rates.longitude_rate,
              -rates.height_rate);
}

void ned_velocity_from_geodetic_rates(double latitude, double height, const GeodeticRates& rates, Vec3& v_ned) {
  v_ned = ned_velocity_from_geodetic_rates(latitude, height, rates);
}

}  // namespace worldc
