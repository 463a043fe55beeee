// DynamicWeather: a seeded drift of sun and storm during an episode (after CARLA's
// dynamic_weather.py), from a start Weather (e.g. a preset, core/weather_presets.hpp) over the
// co-simulation clock (s since the episode start). Sun altitude/azimuth in rad, the rest in
// [0, 1]. The scenario sets WorldState::weather from it.
#pragma once

#include <cstdint>

#include "core/world_state.hpp"

namespace sd {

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
