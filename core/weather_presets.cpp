#include "core/weather_presets.hpp"

#include "core/config_error.hpp"
#include "core/geometry.hpp"

namespace sd {
namespace {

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
    w.sun_altitude = DegToRad(p.altitude_deg);
    w.sun_azimuth = DegToRad(35.0);  // from east, CCW (the sun stands in the south-east-ish sky)
    return w;
  }
  std::string all;
  for (const std::string& n : WeatherPresetNames()) all += (all.empty() ? "" : ", ") + n;
  throw ConfigError(file, key, "unknown weather preset '" + name + "'", "use one of " + all);
}

}  // namespace sd
