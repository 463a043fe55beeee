// CameraConfig: what the camera sensors render and how often (the `cameras:` config section):
// the rig, the detail level, the optional depth and semantic images, the traffic-light
// placement (near or far side of the junction), the draw distance, the scenery seed and the
// sensor rate on the co-simulation clock. Defaults are SPEC.md's three cameras every tick.
#pragma once

#include <cstdint>
#include <string>

#include "render/camera/camera_rig.hpp"

namespace sd {

// low: roads, markings, sidewalks, crossings, box buildings, lights, simple cars; medium: +
// trees, street lamps, wheels, articulated pedestrians; high: + furniture, facade windows,
// denser scenery and a longer draw distance.
enum class DetailLevel : std::uint8_t { Low, Medium, High };
// Near side: heads at the stop line (European); far side: across the junction (US).
enum class LightPlacement : std::uint8_t { NearSide, FarSide };

// Semantic classes of the per-class image (one byte per pixel).
namespace semantic {
constexpr std::uint8_t kNone = 0;  // sky
constexpr std::uint8_t kRoad = 1, kLaneMarking = 2, kSidewalk = 3, kCrossing = 4, kTerrain = 5;
constexpr std::uint8_t kBuilding = 6, kVegetation = 7, kPole = 8, kTrafficLight = 9, kVehicle = 10;
constexpr std::uint8_t kPedestrian = 11;
constexpr int kNumClasses = 12;
}  // namespace semantic

struct CameraConfig {
  bool enabled = false;  // DrivingEnv renders cameras into its observation
  CameraRig rig = DefaultCameraRig();
  DetailLevel detail = DetailLevel::Medium;
  LightPlacement lights = LightPlacement::NearSide;
  bool depth = false;              // also a float depth image (m along the optical axis)
  bool semantic = false;           // also a per-class image (semantic::k*)
  int every_ticks = 1;             // sensor period on the co-simulation clock (1 = 10 Hz)
  double draw_distance = 0;        // m; 0 = by detail (low 90, medium 120, high 200)
  double detail_distance = 0;      // m, small things (markings, poles, trees, lights); 0 = by detail (45, 60, 100)
  double near_plane = 0.3;         // m
  std::uint64_t scenery_seed = 7;  // buildings, trees, colours (fixed per town, not per episode)
};

DetailLevel ParseDetailLevel(const std::string& value, const std::string& file, const std::string& key);
LightPlacement ParseLightPlacement(const std::string& value, const std::string& file, const std::string& key);
const char* ToString(DetailLevel d);
// Draw and detail distances in effect (m).
double DrawDistance(const CameraConfig& c);
double DetailDistance(const CameraConfig& c);
// ConfigError (file, key "cameras...") when a value is out of range.
void ValidateCameraConfig(const CameraConfig& c, const std::string& file);

}  // namespace sd
