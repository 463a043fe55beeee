// Golden episode (Box2D's determinism test): the smoke scenario's first route, driven by the
// autopilot for a capped number of ticks on each SUMO backend, hashed tick by tick (BEV
// planes, measurements, action, reward, done flags, events) and compared with the hashes
// committed in tests/data/golden_smoke.txt. Any change in behaviour (autopilot, dynamics,
// traffic, rasterizer) changes the hash and fails here, naming the first checkpoint tick
// that differs; a change made on purpose is recorded with SUMODRIVE_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "experiments/run_fingerprint.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"

namespace sd {
namespace {

const std::string kGoldenFile = std::string(SD_SOURCE_DIR) + "/tests/data/golden_smoke.txt";
constexpr int kTicks = 300;      // 30 s of the first route (or less, if it ends before)
constexpr int kCheckEvery = 50;  // a hash every 50 ticks says where two runs part

template <typename T>
void Append(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof(value));
}

// The raw bytes of one tick: what the agent saw and did, and what the env answered.
std::string TickBytes(const Observation& obs, const std::array<double, 2>& action, const StepResult& step) {
  std::string bytes(reinterpret_cast<const char*>(obs.bev.data()), obs.bev.size());
  bytes.append(reinterpret_cast<const char*>(obs.measurements.data()), obs.measurements.size() * sizeof(float));
  Append(bytes, action);
  Append(bytes, step.reward);
  Append(bytes, step.terminated);
  Append(bytes, step.truncated);
  for (const Event& e : step.info.events) {
    bytes += EventName(e.type);
    Append(bytes, e.t);
    Append(bytes, e.x);
    Append(bytes, e.y);
    Append(bytes, e.actor);
  }
  return bytes;
}

// "tick hash" lines of one backend's episode: every kCheckEvery ticks and the last one.
std::vector<std::string> EpisodeHashes(const std::string& backend) {
  ExperimentConfig config = LoadExperimentConfig(std::string(SD_SOURCE_DIR) + "/experiments/configs/smoke.yaml");
  config.env.traffic.backend = backend;
  DrivingEnv env(config.env);
  const std::vector<Route> routes = PlanRoutes(config, env.traffic());
  const int seed = config.seeds.at(0);
  Autopilot autopilot(config.autopilot);
  autopilot.Reset(seed);
  std::string chain = StableHash(TickBytes(env.Reset(seed, routes.at(0)), {0, 0}, StepResult{}));
  std::vector<std::string> lines;
  for (int tick = 1; tick <= kTicks; ++tick) {
    const std::array<double, 2> action = autopilot.Act(env);
    const StepResult step = env.Step(action);
    chain = StableHash(chain + TickBytes(env.observation(), action, step));
    const bool done = step.terminated || step.truncated || tick == kTicks;
    if (tick % kCheckEvery == 0 || done) lines.push_back(std::to_string(tick) + " " + chain);
    if (done) break;
  }
  // The hash must be of an episode that drives: the ego got well into the route.
  EXPECT_GT(env.monitor().route_completion(), 0.2) << backend;
  std::printf("GoldenEpisode: %s drove %.0f%% of %s\n", backend.c_str(), 100 * env.monitor().route_completion(),
              routes.at(0).name.c_str());
  return lines;
}

// The golden file's "backend tick hash" lines, by backend ('#' starts a comment).
std::map<std::string, std::vector<std::string>> ReadGolden() {
  std::map<std::string, std::vector<std::string>> golden;
  std::ifstream in(kGoldenFile);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string backend, tick, hash;
    fields >> backend >> tick >> hash;
    golden[backend].push_back(tick + " " + hash);
  }
  return golden;
}

// Rewrites the golden file with `backend`'s lines replaced (temp file + rename).
void UpdateGolden(const std::string& backend, const std::vector<std::string>& lines) {
  auto golden = ReadGolden();
  golden[backend] = lines;
  const std::string tmp = kGoldenFile + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(tmp);
    out << "# Golden hashes of the smoke episode (tests/experiments/golden_episode_test.cpp): experiments/\n"
           "# configs/smoke.yaml, its first route and seed, the autopilot, at most "
        << kTicks
        << " ticks; a FNV-1a 64 chain over\n"
           "# each tick's BEV planes, measurements, action, reward, done flags and events.\n"
           "# Lines: backend tick hash. A behaviour change made on purpose is recorded with\n"
           "#   SUMODRIVE_UPDATE_GOLDEN=1 build/tests/test_experiments --gtest_filter='GoldenEpisode.*'\n"
           "# (or SUMODRIVE_UPDATE_GOLDEN=1 ctest --test-dir build -R GoldenEpisode, serially); commit the result.\n";
    for (const auto& [name, hashes] : golden)
      for (const std::string& h : hashes) out << name << " " << h << "\n";
  }
  std::filesystem::rename(tmp, kGoldenFile);
}

void CheckGolden(const std::string& backend) {
  const std::vector<std::string> now = EpisodeHashes(backend);
  ASSERT_FALSE(now.empty());
  const char* update = std::getenv("SUMODRIVE_UPDATE_GOLDEN");
  if (update && std::strcmp(update, "1") == 0) {
    UpdateGolden(backend, now);
    std::printf("GoldenEpisode: rewrote %s's hashes in %s (%s)\n", backend.c_str(), kGoldenFile.c_str(),
                now.back().c_str());
    return;
  }
  const auto golden = ReadGolden();
  const auto it = golden.find(backend);
  ASSERT_TRUE(it != golden.end()) << kGoldenFile << " has no line for backend " << backend
                                  << "; record it with SUMODRIVE_UPDATE_GOLDEN=1";
  for (std::size_t i = 0; i < std::max(now.size(), it->second.size()); ++i) {
    const std::string want = i < it->second.size() ? it->second[i] : "(episode ended)";
    const std::string got = i < now.size() ? now[i] : "(episode ended)";
    ASSERT_EQ(got, want) << "the smoke episode on " << backend << " left its golden hashes (tick hash, at check " << i
                         << "); if the behaviour change is meant, rerun with SUMODRIVE_UPDATE_GOLDEN=1 and "
                         << "commit " << kGoldenFile;
  }
}

TEST(GoldenEpisode, SmokeOnLibsumoMatchesTheCommittedHash) { CheckGolden("libsumo"); }

TEST(GoldenEpisode, SmokeOnLibtraciMatchesTheCommittedHash) { CheckGolden("libtraci"); }

}  // namespace
}  // namespace sd
