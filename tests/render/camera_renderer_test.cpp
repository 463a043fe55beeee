#include "render/camera/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/config_error.hpp"
#include "core/weather_presets.hpp"
#include "render/bev/bev_rasterizer.hpp"
#include "tests/render/camera_test_scenes.hpp"

namespace sd {
namespace {

CameraConfig TestConfig() {
  CameraConfig c;
  c.enabled = true;
  c.depth = true;
  c.semantic = true;
  return c;
}

double MeanRgb(const CameraImages& im, int camera) {
  const std::uint8_t* p = im.rgb_of(camera);
  const std::size_t n = im.pixels() * 3;
  return std::accumulate(p, p + n, 0.0) / n;
}

TEST(CameraRig, DefaultRigFollowsSpec) {
  const CameraRig rig = DefaultCameraRig();
  ASSERT_EQ(rig.cameras.size(), 3u);
  EXPECT_NEAR(rig.cameras[1].yaw, 60 * kPi / 180, 1e-12);
  EXPECT_NEAR(rig.cameras[2].yaw, -60 * kPi / 180, 1e-12);
  const CameraSpec& c = rig.cameras[0];
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 160);
  const Eigen::Matrix3d k = c.Intrinsics();
  EXPECT_NEAR(k(0, 0), 160.0 / std::tan(50 * kPi / 180), 1e-9);
  EXPECT_NEAR(k(0, 2), 160.0, 1e-12);
  EXPECT_NEAR(k(1, 2), 80.0, 1e-12);
  // Extrinsics: camera z is the ego's forward for the front camera, x its right, y down.
  const Eigen::Matrix4d t = c.CameraToEgo();
  EXPECT_NEAR(t(0, 2), 1.0, 1e-12);
  EXPECT_NEAR(t(1, 0), -1.0, 1e-12);
  EXPECT_NEAR(t(2, 1), -1.0, 1e-12);
  // The left camera looks to +y.
  EXPECT_NEAR(rig.cameras[1].CameraToEgo()(1, 2), std::sin(60 * kPi / 180), 1e-12);
  // A point on the optical axis lands on the principal point; one to the left, left of it.
  const auto centre = ProjectEgoPoint(c, Eigen::Vector3d(11, 0, c.z));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 160, 1e-9);
  EXPECT_NEAR(centre->y(), 80, 1e-9);
  EXPECT_LT(ProjectEgoPoint(c, Eigen::Vector3d(11, 2, c.z))->x(), 160);
  EXPECT_FALSE(ProjectEgoPoint(c, Eigen::Vector3d(-5, 0, 1)));
}

TEST(CameraRenderer, DepthOfTheRoadAgreesWithTheIntrinsics) {
  const RoadMap map = test::SignalRoad();
  CameraRenderer r(map, TestConfig());
  EXPECT_FALSE(r.gl_version().empty());
  WorldState w = test::EgoBefore(map, 60);
  CameraImages im;
  r.Render(w, im);
  const CameraSpec& cam = r.config().rig.cameras[0];
  const Eigen::Matrix3d kinv = cam.Intrinsics().inverse();
  const Eigen::Matrix4d t = cam.CameraToEgo();
  int checked = 0;
  for (int v = 100; v < im.height; v += 7)
    for (int u = 100; u < 220; u += 9) {
      if (im.semantic_of(0)[v * im.width + u] != semantic::kRoad) continue;
      const double d = im.depth_of(0)[v * im.width + u];
      // Unproject the pixel centre: back on the road plane (z = 0) within 2 cm...
      const Eigen::Vector3d p_cam = d * (kinv * Eigen::Vector3d(u + 0.5, v + 0.5, 1));
      const Eigen::Vector3d p_ego = t.block<3, 3>(0, 0) * p_cam + t.block<3, 1>(0, 3);
      EXPECT_NEAR(p_ego.z(), 0.0, 0.02) << u << "," << v;
      // ... and projecting that point again gives the pixel within a pixel.
      const auto uv = ProjectEgoPoint(cam, Eigen::Vector3d(p_ego.x(), p_ego.y(), 0));
      ASSERT_TRUE(uv);
      EXPECT_LT((*uv - Eigen::Vector2d(u + 0.5, v + 0.5)).norm(), 1.0);
      ++checked;
    }
  EXPECT_GT(checked, 20);
}

TEST(CameraRenderer, VehicleAheadAppearsWhereProjectedInCameraAndBev) {
  const RoadMap map = test::SignalRoad();
  CameraRenderer r(map, TestConfig());
  WorldState w = test::EgoBefore(map, 60);
  Actor car = test::MakeActor(7, ActorKind::Vehicle, w.ego.pose.position() + Vec2(10, 0), 0, 4.5, 1.8);
  w.actors.push_back(car);
  CameraImages im;
  r.Render(w, im);
  const CameraSpec& cam = r.config().rig.cameras[0];
  // Rear face corners at body height (above the wheels): the silhouette's columns in that row.
  const double x_rear = 10 - 2.25, z = 0.6;
  const auto left = ProjectEgoPoint(cam, Eigen::Vector3d(x_rear, 0.9, z));
  const auto right = ProjectEgoPoint(cam, Eigen::Vector3d(x_rear, -0.9, z));
  ASSERT_TRUE(left && right);
  const int row = static_cast<int>(left->y());
  int first = -1, last = -1;
  for (int u = 0; u < im.width; ++u)
    if (im.semantic_of(0)[row * im.width + u] == semantic::kVehicle) {
      if (first < 0) first = u;
      last = u;
    }
  ASSERT_GE(first, 0) << "no vehicle pixels in row " << row;
  EXPECT_NEAR(first, left->x(), 1.0);
  EXPECT_NEAR(last + 1, right->x(), 1.0);
  // The side cameras do not see it; the BEV puts it 10 m ahead of the ego (50 px above).
  for (int k = 1; k < 3; ++k) {
    const std::uint8_t* s = im.semantic_of(k);
    EXPECT_EQ(std::count(s, s + im.pixels(), semantic::kVehicle), 0) << "camera " << k;
  }
  BevRasterizer bev(map);
  TickContext ctx;
  ctx.map = &map;
  ctx.world = &w;
  std::vector<std::uint8_t> planes(bev::kNumPlanes * 192 * 192);
  bev.Observe(ctx);
  bev.Render(ctx, planes.data());
  const cv::Point2f px = WorldToPixel(bev.spec(), w.ego.pose, car.center);
  EXPECT_NEAR(px.x, 96, 1e-3);
  EXPECT_NEAR(px.y, 152 - 50, 1e-3);
  const std::uint8_t* current = planes.data() + (bev::kVehicles + 3) * 192 * 192;
  EXPECT_EQ(current[static_cast<int>(px.y) * 192 + static_cast<int>(px.x)], 255);
  // Both agree on the lateral side: the car is centred in the camera and in the BEV.
  EXPECT_NEAR(0.5 * (first + last + 1), cam.Intrinsics()(0, 2), 1.5);
}

TEST(CameraRenderer, RedHeadShowsRedWhereProjected) {
  const RoadMap map = test::SignalRoad();
  CameraRenderer r(map, TestConfig());
  const std::vector<SignalHead> heads = BuildStaticScene(map, TestConfig()).heads;  // what the renderer draws
  ASSERT_FALSE(heads.empty());
  WorldState w = test::EgoBefore(map, 25);
  const CameraSpec& cam = r.config().rig.cameras[0];
  CameraImages im;
  for (SignalState state : {SignalState::Red, SignalState::Green}) {
    w.stop_lines[0] = state;
    r.Render(w, im);
    int seen = 0;
    for (const SignalHead& head : heads) {
      const auto red = ProjectWorldPoint(cam, w.ego.pose, head.red);
      const auto green = ProjectWorldPoint(cam, w.ego.pose, head.green);
      if (!red || red->x() < 1 || red->x() >= im.width - 1 || red->y() < 1 || red->y() >= im.height - 1) continue;
      const std::uint8_t* pr = im.rgb_of(0) + (static_cast<int>(red->y()) * im.width + static_cast<int>(red->x())) * 3;
      const std::uint8_t* pg =
          im.rgb_of(0) + (static_cast<int>(green->y()) * im.width + static_cast<int>(green->x())) * 3;
      if (state == SignalState::Red) {
        EXPECT_GT(pr[0], 180) << "red lamp at " << red->transpose();
        EXPECT_LT(pr[1], 90);
        EXPECT_LT(pg[1], 90) << "green lamp must be dark";
      } else {
        EXPECT_LT(pr[0], 90) << "red lamp must be dark";
        EXPECT_GT(pg[1], 180);
      }
      ++seen;
    }
    EXPECT_GE(seen, 1);
  }
}

TEST(CameraRenderer, FarSideLightsStandAcrossTheJunction) {
  const RoadMap map = test::SignalRoad();
  CameraConfig near = TestConfig(), far = TestConfig();
  far.lights = LightPlacement::FarSide;
  const StaticScene a = BuildStaticScene(map, near), b = BuildStaticScene(map, far);
  ASSERT_EQ(a.heads.size(), b.heads.size());
  ASSERT_FALSE(a.heads.empty());
  for (std::size_t k = 0; k < a.heads.size(); ++k) {
    EXPECT_LT(a.heads[k].red.x(), 20.0);
    EXPECT_GT(b.heads[k].red.x(), 20.0 + 3.0);
  }
}

TEST(CameraRenderer, SameSeedGivesIdenticalImages) {
  const RoadMap map = test::GridNetwork(300, 200, 100);
  WorldState w;
  w.ego.pose = Pose2{50, -1.6, 0.0};
  w.actors.push_back(test::MakeActor(1, ActorKind::Vehicle, Vec2(62, -1.6), 0, 4.5, 1.8));
  w.actors.push_back(test::MakeActor(2, ActorKind::Pedestrian, Vec2(58, -5), 1.5, 0.5, 0.5));
  w.actors.back().speed = 1.2;
  w.tick = 17;
  CameraConfig c = TestConfig();
  c.detail = DetailLevel::High;
  CameraImages a, b;
  {
    CameraRenderer r1(map, c);
    r1.Render(w, a);
    r1.Render(w, a);  // a second frame of the same tick is the same too
  }
  CameraRenderer r2(map, c);
  r2.Render(w, b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.semantic, b.semantic);
  EXPECT_GT(MeanRgb(a, 0), 10.0);
}

TEST(CameraRenderer, NightAndRainAreDarkerThanNoon) {
  const RoadMap map = test::GridNetwork(300, 200, 100);
  CameraConfig c = TestConfig();
  CameraRenderer r(map, c);
  WorldState w;
  w.ego.pose = Pose2{50, -1.6, 0.0};
  CameraImages im;
  auto mean_of = [&](const std::string& preset) {
    w.weather = WeatherPreset(preset);
    r.Render(w, im);
    return (MeanRgb(im, 0) + MeanRgb(im, 1) + MeanRgb(im, 2)) / 3;
  };
  const double noon = mean_of("ClearNoon"), night = mean_of("ClearNight"), rain = mean_of("HardRainNoon");
  const double sunset = mean_of("ClearSunset");
  EXPECT_LT(night, 0.4 * noon);
  EXPECT_LT(rain, noon);
  EXPECT_LT(sunset, noon);
  EXPECT_GT(night, 1.0);  // headlights and street lights, not black
}

TEST(CameraRenderer, DetailLevelsTradeTrianglesAndAllRender) {
  // A road with edges and a sidewalk: scenery (buildings, trees, furniture) is placed along
  // edges, so a map of bare lanes would build the same scene at every level.
  const RoadMap map = test::SignalRoad();
  const WorldState w = test::EgoBefore(map, 60);
  std::size_t prev_scene = 0, prev_drawn = 0;
  for (DetailLevel d : {DetailLevel::Low, DetailLevel::Medium, DetailLevel::High}) {
    CameraConfig c = TestConfig();
    c.detail = d;
    // More detail is more triangles in the town (trees, then street furniture) ...
    const std::size_t scene = BuildStaticScene(map, c).triangles();
    EXPECT_GT(scene, prev_scene) << ToString(d);
    prev_scene = scene;
    // ... and each level renders: the front camera draws triangles (not fewer with more
    // detail) and sees the road ahead.
    CameraRenderer r(map, c);
    CameraImages im;
    r.Render(w, im);
    ASSERT_EQ(r.stats().submitted_triangles.size(), 3u) << ToString(d);
    const std::size_t drawn = r.stats().submitted_triangles[0];
    EXPECT_GT(drawn, 0u) << ToString(d);
    EXPECT_GE(drawn, prev_drawn) << ToString(d);
    prev_drawn = drawn;
    const std::uint8_t* sem = im.semantic_of(0);
    EXPECT_GT(std::count(sem, sem + im.pixels(), semantic::kRoad), static_cast<long>(im.pixels() / 20)) << ToString(d);
  }
}

TEST(CameraConfig, BadValuesNameTheKey) {
  CameraConfig c;
  c.rig.cameras[1].fov = 0;
  try {
    ValidateCameraConfig(c, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "cameras.rig.left.fov_deg");
  }
  c = CameraConfig{};
  c.rig.cameras[2].width = 640;
  EXPECT_THROW(ValidateCameraConfig(c, "x.yaml"), ConfigError);
  EXPECT_THROW(ParseDetailLevel("ultra", "x.yaml", "cameras.detail"), ConfigError);
  EXPECT_THROW(ParseLightPlacement("middle", "x.yaml", "cameras.lights"), ConfigError);
}

}  // namespace
}  // namespace sd
