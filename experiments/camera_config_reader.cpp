#include "experiments/camera_config_reader.hpp"

#include "core/config_error.hpp"

namespace sd {
namespace {}  // namespace

void ReadCameraConfig(YamlReader& y, CameraConfig& c) {
  if (!y.Has("cameras")) return;
  c.enabled = true;
  y.Read("cameras.enabled", c.enabled);
  std::string s;
  if (y.Read("cameras.detail", s)) c.detail = ParseDetailLevel(s, y.file(), "cameras.detail");
  if (y.Read("cameras.lights", s)) c.lights = ParseLightPlacement(s, y.file(), "cameras.lights");
  y.Read("cameras.depth", c.depth);
  y.Read("cameras.semantic", c.semantic);
  y.Read("cameras.every_ticks", c.every_ticks);
  y.Read("cameras.draw_distance", c.draw_distance);
  y.Read("cameras.detail_distance", c.detail_distance);
  y.Read("cameras.near_plane", c.near_plane);
  int seed = static_cast<int>(c.scenery_seed);
  if (y.Read("cameras.scenery_seed", seed)) {
    if (seed < 0) throw ConfigError(y.file(), "cameras.scenery_seed", "expected an integer >= 0");
    c.scenery_seed = static_cast<std::uint64_t>(seed);
  }
  const std::vector<std::string> names = y.Keys("cameras.rig");
  if (!names.empty()) {
    c.rig.cameras.clear();
    for (const std::string& name : names) {
      const std::string k = "cameras.rig." + name;
      CameraSpec cam;
      cam.name = name;
      if (y.Keys(k).empty()) {
        y.Consume(k);  // `name: {}`: all defaults
      } else {
        y.Read(k + ".x", cam.x);
        y.Read(k + ".y", cam.y);
        y.Read(k + ".z", cam.z);
        double deg = 0;
        if (y.Read(k + ".yaw_deg", deg)) cam.yaw = DegToRad(deg);
        if (y.Read(k + ".pitch_deg", deg)) cam.pitch = DegToRad(deg);
        if (y.Read(k + ".fov_deg", deg)) cam.fov = DegToRad(deg);
        y.Read(k + ".width", cam.width);
        y.Read(k + ".height", cam.height);
      }
      c.rig.cameras.push_back(cam);
    }
  }
  ValidateCameraConfig(c, y.file());
}

void ReadWeatherConfig(YamlReader& y, WeatherConfig& w) {
  if (!y.Has("weather")) return;
  y.Read("weather.preset", w.preset);
  y.Read("weather.dynamic", w.dynamic);
  y.Read("weather.speed", w.speed);
  WeatherPreset(w.preset, y.file(), "weather.preset");
  if (!(w.speed >= 0 && w.speed <= 1000))
    throw ConfigError(y.file(), "weather.speed", "expected a drift rate in [0, 1000]", "1 = a storm cycle per ~10 min");
}

}  // namespace sd
