#include "core/dynamic_weather.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/geometry.hpp"

namespace sd {
namespace {

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

DynamicWeather::DynamicWeather(const Weather& start, std::uint64_t seed, double speed) : start_(start), speed_(speed) {
  std::mt19937_64 rng(seed ^ 0x77ea74e5ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sun_rate_ = (0.5 + u(rng)) * 2 * kPi / 1800.0;  // rad/s of azimuth: a turn in about 30 min
  storm_phase_ = u(rng) * 2 * kPi;
  storm_rate_ = (0.7 + 0.6 * u(rng)) * 2 * kPi / 600.0;  // a storm cycle in about 10 min
  fog_phase_ = u(rng) * 2 * kPi;
}

Weather DynamicWeather::At(double t) const {
  const double s = t * speed_;
  Weather w = start_;
  w.sun_azimuth = start_.sun_azimuth + sun_rate_ * s;
  // Altitude swings between about -20 and 80 deg around the start, slowly.
  w.sun_altitude = std::clamp(start_.sun_altitude + 0.6 * std::sin(sun_rate_ * 0.5 * s), DegToRad(-30), DegToRad(85));
  const double storm = std::sin(storm_phase_ + storm_rate_ * s);  // -1 calm .. 1 storm
  w.cloudiness = Clamp01(start_.cloudiness + 0.6 * std::max(storm, -0.3));
  w.precipitation = Clamp01(start_.precipitation + std::max(0.0, storm - 0.3) * 1.2);
  w.wetness = Clamp01(std::max(start_.wetness, w.precipitation * 1.2));
  w.fog_density = Clamp01(start_.fog_density + 0.15 * std::max(0.0, std::sin(fog_phase_ + 0.5 * storm_rate_ * s)));
  return w;
}

}  // namespace sd
