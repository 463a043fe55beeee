// DynamicWeather (core/dynamic_weather.hpp): the drift starts at the start value, is the same
// for the same seed and stays in range.
#include "core/dynamic_weather.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/weather_presets.hpp"

namespace sd {
namespace {

TEST(WeatherPresets, DynamicWeatherDriftsDeterministically) {
  const Weather start = WeatherPreset("ClearNoon");
  const DynamicWeather a(start, 5, 1.0), b(start, 5, 1.0), c(start, 6, 1.0);
  EXPECT_EQ(a.At(0).sun_altitude, start.sun_altitude);
  EXPECT_EQ(a.At(300).cloudiness, b.At(300).cloudiness);
  EXPECT_NE(a.At(300).sun_azimuth, c.At(300).sun_azimuth);
  double max_cloud = 0;
  for (double t = 0; t < 1200; t += 10) {
    const Weather w = a.At(t);
    max_cloud = std::max(max_cloud, w.cloudiness);
    EXPECT_GE(w.precipitation, 0.0);
    EXPECT_LE(w.precipitation, 1.0);
  }
  EXPECT_GT(max_cloud, 0.3);
}

}  // namespace
}  // namespace sd
