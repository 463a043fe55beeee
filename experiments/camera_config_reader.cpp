#include "experiments/camera_config_reader.hpp"

#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {
namespace {

// Reads `key` into `value` when given; finite and in [lo, hi] ((lo, hi] when `open_lo`).
void ReadNumber(YamlReader& y, const std::string& key, double& value, double lo, double hi, const char* unit,
                bool open_lo = false) {
  if (y.Read(key, value)) CheckRange(y.file(), key, value, lo, hi, unit, open_lo);
}

void ReadInteger(YamlReader& y, const std::string& key, int& value, int lo, int hi, const char* unit) {
  if (y.Read(key, value)) CheckRange(y.file(), key, value, lo, hi, unit);
}

// An angle key in degrees (ranged), stored in rad.
void ReadDegrees(YamlReader& y, const std::string& key, double& rad, double lo, double hi, bool open_lo = false) {
  double deg = 0;
  if (!y.Read(key, deg)) return;
  CheckRange(y.file(), key, deg, lo, hi, "deg", open_lo);
  rad = DegToRad(deg);
}

// `cameras.rig.<name>`: mounting in the ego frame (m, x forward, y left, z up) and image size.
CameraSpec ReadCamera(YamlReader& y, const std::string& name) {
  const std::string k = "cameras.rig." + name;
  CameraSpec cam;
  cam.name = name;
  if (y.Keys(k).empty()) {
    y.Consume(k);  // `name: {}`: all defaults
    return cam;
  }
  ReadNumber(y, k + ".x", cam.x, -20, 20, "m");
  ReadNumber(y, k + ".y", cam.y, -20, 20, "m");
  ReadNumber(y, k + ".z", cam.z, 0, 20, "m");
  ReadDegrees(y, k + ".yaw_deg", cam.yaw, -360, 360);
  ReadDegrees(y, k + ".pitch_deg", cam.pitch, -90, 90);
  ReadDegrees(y, k + ".fov_deg", cam.fov, 0, 179, true);
  ReadInteger(y, k + ".width", cam.width, 8, 4096, "px");
  ReadInteger(y, k + ".height", cam.height, 8, 4096, "px");
  return cam;
}

}  // namespace

void ReadCameraConfig(YamlReader& y, CameraConfig& c) {
  if (!y.Has("cameras")) return;
  c.enabled = true;
  y.Read("cameras.enabled", c.enabled);
  std::string s;
  if (y.Read("cameras.detail", s)) c.detail = ParseDetailLevel(s, y.file(), "cameras.detail");
  if (y.Read("cameras.lights", s)) c.lights = ParseLightPlacement(s, y.file(), "cameras.lights");
  y.Read("cameras.depth", c.depth);
  y.Read("cameras.semantic", c.semantic);
  ReadInteger(y, "cameras.every_ticks", c.every_ticks, 1, 1000, "ticks");
  ReadNumber(y, "cameras.draw_distance", c.draw_distance, 0, 2000, "m");
  ReadNumber(y, "cameras.detail_distance", c.detail_distance, 0, 2000, "m");
  ReadNumber(y, "cameras.near_plane", c.near_plane, 0.01, 4.99, "m", true);
  int seed = static_cast<int>(c.scenery_seed);
  if (y.Read("cameras.scenery_seed", seed)) {
    if (seed < 0)
      throw ConfigError(y.file(), "cameras.scenery_seed", "expected an integer >= 0, got " + std::to_string(seed));
    c.scenery_seed = static_cast<std::uint64_t>(seed);
  }
  const std::vector<std::string> names = y.Keys("cameras.rig");
  if (!names.empty()) {
    c.rig.cameras.clear();
    for (const std::string& name : names) c.rig.cameras.push_back(ReadCamera(y, name));
  }
  ValidateCameraConfig(c, y.file());
}

void ReadWeatherConfig(YamlReader& y, WeatherConfig& w) {
  if (!y.Has("weather")) return;
  y.Read("weather.preset", w.preset);
  y.Read("weather.dynamic", w.dynamic);
  ReadNumber(y, "weather.speed", w.speed, 0, 1000, "(drift rate: 1 = a storm cycle per ~10 min)");
  WeatherPreset(w.preset, y.file(), "weather.preset");
}

}  // namespace sd
