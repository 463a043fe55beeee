// PredictorServer (rl/predictor_server.hpp) behind a VecEnv: two `sumodrive ppo-worker`s whose
// predicted road, lane, route and stop_zone run batched in this process give, tick for tick,
// the observations and rewards of two workers that run the same models themselves at batch 1
// (same seeds, routes and actions). Tiny untrained checkpoints are written by the test; the
// workers need the `sumodrive` program built next to the tests.
#include "rl/predictor_server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rl/vec_env.hpp"
#include "tests/rl/predicted_sources_env.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct PredictedRun {
  std::string yaml;
  EnvConfig env;  // what the YAML says, as far as the server reads it
};

// Tiny models (fast enough to run every tick) and a YAML that predicts every model's channel.
PredictedRun MakeRun(const fs::path& dir) {
  fs::create_directories(dir);
  torch::manual_seed(0);
  const json bev = {{"classes", {"road", "lane"}},
                    {"input_width", 128},
                    {"input_height", 64},
                    {"encoder_channels", {8, 8, 16, 16}},
                    {"decoder_channels", {8, 16, 16}},
                    {"coarse_channels", 8},
                    {"fine_channels", 8}};
  PredictedRun s;
  PerceptionConfig& p = s.env.observation.perception;
  p.bev_model = test::SaveUntrainedCheckpoint(dir, "bev.pt", "bev", bev);
  p.route_model = test::SaveUntrainedCheckpoint(dir, "route.pt", "route",
                                                {{"d_model", 16}, {"heads", 2}, {"channels", {8, 8, 16}}});
  p.stop_model = test::SaveUntrainedCheckpoint(
      dir, "stop.pt", "stop",
      {{"width_multiplier", 0.25}, {"depth_multiplier", 0.25}, {"input_width", 64}, {"input_height", 32}});
  s.env.cameras.enabled = true;
  for (ChannelKey k : {ChannelKey::Road, ChannelKey::Lane, ChannelKey::Route})
    s.env.observation.sources[k] = SourceKind::Predicted;
  s.env.observation.sources[ChannelKey::StopZone] = SourceKind::PredictedBinary;
  s.yaml = (dir / "predicted.yaml").string();
  std::ofstream(s.yaml) << "scenario: {network: town01, routes: train}\n"
                        << "traffic: {vehicles: 5, pedestrians: 5}\n"
                        << "cameras: {enabled: true, detail: low}\n"
                        << "observation: {road: predicted, lane: predicted, route: predicted,\n"
                        << "  stop_zone: predicted_binary,\n"
                        << "  models: {bev: " << p.bev_model << ", route: " << p.route_model
                        << ", stop: " << p.stop_model << "}}\n"
                        << "ppo: {n_envs: 2, n_steps: 16, batch_size: 16, threads: 1}\n";
  return s;
}

TEST(PredictorServer, BatchedWorkersMatchWorkersRunningTheirOwnModels) {
  const PredictedRun s = MakeRun(sd_test::TestTempPath("predictor_server"));
  const std::vector<std::string> argv = {std::string(SD_BINARY_DIR) + "/sumodrive", "ppo-worker", "--config", s.yaml};
  const ObservationShape shape{15, 192, 192, 6};
  const auto server = MakePredictorServer(s.env);
  ASSERT_TRUE(server);
  EXPECT_TRUE(server->area().bytes > 3u * 320 * 160 * 3);  // the rig's three images fit
  VecEnv own(argv, 2, shape, 120.0), batched(argv, 2, shape, 120.0, server);
  const std::vector<EpisodeSpec> specs = {{4, 0, 3, 3, 5.0}, {9, 1, 3, 3, 40.0}};
  own.Reset({0, 1}, specs);
  batched.Reset({0, 1}, specs);
  const std::size_t bytes = std::size_t{15} * 192 * 192, plane = std::size_t{192} * 192;
  bool varied = false;
  for (int t = 0; t < 12; ++t) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(std::memcmp(own.bev(i), batched.bev(i), bytes), 0) << "env " << i << " tick " << t;
      ASSERT_EQ(std::memcmp(own.slot(i).obs_measurements, batched.slot(i).obs_measurements, 6 * sizeof(float)), 0);
      ASSERT_EQ(own.slot(i).reward, batched.slot(i).reward);
      const std::uint8_t* road = batched.bev(i);
      varied = varied || std::any_of(road, road + plane, [&](std::uint8_t v) { return v != road[0]; });
    }
    const std::vector<std::array<float, 2>> act = {{{0.6f, 0.05f * t}}, {{0.3f, -0.02f * t}}};
    ASSERT_FALSE(own.Step(act)[0]);
    ASSERT_FALSE(batched.Step(act)[1]);
  }
  EXPECT_TRUE(varied);  // the predicted road is not a constant plane: the comparison has content
  EXPECT_EQ(batched.restarts(), 0);
  // The models ran here, batched: 3 models x 13 observations x 2 envs, two envs per pass.
  EXPECT_EQ(server->requests(), 3 * 13 * 2);
  EXPECT_EQ(server->passes(), 3 * 13);
}

TEST(PredictorServer, NoServerWithoutAPredictedSource) {
  EnvConfig gt;
  EXPECT_FALSE(MakePredictorServer(gt));
  EnvConfig heat;
  heat.observation.sources[ChannelKey::Route] = SourceKind::Heatmap;  // no model behind it
  EXPECT_FALSE(PredictorsUsed(heat.observation).any());
  EnvConfig stop;
  stop.observation.sources[ChannelKey::StopZone] = SourceKind::PredictedBinary;
  const PredictorUse u = PredictorsUsed(stop.observation);
  EXPECT_TRUE(u.stop && !u.bev && !u.route);
}

}  // namespace
}  // namespace sd
