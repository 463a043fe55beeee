// DatasetCollector on the real stack (SUMO through libtraci, so this binary's libsumo stays
// free; OSMesa cameras; HDF5 files): an interrupted collection resumes with no episode
// duplicated or missing and gives the same files, byte for byte, as an uninterrupted one;
// the size is met exactly with the last episode marked truncated; frames carry consistent
// labels; bad resumes are refused.
#include "rl/dataset_collector.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "perception/dataset/dataset_index.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "rl/agent.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

// A path unique to this test run, not yet created (tests/temp_dir.hpp).
fs::path Fresh(const std::string& name) { return sd_test::TestTempPath("collector_" + name); }

CollectTown Town(const std::string& name, std::vector<std::string> edges) {
  CollectTown t;
  t.name = name;
  t.env.net_file = std::string(SD_SOURCE_DIR) + "/networks/" + name + "/" + name + ".net.xml";
  t.env.traffic.backend = "libtraci";
  t.env.cameras.enabled = true;
  t.env.cameras.detail = DetailLevel::Low;
  t.env.cameras.lights = LightPlacement::FarSide;
  for (auto& cam : t.env.cameras.rig.cameras) {
    cam.width = 64;
    cam.height = 32;
  }
  t.plan_routes = [name, edges](TrafficSim& sim) {
    return std::vector<Route>{BuildRoute(sim.map(), edges, name + "_r0")};
  };
  return t;
}

CollectConfig SmallConfig() {
  CollectConfig c;
  c.towns = {Town("town01", {"A0B0", "B0B1", "B1B2"}), Town("town02", {"B4B3", "B3A1", "A1B2", "B2B3"})};
  c.vehicles = {0, 6};
  c.pedestrians = {0, 6};
  c.weather_presets = {"ClearNoon", "HardRainNight"};
  c.max_episode_seconds = 1.5;  // 16 frames per episode
  c.validation_every = 2;
  c.perturbation.probability = 0.2;
  c.perturbation.cooldown = 0.2;
  c.config_name = "test";
  c.config_text = "test config";
  c.seed = 11;
  return c;
}

std::string Bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(DatasetCollector, InterruptedCollectionResumesToTheSameDataset) {
  const CollectConfig config = SmallConfig();
  CollectOptions whole;
  whole.out_dir = Fresh("whole").string();
  whole.frames = 40;  // 16 + 16 + 8 (truncated)
  whole.quiet = true;
  const CollectSummary a = CollectDataset(config, whole);
  EXPECT_EQ(a.frames, 40);
  EXPECT_EQ(a.episodes, 3);
  EXPECT_TRUE(a.complete);

  // The same collection, killed 5 frames into its second episode...
  CollectOptions part = whole;
  part.out_dir = Fresh("resumed").string();
  part.abort_episode = 1;
  part.abort_frame = 5;
  const CollectSummary b1 = CollectDataset(config, part);
  EXPECT_TRUE(b1.aborted);
  EXPECT_EQ(b1.episodes, 1);
  EXPECT_TRUE(fs::exists(fs::path(part.out_dir) / "episode_000001.h5.tmp"));
  // ... then resumed.
  CollectOptions resume = whole;
  resume.out_dir = part.out_dir;
  resume.resume = true;
  const CollectSummary b2 = CollectDataset(config, resume);
  EXPECT_EQ(b2.frames, 40);
  EXPECT_EQ(b2.frames_this_run, 40 - 16);
  EXPECT_EQ(b2.episodes_this_run, 2);
  EXPECT_FALSE(fs::exists(fs::path(part.out_dir) / "episode_000001.h5.tmp"));

  // Same episodes, no duplicate, none missing, byte for byte.
  const DatasetIndex ia = DatasetIndex::Load(whole.out_dir + "/index.json");
  const DatasetIndex ib = DatasetIndex::Load(part.out_dir + "/index.json");
  ASSERT_EQ(ib.episodes.size(), 3u);
  for (int e = 0; e < 3; ++e) EXPECT_EQ(ib.episodes[e].episode, e);
  EXPECT_EQ(Bytes(fs::path(whole.out_dir) / "index.json"), Bytes(fs::path(part.out_dir) / "index.json"));
  for (const auto& ep : ia.episodes)
    EXPECT_TRUE(Bytes(fs::path(whole.out_dir) / ep.file) == Bytes(fs::path(part.out_dir) / ep.file)) << ep.file;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(part.out_dir)) files += entry.path().extension() == ".h5";
  EXPECT_EQ(files, 3);

  // Episodes alternate towns; the last one is cut at the size and marked; the split is the plan's.
  EXPECT_EQ(ia.episodes[0].town, "town01");
  EXPECT_EQ(ia.episodes[1].town, "town02");
  EXPECT_EQ(ia.episodes[2].town, "town01");
  EXPECT_FALSE(ia.episodes[0].truncated);
  EXPECT_EQ(ia.episodes[0].end, "max_length");
  EXPECT_TRUE(ia.episodes[2].truncated);
  EXPECT_EQ(ia.episodes[2].frames, 8);
  for (int e = 0; e < 3; ++e) EXPECT_EQ(ia.episodes[e].split, PlanEpisode(config, e).split);

  // The frames: ticks in order, images and labels consistent with the world.
  DatasetReader reader(whole.out_dir, "all", true);
  ASSERT_EQ(reader.size(), 40);
  DatasetFrame f;
  reader.Read(16 + 3, f);
  EXPECT_EQ(f.town, "town02");
  EXPECT_EQ(f.episode, 1);
  EXPECT_EQ(f.tick, 3);
  ASSERT_EQ(f.jpeg.size(), 3u);
  for (const auto& j : f.jpeg) {
    ASSERT_GT(j.size(), 100u);
    EXPECT_EQ(j[0], 0xFF);
    EXPECT_EQ(j[1], 0xD8);
  }
  EXPECT_EQ(f.bev.size(), 15u * 192 * 192);
  EXPECT_GT(std::count_if(f.bev.begin(), f.bev.begin() + 192 * 192, [](std::uint8_t v) { return v > 0; }), 1000)
      << "road plane";
  EXPECT_NEAR(f.gnss[0], 0, 90);
  EXPECT_NE(f.gnss[0], 0.0) << "town02 has a geo reference";
  EXPECT_LE(f.target_index, static_cast<int>(reader.episode_meta(1).target_xy.size()));
  const double speed = std::hypot(f.velocity[0], f.velocity[1]);
  EXPECT_NEAR(f.speed, speed, 1e-9) << "noise-free speedometer";
  EXPECT_EQ(f.measurements[4], static_cast<float>(f.velocity[0]));
  if (f.perturbation == 0) {
    EXPECT_EQ(f.action, f.expert_action);
  }
  int perturbed = 0;
  for (std::int64_t g = 0; g < reader.size(); ++g) {
    reader.Read(g, f, false, false);
    if (f.action != f.expert_action) {
      ++perturbed;
      EXPECT_NE(f.perturbation, 0) << "only a perturbation changes the autopilot's action";
    }
  }
  EXPECT_GT(perturbed, 0) << "probability 0.2 per tick over 40 frames";
}

// A driver that steers a fixed pattern and counts its episodes.
class PatternDriver final : public Agent {
 public:
  void Reset(std::uint64_t) override {
    ++resets;
    tick = 0;
  }
  std::array<double, 2> Act(const DrivingEnv&) override { return {0.5, (tick++ % 4) * 0.1 - 0.15}; }
  int resets = 0;
  int tick = 0;
};

TEST(DatasetCollector, AGivenDriverDrivesUnperturbedAndTheAutopilotStillLabels) {
  CollectConfig config = SmallConfig();
  config.towns.resize(1);
  auto driver = std::make_shared<PatternDriver>();
  config.driver = driver;
  CollectOptions o;
  o.out_dir = Fresh("driven").string();
  o.frames = 24;  // 16 + 8
  o.quiet = true;
  ASSERT_EQ(CollectDataset(config, o).episodes, 2);
  EXPECT_EQ(driver->resets, 2);
  DatasetReader reader(o.out_dir, "all", true);
  ASSERT_EQ(reader.size(), 24);
  DatasetFrame f;
  int differs = 0;
  for (std::int64_t g = 0; g < reader.size(); ++g) {
    reader.Read(g, f, false, false);
    EXPECT_EQ(f.perturbation, 0);
    EXPECT_FLOAT_EQ(f.action[0], 0.5f);
    EXPECT_NEAR(f.action[1], (f.tick % 4) * 0.1 - 0.15, 1e-6) << "frame " << g << ": the driver's steer";
    differs += f.action != f.expert_action;
  }
  EXPECT_GT(differs, 12) << "the expert action is the autopilot's own, not the driver's";
}

TEST(DatasetCollector, RefusesToOverwriteOrToResumeAnotherCollection) {
  CollectConfig config = SmallConfig();
  config.towns.resize(1);
  CollectOptions o;
  o.out_dir = Fresh("refuse").string();
  o.frames = 3;
  o.quiet = true;
  CollectDataset(config, o);
  try {
    CollectDataset(config, o);
    FAIL() << "an existing dataset needs --resume";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  o.resume = true;
  const CollectSummary again = CollectDataset(config, o);
  EXPECT_EQ(again.frames_this_run, 0) << "already complete";
  config.seed = 12;
  try {
    CollectDataset(config, o);
    FAIL() << "another seed must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 11"), std::string::npos) << e.what();
  }
  config.seed = 11;
  config.config_text = "edited";
  EXPECT_THROW(CollectDataset(config, o), ConfigError);
}

// Plans of episodes 0..19 as text, one line each.
std::string PlanText(const CollectConfig& c) {
  std::string text;
  for (int e = 0; e < 20; ++e) {
    const EpisodePlan p = PlanEpisode(c, e);
    text += "PLAN " + std::to_string(e) + " " + std::to_string(p.episode_seed) + " " + std::to_string(p.route_draw) +
            " " + std::to_string(p.town) + " " + std::to_string(p.vehicles) + " " + std::to_string(p.pedestrians) +
            " " + p.weather + " " + p.split + "\n";
  }
  return text;
}

// The PLAN lines printed by this test run in a fresh process of this test binary.
std::string PlanTextOfAnotherProcess() {
  const std::string cmd = "SD_PRINT_EPISODE_PLANS=1 /proc/" + std::to_string(getpid()) +
                          "/exe --gtest_filter=DatasetCollector.EpisodePlansAreAPureFunctionOfSeedAndEpisode";
  std::FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return "";
  std::string text;
  char line[512];
  while (std::fgets(line, sizeof(line), pipe))
    if (std::strncmp(line, "PLAN ", 5) == 0) text += line;
  pclose(pipe);
  return text;
}

TEST(DatasetCollector, EpisodePlansAreAPureFunctionOfSeedAndEpisode) {
  const CollectConfig c = SmallConfig();
  if (std::getenv("SD_PRINT_EPISODE_PLANS")) {  // the child run of PlanTextOfAnotherProcess
    std::fputs(PlanText(c).c_str(), stdout);
    return;
  }
  // Hidden state would show as a plan that depends on what was planned before it...
  const EpisodePlan late = PlanEpisode(c, 19);
  CollectConfig other = c;
  other.seed = 12;
  EXPECT_NE(PlanEpisode(other, 0).episode_seed, PlanEpisode(c, 0).episode_seed);
  const std::string here = PlanText(c);
  EXPECT_EQ(late.episode_seed, PlanEpisode(c, 19).episode_seed);
  // ... or on the process (its start time, addresses, a generator seeded once): a fresh
  // process plans the same episodes.
  EXPECT_EQ(PlanTextOfAnotherProcess(), here);
  for (int e = 0; e < 20; ++e) {
    const EpisodePlan a = PlanEpisode(c, e);
    EXPECT_EQ(a.town, e % 2);
    EXPECT_GE(a.vehicles, 0);
    EXPECT_LE(a.vehicles, 6);
    EXPECT_LT(a.episode_seed, 1ULL << 63);
  }
}

}  // namespace
}  // namespace sd
