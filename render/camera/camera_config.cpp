#include "render/camera/camera_config.hpp"

#include <cmath>

#include "core/config_error.hpp"

namespace sd {

DetailLevel ParseDetailLevel(const std::string& v, const std::string& file, const std::string& key) {
  if (v == "low") return DetailLevel::Low;
  if (v == "medium") return DetailLevel::Medium;
  if (v == "high") return DetailLevel::High;
  throw ConfigError(file, key, "unknown detail level '" + v + "'", "use low, medium or high");
}

LightPlacement ParseLightPlacement(const std::string& v, const std::string& file, const std::string& key) {
  if (v == "near_side") return LightPlacement::NearSide;
  if (v == "far_side") return LightPlacement::FarSide;
  throw ConfigError(file, key, "unknown traffic-light placement '" + v + "'",
                    "use near_side (at the stop line) or far_side (across the junction)");
}

const char* ToString(DetailLevel d) {
  switch (d) {
    case DetailLevel::Low:
      return "low";
    case DetailLevel::Medium:
      return "medium";
    default:
      return "high";
  }
}

double DrawDistance(const CameraConfig& c) {
  if (c.draw_distance > 0) return c.draw_distance;
  return c.detail == DetailLevel::Low ? 90.0 : c.detail == DetailLevel::Medium ? 120.0 : 200.0;
}

double DetailDistance(const CameraConfig& c) {
  if (c.detail_distance > 0) return c.detail_distance;
  return c.detail == DetailLevel::Low ? 45.0 : c.detail == DetailLevel::Medium ? 60.0 : 100.0;
}

void ValidateCameraConfig(const CameraConfig& c, const std::string& file) {
  if (c.rig.cameras.empty()) throw ConfigError(file, "cameras.rig", "expected at least one camera");
  for (const CameraSpec& cam : c.rig.cameras) {
    const std::string key = "cameras.rig." + cam.name;
    if (cam.width < 8 || cam.height < 8 || cam.width > 4096 || cam.height > 4096)
      throw ConfigError(file, key + ".width", "image size must be 8..4096 px", "e.g. width: 320, height: 160");
    if (!(cam.fov > 1e-3 && cam.fov < kPi - 1e-3))
      throw ConfigError(file, key + ".fov_deg", "horizontal field of view must be in (0, 180) degrees",
                        "e.g. fov_deg: 100");
    if (!std::isfinite(cam.x + cam.y + cam.z + cam.yaw + cam.pitch))
      throw ConfigError(file, key, "mounting values must be finite numbers");
    if (cam.width != c.rig.cameras.front().width || cam.height != c.rig.cameras.front().height)
      throw ConfigError(file, key + ".width", "all cameras of a rig must have the same image size",
                        "give every camera the same width and height");
  }
  if (c.every_ticks < 1) throw ConfigError(file, "cameras.every_ticks", "expected an integer >= 1", "1 = every tick");
  if (c.draw_distance < 0 || c.draw_distance > 2000)
    throw ConfigError(file, "cameras.draw_distance", "expected 0 (by detail) or a distance up to 2000 m");
  if (c.detail_distance < 0 || c.detail_distance > 2000)
    throw ConfigError(file, "cameras.detail_distance", "expected 0 (by detail) or a distance up to 2000 m");
  if (!(c.near_plane > 0.01 && c.near_plane < 5))
    throw ConfigError(file, "cameras.near_plane", "expected a near clip distance in (0.01, 5) m");
}

}  // namespace sd
