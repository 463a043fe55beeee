// The flags of `sumodrive collect` that are checked before any episode runs.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "perception/dataset/episode_reader.hpp"
#include "temp_folder.hpp"

namespace {

using sd_test::RunResult;
using sd_test::Sumodrive;

// A size in hours under one frame is refused naming --hours and the smallest size, not as
// "no size given"; so is a size no collection could reach.
TEST(CollectCommand, HoursUnderOneFrameOrBeyondAnyRunExitTwoNamingTheFlag) {
  sd_test::TempFolder d("collect_hours");
  const std::string out = " --out " + (d.path() / "ds").string();
  RunResult r = Sumodrive("collect --hours 0.00001" + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--hours': less than one frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2.78e-05 h"), std::string::npos) << r.output;  // one 0.1 s frame
  EXPECT_EQ(r.output.find("no dataset size"), std::string::npos) << r.output;
  r = Sumodrive("collect --hours 1e300" + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--hours': expected at most 1e5 h"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 400u) << r.output;
}

// A small collection: low-detail cameras, little traffic, 3 s episodes.
std::string TinyCollectConfig(const std::filesystem::path& dir) {
  const std::string file = (dir / "collect_tiny.yaml").string();
  std::ofstream(file) << "routes: train\n"
                         "traffic: {vehicles: 5, pedestrians: 5}\n"
                         "cameras:\n"
                         "  detail: low\n"
                         "  rig:\n"
                         "    front: {yaw_deg: 0, fov_deg: 100, width: 80, height: 40, x: 1.0, z: 1.7}\n"
                         "collect:\n"
                         "  towns: [town01]\n"
                         "  vehicles: [0, 5]\n"
                         "  pedestrians: [0, 5]\n"
                         "  max_episode_seconds: 3\n";
  return file;
}

nlohmann::json ReadIndex(const std::filesystem::path& out) {
  std::ifstream in(out / "index.json");
  return nlohmann::json::parse(in);
}

// SIGINT stops a collection cleanly: the running episode is abandoned, the finished ones stay
// indexed, the exit status is 130; --resume then completes the dataset.
TEST(CollectCommand, SigintExits130KeepingTheFinishedEpisodesAndResumes) {
  sd_test::TempFolder d("collect_sigint");
  const std::string config = TinyCollectConfig(d.path());
  const std::filesystem::path out = d.path() / "ds";
  const RunResult r = sd_test::Shell(
      "(" + std::string(SD_BINARY_DIR) + "/sumodrive collect --quiet --config " + config + " --out " + out.string() +
      " --frames 100000 & p=$!; n=0; while ! grep -q episode_ " + out.string() +
      "/index.json 2>/dev/null && [ $n -lt 1200 ]; do sleep 0.05; n=$((n+1)); done; kill -INT $p; wait $p; "
      "echo status=$?)");
  EXPECT_NE(r.output.find("status=130"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped by SIGINT"), std::string::npos) << r.output;
  const nlohmann::json index = ReadIndex(out);
  ASSERT_GE(index["episodes"].size(), 1u) << index.dump();
  EXPECT_FALSE(index["complete"].get<bool>());
  std::int64_t frames = 0;
  for (const auto& e : index["episodes"]) frames += e["frames"].get<std::int64_t>();
  const RunResult resumed = Sumodrive("collect --quiet --resume --config " + config + " --out " + out.string() +
                                      " --frames " + std::to_string(frames + 5));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_TRUE(ReadIndex(out)["complete"].get<bool>());
}

// `--agent ppo:CKPT` collects the states a policy visits: the env takes the checkpoint's BEV
// geometry (the shipped expert's 96 x 96), the policy's actions are applied unperturbed, and
// a resume with another driver is refused as another collection.
TEST(CollectCommand, APolicyDrivesOnItsOwnBevGeometryAndAnotherDriverCannotResume) {
  sd_test::TempFolder d("collect_agent");
  const std::string config = TinyCollectConfig(d.path());
  const std::filesystem::path out = d.path() / "ds";
  const std::string agent = " --agent ppo:" + std::string(SD_SOURCE_DIR) + "/experiments/models/agent_ppo.pt";
  const std::string args = "collect --quiet --config " + config + " --out " + out.string();
  RunResult r = Sumodrive(args + agent + " --frames 12");
  ASSERT_EQ(r.status, 0) << r.output;
  {
    const sd::EpisodeReader episode((out / "episode_000000.h5").string());
    EXPECT_EQ(episode.meta().bev_width, 96);
    EXPECT_EQ(episode.meta().bev_pixels_per_meter, 2.5);
  }
  r = Sumodrive(args + " --frames 20 --resume");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--agent"), std::string::npos) << r.output;
  r = Sumodrive(args + agent + " --frames 20 --resume");
  EXPECT_EQ(r.status, 0) << r.output;
  r = Sumodrive(args + "2 --agent ppo:" + (d.path() / "missing.pt").string() + " --frames 5");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing.pt"), std::string::npos) << r.output;
}

}  // namespace
