// Weather presets and dynamic weather: CARLA-like named conditions (ClearNoon, CloudySunset,
// HardRainNoon, ClearNight, ...) as sd::Weather values (sun altitude/azimuth in rad, the rest
// in [0, 1]), and DynamicWeather, a seeded drift of sun and storm during an episode (after
// CARLA's dynamic_weather.py). The scenario sets WorldState::weather from these.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/world_state.hpp"

namespace sd {

struct WeatherConfig {
  std::string preset = "ClearNoon";  // one of WeatherPresetNames()
  bool dynamic = false;              // drift sun and storm during the episode (seeded per episode)
  double speed = 1.0;                // dynamic drift rate (1 = about one storm cycle per 10 min)
};

// Names of the presets, in a fixed order.
const std::vector<std::string>& WeatherPresetNames();
// The preset's weather; throws ConfigError(file, key, ...) for an unknown name.
Weather WeatherPreset(const std::string& name, const std::string& file = "", const std::string& key = "weather.preset");

// Weather that drifts over the co-simulation clock from a start value. Deterministic in the seed.
class DynamicWeather {
 public:
  DynamicWeather(const Weather& start, std::uint64_t seed, double speed);
  // The weather at time t seconds since the episode start.
  Weather At(double t) const;

 private:
  Weather start_;
  double speed_ = 1, sun_rate_ = 0, storm_phase_ = 0, storm_rate_ = 0, fog_phase_ = 0;
};

}  // namespace sd
