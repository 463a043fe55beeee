#include "perception/camera_rig_json.hpp"

#include <cmath>
#include <sstream>

#include "core/config_error.hpp"

namespace sd {
using nlohmann::json;

namespace {}

json CameraRigToJson(const CameraRig& rig) {
  json cams = json::array();
  for (const CameraSpec& c : rig.cameras)
    cams.push_back({{"name", c.name},
                    {"x", c.x},
                    {"y", c.y},
                    {"z", c.z},
                    {"yaw_deg", RadToDeg(c.yaw)},
                    {"pitch_deg", RadToDeg(c.pitch)},
                    {"fov_deg", RadToDeg(c.fov)},
                    {"width", c.width},
                    {"height", c.height}});
  return cams;
}

CameraRig CameraRigFromJson(const json& j, const std::string& source) {
  if (!j.is_array()) throw ConfigError(source, "cameras", "expected a list of cameras, got " + j.dump());
  CameraRig rig;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& c = j[i];
    CameraSpec s;
    try {
      s.name = c.at("name").get<std::string>();
      s.x = c.at("x").get<double>();
      s.y = c.at("y").get<double>();
      s.z = c.at("z").get<double>();
      s.yaw = DegToRad(c.at("yaw_deg").get<double>());
      s.pitch = DegToRad(c.at("pitch_deg").get<double>());
      s.fov = DegToRad(c.at("fov_deg").get<double>());
      s.width = c.at("width").get<int>();
      s.height = c.at("height").get<int>();
    } catch (const json::exception& e) {
      throw ConfigError(source, "cameras[" + std::to_string(i) + "]",
                        std::string("malformed camera record: ") + e.what(),
                        "each camera needs name, x, y, z, yaw_deg, pitch_deg, fov_deg, width, height");
    }
    rig.cameras.push_back(s);
  }
  return rig;
}

std::string DescribeRigDifference(const CameraRig& a, const CameraRig& b) {
  std::ostringstream os;
  if (a.cameras.size() != b.cameras.size()) {
    os << a.cameras.size() << " cameras vs " << b.cameras.size();
    return os.str();
  }
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    const CameraSpec &p = a.cameras[i], &q = b.cameras[i];
    auto diff = [&](const char* key, double u, double v, double tol) {
      if (std::abs(u - v) > tol && os.tellp() == 0)
        os << "camera " << i << " (" << p.name << "): " << key << " " << u << " vs " << v;
    };
    if (p.name != q.name) os << "camera " << i << ": name " << p.name << " vs " << q.name;
    diff("x", p.x, q.x, 1e-3);
    diff("y", p.y, q.y, 1e-3);
    diff("z", p.z, q.z, 1e-3);
    diff("yaw_deg", RadToDeg(p.yaw), RadToDeg(q.yaw), 0.01);
    diff("pitch_deg", RadToDeg(p.pitch), RadToDeg(q.pitch), 0.01);
    diff("fov_deg", RadToDeg(p.fov), RadToDeg(q.fov), 0.01);
    diff("width", p.width, q.width, 0.5);
    diff("height", p.height, q.height, 0.5);
    if (os.tellp() != 0) return os.str();
  }
  return "";
}

}  // namespace sd

#include "perception/dataset/dataset_frame.hpp"

namespace sd {

CameraRig EpisodeCameraRig(const EpisodeMeta& meta, const std::string& file) {
  if (!meta.camera_rig.empty()) {
    json j;
    try {
      j = json::parse(meta.camera_rig);
    } catch (const json::exception& e) {
      throw ConfigError(file, "camera_rig", std::string("unreadable record: ") + e.what());
    }
    return CameraRigFromJson(j, file);
  }
  CameraRig rig = DefaultCameraRig();
  std::vector<std::string> names;
  for (auto& c : rig.cameras) {
    names.push_back(c.name);
    c.width = meta.camera_width;
    c.height = meta.camera_height;
  }
  if (names != meta.camera_names)
    throw ConfigError(file, "camera_names",
                      "the file records no camera rig and its cameras are not the default rig's (front, left, right)",
                      "re-collect the dataset with this sumodrive (it records the rig)");
  return rig;
}

}  // namespace sd
