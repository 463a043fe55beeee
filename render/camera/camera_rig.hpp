// CameraRig: the cameras mounted on the ego (SPEC.md "Sensors": three front cameras, yaw 0 and
// +-60 deg, horizontal FOV 100 deg, 320 x 160 px) and the pinhole model the renderer and the
// BEV predictor share. Frames:
//   ego frame    x forward, y left, z up; origin at the ego box centre on the ground (m)
//   camera frame OpenCV: x right, y down, z forward (optical axis), origin at the lens (m)
//   pixels       (u, v) continuous, pixel (col i, row j) covers [i, i+1) x [j, j+1), row 0 on top
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace sd {

// One camera's mounting and image size. Angles rad (config keys in degrees, *_deg).
struct CameraSpec {
  std::string name = "front";
  double x = 1.0, y = 0.0, z = 1.7;  // m, lens position in the ego frame
  double yaw = 0.0;                  // rad, + = to the left
  double pitch = 0.0;                // rad, + = up
  double fov = DegToRad(100.0);      // rad, horizontal field of view
  int width = 320, height = 160;     // px

  // 3x3 pinhole intrinsics K (square pixels, principal point at the image centre).
  Eigen::Matrix3d Intrinsics() const;
  // 4x4 rigid transform camera frame -> ego frame (p_ego = T * p_cam).
  Eigen::Matrix4d CameraToEgo() const;
  double vertical_fov() const;  // rad
};

struct CameraRig {
  std::vector<CameraSpec> cameras;
};

// SPEC.md's rig: front (yaw 0), left (+60 deg), right (-60 deg), FOV 100 deg, 320 x 160.
CameraRig DefaultCameraRig();

// Pixel (u, v) of a point given in the ego frame, or nullopt when it is behind the lens.
std::optional<Eigen::Vector2d> ProjectEgoPoint(const CameraSpec& camera, const Eigen::Vector3d& p_ego);
// The same for a map-frame point (x east, y north, z up) seen from the ego pose.
std::optional<Eigen::Vector2d> ProjectWorldPoint(const CameraSpec& camera, const Pose2& ego,
                                                 const Eigen::Vector3d& p_world);

}  // namespace sd
