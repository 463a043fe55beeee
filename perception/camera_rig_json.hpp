// Camera rig <-> JSON: the record of a rig that datasets and camera-model checkpoints keep, so
// a model is only run on the cameras it was trained for. Angles are stored in degrees (keys
// ending in _deg, as in configs), positions in metres (ego frame), sizes in pixels.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "render/camera/camera_rig.hpp"

namespace sd {

nlohmann::json CameraRigToJson(const CameraRig& rig);
// Throws ConfigError naming `source` and the key on a malformed record.
CameraRig CameraRigFromJson(const nlohmann::json& j, const std::string& source);
// "" when the rigs agree (positions within 1 mm, angles within 0.01 deg), else what differs,
// e.g. "camera 1 (left): yaw_deg 60 vs 45".
std::string DescribeRigDifference(const CameraRig& a, const CameraRig& b);

}  // namespace sd

namespace sd {
struct EpisodeMeta;
// The rig an episode was recorded with: its `camera_rig` record, or for files written before
// the rig was recorded, SPEC.md's default rig at the file's image size (its camera names must be
// the default's, else ConfigError naming `file`).
CameraRig EpisodeCameraRig(const EpisodeMeta& meta, const std::string& file);
}  // namespace sd
