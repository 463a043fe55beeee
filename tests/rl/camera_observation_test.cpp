// DrivingEnv with cameras: the observation carries the rig's images, rendered on the ticks the
// cameras are due, and the weather follows the config (libtraci, so this binary's shared
// libsumo env stays the only libsumo simulation in the process).
#include <gtest/gtest.h>

#include <numeric>

#include "core/route_builder.hpp"
#include "render/camera/camera_renderer.hpp"
#include "rl/driving_env.hpp"

namespace sd {
namespace {

TEST(DrivingEnvCameras, ObservationHoldsTheRigImagesOnTheirTicks) {
  EnvConfig c;
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";
  c.traffic.backend = "libtraci";
  c.traffic.vehicles = 10;
  c.traffic.pedestrians = 10;
  c.cameras.enabled = true;
  c.cameras.every_ticks = 2;
  c.cameras.detail = DetailLevel::Low;
  c.cameras.semantic = true;
  c.weather.preset = "ClearNight";
  DrivingEnv env(c);
  ASSERT_NE(env.cameras(), nullptr);
  const Route route = BuildRoute(env.map(), {"A0B0", "B0B1", "B1B2"}, "r");
  const Observation& obs = env.Reset(3, route);
  EXPECT_GT(env.cameras()->stats().scene_triangles, 1000u);  // the chunks around the ego, built for tick 0
  EXPECT_LT(env.world().weather.sun_altitude, 0.0);
  ASSERT_EQ(obs.cameras.count, 3);
  EXPECT_EQ(obs.cameras.rgb.size(), 3u * 160 * 320 * 3);
  EXPECT_EQ(obs.cameras.semantic.size(), 3u * 160 * 320);
  EXPECT_EQ(obs.cameras.tick, 0);
  const std::uint8_t* front = obs.cameras.semantic_of(0);
  // The front camera sees road below the horizon.
  EXPECT_GT(std::count(front + 100 * 320, front + 160 * 320, semantic::kRoad), 2000);
  const std::uint8_t* data = obs.cameras.rgb.data();  // written in place: the buffer never moves
  env.Step({0.5, 0.0});
  EXPECT_EQ(obs.cameras.tick, 0);  // not due on tick 1
  env.Step({0.5, 0.0});
  EXPECT_EQ(obs.cameras.tick, 2);
  EXPECT_EQ(obs.cameras.rgb.data(), data);
}

}  // namespace
}  // namespace sd
