#include "render/camera/weather_presets.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_error.hpp"
#include "core/geometry.hpp"

namespace sd {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Preset {
  const char* name;
  double cloud, rain, wet, fog, altitude_deg;
};

// Cloud / rain / wetness / fog in [0, 1] and sun altitude; CARLA's values scaled from 0..100.
constexpr Preset kPresets[] = {
    {"ClearNoon", 0.05, 0.0, 0.0, 0.0, 75},       {"CloudyNoon", 0.8, 0.0, 0.0, 0.05, 75},
    {"WetNoon", 0.05, 0.0, 0.5, 0.0, 75},         {"WetCloudyNoon", 0.8, 0.0, 0.5, 0.05, 75},
    {"SoftRainNoon", 0.7, 0.15, 0.5, 0.1, 75},    {"MidRainyNoon", 0.8, 0.3, 0.6, 0.15, 75},
    {"HardRainNoon", 1.0, 1.0, 0.9, 0.3, 75},     {"ClearSunset", 0.05, 0.0, 0.0, 0.0, 15},
    {"CloudySunset", 0.8, 0.0, 0.0, 0.05, 15},    {"WetSunset", 0.05, 0.0, 0.5, 0.0, 15},
    {"WetCloudySunset", 0.8, 0.0, 0.5, 0.05, 15}, {"SoftRainSunset", 0.7, 0.15, 0.5, 0.1, 15},
    {"MidRainSunset", 0.8, 0.3, 0.6, 0.15, 15},   {"HardRainSunset", 1.0, 1.0, 0.9, 0.3, 15},
    {"ClearNight", 0.05, 0.0, 0.0, 0.0, -30},     {"CloudyNight", 0.8, 0.0, 0.0, 0.05, -30},
    {"WetNight", 0.05, 0.0, 0.5, 0.0, -30},       {"HardRainNight", 1.0, 1.0, 0.9, 0.3, -30},
    {"FoggyNoon", 0.6, 0.0, 0.1, 0.7, 75},        {"DustyDusk", 0.3, 0.0, 0.0, 0.2, 2},
};

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

const std::vector<std::string>& WeatherPresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Preset& p : kPresets) v.emplace_back(p.name);
    return v;
  }();
  return names;
}

Weather WeatherPreset(const std::string& name, const std::string& file, const std::string& key) {
  for (const Preset& p : kPresets) {
    if (name != p.name) continue;
    Weather w;
    w.cloudiness = p.cloud;
    w.precipitation = p.rain;
    w.wetness = p.wet;
    w.fog_density = p.fog;
    w.sun_altitude = p.altitude_deg * kDeg;
    w.sun_azimuth = 35.0 * kDeg;  // from east, CCW (the sun stands in the south-east-ish sky)
    return w;
  }
  std::string all;
  for (const std::string& n : WeatherPresetNames()) all += (all.empty() ? "" : ", ") + n;
  throw ConfigError(file, key, "unknown weather preset '" + name + "'", "use one of " + all);
}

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
  w.sun_altitude = std::clamp(start_.sun_altitude + 0.6 * std::sin(sun_rate_ * 0.5 * s), -30 * kDeg, 85 * kDeg);
  const double storm = std::sin(storm_phase_ + storm_rate_ * s);  // -1 calm .. 1 storm
  w.cloudiness = Clamp01(start_.cloudiness + 0.6 * std::max(storm, -0.3));
  w.precipitation = Clamp01(start_.precipitation + std::max(0.0, storm - 0.3) * 1.2);
  w.wetness = Clamp01(std::max(start_.wetness, w.precipitation * 1.2));
  w.fog_density = Clamp01(start_.fog_density + 0.15 * std::max(0.0, std::sin(fog_phase_ + 0.5 * storm_rate_ * s)));
  return w;
}

}  // namespace sd
