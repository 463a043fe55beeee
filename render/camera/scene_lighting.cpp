#include "render/camera/scene_lighting.hpp"

#include <algorithm>
#include <cmath>

namespace sd {
namespace {
float Smooth(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}
Eigen::Vector3f Mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) { return a + (b - a) * t; }
}  // namespace

SceneLighting LightingFor(const Weather& w) {
  SceneLighting l;
  const float alt = static_cast<float>(w.sun_altitude), az = static_cast<float>(w.sun_azimuth);
  l.sun_dir = Eigen::Vector3f(std::cos(alt) * std::cos(az), std::cos(alt) * std::sin(az), std::sin(alt));
  const float s = std::sin(alt);
  const float cloud = static_cast<float>(std::clamp(w.cloudiness, 0.0, 1.0));
  const float rain = static_cast<float>(std::clamp(w.precipitation, 0.0, 1.0));
  const float fog = static_cast<float>(std::clamp(w.fog_density, 0.0, 1.0));
  l.daylight = Smooth(-0.12f, 0.2f, s);
  const float high = Smooth(0.0f, 0.5f, s);  // 0 at the horizon (orange), 1 high (white)
  const float overcast = std::max(cloud, rain);
  const float gloom = 1.0f - 0.45f * rain - 0.2f * cloud;  // darker under heavy cloud and rain

  const Eigen::Vector3f sun_low(1.0f, 0.55f, 0.3f), sun_high(1.0f, 0.97f, 0.9f);
  l.sun_color = Mix(sun_low, sun_high, high) * (1.05f * Smooth(-0.02f, 0.12f, s) * (1.0f - 0.85f * overcast));

  const Eigen::Vector3f amb_day(0.42f, 0.46f, 0.55f), amb_dusk(0.38f, 0.3f, 0.32f), amb_night(0.035f, 0.04f, 0.07f);
  Eigen::Vector3f amb = Mix(amb_dusk, amb_day, high);
  amb = Mix(amb, Eigen::Vector3f(0.5f, 0.5f, 0.52f), 0.6f * overcast);  // diffuse grey sky light
  l.ambient = Mix(amb_night, amb * gloom, l.daylight);

  const Eigen::Vector3f zen_day(0.22f, 0.42f, 0.82f), hor_day(0.68f, 0.8f, 0.95f);
  const Eigen::Vector3f zen_dusk(0.25f, 0.3f, 0.55f), hor_dusk(0.98f, 0.58f, 0.32f);
  const Eigen::Vector3f zen_night(0.006f, 0.01f, 0.03f), hor_night(0.03f, 0.035f, 0.06f);
  const Eigen::Vector3f grey(0.62f, 0.64f, 0.67f);
  Eigen::Vector3f zen = Mix(zen_dusk, zen_day, high), hor = Mix(hor_dusk, hor_day, high);
  zen = Mix(zen, grey * 0.9f, 0.85f * overcast) * gloom;
  hor = Mix(hor, grey, 0.85f * overcast) * gloom;
  l.sky_zenith = Mix(zen_night, zen, l.daylight);
  l.sky_horizon = Mix(hor_night, hor, l.daylight);
  l.fog_color = l.sky_horizon;
  l.fog_density = 0.0025f + 0.05f * fog * fog + 0.012f * rain;
  l.wetness = static_cast<float>(std::clamp(std::max(w.wetness, w.precipitation), 0.0, 1.0));
  l.rain = rain;
  l.cloudiness = cloud;
  l.lamps = std::max(1.0f - Smooth(0.0f, 0.2f, s), 0.6f * Smooth(0.5f, 0.9f, rain));
  return l;
}

}  // namespace sd
