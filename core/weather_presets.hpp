// Weather presets: CARLA-like named conditions (ClearNoon, CloudySunset, HardRainNoon,
// ClearNight, ...) as sd::Weather values (sun altitude/azimuth in rad, the rest in [0, 1]), and
// WeatherConfig, the scenario's choice of preset and drift (core/dynamic_weather.hpp). The
// scenario sets WorldState::weather from these.
#pragma once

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

}  // namespace sd
