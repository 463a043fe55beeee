// Ego sensors with Gaussian noise drawn from the caller's generator. Normal deviates come
// from a local Box-Muller transform (not std::normal_distribution, whose output differs
// between standard libraries), so a seed gives the same readings on every platform.
#include "core/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace sd {

namespace {
// Uniform in (0, 1): 53 random bits, never exactly 0.
double Uniform(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

// N(0, std^2); draws nothing when std <= 0 so a noise-free sensor is exact.
double Gaussian(double std, std::mt19937_64& rng) {
  if (!(std > 0)) return 0.0;
  const double u1 = Uniform(rng), u2 = Uniform(rng);
  return std * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}
}  // namespace

GnssReading ReadGnss(const GeoReference& geo, const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng) {
  const double dx = Gaussian(noise.gnss_position_std, rng);  // m, east
  const double dy = Gaussian(noise.gnss_position_std, rng);  // m, north
  GnssReading r;
  r.geo = geo.ToGeo(Vec2(ego.pose.x + dx, ego.pose.y + dy));
  r.altitude = Gaussian(noise.gnss_altitude_std, rng);  // m, flat world at 0
  return r;
}

ImuReading ReadImu(const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng) {
  ImuReading r;
  r.accel_x = ego.ax + Gaussian(noise.accel_std, rng);
  r.accel_y = ego.ay + Gaussian(noise.accel_std, rng);
  r.accel_z = 9.81 + Gaussian(noise.accel_std, rng);
  r.gyro_z = ego.yaw_rate + Gaussian(noise.gyro_std, rng);
  r.compass = WrapAngle(ego.pose.yaw + Gaussian(noise.compass_std, rng));
  return r;
}

double ReadSpeedometer(const EgoState& ego, const SensorNoise& noise, std::mt19937_64& rng) {
  return std::max(0.0, ego.speed() + Gaussian(noise.speed_std, rng));  // m/s, never negative
}

}  // namespace sd
