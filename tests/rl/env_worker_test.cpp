// Env workers (rl/env_worker.hpp) behind a VecEnv: the slot layout, and what a `sumodrive
// ppo-worker` writes to its slot besides the observation: the step's events, "affected by a
// red light", the episode's DS and IS at its end, and (camera_bytes > 0) the camera images.
// The workers need the `sumodrive` program built next to the tests.
#include "rl/env_worker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/infraction.hpp"
#include "rl/vec_env.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;

// A small town01 config for `sumodrive ppo-worker` (64 x 64 BEV, light traffic).
std::vector<std::string> WorkerArgv(const std::string& name, const std::string& cameras) {
  const fs::path dir = sd_test::TestTempDir(name);
  const std::string yaml = (dir / "worker.yaml").string();
  std::ofstream(yaml) << "scenario: {network: town01, routes: train}\n"
                      << "traffic: {vehicles: 5, pedestrians: 5}\n"
                      << "bev: {size: 64, pixels_per_meter: 1.7}\n"
                      << "cameras: " << cameras << "\n";
  return {std::string(SD_BINARY_DIR) + "/sumodrive", "ppo-worker", "--config", yaml};
}

constexpr std::size_t kLowCameraBytes = std::size_t{3} * 160 * 320 * 3;  // detail: low, 3 cameras

TEST(EnvWorker, CameraAreaFollowsTheBevAndThePredictorArea) {
  const std::size_t bev_end = WorkerSlotBytes(15, 64, 64);
  EXPECT_EQ(WorkerCameraOffset(15, 64, 64, 0) % 64, 0u);
  EXPECT_GE(WorkerCameraOffset(15, 64, 64, 0), bev_end);
  EXPECT_LT(WorkerCameraOffset(15, 64, 64, 0), bev_end + 64);
  EXPECT_GE(WorkerCameraOffset(15, 64, 64, 1000), WorkerPredictorOffset(15, 64, 64) + 1000);
}

TEST(EnvWorker, StepCarriesItsEventsAndTheEpisodesScore) {
  VecEnv vec(WorkerArgv("env_worker_events", "{enabled: false}"), 1, ObservationShape{15, 64, 64, 6});
  vec.Reset({0}, {{11, 0, 5, 5, -1}});
  const WorkerSlot& s = vec.slot(0);
  bool outside = false;
  int steps = 0;
  for (; steps < 300 && !s.terminated && !s.truncated; ++steps) {  // full throttle, full left: off the road
    ASSERT_FALSE(vec.Step({{1.f, 1.f}})[0]);
    EXPECT_LE(s.num_events, kMaxWorkerEvents);
    for (int k = 0; k < s.num_events; ++k) {
      outside = outside || s.events[k].type == static_cast<int>(EventType::OutsideLanes);
      EXPECT_NEAR(s.events[k].t, s.tick * 0.1, 1e-9);  // the step's own events
    }
    if (!s.terminated && !s.truncated) {
      EXPECT_EQ(s.driving_score, 0.f);
    }
  }
  ASSERT_TRUE(s.terminated || s.truncated) << "no end in " << steps << " steps";
  EXPECT_TRUE(outside);
  EXPECT_GT(s.infraction_score, 0.f);
  EXPECT_LT(s.infraction_score, 1.f);  // the infractions cost
  EXPECT_NEAR(s.driving_score, s.route_completion * s.infraction_score, 1e-6);
  vec.Reset({0}, {{12, 1, 5, 5, -1}});
  EXPECT_EQ(s.num_events, 0);
  EXPECT_EQ(s.driving_score, 0.f);
}

TEST(EnvWorker, CamerasAreCopiedToTheSlotWhenAsked) {
  ObservationShape shape{15, 64, 64, 6};
  shape.camera_bytes = kLowCameraBytes;
  VecEnv vec(WorkerArgv("env_worker_cameras", "{enabled: true, detail: low}"), 1, shape);
  ASSERT_EQ(vec.slot_bytes(0), WorkerCameraOffset(15, 64, 64, 0) + kLowCameraBytes);
  vec.Reset({0}, {{3, 0, 5, 5, -1}});
  const auto* cams = reinterpret_cast<const std::uint8_t*>(&vec.slot(0)) + WorkerCameraOffset(15, 64, 64, 0);
  EXPECT_GT(*std::max_element(cams, cams + kLowCameraBytes), 0);
  EXPECT_GT(*std::max_element(cams + 2 * kLowCameraBytes / 3, cams + kLowCameraBytes), 0);  // the last camera too
}

TEST(EnvWorker, CameraBytesThatDifferFromTheConfigsAreRefused) {
  ObservationShape shape{15, 64, 64, 6};
  shape.camera_bytes = kLowCameraBytes / 2;
  try {
    VecEnv vec(WorkerArgv("env_worker_bad_cameras", "{enabled: true, detail: low}"), 1, shape);
    FAIL() << "a worker with other camera images started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("camera images of " + std::to_string(kLowCameraBytes) + " bytes"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sd
