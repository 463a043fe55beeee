// CameraView (render/camera/camera_view.hpp): the lens sits where the rig mounts it, a point
// on the optical axis lands at the image centre in clip space, and the wedge keeps what is
// ahead within range.
#include "render/camera/camera_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sd {
namespace {

TEST(CameraView, FrontCameraLooksAlongTheEgoHeading) {
  const CameraSpec c = DefaultCameraRig().cameras[0];
  const Pose2 ego{10.0, 5.0, 0.3};
  const Vec2 origin(4.0, -2.0);
  const CameraView v = MakeCameraView(c, ego, EgoRotation(ego.yaw), origin, 100.0, 0.1, 120.0);
  EXPECT_NEAR(v.pos.x(), ego.x + c.x * std::cos(ego.yaw) - c.y * std::sin(ego.yaw), 1e-9);
  EXPECT_NEAR(v.pos.y(), ego.y + c.x * std::sin(ego.yaw) + c.y * std::cos(ego.yaw), 1e-9);
  EXPECT_NEAR(v.pos.z(), c.z, 1e-9);
  // The optical axis (camera z) points along the heading.
  EXPECT_NEAR(v.rot(0, 2), std::cos(ego.yaw), 1e-9);
  EXPECT_NEAR(v.rot(1, 2), std::sin(ego.yaw), 1e-9);
  const Eigen::Vector3d ahead = v.pos + 20.0 * v.rot.col(2);
  const Eigen::Vector4f clip =
      v.vp * Eigen::Vector4f(static_cast<float>(ahead.x() - origin.x()), static_cast<float>(ahead.y() - origin.y()),
                             static_cast<float>(ahead.z()), 1.0f);
  EXPECT_NEAR(clip.x() / clip.w(), 0.0, 1e-4);
  EXPECT_NEAR(clip.y() / clip.w(), 0.0, 1e-4);
  EXPECT_GT(clip.w(), 0.0f);
  const Vec2 fwd(std::cos(ego.yaw), std::sin(ego.yaw));
  EXPECT_TRUE(v.wedge.Sees(Vec2(ahead.x(), ahead.y()), 0.5));
  EXPECT_FALSE(v.wedge.Sees(ego.position() - 20.0 * fwd, 0.5));   // behind
  EXPECT_FALSE(v.wedge.Sees(ego.position() + 150.0 * fwd, 1.0));  // beyond the range
  Bounds box;
  box.min = ego.position() + 30.0 * fwd - Vec2(1, 1);
  box.max = ego.position() + 30.0 * fwd + Vec2(1, 1);
  EXPECT_TRUE(v.wedge.SeesBox(box));
}

}  // namespace
}  // namespace sd
