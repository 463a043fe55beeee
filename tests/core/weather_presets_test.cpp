// Weather presets (core/weather_presets.hpp): the named conditions and the error for an
// unknown name.
#include "core/weather_presets.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"

namespace sd {
namespace {

TEST(WeatherPresets, NamedPresetsAndErrors) {
  EXPECT_GE(WeatherPresetNames().size(), 14u);
  const Weather noon = WeatherPreset("ClearNoon"), night = WeatherPreset("ClearNight");
  EXPECT_GT(noon.sun_altitude, 1.0);
  EXPECT_LT(night.sun_altitude, 0.0);
  EXPECT_GT(WeatherPreset("HardRainNoon").precipitation, 0.9);
  try {
    WeatherPreset("Sunny", "cfg.yaml", "weather.preset");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "weather.preset");
    EXPECT_NE(e.hint().find("ClearNoon"), std::string::npos);
  }
}

}  // namespace
}  // namespace sd
