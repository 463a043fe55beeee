// SceneLighting: what the shaders need from the weather and time of day: sun direction and
// colour, ambient, sky gradient, fog (1/m), wet-road factor and whether lamps are on (night,
// dusk, heavy rain). Colours are linear RGB in [0, 1]; the direction is in the map frame (z up).
#pragma once

#include <Eigen/Core>

#include "core/world_state.hpp"

namespace sd {

struct SceneLighting {
  Eigen::Vector3f sun_dir{0, 0, 1};  // unit, towards the sun, map frame
  Eigen::Vector3f sun_color{1, 1, 1};
  Eigen::Vector3f ambient{0.4f, 0.4f, 0.45f};
  Eigen::Vector3f sky_zenith{0.25f, 0.45f, 0.85f}, sky_horizon{0.7f, 0.8f, 0.95f};
  Eigen::Vector3f fog_color{0.7f, 0.8f, 0.95f};
  float fog_density = 0.002f;  // 1/m (exponential fog)
  float wetness = 0;           // [0, 1]: darker road, sky reflection
  float rain = 0;              // [0, 1]: rain streaks
  float cloudiness = 0;        // [0, 1]
  float lamps = 0;             // [0, 1]: head and street lights strength
  float daylight = 1;          // [0, 1]
};

SceneLighting LightingFor(const Weather& weather);

}  // namespace sd
