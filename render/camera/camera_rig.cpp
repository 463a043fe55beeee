#include "render/camera/camera_rig.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace sd {

Eigen::Matrix3d CameraSpec::Intrinsics() const {
  const double f = 0.5 * width / std::tan(0.5 * fov);
  Eigen::Matrix3d k;
  k << f, 0, 0.5 * width, 0, f, 0.5 * height, 0, 0, 1;
  return k;
}

double CameraSpec::vertical_fov() const { return 2.0 * std::atan(std::tan(0.5 * fov) * height / width); }

Eigen::Matrix4d CameraSpec::CameraToEgo() const {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const Eigen::Vector3d fwd(cy * cp, sy * cp, sp);  // camera z
  const Eigen::Vector3d right(sy, -cy, 0);          // camera x
  const Eigen::Vector3d down = fwd.cross(right);    // camera y
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 1>(0, 0) = right;
  t.block<3, 1>(0, 1) = down;
  t.block<3, 1>(0, 2) = fwd;
  t.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, z);
  return t;
}

CameraRig DefaultCameraRig() {
  CameraRig rig;
  for (auto [name, yaw_deg] : {std::pair{"front", 0.0}, {"left", 60.0}, {"right", -60.0}}) {
    CameraSpec c;
    c.name = name;
    c.yaw = DegToRad(yaw_deg);
    rig.cameras.push_back(c);
  }
  return rig;
}

std::optional<Eigen::Vector2d> ProjectEgoPoint(const CameraSpec& camera, const Eigen::Vector3d& p_ego) {
  const Eigen::Matrix4d t = camera.CameraToEgo();
  const Eigen::Matrix3d r = t.block<3, 3>(0, 0);
  const Eigen::Vector3d p_cam = r.transpose() * (p_ego - t.block<3, 1>(0, 3));
  if (p_cam.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector3d uvw = camera.Intrinsics() * p_cam;
  return Eigen::Vector2d(uvw.x() / uvw.z(), uvw.y() / uvw.z());
}

std::optional<Eigen::Vector2d> ProjectWorldPoint(const CameraSpec& camera, const Pose2& ego,
                                                 const Eigen::Vector3d& p_world) {
  const Vec2 q = ToFrame(ego, Vec2(p_world.x(), p_world.y()));
  return ProjectEgoPoint(camera, Eigen::Vector3d(q.x(), q.y(), p_world.z()));
}

}  // namespace sd
