#include "render/camera/camera_view.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace sd {
namespace {

// Horizontal half angle (rad) of the camera's frustum (from its corner rays) about its
// horizontal viewing direction yaw_c, for a camera whose rotation is `rot`.
double HorizontalHalfAngle(const CameraSpec& c, const Eigen::Matrix3d& rot, double yaw_c) {
  const Eigen::Matrix3d kinv = c.Intrinsics().inverse();
  double half = 0;
  for (double u : {0.0, static_cast<double>(c.width)})
    for (double r : {0.0, static_cast<double>(c.height)}) {
      const Eigen::Vector3d ray = rot * (kinv * Eigen::Vector3d(u, r, 1));
      const Vec2 hor(ray.x(), ray.y());
      const double along = hor.dot(Vec2(std::cos(yaw_c), std::sin(yaw_c)));
      half = along <= 1e-6
                 ? kPi / 2 - 0.01
                 : std::max(half, std::abs(std::atan2(hor.dot(Vec2(-std::sin(yaw_c), std::cos(yaw_c))), along)));
    }
  return half;
}

// OpenGL projection of the pinhole camera (image rows flipped: row 0 on top), depth near..far m.
Eigen::Matrix4d Projection(const CameraSpec& c, double near, double far) {
  const Eigen::Matrix3d k_m = c.Intrinsics();
  const double A = (far + near) / (far - near), B = -2.0 * far * near / (far - near);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2.0 * k_m(0, 0) / c.width;
  proj(0, 2) = 2.0 * k_m(0, 2) / c.width - 1.0;
  proj(1, 1) = 2.0 * k_m(1, 1) / c.height;
  proj(1, 2) = 2.0 * k_m(1, 2) / c.height - 1.0;
  proj(2, 2) = A;
  proj(2, 3) = B;
  proj(3, 2) = 1.0;
  return proj;
}

}  // namespace

Eigen::Matrix3d EgoRotation(double yaw) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d ego_rot;
  ego_rot << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return ego_rot;
}

CameraView MakeCameraView(const CameraSpec& c, const Pose2& ego, const Eigen::Matrix3d& ego_rot, const Vec2& o,
                          double range, double near, double far) {
  const Eigen::Matrix4d t = c.CameraToEgo();
  CameraView v;
  v.rot = ego_rot * t.block<3, 3>(0, 0);
  v.pos = Eigen::Vector3d(ego.x, ego.y, 0) + ego_rot * t.block<3, 1>(0, 3);
  const double yaw_c = std::atan2(v.rot(1, 2), v.rot(0, 2));
  const double half = std::min(HorizontalHalfAngle(c, v.rot, yaw_c) + DegToRad(2.0), kPi / 2 - 0.01);
  v.wedge.apex = Vec2(v.pos.x(), v.pos.y());
  v.wedge.n_left = Vec2(std::cos(yaw_c + half + kPi / 2), std::sin(yaw_c + half + kPi / 2));
  v.wedge.n_right = Vec2(std::cos(yaw_c - half - kPi / 2), std::sin(yaw_c - half - kPi / 2));
  v.wedge.range = range;
  // View-projection in double, then float.
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<3, 3>(0, 0) = v.rot.transpose();
  view.block<3, 1>(0, 3) = v.rot.transpose() * (Eigen::Vector3d(o.x(), o.y(), 0) - v.pos);
  v.vp = (Projection(c, near, far) * view).cast<float>();
  return v;
}

}  // namespace sd
