// CameraView: where one rig camera looks from in a tick, as the camera renderer draws it: its
// rotation (camera frame -> map frame) and lens position (map frame, m), its horizontal view
// wedge (for culling tiles and actors, m) and its OpenGL view-projection (map frame relative to
// the scene origin -> clip space, depth planes near..far in m). Frames as in camera_rig.hpp.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "core/geometry.hpp"
#include "render/camera/camera_rig.hpp"

namespace sd {

// A horizontal view wedge: apex, direction, half angle, range.
struct ViewWedge {
  Vec2 apex;
  Vec2 n_left, n_right;  // outward normals of the two sides
  double range = 100;    // m
  // Whether a disc of `radius` m around `c` (map frame) may be inside.
  bool Sees(const Vec2& c, double radius) const {
    const Vec2 d = c - apex;
    return d.squaredNorm() <= (range + radius) * (range + radius) && d.dot(n_left) <= radius &&
           d.dot(n_right) <= radius;
  }
  // Whether the box `b` (map frame) may be inside.
  bool SeesBox(const Bounds& b) const {
    const Vec2 cs[4] = {b.min, {b.max.x(), b.min.y()}, b.max, {b.min.x(), b.max.y()}};
    bool out_l = true, out_r = true;
    for (const Vec2& c : cs) {
      out_l = out_l && (c - apex).dot(n_left) > 0;
      out_r = out_r && (c - apex).dot(n_right) > 0;
    }
    if (out_l || out_r) return false;
    const Vec2 q(std::clamp(apex.x(), b.min.x(), b.max.x()), std::clamp(apex.y(), b.min.y(), b.max.y()));
    return (q - apex).squaredNorm() <= range * range;
  }
};

struct CameraView {
  Eigen::Matrix3d rot;  // camera frame -> map frame
  Eigen::Vector3d pos;  // map frame
  ViewWedge wedge;
  Eigen::Matrix4f vp;  // scene-origin-relative map frame -> clip
};

// The ego's rotation (yaw about z): ego frame -> map frame.
Eigen::Matrix3d EgoRotation(double yaw);

// The view of `camera` mounted on the ego at `ego` (its rotation `ego_rot`, EgoRotation(ego.yaw)),
// with a wedge of `range` m and depth planes `near`..`far` m; `origin` is the scene origin.
CameraView MakeCameraView(const CameraSpec& camera, const Pose2& ego, const Eigen::Matrix3d& ego_rot,
                          const Vec2& origin, double range, double near, double far);

}  // namespace sd
